// interfaceHeight: free-surface elevation at gauge positions (OpenFOAM's
// `type interfaceHeight; locations ((x y z) ...);`). At each gauge x (tank
// frame), the elevation is the highest fluid particle within ±l0 of x whose
// number density is at least `minDensity` n0 (default 0.5; spray and thin
// jets have fewer neighbours and do not count), plus l0/2 because a particle
// stands for a cell of size l0. Heights are measured from the tank bottom
// (domainMin.y) in the tank frame. A gauge outside the tank (by more than
// l0) is warned about at the start and written as nan. Written to postProcessing/<name>/<t0>/height.dat.

#include "FunctionObject.hpp"
#include "Sampling.hpp"
#include "caseIO/Time.hpp"
#include "mpsSolver/MpsSolver.hpp"

#include <cmath>
#include <iomanip>

namespace mps {

double interfaceElevation(const MpsFields& f, const MotionModel& m, const RigidMotion& state, double gaugeX,
                          double l0, double nMin, double bottom)
{
    const Particles& P = f.particles;
    double top = -1e300;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        if (f.n[i] < nMin) continue;
        double x0, y0;
        m.restPosition(state, P.x[i], P.y[i], x0, y0);
        if (std::abs(x0 - gaugeX) <= l0 && y0 > top) top = y0;
    }
    return top > -1e300 ? top + 0.5 * l0 - bottom : 0.0;
}

class InterfaceHeight : public FunctionObject {
public:
    InterfaceHeight(const std::string& name, const Dictionary& dict, const MpsSolver& solver, const Time& time)
        : FunctionObject(name, dict, time), solver_(solver), locations_(dict.get<std::vector<Vector>>("locations")),
          minDensity_(dict.getCheckedOrDefault<double>("minDensity", 0.5, [](const double& v) { return v >= 0 && v < 1; },
                                                       "minDensity must be in [0, 1)"))
    {
        if (locations_.empty()) dict.failValue("locations", "give at least one location");
        // Only x places a gauge (it is a vertical line through the tank).
        outside_ = locationsOutside(name, locations_, solver.domainMin(), solver.domainMax(), solver.parameters().l0, false);
        if (openOutput(os_, "height.dat")) {
            for (std::size_t k = 0; k < locations_.size(); ++k)
                os_ << "# Location " << k << " (" << locations_[k].x << ' ' << locations_[k].y << ' ' << locations_[k].z << ")\n";
            os_ << "# Time";
            for (std::size_t k = 0; k < locations_.size(); ++k) os_ << " h" << k;
            os_ << '\n';
        }
        os_ << std::setprecision(8);
    }
    void sample() override
    {
        const MotionModel& m = solver_.motion();
        const RigidMotion state = m.at(time_.value());
        const double l0 = solver_.parameters().l0, nMin = minDensity_ * solver_.parameters().numberDensity.n0;
        os_ << time_.timeName();
        for (std::size_t k = 0; k < locations_.size(); ++k)
            os_ << ' '
                << (outside_[k] ? std::nan("")
                                : interfaceElevation(solver_.fields(), m, state, locations_[k].x, l0, nMin,
                                                     solver_.domainMin().y));
        os_ << '\n';
        os_.flush();
    }

private:
    const MpsSolver& solver_;
    std::vector<Vector> locations_;
    std::vector<char> outside_;  // outside the tank: written as nan
    double minDensity_;
    std::ofstream os_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObject, InterfaceHeight, interfaceHeight)

} // namespace mps
