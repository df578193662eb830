#pragma once
// Cell-linked-list neighbour search. Rebuilt every step into a compressed
// row list (CSR) whose storage is reused, so after the first steps it
// allocates nothing.

#include <cstddef>
#include <vector>

namespace mps {

class NeighbourList {
public:
    // Neighbours within `radius` of each of the first `nRows` particles (all
    // particles are candidates). Each row is sorted by index and excludes i.
    void build(const std::vector<double>& x, const std::vector<double>& y, std::size_t nRows, double radius);

    const int* begin(std::size_t i) const { return idx_.data() + start_[i]; }
    const int* end(std::size_t i) const { return idx_.data() + start_[i] + count_[i]; }
    std::size_t count(std::size_t i) const { return count_[i]; }
    std::size_t rows() const { return count_.size(); }
    double radius() const { return radius_; }

    // Positions at the last build, for the rebuild check of a moving set.
    const std::vector<double>& builtX() const { return bx_; }
    const std::vector<double>& builtY() const { return by_; }

private:
    void binParticles(const std::vector<double>& x, const std::vector<double>& y);

    double radius_ = 0;
    double x0_ = 0, y0_ = 0;
    int ncx_ = 0, ncy_ = 0;
    std::vector<int> cellStart_, cellOf_, sorted_, insert_;
    // Row i occupies idx_[start_[i], start_[i] + count_[i]); rows are sized by
    // the candidates of the 3x3 cells, so one distance pass fills them.
    std::vector<std::size_t> start_, count_;
    std::vector<int> idx_;
    std::vector<double> bx_, by_;
};

} // namespace mps
