// Run control from system/controlDict: which times are written, where a run
// starts, stopping a running case, purgeWrite, and errors for bad entries.

#include "TestSupport.hpp"

#include "caseIO/Time.hpp"
#include "caseIO/TimeFolders.hpp"

#include <chrono>
#include <cmath>
#include <set>

using namespace mps;
using mpsTest::TempDir;
using mpsTest::writeFile;
namespace fs = std::filesystem;

namespace {

const char* header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                     "    object controlDict;\n}\n";

void writeControlDict(const TempDir& c, const std::string& body)
{
    writeFile(c / "system/controlDict", header + body);
}

// A case with a 0 folder and the given controlDict entries.
void makeCase(const TempDir& c, const std::string& body)
{
    fs::create_directories(c / "0");
    fs::create_directories(c / "constant");
    writeControlDict(c, body);
}

struct RunLog {
    std::vector<std::string> written;
    std::vector<double> writtenValues;
    std::vector<double> steps;
    long nSteps = 0;
};

// Runs a fixed-step "solver" loop; `eachStep` runs after every increment.
RunLog run(Time& t, double dt, bool writeFolders = false, const std::function<void(Time&, long)>& eachStep = {})
{
    RunLog log;
    while (t.running()) {
        double before = t.value();
        t.setDeltaT(dt);
        t.increment();
        ++log.nSteps;
        log.steps.push_back(t.value() - before);
        if (t.writeTime()) {
            log.written.push_back(t.timeName());
            log.writtenValues.push_back(t.value());
            if (writeFolders) {
                writeTimeFolderAtomically(t.caseDir(), t.timeName(),
                                          [](const std::string& d) { writeFile(d + "/p", "p\n"); });
                t.purge(t.timeName());
            }
        }
        if (eachStep) eachStep(t, log.nSteps);
        if (log.nSteps > 100000) break;  // a broken running() must not hang the test
    }
    return log;
}

using Names = std::vector<std::string>;

} // namespace

// ---- writeControl ------------------------------------------------------------

TEST(TimeControl, AdjustableRunTimeWritesExactlyAtWriteTimes)
{
    TempDir c;
    makeCase(c, "startFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 0.05;\ndeltaT 0.003;\n"
                "writeControl adjustableRunTime;\nwriteInterval 0.01;\n");
    Time t(c.str());
    EXPECT_DOUBLE_EQ(t.value(), 0.0);
    EXPECT_EQ(t.startTimeName(), "0");
    RunLog log = run(t, 0.003);
    EXPECT_EQ(log.written, (Names{"0.01", "0.02", "0.03", "0.04", "0.05"}));
    for (std::size_t i = 0; i < log.writtenValues.size(); ++i)
        EXPECT_NEAR(log.writtenValues[i], 0.01 * (i + 1), 1e-12) << log.written[i];
    for (double s : log.steps) {
        EXPECT_LE(s, 0.003 + 1e-15);
        EXPECT_GE(s, 0.0025 - 1e-12);  // the step is spread evenly, no sliver before a write
    }
    EXPECT_EQ(log.nSteps, 20);
    EXPECT_DOUBLE_EQ(t.value(), 0.05);
    EXPECT_FALSE(t.running());
}

TEST(TimeControl, RunTimeWritesAtTheStepNearestEachInterval)
{
    TempDir c;
    makeCase(c, "startFrom startTime;\nstartTime 0;\nendTime 0.05;\ndeltaT 0.003;\n"
                "writeControl runTime;\nwriteInterval 0.01;\n");
    Time t(c.str());
    RunLog log = run(t, 0.003);
    // Steps stay 0.003 (the last one is cut to reach endTime); a time is written
    // when it is within half a step of a multiple of writeInterval, as in OpenFOAM.
    EXPECT_EQ(log.written, (Names{"0.009", "0.021", "0.03", "0.039", "0.05"}));
    EXPECT_EQ(log.nSteps, 17);
    EXPECT_DOUBLE_EQ(t.value(), 0.05);
}

TEST(TimeControl, TimeStepWritesEveryNSteps)
{
    TempDir c;
    makeCase(c, "startFrom startTime;\nstartTime 0;\nendTime 0.05;\ndeltaT 0.003;\n"
                "writeControl timeStep;\nwriteInterval 5;\n");
    Time t(c.str());
    RunLog log = run(t, 0.003);
    EXPECT_EQ(log.written, (Names{"0.015", "0.03", "0.045", "0.05"}));  // and the final time
    EXPECT_EQ(t.timeIndex(), 17);
}

TEST(TimeControl, DefaultsAreOpenFOAMs)
{
    TempDir c;
    makeCase(c, "startTime 0;\nendTime 3;\ndeltaT 1;\nwriteInterval 1;\n");
    Time t(c.str());
    EXPECT_EQ(t.writeFormat(), WriteFormat::ascii);
    EXPECT_EQ(t.writePrecision(), 6);
    EXPECT_FALSE(t.adjustTimeStep());
    EXPECT_EQ(run(t, 1).written, (Names{"1", "2", "3"}));
}

TEST(TimeControl, TimePrecisionGrowsWhenNamesWouldCollide)
{
    TempDir c;
    makeCase(c, "startTime 0;\nendTime 0.105;\ndeltaT 0.001;\nwriteControl timeStep;\nwriteInterval 1;\n"
                "timePrecision 2;\n");
    Time t(c.str());
    RunLog log = run(t, 0.001);
    std::set<std::string> unique(log.written.begin(), log.written.end());
    EXPECT_EQ(unique.size(), log.written.size());
    EXPECT_EQ(log.written.size(), 105u);
    EXPECT_EQ(log.written.back(), "0.105");
}

// ---- startFrom ---------------------------------------------------------------

TEST(TimeControl, StartFrom)
{
    TempDir c;
    makeCase(c, "startFrom latestTime;\nstartTime 0;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    for (const char* d : {"0.1", "0.25", "0.05", ".mpsTmp.0.5.1", "0.orig"}) fs::create_directories(c / d);
    {
        Time t(c.str());
        EXPECT_DOUBLE_EQ(t.value(), 0.25);
        EXPECT_DOUBLE_EQ(t.startTime(), 0.25);
        EXPECT_EQ(t.startTimeName(), "0.25");
        EXPECT_EQ(t.timeName(), "0.25");
    }
    writeControlDict(c, "startFrom firstTime;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    EXPECT_EQ(Time(c.str()).startTimeName(), "0");
    writeControlDict(c, "startFrom startTime;\nstartTime 0.1;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    EXPECT_DOUBLE_EQ(Time(c.str()).value(), 0.1);
    writeControlDict(c, "startFrom startTime;\nstartTime 0.2;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    EXPECT_FOAM_ERROR(Time(c.str()), "start time folder '0.2' does not exist", "startFrom latestTime");
    writeControlDict(c, "startFrom lastTime;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    EXPECT_FOAM_ERROR(Time(c.str()), "Unknown value 'lastTime' for 'system/controlDict.startFrom'",
                      "firstTime startTime latestTime");
}

TEST(TimeControl, LatestTimeWithoutTimeFoldersIsAnError)
{
    TempDir c;
    writeControlDict(c, "startFrom latestTime;\nendTime 1;\ndeltaT 0.05;\nwriteInterval 1;\n");
    EXPECT_FOAM_ERROR(Time(c.str()), "startFrom latestTime: no time folders");
}

// ---- stopAt, edited during the run -------------------------------------------------

namespace {

// Rewrites controlDict and moves its modification time on, so a re-read is
// detected even on file systems with coarse timestamps.
void editControlDict(const TempDir& c, const std::string& body)
{
    auto before = fs::last_write_time(c / "system/controlDict");
    writeControlDict(c, body);
    fs::last_write_time(c / "system/controlDict", before + std::chrono::seconds(5));
}

const std::string longRun = "startFrom startTime;\nstartTime 0;\nendTime 1;\ndeltaT 0.01;\n"
                            "writeControl timeStep;\nwriteInterval 1000;\n";

} // namespace

TEST(TimeControl, StopAtWriteNowAppliedByEditingControlDict)
{
    TempDir c;
    makeCase(c, longRun + "stopAt endTime;\n");
    Time t(c.str());
    std::vector<bool> reread;
    RunLog log = run(t, 0.01, false, [&](Time& time, long step) {
        if (step == 5) editControlDict(c, longRun + "stopAt writeNow;\n");
        reread.push_back(time.readIfModified());
    });
    EXPECT_EQ(log.nSteps, 6);
    EXPECT_EQ(log.written, (Names{"0.06"}));
    EXPECT_EQ(reread, (std::vector<bool>{false, false, false, false, true, false}));
    EXPECT_EQ(t.controlDict().get<std::string>("stopAt"), "writeNow");
}

TEST(TimeControl, StopAtNoWriteNowStopsWithoutWriting)
{
    TempDir c;
    makeCase(c, longRun);
    Time t(c.str());
    RunLog log = run(t, 0.01, false, [&](Time& time, long step) {
        if (step == 3) editControlDict(c, longRun + "stopAt noWriteNow;\n");
        time.readIfModified();
    });
    EXPECT_EQ(log.nSteps, 4);
    EXPECT_TRUE(log.written.empty());
}

TEST(TimeControl, EditsAreIgnoredWhenRunTimeModifiableIsOff)
{
    TempDir c;
    makeCase(c, "startTime 0;\nendTime 0.1;\ndeltaT 0.01;\nwriteControl timeStep;\nwriteInterval 100;\n"
                "runTimeModifiable false;\n");
    Time t(c.str());
    RunLog log = run(t, 0.01, false, [&](Time& time, long step) {
        if (step == 2) editControlDict(c, longRun + "stopAt writeNow;\n");
        EXPECT_FALSE(time.readIfModified());
    });
    EXPECT_EQ(log.nSteps, 10);
    EXPECT_EQ(log.written, (Names{"0.1"}));
}

TEST(TimeControl, StopNowFromASignal)
{
    TempDir c;
    makeCase(c, longRun);
    Time t(c.str());
    for (int i = 0; i < 2; ++i) {
        t.setDeltaT(0.01);
        t.increment();
    }
    EXPECT_FALSE(t.writeTime());
    ASSERT_TRUE(t.running());
    t.stopNow(true);  // e.g. SIGTERM: write this step, then stop
    EXPECT_TRUE(t.writeTime());
    EXPECT_FALSE(t.running());
    EXPECT_EQ(t.timeName(), "0.02");

    Time u(c.str());
    u.setDeltaT(0.01);
    u.increment();
    u.stopNow(false);
    EXPECT_FALSE(u.writeTime());
    EXPECT_FALSE(u.running());
}

// ---- purgeWrite ----------------------------------------------------------------

TEST(TimeControl, PurgeWriteKeepsOnlyTheLastN)
{
    TempDir c;
    makeCase(c, "startTime 0;\nendTime 0.05;\ndeltaT 0.003;\nwriteControl adjustableRunTime;\n"
                "writeInterval 0.01;\npurgeWrite 2;\n");
    Time t(c.str());
    RunLog log = run(t, 0.003, true);
    EXPECT_EQ(log.written.size(), 5u);
    std::vector<std::string> left;
    for (const auto& td : listTimes(c.str())) left.push_back(td.name);
    EXPECT_EQ(left, (Names{"0", "0.04", "0.05"}));  // the start time is never purged
}

TEST(TimeControl, NoPurgeByDefault)
{
    TempDir c;
    makeCase(c, "startTime 0;\nendTime 0.05;\ndeltaT 0.01;\nwriteControl timeStep;\nwriteInterval 1;\n");
    Time t(c.str());
    run(t, 0.01, true);
    EXPECT_EQ(listTimes(c.str()).size(), 6u);
}

// ---- bad controlDict entries ------------------------------------------------------

TEST(TimeControl, MissingOrInvalidEntriesNameControlDictAndKey)
{
    TempDir c;
    fs::create_directories(c / "0");
    const std::string good = "startTime 0;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n";
    auto errorFor = [&](const std::string& body) {
        writeControlDict(c, body);
        return mpsTest::errorOf([&] { Time t(c.str()); });
    };
    EXPECT_TRUE(mpsTest::containsAll(errorFor("startTime 0;\ndeltaT 0.1;\nwriteInterval 1;\n"),
                                     {"Keyword 'endTime' is undefined in dictionary 'system/controlDict'",
                                      "file: system/controlDict"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor("startTime 0;\nendTime 1;\nwriteInterval 1;\n"),
                                     {"Keyword 'deltaT'", "'system/controlDict'"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor("startTime 0;\nendTime 1;\ndeltaT 0.1;\n"),
                                     {"Keyword 'writeInterval'", "'system/controlDict'"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "deltaT abc;\n"),
                                     {"system/controlDict.deltaT", "expected a number, found word 'abc'",
                                      "system/controlDict:12:"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "deltaT 0;\n"),
                                     {"Invalid value '0' for 'system/controlDict.deltaT'", "must be > 0"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "writeControl clockTime;\n"),
                                     {"Unknown value 'clockTime' for 'system/controlDict.writeControl'",
                                      "timeStep runTime adjustableRunTime"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "stopAt never;\n"),
                                     {"'system/controlDict.stopAt'", "endTime writeNow noWriteNow nextWrite"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "writeInterval 2.5;\n"),
                                     {"system/controlDict.writeInterval", "integer"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "purgeWrite -1;\n"),
                                     {"system/controlDict.purgeWrite", "must be >= 0"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "writePrecision 0;\n"),
                                     {"system/controlDict.writePrecision", "between 1 and 17"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "writeFormat text;\n"),
                                     {"system/controlDict.writeFormat", "ascii binary"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "adjustTimeStep maybe;\n"),
                                     {"system/controlDict.adjustTimeStep", "expected a switch"}));
    EXPECT_TRUE(mpsTest::containsAll(errorFor(good + "endTime 1\n"),
                                     {"system/controlDict:12:1", "missing ';'"}));
    fs::remove(c / "system/controlDict");
    EXPECT_FOAM_ERROR(Time(c.str()), "Cannot open file 'system/controlDict'");
}

TEST(TimeControl, ControlDictIncludesAreRelativeToTheCase)
{
    // Time reads "system/controlDict" under that display name; #include must
    // still be found next to the real file, whatever the working directory.
    TempDir c;
    fs::create_directories(c / "0");
    writeControlDict(c, "#include \"runParameters\"\nendTime $end;\n");
    writeFile(c / "system/runParameters", "end 0.5;\nstartTime 0;\ndeltaT 0.1;\nwriteInterval 1;\n");
    Time t(c.str());
    EXPECT_DOUBLE_EQ(t.endTime(), 0.5);
    EXPECT_DOUBLE_EQ(t.deltaT(), 0.1);
}
