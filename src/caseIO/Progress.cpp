#include "Progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace mps {

Progress::Progress(double startTime, double endTime)
    : startTime_(startTime), endTime_(endTime), lastWall_(Clock::now()), lastTime_(startTime)
{
}

double Progress::readInterval(const Dictionary& controlDict)
{
    return controlDict.getCheckedOrDefault<double>(
        "progressInterval", 10.0, [](const double& v) { return v >= 0 && std::isfinite(v); },
        "progressInterval is seconds of wall time between progress lines (>= 0; 0 switches them off)");
}

void Progress::update(std::ostream& os, double t, long steps, Clock::time_point now)
{
    if (interval_ <= 0) return;
    const double wall = std::chrono::duration<double>(now - lastWall_).count();
    if (wall < interval_) return;
    os << line(t, double(steps - lastSteps_) / wall, (t - lastTime_) / wall) << '\n';
    lastWall_ = now;
    lastTime_ = t;
    lastSteps_ = steps;
}

std::string Progress::line(double t, double stepsPerSecond, double simPerSecond) const
{
    const double span = endTime_ - startTime_;
    const double done = span > 0 ? std::min(100.0, std::max(0.0, 100.0 * (t - startTime_) / span)) : 100.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "Progress: t = %.6g s (%.1f %%), %.1f steps/s, ETA ", t, done, stepsPerSecond);
    const double left = std::max(0.0, endTime_ - t);
    return buf + (simPerSecond > 0 ? formatDuration(left / simPerSecond) : std::string("--:--:--"));
}

std::string formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds > 3.6e9) return "--:--:--";
    const long s = std::lround(std::max(0.0, seconds));
    char buf[48];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

} // namespace mps
