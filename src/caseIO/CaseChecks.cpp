#include "CaseChecks.hpp"
#include "TimeFolders.hpp"
#include "../dictionary/FoamError.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mps {

void requireWritableFolder(const std::string& dir, const std::string& what)
{
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw FoamError(what + " '" + dir + "' is not a folder\n  Remove or rename it, so that it can be created.");
    // A hidden temporary's prefix: removeStaleTemporaries clears it if a kill leaves it behind.
    const fs::path probe = fs::path(dir) / (".mpsTmp.writeCheck." + std::to_string(::getpid()));
    int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0 && errno == EEXIST) {
        fs::remove(probe, ec);
        fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    }
    if (fd < 0)
        throw FoamError(what + " '" + dir + "' is not writable (" + std::strerror(errno) +
                        ")\n  The run writes its results there: make it writable (chmod u+w) or copy the case "
                        "to a writable place.");
    ::close(fd);
    fs::remove(probe, ec);
}

void requireWritableCase(const std::string& caseDir)
{
    requireWritableFolder(caseDir, "The case folder");
    for (const char* out : {"postProcessing", "VTK"}) {
        const fs::path p = fs::path(caseDir) / out;
        std::error_code ec;
        if (fs::exists(fs::symlink_status(p, ec)) || fs::exists(p, ec))
            requireWritableFolder(p.string(), std::string("The output folder ") + out + " of the case,");
    }
}

std::string timeFolderName(const std::string& value, const std::string& option)
{
    const char* b = value.c_str();
    char* end = nullptr;
    errno = 0;
    const double t = std::strtod(b, &end);
    if (value.empty() || end == b || *end != '\0' || !std::isfinite(t) || t < 0)
        throw FoamError("Invalid " + option + " '" + value +
                        "': it must be a time value, a number >= 0 (e.g. 0 or 0.5)\n  The time folder is named "
                        "after the value, inside the case.");
    // The shortest name that reads back as the value, as OpenFOAM names times.
    for (int p = 6; p <= 17; ++p) {
        std::string name = timeName(t, p);
        if (std::strtod(name.c_str(), nullptr) == t) return name;
    }
    return timeName(t, 17);
}

} // namespace mps
