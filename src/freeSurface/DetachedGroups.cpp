#include "DetachedGroups.hpp"
#include "mpsOperators/PairLoop.hpp"

namespace mps {

int DetachedGroups::find(int i) const
{
    // Path halving; a stale read only makes the walk longer, never wrong.
    for (;;) {
        const int p = parent_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
        if (p == i) return i;
        const int gp = parent_[static_cast<std::size_t>(p)].load(std::memory_order_relaxed);
        if (gp != p) {
            int expected = p;
            parent_[static_cast<std::size_t>(i)].compare_exchange_weak(expected, gp, std::memory_order_relaxed);
        }
        i = gp;
    }
}

void DetachedGroups::unite(int a, int b)
{
    for (;;) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b) std::swap(a, b);  // link the larger root below the smaller
        int expected = a;
        if (parent_[static_cast<std::size_t>(a)].compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
    }
}

bool DetachedGroups::group(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                           std::size_t n, double r, const std::vector<char>& surface)
{
    const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i) {
        parent_[static_cast<std::size_t>(i)].store(static_cast<int>(i), std::memory_order_relaxed);
        anchored_[static_cast<std::size_t>(i)].store(0, std::memory_order_relaxed);
    }
#pragma omp parallel for schedule(dynamic, 256)
    for (long k = 0; k < count; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (surface[i]) continue;
        bool touches = false;
        forEachPair(x, y, nl, i, r, [&](const Pair& p) {
            if (surface[p.j]) touches = true;
            else if (p.j > i) unite(static_cast<int>(i), static_cast<int>(p.j));
        }, n);
        if (touches) anchored_[i].store(1, std::memory_order_relaxed);
    }
    // The roots are final once every union is done (the loop's barrier).
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i)
        if (anchored_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed))
            anchored_[static_cast<std::size_t>(find(static_cast<int>(i)))].store(1, std::memory_order_relaxed);
    long unanchored = 0;
#pragma omp parallel for schedule(static) reduction(+ : unanchored)
    for (long i = 0; i < count; ++i)
        unanchored += !surface[static_cast<std::size_t>(i)] &&
                      !anchored_[static_cast<std::size_t>(find(static_cast<int>(i)))].load(std::memory_order_relaxed);
    return unanchored == 0;
}

long DetachedGroups::flag(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl,
                          std::size_t n, double re, double reNear, std::vector<char>& surface)
{
    if (size_ != n) {
        parent_ = std::make_unique<std::atomic<int>[]>(n);
        anchored_ = std::make_unique<std::atomic<unsigned char>[]>(n);
        size_ = n;
    }
    if (reNear < re && group(x, y, nl, n, reNear, surface)) return 0;
    ++fullSearches_;
    if (group(x, y, nl, n, re, surface)) return 0;
    const auto count = static_cast<long>(n);
    long flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged)
    for (long i = 0; i < count; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (surface[u] || anchored_[static_cast<std::size_t>(find(static_cast<int>(i)))].load(std::memory_order_relaxed))
            continue;
        surface[u] = 1;
        ++flagged;
    }
    return flagged;
}

} // namespace mps
