// The mpsDictionary utility, run as a separate process on scratch files.

#include "ProcessSupport.hpp"
#include "TestSupport.hpp"

#include "dictionary/Dictionary.hpp"

#ifndef MPS_DICTIONARY_EXE
#error "MPS_DICTIONARY_EXE must be defined to the path of the mpsDictionary executable"
#endif

using namespace mps;
using mpsTest::readFile;
using mpsTest::TempDir;
using mpsTest::writeFile;
namespace fs = std::filesystem;

namespace {

using Result = mpsTest::ProcessResult;

Result tool(const std::vector<std::string>& args) { return mpsTest::runProcess(MPS_DICTIONARY_EXE, args); }

const std::string sample = R"(/*--------------------------------*- C++ -*----------------------------------*\
  mpsFoam test dictionary
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      mpsSolution;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// The pressure solver.
a
{
    b       0;      // set by the test
    other   (4 5 6);
    /* block comment inside a */
}

c           (9 9 9);    /* keep me */
d 1;// no space

// ************************************************************************* //
)";

class MpsDictionaryTool : public ::testing::Test {
protected:
    void SetUp() override
    {
        file = dir / "system/mpsSolution";
        writeFile(file, sample);
    }
    TempDir dir;
    std::string file;
};

std::string replaceOnce(std::string s, const std::string& from, const std::string& to)
{
    std::size_t p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

} // namespace

TEST_F(MpsDictionaryTool, Entry)
{
    Result r = tool({file, "-entry", "a.b"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "b 0;\n");
    r = tool({file, "-entry", "c"});
    EXPECT_EQ(r.out, "c (9 9 9);\n");
    r = tool({file, "-entry", "a/other"});
    EXPECT_EQ(r.out, "other (4 5 6);\n");
}

TEST_F(MpsDictionaryTool, EntryValue)
{
    Result r = tool({file, "-entry", "a.other", "-value"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "(4 5 6)\n");
    r = tool({file, "-entry", "FoamFile.object", "-value"});
    EXPECT_EQ(r.out, "mpsSolution\n");
    r = tool({file, "-entry", "a"});
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"a\n{\n", "b", "0;", "other", "(4 5 6);", "}\n"}));
}

TEST_F(MpsDictionaryTool, Keywords)
{
    Result r = tool({file, "-keywords"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "FoamFile\na\nc\nd\n");
    r = tool({file, "-entry", "a", "-keywords"});
    EXPECT_EQ(r.out, "b\nother\n");
    r = tool({file, "-entry", "c", "-keywords"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find("is not a dictionary"), std::string::npos) << r.out;
}

TEST_F(MpsDictionaryTool, Expand)
{
    writeFile(dir / "system/common", "nu 1e-06;\nbase { solver PCG; tolerance 1e-8; }\n");
    writeFile(dir / "system/expandMe", "#include \"common\"\nviscosity $nu;\np { $base; tolerance 1e-6; }\n"
                                       "q $base;\n#remove nu\n");
    Result r = tool({dir / "system/expandMe", "-expand"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out.find('#'), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find('$'), std::string::npos) << r.out;
    // The expanded text is itself a dictionary with the resolved values.
    Dictionary e = Dictionary::readString(r.out, "expanded");
    EXPECT_EQ(e.keys(), (std::vector<std::string>{"base", "viscosity", "p", "q"}));
    EXPECT_DOUBLE_EQ(e.get<double>("viscosity"), 1e-6);
    EXPECT_EQ(e.subDict("p").get<std::string>("solver"), "PCG");
    EXPECT_DOUBLE_EQ(e.subDict("p").get<double>("tolerance"), 1e-6);
    EXPECT_DOUBLE_EQ(e.subDict("q").get<double>("tolerance"), 1e-8);
}

TEST_F(MpsDictionaryTool, SetChangesOnlyThoseBytes)
{
    Result r = tool({file, "-set", "a.b=1, c=(1 2 3)"});
    ASSERT_EQ(r.status, 0) << r.out;
    std::string expected = replaceOnce(replaceOnce(sample, "b       0;", "b       1;"), "(9 9 9)", "(1 2 3)");
    EXPECT_EQ(readFile(file), expected);
    // Setting the same values again changes nothing.
    r = tool({file, "-set", "a.b=1"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(readFile(file), expected);
    // A value that becomes a dictionary, and -add as a synonym.
    r = tool({file, "-add", "d={ x 1; }"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(readFile(file), replaceOnce(expected, "d 1;", "d { x 1; }"));
}

TEST_F(MpsDictionaryTool, SetCreatesMissingEntriesAndSubDictionaries)
{
    Result r = tool({file, "-set", "a.newKey=5"});
    ASSERT_EQ(r.status, 0) << r.out;
    std::string afterNewKey = replaceOnce(sample, "    /* block comment inside a */\n}",
                                          "    /* block comment inside a */\n    newKey 5;\n}");
    EXPECT_EQ(readFile(file), afterNewKey);

    r = tool({file, "-set", "x.y.z=3"});
    ASSERT_EQ(r.status, 0) << r.out;
    std::string text = readFile(file);
    EXPECT_EQ(text, afterNewKey + "x\n{\n    y\n    {\n        z 3;\n    }\n}\n");
    Dictionary d = Dictionary::readString(text, "check");
    EXPECT_EQ(d.subDict("x").subDict("y").get<int>("z"), 3);
    EXPECT_EQ(d.subDict("a").get<int>("newKey"), 5);

    r = tool({file, "-set", "a.deeper.k=(1 2)"});
    ASSERT_EQ(r.status, 0) << r.out;
    d = Dictionary::readString(readFile(file), "check");
    EXPECT_EQ(d.subDict("a").subDict("deeper").get<std::vector<int>>("k"), (std::vector<int>{1, 2}));
    EXPECT_EQ(d.subDict("a").get<int>("b"), 0);
}

TEST_F(MpsDictionaryTool, Remove)
{
    Result r = tool({file, "-remove", "a.other"});
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(readFile(file), replaceOnce(sample, "    other   (4 5 6);\n", ""));
    r = tool({file, "-remove", "a"});
    ASSERT_EQ(r.status, 0) << r.out;
    Dictionary d = Dictionary::readString(readFile(file), "check");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "c", "d"}));
    EXPECT_NE(readFile(file).find("// The pressure solver."), std::string::npos);
    EXPECT_NE(readFile(file).find("/* keep me */"), std::string::npos);
}

TEST_F(MpsDictionaryTool, MissingKeyFails)
{
    for (const auto& args : std::vector<std::vector<std::string>>{{file, "-entry", "nope"},
                                                                  {file, "-entry", "a.nope", "-value"},
                                                                  {file, "-remove", "a.nope"}}) {
        Result r = tool(args);
        EXPECT_NE(r.status, 0) << r.out;
        EXPECT_NE(r.out.find("nope"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("FOAM FATAL ERROR"), std::string::npos) << r.out;
    }
    EXPECT_EQ(readFile(file), sample);
}

TEST_F(MpsDictionaryTool, BrokenFileIsReportedAndNotModified)
{
    const std::string broken = "FoamFile { version 2.0; }\na\n{\n    b 1\n}\nc 2;\n";
    writeFile(file, broken);
    auto mtime = fs::last_write_time(file);
    for (const auto& args : std::vector<std::vector<std::string>>{{file, "-set", "c=3"},
                                                                  {file, "-set", "a.b=2"},
                                                                  {file, "-remove", "c"},
                                                                  {file, "-entry", "c"},
                                                                  {file, "-expand"}}) {
        Result r = tool(args);
        EXPECT_NE(r.status, 0) << args[1] << ": " << r.out;
        EXPECT_NE(r.out.find(file + ":5:1"), std::string::npos) << args[1] << ": " << r.out;
        EXPECT_NE(r.out.find("missing ';'"), std::string::npos) << r.out;
        EXPECT_EQ(readFile(file), broken) << args[1];
    }
    EXPECT_EQ(fs::last_write_time(file), mtime);
    // No temporary file is left next to it.
    for (const auto& de : fs::directory_iterator(fs::path(file).parent_path()))
        EXPECT_EQ(de.path().filename().string(), "mpsSolution");
}

TEST_F(MpsDictionaryTool, SetValueThatWouldBreakTheFileIsRefused)
{
    Result r = tool({file, "-set", "a.b=(1 2"});
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_EQ(readFile(file), sample);
    r = tool({file, "-set", "novalue"});
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("KEY=VALUE"), std::string::npos) << r.out;
    EXPECT_EQ(readFile(file), sample);
}

TEST_F(MpsDictionaryTool, CommandLineErrors)
{
    Result r = tool({});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find("Expected argument <dictionary>"), std::string::npos) << r.out;
    r = tool({file, "-bogus"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find("Unknown option '-bogus'"), std::string::npos) << r.out;
    r = tool({dir / "absent", "-keywords"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find("Cannot open file"), std::string::npos) << r.out;
    r = tool({"-help"});
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("-set"), std::string::npos);
}
