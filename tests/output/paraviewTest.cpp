// The written files opened with real ParaView (pvbatch, with a private Xvfb when
// there is no display): its time steps, point arrays and their ranges match
// the time folders, and tutorials/scripts/renderParticles.py renders a PNG of
// the particles coloured by pressure. Skipped, saying why, without ParaView.

#include "OutputTestSupport.hpp"

#include "caseIO/FieldIO.hpp"

#include <algorithm>
#include <map>

using namespace mpsOutputTest;

namespace {

const std::string scripts = std::string(MPS_SOURCE_DIR) + "/tutorials/scripts";

// pvbatchRun's exit status; its output goes to `log`.
int pvbatch(const std::string& args, const fs::path& log)
{
    std::string cmd = "MPS_PARAVIEW_PYTHON='" MPS_PARAVIEW_PYTHON_DIR "' timeout 300 '" + scripts + "/pvbatchRun' " +
                      args + " > '" + log.string() + "' 2>&1";
    int s = shell(cmd);
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

struct Range {
    double lo, hi;
};

Range rangeOf(const std::vector<double>& v) { return {*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())}; }

Range rangeOf(const std::vector<int>& v)
{
    return {double(*std::min_element(v.begin(), v.end())), double(*std::max_element(v.begin(), v.end()))};
}

// What ParaView reported for one time step.
struct Step {
    long points = -1, cells = -1, fluid = -1;
    std::map<std::string, Range> arrays;  // "name/component"
};

std::map<double, Step> parseSeries(const std::string& text)
{
    std::map<double, Step> steps;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream l(line);
        std::string kind, name, w1, w2;
        double t;
        l >> kind >> t;
        if (kind == "time") l >> w1 >> steps[t].points >> w2 >> steps[t].cells;
        if (kind == "fluid") l >> steps[t].fluid;
        if (kind == "array") {
            int c;
            Range r;
            l >> name >> c >> r.lo >> r.hi;
            steps[t].arrays[name + "/" + std::to_string(c)] = r;
        }
    }
    return steps;
}

// The ranges the time folder has, keyed as ParaView's.
std::map<std::string, Range> folderRanges(const Case& c, const std::string& name)
{
    const std::string d = (c / name).string();
    std::vector<double> ux, uy;
    mps::readVectorField(d + "/U", ux, uy);
    std::vector<int> type = mps::readLabelField(d + "/particleType");
    return {{"p/0", rangeOf(mps::readScalarField(d + "/p"))},
            {"U/0", rangeOf(ux)},
            {"U/1", rangeOf(uy)},
            {"U/2", {0, 0}},
            {"nByN0/0", rangeOf(mps::readScalarField(d + "/nByN0"))},
            {"particleType/0", rangeOf(type)},
            {"freeSurface/0", rangeOf(mps::readLabelField(d + "/freeSurface"))},
            {"surfaceVector/0", rangeOf(mps::readScalarField(d + "/surfaceVector"))},
            {"id/0", {0, double(type.size() - 1)}}};
}

void requireParaView(const Case& c)
{
    int s = pvbatch("'" MPS_SOURCE_DIR "/tests/output/paraviewCheck.py' probe '" + (c / "probe.txt").string() + "'",
                    c / "log.probe");
    if (s != 0 || readText(c / "probe.txt") != "ok\n")
        GTEST_SKIP() << "ParaView is not usable (pvbatchRun exit " << s << "): " << readText(c / "log.probe")
                     << "\n  Install it as root: apt-get install --no-install-recommends paraview xvfb xauth; "
                        "tests/getParaViewPython <build>/paraview-python (Allwmake and Alltest do this)";
}

} // namespace

TEST(ParaView, ReadsTheSeriesAsTheTimeFoldersHaveIt)
{
    Case c("paraview", 0.03, 0.01);
    requireParaView(c);
    if (IsSkipped()) return;
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    ASSERT_EQ(pvbatch("'" MPS_SOURCE_DIR "/tests/output/paraviewCheck.py' series '" + c.str() + "' '" +
                          (c / "series.txt").string() + "'",
                      c / "log.series"),
              0)
        << readText(c / "log.series");
    auto steps = parseSeries(readText(c / "series.txt"));

    const auto names = timeNames(c);
    ASSERT_EQ(steps.size(), names.size()) << readText(c / "series.txt");
    auto it = steps.begin();
    for (const auto& name : names) {
        SCOPED_TRACE("time " + name);
        const Step& s = (it++)->second;
        EXPECT_EQ(std::prev(it)->first, name == "0" ? 0.0 : timeValue(c, name));
        std::vector<int> type = mps::readLabelField((c / name / "particleType").string());
        EXPECT_EQ(s.points, long(type.size()));
        EXPECT_EQ(s.cells, long(type.size())) << "one vertex cell per particle";
        EXPECT_EQ(s.fluid, long(std::count(type.begin(), type.end(), 0))) << "Threshold on particleType = 0";
        if (name == "0") continue;  // no diagnostics in the generated folder
        const auto expected = folderRanges(c, name);
        ASSERT_EQ(s.arrays.size(), expected.size());
        for (const auto& [key, r] : expected) {
            ASSERT_TRUE(s.arrays.count(key)) << key;
            EXPECT_DOUBLE_EQ(s.arrays.at(key).lo, r.lo) << key;
            EXPECT_DOUBLE_EQ(s.arrays.at(key).hi, r.hi) << key;
        }
    }
}

TEST(ParaView, RendersTheParticlesColouredByPressure)
{
    Case c("render", 0.02, 0.01);
    requireParaView(c);
    if (IsSkipped()) return;
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const fs::path png = c / "p.png";
    ASSERT_EQ(pvbatch("'" + scripts + "/renderParticles.py' '" + c.str() + "' 0.01 '" + png.string() + "' p --size=800x600",
                      c / "log.render"),
              0)
        << readText(c / "log.render");
    EXPECT_NE(readText(c / "log.render").find("at t = 0.01 coloured by p"), std::string::npos) << readText(c / "log.render");
    ASSERT_TRUE(fs::exists(png));
    ASSERT_EQ(pvbatch("'" MPS_SOURCE_DIR "/tests/output/paraviewCheck.py' image '" + png.string() + "' '" +
                          (c / "image.txt").string() + "'",
                      c / "log.image"),
              0)
        << readText(c / "log.image");
    std::istringstream in(readText(c / "image.txt"));
    std::string w;
    int width = 0, height = 0, colours = 0, red = 0, blue = 0, grey = 0;
    in >> w >> width >> height >> w >> colours >> w >> red >> w >> blue >> w >> grey;
    EXPECT_EQ(width, 800);
    EXPECT_EQ(height, 600);
    // A colour map, not a flat picture: deep water red, the surface blue, the walls grey.
    EXPECT_GT(colours, 200);
    EXPECT_GT(red, 500);
    EXPECT_GT(blue, 500);
    EXPECT_GT(grey, 500);
}
