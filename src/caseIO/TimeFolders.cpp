#include "TimeFolders.hpp"
#include "../dictionary/FoamError.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mps {

namespace {
const std::string tmpPrefix = ".mpsTmp.";
}

std::string timeName(double t, int precision)
{
    if (std::abs(t) < 1e-12) return "0";
    std::ostringstream os;
    os.precision(precision);
    os << t;
    return os.str();
}

std::vector<TimeDir> listTimes(const std::string& caseDir)
{
    std::vector<TimeDir> out;
    std::error_code ec;
    for (const auto& de : fs::directory_iterator(caseDir, ec)) {
        if (!de.is_directory()) continue;
        std::string n = de.path().filename().string();
        if (n.empty() || n[0] == '.') continue;
        char* end = nullptr;
        double v = std::strtod(n.c_str(), &end);
        if (end && *end == '\0' && std::isfinite(v)) out.push_back({v, n});
    }
    std::sort(out.begin(), out.end(), [](const TimeDir& a, const TimeDir& b) { return a.value < b.value; });
    return out;
}

void removeStaleTemporaries(const std::string& caseDir)
{
    std::error_code ec;
    for (const auto& de : fs::directory_iterator(caseDir, ec)) {
        std::string n = de.path().filename().string();
        if (n.rfind(tmpPrefix, 0) == 0) fs::remove_all(de.path(), ec);
    }
}

void removeTimeFolder(const std::string& caseDir, const std::string& name)
{
    fs::path dir = fs::path(caseDir) / name;
    fs::path gone = fs::path(caseDir) / (tmpPrefix + name + ".purged");
    std::error_code ec;
    fs::remove_all(gone, ec);
    fs::rename(dir, gone, ec);
    fs::remove_all(ec ? dir : gone, ec);
}

void writeTimeFolderAtomically(const std::string& caseDir, const std::string& name,
                               const std::function<void(const std::string& dir)>& fill)
{
    fs::path tmp = fs::path(caseDir) / (tmpPrefix + name + "." + std::to_string(getpid()));
    fs::path final = fs::path(caseDir) / name;
    std::error_code ec;
    fs::remove_all(tmp, ec);
    // No error (in fill or in the renames) leaves the hidden temporary behind.
    try {
        fs::create_directories(tmp);
        fill(tmp.string());
        if (fs::exists(final)) {
            // rename() cannot replace a non-empty folder: move the old one aside first.
            fs::path old = fs::path(caseDir) / (tmpPrefix + name + ".old");
            fs::remove_all(old, ec);
            fs::rename(final, old);
            try {
                fs::rename(tmp, final);
            } catch (...) {
                fs::rename(old, final, ec);  // the earlier folder stays as it was
                throw;
            }
            fs::remove_all(old, ec);
        } else {
            fs::rename(tmp, final);
        }
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
}

void writeFileAtomically(const std::string& path, const std::string& content)
{
    fs::path p(path);
    fs::path tmp = p.parent_path() / ("." + p.filename().string() + ".tmp");
    std::error_code ec;
    try {
        {
            std::ofstream os(tmp, std::ios::binary);
            if (!os) throw FoamError("Cannot write file " + tmp.string());
            os << content;
            if (!os) throw FoamError("Error writing file " + tmp.string());
        }
        fs::rename(tmp, p);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
}

} // namespace mps
