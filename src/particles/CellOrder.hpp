#pragma once
// Keeps the fluid particles in cell order (rows of cells one particle
// spacing high), so that the neighbours a pair loop gathers lie close in
// memory. Lattice order, as mpsBlockParticles
// writes it, decays as the water mixes; re-sorting every so many steps
// (MPS.sortInterval) restores it. The order is a function of the positions
// alone (not of the order before), so a run is the same whatever order its
// start folder lists the particles in. Walls and dummies keep their slots:
// they move rigidly and stay in lattice order.

#include "Particles.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mps {

class CellOrder {
public:
    // Reorders the fluid block [0, nFluid) of P (all its fields and P.id)
    // row by row, rows `cell` high and centred on y = min y + k cell (so a
    // lattice of that spacing keeps its rows), along x within a row, ties by
    // y then id. Returns whether any particle changed slot.
    bool sort(Particles& P, double cell);

    // Applies the last sort's reordering to another array of the fluid
    // block (entries from nFluid on are left as they are).
    template<class T>
    void apply(std::vector<T>& a)
    {
        if (a.size() < order_.size()) return;
        std::vector<T>& tmp = scratch<T>();
        tmp.resize(order_.size());
        for (std::size_t k = 0; k < order_.size(); ++k) tmp[k] = a[static_cast<std::size_t>(order_[k])];
        std::copy(tmp.begin(), tmp.end(), a.begin());
    }

private:
    template<class T>
    std::vector<T>& scratch();

    std::vector<int> order_;      // new slot k holds the particle of old slot order_[k]
    std::vector<long> row_;       // cell row of each old slot
    std::vector<double> real_;
    std::vector<int> int_;
    std::vector<char> char_;
};

template<> inline std::vector<double>& CellOrder::scratch<double>() { return real_; }
template<> inline std::vector<int>& CellOrder::scratch<int>() { return int_; }
template<> inline std::vector<char>& CellOrder::scratch<char>() { return char_; }

// a written in id order: out[P.id[i]] = a[i] for the first a.size() slots;
// slots past P.id's end are their own id.
template<class T>
std::vector<T> inIdOrder(const Particles& P, const std::vector<T>& a)
{
    if (P.id.empty()) return a;
    std::vector<T> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) out[i < P.id.size() ? static_cast<std::size_t>(P.id[i]) : i] = a[i];
    return out;
}

// P's particles in id order, with P.id the identity (for writing).
Particles inIdOrder(const Particles& P);

// Whether P.id holds each of the first nFluid ids once and leaves walls and
// dummies in their slots.
bool isFluidPermutation(const std::vector<int>& id, std::size_t nFluid, std::size_t n);

} // namespace mps
