// The DSME tutorial (tutorials/sloshing/dsmeTank2D): its set-up against the
// paper, the particle counts, the post-processing measures, and the CI smoke
// run of its Allrun (three methods, table and figures) in under a minute.

#include "SloshingTestCase.hpp"

#include <chrono>
#include <map>
#include <cmath>

using namespace sloshTest;

namespace {

const std::string tutorial = std::string(MPS_SOURCE_DIR) + "/tutorials/sloshing/dsmeTank2D";

void copyTutorial(const CaseDir& dir, bool scripts)
{
    for (const char* d : {"system", "constant"})
        fs::copy(tutorial + "/" + d, dir / d, fs::copy_options::recursive);
    if (!scripts) return;
    fs::copy(tutorial + "/scripts", dir / "scripts", fs::copy_options::recursive);
    for (const char* f : {"Allrun", "Allclean"}) fs::copy(tutorial + "/" + f, dir / f);
}

// Debian's python3 has matplotlib; the first python3 on PATH may not.
std::string python()
{
    return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

bool haveMatplotlib() { return std::system((python() + " -c 'import matplotlib' 2>/dev/null").c_str()) == 0; }

// Environment for the tutorial scripts: this build's applications first.
std::string env()
{
    return "PATH='" MPS_APP_DIR "':\"$PATH\" MPS_PROJECT_DIR='" MPS_SOURCE_DIR "' OMP_NUM_THREADS=1 ";
}

} // namespace

TEST(DsmeCase, SetUpIsThePapers)
{
    auto dict = [&](const char* f) { return mps::Dictionary::readFile(tutorial + "/" + f); };
    mps::Dictionary bp = dict("system/mpsBlockParticlesDict");
    EXPECT_EQ(bp.get<double>("l0"), 0.004);
    EXPECT_EQ(bp.subDict("tank").get<mps::Vector>("max").x, 0.8);
    EXPECT_EQ(bp.subDict("tank").get<mps::Vector>("max").y, 0.5);
    EXPECT_TRUE(bp.subDict("tank").get<bool>("roof"));
    EXPECT_EQ(bp.subDict("fluid").subDict("water").get<mps::Vector>("max").y, 0.35);

    // Resonant sway: ω² = g k tanh(k h), k = π/L (METHOD.md; not the paper's 2π ω).
    mps::Dictionary mp = dict("constant/motionProperties");
    EXPECT_EQ(mp.get<std::string>("solidBodyMotionFunction"), "oscillatingLinearMotion");
    const mps::Dictionary& c = mp.subDict("oscillatingLinearMotionCoeffs");
    const double k = M_PI / 0.8;
    EXPECT_NEAR(c.get<double>("omega"), std::sqrt(9.81 * k * std::tanh(k * 0.35)), 1e-4);
    EXPECT_EQ(c.get<mps::Vector>("amplitude").x, 0.02);

    mps::Dictionary cd = dict("system/controlDict");
    EXPECT_EQ(cd.get<double>("endTime"), 10);
    EXPECT_EQ(cd.get<double>("maxCo"), 0.2);
    EXPECT_TRUE(cd.get<bool>("adjustTimeStep"));
    EXPECT_EQ(cd.get<std::string>("writeControl"), "adjustableRunTime");
    const double wi = cd.get<double>("writeInterval");
    EXPECT_NEAR(7.6 / wi, std::round(7.6 / wi), 1e-9) << "t = 7.6 s must be a write time";
    const mps::Dictionary& fns = cd.subDict("functions");
    auto probes = fns.subDict("probes").get<std::vector<mps::Vector>>("probeLocations");
    ASSERT_EQ(probes.size(), 9u);
    EXPECT_EQ(probes[2].x, 0.0) << "P3 on the left wall line";
    EXPECT_EQ(probes[2].y, 0.35) << "P3 at the still-water level";
    for (const auto& p : probes)
        EXPECT_TRUE(p.x == 0 || p.x == 0.8 || p.y == 0 || p.y == 0.5) << "probe off the wall line: " << p.x << " " << p.y;
    EXPECT_EQ(fns.subDict("wallGauges").get<std::string>("type"), "interfaceHeight");
    EXPECT_EQ(fns.subDict("misdetection").get<std::string>("type"), "surfaceMisdetection");
}

TEST(DsmeCase, ParticleCountsAreThePapers)
{
    CaseDir dir("dsmeParticles");
    copyTutorial(dir, false);
    const std::string cmd = "cd '" + dir.str() + "' && '" MPS_BLOCKPARTICLES "' > log.mpsBlockParticles 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir / "log.mpsBlockParticles");
    EXPECT_NE(readFile(dir / "log.mpsBlockParticles").find("Particles: 17313 fluid, 650 wall, 1324 dummy, 19287 in all"),
              std::string::npos)
        << readFile(dir / "log.mpsBlockParticles");
}

TEST(DsmeCase, PostProcessingMeasures)
{
    const std::string cmd = python() + " '" MPS_SOURCE_DIR "/tests/sloshing/postProcessingTest.py' '" + tutorial +
                            "/scripts' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(DsmeCase, AllrunSmokeRunsTheThreeMethods)
{
    CaseDir dir("dsmeSmoke");
    copyTutorial(dir, true);
    auto t0 = std::chrono::steady_clock::now();
    const std::string cmd = "cd '" + dir.str() + "' && " + env() + "./Allrun -smoke > log.Allrun 2>&1";
    int status = std::system(cmd.c_str());
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string log = readFile(dir / "log.Allrun");
    ASSERT_EQ(status, 0) << log;
    std::cout << "Allrun -smoke took " << seconds << " s\n";  // a figure, not an assertion: speed lives in tutorials/benchmark
    EXPECT_NE(log.find("l0 = 0.02 m, endTime 0.5 s"), std::string::npos) << log;

    const std::map<std::string, std::string> words = {{"traditional", "numberDensity numberDensity"},
                                                      {"MPS-MST", "mixed numberDensity"},
                                                      {"MPS-MST-MFS", "mixed surfaceVector"}};
    for (const auto& [m, w] : words) {
        mps::Dictionary s = mps::Dictionary::readFile(dir / (m + "/system/mpsSchemes"));
        EXPECT_EQ(s.get<std::string>("ppeSourceModel") + " " + s.get<std::string>("freeSurfaceModel"), w) << m;
        auto rows = readRows(dir / (m + "/postProcessing/probes/0/p"));
        ASSERT_GT(rows.size(), 100u) << m;
        EXPECT_EQ(rows.back().size(), 10u) << m << ": time and nine probes";
        EXPECT_NEAR(rows.back()[0], 0.5, 1e-9) << m;
        EXPECT_GT(readRows(dir / (m + "/postProcessing/wallGauges/0/height.dat")).size(), 100u) << m;
        EXPECT_GT(readRows(dir / (m + "/postProcessing/misdetection/0/misdetection.dat")).size(), 100u) << m;
    }
    auto csv = lines(readFile(dir / "results/summary.csv"));
    ASSERT_EQ(csv.size(), 4u) << readFile(dir / "results/summary.csv");
    for (std::size_t i = 1; i < csv.size(); ++i) EXPECT_NE(csv[i].find(",completed,"), std::string::npos) << csv[i];
    EXPECT_TRUE(fs::exists(dir / "results/summary.md"));
    EXPECT_TRUE(fs::exists(dir / "results/peaks.csv"));
    if (!haveMatplotlib()) GTEST_SKIP() << "no matplotlib: figures not checked";
    for (const char* png : {"P3_traditional.png", "P3_MPS-MST.png", "P3_MPS-MST-MFS.png", "P3_comparison.png",
                            "particles_t0.5.png", "misdetection.png"})
        EXPECT_TRUE(fs::exists(dir / (std::string("results/") + png))) << png << " (t = 7.6 s not reached: nearest, 0.5)";
}

TEST(DsmeCase, AllrunOptionsAndErrors)
{
    // One method with the printed eq. 9 (relaxation 1), set in the cloned case only.
    CaseDir dir("dsmeOptions");
    copyTutorial(dir, true);
    const std::string run = "cd '" + dir.str() + "' && " + env();
    ASSERT_EQ(std::system((run + "./Allrun -smoke -endTime 0.02 -methods traditional -relaxation 1 -noPlots"
                                 " > log.Allrun 2>&1").c_str()), 0)
        << readFile(dir / "log.Allrun");
    EXPECT_NE(readFile(dir / "results/summary.csv").find("traditional,numberDensity,numberDensity,completed,"),
              std::string::npos) << readFile(dir / "results/summary.csv");
    EXPECT_FALSE(fs::exists(dir / "MPS-MST")) << "only the chosen method runs";
    EXPECT_EQ(mps::Dictionary::readFile(dir / "traditional/system/mpsSchemes")
                  .subDict("numberDensityCoeffs").get<double>("relaxation"), 1.0);
    EXPECT_EQ(mps::Dictionary::readFile(dir / "system/mpsSchemes").subDict("numberDensityCoeffs").get<double>("relaxation"),
              0.2) << "the tutorial itself is not edited";

    auto fails = [&](const std::string& cmd, const std::string& what) {
        const int status = std::system((cmd + " > log.err 2>&1").c_str());
        const std::string log = readFile(dir / "log.err");
        EXPECT_NE(status, 0) << cmd;
        EXPECT_NE(log.find(what), std::string::npos) << log;
    };
    fails(run + "./Allrun -methods MPS-FOO", "unknown method 'MPS-FOO' (choose from: traditional MPS-MST MPS-MST-MFS)");
    fails(run + "./Allrun -smoke -methods traditional", "case base exists from an earlier run; run ./Allclean first");
    fails(run + "./Allrun -bogus", "unknown option '-bogus'");
    // -help works from any directory.
    ASSERT_EQ(std::system(("cd / && " + env() + "'" + dir.str() + "/Allrun' -help > '" + dir.str() + "/log.help' 2>&1").c_str()), 0);
    EXPECT_NE(readFile(dir / "log.help").find("-methods \"M ...\""), std::string::npos) << readFile(dir / "log.help");
    // A copy outside the project tree, without the environment of etc/bashrc.
    fails("cd '" + dir.str() + "' && env -u MPS_PROJECT_DIR ./Allrun -smoke", "source its etc/bashrc first");
}
