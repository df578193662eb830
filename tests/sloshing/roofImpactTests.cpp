// A violent case: a slab of water thrown against the roof of a closed tank
// (0.2 x 0.1 m, l0 = 4 mm, water 0.06 m deep given v0 upwards), the kind of
// event that blew up the DSME run at l0 = 0.004 before wall particles were
// judged by number density. The whole slab stops within a few steps. This is
// a known limit of the solver (README, known limitations): at some impact
// speeds a few particles are thrown off at 10 m/s or more and the run stops
// on its speed limit. What is asserted is the behaviour the user relies on
// either way: the run ends at endTime with its final time written, or it stops
// with exit status 1 and a message naming the particle, the time and what to
// change, after writing the last good state, a complete time folder that the
// solver restarts from. The outcome at each speed is printed.

#include "SloshingTestCase.hpp"

#include <regex>

using namespace sloshTest;

namespace {

void writeSlabCase(const CaseDir& dir, double v0)
{
    CaseSpec s;
    s.l0 = 0.004;
    s.width = 0.2;
    s.height = 0.1;
    s.depth = 0.06;
    s.roof = true;
    s.endTime = 0.1;
    s.adjustTimeStep = true;
    s.deltaT = 0.0005;
    s.writeInterval = 100000;
    writeDictionaries(dir.str(), s);
    mps::BlockParticles bp = generate(s);
    for (std::size_t i = 0; i < bp.particles.nFluid; ++i) bp.particles.v[i] = v0;
    writeParticles(dir.str(), bp);
}

// The numeric time folders of a case, and whether any hidden (unfinished) one is left.
std::vector<std::string> timeFolders(const CaseDir& dir, bool& hidden)
{
    std::vector<std::string> out;
    hidden = false;
    for (const auto& e : fs::directory_iterator(dir.str())) {
        const std::string n = e.path().filename().string();
        if (!e.is_directory()) continue;
        if (n[0] == '.') hidden = true;
        if (std::isdigit(static_cast<unsigned char>(n[0]))) out.push_back(n);
    }
    return out;
}

} // namespace

TEST(RoofImpact, SlabThrownAtTheRoofEndsCleanly)
{
    for (double v0 : {1.5, 3.0}) {
        CaseDir dir("roofImpact_v" + std::to_string(int(v0 * 10)));
        writeSlabCase(dir, v0);
        const int status = runSolver(dir.str());
        const std::string log = readFile(dir / "log.mpsSloshingFoam");
        bool hidden = false;
        auto times = timeFolders(dir, hidden);
        EXPECT_FALSE(hidden) << "v0 " << v0 << ": an unfinished time folder was left";
        if (status == 0) {
            std::printf("v0 %.1f m/s: reached endTime\n", v0);
            EXPECT_TRUE(fs::exists(dir / "0.1/p")) << log;
            continue;
        }
        std::smatch m;
        ASSERT_TRUE(std::regex_search(log, m, std::regex("Safety limit: fluid particle [0-9]+ at time [0-9.e-]+ s: [^\n]*")))
            << "v0 " << v0 << ": stopped without naming the particle and time:\n" << log;
        std::printf("v0 %.1f m/s: %s\n", v0, m.str().c_str());
        EXPECT_NE(log.find("Reduce deltaT (or maxCo)"), std::string::npos) << "the message says what to change";
        ASSERT_TRUE(std::regex_search(log, m, std::regex("The last good state was written to time ([0-9.e-]+)\\.")))
            << log;
        const std::string last = m[1];
        for (const char* f : {"positions", "U", "p", "particleType"})
            EXPECT_TRUE(fs::exists(dir / (last + "/" + f))) << last << "/" << f;
        std::vector<double> x, y;
        mps::readVectorField(dir / (last + "/positions"), x, y);
        EXPECT_EQ(x.size(), mps::readScalarField(dir / (last + "/p")).size()) << "a complete time folder";

        // It restarts from there (one short step: a run of no step is an error).
        std::string cd = readFile(dir / "system/controlDict");
        cd = std::regex_replace(cd, std::regex("startFrom [^;]*;"), "startFrom latestTime;");
        cd = std::regex_replace(cd, std::regex("endTime [^;]*;"), "endTime " + num(std::stod(last) + 1e-6) + ";");
        writeFile(dir / "system/controlDict", cd);
        EXPECT_EQ(runSolver(dir.str(), "restart"), 0) << readFile(dir / "log.restart");
    }
}
