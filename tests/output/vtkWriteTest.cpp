// The vtkWrite function object without ParaView: one .vtp per written time,
// the .pvd collection, the fields/format controls, nothing written unless
// asked for, and VTK of the last good state when a safety limit stops a run.

#include "OutputTestSupport.hpp"

#include "caseIO/FieldIO.hpp"

#include <set>

using namespace mpsOutputTest;

namespace {

// Names of the point arrays in a .vtp (its XML header is text in every format).
std::set<std::string> arrayNames(const fs::path& vtp)
{
    std::string text = readText(vtp);
    text = text.substr(0, text.find("<AppendedData"));
    std::set<std::string> names;
    std::string pd = text.substr(text.find("<PointData"), text.find("</PointData>") - text.find("<PointData"));
    std::regex name("<DataArray[^>]*Name=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(pd.begin(), pd.end(), name); it != std::sregex_iterator(); ++it)
        names.insert((*it)[1]);
    return names;
}

std::string headerOf(const fs::path& vtp)
{
    std::string text = readText(vtp);
    return text.substr(0, text.find("<AppendedData"));
}

} // namespace

TEST(VtkWrite, OneFilePerWrittenTimeListedInThePvd)
{
    Case c("series");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");

    const auto times = timeNames(c);
    ASSERT_EQ(times, (std::vector<std::string>{"0", "0.01", "0.02", "0.03", "0.04", "0.05"}));
    const auto pvd = readPvd(c);
    ASSERT_EQ(pvd.size(), times.size());
    const std::size_t n = mps::readLabelField((c / "0/particleType").string()).size();
    for (std::size_t k = 0; k < times.size(); ++k) {
        SCOPED_TRACE(times[k]);
        EXPECT_EQ(pvd[k].file, "tank_" + times[k] + ".vtp");
        // The collection carries the exact time value (17 digits), the one in uniform/time.
        if (k > 0) {
            EXPECT_EQ(pvd[k].time, timeValue(c, times[k]));
        }
        const std::string h = headerOf(c / "VTK" / pvd[k].file);
        EXPECT_NE(h.find("type=\"PolyData\""), std::string::npos);
        EXPECT_NE(h.find("format=\"appended\""), std::string::npos);
        EXPECT_NE(h.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
        EXPECT_NE(h.find("NumberOfPoints=\"" + std::to_string(n) + "\""), std::string::npos);
        EXPECT_NE(h.find("NumberOfVerts=\"" + std::to_string(n) + "\""), std::string::npos);
        EXPECT_EQ(arrayNames(c / "VTK" / pvd[k].file),
                  (std::set<std::string>{"p", "U", "nByN0", "particleType", "freeSurface", "surfaceVector", "id"}));
    }
    // The solver says what it wrote, with the time it took.
    EXPECT_EQ(countOf(readText(c / "log.mpsSloshingFoam"), "vtkWrite vtk: wrote VTK/tank_"), 6);
}

TEST(VtkWrite, FieldsAndAsciiFormatAreHonoured)
{
    Case c("ascii", 0.02);
    c.set("functions.vtk.fields=(p U particleType), functions.vtk.format=ascii");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const fs::path vtp = c / "VTK/tank_0.02.vtp";
    ASSERT_TRUE(fs::exists(vtp));
    EXPECT_EQ(arrayNames(vtp), (std::set<std::string>{"p", "U", "particleType"}));
    const std::string text = readText(vtp);
    EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(text.find("compressor="), std::string::npos);
}

TEST(VtkWrite, UncompressedBinaryOnRequest)
{
    Case c("raw", 0.01);
    c.set("functions.vtk.compression=off");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    const std::string h = headerOf(c / "VTK/tank_0.01.vtp");
    EXPECT_NE(h.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(h.find("compressor="), std::string::npos);
}

TEST(VtkWrite, NothingWrittenUnlessAsked)
{
    Case c("none", 0.01);
    c.set("functions.vtk.enabled=false");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    EXPECT_FALSE(fs::exists(c / "VTK"));
    EXPECT_TRUE(fs::exists(c / "0.01/p"));
    EXPECT_EQ(countOf(readText(c / "log.mpsSloshingFoam"), "vtkWrite"), 0);
}

TEST(VtkWrite, UnknownFieldIsAnErrorListingTheValidOnes)
{
    Case c("badField", 0.01);
    c.set("functions.vtk.fields=(p pressure)");
    c.generate();
    EXPECT_EQ(runSolver(c), 1);
    const std::string log = readText(c / "log.mpsSloshingFoam");
    EXPECT_NE(log.find("unknown field 'pressure'"), std::string::npos) << log;
    EXPECT_NE(log.find("p U nByN0 particleType freeSurface surfaceVector id"), std::string::npos) << log;
}

TEST(VtkWrite, SurfaceVectorOnlyWithThatModel)
{
    Case c("numberDensity", 0.01);
    c.set("freeSurfaceModel=numberDensity", "system/mpsSchemes");
    c.generate();
    ASSERT_EQ(runSolver(c), 0) << readText(c / "log.mpsSloshingFoam");
    EXPECT_EQ(arrayNames(c / "VTK/tank_0.01.vtp"),
              (std::set<std::string>{"p", "U", "nByN0", "particleType", "freeSurface", "id"}));

    c.set("functions.vtk.fields=(p surfaceVector)");
    EXPECT_EQ(runSolver(c, "log.explicit"), 1);
    EXPECT_NE(readText(c / "log.explicit").find("only with freeSurfaceModel surfaceVector"), std::string::npos);
}

TEST(VtkWrite, SafetyLimitStopWritesTheLastGoodStateToo)
{
    Case c("safety", 0.05);
    // Below the settling of the start lattice (about 0.035 m/s in the first
    // 0.05 s), so the limit stops the run within it.
    c.set("MPS.maxSpeed=0.01", "system/mpsSolution");
    c.generate();
    EXPECT_EQ(runSolver(c), 1);
    const std::string log = readText(c / "log.mpsSloshingFoam");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("The last good state was written to time ([^ ]+)\\.\\n"))) << log;
    const std::string last = m[1];
    EXPECT_TRUE(fs::exists(c / last / "uniform/time"));
    EXPECT_TRUE(fs::exists(c / "VTK" / ("tank_" + last + ".vtp")));
    const auto pvd = readPvd(c);
    ASSERT_FALSE(pvd.empty());
    EXPECT_EQ(pvd.back().file, "tank_" + last + ".vtp");
}
