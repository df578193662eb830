#include "Operators.hpp"

#include <cmath>

namespace mps {

namespace {
// Pairs closer than this carry no direction; they count in densities only.
inline bool tooClose(double r2, double re) { return r2 < (kernelGuardFraction * re) * (kernelGuardFraction * re); }
}

void numberDensity(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                   std::size_t nRows, double re, std::vector<double>& n)
{
    const double re2 = re * re;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        double s = 0;
        for (const int* it = nl.begin(i); it != nl.end(i); ++it) {
            double dx = x[*it] - x[i], dy = y[*it] - y[i];
            double r2 = dx * dx + dy * dy;
            if (r2 < re2) s += weight(std::sqrt(r2), re);
        }
        n[i] = s;
    }
}

void neighbourCount(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                    std::size_t nRows, double re, std::vector<int>& count)
{
    const double re2 = re * re;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        int c = 0;
        for (const int* it = nl.begin(i); it != nl.end(i); ++it) {
            double dx = x[*it] - x[i], dy = y[*it] - y[i];
            if (dx * dx + dy * dy < re2) ++c;
        }
        count[i] = c;
    }
}

void gradient(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& phi,
              const NeighbourList& nl, std::size_t nRows, double re, double n0, std::vector<double>& gx,
              std::vector<double>& gy)
{
    const double re2 = re * re, c = dimension / n0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        double sx = 0, sy = 0;
        for (const int* it = nl.begin(i); it != nl.end(i); ++it) {
            double dx = x[*it] - x[i], dy = y[*it] - y[i];
            double r2 = dx * dx + dy * dy;
            if (r2 >= re2 || tooClose(r2, re)) continue;
            double f = (phi[*it] - phi[i]) / r2 * weight(std::sqrt(r2), re);
            sx += f * dx;
            sy += f * dy;
        }
        gx[i] = c * sx;
        gy[i] = c * sy;
    }
}

void laplacian(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& phi,
               const NeighbourList& nl, std::size_t nRows, double re, double n0, double lambda,
               std::vector<double>& out)
{
    const double re2 = re * re, c = 2.0 * dimension / (n0 * lambda);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        double s = 0;
        for (const int* it = nl.begin(i); it != nl.end(i); ++it) {
            double dx = x[*it] - x[i], dy = y[*it] - y[i];
            double r2 = dx * dx + dy * dy;
            if (r2 < re2) s += (phi[*it] - phi[i]) * weight(std::sqrt(r2), re);
        }
        out[i] = c * s;
    }
}

void divergence(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& u,
                const std::vector<double>& v, const NeighbourList& nl, std::size_t nRows, double re, double n0,
                std::vector<double>& out)
{
    const double re2 = re * re, c = dimension / n0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nRows; ++i) {
        double s = 0;
        for (const int* it = nl.begin(i); it != nl.end(i); ++it) {
            double dx = x[*it] - x[i], dy = y[*it] - y[i];
            double r2 = dx * dx + dy * dy;
            if (r2 >= re2 || tooClose(r2, re)) continue;
            s += ((u[*it] - u[i]) * dx + (v[*it] - v[i]) * dy) / r2 * weight(std::sqrt(r2), re);
        }
        out[i] = c * s;
    }
}

} // namespace mps
