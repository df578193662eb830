#pragma once
// Command line of an application, OpenFOAM style: -case DIR, -help, -version,
// plus the application's own options.

#include <map>
#include <string>
#include <vector>

namespace mps {

struct AppOption {
    std::string name;      // without the leading '-'
    std::string argument;  // empty for a flag
    std::string help;
};

struct AppInfo {
    std::string name;
    std::string synopsis;
    std::vector<AppOption> options;
    std::vector<std::string> dictionaries;  // files read, listed by -help
    std::vector<std::string> positional;    // names of required positional arguments
};

class ArgList {
public:
    // Parses argv; prints help/version and exits 0 when asked, or prints the
    // error and exits 1 on a bad command line.
    ArgList(int argc, char** argv, AppInfo info);

    const std::string& caseDir() const { return case_; }
    bool found(const std::string& option) const { return options_.count(option) != 0; }
    const std::string& option(const std::string& option) const;
    std::string optionOr(const std::string& option, const std::string& def) const;
    const std::vector<std::string>& args() const { return args_; }
    const AppInfo& info() const { return info_; }

    // OpenFOAM-like banner: build, exec, date, case, nProcs.
    void printBanner() const;
    static std::string version();

private:
    void printHelp() const;

    AppInfo info_;
    std::string case_ = ".";
    std::map<std::string, std::string> options_;
    std::vector<std::string> args_;
    std::string commandLine_;
};

// Runs body, turning errors into an OpenFOAM-style fatal message and exit code 1.
int runGuarded(int (*body)(int, char**), int argc, char** argv);

} // namespace mps
