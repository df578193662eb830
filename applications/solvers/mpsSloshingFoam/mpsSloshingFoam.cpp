// mpsSloshingFoam: transient incompressible free-surface flow in a (moving)
// tank by the improved MPS method of Zhang & Wan (see docs and METHOD.md).

#include "caseIO/ArgList.hpp"
#include "caseIO/Progress.hpp"
#include "caseIO/StopSignal.hpp"
#include "caseIO/Time.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "mpsSolver/MpsSolver.hpp"

#include <sys/resource.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>

using namespace mps;

namespace {

// A bad progressInterval in a re-read controlDict is a warning: the run goes on.
void rereadProgressInterval(const Time& runTime, Progress& progress)
{
    progress.setEndTime(runTime.endTime());
    try {
        progress.setInterval(Progress::readInterval(runTime.controlDict()));
    } catch (const FoamError& e) {
        std::cout << "--> FOAM Warning: " << e.what() << "\n    Keeping the previous progressInterval.\n";
    }
}

int run(int argc, char** argv)
{
    ArgList args(argc, argv,
                 {"mpsSloshingFoam",
                  "Transient free-surface flow in a tank by the MPS method (semi-implicit,\n"
                  "run-time selectable PPE source, free-surface detection, gradient and tank motion).\n"
                  "Exit status: 0 finished, 1 error (input, safety limit, solver failure),\n"
                  "128+N stopped by signal N after writing the current time (130 SIGINT, 143 SIGTERM).",
                  {},
                  {"system/controlDict", "system/mpsSchemes", "system/mpsSolution", "constant/transportProperties",
                   "constant/g", "constant/particleProperties (written by mpsBlockParticles)",
                   "constant/motionProperties (optional)", "<startTime>/{positions,U,p,particleType}"},
                  {}});
    args.printBanner();
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();

    std::cout << "Create time\n\n" << std::flush;
    Time runTime(args.caseDir());
    std::cout << "Create particles\n\n" << std::flush;
    MpsSolver solver(runTime);
    solver.printSetup(std::cout);
    auto functions = FunctionObject::New(runTime.controlDict(), solver, runTime);
    solver.setWriteHook([&](const Particles& P, const std::vector<char>& surface, double t) {
        for (auto& fo : functions) fo->write(P, surface, t);
    });
    for (auto& fo : functions) fo->execute();
    Progress progress(runTime.value(), runTime.endTime());
    progress.setInterval(Progress::readInterval(runTime.controlDict()));
    installStopSignalHandlers();

    // The log is flushed at each step, so a crash or a kill leaves it complete up to there.
    std::cout << "Starting time loop\n\n" << std::flush;
    int status = 0;
    while (runTime.running()) {
        solver.setDeltaT();
        runTime.increment();
        std::cout << "Time = " << runTime.timeName() << "\n\n";
        std::cout << "deltaT = " << runTime.deltaT() << "  Courant Number max = "
                  << solver.maxSpeed() * runTime.deltaT() / solver.parameters().l0 << '\n' << std::flush;
        solver.step();
        for (auto& fo : functions) fo->execute();
        const int sig = stopSignalReceived();
        if (runTime.writeTime() || sig) solver.write();
        double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
        progress.update(std::cout, runTime.value(), solver.steps());
        std::cout << "ExecutionTime = " << cpu << " s  ClockTime = " << static_cast<long>(wall + 0.5) << " s\n\n"
                  << std::flush;
        if (sig) {
            status = stopSignalExitStatus(sig);
            std::cout << "Signal " << sig << " (SIG" << stopSignalName(sig) << ") received: wrote time "
                      << runTime.timeName() << " and stopped; exit status " << status << "\n";
            break;
        }
        if (runTime.readIfModified()) rereadProgressInterval(runTime, progress);
    }
    solver.profile().print(std::cout, solver.steps());
    std::cout << "\nSteps " << solver.steps() << ", mean PPE iterations "
              << (solver.steps() ? double(solver.totalSolverIterations()) / double(solver.steps()) : 0.0) << "\n";
    if (const std::string s = solver.pressureSolver().summary(); !s.empty()) std::cout << s << '\n';
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);  // ru_maxrss: kB on Linux
    const double particles = static_cast<double>(std::max<std::size_t>(solver.fields().particles.size(), 1));
    std::cout << "Peak memory = " << static_cast<double>(usage.ru_maxrss) / 1024.0 << " MB ("
              << 1024.0 * static_cast<double>(usage.ru_maxrss) / particles << " bytes per particle), threads "
              << omp_get_max_threads() << "\n";
    std::cout << "WallTime = " << std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()
              << " s\n";
    std::cout << "\nEnd\n\n" << std::flush;
    return status;
}

} // namespace

int main(int argc, char** argv) { return runGuarded(run, argc, argv); }
