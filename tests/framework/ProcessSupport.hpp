#pragma once
// Running an application as a separate process, with its exit status and
// output, under a time and memory bound so that a hang or a runaway
// allocation fails the test instead of stalling or exhausting the machine.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace mpsTest {

struct ProcessResult {
    int status = -1;  // exit status; -1 when killed by a signal (a crash)
    std::string out;  // stdout and stderr together
};

inline std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// exe args... in the current directory (or in cwd when given). With
// timeoutSeconds > 0, timeout(1) kills it after that long (status 124) and
// the address space is capped at 4 GB.
inline ProcessResult runProcess(const std::string& exe, const std::vector<std::string>& args,
                                int timeoutSeconds = 0, const std::string& cwd = "")
{
    std::string cmd = shellQuote(exe);
    for (const auto& a : args) cmd += " " + shellQuote(a);
    if (timeoutSeconds > 0) cmd = "ulimit -v 4000000; exec timeout " + std::to_string(timeoutSeconds) + " " + cmd;
    if (!cwd.empty()) cmd = "cd " + shellQuote(cwd) + " && " + cmd;
    cmd = "(" + cmd + ") 2>&1";
    ProcessResult r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) {
        ADD_FAILURE() << "popen failed for " << cmd;
        return r;
    }
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    // A shell reports a child killed by a signal as 128 + signal.
    if (r.status > 128 && r.status != 124) r.status = -1;
    return r;
}

} // namespace mpsTest
