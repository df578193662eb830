// Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012), "Incompressible
// smoothed particle hydrodynamics for free-surface flows: a generalised diffusion-
// based algorithm for stability and validations for impulsive flows and
// propagating waves", J. Comput. Phys. 231:1499-1523:
//   δr_i = -D_i ∇C_i,   D_i = A l0 |u_i| Δt,
// with the particle concentration gradient in MPS form,
//   ∇C_i = (d/n0) Σ_j r_ij/|r_ij|² W_ij   (zero on the lattice),
// so particles drift from crowded to sparse places at a rate tied to how far
// they move in the step. Wall and dummy particles count in ∇C: a fluid particle
// pressed against a wall is moved off it.
// Free-surface particles are not shifted: their ∇C points into the fluid (the
// missing half of the kernel), and shifting along it would spread the surface.
// (Lind et al. keep the tangential part there; Xu et al. 2009 do as here.)
// Each shift is capped at `maxShift` l0.

#include "ParticleShiftingModel.hpp"
#include "mpsOperators/Operators.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mps {

class FickianShifting : public ParticleShiftingModel {
public:
    FickianShifting(const Dictionary& coeffs, const MpsParameters& params)
        : l0_(params.l0), re_(params.reNumberDensity), n0_(params.numberDensity.n0),
          A_(coeffs.getCheckedOrDefault<double>("coefficient", 2.0, [](const double& v) { return v > 0 && v <= 10; },
                                                "the shifting coefficient A must be in (0, 10] (Lind et al. use 1-6)")),
          maxShift_(coeffs.getCheckedOrDefault<double>("maxShift", 0.2, [](const double& v) { return v > 0 && v <= 0.5; },
                                                       "maxShift (× l0) must be in (0, 0.5]"))
    {
    }

    void shift(const MpsFields& f, double dt, std::vector<double>& sx, std::vector<double>& sy) const override
    {
        const Particles& P = f.particles;
        const double scale = dimension / n0_, cap = maxShift_ * l0_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < P.nFluid; ++i) {
            sx[i] = sy[i] = 0;
            if (f.surface[i]) continue;
            double cx, cy;
            gradientSum(P.x, P.y, f.neighbours, i, re_, allNeighbours, [](std::size_t) { return 1.0; }, cx, cy);
            const double D = A_ * l0_ * std::sqrt(P.u[i] * P.u[i] + P.v[i] * P.v[i]) * dt;
            double dx = -D * scale * cx, dy = -D * scale * cy;
            const double d = std::sqrt(dx * dx + dy * dy);
            if (d > cap) {
                dx *= cap / d;
                dy *= cap / d;
            }
            sx[i] = dx;
            sy[i] = dy;
        }
    }

    std::string describe() const override
    {
        std::ostringstream os;
        os << "fickian (Lind et al. 2012), coefficient " << A_ << ", maxShift " << maxShift_ << " l0, surface not shifted";
        return os.str();
    }

private:
    double l0_, re_, n0_, A_, maxShift_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(ParticleShiftingModel, FickianShifting, fickian)

} // namespace mps
