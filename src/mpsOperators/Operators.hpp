#pragma once
// MPS operators (METHOD.md, "Kernel and operators", D = 2) evaluated for the
// first nRows particles over a neighbour list whose radius is at least re.
// Every particle of the list counts as a neighbour unless a caller passes
// jEnd (rows are sorted: fluid < wall < dummy). The Laplacian is a scheme
// family of its own (LaplacianScheme.hpp); the pressure-gradient models use
// gradientSum below, the one gradient discretisation these tests test.

#include "Kernel.hpp"
#include "PairLoop.hpp"

#include <vector>

namespace mps {

constexpr double dimension = 2.0;

// n_i = Σ W(r_ij)
void numberDensity(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                   std::size_t nRows, double re, std::vector<double>& n);

// Number of neighbours within re.
void neighbourCount(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                    std::size_t nRows, double re, std::vector<int>& count);

// Σ term(j) r_ij/|r_ij|² W_ij over i's neighbours j < jEnd within re (coincident
// pairs carry no direction and are skipped); × D/n0 it is the MPS gradient
// when term(j) is a pair pressure (φ_j - φ_i, φ_j + φ_i, φ_j - φ̂_i).
template<class Term>
inline void gradientSum(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                        std::size_t i, double re, std::size_t jEnd, Term&& term, double& sx, double& sy)
{
    sx = sy = 0;
    forEachPair(x, y, nl, i, re, [&](const Pair& p) {
        if (p.coincident(re)) return;
        const double k = term(p.j) / p.r2 * weight(p.r(), re);
        sx += k * p.dx;
        sy += k * p.dy;
    }, jEnd);
}

// Σ g(pair, u_ij·r_ij) over i's neighbours j < jEnd within re, coincident
// pairs skipped: the MPS divergence with g = u_ij·r_ij / r² W (× D/n0),
// Khayyer & Gotoh's higher-order Dn/Dt with g = u_ij·r_ij re/r³.
template<class G>
inline double divergenceSum(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& u,
                            const std::vector<double>& v, const NeighbourList& nl, std::size_t i, double re, G&& g,
                            std::size_t jEnd = allNeighbours)
{
    double s = 0;
    forEachPair(x, y, nl, i, re, [&](const Pair& p) {
        if (p.coincident(re)) return;
        s += g(p, (u[p.j] - u[i]) * p.dx + (v[p.j] - v[i]) * p.dy);
    }, jEnd);
    return s;
}

// The MPS divergence's pair term u_ij·r_ij / |r_ij|² W_ij.
struct DivergenceTerm {
    double re;
    double operator()(const Pair& p, double dot) const { return dot / p.r2 * weight(p.r(), re); }
};

// ∇·u_i = D/n0 Σ (u_j - u_i)·r_ij/|r_ij|² W_ij at one particle, over j < jEnd
// (the PPE sources; the ghost surface's trigger, over fluid neighbours only).
inline double divergenceAt(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& u,
                           const std::vector<double>& v, const NeighbourList& nl, std::size_t i, double re, double n0,
                           std::size_t jEnd = allNeighbours)
{
    return dimension / n0 * divergenceSum(x, y, u, v, nl, i, re, DivergenceTerm{re}, jEnd);
}

// ∇φ_i = D/n0 Σ (φ_j - φ_i) r_ij/|r_ij|² W_ij (difference form, exact for linear φ on a lattice).
void gradient(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& phi,
              const NeighbourList& nl, std::size_t nRows, double re, double n0, std::vector<double>& gx,
              std::vector<double>& gy);

// ∇·u_i = D/n0 Σ (u_j - u_i)·r_ij/|r_ij|² W_ij.
void divergence(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& u,
                const std::vector<double>& v, const NeighbourList& nl, std::size_t nRows, double re, double n0,
                std::vector<double>& out);

} // namespace mps
