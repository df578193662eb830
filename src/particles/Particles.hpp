#pragma once
// Particle storage as flat arrays (structure of arrays). Order is fixed by
// type: fluid [0, nFluid), then wall, then dummy, so the pressure unknowns
// (fluid and wall) are the leading block and need no index map.

#include <cstddef>
#include <vector>

namespace mps {

enum ParticleType : int { fluid = 0, wall = 1, dummy = 2 };

struct Particles {
    std::vector<double> x, y;   // position
    std::vector<double> u, v;   // velocity
    std::vector<double> p;      // pressure
    std::vector<int> type;
    std::size_t nFluid = 0, nWall = 0, nDummy = 0;

    std::size_t size() const { return x.size(); }
    std::size_t nUnknowns() const { return nFluid + nWall; }
    void resize(std::size_t n)
    {
        x.resize(n); y.resize(n); u.resize(n); v.resize(n); p.resize(n); type.resize(n);
    }
    // Counts types and checks the fluid-wall-dummy order; throws otherwise.
    void countTypes();
};

} // namespace mps
