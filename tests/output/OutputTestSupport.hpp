#pragma once
// Cases for the output tests: a copy of the small hydrostatic tutorial in a
// scratch folder, edited with mpsDictionary, run with the real applications
// (in the foreground or as a child process to signal), and readers for what
// they wrote (time folders, the .pvd collection, probe files).

#include "caseIO/TimeFolders.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace mpsOutputTest {

namespace fs = std::filesystem;

inline std::string readText(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

inline int shell(const std::string& cmd) { return std::system(cmd.c_str()); }

// The hydrostatic tank (l0 = 0.01, ~1500 particles, ~4 ms a step) with
// VTK output, ending at `endTime` and writing every `writeInterval` s.
class Case {
public:
    explicit Case(const std::string& name, double endTime = 0.05, double writeInterval = 0.01)
    {
        std::string tmpl = (fs::temp_directory_path() / ("mpsOutputTest_" + name + ".XXXXXX")).string();
        std::vector<char> buf(tmpl.begin(), tmpl.end());
        buf.push_back('\0');
        if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
        root_ = buf.data();
        dir_ = root_ / "tank";  // the case name gives the VTK file names
        fs::create_directories(dir_);
        for (const char* d : {"system", "constant"})
            fs::copy(fs::path(MPS_SOURCE_DIR) / "tutorials/hydrostatic/tank2D" / d, dir_ / d, fs::copy_options::recursive);
        set("startFrom=startTime, startTime=0, stopAt=endTime, endTime=" + num(endTime) +
            ", writeControl=adjustableRunTime, writeInterval=" + num(writeInterval) +
            ", purgeWrite=0, writeFormat=binary, functions.vtk.type=vtkWrite");
    }
    ~Case()
    {
        std::error_code ec;
        if (!::testing::Test::HasFailure()) fs::remove_all(root_, ec);
        else std::cout << "case kept for inspection: " << dir_ << '\n';
    }
    Case(const Case&) = delete;
    Case& operator=(const Case&) = delete;

    const fs::path& dir() const { return dir_; }
    fs::path operator/(const std::string& rel) const { return dir_ / rel; }
    std::string str() const { return dir_.string(); }

    // mpsDictionary -set on a file of the case (controlDict by default).
    void set(const std::string& entries, const std::string& file = "system/controlDict") const
    {
        std::string cmd = std::string(MPS_DICTIONARY) + " '" + (dir_ / file).string() + "' -set '" + entries + "' >/dev/null";
        if (shell(cmd) != 0) throw std::runtime_error("mpsDictionary -set failed: " + entries);
    }
    void writeFile(const std::string& rel, const std::string& text) const
    {
        fs::create_directories((dir_ / rel).parent_path());
        std::ofstream(dir_ / rel) << text;
    }
    // mpsBlockParticles: the 0 folder.
    void generate() const
    {
        std::string cmd = std::string(MPS_BLOCKPARTICLES) + " -case '" + str() + "' > '" + (dir_ / "log.mpsBlockParticles").string() + "' 2>&1";
        if (shell(cmd) != 0) throw std::runtime_error("mpsBlockParticles failed in " + str());
    }
    // Copies the whole case (results too) into a sibling folder of the same name.
    void copyTo(const Case& other) const
    {
        fs::remove_all(other.dir_);
        fs::copy(dir_, other.dir_, fs::copy_options::recursive);
    }

    static std::string num(double v)
    {
        std::ostringstream os;
        os.precision(17);
        os << v;
        return os.str();
    }

private:
    fs::path root_, dir_;
};

// The solver as a child process, output appended to `log`.
inline pid_t spawnSolver(const Case& c, const std::string& log, int threads = 1)
{
    pid_t pid = fork();
    if (pid == 0) {
        setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
        int fd = open((c / log).c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        execl(MPS_SOLVER, "mpsSloshingFoam", "-case", c.str().c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

// Exit status, or -signal when the child was killed.
inline int waitChild(pid_t pid)
{
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

inline int runSolver(const Case& c, const std::string& log = "log.mpsSloshingFoam", int threads = 1)
{
    return waitChild(spawnSolver(c, log, threads));
}

inline int countOf(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

// Waits until the log shows `steps` time steps (false on timeout or exit).
inline bool waitForSteps(const Case& c, const std::string& log, int steps, pid_t pid, double timeout = 30)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (std::chrono::steady_clock::now() < end) {
        if (countOf(readText(c / log), "\nTime = ") >= steps) return true;
        if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

struct PvdEntry {
    double time;
    std::string file;
};

inline std::vector<PvdEntry> readPvd(const Case& c)
{
    std::vector<PvdEntry> out;
    std::string text = readText(c / "VTK/tank.pvd");
    std::regex ds("<DataSet[^>]*timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[1]), (*it)[2]});
    return out;
}

inline std::vector<std::string> timeNames(const Case& c)
{
    std::vector<std::string> n;
    for (const auto& t : mps::listTimes(c.str())) n.push_back(t.name);
    return n;
}

// Exact time value of a written time (uniform/time).
inline double timeValue(const Case& c, const std::string& name)
{
    std::smatch m;
    std::string text = readText(c / name / "uniform/time");
    if (!std::regex_search(text, m, std::regex("\\nvalue\\s+([^;]+);"))) return -1;
    return std::stod(m[1]);
}

// First column (time) of the data lines of a postProcessing file.
inline std::vector<double> columnTimes(const fs::path& file)
{
    std::vector<double> t;
    std::istringstream in(readText(file));
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') t.push_back(std::strtod(line.c_str(), nullptr));
    return t;
}

inline std::vector<std::string> hiddenEntries(const Case& c)
{
    std::vector<std::string> h;
    for (const auto& de : fs::directory_iterator(c.dir()))
        if (de.path().filename().string().rfind(".mpsTmp.", 0) == 0) h.push_back(de.path().filename().string());
    return h;
}

} // namespace mpsOutputTest
