#pragma once
// Function objects, OpenFOAM style: configured in the `functions`
// sub-dictionary of system/controlDict, selected by `type`, sampled at the
// start time and then as their own `writeControl`/`writeInterval` say
// (OpenFOAM's default: every step), and, for output such as VTK, at every
// written time; writing under postProcessing/<name>/<startTime>/.

#include "particles/Particles.hpp"
#include "runTimeSelection/RunTimeSelection.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace mps {

class MpsSolver;
class Time;

class FunctionObject {
public:
    using Table = RunTimeSelectionTable<FunctionObject, const std::string&, const Dictionary&, const MpsSolver&, const Time&>;
    virtual ~FunctionObject() = default;

    // Every entry of controlDict's `functions` dictionary.
    static std::vector<std::unique_ptr<FunctionObject>> New(const Dictionary& controlDict, const MpsSolver& solver,
                                                            const Time& time);

    const std::string& name() const { return name_; }
    // Called after each step (and once at the start time): samples when the
    // function object's writeControl says this step is due.
    void execute();
    // Called after the solver wrote a time folder, with the state it wrote
    // (the last good one when a safety limit stopped the run).
    virtual void write(const Particles& P, const std::vector<char>& surface, double t) {}

protected:
    // Reads writeControl (timeStep, writeTime, runTime, adjustableRunTime;
    // default timeStep) and writeInterval (default 1) from the object's dictionary.
    FunctionObject(const std::string& name, const Dictionary& dict, const Time& time);
    // Takes this step's sample.
    virtual void sample() = 0;
    // Opens postProcessing/<name>/<t0>/<file> for appending. On a restart the
    // file of the earlier run continues: lines at or after the restart time are
    // dropped first, so no time appears twice. Returns true if the file is new.
    bool openOutput(std::ofstream& os, const std::string& file);

    std::string name_;
    const Time& time_;

private:
    enum class Control { timeStep, writeTime, runTime };
    bool due();

    Control control_ = Control::timeStep;
    double interval_ = 1;
    long lastIndex_ = -1;  // runTime: the last interval sampled
    bool started_ = false;
};

} // namespace mps
