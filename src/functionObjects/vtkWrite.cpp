// vtkWrite: ParaView output at every written time (OpenFOAM's vtkWrite
// function object, for particles):
//     vtk
//     {
//         type        vtkWrite;
//         fields      (p U nByN0 particleType freeSurface surfaceVector id);  // default: all
//         format      binary;     // binary (raw appended) | ascii
//         compression on;         // zlib, binary only
//     }
// Writes VTK/<case>_<time>.vtp at the start time and at every time the solver
// writes a time folder, and VTK/<case>.pvd listing them. On a restart the
// series continues: entries from the start time on are dropped and rewritten.

#include "FunctionObject.hpp"
#include "caseIO/Time.hpp"
#include "mpsSolver/MpsSolver.hpp"
#include "output/VtkWriter.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace mps {

namespace {

// |F| is computed only by the surface-vector model (the solver's default).
bool usesSurfaceVector(const Time& time)
{
    Dictionary schemes = Dictionary::readFile(time.path("system/mpsSchemes"), "system/mpsSchemes");
    return schemes.getOrDefault<std::string>("freeSurfaceModel", "surfaceVector") == "surfaceVector";
}

VtkOptions readOptions(const Dictionary& dict, const Time& time)
{
    VtkOptions o;
    const bool hasF = usesSurfaceVector(time);
    for (const auto& f : vtkFieldNames())
        if (f != "surfaceVector" || hasF) o.fields.push_back(f);
    o.fields = dict.getOrDefault<std::vector<std::string>>("fields", o.fields);
    std::string valid;
    for (const auto& f : vtkFieldNames()) valid += " " + f;
    for (const auto& f : o.fields) {
        if (std::find(vtkFieldNames().begin(), vtkFieldNames().end(), f) == vtkFieldNames().end())
            dict.failValue("fields", "unknown field '" + f + "'; valid fields are" + valid);
        if (f == "surfaceVector" && !hasF)
            dict.failValue("fields", "surfaceVector (|F|) exists only with freeSurfaceModel surfaceVector");
    }
    o.binary = dict.getWordOf("format", {"binary", "ascii"}, "binary") == "binary";
    o.compress = dict.getOrDefault<bool>("compression", true);
    return o;
}

std::string caseName(const std::string& caseDir)
{
    std::error_code ec;
    std::string n = fs::weakly_canonical(fs::absolute(caseDir), ec).filename().string();
    return n.empty() ? "case" : n;
}

} // namespace

class VtkWrite : public FunctionObject {
public:
    VtkWrite(const std::string& name, const Dictionary& dict, const MpsSolver& solver, const Time& time)
        : FunctionObject(name, dict, time), solver_(solver), options_(readOptions(dict, time)),
          dir_(fs::path(time.caseDir()) / "VTK"), base_(caseName(time.caseDir())),
          pvd_((dir_ / (base_ + ".pvd")).string())
    {
        // The frames are the time folders, so that a frame and a restart time are the same state.
        const std::string wc = dict.getOrDefault<std::string>("writeControl", "writeTime");
        if (wc != "writeTime" && wc != "outputTime")
            dict.failValue("writeControl", "vtkWrite writes with the time folders: set writeControl writeTime "
                                           "or leave it out, and choose the times with controlDict's writeInterval");
        continueSeries();
    }
    void sample() override {}
    void write(const Particles& P, const std::vector<char>& surface, double t) override
    {
        const auto start = std::chrono::steady_clock::now();
        const std::string file = base_ + "_" + time_.timeName(t) + ".vtp";
        const MpsFields& f = solver_.fields();
        writeVtkParticles((dir_ / file).string(),
                          {P, surface, f.n, solver_.parameters().numberDensity.n0, f.surfaceVector, t}, options_);
        pvd_.add(t, file);
        pvd_.write();
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::cout << "vtkWrite " << name_ << ": wrote VTK/" << file << " (" << ms << " ms)\n";
    }

private:
    // The start time's file is kept when the series already has it (it holds
    // the diagnostics of the step that reached that time); otherwise, for a
    // new case or after a kill between the time folder and the VTK write, it
    // is written from the state read.
    void continueSeries()
    {
        removeStaleTemporaries();
        const double t0 = time_.startTime();
        const PvdCollection::DataSet* s = pvd_.find(t0);
        const std::string kept = s ? s->file : "";
        pvd_.keepBefore(t0);
        if (kept.empty()) {
            write(solver_.fields().particles, solver_.fields().surface, t0);
            return;
        }
        pvd_.add(t0, kept);
        pvd_.write();
    }

    // Left by a run killed while writing a file (the file itself was never renamed into place).
    void removeStaleTemporaries() const
    {
        std::error_code ec;
        for (const auto& de : fs::directory_iterator(dir_, ec)) {
            const std::string n = de.path().filename().string();
            if (n.size() > 4 && n[0] == '.' && n.compare(n.size() - 4, 4, ".tmp") == 0) fs::remove(de.path(), ec);
        }
    }

    const MpsSolver& solver_;
    VtkOptions options_;
    fs::path dir_;
    std::string base_;
    PvdCollection pvd_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObject, VtkWrite, vtkWrite)

} // namespace mps
