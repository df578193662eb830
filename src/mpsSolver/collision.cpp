// Collision correction (Koshizuka type): fluid pairs approaching closer than
// `distance` l0 exchange momentum along their line of centres with restitution
// e; a wall or dummy neighbour is immovable. Jacobi form (all corrections from
// the same velocities) so the result does not depend on thread order.

#include "MpsSolver.hpp"

#include <cmath>

namespace mps {

void MpsSolver::collide(double dt)
{
    auto s = profile_.time(Stage::collision);
    Particles& P = f_.particles;
    const std::size_t nf = P.nFluid;
    const double dc = settings_.collisionDistance * params_.l0, dc2 = dc * dc;
    const double e1 = 1.0 + settings_.restitution;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nf; ++i) {
        double du = 0, dv = 0;
        for (const int* it = f_.neighbours.begin(i); it != f_.neighbours.end(i); ++it) {
            std::size_t j = static_cast<std::size_t>(*it);
            double dx = P.x[j] - P.x[i], dy = P.y[j] - P.y[i];
            double r2 = dx * dx + dy * dy;
            if (r2 >= dc2 || r2 <= 0) continue;
            double r = std::sqrt(r2), ex = dx / r, ey = dy / r;
            double approach = (P.u[i] - P.u[j]) * ex + (P.v[i] - P.v[j]) * ey;
            if (approach <= 0) continue;
            // Equal masses share the impulse; a boundary particle takes none of it.
            double share = P.type[j] == fluid ? 0.5 : 1.0;
            double k = e1 * share * approach;
            du -= k * ex;
            dv -= k * ey;
        }
        du_[i] = du;
        dv_[i] = dv;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nf; ++i) {
        P.u[i] += du_[i];
        P.v[i] += dv_[i];
        P.x[i] += dt * du_[i];
        P.y[i] += dt * dv_[i];
    }
}

} // namespace mps
