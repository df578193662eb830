// probes: pressure at points fixed to the tank (OpenFOAM's `type probes;
// fields (p); probeLocations ((x y z) ...);`). A probe reads the kernel-
// weighted mean pressure of the fluid and wall particles within `radius`
// (default 2.1 l0) of the point, W = R/r - 1 as in the MPS kernel; with no
// particle in range (a dry sensor) it reads 0. A location outside the tank
// (by more than l0) is warned about at the start and written as nan, as
// OpenFOAM's probes do for a location outside the mesh. Dummy particles are left out:
// their pressure is only a push for the gradient, not a solution of the PPE.
// Locations are given in the tank frame at rest and move with the tank.
//
// Written to postProcessing/<name>/<t0>/p in OpenFOAM's column format
// (probes.C): "# Probe k (x y z)" lines, a "# Probe 0 1 ..." and a "# Time"
// line, then one row per step, columns of width writePrecision + 7.

#include "FunctionObject.hpp"
#include "Sampling.hpp"
#include "caseIO/Time.hpp"
#include "mpsOperators/Kernel.hpp"
#include "mpsSolver/MpsSolver.hpp"

#include <cmath>
#include <iomanip>

namespace mps {

double probePressure(const Particles& P, double x, double y, double radius)
{
    double sw = 0, swp = 0;
    const double r2max = radius * radius;
    for (std::size_t i = 0; i < P.nUnknowns(); ++i) {
        double dx = P.x[i] - x, dy = P.y[i] - y, r2 = dx * dx + dy * dy;
        if (r2 >= r2max) continue;
        double w = weight(std::sqrt(r2), radius);
        sw += w;
        swp += w * P.p[i];
    }
    return sw > 0 ? swp / sw : 0.0;
}

class Probes : public FunctionObject {
public:
    Probes(const std::string& name, const Dictionary& dict, const MpsSolver& solver, const Time& time)
        : FunctionObject(name, dict, time), solver_(solver), locations_(dict.get<std::vector<Vector>>("probeLocations")),
          radius_(solver.parameters().l0 *
                  dict.getCheckedOrDefault<double>("radius", 2.1, [](const double& v) { return v > 0; }, "radius (× l0) must be > 0")),
          precision_(time.writePrecision()), width_(precision_ + 7)
    {
        auto fields = dict.getOrDefault<std::vector<std::string>>("fields", {"p"});
        for (const auto& fld : fields)
            if (fld != "p") dict.failValue("fields", "only the field p can be probed");
        if (locations_.empty()) dict.failValue("probeLocations", "give at least one location");
        // A probe on the wall line reads the wall particles: l0 of tolerance.
        outside_ = locationsOutside(name, locations_, solver.domainMin(), solver.domainMax(), solver.parameters().l0, true);
        if (openOutput(os_, "p")) writeHeader();
        os_ << std::setprecision(precision_);
    }
    void sample() override
    {
        const MotionModel& m = solver_.motion();
        RigidMotion state = m.at(time_.value());
        os_ << std::setw(width_) << time_.timeName();
        for (std::size_t k = 0; k < locations_.size(); ++k) {
            double x, y, u, v;
            m.place(state, locations_[k].x, locations_[k].y, x, y, u, v);
            const double p = outside_[k] ? std::nan("") : probePressure(solver_.fields().particles, x, y, radius_);
            os_ << ' ' << std::setw(width_) << p;
        }
        os_ << '\n';
        os_.flush();
    }

private:
    void writeHeader()
    {
        os_ << std::setprecision(precision_);
        for (std::size_t k = 0; k < locations_.size(); ++k)
            os_ << "# Probe " << k << " (" << locations_[k].x << ' ' << locations_[k].y << ' ' << locations_[k].z << ")\n";
        os_ << '#' << std::setw(width_ - 1) << "Probe";
        for (std::size_t k = 0; k < locations_.size(); ++k) os_ << ' ' << std::setw(width_) << k;
        os_ << "\n#" << std::setw(width_ - 1) << "Time" << '\n';
    }

    const MpsSolver& solver_;
    std::vector<Vector> locations_;
    std::vector<char> outside_;  // outside the tank: written as nan
    double radius_;
    int precision_, width_;
    std::ofstream os_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObject, Probes, probes)

} // namespace mps
