#pragma once
// Bounds on what a dictionary may ask the reader to do. Real case files stay
// far below every one of them; they exist so that a broken or hostile file
// gets an error instead of a stack overflow, a hang or an exhausted memory.

#include <cstddef>

namespace mps::limits {

// Sub-dictionaries plus brackets of a value, counted together: the reader,
// writer and destructor recurse once per level.
constexpr int maxNesting = 200;

// #include depth (recursive includes) and #include count per file read.
constexpr int maxIncludeDepth = 32;
constexpr int maxIncludes = 1000;

// $variable expansion: how deep a name may be built from other variables, how
// many substitutions one name may take, how long the expanded name may grow,
// and how many tokens all expansions of one file may copy in total.
constexpr int maxExpansionDepth = 64;
constexpr std::size_t maxExpansionSteps = 10000;
constexpr std::size_t maxExpandedNameLength = 10000;
constexpr std::size_t maxExpandedTokens = 2000000;

// Regular-expression keywords: characters, group nesting, and the size of the
// compiled automaton (counted repetitions such as a{100} multiply it).
constexpr std::size_t maxPatternLength = 1000;
constexpr int maxPatternNesting = 32;
constexpr std::size_t maxPatternStates = 2000;

// A uniform list "N{value}" costs memory but no file size: bound N (in
// dictionaries and in particle field files alike).
constexpr long maxUniformListSize = 10000000;

} // namespace mps::limits
