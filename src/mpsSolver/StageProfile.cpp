#include "StageProfile.hpp"

#include <iomanip>
#include <ostream>

namespace mps {

const char* StageProfile::name(Stage s)
{
    switch (s) {
    case Stage::neighbourSearch: return "neighbour search";
    case Stage::motion: return "tank motion";
    case Stage::viscosity: return "viscosity";
    case Stage::explicitStep: return "explicit step";
    case Stage::collision: return "collision";
    case Stage::shifting: return "shifting";
    case Stage::numberDensity: return "number density";
    case Stage::freeSurface: return "free surface";
    case Stage::ppeAssembly: return "PPE assembly";
    case Stage::ppeSolve: return "PPE solve";
    case Stage::correction: return "correction";
    case Stage::output: return "output";
    case Stage::count: break;
    }
    return "?";
}

void StageProfile::print(std::ostream& os, long steps) const
{
    double total = 0;
    for (double s : seconds_) total += s;
    const double perStep = steps > 0 ? 1e3 / static_cast<double>(steps) : 0.0;
    os << "\nStage profile (wall time)\n";
    os << "    " << std::left << std::setw(18) << "stage" << std::right << std::setw(10) << "seconds" << std::setw(8)
       << "%" << std::setw(10) << "calls" << std::setw(12) << "ms/step" << '\n';
    for (std::size_t i = 0; i < seconds_.size(); ++i) {
        os << "    " << std::left << std::setw(18) << name(static_cast<Stage>(i)) << std::right << std::fixed
           << std::setprecision(3) << std::setw(10) << seconds_[i] << std::setprecision(1) << std::setw(8)
           << (total > 0 ? 100 * seconds_[i] / total : 0.0) << std::setw(10) << calls_[i] << std::setprecision(3)
           << std::setw(12) << seconds_[i] * perStep << '\n';
    }
    os << "    " << std::left << std::setw(18) << "total" << std::right << std::fixed << std::setprecision(3)
       << std::setw(10) << total << std::setw(8) << "" << std::setw(10) << "" << std::setw(12) << total * perStep << '\n';
    os << std::defaultfloat << std::setprecision(6);
}

} // namespace mps
