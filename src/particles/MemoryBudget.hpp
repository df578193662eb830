#pragma once
// How much memory a particle count needs, and how much the machine has: the
// generator and the solver refuse, before allocating, a case that cannot be
// held instead of ending in std::bad_alloc or the kernel's OOM killer.

#include <cstddef>
#include <string>

namespace mps {

// Peak bytes mpsSloshingFoam holds per particle: the fields and their
// last-good copy, the neighbour list (about 180 candidates a row at re 4 l0
// plus the skin), the PPE matrix and the solver's work vectors. Measured
// 2.2 kB (peak RSS above the 21 MB of an empty run) on the DSME tank at
// l0 = 0.004 and 0.002 (19,287 and 73,749 particles); rounded up.
constexpr double solverBytesPerParticle = 3000;

// Physical memory the process may still use: MemAvailable of /proc/meminfo,
// capped by a cgroup limit when there is one. A very large number when unknown.
double availableMemoryBytes();

// "1.5 GB", "320 MB", "12 kB".
std::string formatBytes(double bytes);

// Throws a FoamError when `bytes` exceed the available memory; `what` says
// what needs it ("mpsSloshingFoam for 2000000 particles") and `fix` what to do.
void requireMemory(double bytes, const std::string& what, const std::string& fix);

} // namespace mps
