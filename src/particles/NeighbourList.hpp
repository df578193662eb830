#pragma once
// Cell-linked-list neighbour search into a compressed row list (CSR) whose
// storage is reused, so after the first builds it allocates nothing. The
// solver builds it with a skin and keeps it across steps (MpsSolver::
// rebuildIfMovedTooFar). A second, near tier holds the pairs within a
// shorter radius for the particle-scale operators (2.1 l0), which would
// otherwise scan the Laplacian's rows (4 l0) for a fifth of their entries.

#include <cstddef>
#include <vector>

namespace mps {

class NeighbourList {
public:
    // Neighbours within `radius` of each of the first `nRows` particles (all
    // particles are candidates). Each row is sorted by index and excludes i.
    void build(const std::vector<double>& x, const std::vector<double>& y, std::size_t nRows, double radius);

    // The near tier: from the full list, the pairs within `radius`, used by
    // queries of radius <= `serves` (the caller's radius minus its skin).
    // A build() discards it until it is built again.
    void buildNear(const std::vector<double>& x, const std::vector<double>& y, double radius, double serves);

    const int* begin(std::size_t i) const { return idx_.data() + start_[i]; }
    const int* end(std::size_t i) const { return idx_.data() + start_[i + 1]; }
    std::size_t count(std::size_t i) const { return start_[i + 1] - start_[i]; }
    std::size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
    double radius() const { return radius_; }

    // The shortest row of i that holds every neighbour within re.
    struct Row {
        const int* first;
        const int* last;
    };
    Row row(std::size_t i, double re) const
    {
        if (re <= nearServes_) return {nearIdx_.data() + nearStart_[i], nearIdx_.data() + nearStart_[i + 1]};
        return {begin(i), end(i)};
    }
    std::size_t entries() const { return idx_.size() + nearIdx_.size(); }

    // Positions at the last build, for the rebuild check of a moving set.
    const std::vector<double>& builtX() const { return bx_; }
    const std::vector<double>& builtY() const { return by_; }

private:
    void binParticles(const std::vector<double>& x, const std::vector<double>& y);

    double radius_ = 0;
    double x0_ = 0, y0_ = 0;
    int ncx_ = 0, ncy_ = 0;
    std::vector<int> cellStart_, cellOf_, sorted_, insert_;
    // Row i occupies idx_[start_[i], start_[i + 1]): exact rows, counted in a
    // first distance pass, so the list holds no candidate slack.
    std::vector<std::size_t> start_, nearStart_;
    std::vector<int> idx_, nearIdx_;
    double nearServes_ = -1;
    std::vector<double> bx_, by_;
};

} // namespace mps
