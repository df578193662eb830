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
// Sizes are checked first: an inverted or zero-size tank or fluid block, a
// block outside the tank and an l0 larger than half the tank are errors.
BlockParticles generateBlockParticles(const Dictionary& dict, double rho, double g);

// What generateBlockParticles would make, computed from the dictionary alone
// (the same checks, no allocation), so that a huge case is refused up front.
struct BlockEstimate {
    double fluid = 0;     // upper bound (overlapping blocks count once in the real run)
    double boundary = 0;  // wall and dummy, exact
    double generatorBytes = 0, fileBytes = 0, solverBytes = 0;
    double particles() const { return fluid + boundary; }
};
BlockEstimate estimateBlockParticles(const Dictionary& dict);

} // namespace mps
