#pragma once
// Progress of a long run for the log: every progressInterval seconds of wall
// time (system/controlDict, default 10, 0 switches it off) one line
//     Progress: t = 1.234 s (12.3 %), 45.6 steps/s, ETA 00:12:34
// The rates are over the last interval, so the ETA follows a step that
// shrinks or grows during the run. etc/RunFunctions reads these lines for the
// Allrun status.

#include "../dictionary/Dictionary.hpp"

#include <chrono>
#include <iosfwd>
#include <string>

namespace mps {

class Progress {
public:
    using Clock = std::chrono::steady_clock;

    Progress(double startTime, double endTime);

    // progressInterval from controlDict (throws FoamError when invalid).
    static double readInterval(const Dictionary& controlDict);
    void setInterval(double seconds) { interval_ = seconds; }
    void setEndTime(double endTime) { endTime_ = endTime; }

    // Called after each step: prints a line when the interval has passed.
    void update(std::ostream& os, double t, long steps) { update(os, t, steps, Clock::now()); }
    void update(std::ostream& os, double t, long steps, Clock::time_point now);

    // The line itself (without a newline), for the given rates.
    std::string line(double t, double stepsPerSecond, double simPerSecond) const;

private:
    double startTime_, endTime_;
    double interval_ = 10;
    Clock::time_point lastWall_;
    double lastTime_;
    long lastSteps_ = 0;
};

// h:mm:ss with at least two digits of hours ("00:12:34", "123:00:05").
std::string formatDuration(double seconds);

} // namespace mps
