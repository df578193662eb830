// Data safety and run control of a running solver: a failure never touches
// the start folder, restarts name their times cleanly, a broken controlDict
// saved into a running case is a warning, the log survives a kill, and long
// runs print progress lines.

#include "OutputTestSupport.hpp"

#include <map>

using namespace mpsOutputTest;

namespace {

// Every file under `dir` (relative path -> bytes).
std::map<std::string, std::string> snapshot(const fs::path& dir)
{
    std::map<std::string, std::string> files;
    for (const auto& de : fs::recursive_directory_iterator(dir))
        if (de.is_regular_file()) files[fs::relative(de.path(), dir).string()] = readText(de.path());
    return files;
}

std::string fatalMessage(const std::string& log)
{
    const auto p = log.find("FOAM FATAL ERROR");
    return p == std::string::npos ? log.substr(log.size() > 3000 ? log.size() - 3000 : 0) : log.substr(p);
}

// Runs c, which must fail in its first step, and checks that the start
// folder `start` is byte for byte as it was and no other time appeared.
void expectFirstStepFailureKeepsStart(const Case& c, const std::string& start, const std::string& cause)
{
    const auto before = snapshot(c / start);
    const auto timesBefore = timeNames(c);
    ASSERT_EQ(runSolver(c, "log.fail"), 1) << readText(c / "log.fail");
    const std::string log = readText(c / "log.fail");
    EXPECT_NE(log.find(cause), std::string::npos) << fatalMessage(log);
    EXPECT_NE(log.find("The last good state is the start time " + start + ", left unchanged."), std::string::npos)
        << fatalMessage(log);
    EXPECT_TRUE(snapshot(c / start) == before) << "the start folder " << start << " was rewritten";
    EXPECT_EQ(timeNames(c), timesBefore);
    EXPECT_TRUE(hiddenEntries(c).empty());
}

void replaceFirstVector(const Case& c, const std::string& field, const std::string& value)
{
    std::string text = readText(c / field);
    const auto p = text.find("\n(\n(");
    ASSERT_NE(p, std::string::npos) << field << " is not an ascii vector field";
    const auto end = text.find('\n', p + 3);
    text.replace(p + 3, end - (p + 3), value);
    c.writeFile(field, text);
}

// Waits until the log contains `what` (false on timeout or exit).
bool waitForLog(const Case& c, const std::string& log, const std::string& what, pid_t pid, double timeout = 30)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (std::chrono::steady_clock::now() < end) {
        if (readText(c / log).find(what) != std::string::npos) return true;
        if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

// Replaces controlDict the way an editor saves it (new file, then rename),
// so the solver never reads a half-written file.
void saveControlDict(const Case& c, const std::string& text)
{
    c.writeFile("system/.controlDict.new", text);
    fs::rename(c / "system/.controlDict.new", c / "system/controlDict");
}

} // namespace

TEST(StartFolder, SafetyStopInTheFirstStepLeavesItUntouched)
{
    Case c("firstStepSafety", 0.02, 0.01);
    c.generate();
    c.set("MPS.maxSpeed=1e-6", "system/mpsSolution");
    expectFirstStepFailureKeepsStart(c, "0", "exceeds maxSpeed");
}

TEST(StartFolder, SolverFailureInTheFirstStepLeavesItUntouched)
{
    Case c("firstStepSolver", 0.02, 0.01);
    c.generate();
    c.set("solvers.p.maxIter=1", "system/mpsSolution");
    expectFirstStepFailureKeepsStart(c, "0", "did not converge");
}

TEST(StartFolder, FailureInTheFirstStepOfARestartLeavesTheRestartTimeUntouched)
{
    Case c("restartFailure", 0.004, 0.002);
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    ASSERT_EQ(timeNames(c).back(), "0.004");
    c.set("startFrom=latestTime, endTime=0.01");
    c.set("solvers.p.maxIter=1", "system/mpsSolution");
    expectFirstStepFailureKeepsStart(c, "0.004", "did not converge");
}

TEST(StartFolder, AWriteWithTheStartFoldersNameIsRefused)
{
    // Times below 1e-12 are all named 0: the first write would replace 0/.
    Case c("startNameClash", 5e-13, 1);
    c.set("deltaT=1e-13, adjustTimeStep=no, writeControl=timeStep, writeInterval=1");
    c.generate();
    const auto before = snapshot(c / "0");
    ASSERT_EQ(runSolver(c, "log.fail"), 1) << readText(c / "log.fail");
    const std::string log = readText(c / "log.fail");
    EXPECT_NE(log.find("Time 1e-13 would be written as time folder '0', the start time of this run, which is never "
                       "overwritten"),
              std::string::npos)
        << fatalMessage(log);
    EXPECT_TRUE(snapshot(c / "0") == before) << "the start folder was rewritten";
    EXPECT_EQ(timeNames(c), std::vector<std::string>{"0"});
    EXPECT_TRUE(hiddenEntries(c).empty());
}

TEST(StartFolder, InfInTheStartVelocityIsNotCalledNonConvergence)
{
    // Whether the field check at start-up or the pressure equation catches
    // it, the message is about the value, and 0/ stays as it was.
    Case c("infVelocity", 0.02, 0.01);
    c.generate();
    replaceFirstVector(c, "0/U", "(inf 0 0)");
    const auto before = snapshot(c / "0");
    ASSERT_EQ(runSolver(c, "log.fail"), 1);
    const std::string log = readText(c / "log.fail");
    EXPECT_EQ(log.find("Raise solvers.p.maxIter"), std::string::npos) << fatalMessage(log);
    EXPECT_NE(log.find("inf"), std::string::npos) << fatalMessage(log);
    EXPECT_TRUE(snapshot(c / "0") == before);
    EXPECT_EQ(timeNames(c), std::vector<std::string>{"0"});
}

TEST(Restart, BinaryRestartNamesItsTimesCleanly)
{
    // The restart time and the write times after it keep the names of an
    // uninterrupted run: no near-duplicate such as 0.0050000000000000001.
    Case c("binaryNames", 0.005, 0.001);
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const auto start = snapshot(c / "0.005");
    c.set("startFrom=latestTime, endTime=0.008");
    ASSERT_EQ(runSolver(c, "log.restart"), 0) << readText(c / "log.restart");
    EXPECT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.001", "0.002", "0.003", "0.004", "0.005", "0.006",
                                                      "0.007", "0.008"}));
    EXPECT_TRUE(snapshot(c / "0.005") == start) << "the restart rewrote its start time";
    EXPECT_EQ(readText(c / "log.restart").find("Increased the timePrecision"), std::string::npos);
}

TEST(Restart, AnInfiniteVelocityMakesNoNearDuplicateOfTheRestartTime)
{
    // An infinite speed gave a zero step: time stood still, the precision
    // was raised to 17 digits and the failure wrote 0.0050000000000000001
    // next to 0.005.
    Case c("infRestart", 0.005, 0.005);
    c.set("writeFormat=ascii");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    replaceFirstVector(c, "0.005/U", "(inf 0 0)");
    c.set("startFrom=latestTime, endTime=0.01, writeFormat=binary");
    const auto start = snapshot(c / "0.005");
    ASSERT_EQ(runSolver(c, "log.restart"), 1);
    const std::string log = readText(c / "log.restart");
    EXPECT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.005"}));
    EXPECT_EQ(log.find("Increased the timePrecision"), std::string::npos) << fatalMessage(log);
    EXPECT_EQ(log.find("Raise solvers.p.maxIter"), std::string::npos) << fatalMessage(log);
    EXPECT_TRUE(snapshot(c / "0.005") == start);
}

TEST(RunTimeModifiable, ABrokenControlDictIsAWarningAndTheRunGoesOn)
{
    Case c("brokenControlDict", 100.0, 0.004);
    c.generate();
    const std::string good = readText(c / "system/controlDict");
    pid_t pid = spawnSolver(c, "log.mpsSloshingFoam");
    ASSERT_TRUE(waitForLog(c, "log.mpsSloshingFoam", "\nTime = 0.004\n", pid)) << readText(c / "log.mpsSloshingFoam");

    // A syntax error (an unclosed brace), then a bad value.
    std::string broken = good;
    broken.replace(broken.find("stopAt"), 6, "oops\n{\nstopAt");
    saveControlDict(c, broken);
    ASSERT_TRUE(waitForLog(c, "log.mpsSloshingFoam", "cannot re-read system/controlDict", pid))
        << readText(c / "log.mpsSloshingFoam");
    std::string badValue = good;
    badValue.replace(badValue.find("writeControl"), 12, "writeControl sometimes;\nwriteControl_");
    saveControlDict(c, badValue);
    ASSERT_TRUE(waitForLog(c, "log.mpsSloshingFoam", "sometimes", pid)) << readText(c / "log.mpsSloshingFoam");

    // Fixed, and asked to stop: the run ends as a stopAt writeNow run does.
    std::string stop = good;
    stop.replace(stop.find("stopAt"), 6, "stopAt writeNow;\n//");
    saveControlDict(c, stop);
    const int status = waitChild(pid);
    const std::string log = readText(c / "log.mpsSloshingFoam");
    ASSERT_EQ(status, 0) << log.substr(log.size() > 4000 ? log.size() - 4000 : 0);
    EXPECT_EQ(countOf(log, "--> FOAM Warning: cannot re-read system/controlDict; keeping the previous settings"), 2);
    EXPECT_NE(log.find("controlDict:"), std::string::npos) << "the warning names the file and line";
    EXPECT_NE(log.find("stopAt changed: stopping"), std::string::npos);
    EXPECT_NE(log.find("\nEnd\n"), std::string::npos);
    EXPECT_EQ(log.find("FOAM FATAL"), std::string::npos);
    // Steps went on under the broken file, with the previous settings, and
    // the last one was written.
    const auto warned = log.find("cannot re-read"), stopped = log.find("stopAt changed");
    EXPECT_GE(countOf(log.substr(warned, stopped - warned), "\nTime = "), 2);
    const auto names = timeNames(c);
    const auto last = log.rfind("\nTime = ") + 8;
    EXPECT_EQ(names.back(), log.substr(last, log.find('\n', last) - last));
}

TEST(Log, AKilledRunHasItsBannerAndSetUpInTheLog)
{
    // Killed right after its first step was written: without flushing, the
    // log would still be empty (all of it sitting in the stdout buffer).
    Case c("killedLog", 100.0, 1);
    c.set("writeControl=timeStep, writeInterval=1");
    c.generate();
    pid_t pid = spawnSolver(c, "log.mpsSloshingFoam");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!fs::exists(c / "0.001") && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    kill(pid, SIGKILL);
    ASSERT_EQ(waitChild(pid), -SIGKILL);
    ASSERT_TRUE(fs::exists(c / "0.001"));
    const std::string log = readText(c / "log.mpsSloshingFoam");
    for (const char* what : {"Exec   : ", "Create time", "ppeSourceModel", "Active effects:", "Safety limits:",
                             "Starting time loop", "Time = 0.001"})
        EXPECT_NE(log.find(what), std::string::npos) << what << " missing from the log:\n" << log;
}

TEST(Progress, LinesWithTimePercentRateAndEta)
{
    Case c("progress", 0.02, 0.01);
    c.set("progressInterval=1e-9");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const std::string log = readText(c / "log.mpsSloshingFoam");
    std::regex line("\\nProgress: t = ([0-9.e-]+) s \\(([0-9.]+) %\\), ([0-9.]+) steps/s, ETA (\\d\\d):(\\d\\d):(\\d\\d)\\n");
    std::vector<double> t, pc;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it) {
        t.push_back(std::stod((*it)[1]));
        pc.push_back(std::stod((*it)[2]));
        EXPECT_GT(std::stod((*it)[3]), 0.0);
    }
    ASSERT_GE(t.size(), 10u) << log.substr(0, 4000);
    EXPECT_EQ(t.size(), static_cast<std::size_t>(countOf(log, "\nTime = "))) << "one line a step at this interval";
    EXPECT_NEAR(pc.back(), 100.0, 1e-9);
    EXPECT_NEAR(t.back(), 0.02, 1e-9);
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(pc[k], 100 * t[k] / 0.02, 0.051) << t[k];
}

TEST(Progress, OffWithZeroAndCheckedWhenInvalid)
{
    Case c("progressOff", 0.005, 0.005);
    c.set("progressInterval=0");
    c.generate();
    ASSERT_EQ(runSolver(c), 0);
    EXPECT_EQ(readText(c / "log.mpsSloshingFoam").find("Progress:"), std::string::npos);

    Case bad("progressBad", 0.005, 0.005);
    bad.set("progressInterval=-1");
    bad.generate();
    ASSERT_EQ(runSolver(bad), 1);
    const std::string log = readText(bad / "log.mpsSloshingFoam");
    EXPECT_NE(log.find("progressInterval"), std::string::npos) << log;
    EXPECT_NE(log.find("0 switches them off"), std::string::npos) << log;
}
