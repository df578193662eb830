// Particle shifting after the correction (particleShiftingModel): positions
// only, velocities are kept. The neighbour list is made complete for the
// moved positions first, since the model sums over it.

#include "MpsSolver.hpp"

namespace mps {

void MpsSolver::shiftParticles(double dt)
{
    rebuildIfMovedTooFar();
    auto s = profile_.time(Stage::shifting);
    Particles& P = f_.particles;
    shifting_->shift(f_, dt, du_, dv_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        P.x[i] += du_[i];
        P.y[i] += dv_[i];
    }
}

} // namespace mps
