// surfaceMisdetection: which flagged particles are "interior" (a particle at
// [depth, depth + 1) l0 in every one of the angular sectors), and the
// function object's file.

#include "SloshingTestCase.hpp"
#include "functionObjects/Sampling.hpp"

#include <cmath>

using namespace sloshTest;

namespace {

const double l0 = 0.01;
const double rIn = 3 * l0, rOut = 4 * l0;

// A closed 0.3 m tank, l0 = 0.01, water 0.2 m deep (top particle row at y = 0.2).
struct Block {
    mps::Particles P;
    mps::NeighbourList nl;
    explicit Block(const std::function<bool(double, double, int)>& keep = nullptr, double depth = 0.2)
    {
        CaseSpec s;
        s.l0 = l0;
        s.width = 0.3;
        s.height = 0.3;
        s.depth = depth;
        P = generate(s).particles;
        if (keep) filterParticles(P, keep);
        nl.build(P.x, P.y, P.nUnknowns(), rOut);
    }
    std::size_t at(double x, double y) const
    {
        for (std::size_t i = 0; i < P.nFluid; ++i)
            if (std::abs(P.x[i] - x) < 1e-9 && std::abs(P.y[i] - y) < 1e-9) return i;
        throw std::runtime_error("no fluid particle at " + num(x) + " " + num(y));
    }
    bool interior(double x, double y) const { return mps::surroundedAllRound(P, nl, at(x, y), rIn, rOut, 8); }
};

} // namespace

TEST(Misdetection, DepthBelowTheSurfaceDecides)
{
    Block b;
    // Rows below the top one (y = 0.2): 1 and 2 l0 down are surface-near, 3 l0 and more interior.
    EXPECT_FALSE(b.interior(0.15, 0.20));
    EXPECT_FALSE(b.interior(0.15, 0.19));
    EXPECT_FALSE(b.interior(0.15, 0.18));
    EXPECT_TRUE(b.interior(0.15, 0.17));
    EXPECT_TRUE(b.interior(0.15, 0.10));
}

TEST(Misdetection, WallsAndDummiesCountAsSurrounding)
{
    Block b;
    EXPECT_TRUE(b.interior(0.01, 0.10)) << "fluid against a side wall";
    EXPECT_TRUE(b.interior(0.01, 0.01)) << "fluid in a bottom corner";
    EXPECT_TRUE(b.interior(0.15, 0.01)) << "fluid on the bottom";
    EXPECT_FALSE(b.interior(0.01, 0.20)) << "surface at a dry wall";
    Block full(nullptr, 0.3);
    EXPECT_TRUE(full.interior(0.15, 0.29)) << "fluid pressed against the roof";
}

TEST(Misdetection, AirPocketRimAndSprayAreNotInterior)
{
    // An air pocket of radius 5 l0 at (0.15, 0.1), and one particle of spray.
    const double cx = 0.15, cy = 0.1, R = 0.05;
    Block b([&](double x, double y, int type) {
        return type != mps::fluid || std::hypot(x - cx, y - cy) > R;
    });
    int rim = 0;
    for (std::size_t i = 0; i < b.P.nFluid; ++i) {
        double d = std::hypot(b.P.x[i] - cx, b.P.y[i] - cy);
        if (d < R + l0) {
            ++rim;
            EXPECT_FALSE(mps::surroundedAllRound(b.P, b.nl, i, rIn, rOut, 8)) << b.P.x[i] << " " << b.P.y[i];
        }
    }
    EXPECT_GT(rim, 20);
    EXPECT_TRUE(b.interior(cx, cy - R - 4 * l0)) << "well away from the pocket";

    // A column of spray 0.11-0.14 m above water 0.1 m deep.
    Block spray(
        [](double x, double y, int type) {
            return type != mps::fluid || y < 0.105 || (std::abs(x - 0.15) < 1e-9 && y > 0.205 && y < 0.245);
        },
        0.29);
    int drops = 0;
    for (std::size_t i = 0; i < spray.P.nFluid; ++i)
        if (spray.P.y[i] > 0.2) {
            ++drops;
            EXPECT_FALSE(mps::surroundedAllRound(spray.P, spray.nl, i, rIn, rOut, 8));
        }
    EXPECT_EQ(drops, 4);
}

TEST(Misdetection, FunctionObjectCountsFlaggedAndInterior)
{
    // The traditional detector (n* < 0.97 n0) on the resting lattice flags
    // only the surface rows: nothing interior. Then flag some interior
    // particles by hand and the count follows.
    CaseDir dir("misdetectionFO");
    CaseSpec s;
    s.l0 = l0;
    s.width = 0.3;
    s.height = 0.3;
    s.depth = 0.2;
    s.freeSurface = "numberDensity";
    s.functions = "misdetection { type surfaceMisdetection; }";
    writeCase(dir.str(), s);
    const std::string file = dir / "postProcessing/misdetection/0/misdetection.dat";
    {
        InProcessRun run(dir.str());
        mps::MpsFields& f = run.solver.fields();
        long flagged = 0;
        for (std::size_t i = 0; i < f.particles.nFluid; ++i) flagged += f.surface[i];
        auto rows = readRows(file);
        ASSERT_EQ(rows.size(), 1u);
        EXPECT_EQ(rows[0][1], double(flagged));
        EXPECT_GE(flagged, 29) << "the top row at least";
        EXPECT_EQ(rows[0][2], 0.0) << "a resting lattice has no misdetected particle";
        for (std::size_t i = 0; i < f.particles.nFluid; ++i)
            if (f.particles.y[i] < 0.095 && f.particles.x[i] > 0.105 && f.particles.x[i] < 0.195) f.surface[i] = 1;
        run.functions.front()->execute();
    }
    auto rows = readRows(file);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1][2], 9.0 * 9.0) << "x 0.11..0.19, y 0.01..0.09";
    EXPECT_NEAR(rows[1][3], rows[1][2] / rows[1][1], 1e-6);
    auto L = lines(readFile(file));
    EXPECT_EQ(L[2], "# Time flagged interior fraction");
}

TEST(Misdetection, DepthBeyondTheNeighbourListIsRefused)
{
    CaseDir dir("misdetectionDepth");
    CaseSpec s;
    s.functions = "misdetection { type surfaceMisdetection; depth 3.5; }";
    writeCase(dir.str(), s);
    try {
        QuietCout quiet;
        InProcessRun run(dir.str());
        FAIL() << "no error";
    } catch (const mps::FoamError& e) {
        EXPECT_NE(std::string(e.what()).find("depth + 1 must not exceed the largest radius"), std::string::npos)
            << e.what();
    }
}
