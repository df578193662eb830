// mpsBlockParticles: writes the initial time folder and
// constant/particleProperties from system/mpsBlockParticlesDict.

#include "caseIO/ArgList.hpp"
#include "caseIO/CaseChecks.hpp"
#include "caseIO/FieldIO.hpp"
#include "caseIO/TimeFolders.hpp"
#include "dictionary/Dimensioned.hpp"
#include "particles/BlockParticles.hpp"
#include "particles/MemoryBudget.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace mps;

namespace {

// Above this many particles the run is refused without -force: a case that
// big is most likely an l0 typo, and it takes hours per simulated second.
constexpr double maxParticles = 5e6;

void printEstimate(const BlockEstimate& e)
{
    std::cout << "Estimate: at most " << static_cast<long long>(e.fluid) << " fluid and "
              << static_cast<long long>(e.boundary) << " wall/dummy particles; about " << formatBytes(e.generatorBytes)
              << " of memory here, " << formatBytes(e.fileBytes) << " of field files, "
              << formatBytes(e.solverBytes) << " of memory for mpsSloshingFoam\n";
}

// The bounds -force lifts: the particle count, the memory of the generator
// and of the solver against what this machine has available.
void checkEstimate(const BlockEstimate& e)
{
    const std::string force = "Use a larger l0 in system/mpsBlockParticlesDict, or -force to generate anyway.";
    if (e.particles() > maxParticles)
        throw FoamError("system/mpsBlockParticlesDict would give about " + std::to_string(static_cast<long long>(e.particles())) +
                        " particles, more than the limit of " + std::to_string(static_cast<long long>(maxParticles)) +
                        "\n  " + force);
    requireMemory(e.generatorBytes, "Generating " + std::to_string(static_cast<long long>(e.particles())) + " particles", force);
    requireMemory(e.solverBytes,
                  "mpsSloshingFoam, for " + std::to_string(static_cast<long long>(e.particles())) + " particles,", force);
}

// Time folders other than the one written whose particle count differs from
// the new layout: a later run starting from one of them would not match
// constant/particleProperties (the solver refuses it).
void warnStaleTimes(const std::string& caseDir, const std::string& written, std::size_t n)
{
    std::string stale;
    for (const auto& t : listTimes(caseDir)) {
        if (t.name == written) continue;
        const std::string pos = caseDir + "/" + t.name + "/positions";
        long m = -1;
        try {
            m = readFieldSize(pos, "vectorField");
        } catch (const FoamError&) {
        }
        if (m != static_cast<long>(n)) stale += " " + t.name;
    }
    if (!stale.empty())
        std::cout << "--> Warning: time folders" << stale << " hold another particle layout than the one written now ("
                  << n << " particles);\n    mpsSloshingFoam refuses to start from them. Remove them "
                  << "(foamListTimes -rm, or the case's Allclean).\n";
}

int run(int argc, char** argv)
{
    ArgList args(argc, argv,
                 {"mpsBlockParticles",
                  "Generate particles on a square lattice: a rectangular tank (wall and dummy layers)\n"
                  "and fluid blocks. Writes the start time folder and constant/particleProperties.",
                  {{"time", "value", "Time value (>= 0) of the folder to write (default 0)"},
                   {"force", "", "Generate past the particle-count and memory bounds"}},
                  {"system/mpsBlockParticlesDict", "constant/transportProperties (rho)", "constant/g"},
                  {}});
    args.printBanner();
    const std::string c = args.caseDir();
    const std::string name = timeFolderName(args.optionOr("time", "0"), "-time");
    Dictionary dict = Dictionary::readFile(c + "/system/mpsBlockParticlesDict", "system/mpsBlockParticlesDict");
    Dictionary transport = Dictionary::readFile(c + "/constant/transportProperties", "constant/transportProperties");
    Dictionary g = Dictionary::readFile(c + "/constant/g", "constant/g");
    checkDimensions(g, "dimensions", dims::acceleration);
    checkDimensions(g, "value", dims::acceleration);
    const double rho = getDimensioned<double>(transport, "rho", dims::density);
    requireWritableFolder(c, "The case folder");
    requireWritableFolder(c + "/constant", "The case's constant folder");

    const BlockEstimate estimate = estimateBlockParticles(dict);
    printEstimate(estimate);
    if (args.found("force")) std::cout << "-force: the particle-count and memory bounds are not applied\n";
    else checkEstimate(estimate);

    BlockParticles bp = generateBlockParticles(dict, rho, mag(g.get<Vector>("value")));
    const Particles& P = bp.particles;
    warnStaleTimes(c, name, P.size());

    writeTimeFolderAtomically(c, name, [&](const std::string& dir) {
        auto h = [&](const char* cls, const char* obj) { return FieldHeader{cls, obj, name, WriteFormat::ascii}; };
        writeVectorField(dir + "/positions", h("vectorField", "positions"), P.x, P.y, 12);
        writeVectorField(dir + "/U", h("vectorField", "U"), P.u, P.v, 12);
        writeScalarField(dir + "/p", h("scalarField", "p"), P.p, 12);
        writeLabelField(dir + "/particleType", h("labelField", "particleType"), P.type);
    });
    std::ostringstream pp;
    pp.precision(12);
    pp << foamFileHeader({"dictionary", "particleProperties", "constant", WriteFormat::ascii})
       << "// Written by mpsBlockParticles from system/mpsBlockParticlesDict\n"
       << "l0              " << bp.l0 << ";\n"
       << "domainMin       (" << bp.domainMin.x << ' ' << bp.domainMin.y << " 0);\n"
       << "domainMax       (" << bp.domainMax.x << ' ' << bp.domainMax.y << " 0);\n"
       << "nFluid          " << P.nFluid << ";\n"
       << "nWall           " << P.nWall << ";\n"
       << "nDummy          " << P.nDummy << ";\n";
    writeFileAtomically(c + "/constant/particleProperties", pp.str());

    std::cout << "Particles: " << P.nFluid << " fluid, " << P.nWall << " wall, " << P.nDummy << " dummy, "
              << P.size() << " in all\nl0 = " << bp.l0 << " m\nWrote time " << name
              << " and constant/particleProperties\n\nEnd\n";
    return 0;
}

} // namespace

int main(int argc, char** argv) { return runGuarded(run, argc, argv); }
