// Dam breaks against experiments, coarse (the tutorials carry the fine runs):
//  - tutorials/damBreak/martinMoyce2D: the n^2 = 2 column (a = 0.05715 m) at l0 = a/20:
//    surge front Z = z/a against Martin & Moyce (1952) at T = t sqrt(2g/a), and the
//    residual height at the wall H = eta/(2a) at tau = t sqrt(g/a), both RMS over
//    the experimental points the run covers (no time shift);
//  - tutorials/damBreak/lobovsky2014: H = 300 mm at l0 = 0.015 m, to t sqrt(g/H) = 3.4:
//    arrival of the surge at the right-wall sensors (3, 30, 80 mm) and the first-impact
//    peak of the 5 ms moving average, against Lobovsky et al. (2014).
// Measured figures: in each test's comment (this test's own printout). About 11 s.

#include "TestCase.hpp"
#include "functionObjects/Sampling.hpp"
#include "functionObjects/surgeFront.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace mps;

namespace {

// (x, y) rows of a validation CSV (# comments and one header line skipped).
std::vector<std::pair<double, double>> table(const std::string& file)
{
    std::ifstream in(std::string(MPS_SOURCE_DIR) + "/tutorials/damBreak/" + file);
    std::vector<std::pair<double, double>> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) { header = false; continue; }
        rows.emplace_back(std::stod(line.substr(0, line.find(','))), std::stod(line.substr(line.find(',') + 1)));
    }
    if (rows.empty()) throw std::runtime_error("no data in " + file);
    return rows;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at)
{
    std::size_t k = 1;
    while (k + 1 < x.size() && x[k] < at) ++k;
    const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + w * (y[k] - y[k - 1]);
}

// RMS of sim - experiment over the experimental points inside the simulated range.
double rmsAgainst(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<std::pair<double, double>>& exp, int& points)
{
    double se = 0;
    points = 0;
    for (auto [xe, ye] : exp) {
        if (xe < x.front() || xe > x.back()) continue;
        const double d = interpolate(x, y, xe) - ye;
        se += d * d;
        ++points;
    }
    return points ? std::sqrt(se / points) : NAN;
}

struct MartinMoyce {
    double frontRms, heightRms;
    int frontPoints, heightPoints;
};

MartinMoyce runMartinMoyce()
{
    const double a = 0.05715, l0 = a / 20, g = 9.81;
    const std::string dir = mpsTest::copyCase("damBreak/martinMoyce2D", "martinMoyce");
    mpsTest::setEntries(dir + "/system/mpsBlockParticlesDict",
                        {{"l0", mpsTest::num(l0)}, {"tank.max", "(" + mpsTest::num(std::round(0.6 / l0) * l0) + " " +
                                                              mpsTest::num(std::round(0.2 / l0) * l0) + " 0)"}});
    mpsTest::setEntries(dir + "/system/controlDict", {{"endTime", "0.25"}});
    mpsTest::generate(dir);
    std::vector<double> T{0}, Z{1}, tau, H;
    mpsTest::runCase(dir, [&](const MpsSolver& s, const Time& t) {
        T.push_back(t.value() * std::sqrt(2 * g / a));
        Z.push_back(surgeFrontPosition(s.fields(), s.parameters().reNumberDensity) / a);
        const double nMin = 0.5 * s.parameters().numberDensity.n0;
        tau.push_back(t.value() * std::sqrt(g / a));
        H.push_back(interfaceElevation(s.fields(), s.motion(), s.motion().at(t.value()), l0, l0, nMin,
                                       s.domainMin().y) / (2 * a));
    });
    MartinMoyce m;
    m.frontRms = rmsAgainst(T, Z, table("martinMoyce2D/validation/martinMoyce1952_front.csv"), m.frontPoints);
    m.heightRms = rmsAgainst(tau, H, table("martinMoyce2D/validation/martinMoyce1952_height.csv"), m.heightPoints);
    std::printf("Martin & Moyce, l0 = a/20: front RMS error %.3f (Z, %d points, T <= %.2f); residual height RMS "
                "error %.3f (H, %d points, tau <= %.2f)\n",
                m.frontRms, m.frontPoints, T.back(), m.heightRms, m.heightPoints, tau.back());
    return m;
}

struct Sensor {
    double z, arrivalSim, arrivalExp, peakSim, peakExp, tPeakSim, tPeakExp;
};

// Moving average over `width` of a signal resampled every 0.1 ms.
std::vector<double> movingAverage(const std::vector<double>& t, const std::vector<double>& p, double width,
                                  std::vector<double>& tu)
{
    const double dt = 1e-4;
    std::vector<double> pu;
    for (double s = t.front(); s <= t.back(); s += dt) {
        tu.push_back(s);
        pu.push_back(interpolate(t, p, s));
    }
    const long half = std::lround(0.5 * width / dt);
    std::vector<double> out(pu.size());
    for (std::size_t i = 0; i < pu.size(); ++i) {
        double sum = 0;
        long n = 0;
        for (long j = static_cast<long>(i) - half; j <= static_cast<long>(i) + half; ++j)
            if (j >= 0 && j < static_cast<long>(pu.size())) { sum += pu[static_cast<std::size_t>(j)]; ++n; }
        out[i] = sum / static_cast<double>(n);
    }
    return out;
}

std::vector<Sensor> runLobovsky()
{
    const double Hc = 0.3, g = 9.81, rho = 1000, l0 = 0.015, scale = std::sqrt(g / Hc), firstImpactEnd = 3.4;
    const double L = std::round(1.61 / l0) * l0;
    const std::string dir = mpsTest::copyCase("damBreak/lobovsky2014", "lobovsky");
    mpsTest::setEntries(dir + "/system/mpsBlockParticlesDict",
                        {{"l0", mpsTest::num(l0)}, {"tank.max", "(" + mpsTest::num(L) + " " + mpsTest::num(std::round(0.6 / l0) * l0) + " 0)"}});
    mpsTest::setEntries(dir + "/system/controlDict", {{"endTime", mpsTest::num(firstImpactEnd / scale)}});
    mpsTest::generate(dir);
    const double zs[] = {0.003, 0.03, 0.08};
    const char* files[] = {"lobovsky2014_H300_sensor1_z3mm.csv", "lobovsky2014_H300_sensor3_z30mm.csv",
                           "lobovsky2014_H300_sensor4_z80mm.csv"};
    std::vector<double> t;
    std::vector<std::vector<double>> p(3);
    mpsTest::runCase(dir, [&](const MpsSolver& s, const Time& tm) {
        t.push_back(tm.value() * scale);
        for (int k = 0; k < 3; ++k)
            p[k].push_back(probePressure(s.fields().particles, L, zs[k], 2.1 * l0) / (rho * g * Hc));
    });
    std::vector<Sensor> out;
    for (int k = 0; k < 3; ++k) {
        std::vector<double> tu;
        const std::vector<double> pf = movingAverage(t, p[k], 0.005 * scale, tu);
        Sensor s{zs[k], NAN, NAN, 0, 0, NAN, NAN};
        for (std::size_t i = 0; i < pf.size(); ++i) {
            if (std::isnan(s.arrivalSim) && pf[i] > 0.1) s.arrivalSim = tu[i];
            if (pf[i] > s.peakSim) { s.peakSim = pf[i]; s.tPeakSim = tu[i]; }
        }
        for (auto [te, pe] : table("lobovsky2014/validation/" + std::string(files[k]))) {
            if (te > firstImpactEnd) continue;
            if (std::isnan(s.arrivalExp) && pe > 0.1) s.arrivalExp = te;
            if (pe > s.peakExp) { s.peakExp = pe; s.tPeakExp = te; }
        }
        std::printf("Lobovsky H300, l0 = %.3f, sensor at %.0f mm: arrival t* %.3f vs %.3f; first peak %.2f at %.3f vs "
                    "%.2f at %.3f (p/(rho g H), 5 ms mean)\n",
                    l0, 1000 * s.z, s.arrivalSim, s.arrivalExp, s.peakSim, s.tPeakSim, s.peakExp, s.tPeakExp);
        out.push_back(s);
    }
    return out;
}

} // namespace

// Measured (l0 = a/20, 0.25 s): front RMS error 0.375 in Z over the 15 points
// with the corrected gradient (the default since issue 9; the paper's
// conservative gradient: 0.297), the front running ahead of the experiment;
// residual height RMS error 0.023 in H over 13 points (conservative: 0.039).
// Bounds: 0.45 and 0.06; a front that stalls or races, or a column that does
// not fall, fails.
TEST(DamBreakValidation, MartinMoyceFrontAndResidualHeight)
{
    const MartinMoyce m = runMartinMoyce();
    EXPECT_GE(m.frontPoints, 10);
    EXPECT_GE(m.heightPoints, 10);
    EXPECT_LT(m.frontRms, 0.45);
    EXPECT_LT(m.heightRms, 0.06);
}

// Measured (baseline, l0 = 0.015 m, to t* = 3.4; t* = t sqrt(g/H), p in rho g H, 5 ms mean):
//   3 mm:  arrival 2.533 vs 2.427, first peak 3.41 at 2.964 vs 2.84 at 2.450 (ratio 1.20)
//   30 mm: arrival 2.567 vs 2.524, first peak 2.80 at 2.881 vs 1.52 at 2.774 (ratio 1.84)
//   80 mm: arrival 2.675 vs 2.774, first peak 0.82 at 3.306 vs 0.54 at 3.383 (ratio 1.52)
// Asserted: arrival within 0.15 of the experiment's, first peak within a factor
// 0.5-2.5 of it. The raw probe signal is dominated by single-step spikes several
// times the peak (docs/verification.md); a tighter bound waits for the fix.
TEST(DamBreakValidation, LobovskyWallPressureArrivalAndFirstPeak)
{
    for (const Sensor& s : runLobovsky()) {
        EXPECT_NEAR(s.arrivalSim, s.arrivalExp, 0.15) << "sensor at " << 1000 * s.z << " mm";
        EXPECT_GT(s.peakSim, 0.5 * s.peakExp) << "sensor at " << 1000 * s.z << " mm";
        EXPECT_LT(s.peakSim, 2.5 * s.peakExp) << "sensor at " << 1000 * s.z << " mm";
    }
}
