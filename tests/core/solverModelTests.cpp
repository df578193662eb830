// The solver's settings and models: literal METHOD.md settings fail, the
// defaults hold; effects a case does not ask for cost nothing; bad input
// stops with a message naming the file, key and fix.

#include "TestCase.hpp"

#include <gtest/gtest.h>

using namespace mps;

namespace {

const char* tank = "hydrostatic/tank2D";

std::string preparedCase(const std::string& name, const std::vector<std::pair<std::string, std::string>>& schemes,
                         const std::vector<std::pair<std::string, std::string>>& solution, double endTime)
{
    std::string dir = mpsTest::copyCase(tank, name);
    mpsTest::setEntries(dir + "/system/controlDict", {{"endTime", std::to_string(endTime)}});
    if (!schemes.empty()) mpsTest::setEntries(dir + "/system/mpsSchemes", schemes);
    if (!solution.empty()) mpsTest::setEntries(dir + "/system/mpsSolution", solution);
    mpsTest::generate(dir);
    return dir;
}

const std::vector<std::pair<std::string, std::string>> literalSolution{
    {"MPS.collision.active", "no"}, {"MPS.dummyPressure", "none"},
    {"MPS.quasiCompressibility", "0"}, {"MPS.detachedGroups", "none"}};

} // namespace

class EachMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EachMethod, LiteralSettingsBlowUpWithinHalfASecond)
{
    auto schemes = mpsTest::method(GetParam());
    schemes.push_back({"numberDensityCoeffs.relaxation", "1"});  // eq. 9 as printed
    // The paper's gradient (eq. 4). With the default corrected gradient the
    // MPS-MST methods ran these 0.5 s without blowing up (measured when the
    // default changed, issue 10).
    schemes.push_back({"pressureGradientModel", "conservative"});
    std::string dir = preparedCase("literal" + GetParam(), schemes, literalSolution, 0.5);
    double reached = 0;
    std::string error;
    try {
        mpsTest::runCase(dir, [&](const MpsSolver&, const Time& t) { reached = t.value(); });
    } catch (const FoamError& e) {
        error = e.what();
    }
    std::cout << GetParam() << " literal: stopped at t = " << reached << " s: " << error.substr(0, 120) << '\n';
    EXPECT_NE(error.find("Safety limit"), std::string::npos) << "literal settings ran to 0.5 s";
    EXPECT_LT(reached, 0.5);
    // The stop wrote the last good state as a complete time folder.
    auto times = listTimes(dir);
    ASSERT_FALSE(times.empty());
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + times.back().name + "/positions"));
}

TEST_P(EachMethod, DefaultSettingsHoldForOneSecond)
{
    std::string dir = preparedCase("defaults" + GetParam(), mpsTest::method(GetParam()), {}, 1.0);
    double reached = 0;
    EXPECT_NO_THROW(mpsTest::runCase(dir, [&](const MpsSolver&, const Time& t) { reached = t.value(); }));
    EXPECT_DOUBLE_EQ(reached, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Table1, EachMethod, ::testing::Values("traditional", "MPS-MST", "MPS-MST-MFS"));

TEST(Effects, ViscosityAndMotionOffDoNoWork)
{
    std::string dir = preparedCase("effectsOff", {}, {}, 0.02);
    long visc = -1, motion = -1, steps = 0;
    mpsTest::runCase(dir, [&](const MpsSolver& s, const Time&) {
        visc = s.profile().calls(Stage::viscosity);
        motion = s.profile().calls(Stage::motion);
        steps = s.steps();
    });
    EXPECT_GT(steps, 5);
    EXPECT_EQ(visc, 0);
    EXPECT_EQ(motion, 0);
}

TEST(Effects, ViscosityAndMotionOnAreComputedEveryStep)
{
    std::string dir = preparedCase("effectsOn", {}, {}, 0.02);
    mpsTest::setEntries(dir + "/constant/transportProperties", {{"nu", "[0 2 -1 0 0 0 0] 1e-6"}});
    std::ofstream(dir + "/constant/motionProperties")
        << "solidBodyMotionFunction oscillatingLinearMotion;\n"
           "oscillatingLinearMotionCoeffs { amplitude (0.01 0 0); omega 5; }\n";
    long visc = 0, motion = 0, steps = 0;
    mpsTest::runCase(dir, [&](const MpsSolver& s, const Time&) {
        visc = s.profile().calls(Stage::viscosity);
        motion = s.profile().calls(Stage::motion);
        steps = s.steps();
    });
    EXPECT_EQ(visc, steps);
    EXPECT_EQ(motion, steps);
}

TEST(BadInput, UnknownModelNameListsTheValidNames)
{
    std::string dir = preparedCase("unknownModel", {{"freeSurfaceModel", "surfaceVektor"}}, {}, 0.01);
    try {
        mpsTest::QuietLog q;
        Time t(dir);
        MpsSolver s(t);
        FAIL() << "no error";
    } catch (const FoamError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("Unknown freeSurfaceModel type 'surfaceVektor'"), std::string::npos) << m;
        EXPECT_NE(m.find("system/mpsSchemes"), std::string::npos) << m;
        EXPECT_NE(m.find("neighbourCount\n    numberDensity\n    surfaceVector"), std::string::npos) << m;
    }
}

TEST(BadInput, MissingSolverKeyNamesTheDictionaryPath)
{
    std::string dir = preparedCase("missingKey", {}, {}, 0.01);
    std::string text = DictionaryParser::loadFile(dir + "/system/mpsSolution", "x")->text;
    std::ofstream(dir + "/system/mpsSolution") << removeEntryText(text, "system/mpsSolution", "solvers.p.solver");
    try {
        mpsTest::QuietLog q;
        Time t(dir);
        MpsSolver s(t);
        FAIL() << "no error";
    } catch (const FoamError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("Keyword 'solver' is undefined in dictionary 'system/mpsSolution.solvers.p'"), std::string::npos) << m;
    }
}

TEST(BadInput, FluidParticleOutsideTheTankIsRefusedByTheSolver)
{
    std::string dir = preparedCase("outside", {}, {}, 0.01);
    // Shrink the tank the solver believes in, as a hand-edited case would.
    mpsTest::setEntries(dir + "/constant/particleProperties", {{"domainMax", "(0.2 0.8 0)"}});
    int rc = mpsTest::run(std::string(MPS_SOLVER) + " -case " + dir + " > " + dir + "/log 2>&1");
    EXPECT_NE(rc, 0);
    std::ifstream in(dir + "/log");
    std::string log((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(log.find("is outside the tank given by constant/particleProperties"), std::string::npos) << log;
    EXPECT_EQ(listTimes(dir).size(), 1u) << "nothing but the start time may be written";
}

TEST(BadInput, DivergingSolveIsAnErrorNotSilence)
{
    std::string dir = preparedCase("diverge", {}, {{"solvers.p.maxIter", "2"}}, 0.01);
    try {
        mpsTest::runCase(dir, [](const MpsSolver&, const Time&) {});
        FAIL() << "no error";
    } catch (const FoamError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
        EXPECT_NE(m.find("solvers.p.maxIter"), std::string::npos) << m;
    }
}

TEST(NeighbourList, KeptAcrossStepsGivesTheResultsOfARebuildEveryStep)
{
    // The list is kept while no particle has moved half its skin; a kept
    // list must visit exactly the pairs a fresh one would, in the same
    // order, so the run is bit for bit the one that rebuilds every step
    // (skin 0). A swaying tank, so walls move too.
    auto sway = [](const std::string& dir) {
        std::ofstream(dir + "/constant/motionProperties")
            << "solidBodyMotionFunction oscillatingLinearMotion;\n"
               "oscillatingLinearMotionCoeffs { amplitude (0.02 0 0); omega 8; }\n";
    };
    std::string kept = preparedCase("listKept", {}, {}, 0.3);
    std::string fresh = preparedCase("listFresh", {}, {{"MPS.neighbourSkin", "0"}}, 0.3);
    sway(kept);
    sway(fresh);
    std::vector<double> p[2], x[2];
    long builds[2] = {0, 0}, steps[2] = {0, 0};
    int k = 0;
    for (const std::string& dir : {kept, fresh}) {
        mpsTest::runCase(dir, [&](const MpsSolver& s, const Time&) {
            p[k] = s.fields().particles.p;
            x[k] = s.fields().particles.x;
            builds[k] = s.profile().calls(Stage::neighbourSearch);
            steps[k] = s.steps();
        });
        ++k;
    }
    std::cout << "list builds: kept " << builds[0] << ", fresh " << builds[1] << " in " << steps[0] << " steps\n";
    ASSERT_EQ(steps[0], steps[1]);
    EXPECT_LT(builds[0], steps[0] / 2) << "the list was not kept";
    EXPECT_GE(builds[1], steps[1]) << "skin 0 rebuilds at every step";
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(x[0], x[1]);
}
