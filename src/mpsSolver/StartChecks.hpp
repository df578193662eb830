#pragma once
// Checks of the start time's fields, before the first step: each error names
// the file, the entry and the fix, so bad input stops the run with exit 1
// instead of a crash deep in the neighbour search.

#include "dictionary/Primitives.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace mps {

// Every value finite; `file` is what the message calls the field ("0/positions").
// y may be null (scalar field).
void requireFinite(const std::string& file, const std::vector<double>& x, const std::vector<double>* y);

// Types in {0, 1, 2} and in the order fluid, wall, dummy.
void requireParticleTypes(const std::string& file, const std::vector<int>& type);

// Particle counts written by mpsBlockParticles into constant/particleProperties
// (nFluid, nWall, nDummy); -1 where the file does not give them.
struct LayoutCounts {
    long fluid = -1, wall = -1, dummy = -1;
    bool given() const { return fluid >= 0 && wall >= 0 && dummy >= 0; }
    long total() const { return fluid + wall + dummy; }
};

// The fields of the start time (`file`, with n particles of each type) must be
// the layout constant/particleProperties was written for.
void requireLayout(const std::string& file, const LayoutCounts& expected, long n, long nFluid, long nWall, long nDummy);

// The nearest-wall-particle spacing must be l0 (the lattice the particles were
// made on): another spacing means the fields were generated for another l0.
void requireWallSpacing(const std::string& file, const std::vector<double>& x, const std::vector<double>& y,
                        std::size_t firstWall, std::size_t nWall, double l0);

// The message's fix for fields that do not match constant/.
extern const char* const regenerateFix;

} // namespace mps
