// Wave gauges (interfaceHeight): a still tank reads the fill height h within
// l0/2, a tilted surface is followed, in the tank frame when the tank is
// turned, and the file is postProcessing/<name>/<t0>/height.dat.

#include "SloshingTestCase.hpp"
#include "functionObjects/Sampling.hpp"
#include "mpsOperators/Operators.hpp"

#include <cmath>
#include <cstdio>

using namespace sloshTest;

namespace {

const double l0 = 0.01;

// A 0.4 m open tank, l0 = 0.01, water to 0.305 m: the top particles sit at
// 0.30 and stand for cells up to 0.305.
CaseSpec stillTank()
{
    CaseSpec s;
    s.l0 = l0;
    s.width = 0.4;
    s.height = 0.4;
    s.depth = 0.305;
    s.roof = false;
    return s;
}

const char* gauges = "gauges { type interfaceHeight; locations ((0.01 0 0) (0.2 0 0) (0.39 0 0)); }";

// Surface of the tilted water: y = 0.2 + slope (x - 0.2).
const double slope = 0.25;
double tilted(double x) { return 0.2 + slope * (x - 0.2); }

// The tilted water as fields the gauge sampling reads, with n* computed.
mps::MpsFields tiltedFields()
{
    CaseSpec s = stillTank();
    mps::Particles P = generate(s).particles;
    filterParticles(P, [](double x, double y, int type) { return type != mps::fluid || y <= tilted(x) + 1e-9; });
    mps::MpsFields f;
    f.particles = P;
    f.neighbours.build(P.x, P.y, P.nUnknowns(), 2.1 * l0);
    f.n.assign(P.nUnknowns(), 0);
    mps::numberDensity(P.x, P.y, f.neighbours, P.nUnknowns(), 2.1 * l0, f.n);
    return f;
}

double n0() { return mps::latticeConstants(l0, 2.1 * l0).n0; }

std::unique_ptr<mps::MotionModel> tableMotion(const CaseDir& dir, const std::string& row)
{
    writeFile(dir / "constant/t.dat", "0 " + row + "\n100 " + row + "\n");
    writeFile(dir / "constant/motionProperties", "solidBodyMotionFunction tabulatedMotion;\n"
                                                 "tabulatedMotionCoeffs { file \"constant/t.dat\"; origin (0.2 0 0); }\n");
    return mps::MotionModel::New(dir.str());
}

} // namespace

TEST(InterfaceHeight, StillTankReadsFillHeight)
{
    CaseDir dir("stillGauge");
    CaseSpec s = stillTank();
    s.functions = gauges;
    s.endTime = 0.3;
    s.adjustTimeStep = true;
    s.deltaT = 0.0005;
    writeCase(dir.str(), s);
    ASSERT_EQ(runSolver(dir.str()), 0) << readFile(dir / "log.mpsSloshingFoam");
    const std::string file = dir / "postProcessing/gauges/0/height.dat";
    auto L = lines(readFile(file));
    ASSERT_GE(L.size(), 5u);
    EXPECT_EQ(L[0], "# Location 0 (0.01 0 0)");
    EXPECT_EQ(L[2], "# Location 2 (0.39 0 0)");
    EXPECT_EQ(L[3], "# Time h0 h1 h2");
    // The lattice reads h exactly; in the run the particles jitter and water
    // creeps at the walls, so the gauges are averaged over the run and must
    // stay within 2 l0 at every step.
    auto rows = readRows(file);
    ASSERT_GT(rows.size(), 100u);
    for (int k = 1; k <= 3; ++k) {
        EXPECT_NEAR(rows.front()[k], 0.305, 1e-9) << "initial lattice, gauge " << k - 1;
        double sum = 0, worst = 0;
        for (const auto& r : rows) {
            sum += r[k];
            worst = std::max(worst, std::abs(r[k] - 0.305));
        }
        const double mean = sum / double(rows.size());
        std::printf("gauge %d: mean %.4f m, largest excursion %.4f m (h = 0.305 m, l0 = 0.01 m)\n", k - 1, mean, worst);
        EXPECT_NEAR(mean, 0.305, 0.5 * l0) << "gauge " << k - 1;
        EXPECT_LT(worst, 2 * l0) << "gauge " << k - 1;
    }
}

TEST(InterfaceHeight, TiltedSurfaceIsFollowed)
{
    // The gauge takes the highest particle within ±l0 of its x, so on a slope
    // it may read up to slope·l0 high besides the l0/2 of the lattice.
    mps::MpsFields f = tiltedFields();
    CaseDir dir("tiltedGauge");
    auto none = mps::MotionModel::New(dir.str());
    for (double x : {0.05, 0.1, 0.2, 0.3, 0.35}) {
        double h = mps::interfaceElevation(f, *none, none->at(0), x, l0, 0.5 * n0(), 0.0);
        EXPECT_NEAR(h, tilted(x), (0.5 + slope) * l0) << "gauge at x = " << x;
    }
    // The two side gauges see the tilt.
    EXPECT_GT(mps::interfaceElevation(f, *none, none->at(0), 0.35, l0, 0.5 * n0(), 0.0) -
                  mps::interfaceElevation(f, *none, none->at(0), 0.05, l0, 0.5 * n0(), 0.0),
              0.8 * slope * 0.3);
}

TEST(InterfaceHeight, GaugesWorkInTheTankFrame)
{
    // The same water in a tank turned by 10° and shifted by 3 cm: the world
    // positions change, the tank-frame heights do not.
    mps::MpsFields f = tiltedFields();
    CaseDir dir0("frameRest"), dir("frameTurned");
    auto rest = tableMotion(dir0, "0 0 0");
    auto turned = tableMotion(dir, "0.03 0 10");
    mps::MpsFields g = f;
    mps::RigidMotion state = turned->at(0.5);
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        double u, v;
        turned->place(state, f.particles.x[i], f.particles.y[i], g.particles.x[i], g.particles.y[i], u, v);
    }
    // Gauges off the ±l0 window's lattice ties, which round-off would decide.
    for (double x : {0.055, 0.205, 0.355}) {
        double h0 = mps::interfaceElevation(f, *rest, rest->at(0.5), x, l0, 0.5 * n0(), 0.0);
        double h = mps::interfaceElevation(g, *turned, state, x, l0, 0.5 * n0(), 0.0);
        EXPECT_NEAR(h, h0, 1e-12) << "gauge at x = " << x;
        EXPECT_NEAR(h, tilted(x), (0.5 + slope) * l0);
    }
}

TEST(InterfaceHeight, SprayDoesNotCount)
{
    // A lone particle above the water has n* far below 0.5 n0.
    mps::MpsFields f = tiltedFields();
    mps::Particles& P = f.particles;
    CaseDir dir("sprayGauge");
    auto none = mps::MotionModel::New(dir.str());
    const double before = mps::interfaceElevation(f, *none, none->at(0), 0.2, l0, 0.5 * n0(), 0.0);
    P.x[0] = 0.2;
    P.y[0] = 0.38;
    f.neighbours.build(P.x, P.y, P.nUnknowns(), 2.1 * l0);
    mps::numberDensity(P.x, P.y, f.neighbours, P.nUnknowns(), 2.1 * l0, f.n);
    EXPECT_NEAR(mps::interfaceElevation(f, *none, none->at(0), 0.2, l0, 0.5 * n0(), 0.0), before, 1e-12);
}

TEST(InterfaceHeight, ConfigurationErrors)
{
    CaseDir dir("gaugeErrors");
    CaseSpec s = stillTank();
    writeCase(dir.str(), s);
    auto expectError = [&](const std::string& functions, const std::string& what) {
        expectFunctionObjectError(dir.str(), s, functions, what);
    };
    expectError("g { type interfaceHeight; locations (); }", "give at least one location");
    expectError("g { type interfaceHeight; locations ((0.1 0 0)); minDensity 1.5; }", "minDensity must be in [0, 1)");
    expectError("g { type interfaceHeight; }", "Keyword 'locations' is undefined");
}
