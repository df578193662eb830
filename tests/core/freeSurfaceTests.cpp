// Free-surface detectors on layouts whose surface is known.

#include "TestCase.hpp"
#include "freeSurface/DetachedGroups.hpp"
#include "freeSurface/FreeSurfaceModel.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mps;

namespace {

constexpr double l0 = 0.01, width = 0.3, depth = 0.2, height = 0.3;

std::unique_ptr<FreeSurfaceModel> model(const std::string& name, const MpsParameters& p)
{
    Dictionary d = Dictionary::readString("freeSurfaceModel " + name + ";", "system/mpsSchemes");
    return FreeSurfaceModel::New(d, p);
}

const std::vector<std::string> models{"numberDensity", "neighbourCount", "surfaceVector"};

} // namespace

class EveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModel, RestingBlockFlagsTopLayerOnly)
{
    MpsParameters p = mpsTest::parameters(l0);
    MpsFields f;
    f.particles = mpsTest::restingBlock(l0, width, depth, height);
    mpsTest::prepare(f, p);
    model(GetParam(), p)->detect(f);
    const Particles& P = f.particles;
    double top = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) top = std::max(top, P.y[i]);
    int topFlagged = 0, topCount = 0, interiorFlagged = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        bool isTop = P.y[i] > top - 0.5 * l0;
        topCount += isTop;
        topFlagged += isTop && f.surface[i];
        interiorFlagged += !isTop && f.surface[i];
    }
    EXPECT_EQ(topCount, 29);
    EXPECT_EQ(topFlagged, topCount) << GetParam() << " missed top-layer particles";
    EXPECT_EQ(interiorFlagged, 0) << GetParam() << " flagged interior particles";
}

TEST_P(EveryModel, SplashedParticlesAreFlagged)
{
    MpsParameters p = mpsTest::parameters(l0);
    MpsFields f;
    Particles block = mpsTest::restingBlock(l0, width, depth, height);
    // Insert a lone droplet and a thin sheet above the water, as fluid.
    Particles& P = f.particles;
    auto add = [&](double x, double y) {
        P.x.push_back(x); P.y.push_back(y); P.u.push_back(0); P.v.push_back(0); P.p.push_back(0); P.type.push_back(fluid);
    };
    for (std::size_t i = 0; i < block.nFluid; ++i) add(block.x[i], block.y[i]);
    std::size_t droplet = P.size();
    add(0.15, 0.27);
    std::size_t sheet0 = P.size();
    for (int k = 0; k < 10; ++k) add(0.05 + k * l0, 0.25);
    std::size_t sheet1 = P.size();
    for (std::size_t i = block.nFluid; i < block.size(); ++i) {
        P.x.push_back(block.x[i]); P.y.push_back(block.y[i]); P.u.push_back(0); P.v.push_back(0);
        P.p.push_back(0); P.type.push_back(block.type[i]);
    }
    P.countTypes();
    mpsTest::prepare(f, p);
    model(GetParam(), p)->detect(f);
    EXPECT_TRUE(f.surface[droplet]) << "lone particle";
    for (std::size_t i = sheet0; i < sheet1; ++i) EXPECT_TRUE(f.surface[i]) << "thin sheet particle " << i - sheet0;
}

INSTANTIATE_TEST_SUITE_P(FreeSurface, EveryModel, ::testing::ValuesIn(models));

TEST(SurfaceVector, NoFluidNextToWallOrBottomIsSurface)
{
    MpsParameters p = mpsTest::parameters(l0);
    MpsFields f;
    f.particles = mpsTest::restingBlock(l0, width, depth, height);
    mpsTest::prepare(f, p);
    model("surfaceVector", p)->detect(f);
    const Particles& P = f.particles;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        bool nearWall = P.x[i] < 1.5 * l0 || P.x[i] > width - 1.5 * l0 || P.y[i] < 1.5 * l0;
        bool top = P.y[i] > depth - 0.5 * l0;
        if (nearWall && !top) {
            EXPECT_FALSE(f.surface[i]) << "particle at (" << P.x[i] << ", " << P.y[i] << ")";
        }
    }
}

TEST(SurfaceVector, FlatSurfaceHasTheLatticeMagnitude)
{
    // METHOD.md: |F| = 0.561 for a flat lattice surface (against alpha = 0.5).
    MpsParameters p = mpsTest::parameters(l0);
    MpsFields f;
    f.particles = mpsTest::restingBlock(l0, width, depth, height);
    mpsTest::prepare(f, p);
    model("surfaceVector", p)->detect(f);
    const Particles& P = f.particles;
    for (std::size_t i = 0; i < P.nFluid; ++i)
        if (P.y[i] > depth - 0.5 * l0 && P.x[i] > 0.1 && P.x[i] < 0.2) {
            EXPECT_NEAR(f.surfaceVector[i], 0.561, 0.002);
        }
}

TEST(SurfaceVector, FlagsFewerInteriorParticlesThanNumberDensityOnADisorderedBlock)
{
    // The paper's point: on a disordered layout n* fluctuates below 0.97 n0
    // inside the fluid, so eq. 13 flags interior particles; eq. 16 does not.
    MpsParameters p = mpsTest::parameters(l0);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> d(-0.08 * l0, 0.08 * l0);
    auto interiorFlags = [&](const std::string& name) {
        MpsFields f;
        f.particles = mpsTest::restingBlock(l0, width, depth, height);
        gen.seed(3);
        for (std::size_t i = 0; i < f.particles.nFluid; ++i) {
            f.particles.x[i] += d(gen);
            f.particles.y[i] += d(gen);
        }
        mpsTest::prepare(f, p);
        model(name, p)->detect(f);
        int c = 0;
        for (std::size_t i = 0; i < f.particles.nFluid; ++i)
            c += f.surface[i] && f.particles.y[i] < depth - 3 * l0;
        return c;
    };
    int nd = interiorFlags("numberDensity"), sv = interiorFlags("surfaceVector");
    std::cout << "interior particles flagged: numberDensity " << nd << ", surfaceVector " << sv << '\n';
    EXPECT_GT(nd, 10);
    EXPECT_EQ(sv, 0);
}

TEST(SurfaceVector, WallParticlesAreJudgedByNumberDensity)
{
    // A wall particle's dummies fill in F from outside the tank, so the
    // detector (wallParticles numberDensity, the default) flags a wall particle
    // when n* < upperBound n0, exactly as the number-density model with
    // beta = upperBound does: the side walls under water are not surface, the
    // dry walls above it and those at the waterline are.
    MpsParameters p = mpsTest::parameters(l0);
    MpsFields f;
    f.particles = mpsTest::restingBlock(l0, width, depth, height);
    mpsTest::prepare(f, p);
    model("numberDensity", p)->detect(f);
    const std::vector<char> byDensity = f.surface;
    model("surfaceVector", p)->detect(f);
    const Particles& P = f.particles;
    int wet = 0, dry = 0;
    for (std::size_t i = P.nFluid; i < P.nUnknowns(); ++i) {
        ASSERT_EQ(P.type[i], wall);
        EXPECT_EQ(f.surface[i], byDensity[i]) << "wall particle at (" << P.x[i] << ", " << P.y[i] << ")";
        const bool side = P.x[i] < 0.5 * l0 || P.x[i] > width - 0.5 * l0;
        if (side && P.y[i] < depth - 3 * l0) wet += !f.surface[i];
        if (side && P.y[i] > depth + 3 * l0) dry += f.surface[i];
        if (side && P.y[i] < depth - 3 * l0) {
            EXPECT_FALSE(f.surface[i]) << "submerged wall particle at y = " << P.y[i];
        }
        if (side && P.y[i] > depth + 3 * l0) {
            EXPECT_TRUE(f.surface[i]) << "dry wall particle at y = " << P.y[i];
        }
    }
    EXPECT_GT(wet, 20);
    EXPECT_GE(dry, 14);  // 7 rows above y = depth + 3 l0 on each side

    // The paper's literal rule for every particle stays selectable.
    Dictionary d = Dictionary::readString("freeSurfaceModel surfaceVector;\n"
                                          "surfaceVectorCoeffs { wallParticles surfaceVector; }",
                                          "system/mpsSchemes");
    FreeSurfaceModel::New(d, p)->detect(f);
    int differ = 0;
    for (std::size_t i = P.nFluid; i < P.nUnknowns(); ++i) differ += f.surface[i] != byDensity[i];
    EXPECT_GT(differ, 0) << "wallParticles surfaceVector applies |F| to wall particles";
}

namespace {

// The groups by a plain serial breadth-first search, the definition.
std::vector<char> detachedByBfs(const std::vector<double>& x, const std::vector<double>& y, std::size_t n, double re,
                                std::vector<char> surface)
{
    std::vector<int> group(n, -1);
    std::vector<char> flagged = surface;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (surface[seed] || group[seed] >= 0) continue;
        std::vector<std::size_t> members{seed};
        group[seed] = static_cast<int>(seed);
        bool anchored = false;
        for (std::size_t h = 0; h < members.size(); ++h) {
            const std::size_t i = members[h];
            for (std::size_t j = 0; j < n; ++j) {
                const double d2 = (x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]);
                if (j == i || d2 >= re * re) continue;
                if (surface[j]) anchored = true;
                else if (group[j] < 0) { group[j] = static_cast<int>(seed); members.push_back(j); }
            }
        }
        if (!anchored)
            for (std::size_t m : members) flagged[m] = 1;
    }
    return flagged;
}

} // namespace

TEST(DetachedGroups, FlagsExactlyTheGroupsWithNoSurfaceNeighbour)
{
    // Islands of particles scattered over a plane, a few flagged surface at
    // random: the parallel union-find must flag exactly the islands the
    // breadth-first search finds unanchored, on any thread count.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> x, y;
    for (int island = 0; island < 60; ++island) {
        const double cx = u(rng), cy = u(rng);
        const int size = 1 + static_cast<int>(40 * u(rng));
        for (int k = 0; k < size; ++k) {
            x.push_back(cx + 0.03 * u(rng));
            y.push_back(cy + 0.03 * u(rng));
        }
    }
    const std::size_t total = x.size(), n = total - 20;  // the last 20: dummies, never in a group
    std::vector<char> surface(n, 0);
    for (std::size_t i = 0; i < n; ++i) surface[i] = u(rng) < 0.01;
    const double re = 0.012;
    mps::NeighbourList nl;
    nl.build(x, y, n, re);
    const std::vector<char> expected = detachedByBfs(x, y, n, re, surface);
    mps::DetachedGroups groups;
    std::vector<char> flagged = surface;
    const long count = groups.flag(x, y, nl, n, re, 0.5 * re, flagged);
    EXPECT_EQ(flagged, expected);
    long newlyFlagged = 0, anchoredLeft = 0;
    for (std::size_t i = 0; i < n; ++i) {
        newlyFlagged += flagged[i] && !surface[i];
        anchoredLeft += !flagged[i];
    }
    EXPECT_EQ(count, newlyFlagged);
    EXPECT_GT(newlyFlagged, 100) << "the cloud must have detached islands to test";
    EXPECT_GT(anchoredLeft, 100) << "and anchored ones";
    // A second call on the flagged state finds nothing more.
    EXPECT_EQ(groups.flag(x, y, nl, n, re, 0.5 * re, flagged), 0);
    // Some islands are unanchored at 0.5 re, so the first call searched again at re.
    EXPECT_GE(groups.fullSearches(), 1);
    // One pass at re (reNear = re) gives the same groups.
    std::vector<char> direct = surface;
    EXPECT_EQ(mps::DetachedGroups().flag(x, y, nl, n, re, re, direct), count);
    EXPECT_EQ(direct, expected);
}
