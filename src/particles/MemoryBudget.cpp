#include "MemoryBudget.hpp"
#include "dictionary/FoamError.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace mps {

namespace {

constexpr double unknown = 1e300;

double memAvailable()
{
    std::ifstream in("/proc/meminfo");
    for (std::string key; in >> key;) {
        double kB = 0;
        in >> kB;
        if (key == "MemAvailable:") return kB * 1024.0;
        in.ignore(256, '\n');
    }
    return unknown;
}

// cgroup v2 memory.max minus memory.current ("max" when unlimited).
double cgroupRoom()
{
    std::ifstream maxIn("/sys/fs/cgroup/memory.max"), curIn("/sys/fs/cgroup/memory.current");
    std::string max;
    double cur = 0;
    if (!(maxIn >> max) || max == "max" || !(curIn >> cur)) return unknown;
    return std::max(0.0, std::stod(max) - cur);
}

} // namespace

double availableMemoryBytes() { return std::min(memAvailable(), cgroupRoom()); }

std::string formatBytes(double bytes)
{
    const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    int k = 0;
    while (bytes >= 1000 && k < 5) {
        bytes /= 1000;
        ++k;
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, bytes < 10 && k > 0 ? "%.1f %s" : "%.0f %s", bytes, unit[k]);
    return buf;
}

void requireMemory(double bytes, const std::string& what, const std::string& fix)
{
    const double avail = availableMemoryBytes();
    if (bytes <= avail) return;
    throw FoamError(what + " needs about " + formatBytes(bytes) + " of memory, but only " + formatBytes(avail) +
                    " is available\n  " + fix);
}

} // namespace mps
