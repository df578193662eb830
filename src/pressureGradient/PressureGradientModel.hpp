#pragma once
// Pressure gradient, run-time selected by `pressureGradientModel` in
// system/mpsSchemes. Evaluated for fluid particles from the pressure of every
// neighbour (dummy particles carry the pressure the solver gave them).

#include "mpsFields/MpsFields.hpp"
#include "mpsOperators/Operators.hpp"
#include "runTimeSelection/RunTimeSelection.hpp"

#include <cmath>

namespace mps {

class PressureGradientModel {
public:
    using Table = RunTimeSelectionTable<PressureGradientModel, const Dictionary&, const MpsParameters&>;
    virtual ~PressureGradientModel() = default;

    static std::unique_ptr<PressureGradientModel> New(const Dictionary& schemes, const MpsParameters& params)
    {
        return selectModel<PressureGradientModel>(schemes, "pressureGradientModel", "corrected", params);
    }

    // ∇p for the fluid rows, from the pressure array p (all particles).
    virtual void gradient(const MpsFields& f, const std::vector<double>& p, std::vector<double>& gx,
                          std::vector<double>& gy) const = 0;
    virtual std::string describe() const = 0;

protected:
    // Σ term(j) r_ij/|r_ij|² W_ij over i's neighbours within re that take part
    // in the gradient (mps::gradientSum); the forms differ only in the pair
    // pressure term(j).
    template<class PairTerm>
    static void pairSum(const MpsFields& f, std::size_t i, double re, PairTerm&& term, double& sx, double& sy)
    {
        const Particles& P = f.particles;
        gradientSum(P.x, P.y, f.neighbours, i, re, f.gradientLimit, term, sx, sy);
    }
};

} // namespace mps
