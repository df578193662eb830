// Traditional source (METHOD.md eq. 9): -∇²p = relaxation ρ/Δt² (n* - n0)/n0.
// Koshizuka's textbook code relaxes the term by 0.2; 1 is the literal eq. 9.

#include "PpeSourceModel.hpp"

namespace mps {

class NumberDensitySource : public PpeSourceModel {
public:
    NumberDensitySource(const Dictionary& coeffs, const MpsParameters& params)
        : n0_(params.numberDensity.n0),
          relaxation_(coeffs.getCheckedOrDefault<double>("relaxation", 0.2,
                                                         [](const double& v) { return v > 0 && v <= 1; },
                                                         "relaxation must be in (0, 1]"))
    {
    }
    void source(const MpsFields& f, double dt, double rho, std::vector<double>& b) const override
    {
        const double c = relaxation_ * rho / (dt * dt) / n0_;
        const std::size_t n = f.particles.nUnknowns();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) b[i] = c * (f.n[i] - n0_);
    }
    std::string describe() const override
    {
        return "numberDensity (eq. 9), relaxation " + std::to_string(relaxation_);
    }
    bool divergenceDriven() const override { return false; }

private:
    double n0_, relaxation_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(PpeSourceModel, NumberDensitySource, numberDensity)

} // namespace mps
