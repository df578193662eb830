// Interruption: SIGTERM/SIGINT finish the current step, write it (time
// folder, VTK file, .pvd entry) and stop with a message and the shell's exit
// status for the signal, 128 + N (143, 130), so scripts see the interruption;
// kill -9 at random moments, writes included, leaves only complete time
// folders and a readable .pvd, and startFrom latestTime carries on.

#include "OutputTestSupport.hpp"

#include "caseIO/FieldIO.hpp"

#include <random>
#include <set>

using namespace mpsOutputTest;

namespace {

// Every field of a time folder is present and readable, with one value per particle.
void expectComplete(const Case& c, const std::string& name)
{
    SCOPED_TRACE("time " + name);
    const std::string d = (c / name).string();
    std::vector<double> x, y, u, v;
    ASSERT_NO_THROW(mps::readVectorField(d + "/positions", x, y));
    ASSERT_NO_THROW(mps::readVectorField(d + "/U", u, v));
    EXPECT_EQ(u.size(), x.size());
    EXPECT_EQ(mps::readScalarField(d + "/p").size(), x.size());
    EXPECT_EQ(mps::readLabelField(d + "/particleType").size(), x.size());
    if (name == "0") return;  // written by mpsBlockParticles
    EXPECT_EQ(mps::readLabelField(d + "/freeSurface").size(), x.size());
    EXPECT_EQ(mps::readScalarField(d + "/nByN0").size(), x.size());
    EXPECT_GE(timeValue(c, name), 0.0) << "uniform/time unreadable";
}

// Sorted, each time once, every file there and (without purgeWrite, which
// deletes old folders but not their VTK files) a time folder for each.
void expectConsistentSeries(const Case& c, bool purged = false)
{
    const auto pvd = readPvd(c);
    std::set<std::string> folders;
    for (const auto& n : timeNames(c)) folders.insert(n);
    for (std::size_t k = 0; k < pvd.size(); ++k) {
        if (k > 0) {
            EXPECT_LT(pvd[k - 1].time, pvd[k].time) << "times out of order or repeated";
        }
        EXPECT_TRUE(fs::exists(c / "VTK" / pvd[k].file)) << pvd[k].file;
        const std::string name = pvd[k].file.substr(5, pvd[k].file.size() - 9);  // tank_<name>.vtp
        EXPECT_TRUE(purged || folders.count(name)) << "no time folder for " << pvd[k].file;
    }
}

std::string stopMessageTime(const std::string& log, int sig)
{
    std::smatch m;
    std::regex re("Signal " + std::to_string(sig) + " \\(SIG" + (sig == SIGTERM ? "TERM" : "INT") +
                  "\\) received: wrote time ([^ ]+) and stopped; exit status " + std::to_string(128 + sig));
    return std::regex_search(log, m, re) ? std::string(m[1]) : "";
}

// Stops a long run with `sig` after some steps and checks what it left.
void stopWith(int sig)
{
    Case c(sig == SIGTERM ? "sigterm" : "sigint", 100.0, 0.01);
    c.set("functions.probes.type=probes, functions.probes.probeLocations=((0.2 0.02 0))");
    c.generate();
    pid_t pid = spawnSolver(c, "log.mpsSloshingFoam");
    ASSERT_TRUE(waitForSteps(c, "log.mpsSloshingFoam", 25, pid)) << readText(c / "log.mpsSloshingFoam");
    kill(pid, sig);
    ASSERT_EQ(waitChild(pid), 128 + sig) << "documented: 130 for SIGINT, 143 for SIGTERM";

    const std::string log = readText(c / "log.mpsSloshingFoam");
    const std::string t = stopMessageTime(log, sig);
    ASSERT_FALSE(t.empty()) << log.substr(log.size() > 2000 ? log.size() - 2000 : 0);
    EXPECT_NE(log.find("\nEnd\n"), std::string::npos);
    EXPECT_EQ(timeNames(c).back(), t);
    expectComplete(c, t);
    EXPECT_TRUE(hiddenEntries(c).empty());
    ASSERT_FALSE(readPvd(c).empty());
    EXPECT_EQ(readPvd(c).back().file, "tank_" + t + ".vtp");
    EXPECT_EQ(readPvd(c).back().time, timeValue(c, t));

    // A clean restart from that time, a few steps on.
    c.set("startFrom=latestTime, endTime=" + Case::num(timeValue(c, t) + 0.005));
    ASSERT_EQ(runSolver(c, "log.restart"), 0) << readText(c / "log.restart");
    std::smatch m;
    const std::string rlog = readText(c / "log.restart");
    ASSERT_TRUE(std::regex_search(rlog, m, std::regex("\\nTime = ([^\\n]+)\\n")));
    EXPECT_GT(std::stod(m[1]), timeValue(c, t));
    expectConsistentSeries(c);
    auto pt = columnTimes(c / "postProcessing/probes/0/p");
    EXPECT_EQ(std::set<double>(pt.begin(), pt.end()).size(), pt.size()) << "a probe time appears twice";
}

} // namespace

TEST(Interrupt, SigtermWritesTheCurrentStepAndStops) { stopWith(SIGTERM); }

TEST(Interrupt, SigintWritesTheCurrentStepAndStops) { stopWith(SIGINT); }

TEST(Interrupt, KillNineLeavesOnlyCompleteTimesAndRestarts)
{
    // A time folder every step (and purging, which deletes folders) so that
    // many kills land inside a write or a delete.
    Case c("kill9", 100.0, 1);
    c.set("writeControl=timeStep, writeInterval=1, purgeWrite=4");
    c.generate();
    std::mt19937 rng(20240613);
    std::uniform_int_distribution<int> delayMs(0, 120);
    int midWrite = 0;
    const int kills = 8;
    for (int k = 0; k < kills; ++k) {
        SCOPED_TRACE("kill " + std::to_string(k));
        const std::string log = "log.run" + std::to_string(k);
        pid_t pid = spawnSolver(c, log);
        ASSERT_TRUE(waitForSteps(c, log, 3, pid)) << readText(c / log);
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(rng)));
        kill(pid, SIGKILL);
        ASSERT_EQ(waitChild(pid), -SIGKILL);
        if (!hiddenEntries(c).empty()) ++midWrite;
        for (const auto& name : timeNames(c)) expectComplete(c, name);
        expectConsistentSeries(c, true);
        // The series never runs ahead of the time folders.
        if (!readPvd(c).empty()) {
            EXPECT_LE(readPvd(c).back().time, timeValue(c, timeNames(c).back()));
        }
        if (k == 0) c.set("startFrom=latestTime");
    }
    std::cout << "kill -9 landed inside a time-folder write or delete " << midWrite << " of " << kills << " times\n";

    const std::string latest = timeNames(c).back();
    c.set("endTime=" + Case::num(timeValue(c, latest) + 0.003));
    ASSERT_EQ(runSolver(c, "log.final"), 0) << readText(c / "log.final");
    const std::string flog = readText(c / "log.final");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(flog, m, std::regex("\\nTime = ([^\\n]+)\\n")));
    EXPECT_GT(std::stod(m[1]), timeValue(c, latest)) << "the restart did not start from the newest time";
    EXPECT_TRUE(hiddenEntries(c).empty()) << "temporaries of the killed writes were not cleaned";
    expectConsistentSeries(c, true);
}

TEST(Interrupt, LeftoversOfAKilledWriteAreNeverUsedAndAreCleaned)
{
    // What a kill inside a write leaves: a hidden half-written time folder,
    // hidden VTK and .pvd temporaries. The restart uses the newest complete
    // time, and removes them.
    Case c("leftovers", 0.02, 0.01);
    c.generate();
    ASSERT_EQ(runSolver(c), 0);
    c.writeFile(".mpsTmp.0.03.4242/positions", "FoamFile { class vectorField; }\n1000\n(\n(0 0 0)\n");
    c.writeFile(".mpsTmp.0.01.purged/p", "");
    c.writeFile("VTK/.tank_0.03.vtp.tmp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"");
    c.writeFile("VTK/.tank.pvd.tmp", "<?xml");
    EXPECT_EQ(timeNames(c).back(), "0.02");
    c.set("startFrom=latestTime, endTime=0.03");
    ASSERT_EQ(runSolver(c, "log.restart"), 0) << readText(c / "log.restart");
    EXPECT_TRUE(hiddenEntries(c).empty());
    EXPECT_FALSE(fs::exists(c / "VTK/.tank_0.03.vtp.tmp"));
    EXPECT_FALSE(fs::exists(c / "VTK/.tank.pvd.tmp"));
    expectComplete(c, "0.03");
    expectConsistentSeries(c);
    EXPECT_EQ(readPvd(c).size(), 4u);
}
