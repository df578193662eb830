// The tank-motion laws of constant/motionProperties, one by one: values
// against the formulas, velocities against the slope of the positions, the
// frame transforms, and the error messages a user sees.

#include "SloshingTestCase.hpp"
#include "motion/MotionModel.hpp"

#include <cmath>

using namespace sloshTest;

namespace {

std::unique_ptr<mps::MotionModel> motion(const CaseDir& dir, const std::string& text)
{
    writeFile(dir / "constant/motionProperties", text);
    return mps::MotionModel::New(dir.str());
}

// The error text of building a motion from `text` ("" when none is thrown).
std::string motionError(const std::string& text, const std::string& table = "", const std::string& tableText = "")
{
    CaseDir dir("motionError");
    if (!table.empty()) writeFile(dir / table, tableText);
    try {
        motion(dir, text);
    } catch (const mps::FoamError& e) {
        return e.what();
    }
    return "";
}

// Central differences of X, Y, θ must equal U, V, ω (between table rows for tables).
void expectRatesAreSlopes(const mps::MotionModel& m, double t, double tol)
{
    const double h = 1e-6;
    mps::RigidMotion a = m.at(t - h), b = m.at(t + h), c = m.at(t);
    EXPECT_NEAR((b.X - a.X) / (2 * h), c.U, tol) << "t = " << t;
    EXPECT_NEAR((b.Y - a.Y) / (2 * h), c.V, tol) << "t = " << t;
    EXPECT_NEAR((b.theta - a.theta) / (2 * h), c.omega, tol) << "t = " << t;
}

const char* linear = "solidBodyMotionFunction oscillatingLinearMotion;\n"
                     "oscillatingLinearMotionCoeffs { amplitude (0.02 -0.01 0); omega 5.8215; }\n";
const char* rotating = "solidBodyMotionFunction oscillatingRotatingMotion;\n"
                       "oscillatingRotatingMotionCoeffs { origin (0.4 0.1 0); amplitude (0 0 4); omega 3; }\n";

} // namespace

TEST(MotionLaws, NoFileMeansNoMotion)
{
    CaseDir dir("noMotion");
    auto m = mps::MotionModel::New(dir.str());
    EXPECT_FALSE(m->moving());
    EXPECT_EQ(m->describe(), "none");
    mps::RigidMotion s = m->at(3.0);
    EXPECT_EQ(s.X, 0.0);
    EXPECT_EQ(s.theta, 0.0);
    EXPECT_EQ(s.U, 0.0);
}

TEST(MotionLaws, NoneByName)
{
    CaseDir dir("none");
    auto m = motion(dir, "solidBodyMotionFunction none;\n");
    EXPECT_FALSE(m->moving());
}

TEST(MotionLaws, OscillatingLinearFollowsASinOmegaT)
{
    CaseDir dir("linear");
    auto m = motion(dir, linear);
    EXPECT_TRUE(m->moving());
    const double w = 5.8215;
    for (double t : {0.0, 0.1, 0.27, 1.0793, 7.6}) {
        mps::RigidMotion s = m->at(t);
        EXPECT_NEAR(s.X, 0.02 * std::sin(w * t), 1e-15);
        EXPECT_NEAR(s.Y, -0.01 * std::sin(w * t), 1e-15);
        EXPECT_NEAR(s.U, 0.02 * w * std::cos(w * t), 1e-14);
        EXPECT_NEAR(s.V, -0.01 * w * std::cos(w * t), 1e-14);
        EXPECT_EQ(s.theta, 0.0);
        EXPECT_EQ(s.omega, 0.0);
        expectRatesAreSlopes(*m, t + 0.01, 1e-7);
    }
    // One period T = 2π/ω later the tank is back where it was.
    EXPECT_NEAR(m->at(0.3 + 2 * M_PI / w).X, m->at(0.3).X, 1e-15);
    EXPECT_NE(m->describe().find("oscillatingLinearMotion"), std::string::npos);
}

TEST(MotionLaws, OscillatingRotatingTurnsAboutOrigin)
{
    CaseDir dir("rotating");
    auto m = motion(dir, rotating);
    const double a = 4 * M_PI / 180, w = 3;
    for (double t : {0.0, 0.2, 0.5, 1.3}) {
        mps::RigidMotion s = m->at(t);
        EXPECT_NEAR(s.theta, a * std::sin(w * t), 1e-15);
        EXPECT_NEAR(s.omega, a * w * std::cos(w * t), 1e-15);
        EXPECT_EQ(s.X, 0.0);
        EXPECT_EQ(s.U, 0.0);
        expectRatesAreSlopes(*m, t + 0.01, 1e-8);
    }
    // A point of the tank: rotated about (0.4, 0.1), velocity ω × r.
    mps::RigidMotion s = m->at(0.5);
    double x, y, u, v;
    m->place(s, 0.8, 0.1, x, y, u, v);
    EXPECT_NEAR(x, 0.4 + 0.4 * std::cos(s.theta), 1e-15);
    EXPECT_NEAR(y, 0.1 + 0.4 * std::sin(s.theta), 1e-15);
    EXPECT_NEAR(u, -s.omega * (y - 0.1), 1e-15);
    EXPECT_NEAR(v, s.omega * (x - 0.4), 1e-15);
    EXPECT_NE(m->describe().find("deg"), std::string::npos) << m->describe();
}

TEST(MotionLaws, PlaceAndRestPositionAreInverse)
{
    CaseDir dir("inverse");
    for (const char* text : {linear, rotating}) {
        auto m = motion(dir, text);
        mps::RigidMotion s = m->at(0.77);
        double x, y, u, v, x0, y0;
        m->place(s, 0.123, 0.456, x, y, u, v);
        m->restPosition(s, x, y, x0, y0);
        EXPECT_NEAR(x0, 0.123, 1e-15);
        EXPECT_NEAR(y0, 0.456, 1e-15);
    }
}

TEST(MotionLaws, TabulatedInterpolatesLinearly)
{
    CaseDir dir("tabulated");
    writeFile(dir / "constant/sway.dat", "# time x y angle(deg)\n\n0    0      0     0\n"
                                         "0.5  0.01   0     2\n  # a comment inside\n1.5  -0.01  0.002 -2\n");
    auto m = motion(dir, "solidBodyMotionFunction tabulatedMotion;\n"
                         "tabulatedMotionCoeffs { file \"constant/sway.dat\"; origin (0.1 0 0); }\n");
    EXPECT_TRUE(m->moving());
    EXPECT_NEAR(m->origin().x, 0.1, 0);
    mps::RigidMotion s = m->at(0.25);
    EXPECT_NEAR(s.X, 0.005, 1e-15);
    EXPECT_NEAR(s.U, 0.02, 1e-15);
    EXPECT_NEAR(s.theta, 1 * M_PI / 180, 1e-15);
    EXPECT_NEAR(s.omega, 4 * M_PI / 180, 1e-15);
    s = m->at(1.0);
    EXPECT_NEAR(s.X, 0.0, 1e-15);
    EXPECT_NEAR(s.Y, 0.001, 1e-15);
    EXPECT_NEAR(s.U, -0.02, 1e-15);
    EXPECT_NEAR(s.V, 0.002, 1e-15);
    EXPECT_NEAR(s.omega, -4 * M_PI / 180, 1e-15);
    // Row times and both ends are inside the table.
    EXPECT_NEAR(m->at(0.5).X, 0.01, 1e-15);
    EXPECT_NEAR(m->at(0.0).X, 0.0, 1e-15);
    EXPECT_NEAR(m->at(1.5).X, -0.01, 1e-15);
    expectRatesAreSlopes(*m, 0.3, 1e-9);
    expectRatesAreSlopes(*m, 1.2, 1e-9);
    EXPECT_NE(m->describe().find("3 rows"), std::string::npos) << m->describe();
}

TEST(MotionLaws, TabulatedAcceptsAnAbsolutePath)
{
    CaseDir dir("tabulatedAbs"), other("tabulatedTable");
    writeFile(other / "t.dat", "0 0 0 0\n1 0.1 0 0\n");
    auto m = motion(dir, "solidBodyMotionFunction tabulatedMotion;\ntabulatedMotionCoeffs { file \"" +
                             (other / "t.dat") + "\"; }\n");
    EXPECT_NEAR(m->at(0.5).X, 0.05, 1e-15);
}

TEST(MotionLaws, TabulatedOutsideTheTableSaysHowToFix)
{
    CaseDir dir("tabulatedRange");
    writeFile(dir / "constant/t.dat", "0 0 0 0\n1 0.1 0 0\n");
    auto m = motion(dir, "solidBodyMotionFunction tabulatedMotion;\ntabulatedMotionCoeffs { file \"constant/t.dat\"; }\n");
    try {
        m->at(1.5);
        FAIL() << "no error past the table's end";
    } catch (const mps::FoamError& e) {
        std::string w = e.what();
        EXPECT_NE(w.find("outside the table"), std::string::npos) << w;
        EXPECT_NE(w.find("reduce endTime"), std::string::npos) << w;
    }
}

TEST(MotionLawErrors, UnknownLawListsTheValidOnes)
{
    std::string w = motionError("solidBodyMotionFunction wobble;\n");
    EXPECT_NE(w.find("Unknown solidBodyMotionFunction type 'wobble'"), std::string::npos) << w;
    for (const char* name : {"none", "oscillatingLinearMotion", "oscillatingRotatingMotion", "tabulatedMotion"})
        EXPECT_NE(w.find(name), std::string::npos) << name << " not listed in\n" << w;
    EXPECT_NE(w.find("motionProperties"), std::string::npos) << "does not say where: " << w;
}

TEST(MotionLawErrors, LinearNeedsAmplitudeAndPositiveOmega)
{
    std::string w = motionError("solidBodyMotionFunction oscillatingLinearMotion;\n"
                                "oscillatingLinearMotionCoeffs { omega 2; }\n");
    EXPECT_NE(w.find("Keyword 'amplitude' is undefined"), std::string::npos) << w;
    w = motionError("solidBodyMotionFunction oscillatingLinearMotion;\n"
                    "oscillatingLinearMotionCoeffs { amplitude (0.02 0 0); omega -1; }\n");
    EXPECT_NE(w.find("omega (rad/s) must be > 0"), std::string::npos) << w;
    w = motionError("solidBodyMotionFunction oscillatingLinearMotion;\n");
    EXPECT_NE(w.find("is undefined"), std::string::npos) << "no Coeffs dictionary: " << w;
}

TEST(MotionLawErrors, RotatingIsAboutZOnlyAndNeedsOrigin)
{
    std::string w = motionError("solidBodyMotionFunction oscillatingRotatingMotion;\n"
                                "oscillatingRotatingMotionCoeffs { origin (0 0 0); amplitude (5 0 0); omega 1; }\n");
    EXPECT_NE(w.find("only the z rotation may be non-zero"), std::string::npos) << w;
    w = motionError("solidBodyMotionFunction oscillatingRotatingMotion;\n"
                    "oscillatingRotatingMotionCoeffs { amplitude (0 0 5); omega 1; }\n");
    EXPECT_NE(w.find("Keyword 'origin' is undefined"), std::string::npos) << w;
    w = motionError("solidBodyMotionFunction oscillatingRotatingMotion;\n"
                    "oscillatingRotatingMotionCoeffs { origin (0 0 0); amplitude (0 0 5); omega 0; }\n");
    EXPECT_NE(w.find("omega (rad/s) must be > 0"), std::string::npos) << w;
}

TEST(MotionLawErrors, TabulatedTableProblemsNameFileAndLine)
{
    const std::string dict = "solidBodyMotionFunction tabulatedMotion;\ntabulatedMotionCoeffs { file \"constant/t.dat\"; }\n";
    std::string w = motionError(dict);
    EXPECT_NE(w.find("cannot open motion table"), std::string::npos) << w;

    w = motionError(dict, "constant/t.dat", "0 0 0 0\n0.5 0.1 0\n");
    EXPECT_NE(w.find("t.dat:2"), std::string::npos) << w;
    EXPECT_NE(w.find("expected four numbers"), std::string::npos) << w;

    w = motionError(dict, "constant/t.dat", "# t x y a\n0 0 0 0\n1 0 0 0\n1 0.1 0 0\n");
    EXPECT_NE(w.find("t.dat:4"), std::string::npos) << w;
    EXPECT_NE(w.find("times must increase"), std::string::npos) << w;

    w = motionError(dict, "constant/t.dat", "0 0 0 0\n");
    EXPECT_NE(w.find("needs at least two rows"), std::string::npos) << w;

    w = motionError("solidBodyMotionFunction tabulatedMotion;\ntabulatedMotionCoeffs { }\n");
    EXPECT_NE(w.find("Keyword 'file' is undefined"), std::string::npos) << w;
}
