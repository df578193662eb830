// mpsSloshingFoam: transient incompressible free-surface flow in a (moving)
// tank by the improved MPS method of Zhang & Wan (see docs and METHOD.md).

#include "caseIO/ArgList.hpp"
#include "caseIO/StopSignal.hpp"
#include "caseIO/Time.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "mpsSolver/MpsSolver.hpp"

#include <chrono>
#include <ctime>
#include <iostream>

using namespace mps;

namespace {

int run(int argc, char** argv)
{
    ArgList args(argc, argv,
                 {"mpsSloshingFoam",
                  "Transient free-surface flow in a tank by the MPS method (semi-implicit,\n"
                  "run-time selectable PPE source, free-surface detection, gradient and tank motion).",
                  {},
                  {"system/controlDict", "system/mpsSchemes", "system/mpsSolution", "constant/transportProperties",
                   "constant/g", "constant/particleProperties (written by mpsBlockParticles)",
                   "constant/motionProperties (optional)", "<startTime>/{positions,U,p,particleType}"},
                  {}});
    args.printBanner();
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();

    std::cout << "Create time\n\n";
    Time runTime(args.caseDir());
    std::cout << "Create particles\n\n";
    MpsSolver solver(runTime);
    solver.printSetup(std::cout);
    auto functions = FunctionObject::New(runTime.controlDict(), solver, runTime);
    solver.setWriteHook([&](const Particles& P, const std::vector<char>& surface, double t) {
        for (auto& fo : functions) fo->write(P, surface, t);
    });
    for (auto& fo : functions) fo->execute();
    installStopSignalHandlers();

    std::cout << "Starting time loop\n\n";
    while (runTime.running()) {
        solver.setDeltaT();
        runTime.increment();
        std::cout << "Time = " << runTime.timeName() << "\n\n";
        std::cout << "deltaT = " << runTime.deltaT() << "  Courant Number max = "
                  << solver.maxSpeed() * runTime.deltaT() / solver.parameters().l0 << '\n';
        solver.step();
        for (auto& fo : functions) fo->execute();
        bool signalled = stopSignalReceived() != 0;
        if (runTime.writeTime() || signalled) solver.write();
        double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
        std::cout << "ExecutionTime = " << cpu << " s  ClockTime = " << static_cast<long>(wall + 0.5) << " s\n\n";
        if (signalled) {
            std::cout << "Signal " << stopSignalReceived() << " received: wrote time " << runTime.timeName()
                      << " and stopped\n";
            break;
        }
        runTime.readIfModified();
    }
    solver.profile().print(std::cout);
    std::cout << "\nSteps " << solver.steps() << ", mean PPE iterations "
              << (solver.steps() ? double(solver.totalSolverIterations()) / double(solver.steps()) : 0.0) << "\n";
    std::cout << "WallTime = " << std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()
              << " s\n";
    std::cout << "\nEnd\n\n";
    return 0;
}

} // namespace

int main(int argc, char** argv) { return runGuarded(run, argc, argv); }
