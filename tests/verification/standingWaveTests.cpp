// Standing wave: the second mode of the DSME tank at a second fill
// (tutorials/verification/standingWave: L = 0.8 m, h = 0.16 m = 0.2 L, roof,
// nu = 0, MPS-MST-MFS defaults, so the corrected gradient) from
// eta = a cos(2 pi x/L) at rest, coarse: l0 = 0.008 m, a = 5 mm, 1.6 s (two
// periods). Signal ((eta_left + eta_right)/2 - eta_centre)/2.
// Reference: omega2^2 = g k2 tanh(k2 h), k2 = 2 pi/L: T2 = 0.7763 s; exact damping 0.
//
// Measured (this test's own printout; zero crossings, log decrement of the 1 l0
// wall gauges and the centre gauge): period 0.7547 s (-2.8 %), zeta -0.024
// (6.1 -> 7.0 mm over three half-period peaks: flat within the gauge noise).
// The paper's conservative gradient gives -16.7 % and zeta 0.15, outside the
// bounds. About 30 s on one core.

#include "WaveDecay.hpp"

#include <gtest/gtest.h>

namespace {

const mpsTest::DecaySetup coarse{"verification/standingWave", 0.008, 1.6, 0.16, 0.005, 2};

// A second mode that rings for two periods (4 zero crossings) within 6 % of
// linear theory (the first mode at this fill, 1.357 s, lies far outside),
// neither damped nor growing beyond the noise, no fluid lost, the level kept.
void expectSecondModeRings(const mpsTest::DecayMeasured& m)
{
    ASSERT_TRUE(std::isfinite(m.fig.period));
    EXPECT_GE(m.fig.crossings, 4);
    EXPECT_NEAR(m.fig.period / m.T, 1.0, 0.06);
    EXPECT_LT(std::abs(m.fig.zeta), 0.05);
    EXPECT_EQ(m.run.fluidEnd, m.run.fluidStart);
    EXPECT_EQ(m.run.fluidOutside, 0u);
    EXPECT_NEAR(m.run.levelEnd, m.run.levelStart, coarse.l0);
}

} // namespace

TEST(StandingWave, SecondModeRingsNearTheLinearPeriod)
{
    expectSecondModeRings(mpsTest::measureDecay("standingWave", coarse));
}

// The ghost free surface (MPS.surfacePressure ghost) with its trigger over
// fluid neighbours only leaves the standing wave as the default has it. With
// the trigger over every neighbour a surface particle sliding down a wall
// reads the wall particles at rest below it as compression and carries
// pressure there: period -7.2 % (fails the 6 %). Measured (this test's
// printout): -1.6 %, against -2.6 % with p = 0 on the surface
// (docs/stability.md, "Session 36"). About 15 s on one core.
TEST(StandingWave, GhostSurfaceTriggeredByFluidNeighboursKeepsThePeriod)
{
    mpsTest::DecaySetup ghost = coarse;
    ghost.solution = {{"MPS.surfacePressure", "ghost"}, {"MPS.ghostCoeffs.trigger", "fluidDivergence"}};
    expectSecondModeRings(mpsTest::measureDecay("standingWave, ghost surface", ghost));
}
