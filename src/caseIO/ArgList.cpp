#include "ArgList.hpp"
#include "../dictionary/FoamError.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef MPSFOAM_VERSION
#define MPSFOAM_VERSION "dev"
#endif

namespace mps {

namespace {
const std::vector<AppOption> commonOptions = {
    {"case", "dir", "Case directory (default is the current directory)"},
    {"help", "", "Print this usage and exit"},
    {"version", "", "Print the version and exit"},
};
[[noreturn]] void usageError(const std::string& app, const std::string& msg)
{
    std::cerr << "\n--> FOAM FATAL ERROR:\n" << msg << "\n\nRun '" << app << " -help' for usage.\n";
    std::exit(1);
}
} // namespace

std::string ArgList::version() { return MPSFOAM_VERSION; }

ArgList::ArgList(int argc, char** argv, AppInfo info) : info_(std::move(info))
{
    for (int i = 0; i < argc; ++i) commandLine_ += (i ? " " : "") + std::string(argv[i]);
    auto lookup = [&](const std::string& n) -> const AppOption* {
        for (const auto& o : commonOptions)
            if (o.name == n) return &o;
        for (const auto& o : info_.options)
            if (o.name == n) return &o;
        return nullptr;
    };
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1]))) {
            std::string n = a.substr(a[1] == '-' ? 2 : 1);
            const AppOption* o = lookup(n);
            if (!o) usageError(info_.name, "Unknown option '" + a + "'");
            if (o->argument.empty()) {
                options_[n] = "";
            } else {
                if (i + 1 >= argc) usageError(info_.name, "Option '" + a + "' needs an argument <" + o->argument + ">");
                options_[n] = argv[++i];
            }
        } else {
            args_.push_back(a);
        }
    }
    if (found("help")) {
        printHelp();
        std::exit(0);
    }
    if (found("version")) {
        std::cout << info_.name << " (mpsFoam) " << version() << '\n';
        std::exit(0);
    }
    if (args_.size() < info_.positional.size())
        usageError(info_.name, "Expected argument <" + info_.positional[args_.size()] + ">");
    if (args_.size() > info_.positional.size())
        usageError(info_.name, "Unexpected argument '" + args_[info_.positional.size()] + "'");
    if (found("case")) case_ = options_["case"];
    if (!std::filesystem::is_directory(case_))
        usageError(info_.name, "Case directory '" + case_ + "' does not exist");
}

const std::string& ArgList::option(const std::string& o) const
{
    auto it = options_.find(o);
    if (it == options_.end()) throw FoamError("Option -" + o + " was not given");
    return it->second;
}

std::string ArgList::optionOr(const std::string& o, const std::string& def) const
{
    auto it = options_.find(o);
    return it == options_.end() ? def : it->second;
}

void ArgList::printHelp() const
{
    std::cout << "\nUsage: " << info_.name << " [OPTIONS]";
    for (const auto& p : info_.positional) std::cout << " <" << p << ">";
    std::cout << "\n\n" << info_.synopsis << "\n\nOptions:\n";
    auto show = [](const AppOption& o) {
        std::string head = "  -" + o.name + (o.argument.empty() ? "" : " <" + o.argument + ">");
        std::cout << std::left << std::setw(24) << head << ' ' << o.help << '\n';
    };
    for (const auto& o : info_.options) show(o);
    for (const auto& o : commonOptions) show(o);
    if (!info_.dictionaries.empty()) {
        std::cout << "\nReads:\n";
        for (const auto& d : info_.dictionaries) std::cout << "  " << d << '\n';
    }
    std::cout << "\nmpsFoam " << version() << "\n\n";
}

void ArgList::printBanner() const
{
    char host[256] = "localhost";
    gethostname(host, sizeof host - 1);
    std::time_t now = std::time(nullptr);
    char date[64], clock[64];
    std::strftime(date, sizeof date, "%b %d %Y", std::localtime(&now));
    std::strftime(clock, sizeof clock, "%H:%M:%S", std::localtime(&now));
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  mpsFoam: Moving Particle Semi-implicit method, OpenFOAM-style cases\n"
              << "  Version: " << version() << "\n"
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Build  : " << version() << "\n"
              << "Exec   : " << commandLine_ << "\n"
              << "Date   : " << date << "\n"
              << "Time   : " << clock << "\n"
              << "Host   : " << host << "\n"
              << "PID    : " << getpid() << "\n"
              << "Case   : " << std::filesystem::absolute(case_).lexically_normal().string() << "\n"
              << "nThreads : " << threads << " (OMP_NUM_THREADS)\n"
              << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
              << std::flush;  // a run killed before its first step still shows what it was
}

int runGuarded(int (*body)(int, char**), int argc, char** argv)
{
    try {
        return body(argc, argv);
    } catch (const FoamError& e) {
        std::cout.flush();
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n\n    From " << argv[0] << "\n\nFOAM exiting\n\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "\n--> FOAM FATAL ERROR (internal):\n" << e.what() << "\n\nFOAM exiting\n\n";
        return 1;
    }
}

} // namespace mps
