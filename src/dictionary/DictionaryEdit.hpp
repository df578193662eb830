#pragma once
// Text-preserving edits of a dictionary file: change one entry's value, add
// or remove an entry, leaving every other byte (comments, layout) untouched.

#include <string>

namespace mps {

// Throws unless value is exactly one value as it would follow a keyword: not
// empty, brackets balanced, no ';' outside them, no comments or directives,
// and a { ... } block only as the whole value.
void checkValueText(const std::string& key, const std::string& fileName, const std::string& value);

// Returns the file text with `key` (scoped with '.' or '/') set to `value`.
// Missing parent dictionaries are created. Throws when the entry lives in an
// #include'd file (edit that file instead).
std::string setEntryText(const std::string& text, const std::string& fileName, const std::string& key,
                         const std::string& value);

// Returns the file text without the entry `key`; throws if it is absent.
std::string removeEntryText(const std::string& text, const std::string& fileName, const std::string& key);

} // namespace mps
