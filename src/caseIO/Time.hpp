#pragma once
// Run time and its control from system/controlDict, with OpenFOAM's keywords
// and meanings (startFrom, stopAt, writeControl, adjustTimeStep, ...).

#include "../dictionary/Dictionary.hpp"
#include "FieldIO.hpp"
#include "TimeFolders.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace mps {

// A dictionary held by a shared pointer, so that a Time can be copied (the
// copy shares it): readIfModified keeps the previous state to go back to.
class SharedDictionary {
public:
    SharedDictionary& operator=(Dictionary&& d)
    {
        p_ = std::make_shared<const Dictionary>(std::move(d));
        return *this;
    }
    operator const Dictionary&() const { return *p_; }

private:
    std::shared_ptr<const Dictionary> p_ = std::make_shared<const Dictionary>();
};

enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime };

class Time {
public:
    static constexpr double unlimitedDeltaT = 1e300;  // maxDeltaT when controlDict sets none

    explicit Time(const std::string& caseDir);

    const std::string& caseDir() const { return case_; }
    std::string path(const std::string& rel) const { return (std::filesystem::path(case_) / rel).string(); }
    const Dictionary& controlDict() const { return controlDict_; }

    double value() const { return t_; }
    double startTime() const { return startTime_; }
    // Where runTime/adjustableRunTime count write times from: the start of the
    // first run, carried through restarts in uniform/time so that a restarted
    // run writes at the same times (and takes the same steps) as one that never stopped.
    double beginTime() const { return beginTime_; }
    double endTime() const { return endTime_; }
    double deltaT() const { return dt_; }
    long timeIndex() const { return index_; }
    std::string timeName() const;
    std::string timeName(double t) const;
    const std::string& startTimeName() const { return startName_; }

    bool adjustTimeStep() const { return adjustTimeStep_; }
    double maxCo() const { return maxCo_; }
    // Δt sqrt(a / l0) at most this (a the largest pressure acceleration of
    // the last step): the correction then moves a particle at most its
    // square × l0 in a step (0: off).
    double maxAccelerationCo() const { return maxAccelerationCo_; }
    double maxDeltaT() const { return maxDeltaT_; }
    // The longest step the case takes: maxDeltaT under adjustTimeStep (0 when
    // it sets none), else deltaT.
    double longestStep() const;
    WriteFormat writeFormat() const { return format_; }
    int writePrecision() const { return writePrecision_; }

    // Restores the time state written with a time folder (uniform/time).
    void restoreState(long index, double deltaT);

    // True while the run should go on (stopAt and endTime).
    bool running() const;
    // Sets the step for the coming increment; under adjustableRunTime it is
    // shortened so that write times are hit exactly.
    void setDeltaT(double dt);
    // Advances time by deltaT and decides whether this time is written.
    void increment();
    bool writeTime() const { return writeTime_; }
    bool lastStep() const;

    // Re-reads controlDict when its modification time changed and
    // runTimeModifiable is on (so "stopAt writeNow" takes effect in a running case).
    bool readIfModified();
    // Asks the run to stop after this step, writing it (signals use this).
    void stopNow(bool write);

    // Deletes written times beyond purgeWrite (OpenFOAM's rolling window).
    void purge(const std::string& justWritten);

private:
    void read();
    TimeDir selectStartTime() const;
    void readTimeState();

    std::string case_;
    std::string dictPath_;
    SharedDictionary controlDict_;
    std::filesystem::file_time_type mtime_{};

    double t_ = 0, startTime_ = 0, endTime_ = 0, dt_ = 0, beginTime_ = 0;
    long index_ = 0;
    std::string startName_;
    StopAt stopAt_ = StopAt::endTime;
    WriteControl writeControl_ = WriteControl::timeStep;
    double writeInterval_ = 1;
    long writeIndex_ = 0;
    int purgeWrite_ = 0;
    std::vector<std::string> written_;
    WriteFormat format_ = WriteFormat::ascii;
    int writePrecision_ = 6, timePrecision_ = 6;
    bool adjustTimeStep_ = false;
    double maxCo_ = 0.2, maxAccelerationCo_ = 0.25, maxDeltaT_ = unlimitedDeltaT;
    bool runTimeModifiable_ = true;
    bool writeTime_ = false;
    bool stopRequested_ = false;
    bool cutToEnd_ = false;  // the coming step was shortened to land on endTime
};

} // namespace mps
