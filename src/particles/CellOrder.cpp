#include "CellOrder.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mps {

bool CellOrder::sort(Particles& P, double cell)
{
    const std::size_t nf = P.nFluid;
    if (P.id.empty()) {
        P.id.resize(P.size());
        std::iota(P.id.begin(), P.id.end(), 0);
    }
    order_.resize(nf);
    std::iota(order_.begin(), order_.end(), 0);
    if (nf == 0) return false;
    const double y0 = *std::min_element(P.y.begin(), P.y.begin() + static_cast<long>(nf));
    row_.resize(nf);
    for (std::size_t i = 0; i < nf; ++i) row_[i] = static_cast<long>(std::floor((P.y[i] - y0) / cell + 0.5));
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
        if (row_[a] != row_[b]) return row_[a] < row_[b];
        if (P.x[a] != P.x[b]) return P.x[a] < P.x[b];
        if (P.y[a] != P.y[b]) return P.y[a] < P.y[b];
        return P.id[a] < P.id[b];
    });
    bool moved = false;
    for (std::size_t k = 0; k < nf && !moved; ++k) moved = order_[k] != static_cast<int>(k);
    if (!moved) return false;
    apply(P.x);
    apply(P.y);
    apply(P.u);
    apply(P.v);
    apply(P.p);
    apply(P.pMean);  // empty: left alone
    apply(P.id);
    return true;  // types are all fluid in the block: unchanged
}

Particles inIdOrder(const Particles& P)
{
    Particles out;
    out.x = inIdOrder(P, P.x);
    out.y = inIdOrder(P, P.y);
    out.u = inIdOrder(P, P.u);
    out.v = inIdOrder(P, P.v);
    out.p = inIdOrder(P, P.p);
    out.pMean = inIdOrder(P, P.pMean);
    out.type = P.type;  // fluid slots only are reordered
    out.nFluid = P.nFluid;
    out.nWall = P.nWall;
    out.nDummy = P.nDummy;
    return out;
}

bool isFluidPermutation(const std::vector<int>& id, std::size_t nFluid, std::size_t n)
{
    if (id.size() != n) return false;
    std::vector<char> seen(nFluid, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const int k = id[i];
        if (i >= nFluid) {
            if (k != static_cast<int>(i)) return false;
            continue;
        }
        if (k < 0 || static_cast<std::size_t>(k) >= nFluid || seen[static_cast<std::size_t>(k)]) return false;
        seen[static_cast<std::size_t>(k)] = 1;
    }
    return true;
}

} // namespace mps
