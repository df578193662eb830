#pragma once
// Helpers for the sloshing tests: small cases written from text into a
// scratch folder, particles from the block generator (optionally edited), and
// the solver run in-process or as the installed executable.

#include "caseIO/FieldIO.hpp"
#include "caseIO/Time.hpp"
#include "caseIO/TimeFolders.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "mpsSolver/MpsSolver.hpp"
#include "particles/BlockParticles.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace sloshTest {

namespace fs = std::filesystem;

// A fresh folder under the system temporary directory, removed afterwards
// (kept when MPS_KEEP_TEST_CASES is set, to look at a failure).
class CaseDir {
public:
    explicit CaseDir(const std::string& name)
        : path_(fs::temp_directory_path() / ("mpsSloshing_" + name + "_" + std::to_string(::getpid())))
    {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~CaseDir()
    {
        std::error_code ec;
        if (!std::getenv("MPS_KEEP_TEST_CASES")) fs::remove_all(path_, ec);
    }
    CaseDir(const CaseDir&) = delete;
    CaseDir& operator=(const CaseDir&) = delete;
    std::string str() const { return path_.string(); }
    std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }

private:
    fs::path path_;
};

inline void writeFile(const std::string& path, const std::string& text)
{
    fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    std::ofstream os(path);
    os << text;
    if (!os) throw std::runtime_error("cannot write " + path);
}

inline std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

inline std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

// Numeric rows of a function-object file ('#' lines skipped).
inline std::vector<std::vector<double>> readRows(const std::string& path)
{
    std::vector<std::vector<double>> rows;
    for (const auto& l : lines(readFile(path))) {
        if (l.empty() || l[0] == '#') continue;
        std::istringstream is(l);
        std::vector<double> r;
        for (double v; is >> v;) r.push_back(v);
        rows.push_back(r);
    }
    return rows;
}

// A small case: tank, water block, models and run control.
struct CaseSpec {
    double l0 = 0.02;
    double width = 0.2, height = 0.2, depth = 0.1;
    bool roof = true;
    double endTime = 0.02, deltaT = 0.001;
    bool adjustTimeStep = false;
    std::string writeControl = "timeStep";
    double writeInterval = 1000;
    std::string freeSurface = "surfaceVector";
    std::string source = "mixed";
    std::string gradient = "conservative";  // empty: the solver's default
    std::string functions;   // body of controlDict's functions { }
    std::string motion;      // constant/motionProperties body; empty: none
};

inline std::string num(double v)
{
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

inline std::string controlDictText(const CaseSpec& s)
{
    return "application mpsSloshingFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime " +
           num(s.endTime) + ";\ndeltaT " + num(s.deltaT) + ";\nadjustTimeStep " + (s.adjustTimeStep ? "yes" : "no") +
           ";\nmaxCo 0.2;\nmaxDeltaT 0.0005;\nwriteControl " + s.writeControl + ";\nwriteInterval " +
           num(s.writeInterval) + ";\nwriteFormat ascii;\nwritePrecision 8;\ntimePrecision 6;\nrunTimeModifiable no;\n" +
           "functions\n{\n" + s.functions + "\n}\n";
}

inline std::string blockDictText(const CaseSpec& s)
{
    return "l0 " + num(s.l0) + ";\ntank { min (0 0 0); max (" + num(s.width) + " " + num(s.height) + " 0); roof " +
           (s.roof ? "yes" : "no") + "; wallLayers 1; dummyLayers 2; }\nfluid { water { min (0 0 0); max (" +
           num(s.width) + " " + num(s.depth) + " 0); initialPressure hydrostatic; } }\n";
}

// Writes system/ and constant/ (no particles).
inline void writeDictionaries(const std::string& dir, const CaseSpec& s)
{
    writeFile(dir + "/system/controlDict", controlDictText(s));
    writeFile(dir + "/system/mpsBlockParticlesDict", blockDictText(s));
    writeFile(dir + "/system/mpsSchemes", "ppeSourceModel " + s.source + ";\nfreeSurfaceModel " + s.freeSurface +
                                              ";\n" +
                                              (s.gradient.empty() ? "" : "pressureGradientModel " + s.gradient + ";\n"));
    writeFile(dir + "/system/mpsSolution",
              "solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-8; relTol 0; maxIter 2000; } }\n");
    writeFile(dir + "/constant/transportProperties", "rho [1 -3 0 0 0 0 0] 1000;\nnu [0 2 -1 0 0 0 0] 0;\n");
    writeFile(dir + "/constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    if (!s.motion.empty()) writeFile(dir + "/constant/motionProperties", s.motion);
}

inline mps::BlockParticles generate(const CaseSpec& s)
{
    mps::Dictionary d = mps::Dictionary::readString(blockDictText(s), "system/mpsBlockParticlesDict");
    return mps::generateBlockParticles(d, 1000, 9.81);
}

// Writes the 0 folder and constant/particleProperties, as mpsBlockParticles does.
inline void writeParticles(const std::string& dir, const mps::BlockParticles& bp)
{
    const mps::Particles& P = bp.particles;
    mps::writeTimeFolderAtomically(dir, "0", [&](const std::string& t) {
        auto h = [&](const char* cls, const char* obj) { return mps::FieldHeader{cls, obj, "0", mps::WriteFormat::ascii}; };
        mps::writeVectorField(t + "/positions", h("vectorField", "positions"), P.x, P.y, 15);
        mps::writeVectorField(t + "/U", h("vectorField", "U"), P.u, P.v, 15);
        mps::writeScalarField(t + "/p", h("scalarField", "p"), P.p, 15);
        mps::writeLabelField(t + "/particleType", h("labelField", "particleType"), P.type);
    });
    writeFile(dir + "/constant/particleProperties",
              "l0 " + num(bp.l0) + ";\ndomainMin (" + num(bp.domainMin.x) + " " + num(bp.domainMin.y) +
                  " 0);\ndomainMax (" + num(bp.domainMax.x) + " " + num(bp.domainMax.y) + " 0);\n");
}

inline void writeCase(const std::string& dir, const CaseSpec& s)
{
    writeDictionaries(dir, s);
    writeParticles(dir, generate(s));
}

// Keeps particles for which keep(x, y, type) is true (order, so type blocks, kept).
inline void filterParticles(mps::Particles& P, const std::function<bool(double, double, int)>& keep)
{
    mps::Particles Q;
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (!keep(P.x[i], P.y[i], P.type[i])) continue;
        Q.x.push_back(P.x[i]);
        Q.y.push_back(P.y[i]);
        Q.u.push_back(P.u[i]);
        Q.v.push_back(P.v[i]);
        Q.p.push_back(P.p[i]);
        Q.type.push_back(P.type[i]);
    }
    Q.countTypes();
    P = Q;
}

// Silences std::cout (the solver's per-step log) for the scope.
class QuietCout {
public:
    QuietCout() : old_(std::cout.rdbuf(sink_.rdbuf())) {}
    ~QuietCout() { std::cout.rdbuf(old_); }

private:
    std::ostringstream sink_;
    std::streambuf* old_;
};

// The solver and its function objects in-process, stepped as mpsSloshingFoam does.
struct InProcessRun {
    mps::Time time;
    mps::MpsSolver solver;
    std::vector<std::unique_ptr<mps::FunctionObject>> functions;

    explicit InProcessRun(const std::string& dir)
        : time(dir), solver(time), functions(mps::FunctionObject::New(time.controlDict(), solver, time))
    {
        for (auto& fo : functions) fo->execute();
    }
    // One step; returns false when the run is over.
    bool step()
    {
        if (!time.running()) return false;
        QuietCout quiet;
        solver.setDeltaT();
        time.increment();
        solver.step();
        for (auto& fo : functions) fo->execute();
        return true;
    }
};

// Expects setting up the case `dir` with `functions` as controlDict's
// function objects to fail with an error that contains `what`.
inline void expectFunctionObjectError(const std::string& dir, CaseSpec s, const std::string& functions,
                                      const std::string& what)
{
    s.functions = functions;
    writeFile(dir + "/system/controlDict", controlDictText(s));
    try {
        QuietCout quiet;
        InProcessRun run(dir);
        ADD_FAILURE() << "no error, expected " << what;
    } catch (const mps::FoamError& e) {
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

// The solver executable on `dir`, output to dir/log.<tag>; returns its exit status.
inline int runSolver(const std::string& dir, const std::string& tag = "mpsSloshingFoam")
{
    std::string cmd = "cd '" + dir + "' && OMP_NUM_THREADS=1 '" MPS_SOLVER "' > log." + tag + " 2>&1";
    return std::system(cmd.c_str());
}

} // namespace sloshTest
