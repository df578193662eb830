#pragma once
// Particle storage as flat arrays (structure of arrays). Order is fixed by
// type: fluid [0, nFluid), then wall, then dummy, so the pressure unknowns
// (fluid and wall) are the leading block and need no index map. Within the
// fluid block the order is free: the solver keeps it in cell order
// (CellOrder.hpp), and `id` says which particle of the start folder each
// slot holds; time folders are written in id order.

#include <cstddef>
#include <vector>

namespace mps {

enum ParticleType : int { fluid = 0, wall = 1, dummy = 2 };

struct Particles {
    std::vector<double> x, y;   // position
    std::vector<double> u, v;   // velocity
    std::vector<double> p;      // pressure
    std::vector<double> pMean;  // running mean of p (MPS.quasiCompressibilityMeanTime > 0), else empty
    std::vector<int> type;
    std::vector<int> id;        // the particle's index in id order; empty: the identity
    std::size_t nFluid = 0, nWall = 0, nDummy = 0;

    std::size_t size() const { return x.size(); }
    std::size_t nUnknowns() const { return nFluid + nWall; }
    void resize(std::size_t n)
    {
        x.resize(n); y.resize(n); u.resize(n); v.resize(n); p.resize(n); type.resize(n);
        if (!pMean.empty()) pMean.resize(n);
        for (std::size_t k = id.empty() ? n : id.size(); k < n; ++k) id.push_back(static_cast<int>(k));
        if (id.size() > n) id.resize(n);
    }
    int idOf(std::size_t i) const { return id.empty() ? static_cast<int>(i) : id[i]; }
    // Counts types and checks the fluid-wall-dummy order; throws otherwise.
    void countTypes();
};

} // namespace mps
