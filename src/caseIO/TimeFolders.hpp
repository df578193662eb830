#pragma once
// Time folder naming, listing and atomic writing.

#include <functional>
#include <string>
#include <vector>

namespace mps {

// OpenFOAM's time name: general format with `precision` significant digits
// (0.05 -> "0.05", 1.1 -> "1.1", 1e-05 -> "1e-05"); values within 1e-12 of 0 -> "0".
std::string timeName(double t, int precision = 6);

struct TimeDir {
    double value;
    std::string name;
};

// Numeric folders of the case, sorted by time. Temporary folders of an
// interrupted write are hidden and never listed.
std::vector<TimeDir> listTimes(const std::string& caseDir);

// Writes a time folder atomically: `fill` writes the files into a hidden
// temporary folder, which is then renamed to `<case>/<name>`. A crash during
// `fill` leaves the previous folders intact and no folder named `name`.
void writeTimeFolderAtomically(const std::string& caseDir, const std::string& name,
                               const std::function<void(const std::string& dir)>& fill);

// Deletes a time folder; it is first renamed to a hidden temporary, so an
// interrupted delete never leaves a visible, half-emptied time behind.
void removeTimeFolder(const std::string& caseDir, const std::string& name);

// Removes temporary folders left by an interrupted write.
void removeStaleTemporaries(const std::string& caseDir);

// Writes a file atomically (temporary file + rename), for files rewritten while
// readers (ParaView, a user's tail -f) may be looking.
void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace mps
