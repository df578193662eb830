#pragma once
// MPS operators (METHOD.md, "Kernel and operators", D = 2) evaluated for the
// first nRows particles over a neighbour list whose radius is at least re.
// Every particle of the list counts as a neighbour; callers that exclude a
// type do so in their own loops.

#include "Kernel.hpp"
#include "particles/NeighbourList.hpp"

#include <vector>

namespace mps {

constexpr double dimension = 2.0;

// n_i = Σ W(r_ij)
void numberDensity(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                   std::size_t nRows, double re, std::vector<double>& n);

// Number of neighbours within re.
void neighbourCount(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                    std::size_t nRows, double re, std::vector<int>& count);

// ∇φ_i = D/n0 Σ (φ_j - φ_i) r_ij/|r_ij|² W_ij (difference form, exact for linear φ on a lattice).
void gradient(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& phi,
              const NeighbourList& nl, std::size_t nRows, double re, double n0, std::vector<double>& gx,
              std::vector<double>& gy);

// ∇²φ_i = 2D/(n0 λ) Σ (φ_j - φ_i) W_ij (paper eq. 5-6).
void laplacian(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& phi,
               const NeighbourList& nl, std::size_t nRows, double re, double n0, double lambda,
               std::vector<double>& out);

// ∇·u_i = D/n0 Σ (u_j - u_i)·r_ij/|r_ij|² W_ij.
void divergence(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& u,
                const std::vector<double>& v, const NeighbourList& nl, std::size_t nRows, double re, double n0,
                std::vector<double>& out);

} // namespace mps
