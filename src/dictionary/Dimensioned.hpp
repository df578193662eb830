#pragma once
// Dimension sets of dimensioned entries ("nu [0 2 -1 0 0 0 0] 1e-06;",
// "nu nu [..] 1e-06;", g's "dimensions [0 1 -2 0 0 0 0];"). The value reader
// skips them; these functions check them against the dimensions the solver
// expects, so a wrong unit is an error instead of a silently wrong run.

#include "Dictionary.hpp"

#include <array>
#include <string>

namespace mps {

// Exponents of OpenFOAM's base units, in its order: mass, length, time,
// temperature, moles, current, luminous intensity.
struct DimensionSet {
    std::array<double, 7> exponents{};
    std::string str() const;  // "[0 2 -1 0 0 0 0]"
    bool operator==(const DimensionSet& o) const { return exponents == o.exponents; }
};

namespace dims {
inline const DimensionSet density{{1, -3, 0, 0, 0, 0, 0}};
inline const DimensionSet kinematicViscosity{{0, 2, -1, 0, 0, 0, 0}};
inline const DimensionSet acceleration{{0, 1, -2, 0, 0, 0, 0}};
} // namespace dims

// When entry `key` of `d` carries a dimension set, it must equal `expected`;
// otherwise throws a FoamError naming the entry, the given and the expected
// dimensions. An entry without a dimension set is accepted as it is.
void checkDimensions(const Dictionary& d, const std::string& key, const DimensionSet& expected);

// The value of a dimensioned entry, after checking its dimensions.
template<class T> T getDimensioned(const Dictionary& d, const std::string& key, const DimensionSet& expected)
{
    checkDimensions(d, key, expected);
    return d.get<T>(key);
}

} // namespace mps
