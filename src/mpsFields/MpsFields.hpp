#pragma once
// The shared state, below the models and the solver: what the model families
// see, the MPS constants of the case and the per-particle working fields of
// the current step.

#include "mpsOperators/Kernel.hpp"
#include "particles/NeighbourList.hpp"
#include "particles/Particles.hpp"

#include <vector>

namespace mps {

// Radii (absolute, m) and the lattice constants of each radius.
struct MpsParameters {
    double l0 = 0;
    double reNumberDensity = 0, reGradient = 0, reLaplacian = 0;
    LatticeConstants numberDensity, gradient, laplacian;
    double rhoG = 0;  // ρ |g|: the hydrostatic pressure gradient (Pa/m)
    double rhoGx = 0, rhoGy = 0;  // ρ g: its components (Pa/m)
    // ρ g·Δr: the hydrostatic pressure gained over the displacement Δr = (dx, dy).
    double hydrostaticHead(double dx, double dy) const { return rhoGx * dx + rhoGy * dy; }
    // The case's longest step (s): maxDeltaT under adjustTimeStep, else deltaT; 0 when none is set.
    double longestStep = 0;
    double laplacianSupport = 0;  // Σ a_ij over the lattice within the Laplacian radius
};

struct MpsFields {
    Particles particles;
    NeighbourList neighbours;       // rows: fluid and wall particles
    std::vector<double> n;          // n* at the number-density radius (unknown rows)
    std::vector<int> count;         // neighbour count (only when a model needs it)
    std::vector<char> surface;      // free-surface flag, Dirichlet p = 0 (unknown rows)
    std::vector<double> surfaceVector;  // |F| (surfaceVector model only)
    // Neighbours with index >= this are left out of the pressure gradient
    // (the dummies, when they carry no pressure).
    std::size_t gradientLimit = 0;
    // `wallPressure neumann`: walls are not PPE unknowns; every fluid row sees
    // a wall neighbour at its own pressure plus the hydrostatic increment.
    bool neumannWalls = false;
    // `surfacePressure ghost`: a compressed free-surface fluid particle is a
    // PPE unknown whose missing support holds p = 0 beyond it; the source
    // models leave its number-density deficit out (that is the truncation).
    bool surfaceUnknowns = false;
    bool ghostRow(std::size_t i) const { return surfaceUnknowns && i < particles.nFluid && surface[i]; }
};

} // namespace mps
