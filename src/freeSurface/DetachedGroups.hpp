#pragma once
// Each connected group of PPE unknowns must touch a p = 0 particle, or the
// pressure matrix is singular. A group that does not (a blob the detector
// missed) is flagged as surface, so it gets p = 0.

#include "particles/NeighbourList.hpp"

#include <atomic>
#include <memory>
#include <vector>

namespace mps {

class DetachedGroups {
public:
    // Groups: the non-surface particles among the first n, linked by pairs
    // within re (the pressure matrix's graph). A group is anchored when one
    // of its particles has a surface neighbour (j < n) within re. Returns
    // the number of particles flagged.
    //
    // The groups are first found over the pairs within `reNear` (< re, a
    // quarter of the pairs): a group anchored there is anchored at re, as
    // each group at re is a union of groups at reNear. Only when some group
    // is not is the search redone at re, so the answer is always that of re.
    long flag(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl, std::size_t n,
              double re, double reNear, std::vector<char>& surface);

    // Searches redone at re because a group was unanchored at reNear.
    long fullSearches() const { return fullSearches_; }

private:
    // Unions over the pairs within r; returns whether every group is anchored.
    bool group(const std::vector<double>& x, const std::vector<double>& y, const NeighbourList& nl, std::size_t n,
               double r, const std::vector<char>& surface);
    int find(int i) const;
    void unite(int a, int b);

    // Lock-free union-find: each root links to a smaller index, so the
    // groups do not depend on the threads' order.
    std::unique_ptr<std::atomic<int>[]> parent_;
    std::unique_ptr<std::atomic<unsigned char>[]> anchored_;
    std::size_t size_ = 0;
    long fullSearches_ = 0;
};

} // namespace mps
