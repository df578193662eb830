#pragma once
// Function objects, OpenFOAM style: configured in the `functions`
// sub-dictionary of system/controlDict, selected by `type`, run after every
// step (and, for output such as VTK, at every written time), writing under
// postProcessing/<name>/<startTime>/.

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
    // Called after each step (and once at the start time).
    virtual void execute() = 0;
    // Called after the solver wrote a time folder, with the state it wrote
    // (the last good one when a safety limit stopped the run).
    virtual void write(const Particles& P, const std::vector<char>& surface, double t) {}

protected:
    FunctionObject(const std::string& name, const Time& time);
    // Opens postProcessing/<name>/<t0>/<file> for appending. On a restart the
    // file of the earlier run continues: lines at or after the restart time are
    // dropped first, so no time appears twice. Returns true if the file is new.
    bool openOutput(std::ofstream& os, const std::string& file);

    std::string name_;
    const Time& time_;
};

} // namespace mps
