#include "NeighbourList.hpp"
#include "dictionary/FoamError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps {

void NeighbourList::binParticles(const std::vector<double>& x, const std::vector<double>& y)
{
    const std::size_t n = x.size();
    double xmin = std::numeric_limits<double>::max(), ymin = xmin;
    double xmax = -xmin, ymax = -xmin;
    for (std::size_t i = 0; i < n; ++i) {
        xmin = std::min(xmin, x[i]); xmax = std::max(xmax, x[i]);
        ymin = std::min(ymin, y[i]); ymax = std::max(ymax, y[i]);
    }
    x0_ = xmin;
    y0_ = ymin;
    double cx = std::floor((xmax - xmin) / radius_) + 1, cy = std::floor((ymax - ymin) / radius_) + 1;
    // Particles far outside the tank would blow up the grid: the safety limits
    // stop such runs first, this guard only keeps the search itself sane.
    if (!(cx * cy < 64.0 * static_cast<double>(n) + 1e6))
        throw FoamError("Neighbour search: particles spread over a region far larger than the tank");
    ncx_ = static_cast<int>(cx);
    ncy_ = static_cast<int>(cy);
    const std::size_t nc = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
    cellStart_.assign(nc + 1, 0);
    cellOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        int ix = static_cast<int>((x[i] - x0_) / radius_), iy = static_cast<int>((y[i] - y0_) / radius_);
        int c = iy * ncx_ + ix;
        cellOf_[i] = c;
        ++cellStart_[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(n);
    // Counting sort keeps the particles of a cell in index order.
    insert_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        auto& slot = insert_[static_cast<std::size_t>(cellOf_[i])];
        sorted_[static_cast<std::size_t>(slot++)] = static_cast<int>(i);
    }
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y, std::size_t nRows, double radius)
{
    radius_ = radius;
    binParticles(x, y);
    bx_.assign(x.begin(), x.end());
    by_.assign(y.begin(), y.end());
    const double r2 = radius * radius;
    start_.resize(nRows + 1);
    start_[0] = 0;

    auto visit = [&](std::size_t i, auto&& f) {
        int cx = cellOf_[i] % ncx_, cy = cellOf_[i] / ncx_;
        for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ncy_ - 1); ++jy)
            for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, ncx_ - 1); ++jx) {
                int c = jy * ncx_ + jx;
                for (int k = cellStart_[static_cast<std::size_t>(c)]; k < cellStart_[static_cast<std::size_t>(c) + 1]; ++k) {
                    int j = sorted_[static_cast<std::size_t>(k)];
                    if (static_cast<std::size_t>(j) == i) continue;
                    double dx = x[static_cast<std::size_t>(j)] - x[i], dy = y[static_cast<std::size_t>(j)] - y[i];
                    if (dx * dx + dy * dy < r2) f(j);
                }
            }
    };

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        std::size_t c = 0;
        visit(i, [&](int) { ++c; });
        start_[i + 1] = c;
    }
    for (std::size_t i = 0; i < nRows; ++i) start_[i + 1] += start_[i];
    if (idx_.size() < start_[nRows]) idx_.resize(start_[nRows] + start_[nRows] / 8);

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        int* out = idx_.data() + start_[i];
        visit(i, [&](int j) { *out++ = j; });
        std::sort(idx_.data() + start_[i], out);
    }
}

} // namespace mps
