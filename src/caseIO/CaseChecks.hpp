#pragma once
// Start-up checks of a case, so that a run fails before computing anything
// rather than at its first write.

#include <string>

namespace mps {

// Throws a FoamError unless files can be created in folder `dir`. Tested by
// creating and removing a file, so it also holds for root, whom permission
// bits do not stop, on a read-only file system.
void requireWritableFolder(const std::string& dir, const std::string& what);

// The case folder (time folders are written there) and the output folders of
// the case that exist already (postProcessing, VTK): each must be a writable
// folder.
void requireWritableCase(const std::string& caseDir);

// The time folder named by a command-line time value ("0", "0.5", "1e-3"):
// the value must be a number >= 0; the name is its time name, so it can never
// point outside the case. Throws a FoamError naming `option` otherwise.
std::string timeFolderName(const std::string& value, const std::string& option);

} // namespace mps
