#include "Particles.hpp"
#include "dictionary/FoamError.hpp"

#include <string>

namespace mps {

void Particles::countTypes()
{
    nFluid = nWall = nDummy = 0;
    int last = fluid;
    for (std::size_t i = 0; i < size(); ++i) {
        int t = type[i];
        if (t < fluid || t > dummy)
            throw FoamError("particleType of particle " + std::to_string(i) + " is " + std::to_string(t) +
                            "; valid types are 0 (fluid), 1 (wall), 2 (dummy)");
        if (t < last)
            throw FoamError("Particles are not ordered fluid, wall, dummy (particle " + std::to_string(i) +
                            "); regenerate the initial time with mpsBlockParticles");
        last = t;
        (t == fluid ? nFluid : t == wall ? nWall : nDummy)++;
    }
}

} // namespace mps
