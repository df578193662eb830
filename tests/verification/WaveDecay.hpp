#pragma once
// A free-decay run of a tutorial under tutorials/verification, in-process, and
// the period and logarithmic decrement of its modal wall-elevation signal (the
// same measures as tutorials/verification/scripts/waveDecay.py, without its fit).

#include "TestCase.hpp"  // copyCase, setEntries, generate, runCase

#include "functionObjects/Sampling.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace mpsTest {

struct DecaySetup {
    std::string tutorial;   // e.g. "verification/freeDecay"
    double l0, endTime, depth, amplitude;
    int mode;
    double length = 0.8, height = 0.5, gaugeFromWall = 1;  // gauge distance in l0
    // Entries set in system/mpsSchemes over the tutorial's (e.g. the gradient model).
    std::vector<std::pair<std::string, std::string>> schemes = {};
    // Entries set in system/mpsSolution over the tutorial's (e.g. MPS.surfacePressure).
    std::vector<std::pair<std::string, std::string>> solution = {};
};

struct DecayRun {
    std::vector<double> t, s;         // time, modal signal (m)
    std::size_t fluidStart = 0, fluidEnd = 0, fluidOutside = 0;
    double levelStart = 0, levelEnd = 0;  // mean of the two wall gauges (m): the still level
    // Free-surface fluid particles summed over the steps, and those of them
    // carrying pressure (p > 0: a ghost-surface row that was solved for).
    std::size_t surfaceCount = 0, surfaceWithPressure = 0;
    double surfaceWithPressureFraction() const
    {
        return surfaceCount ? static_cast<double>(surfaceWithPressure) / static_cast<double>(surfaceCount) : 0.0;
    }
};

inline double linearOmega(double L, double h, int mode, double g = 9.81)
{
    const double k = mode * M_PI / L;
    return std::sqrt(g * k * std::tanh(k * h));
}

// Mode 1: (eta_left - eta_right)/2; mode 2: ((eta_left + eta_right)/2 - eta_centre)/2.
inline DecayRun runDecay(const DecaySetup& c)
{
    const std::string dir = copyCase(c.tutorial, "decay" + std::to_string(c.mode) + (c.schemes.empty() ? "" : "s") +
                                                     (c.solution.empty() ? "" : "m"));
    const double L = std::round(c.length / c.l0) * c.l0, H = std::round(c.height / c.l0) * c.l0;
    setEntries(dir + "/system/mpsBlockParticlesDict",
               {{"l0", num(c.l0)}, {"tank.max", "(" + num(L) + " " + num(H) + " 0)"},
                {"fluid.water.max", "(" + num(L) + " " + num(c.depth) + " 0)"},
                {"fluid.water.surfaceElevation.amplitude", num(c.amplitude)},
                {"fluid.water.surfaceElevation.mode", std::to_string(c.mode)}});
    setEntries(dir + "/system/controlDict", {{"endTime", num(c.endTime)}});
    if (!c.schemes.empty()) setEntries(dir + "/system/mpsSchemes", c.schemes);
    if (!c.solution.empty()) setEntries(dir + "/system/mpsSolution", c.solution);
    generate(dir);
    const double xl = c.gaugeFromWall * c.l0, xr = L - xl, xc = 0.5 * L;
    DecayRun r;
    bool first = true;
    runCase(dir, [&](const mps::MpsSolver& s, const mps::Time& t) {
        const mps::MpsFields& f = s.fields();
        const mps::RigidMotion state = s.motion().at(t.value());
        const double nMin = 0.5 * s.parameters().numberDensity.n0, bottom = s.domainMin().y;
        auto eta = [&](double x) { return mps::interfaceElevation(f, s.motion(), state, x, c.l0, nMin, bottom); };
        const double el = eta(xl), er = eta(xr);
        const double ec = c.mode == 2 ? eta(xc) : 0.0;
        r.t.push_back(t.value());
        r.s.push_back(c.mode == 1 ? 0.5 * (el - er) : 0.5 * (0.5 * (el + er) - ec));
        const double level = 0.5 * (el + er);
        if (first) { r.levelStart = level; r.fluidStart = f.particles.nFluid; first = false; }
        for (std::size_t i = 0; i < f.particles.nFluid; ++i) {
            if (!f.surface[i]) continue;
            ++r.surfaceCount;
            if (f.particles.p[i] > 0) ++r.surfaceWithPressure;
        }
        r.levelEnd = level;
        if (t.running()) return;
        r.fluidEnd = f.particles.nFluid;
        for (std::size_t i = 0; i < f.particles.nFluid; ++i)
            if (f.particles.x[i] < 0 || f.particles.x[i] > L || f.particles.y[i] < 0 || f.particles.y[i] > H)
                ++r.fluidOutside;
    });
    return r;
}

struct DecayFigures {
    int crossings = 0;
    double period = NAN, zeta = NAN, firstPeak = NAN, lastPeak = NAN;
    int peaks = 0;
};

inline double slope(const std::vector<double>& y)
{
    const double n = static_cast<double>(y.size()), mx = (n - 1) / 2;
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        sxy += (static_cast<double>(i) - mx) * (y[i] - my);
        sxx += (static_cast<double>(i) - mx) * (static_cast<double>(i) - mx);
    }
    return sxy / sxx;
}

// Resampled every T0/200, mean removed, smoothed over 9 samples (the gauges jump
// by single steps); zero crossings closer than T0/8 are noise and dropped in
// pairs; the period is twice the crossing spacing (least squares), the damping
// ratio the log decrement of the half-period peaks between whole crossings.
inline DecayFigures analyseDecay(const DecayRun& r, double omega0)
{
    const double T0 = 2 * M_PI / omega0, dt = T0 / 200;
    std::vector<double> tu, su;
    std::size_t k = 0;
    for (double t = r.t.front(); t <= r.t.back(); t += dt) {
        while (k + 1 < r.t.size() && r.t[k + 1] < t) ++k;
        const std::size_t k1 = std::min(k + 1, r.t.size() - 1);
        const double w = r.t[k1] > r.t[k] ? (t - r.t[k]) / (r.t[k1] - r.t[k]) : 0.0;
        tu.push_back(t);
        su.push_back(r.s[k] + std::clamp(w, 0.0, 1.0) * (r.s[k1] - r.s[k]));
    }
    const double mean = std::accumulate(su.begin(), su.end(), 0.0) / static_cast<double>(su.size());
    std::vector<double> sm(su.size());
    for (std::size_t i = 0; i < su.size(); ++i) {
        double sum = 0;
        int n = 0;
        for (long j = static_cast<long>(i) - 4; j <= static_cast<long>(i) + 4; ++j)
            if (j >= 0 && j < static_cast<long>(su.size())) { sum += su[static_cast<std::size_t>(j)]; ++n; }
        sm[i] = sum / n - mean;
    }
    std::vector<double> tc;
    std::vector<std::size_t> ic;
    for (std::size_t i = 0; i + 1 < sm.size(); ++i) {
        if (!(sm[i] * sm[i + 1] < 0)) continue;
        const double x = tu[i] - sm[i] * (tu[i + 1] - tu[i]) / (sm[i + 1] - sm[i]);
        if (!tc.empty() && x - tc.back() < T0 / 8) { tc.pop_back(); ic.pop_back(); continue; }
        tc.push_back(x);
        ic.push_back(i);
    }
    DecayFigures fig;
    fig.crossings = static_cast<int>(tc.size());
    if (tc.size() >= 3) fig.period = 2 * slope(tc);
    std::vector<double> logPeak;
    for (std::size_t c = 0; c + 1 < ic.size(); ++c) {
        double best = 0;
        for (std::size_t i = ic[c] + 1; i <= ic[c + 1]; ++i) best = std::max(best, std::abs(sm[i]));
        logPeak.push_back(std::log(best));
    }
    fig.peaks = static_cast<int>(logPeak.size());
    if (logPeak.size() >= 3) {
        const double delta = -2 * slope(logPeak);
        fig.zeta = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
    }
    if (!logPeak.empty()) { fig.firstPeak = std::exp(logPeak.front()); fig.lastPeak = std::exp(logPeak.back()); }
    return fig;
}

struct DecayMeasured {
    DecayRun run;
    DecayFigures fig;
    double T;  // linear theory
};

// Runs the case and prints its figures against linear theory.
inline DecayMeasured measureDecay(const char* name, const DecaySetup& c)
{
    DecayMeasured r;
    r.run = runDecay(c);
    const double omega = linearOmega(c.length, c.depth, c.mode);
    r.T = 2 * M_PI / omega;
    r.fig = analyseDecay(r.run, omega);
    std::printf("%s mode %d, h %.3f m, l0 %.3f: period %.4f s vs linear theory %.4f s (%+.1f %%), damping ratio "
                "%.4f (log decrement of %d half-period peaks, %.1f mm -> %.1f mm), %d zero crossings; still level "
                "%.4f -> %.4f m; fluid %zu -> %zu, %zu outside the tank; %.1f %% of the surface carries pressure\n",
                name, c.mode, c.depth, c.l0, r.fig.period, r.T, 100 * (r.fig.period / r.T - 1), r.fig.zeta, r.fig.peaks,
                1000 * r.fig.firstPeak, 1000 * r.fig.lastPeak, r.fig.crossings, r.run.levelStart, r.run.levelEnd,
                r.run.fluidStart, r.run.fluidEnd, r.run.fluidOutside, 100 * r.run.surfaceWithPressureFraction());
    return r;
}

} // namespace mpsTest
