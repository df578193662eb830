// Time folder names, listing, atomic writing and particle field files.

#include "TestSupport.hpp"

#include "caseIO/FieldIO.hpp"
#include "caseIO/TimeFolders.hpp"

#include <cmath>
#include <stdexcept>

using namespace mps;
using mpsTest::readFile;
using mpsTest::TempDir;
using mpsTest::writeFile;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<TimeDir>& t)
{
    std::vector<std::string> n;
    for (const auto& d : t) n.push_back(d.name);
    return n;
}

std::vector<std::string> folderNames(const std::string& dir)
{
    std::vector<std::string> n;
    for (const auto& de : fs::directory_iterator(dir)) n.push_back(de.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
}

} // namespace

// ---- timeName --------------------------------------------------------------

TEST(TimeFolders, TimeName)
{
    EXPECT_EQ(timeName(0), "0");
    EXPECT_EQ(timeName(1e-14), "0");
    EXPECT_EQ(timeName(-1e-14), "0");
    EXPECT_EQ(timeName(0.05), "0.05");
    EXPECT_EQ(timeName(1.1), "1.1");
    EXPECT_EQ(timeName(1e-05), "1e-05");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(timeName(3 * 0.1), "0.3");
    EXPECT_EQ(timeName(2), "2");
    EXPECT_EQ(timeName(100), "100");
    EXPECT_EQ(timeName(0.0123456789), "0.0123457");
    EXPECT_EQ(timeName(0.0123456789, 9), "0.0123456789");
    EXPECT_EQ(timeName(1234567.0), "1.23457e+06");
}

// ---- listTimes -------------------------------------------------------------

TEST(TimeFolders, ListTimesSortsNumericallyAndIgnoresOthers)
{
    TempDir c;
    for (const char* d : {"0", "0.1", "0.05", "1e-05", "10", "2", "constant", "system", ".hidden", ".5",
                          "0.orig", "1.5abc", ".mpsTmp.0.2.123"})
        fs::create_directories(c / d);
    writeFile(c / "3", "a file, not a folder\n");
    auto t = listTimes(c.str());
    EXPECT_EQ(names(t), (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "2", "10"}));
    ASSERT_EQ(t.size(), 6u);
    EXPECT_DOUBLE_EQ(t[1].value, 1e-05);
    EXPECT_DOUBLE_EQ(t[5].value, 10.0);
    TempDir empty;
    EXPECT_TRUE(listTimes(empty.str()).empty());
    EXPECT_TRUE(listTimes(empty / "doesNotExist").empty());
}

// ---- atomic time folders -----------------------------------------------------

TEST(TimeFolders, WriteTimeFolderAtomically)
{
    TempDir c;
    writeTimeFolderAtomically(c.str(), "0.1", [](const std::string& dir) {
        EXPECT_NE(fs::path(dir).filename().string(), "0.1");  // written elsewhere first
        EXPECT_FALSE(fs::exists(fs::path(dir).parent_path() / "0.1"));
        writeFile(dir + "/p", "p at 0.1\n");
    });
    EXPECT_EQ(readFile(c / "0.1/p"), "p at 0.1\n");
    EXPECT_EQ(folderNames(c.str()), (std::vector<std::string>{"0.1"}));
}

TEST(TimeFolders, FailedFillLeavesNoHalfWrittenFolder)
{
    TempDir c;
    writeTimeFolderAtomically(c.str(), "0", [](const std::string& dir) { writeFile(dir + "/U", "U at 0\n"); });
    EXPECT_THROW(writeTimeFolderAtomically(c.str(), "0.2",
                                           [](const std::string& dir) {
                                               writeFile(dir + "/U", "half");
                                               throw std::runtime_error("disk full");
                                           }),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(c / "0.2"));
    EXPECT_EQ(folderNames(c.str()), (std::vector<std::string>{"0"}));  // no temporary left either
    EXPECT_EQ(readFile(c / "0/U"), "U at 0\n");
    EXPECT_EQ(names(listTimes(c.str())), (std::vector<std::string>{"0"}));
}

TEST(TimeFolders, FailedRewriteKeepsThePreviousVersion)
{
    TempDir c;
    writeTimeFolderAtomically(c.str(), "0.5", [](const std::string& dir) { writeFile(dir + "/p", "old\n"); });
    EXPECT_THROW(writeTimeFolderAtomically(c.str(), "0.5",
                                           [](const std::string&) { throw std::runtime_error("crash"); }),
                 std::runtime_error);
    EXPECT_EQ(readFile(c / "0.5/p"), "old\n");
}

TEST(TimeFolders, RewritingAnExistingTimeReplacesIt)
{
    TempDir c;
    writeTimeFolderAtomically(c.str(), "0.5", [](const std::string& dir) {
        writeFile(dir + "/p", "old\n");
        writeFile(dir + "/stale", "only in the old version\n");
    });
    writeTimeFolderAtomically(c.str(), "0.5", [](const std::string& dir) { writeFile(dir + "/p", "new\n"); });
    EXPECT_EQ(readFile(c / "0.5/p"), "new\n");
    EXPECT_FALSE(fs::exists(c / "0.5/stale"));
    EXPECT_EQ(folderNames(c.str()), (std::vector<std::string>{"0.5"}));
}

TEST(TimeFolders, CrashLeftoversAreHiddenAndRemoved)
{
    TempDir c;
    writeTimeFolderAtomically(c.str(), "0", [](const std::string& dir) { writeFile(dir + "/U", "U\n"); });
    // What a killed process leaves behind: a hidden temporary folder.
    writeFile(c / ".mpsTmp.0.3.4242/U", "half-written");
    writeFile(c / ".mpsTmp.0.3.old/U", "moved aside");
    fs::create_directories(c / ".git");
    EXPECT_EQ(names(listTimes(c.str())), (std::vector<std::string>{"0"}));
    removeStaleTemporaries(c.str());
    EXPECT_EQ(folderNames(c.str()), (std::vector<std::string>{".git", "0"}));
    EXPECT_EQ(readFile(c / "0/U"), "U\n");
}

TEST(TimeFolders, WriteFileAtomically)
{
    TempDir c;
    writeFileAtomically(c / "f", "one");
    writeFileAtomically(c / "f", "two");
    EXPECT_EQ(readFile(c / "f"), "two");
    EXPECT_EQ(folderNames(c.str()), (std::vector<std::string>{"f"}));
    EXPECT_FOAM_ERROR(writeFileAtomically(c / "noSuchDir/f", "x"), "Cannot write file");
}

// ---- field files -------------------------------------------------------------

namespace {

FieldHeader header(const std::string& cls, const std::string& obj, WriteFormat fmt)
{
    FieldHeader h;
    h.className = cls;
    h.object = obj;
    h.location = "0.1";
    h.format = fmt;
    return h;
}

class FieldIOFormats : public ::testing::TestWithParam<WriteFormat> {};

} // namespace

TEST_P(FieldIOFormats, RoundTrip)
{
    TempDir c;
    WriteFormat fmt = GetParam();
    const std::vector<double> p = {0.0, -1.5, 1.0 / 3.0, 1e-300, 6.02214076e23, 101325.0};
    const std::vector<double> x = {0.0, 0.1, -2.25, 1.0 / 7.0};
    const std::vector<double> y = {1.0, -0.2, 3.5, 2.0 / 3.0};
    const std::vector<int> id = {0, 1, -7, 2147483647, -2147483647 - 1};

    writeScalarField(c / "p", header("scalarField", "p", fmt), p, 17);
    writeVectorField(c / "U", header("vectorField", "U", fmt), x, y, 17);
    writeLabelField(c / "id", header("labelField", "id", fmt), id);

    EXPECT_EQ(readScalarField(c / "p"), p);
    std::vector<double> rx, ry;
    readVectorField(c / "U", rx, ry);
    EXPECT_EQ(rx, x);
    EXPECT_EQ(ry, y);
    EXPECT_EQ(readLabelField(c / "id"), id);

    // Empty fields too.
    writeScalarField(c / "e", header("scalarField", "e", fmt), {}, 6);
    EXPECT_TRUE(readScalarField(c / "e").empty());

    // The file is an OpenFOAM field file: FoamFile header, then "N(".
    std::string text = readFile(c / "p");
    EXPECT_EQ(text.find("FoamFile"), text.find_first_not_of(" \n", text.find("*/") + 2));
    EXPECT_NE(text.find(std::string("format      ") + (fmt == WriteFormat::binary ? "binary" : "ascii")),
              std::string::npos);
    EXPECT_NE(text.find("class       scalarField;"), std::string::npos);
    EXPECT_NE(text.find(fmt == WriteFormat::binary ? "\n6(" : "\n6\n(\n"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(AsciiAndBinary, FieldIOFormats, ::testing::Values(WriteFormat::ascii, WriteFormat::binary),
                         [](const auto& info) { return info.param == WriteFormat::ascii ? "ascii" : "binary"; });

TEST(FieldIO, AsciiPrecisionIsHonoured)
{
    TempDir c;
    writeScalarField(c / "p", header("scalarField", "p", WriteFormat::ascii), {1.0 / 3.0}, 4);
    EXPECT_NE(readFile(c / "p").find("\n0.3333\n"), std::string::npos);
    EXPECT_DOUBLE_EQ(readScalarField(c / "p")[0], 0.3333);
}

TEST(FieldIO, ReadsUniformLists)
{
    TempDir c;
    std::string head = foamFileHeader(header("scalarField", "p", WriteFormat::ascii));
    writeFile(c / "p", head + "3{2.5}\n");
    EXPECT_EQ(readScalarField(c / "p"), (std::vector<double>{2.5, 2.5, 2.5}));
    writeFile(c / "U", foamFileHeader(header("vectorField", "U", WriteFormat::ascii)) + "2{(1 2 0)}\n");
    std::vector<double> x, y;
    readVectorField(c / "U", x, y);
    EXPECT_EQ(x, (std::vector<double>{1, 1}));
    EXPECT_EQ(y, (std::vector<double>{2, 2}));
}

TEST(FieldIO, WrongClassNamesTheFile)
{
    TempDir c;
    writeVectorField(c / "U", header("vectorField", "U", WriteFormat::ascii), {1}, {2}, 6);
    EXPECT_FOAM_ERROR(readScalarField(c / "U"), "Cannot read field file " + (c / "U"),
                      "class is vectorField, expected scalarField");
    std::vector<double> x, y;
    writeScalarField(c / "p", header("scalarField", "p", WriteFormat::ascii), {1}, 6);
    EXPECT_FOAM_ERROR(readVectorField(c / "p", x, y), c / "p", "expected vectorField");
    EXPECT_FOAM_ERROR(readLabelField(c / "p"), c / "p", "expected labelField");
}

TEST(FieldIO, TruncatedListsNameTheFile)
{
    TempDir c;
    std::string head = foamFileHeader(header("scalarField", "p", WriteFormat::ascii));
    writeFile(c / "short", head + "4\n(\n1\n2\n3\n)\n");
    EXPECT_FOAM_ERROR(readScalarField(c / "short"), "Cannot read field file " + (c / "short"),
                      "declares 4 items, found 3");
    writeFile(c / "cut", head + "3\n(\n1\n2\n");
    EXPECT_FOAM_ERROR(readScalarField(c / "cut"), c / "cut", "never closed", "declares 3 items, found 2");
    writeFile(c / "long", head + "2\n(\n1\n2\n3\n)\n");
    EXPECT_FOAM_ERROR(readScalarField(c / "long"), c / "long", "declares 2 items, found 3");
    writeFile(c / "noHeader", "3(1 2 3)\n");
    EXPECT_FOAM_ERROR(readScalarField(c / "noHeader"), c / "noHeader", "missing FoamFile header");

    // Binary: cut the file in the middle of the data.
    writeScalarField(c / "bin", header("scalarField", "p", WriteFormat::binary), {1, 2, 3, 4}, 6);
    std::string bin = readFile(c / "bin");
    std::size_t open = bin.find("4(");
    ASSERT_NE(open, std::string::npos);
    writeFile(c / "binCut", bin.substr(0, open + 2 + 2 * sizeof(double) + 3));
    EXPECT_FOAM_ERROR(readScalarField(c / "binCut"), c / "binCut", "declares 4 items (8 bytes each), but only 19 bytes follow");

    writeVectorField(c / "vbin", header("vectorField", "U", WriteFormat::binary), {1, 2}, {3, 4}, 6);
    std::string vbin = readFile(c / "vbin");
    writeFile(c / "vbinCut", vbin.substr(0, vbin.find("2(") + 2 + 4 * sizeof(double)));
    std::vector<double> x, y;
    EXPECT_FOAM_ERROR(readVectorField(c / "vbinCut", x, y), c / "vbinCut", "declares 2 items (24 bytes each)");

    EXPECT_FOAM_ERROR(readScalarField(c / "absent"), "Cannot open file", c / "absent");
}
