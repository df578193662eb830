// Energy as a stability test: the DSME tank (0.8 x 0.5 m, h = 0.35 m,
// l0 = 0.02 m, the solver's defaults, MPS-MST-MFS) is swayed at its first
// natural frequency (A = 0.02 m, omega1 = 5.8215 rad/s) until the tank stands
// at its extreme, t_f = 8.5 pi / omega1 = 4.587 s, and then held still for
// 10 s. With nothing driving it, the water's kinetic + potential energy
// (particleStatistics, measured from the still start) must not grow: each
// 1 s mean after the stop is at most the one before it plus a noise band,
// and the last second holds less energy than the first second after the stop.
// The band, 5 % of the energy at the stop, covers the exchange between the
// sloshing mode's kinetic and potential energy that a 1 s window (about one
// period) does not average out exactly, and the packing noise of the
// particles' potential energy. Measured (this test prints it): 29.3 J/m in
// the first second after the stop, then 77.7, 64.9, 57.6, 51.7, 45.1, 40.7,
// 36.6, 31.6 and 27.3 % of it: a monotone decay, the band unused. 98 s on one
// core.

#include "SloshingTestCase.hpp"

#include <cmath>

using namespace sloshTest;

TEST(EnergyDecay, WaterLeftAloneAfterForcingLosesEnergy)
{
    const double A = 0.02, omega = 5.8215, tStop = 8.5 * M_PI / omega, endTime = tStop + 10;
    CaseDir dir("energyDecay");
    CaseSpec s;
    s.l0 = 0.02;
    s.width = 0.8;
    s.height = 0.5;
    s.depth = 0.35;
    s.roof = true;
    s.endTime = endTime;
    s.adjustTimeStep = true;
    s.deltaT = 0.0005;
    s.writeControl = "runTime";
    s.writeInterval = 5;
    s.gradient = "";  // the default
    s.functions = "stats { type particleStatistics; }";
    s.motion = "solidBodyMotionFunction tabulatedMotion;\ntabulatedMotionCoeffs { file \"constant/motionTable\"; }\n";
    writeCase(dir.str(), s);
    // The sway sampled finely enough that linear interpolation is the sine to 1e-5 m.
    std::ostringstream table;
    table.precision(10);
    table << "# time x y angle\n";
    for (double t = 0; t < tStop; t += 0.002) table << t << ' ' << A * std::sin(omega * t) << " 0 0\n";
    table << tStop << ' ' << A * std::sin(omega * tStop) << " 0 0\n" << 1000.0 << ' ' << A * std::sin(omega * tStop) << " 0 0\n";
    writeFile(dir / "constant/motionTable", table.str());

    ASSERT_EQ(runSolver(dir.str()), 0) << readFile(dir / "log.mpsSloshingFoam");
    const auto rows = readRows(dir / "postProcessing/stats/0/particleStatistics.dat");
    ASSERT_FALSE(rows.empty());
    const double e0 = rows.front().at(5) + rows.front().at(6);
    // Mean of E - E0 over [t0, t0 + 1).
    auto windowMean = [&](double t0) {
        double sum = 0;
        int n = 0;
        for (const auto& r : rows)
            if (r.at(0) >= t0 && r.at(0) < t0 + 1) {
                sum += r.at(5) + r.at(6) - e0;
                ++n;
            }
        return n ? sum / n : NAN;
    };
    const double atStop = windowMean(tStop);
    std::printf("Energy above the still start (J/m): forcing ended at t = %.3f s\n", tStop);
    ASSERT_GT(atStop, 0.1) << "the forcing put energy into the water";
    const double band = 0.05 * atStop;
    double previous = atStop;
    for (int k = 0; k < 10; ++k) {
        const double m = windowMean(tStop + k);
        std::printf("  [%.2f, %.2f) s: %.4f J/m (%.1f %% of the first second)\n", tStop + k, tStop + k + 1, m,
                    100 * m / atStop);
        EXPECT_LE(m, previous + band) << "energy grew in the second starting at t = " << tStop + k;
        previous = m;
    }
    EXPECT_LT(windowMean(endTime - 1), atStop) << "the energy did not decay";
}
