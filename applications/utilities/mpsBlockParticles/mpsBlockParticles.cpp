// mpsBlockParticles: writes the initial time folder and
// constant/particleProperties from system/mpsBlockParticlesDict.

#include "caseIO/ArgList.hpp"
#include "caseIO/FieldIO.hpp"
#include "caseIO/TimeFolders.hpp"
#include "particles/BlockParticles.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace mps;

namespace {

int run(int argc, char** argv)
{
    ArgList args(argc, argv,
                 {"mpsBlockParticles",
                  "Generate particles on a square lattice: a rectangular tank (wall and dummy layers)\n"
                  "and fluid blocks. Writes the start time folder and constant/particleProperties.",
                  {{"time", "name", "Time folder to write (default 0)"}},
                  {"system/mpsBlockParticlesDict", "constant/transportProperties (rho)", "constant/g"},
                  {}});
    args.printBanner();
    const std::string c = args.caseDir();
    Dictionary dict = Dictionary::readFile(c + "/system/mpsBlockParticlesDict", "system/mpsBlockParticlesDict");
    Dictionary transport = Dictionary::readFile(c + "/constant/transportProperties", "constant/transportProperties");
    Dictionary g = Dictionary::readFile(c + "/constant/g", "constant/g");
    BlockParticles bp = generateBlockParticles(dict, transport.get<double>("rho"), mag(g.get<Vector>("value")));
    const Particles& P = bp.particles;

    const std::string name = args.optionOr("time", "0");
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
