// Neighbour-count criterion (METHOD.md eq. 14, Tanaka): surface if N < β N0,
// N the number of neighbours within the number-density radius.

#include "FreeSurfaceModel.hpp"

namespace mps {

class NeighbourCountSurface : public FreeSurfaceModel {
public:
    NeighbourCountSurface(const Dictionary& coeffs, const MpsParameters& params)
        : N0_(params.numberDensity.N0),
          beta_(coeffs.getCheckedOrDefault<double>("beta", 0.85, [](const double& v) { return v > 0 && v < 1; },
                                                   "beta must be in (0, 1)"))
    {
    }
    bool needsNeighbourCount() const override { return true; }
    void detect(MpsFields& f) const override
    {
        const std::size_t n = f.particles.nUnknowns();
        const double limit = beta_ * N0_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) f.surface[i] = f.count[i] < limit;
    }
    std::string describe() const override { return "neighbourCount (eq. 14), beta " + std::to_string(beta_); }

private:
    double N0_, beta_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FreeSurfaceModel, NeighbourCountSurface, neighbourCount)

} // namespace mps
