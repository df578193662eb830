// The paper's conservative gradient (METHOD.md eq. 4):
// ∇p_i = D/n0 Σ (p_j + p_i) r_ij/|r_ij|² W_ij. Pair forces are antisymmetric,
// so momentum is conserved. Negative pressures are clamped to zero when
// clampNegative is on (common practice: a tension would pull particles together).

#include "PressureGradientModel.hpp"
#include "mpsOperators/Operators.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

class ConservativeGradient : public PressureGradientModel {
public:
    ConservativeGradient(const Dictionary& coeffs, const MpsParameters& params)
        : n0_(params.gradient.n0), re_(params.reGradient), clamp_(coeffs.getOrDefault<bool>("clampNegative", true))
    {
    }
    void gradient(const MpsFields& f, const std::vector<double>& p, std::vector<double>& gx,
                  std::vector<double>& gy) const override
    {
        const double c = dimension / n0_, floor = clamp_ ? 0.0 : -1e300;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < f.particles.nFluid; ++i) {
            const double pi = std::max(p[i], floor);
            double sx, sy;
            pairSum(f, i, re_, [&](std::size_t j) { return std::max(p[j], floor) + pi; }, sx, sy);
            gx[i] = c * sx;
            gy[i] = c * sy;
        }
    }
    std::string describe() const override
    {
        return std::string("conservative (eq. 4)") + (clamp_ ? ", negative pressure clamped" : "");
    }

private:
    double n0_, re_;
    bool clamp_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(PressureGradientModel, ConservativeGradient, conservative)

} // namespace mps
