#pragma once
// Helpers for tests that build particles from dictionary text or run a case.

#include "mpsSolver/MpsFields.hpp"
#include "mpsOperators/Operators.hpp"
#include "particles/BlockParticles.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace mpsTest {

inline mps::MpsParameters parameters(double l0)
{
    mps::MpsParameters p;
    p.l0 = l0;
    p.reNumberDensity = 2.1 * l0;
    p.reGradient = 2.1 * l0;
    p.reLaplacian = 4.0 * l0;
    p.numberDensity = mps::latticeConstants(l0, p.reNumberDensity);
    p.gradient = mps::latticeConstants(l0, p.reGradient);
    p.laplacian = mps::latticeConstants(l0, p.reLaplacian);
    return p;
}

// A resting block of water in an open tank, from mpsBlockParticlesDict text.
inline mps::Particles restingBlock(double l0, double width, double depth, double height)
{
    std::string text = "l0 " + std::to_string(l0) + ";\ntank { min (0 0 0); max (" + std::to_string(width) + " " +
                       std::to_string(height) + " 0); roof no; }\nfluid { water { min (0 0 0); max (" +
                       std::to_string(width) + " " + std::to_string(depth) + " 0); } }\n";
    mps::Dictionary d = mps::Dictionary::readString(text, "system/mpsBlockParticlesDict");
    return mps::generateBlockParticles(d, 1000, 9.81).particles;
}

// Fills neighbours, n and count as the solver does before detection.
inline void prepare(mps::MpsFields& f, const mps::MpsParameters& p)
{
    const auto& P = f.particles;
    f.neighbours.build(P.x, P.y, P.nUnknowns(), p.reLaplacian);
    f.n.assign(P.nUnknowns(), 0);
    f.count.assign(P.nUnknowns(), 0);
    f.surface.assign(P.nUnknowns(), 0);
    mps::numberDensity(P.x, P.y, f.neighbours, P.nUnknowns(), p.reNumberDensity, f.n);
    mps::neighbourCount(P.x, P.y, f.neighbours, P.nUnknowns(), p.reNumberDensity, f.count);
}

// Copies a tutorial case into a fresh temporary folder.
inline std::string copyCase(const std::string& tutorial, const std::string& name)
{
    namespace fs = std::filesystem;
    fs::path dst = fs::temp_directory_path() / ("mpsTest_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dst);
    fs::create_directories(dst);
    for (const char* d : {"system", "constant"})
        fs::copy(fs::path(MPS_SOURCE_DIR) / "tutorials" / tutorial / d, dst / d, fs::copy_options::recursive);
    return dst.string();
}

inline int run(const std::string& cmd) { return std::system(cmd.c_str()); }

} // namespace mpsTest
