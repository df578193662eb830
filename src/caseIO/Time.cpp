#include "Time.hpp"
#include "TimeFolders.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {
const auto positive = [](const double& v) { return v > 0; };
const auto finitePositive = [](const double& v) { return v > 0 && std::isfinite(v); };

// A run must take at least one step: endTime after the start time. A deltaT
// longer than the run gives one step of the run's length (OpenFOAM's
// behaviour), said in the log. Returns the first step.
double checkRunLength(const Dictionary& d, double startTime, const std::string& startName, double endTime, double dt)
{
    if (!(endTime > startTime)) {
        std::ostringstream os;
        os << "endTime " << endTime << " in system/controlDict is not after the start time " << startName
           << " (startFrom " << d.getOrDefault<std::string>("startFrom", "startTime")
           << "): the run would take no step\n  Set endTime above " << startName
           << ", or start from an earlier time folder.\n  at " << d.entry("endTime").where();
        throw FoamError(os.str());
    }
    if (dt <= endTime - startTime) return dt;
    std::cout << "--> FOAM Warning: deltaT " << dt << " in system/controlDict is longer than the run (endTime - startTime = "
              << endTime - startTime << "): taking one step of " << endTime - startTime << " s\n";
    return endTime - startTime;
}
} // namespace

Time::Time(const std::string& caseDir) : case_(caseDir), dictPath_(path("system/controlDict"))
{
    read();
    TimeDir start = selectStartTime();
    startTime_ = beginTime_ = t_ = start.value;
    startName_ = start.name;
    readTimeState();
    dt_ = checkRunLength(controlDict_, startTime_, startName_, endTime_, dt_);
    for (const auto& td : listTimes(case_))
        if (td.value <= startTime_ + 1e-12) written_.push_back(td.name);
}

void Time::read()
{
    controlDict_ = Dictionary::readFile(dictPath_, "system/controlDict");
    std::error_code ec;
    mtime_ = fs::last_write_time(dictPath_, ec);
    const Dictionary& d = controlDict_;

    endTime_ = d.getChecked<double>("endTime", [](const double& v) { return std::isfinite(v); }, "endTime must be finite");
    dt_ = d.getChecked<double>("deltaT", finitePositive, "deltaT must be > 0 and finite");
    std::string stop = d.getWordOf("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    stopAt_ = stop == "writeNow" ? StopAt::writeNow
            : stop == "noWriteNow" ? StopAt::noWriteNow
            : stop == "nextWrite" ? StopAt::nextWrite : StopAt::endTime;
    std::string wc = d.getWordOf("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "timeStep");
    writeControl_ = wc == "runTime" ? WriteControl::runTime
                  : wc == "adjustableRunTime" ? WriteControl::adjustableRunTime : WriteControl::timeStep;
    writeInterval_ = d.getChecked<double>("writeInterval", finitePositive, "writeInterval must be > 0 and finite");
    if (writeControl_ == WriteControl::timeStep && writeInterval_ != std::floor(writeInterval_))
        d.failValue("writeInterval", "with writeControl timeStep it is a number of steps (an integer)");
    purgeWrite_ = d.getCheckedOrDefault<int>("purgeWrite", 0, [](const int& v) { return v >= 0; }, "must be >= 0");
    format_ = d.getWordOf("writeFormat", {"ascii", "binary"}, "ascii") == "binary" ? WriteFormat::binary
                                                                                   : WriteFormat::ascii;
    writePrecision_ = d.getCheckedOrDefault<int>("writePrecision", 6, [](const int& v) { return v > 0 && v <= 17; },
                                                 "must be between 1 and 17");
    int tp = d.getCheckedOrDefault<int>("timePrecision", 6, [](const int& v) { return v > 0 && v <= 17; },
                                        "must be between 1 and 17");
    timePrecision_ = std::max(timePrecision_ == 6 ? tp : timePrecision_, tp);
    adjustTimeStep_ = d.getOrDefault<bool>("adjustTimeStep", false);
    maxCo_ = d.getCheckedOrDefault<double>("maxCo", 0.2, [](const double& v) { return v > 0 && v <= 1; },
                                           "maxCo must be in (0, 1] (0.2 is typical for MPS)");
    maxAccelerationCo_ = d.getCheckedOrDefault<double>(
        "maxAccelerationCo", 0.25, [](const double& v) { return v >= 0 && v <= 1; },
        "maxAccelerationCo must be in [0, 1] (0 switches the acceleration limit off; 0.25 is the default)");
    maxDeltaT_ = d.getCheckedOrDefault<double>("maxDeltaT", unlimitedDeltaT, positive, "maxDeltaT must be > 0");
    runTimeModifiable_ = d.getOrDefault<bool>("runTimeModifiable", true);
}

TimeDir Time::selectStartTime() const
{
    const Dictionary& d = controlDict_;
    std::string from = d.getWordOf("startFrom", {"firstTime", "startTime", "latestTime"}, "startTime");
    auto times = listTimes(case_);
    if (from == "startTime") {
        double st = d.get<double>("startTime");
        std::string name = timeName(st);
        if (!fs::is_directory(path(name)))
            throw FoamError("startFrom startTime: the start time folder '" + name + "' does not exist in " + case_ +
                            "\n  Create it (run mpsBlockParticles) or use startFrom latestTime.");
        return {st, name};
    }
    if (times.empty())
        throw FoamError("startFrom " + from + ": no time folders in " + case_ +
                        "\n  Create the initial time folder first (run mpsBlockParticles).");
    return from == "firstTime" ? times.front() : times.back();
}

void Time::readTimeState()
{
    // The folder name is rounded to timePrecision; uniform/time has the exact
    // value, the step and the write schedule's origin, so a restart continues
    // bit for bit. It is trusted only when it names this folder.
    fs::path file = fs::path(path(startName_)) / "uniform/time";
    if (!fs::exists(file)) return;
    Dictionary td = Dictionary::readFile(file.string(), startName_ + "/uniform/time");
    const double value = td.getOrDefault<double>("value", t_);
    int p = 1;
    while (p <= 17 && mps::timeName(value, p) != startName_) ++p;
    if (p > 17) {
        std::cout << "--> FOAM Warning: time value " << value << " in " << startName_
                  << "/uniform/time does not match the folder name; using " << startTime_ << '\n';
        return;
    }
    timePrecision_ = std::max(timePrecision_, p);  // a precision raised by the earlier run stays raised
    startTime_ = t_ = value;
    beginTime_ = td.getOrDefault<double>("beginTime", startTime_);
    const double lastDeltaT = td.getOrDefault<double>("deltaT", 0.0);
    restoreState(td.getOrDefault<long>("index", 0), lastDeltaT);
    // The write index the last increment of the earlier run computed.
    if (writeControl_ != WriteControl::timeStep)
        writeIndex_ = static_cast<long>(std::floor((t_ - beginTime_ + 0.5 * lastDeltaT) / writeInterval_));
}

std::string Time::timeName() const { return timeName(t_); }
std::string Time::timeName(double t) const { return mps::timeName(t, timePrecision_); }

void Time::restoreState(long index, double deltaT)
{
    index_ = index;
    if (deltaT > 0 && adjustTimeStep_) dt_ = deltaT;
}

bool Time::running() const
{
    if (stopRequested_) return false;
    return t_ < endTime_ - 0.5 * dt_;
}

bool Time::lastStep() const { return !running(); }

void Time::setDeltaT(double dt)
{
    dt_ = dt;
    if (writeControl_ == WriteControl::adjustableRunTime) {
        // Land exactly on the next write time, spreading the remainder over the
        // steps left so no tiny step appears just before a write.
        double next = beginTime_ + (writeIndex_ + 1) * writeInterval_;
        double left = next - t_;
        if (left > 0) {
            double steps = std::ceil(left / dt_ * (1 - 1e-9));
            if (steps >= 1) dt_ = left / steps;
        }
    }
    // Round-off in t must not cut a step by a few ulps: a run that stops at
    // endTime takes the same steps as a longer run passing that time.
    double toEnd = endTime_ - t_;
    cutToEnd_ = toEnd > 0 && dt_ > toEnd * (1 + 1e-9);
    if (cutToEnd_) dt_ = toEnd;
}

void Time::increment()
{
    std::string oldName = timeName();
    t_ += dt_;
    ++index_;
    // OpenFOAM's rule: raise the time precision when two times would share a name.
    while (timeName() == oldName && timePrecision_ < 17) {
        ++timePrecision_;
        std::cout << "Increased the timePrecision to " << timePrecision_
                  << " to distinguish between time names at time " << t_ << '\n';
    }
    writeTime_ = false;
    switch (writeControl_) {
    case WriteControl::timeStep:
        writeTime_ = index_ % static_cast<long>(writeInterval_) == 0;
        break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime: {
        long wi = static_cast<long>(std::floor((t_ - beginTime_ + 0.5 * dt_) / writeInterval_));
        if (wi > writeIndex_) {
            writeIndex_ = wi;
            writeTime_ = true;
        }
        break;
    }
    }
    if (cutToEnd_) t_ = endTime_;
    cutToEnd_ = false;
    switch (stopAt_) {
    case StopAt::writeNow: writeTime_ = true; stopRequested_ = true; break;
    case StopAt::noWriteNow: writeTime_ = false; stopRequested_ = true; break;
    case StopAt::nextWrite: if (writeTime_) stopRequested_ = true; break;
    case StopAt::endTime: break;
    }
    // The final time is always written so the run can be restarted and looked at.
    if (!running() && stopAt_ != StopAt::noWriteNow) writeTime_ = true;
}

void Time::stopNow(bool write)
{
    stopRequested_ = true;
    if (write) {
        // The step just taken is the last one and is written (OpenFOAM's stopAt(writeNow)).
        stopAt_ = StopAt::writeNow;
        writeTime_ = true;
    }
}

bool Time::readIfModified()
{
    if (!runTimeModifiable_) return false;
    std::error_code ec;
    auto m = fs::last_write_time(dictPath_, ec);
    if (ec || m == mtime_) return false;
    std::cout << "Re-reading system/controlDict\n";
    // A typo saved into a running case must not end the run: the settings
    // stay as they were until the file changes again and reads cleanly.
    const Time previous = *this;
    try {
        read();
    } catch (const std::exception& e) {
        *this = previous;
        mtime_ = m;
        std::cout << "--> FOAM Warning: cannot re-read system/controlDict; keeping the previous settings "
                     "and running on (fix the file and save it again):\n"
                  << e.what() << "\n\n" << std::flush;
        return false;
    }
    if (adjustTimeStep_) dt_ = previous.dt_;  // keep the adapted step; deltaT is only the initial value
    if (stopAt_ == StopAt::writeNow || stopAt_ == StopAt::noWriteNow) std::cout << "stopAt changed: stopping\n";
    return true;
}

void Time::purge(const std::string& justWritten)
{
    written_.push_back(justWritten);
    if (purgeWrite_ <= 0) return;
    while (static_cast<int>(written_.size()) > purgeWrite_) {
        if (written_.front() != startName_) removeTimeFolder(case_, written_.front());
        written_.erase(written_.begin());
    }
}

double Time::longestStep() const
{
    if (!adjustTimeStep_) return dt_;
    return maxDeltaT_ < unlimitedDeltaT ? maxDeltaT_ : 0.0;
}

} // namespace mps
