// A pressure equation fed inf or NaN is reported as non-finite values, not as
// a solver that needs more iterations, and a failure in the first step leaves
// the start folder as it was. In-process, so that the value can be put where
// start-up checks of the fields would not see it (a wall velocity).

#include "TestCase.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace mpsTest;

namespace {

std::string firstStepError(const std::string& dir, double value)
{
    QuietLog quiet;
    mps::Time time(dir);
    mps::MpsSolver solver(time);
    mps::Particles& P = solver.fields().particles;
    P.u[P.nFluid] = value;  // the first wall particle: the divergence, so the source, sees it
    solver.setDeltaT();
    time.increment();
    try {
        solver.step();
    } catch (const mps::FoamError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(NonFinitePressure, NaNAndInfAreReportedAsValuesNotAsNonConvergence)
{
    const std::string dir = copyCase("hydrostatic/tank2D", "nonFinitePressure");
    setEntries(dir + "/system/controlDict", {{"adjustTimeStep", "no"}, {"endTime", "0.01"}});
    generate(dir);
    const std::string positions = mps::DictionaryParser::loadFile(dir + "/0/positions", "positions")->text;
    for (double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(v);
        const std::string msg = firstStepError(dir, v);
        EXPECT_NE(msg.find("Non-finite values (inf or NaN) in the pressure equation at time 0.001"), std::string::npos)
            << msg;
        EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
        EXPECT_NE(msg.find("This is not a convergence problem"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("Raise solvers.p.maxIter"), std::string::npos) << msg;
        EXPECT_NE(msg.find("The last good state is the start time 0, left unchanged."), std::string::npos) << msg;
    }
    EXPECT_EQ(mps::DictionaryParser::loadFile(dir + "/0/positions", "positions")->text, positions);
    EXPECT_EQ(mps::listTimes(dir).size(), 1u);
    std::filesystem::remove_all(dir);
}
