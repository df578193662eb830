#pragma once
// The one neighbour loop of the code: every operator, model and function
// object that sums over the neighbours of a particle goes through forEachPair,
// so the radius test, the index order and the coincident-pair rule are
// written once.

#include "Kernel.hpp"
#include "particles/NeighbourList.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace mps {

// One pair (i, j) within re: r_ij = r_j - r_i.
struct Pair {
    std::size_t j;
    double dx, dy, r2;
    double r() const { return std::sqrt(r2); }
    // Closer than kernelGuardFraction re: the pair has no usable direction,
    // so directional operators skip it; densities still count it (capped W).
    bool coincident(double re) const
    {
        const double g = kernelGuardFraction * re;
        return r2 < g * g;
    }
};

constexpr std::size_t allNeighbours = std::numeric_limits<std::size_t>::max();

// Whether stop(pair) holds for a neighbour j < jEnd of i within re; the
// loop ends at the first that does.
template<class Stop>
inline bool anyPair(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                    std::size_t i, double re, Stop&& stop, std::size_t jEnd = allNeighbours)
{
    const double re2 = re * re, xi = x[i], yi = y[i];
    const NeighbourList::Row row = nl.row(i, re);
    for (const int* it = row.first; it != row.last; ++it) {
        const auto j = static_cast<std::size_t>(*it);
        if (j >= jEnd) break;
        const double dx = x[j] - xi, dy = y[j] - yi, r2 = dx * dx + dy * dy;
        if (r2 < re2 && stop(Pair{j, dx, dy, r2})) return true;
    }
    return false;
}

// Calls visit(pair) for every neighbour j < jEnd of particle i within re.
// Rows of the list are sorted by index, so jEnd cuts a type off the end
// (fluid < wall < dummy).
template<class Visit>
inline void forEachPair(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                        std::size_t i, double re, Visit&& visit, std::size_t jEnd = allNeighbours)
{
    anyPair(x, y, nl, i, re, [&](const Pair& p) {
        visit(p);
        return false;
    }, jEnd);
}

} // namespace mps
