#include "StartChecks.hpp"
#include "dictionary/FoamError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mps {

const char* const regenerateFix =
    "Remove the old time folders (foamListTimes -rm, or the case's Allclean) or regenerate the case with "
    "mpsBlockParticles.";

namespace {

std::string str(double v)
{
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

} // namespace

void requireFinite(const std::string& file, const std::vector<double>& x, const std::vector<double>* y)
{
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (std::isfinite(x[i]) && (!y || std::isfinite((*y)[i]))) continue;
        std::string value = y ? "(" + str(x[i]) + " " + str((*y)[i]) + " 0)" : str(x[i]);
        throw FoamError(file + ": entry " + std::to_string(i) + " is " + value +
                        ": not finite. Regenerate with mpsBlockParticles or fix the value.");
    }
}

void requireParticleTypes(const std::string& file, const std::vector<int>& type)
{
    const char* names[] = {"fluid", "wall", "dummy"};
    int last = 0;
    for (std::size_t i = 0; i < type.size(); ++i) {
        const int t = type[i];
        if (t < 0 || t > 2)
            throw FoamError(file + ": entry " + std::to_string(i) + " is " + std::to_string(t) +
                            ": valid particle types are 0 (fluid), 1 (wall), 2 (dummy). Regenerate with "
                            "mpsBlockParticles or fix the value.");
        if (t < last)
            throw FoamError(file + ": entry " + std::to_string(i) + " is " + std::to_string(t) + " (" + names[t] +
                            ") after a " + names[last] + " particle: the particles must be ordered fluid, wall, "
                            "dummy. Regenerate with mpsBlockParticles.");
        last = t;
    }
}

void requireLayout(const std::string& file, const LayoutCounts& expected, long n, long nFluid, long nWall, long nDummy)
{
    if (!expected.given()) return;
    if (n == expected.total() && nFluid == expected.fluid && nWall == expected.wall && nDummy == expected.dummy) return;
    throw FoamError(file + " has " + std::to_string(n) + " particles (" + std::to_string(nFluid) + " fluid, " +
                    std::to_string(nWall) + " wall, " + std::to_string(nDummy) +
                    " dummy) but constant/particleProperties was written for " + std::to_string(expected.total()) +
                    " (" + std::to_string(expected.fluid) + " fluid, " + std::to_string(expected.wall) + " wall, " +
                    std::to_string(expected.dummy) + " dummy)\n  " + regenerateFix);
}

void requireWallSpacing(const std::string& file, const std::vector<double>& x, const std::vector<double>& y,
                        std::size_t firstWall, std::size_t nWall, double l0)
{
    if (nWall < 2) return;
    // The nearest neighbour of a few wall particles: O(samples × nWall), no search structure.
    const std::size_t samples = std::min<std::size_t>(nWall, 64);
    double d2 = std::numeric_limits<double>::max();
    for (std::size_t s = 0; s < samples; ++s) {
        const std::size_t i = firstWall + s * nWall / samples;
        for (std::size_t j = firstWall; j < firstWall + nWall; ++j) {
            if (j == i) continue;
            const double dx = x[j] - x[i], dy = y[j] - y[i];
            d2 = std::min(d2, dx * dx + dy * dy);
        }
    }
    const double d = std::sqrt(d2);
    if (d > 0.5 * l0 && d < 1.5 * l0) return;
    throw FoamError(file + ": the wall particles are " + str(d) + " m apart, but constant/particleProperties gives l0 = " +
                    str(l0) + " m: the fields were written for another l0\n  " + regenerateFix);
}

} // namespace mps
