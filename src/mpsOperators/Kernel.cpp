#include "Kernel.hpp"

#include <cmath>

namespace mps {

LatticeConstants latticeConstants(double l0, double re)
{
    LatticeConstants c;
    int k = static_cast<int>(std::ceil(re / l0)) + 1;
    double sumW = 0, sumWr2 = 0;
    for (int i = -k; i <= k; ++i)
        for (int j = -k; j <= k; ++j) {
            if (i == 0 && j == 0) continue;
            double r = l0 * std::sqrt(double(i * i + j * j));
            double w = weight(r, re);
            if (r < re) c.N0 += 1;
            sumW += w;
            sumWr2 += w * r * r;
        }
    c.n0 = sumW;
    c.lambda = sumWr2 / sumW;
    return c;
}

} // namespace mps
