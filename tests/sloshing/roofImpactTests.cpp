// A violent case: a flat slab of water thrown against the roof of a closed
// tank (0.2 x 0.1 m, l0 = 4 mm, water 0.06 m deep across the whole width,
// given v0 upwards, zero pressure in flight). The slab cannot escape
// sideways, so all of it must stop at the roof within a few steps, then fall
// back. With the solver's defaults (corrected gradient; maxAccelerationCo
// 0.25, applied to the mixed source) every method of Table 1 must reach
// endTime at every impact speed 0.5 ... 4 m/s with the fluid speed and
// pressure bounded:
//   speed    <= 2 sqrt(2 g H + v0^2)     (twice the fastest gravity and the
//                                          throw could give the water)
//   pressure <= 2 rho c v0, c = 1/sqrt(rho kappa)   (twice the water-hammer
//              pressure of the PPE's quasi-compressibility kappa = 1e-8 /Pa,
//              c = 316 m/s: a flat impact of a compressible slab)
// Before the fix (conservative gradient, Courant step only) the slab threw
// particles off at 14-260 m/s and the run stopped at every speed from 1 m/s
// (docs/stability.md: the root cause, and the table of this scene).
// Measured here, m/s at v0 = 0.5/1/1.5/2/3/4 (bounds 2.97 3.44 4.10 4.88 6.62 8.48):
//   MPS-MST-MFS 0.83 1.25 2.60 3.56 5.08 6.70
//   MPS-MST     0.74 1.13 2.10 3.21 4.73 5.46
//   traditional 0.50 1.00 1.86 2.27 3.00 4.00

#include "SloshingTestCase.hpp"

#include <cmath>

using namespace sloshTest;

namespace {

struct Method {
    const char* name;
    const char* source;
    const char* surface;
};

const Method methods[] = {
    {"MPS-MST-MFS", "mixed", "surfaceVector"},
    {"MPS-MST", "mixed", "numberDensity"},
    {"traditional", "numberDensity", "numberDensity"},
};

void writeSlabCase(const CaseDir& dir, const Method& m, double v0)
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
    s.source = m.source;
    s.freeSurface = m.surface;
    s.gradient = "";  // the default
    s.functions = "stats { type particleStatistics; }";
    writeDictionaries(dir.str(), s);
    mps::BlockParticles bp = generate(s);
    for (std::size_t i = 0; i < bp.particles.nFluid; ++i) {
        bp.particles.v[i] = v0;
        bp.particles.p[i] = 0;
    }
    writeParticles(dir.str(), bp);
}

} // namespace

TEST(RoofImpact, SlabThrownAtTheRoofReachesEndTimeWithBoundedSpeedAndPressure)
{
    const double g = 9.81, H = 0.1, rho = 1000, kappa = 1e-8, c = 1 / std::sqrt(rho * kappa);
    for (const Method& m : methods)
        for (double v0 : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0}) {
            CaseDir dir(std::string("roofImpact_") + m.name + "_v" + std::to_string(int(v0 * 10)));
            writeSlabCase(dir, m, v0);
            const int status = runSolver(dir.str());
            const std::string log = readFile(dir / "log.mpsSloshingFoam");
            ASSERT_EQ(status, 0) << m.name << " v0 " << v0 << ": the slam stopped the run:\n"
                                 << log.substr(log.size() > 1500 ? log.size() - 1500 : 0);
            // The final time (within half a step of endTime, as OpenFOAM ends) is written.
            std::string last;
            double tLast = -1;
            for (const auto& e : fs::directory_iterator(dir.str())) {
                const std::string n = e.path().filename().string();
                if (e.is_directory() && std::isdigit(static_cast<unsigned char>(n[0])) && std::stod(n) > tLast) {
                    tLast = std::stod(n);
                    last = n;
                }
            }
            EXPECT_GT(tLast, 0.099) << "the final time was not written";
            EXPECT_TRUE(fs::exists(dir / (last + "/p"))) << last;
            double uMax = 0, pMax = 0;
            for (const auto& r : readRows(dir / "postProcessing/stats/0/particleStatistics.dat")) {
                uMax = std::max(uMax, r.at(1));
                pMax = std::max(pMax, r.at(2));
            }
            const double uBound = 2 * std::sqrt(2 * g * H + v0 * v0), pBound = 2 * rho * c * v0;
            std::printf("%-12s v0 %.1f m/s: max speed %.2f m/s (bound %.2f), max p %.0f kPa (bound %.0f)\n", m.name,
                        v0, uMax, uBound, pMax / 1000, pBound / 1000);
            EXPECT_LE(uMax, uBound) << m.name << " v0 " << v0;
            EXPECT_LE(pMax, pBound) << m.name << " v0 " << v0;
            EXPECT_GE(uMax, v0 * 0.9) << "the slab was thrown";
        }
}
