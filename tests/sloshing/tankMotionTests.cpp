// The tank moves as the law says: a few solver steps in-process on a small
// case, comparing every wall and dummy particle with X(t), θ(t) applied to
// its rest position, and its velocity with Ẋ(t) + ω × r, computed here
// independently of the motion classes.

#include "SloshingTestCase.hpp"

#include <cmath>

using namespace sloshTest;

namespace {

struct Expected {
    double x, y, u, v;
};
using Law = std::function<Expected(double t, double x0, double y0)>;

// Runs `steps` steps of a 0.2 m tank with `motionText` and checks the boundary after each.
void checkBoundaryFollows(const std::string& name, const std::string& motionText, const Law& law, int steps,
                          const std::string& extraFile = "", const std::string& extraText = "")
{
    CaseDir dir(name);
    CaseSpec spec;
    spec.motion = motionText;
    spec.endTime = 1;
    writeCase(dir.str(), spec);
    if (!extraFile.empty()) writeFile(dir / extraFile, extraText);
    InProcessRun run(dir.str());
    const mps::Particles& P = run.solver.fields().particles;
    ASSERT_GT(P.nWall, 0u);
    ASSERT_GT(P.nDummy, 0u);
    const std::vector<double> x0(P.x.begin() + P.nFluid, P.x.end()), y0(P.y.begin() + P.nFluid, P.y.end());
    ASSERT_TRUE(run.solver.motionActive());
    for (int k = 0; k < steps; ++k) {
        ASSERT_TRUE(run.step());
        const double t = run.time.value();
        double worst = 0, worstU = 0;
        for (std::size_t i = P.nFluid; i < P.size(); ++i) {
            Expected e = law(t, x0[i - P.nFluid], y0[i - P.nFluid]);
            worst = std::max({worst, std::abs(P.x[i] - e.x), std::abs(P.y[i] - e.y)});
            worstU = std::max({worstU, std::abs(P.u[i] - e.u), std::abs(P.v[i] - e.v)});
        }
        EXPECT_LT(worst, 1e-12) << "boundary position off the law at t = " << t;
        EXPECT_LT(worstU, 1e-12) << "boundary velocity off the law at t = " << t;
    }
}

} // namespace

TEST(TankMotion, SwayMovesWallsAndDummiesBySinusoid)
{
    const double ax = 0.02, ay = 0.005, w = 5.8215;
    checkBoundaryFollows(
        "sway",
        "solidBodyMotionFunction oscillatingLinearMotion;\n"
        "oscillatingLinearMotionCoeffs { amplitude (0.02 0.005 0); omega 5.8215; }\n",
        [&](double t, double x0, double y0) {
            return Expected{x0 + ax * std::sin(w * t), y0 + ay * std::sin(w * t), ax * w * std::cos(w * t),
                            ay * w * std::cos(w * t)};
        },
        20);
}

TEST(TankMotion, RollTurnsTheTankAboutItsOrigin)
{
    const double a = 3 * M_PI / 180, w = 4, ox = 0.1, oy = 0.05;
    checkBoundaryFollows(
        "roll",
        "solidBodyMotionFunction oscillatingRotatingMotion;\n"
        "oscillatingRotatingMotionCoeffs { origin (0.1 0.05 0); amplitude (0 0 3); omega 4; }\n",
        [&](double t, double x0, double y0) {
            double th = a * std::sin(w * t), om = a * w * std::cos(w * t);
            double rx = std::cos(th) * (x0 - ox) - std::sin(th) * (y0 - oy);
            double ry = std::sin(th) * (x0 - ox) + std::cos(th) * (y0 - oy);
            return Expected{ox + rx, oy + ry, -om * ry, om * rx};
        },
        20);
}

TEST(TankMotion, TableDrivesTheTankPiecewiseLinearly)
{
    // x: 0 → 0.004 over 10.5 ms, then back to -0.002 by 30 ms; angle 0 → 1° → 0.
    // (The kink is off the step times, so the slope on either side is unambiguous.)
    const double tk = 0.0105, te = 0.03;
    auto interp = [&](double t, double a0, double a1, double a2) {
        return t <= tk ? a0 + (a1 - a0) * t / tk : a1 + (a2 - a1) * (t - tk) / (te - tk);
    };
    auto slope = [&](double t, double a0, double a1, double a2) { return t < tk ? (a1 - a0) / tk : (a2 - a1) / (te - tk); };
    const double d2r = M_PI / 180, ox = 0.1, oy = 0;
    checkBoundaryFollows(
        "table",
        "solidBodyMotionFunction tabulatedMotion;\n"
        "tabulatedMotionCoeffs { file \"constant/motion.dat\"; origin (0.1 0 0); }\n",
        [&](double t, double x0, double y0) {
            double X = interp(t, 0, 0.004, -0.002), U = slope(t, 0, 0.004, -0.002);
            double th = d2r * interp(t, 0, 1, 0), om = d2r * slope(t, 0, 1, 0);
            double rx = std::cos(th) * (x0 - ox) - std::sin(th) * (y0 - oy);
            double ry = std::sin(th) * (x0 - ox) + std::cos(th) * (y0 - oy);
            return Expected{ox + X + rx, oy + ry, U - om * ry, om * rx};
        },
        25, "constant/motion.dat", "# t x y angle\n0 0 0 0\n0.0105 0.004 0 1\n0.03 -0.002 0 0\n");
}

TEST(TankMotion, FixedTankDoesNotMove)
{
    CaseDir dir("fixed");
    CaseSpec spec;
    writeCase(dir.str(), spec);
    InProcessRun run(dir.str());
    const mps::Particles& P = run.solver.fields().particles;
    const std::vector<double> x0(P.x), y0(P.y);
    EXPECT_FALSE(run.solver.motionActive());
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(run.step());
    for (std::size_t i = P.nFluid; i < P.size(); ++i) {
        EXPECT_EQ(P.x[i], x0[i]);
        EXPECT_EQ(P.y[i], y0[i]);
        EXPECT_EQ(P.u[i], 0.0);
    }
}

TEST(TankMotion, ExecutableWritesTheMovedTank)
{
    // The written time folder holds the boundary where the law puts it.
    CaseDir dir("swayExe");
    CaseSpec spec;
    spec.endTime = 0.01;
    spec.motion = "solidBodyMotionFunction oscillatingLinearMotion;\n"
                  "oscillatingLinearMotionCoeffs { amplitude (0.02 0 0); omega 5.8215; }\n";
    writeCase(dir.str(), spec);
    ASSERT_EQ(runSolver(dir.str()), 0) << readFile(dir / "log.mpsSloshingFoam");
    std::vector<double> x0, y0, x, y, u, v;
    mps::readVectorField(dir / "0/positions", x0, y0);
    mps::readVectorField(dir / "0.01/positions", x, y);
    mps::readVectorField(dir / "0.01/U", u, v);
    auto type = mps::readLabelField(dir / "0/particleType");
    const double X = 0.02 * std::sin(5.8215 * 0.01), U = 0.02 * 5.8215 * std::cos(5.8215 * 0.01);
    for (std::size_t i = 0; i < type.size(); ++i) {
        if (type[i] == mps::fluid) continue;
        EXPECT_NEAR(x[i], x0[i] + X, 1e-7);
        EXPECT_NEAR(y[i], y0[i], 1e-7);
        EXPECT_NEAR(u[i], U, 1e-6);
    }
    EXPECT_NE(readFile(dir / "log.mpsSloshingFoam").find("tank motion, oscillatingLinearMotion"), std::string::npos);
}

TEST(TankMotion, SwayFurtherThanOneSpacingKeepsTheFluidInTheTank)
{
    // The domain safety limit must hold in the tank frame: swaying 3 l0 to
    // the right carries the fluid at the right wall past the tank's rest
    // position, which is no reason to stop.
    CaseDir dir("swayFar");
    CaseSpec spec;
    spec.l0 = 0.01;
    spec.endTime = 0.2;
    spec.deltaT = 0.0005;
    spec.motion = "solidBodyMotionFunction oscillatingLinearMotion;\n"
                  "oscillatingLinearMotionCoeffs { amplitude (0.03 0 0); omega 10; }\n";
    writeCase(dir.str(), spec);
    InProcessRun run(dir.str());
    try {
        while (run.step()) {
        }
    } catch (const mps::FoamError& e) {
        FAIL() << "at t = " << run.time.value() << ": " << e.what();
    }
    EXPECT_NEAR(run.time.value(), 0.2, 1e-9);
}
