// Cell order (MPS.sortInterval): the solver keeps the fluid particles sorted
// by cell and writes time folders in id order. The order is a function of the
// positions alone, so a start folder listing the particles in any order gives
// the same run bit for bit; a restart continues in the order written to
// uniform/particleOrder; and a broken order file is refused by name.

#include "OutputTestSupport.hpp"

#include "caseIO/FieldIO.hpp"

#include <algorithm>
#include <numeric>
#include <random>

using namespace mpsOutputTest;

namespace {

void rollingTank(const Case& c, const std::string& sortInterval)
{
    c.writeFile("constant/motionProperties",
                "FoamFile { format ascii; class dictionary; object motionProperties; }\n"
                "solidBodyMotionFunction oscillatingRotatingMotion;\n"
                "oscillatingRotatingMotionCoeffs { origin (0.2 0.1 0); amplitude (0 0 0.3); omega 9; }\n");
    c.set("MPS.sortInterval=" + sortInterval, "system/mpsSolution");
    c.generate();
}

std::vector<int> fluidOf(const Case& c, const std::string& time)
{
    std::vector<int> type = mps::readLabelField((c / (time + "/particleType")).string());
    return type;
}

// Lists the fluid particles of the start folder in the order `perm` (new
// entry k is old entry perm[k]), writing every field back exactly.
void shuffleStartFolder(const Case& c, std::vector<int>& perm)
{
    const std::string dir = (c / "0").string();
    std::vector<double> x, y, u, v;
    mps::readVectorField(dir + "/positions", x, y);
    mps::readVectorField(dir + "/U", u, v);
    std::vector<double> p = mps::readScalarField(dir + "/p");
    const std::vector<int> type = fluidOf(c, "0");
    const std::size_t nf = static_cast<std::size_t>(std::count(type.begin(), type.end(), 0));
    perm.resize(x.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937 rng(7);
    std::shuffle(perm.begin(), perm.begin() + static_cast<long>(nf), rng);
    auto permuted = [&](const std::vector<double>& a) {
        std::vector<double> out(a.size());
        for (std::size_t k = 0; k < a.size(); ++k) out[k] = a[static_cast<std::size_t>(perm[k])];
        return out;
    };
    auto h = [](const char* cls, const char* obj) { return mps::FieldHeader{cls, obj, "0", mps::WriteFormat::binary}; };
    mps::writeVectorField(dir + "/positions", h("vectorField", "positions"), permuted(x), permuted(y), 17);
    mps::writeVectorField(dir + "/U", h("vectorField", "U"), permuted(u), permuted(v), 17);
    mps::writeScalarField(dir + "/p", h("scalarField", "p"), permuted(p), 17);
}

// Two rolling tanks alike but for the start folders' order: b's is
// shuffled, a's too when `shuffleBoth` (the same permutation, returned).
std::vector<int> twoRollingTanks(const Case& a, const Case& b, const std::string& sortInterval, bool shuffleBoth)
{
    rollingTank(a, sortInterval);
    rollingTank(b, sortInterval);
    std::vector<int> perm;
    if (shuffleBoth) shuffleStartFolder(a, perm);
    shuffleStartFolder(b, perm);
    return perm;
}

} // namespace

TEST(CellOrder, AShuffledStartFolderGivesTheSameRunBitForBit)
{
    Case a("orderA", 0.04, 0.02), b("orderB", 0.04, 0.02);
    const std::vector<int> perm = twoRollingTanks(a, b, "5", false);
    ASSERT_EQ(runSolver(a), 0) << readText(a / "log.mpsSloshingFoam");
    ASSERT_EQ(runSolver(b), 0) << readText(b / "log.mpsSloshingFoam");
    const auto names = timeNames(a);
    ASSERT_EQ(names, timeNames(b));
    ASSERT_GE(names.size(), 3u);
    for (const std::string& t : names) {
        if (t == "0") continue;
        SCOPED_TRACE("time " + t);
        // b lists the particle of a's entry perm[k] as its entry k.
        std::vector<double> xa, ya, xb, yb, ua, va, ub, vb;
        mps::readVectorField((a / (t + "/positions")).string(), xa, ya);
        mps::readVectorField((b / (t + "/positions")).string(), xb, yb);
        mps::readVectorField((a / (t + "/U")).string(), ua, va);
        mps::readVectorField((b / (t + "/U")).string(), ub, vb);
        const std::vector<double> pa = mps::readScalarField((a / (t + "/p")).string());
        const std::vector<double> pb = mps::readScalarField((b / (t + "/p")).string());
        ASSERT_EQ(xa.size(), xb.size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < xa.size(); ++k) {
            const std::size_t j = static_cast<std::size_t>(perm[k]);
            differ += xb[k] != xa[j] || yb[k] != ya[j] || ub[k] != ua[j] || vb[k] != va[j] || pb[k] != pa[j];
        }
        EXPECT_EQ(differ, 0u) << "particles whose state differs";
        // The particles moved: the test would pass trivially on a still state.
        std::vector<double> x0, y0;
        mps::readVectorField((a / "0/positions").string(), x0, y0);
        EXPECT_GT(std::abs(xa[0] - x0[0]) + std::abs(ya[0] - y0[0]), 1e-6);
    }
}

TEST(CellOrder, ARestartBetweenReSortsIsBitwise)
{
    // Re-sorted every 3 steps, restarted at a time that is not a re-sort: the
    // restart must take up the order uniform/particleOrder holds. The start
    // folders list the particles shuffled, so the order held is not the
    // order of the fields.
    Case a("orderRestartA", 0.04, 0.02), b("orderRestartB", 0.04, 0.02);
    twoRollingTanks(a, b, "3", true);
    a.set("endTime=0.04");
    ASSERT_EQ(runSolver(a), 0) << readText(a / "log.mpsSloshingFoam");
    b.set("endTime=0.02");
    ASSERT_EQ(runSolver(b), 0) << readText(b / "log.mpsSloshingFoam");
    ASSERT_TRUE(fs::exists(b / "0.02/uniform/particleOrder"));
    // The order written is not the order of the fields: the test is not trivial.
    const std::vector<int> order = mps::readLabelField((b / "0.02/uniform/particleOrder").string());
    std::vector<int> identity(order.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_NE(order, identity);
    b.set("startFrom=latestTime, endTime=0.04");
    ASSERT_EQ(runSolver(b, "log.restart"), 0) << readText(b / "log.restart");
    for (const char* f : {"positions", "U", "p", "uniform/particleOrder"})
        EXPECT_TRUE(readText(a / (std::string("0.04/") + f)) == readText(b / (std::string("0.04/") + f))) << f;
}

TEST(CellOrder, ABrokenOrderFileIsRefusedByName)
{
    Case c("orderBroken", 0.04, 0.02);
    rollingTank(c, "3");
    c.set("endTime=0.02");
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const std::string file = (c / "0.02/uniform/particleOrder").string();
    std::vector<int> order = mps::readLabelField(file);
    ASSERT_GE(order.size(), 2u);
    order[1] = order[0];  // one particle twice, one missing
    mps::writeLabelField(file, mps::FieldHeader{"labelField", "particleOrder", "0.02/uniform", mps::WriteFormat::ascii},
                         order);
    const std::string before = readText(c / "0.02/p");
    c.set("startFrom=latestTime, endTime=0.04");
    EXPECT_NE(runSolver(c, "log.restart"), 0);
    const std::string log = readText(c / "log.restart");
    EXPECT_NE(log.find("0.02/uniform/particleOrder"), std::string::npos) << log;
    EXPECT_NE(log.find("listed twice"), std::string::npos) << log;
    EXPECT_NE(log.find("delete the file"), std::string::npos) << log;
    EXPECT_EQ(readText(c / "0.02/p"), before);
    EXPECT_FALSE(fs::exists(c / "0.04"));
}
