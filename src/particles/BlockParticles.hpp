#pragma once
// Particle generation the way blockMesh makes a mesh: a square lattice of
// spacing l0, a rectangular tank of wall and dummy layers, fluid blocks.

#include "Particles.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

struct BlockParticles {
    Particles particles;
    double l0 = 0;
    Vector domainMin, domainMax;  // where fluid may be (tank interior; open tanks extend upwards)
};

// Reads system/mpsBlockParticlesDict (see README) and builds the particles;
// rho and |g| are used for the optional hydrostatic initial pressure.
BlockParticles generateBlockParticles(const Dictionary& dict, double rho, double g);

} // namespace mps
