#include "FunctionObject.hpp"
#include "Sampling.hpp"
#include "caseIO/Time.hpp"
#include "caseIO/TimeFolders.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

FunctionObject::FunctionObject(const std::string& name, const Dictionary& dict, const Time& time)
    : name_(name), time_(time)
{
    // adjustableRunTime is accepted so OpenFOAM dictionaries run, but a
    // function object never shortens a step: it samples the first step at or
    // after each interval, like runTime.
    std::string wc = dict.getWordOf("writeControl", {"timeStep", "writeTime", "outputTime", "runTime", "adjustableRunTime"},
                                    "timeStep");
    control_ = wc == "timeStep"                       ? Control::timeStep
             : wc == "writeTime" || wc == "outputTime" ? Control::writeTime
                                                       : Control::runTime;
    interval_ = dict.getCheckedOrDefault<double>("writeInterval", 1, [](const double& v) { return v > 0; },
                                                 "writeInterval must be > 0");
    if (control_ == Control::timeStep && interval_ != std::floor(interval_))
        dict.failValue("writeInterval", "with writeControl timeStep it is a number of steps (an integer)");
}

bool FunctionObject::due()
{
    if (!started_) {  // the start time is always sampled
        started_ = true;
        if (control_ == Control::runTime)
            lastIndex_ = static_cast<long>(std::floor((time_.value() - time_.beginTime()) / interval_ + 1e-9));
        return true;
    }
    switch (control_) {
    case Control::timeStep: return time_.timeIndex() % static_cast<long>(interval_) == 0;
    case Control::writeTime: return time_.writeTime();
    case Control::runTime: {
        long k = static_cast<long>(std::floor((time_.value() - time_.beginTime()) / interval_ + 1e-9));
        if (k <= lastIndex_) return false;
        lastIndex_ = k;
        return true;
    }
    }
    return false;
}

void FunctionObject::execute()
{
    if (due()) sample();
}

std::vector<std::unique_ptr<FunctionObject>> FunctionObject::New(const Dictionary& controlDict, const MpsSolver& solver,
                                                                 const Time& time)
{
    std::vector<std::unique_ptr<FunctionObject>> out;
    const Entry* fe = controlDict.find("functions");
    if (!fe) return out;
    if (!fe->isDict()) throw FoamError("'functions' in system/controlDict must be a dictionary\n  at " + fe->where());
    for (const auto& e : fe->dict().entries()) {
        if (!e->isDict()) continue;  // OpenFOAM allows plain entries (e.g. libs) here
        const Dictionary& d = e->dict();
        std::string type = d.get<std::string>("type");
        if (!d.getOrDefault<bool>("enabled", true)) continue;
        out.push_back(Table::New("functionObject", type, d.entry("type").where(), e->keyword(), d, solver, time));
    }
    return out;
}

bool FunctionObject::openOutput(std::ofstream& os, const std::string& file)
{
    fs::path base = fs::path(time_.caseDir()) / "postProcessing" / name_;
    const double t0 = time_.startTime();
    // Continue the file of the run being restarted, if there is one.
    fs::path existing;
    double best = -1e300;
    std::error_code ec;
    for (const auto& de : fs::directory_iterator(base, ec)) {
        std::string n = de.path().filename().string();
        char* end = nullptr;
        double v = std::strtod(n.c_str(), &end);
        if (end && *end == '\0' && v <= t0 + 1e-12 && v > best && fs::exists(de.path() / file)) {
            best = v;
            existing = de.path() / file;
        }
    }
    if (!existing.empty()) {
        std::ifstream in(existing);
        std::ostringstream kept;
        for (std::string line; std::getline(in, line);) {
            if (!line.empty() && line[0] != '#') {
                double t = std::strtod(line.c_str(), nullptr);
                if (t >= t0 - 1e-12) break;
            }
            kept << line << '\n';
        }
        in.close();
        writeFileAtomically(existing.string(), kept.str());
        os.open(existing, std::ios::app);
        return false;
    }
    fs::path dir = base / time_.timeName(t0);
    fs::create_directories(dir);
    os.open(dir / file);
    if (!os) throw FoamError("Cannot write " + (dir / file).string());
    return true;
}

std::vector<char> locationsOutside(const std::string& name, const std::vector<Vector>& locations, const Vector& lo,
                                   const Vector& hi, double tolerance, bool checkY)
{
    std::vector<char> outside(locations.size(), 0);
    for (std::size_t k = 0; k < locations.size(); ++k) {
        const Vector& p = locations[k];
        outside[k] = p.x < lo.x - tolerance || p.x > hi.x + tolerance ||
                     (checkY && (p.y < lo.y - tolerance || p.y > hi.y + tolerance)) || !std::isfinite(mag(p));
        if (outside[k])
            std::cout << "--> FOAM Warning: " << name << ": location " << k << " " << p << " is outside the tank ("
                      << lo.x << ' ' << lo.y << ") - (" << hi.x << ' ' << hi.y
                      << ") of constant/particleProperties (tank frame); it is written as nan.\n"
                      << "    Fix the location in system/controlDict (functions." << name << ").\n";
    }
    return outside;
}

} // namespace mps
