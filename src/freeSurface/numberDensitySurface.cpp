// Number-density criterion (METHOD.md eq. 13): surface if n* < β n0.

#include "FreeSurfaceModel.hpp"

namespace mps {

class NumberDensitySurface : public FreeSurfaceModel {
public:
    NumberDensitySurface(const Dictionary& coeffs, const MpsParameters& params)
        : n0_(params.numberDensity.n0),
          beta_(coeffs.getCheckedOrDefault<double>("beta", 0.97, [](const double& v) { return v > 0 && v < 1; },
                                                   "beta must be in (0, 1)"))
    {
    }
    void detect(MpsFields& f) const override
    {
        const std::size_t n = f.particles.nUnknowns();
        const double limit = beta_ * n0_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) f.surface[i] = f.n[i] < limit;
    }
    std::string describe() const override { return "numberDensity (eq. 13), beta " + std::to_string(beta_); }

private:
    double n0_, beta_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FreeSurfaceModel, NumberDensitySurface, numberDensity)

} // namespace mps
