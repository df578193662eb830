#pragma once
// Errors a user can act on: every fatal problem in input carries where it
// happened (file, line, column, dictionary path) so the message can say what to fix.

#include <stdexcept>
#include <string>

namespace mps {

// The text with control bytes (NUL, ESC, ...) written as \xNN, newlines and
// tabs kept: a NUL from a broken file must not cut the message short.
std::string printable(const std::string& text);

class FoamError : public std::runtime_error {
public:
    explicit FoamError(const std::string& message) : std::runtime_error(printable(message)) {}
};

// Formats "file:line:col" plus the offending source line with a caret under it.
std::string sourceContext(const std::string& fileName, const std::string& text,
                          int line, int col);

} // namespace mps
