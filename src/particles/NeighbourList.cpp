#include "NeighbourList.hpp"
#include "dictionary/FoamError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mps {

void NeighbourList::binParticles(const std::vector<double>& x, const std::vector<double>& y)
{
    const std::size_t n = x.size();
    double xmin = std::numeric_limits<double>::max(), ymin = xmin;
    double xmax = -xmin, ymax = -xmin;
    if (!(radius_ > 0) || !std::isfinite(radius_)) throw FoamError("Neighbour search: the radius must be > 0 and finite");
    for (std::size_t i = 0; i < n; ++i) {
        // A NaN or infinite position would give a cell index out of range.
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw FoamError("Neighbour search: particle " + std::to_string(i) + " has a non-finite position (" +
                            std::to_string(x[i]) + " " + std::to_string(y[i]) + ")");
        xmin = std::min(xmin, x[i]); xmax = std::max(xmax, x[i]);
        ymin = std::min(ymin, y[i]); ymax = std::max(ymax, y[i]);
    }
    if (n == 0) xmin = xmax = ymin = ymax = 0;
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
        // Clamped: rounding must never put a particle outside the grid.
        int ix = std::clamp(static_cast<int>((x[i] - x0_) / radius_), 0, ncx_ - 1);
        int iy = std::clamp(static_cast<int>((y[i] - y0_) / radius_), 0, ncy_ - 1);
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
    if (y.size() != x.size() || nRows > x.size())
        throw FoamError("Neighbour search: " + std::to_string(x.size()) + " x, " + std::to_string(y.size()) +
                        " y coordinates for " + std::to_string(nRows) + " rows");
    radius_ = radius;
    nearServes_ = -1;
    binParticles(x, y);
    bx_.assign(x.begin(), x.end());
    by_.assign(y.begin(), y.end());
    const double r2 = radius * radius;
    start_.resize(nRows + 1);

    // Calls visit(j) for every j within radius of i, over the 3x3 cells.
    auto forEachWithin = [&](std::size_t i, auto&& visit) {
        const int cx = cellOf_[i] % ncx_, cy = cellOf_[i] / ncx_;
        const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, ncx_ - 1);
        const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, ncy_ - 1);
        const double xi = x[i], yi = y[i];
        for (int jy = y0; jy <= y1; ++jy) {
            // The cells of one grid row are contiguous in the sorted list.
            const int k0 = cellStart_[static_cast<std::size_t>(jy * ncx_ + x0)];
            const int k1 = cellStart_[static_cast<std::size_t>(jy * ncx_ + x1) + 1];
            for (int k = k0; k < k1; ++k) {
                const int j = sorted_[static_cast<std::size_t>(k)];
                const double dx = x[static_cast<std::size_t>(j)] - xi, dy = y[static_cast<std::size_t>(j)] - yi;
                if (dx * dx + dy * dy < r2 && static_cast<std::size_t>(j) != i) visit(j);
            }
        }
    };
    start_[0] = 0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        std::size_t c = 0;
        forEachWithin(i, [&](int) { ++c; });
        start_[i + 1] = c;
    }
    for (std::size_t i = 0; i < nRows; ++i) start_[i + 1] += start_[i];
    idx_.resize(start_[nRows]);

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        int* first = idx_.data() + start_[i];
        int* out = first;
        forEachWithin(i, [&](int j) { *out++ = j; });
        std::sort(first, out);
    }
}

void NeighbourList::buildNear(const std::vector<double>& x, const std::vector<double>& y, double radius, double serves)
{
    const std::size_t nRows = rows();
    const double r2 = radius * radius;
    auto within = [&](std::size_t i, int j) {
        const double dx = x[static_cast<std::size_t>(j)] - x[i], dy = y[static_cast<std::size_t>(j)] - y[i];
        return dx * dx + dy * dy < r2;
    };
    nearStart_.resize(nRows + 1);
    nearStart_[0] = 0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i)
        nearStart_[i + 1] = static_cast<std::size_t>(std::count_if(begin(i), end(i), [&](int j) { return within(i, j); }));
    for (std::size_t i = 0; i < nRows; ++i) nearStart_[i + 1] += nearStart_[i];
    nearIdx_.resize(nearStart_[nRows]);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i)
        std::copy_if(begin(i), end(i), nearIdx_.begin() + static_cast<std::ptrdiff_t>(nearStart_[i]),
                     [&](int j) { return within(i, j); });
    nearServes_ = serves;
}

} // namespace mps
