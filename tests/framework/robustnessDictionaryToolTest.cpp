// mpsDictionary on bad input and ambiguous requests: it does exactly what is
// asked or refuses with exit status 1 and the file untouched; it never
// crashes, hangs or grows without bound (issue 12). Every run is bounded by
// timeout(1) and a memory cap, so that a regression fails instead of stalling.

#include "ProcessSupport.hpp"
#include "TestSupport.hpp"

#include "dictionary/Dictionary.hpp"

#include <fstream>

#ifndef MPS_DICTIONARY_EXE
#error "MPS_DICTIONARY_EXE must be defined to the path of the mpsDictionary executable"
#endif

using namespace mps;
using mpsTest::readFile;
using mpsTest::TempDir;
using mpsTest::writeFile;

namespace {

mpsTest::ProcessResult tool(const std::vector<std::string>& args, const std::string& cwd = "")
{
    return mpsTest::runProcess(MPS_DICTIONARY_EXE, args, 20, cwd);
}

std::string repeat(const std::string& s, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

const std::string controlDict = "FoamFile\n{\n    object controlDict;\n}\nendTime 1;\nwriteInterval 0.1;\n";

class MpsDictionaryRefusals : public ::testing::Test {
protected:
    void SetUp() override { writeFile(file, controlDict); }
    // The tool refused (status 1), said why, and left the file alone.
    void expectRefused(const std::vector<std::string>& args, const std::string& why)
    {
        std::vector<std::string> all = {file};
        all.insert(all.end(), args.begin(), args.end());
        auto r = tool(all);
        EXPECT_EQ(r.status, 1) << r.out;
        EXPECT_NE(r.out.find(why), std::string::npos) << r.out;
        EXPECT_EQ(readFile(file), controlDict);
    }
    TempDir dir;
    std::string file = dir / "controlDict";
};

} // namespace

TEST(MpsDictionaryBadInput, DeepNestingIsAnErrorNotACrash)
{
    TempDir dir;
    writeFile(dir / "deep", repeat("a {", 20000) + repeat("}", 20000));
    auto r = tool({dir / "deep", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out.substr(0, 500);
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"Nesting too deep", dir / "deep:1:"})) << r.out.substr(0, 500);
}

TEST(MpsDictionaryBadInput, RegexKeywordWithManyParenthesesIsRefusedNotACrash)
{
    TempDir dir;
    writeFile(dir / "rx", "\"" + repeat("(", 20000) + "a" + repeat(")", 20000) + "\" 1;\n");
    auto r = tool({dir / "rx", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out.substr(0, 500);
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"Regular-expression keyword", "refused", dir / "rx:1:1"}));
}

TEST(MpsDictionaryBadInput, VariableCyclesAreNamedNotLoopedOn)
{
    TempDir dir;
    writeFile(dir / "cycle", "a \"${a}\";\nb ${${a}};\n");
    auto r = tool({dir / "cycle", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"refers to itself: a -> a", dir / "cycle:2:"})) << r.out;

    writeFile(dir / "grow", "a \"x${a}\";\nb ${${a}};\n");
    r = tool({dir / "grow", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("a -> a"), std::string::npos) << r.out;

    writeFile(dir / "pair", "a \"${b}\";\nb \"${a}\";\nc ${${a}};\n");
    r = tool({dir / "pair", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("a -> b -> a"), std::string::npos) << r.out;
}

TEST(MpsDictionaryBadInput, ExpansionThatDoublesAtEachLevelIsBounded)
{
    TempDir dir;
    std::string text = "v0 1;\n";
    for (int i = 1; i <= 40; ++i) text += "v" + std::to_string(i) + " $v" + std::to_string(i - 1) + " $v" + std::to_string(i - 1) + ";\n";
    writeFile(dir / "laughs", text);
    auto r = tool({dir / "laughs", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out.substr(0, 500);
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"copied tokens", dir / "laughs:"})) << r.out.substr(0, 500);

    // The same with dictionaries copied into dictionaries, and names built from names.
    text = "d0 { x 1; }\n";
    for (int i = 1; i <= 40; ++i) text += "d" + std::to_string(i) + " { p $d" + std::to_string(i - 1) + "; q $d" + std::to_string(i - 1) + "; }\n";
    writeFile(dir / "dicts", text);
    r = tool({dir / "dicts", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out.substr(0, 500);
    EXPECT_NE(r.out.find("copied tokens"), std::string::npos) << r.out.substr(0, 500);

    text = "n0 \"\";\n";
    for (int i = 1; i <= 40; ++i) text += "n" + std::to_string(i) + " \"${n" + std::to_string(i - 1) + "}${n" + std::to_string(i - 1) + "}\";\n";
    writeFile(dir / "names", text + "x ${${n40}};\n");
    r = tool({dir / "names", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out.substr(0, 500);
    EXPECT_NE(r.out.find("substitutions"), std::string::npos) << r.out.substr(0, 500);
}

TEST(MpsDictionaryBadInput, BacktrackingRegexKeywordCannotStallALookup)
{
    TempDir dir;
    writeFile(dir / "rx", "\"(a*)*b\" 1;\nc 2;\n");
    auto r = tool({dir / "rx", "-entry", std::string(40, 'a')});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("Cannot find entry"), std::string::npos) << r.out;
    r = tool({dir / "rx", "-entry", std::string(40, 'a') + "b", "-value"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "1\n");
}

TEST(MpsDictionaryBadInput, ManyEntriesAreReadWithoutQuadraticCost)
{
    TempDir dir;
    {
        std::ofstream os(dir / "big");
        for (int i = 0; i < 200000; ++i) os << "k" << i << ' ' << i << ";\n";
        os << "k7 seven;\n";  // a repeated keyword replaces the first, in place
    }
    auto r = tool({dir / "big", "-entry", "k199999", "-value"});
    EXPECT_EQ(r.status, 0) << r.out.substr(0, 500);
    EXPECT_EQ(r.out, "199999\n");
    r = tool({dir / "big", "-entry", "k7", "-value"});
    EXPECT_EQ(r.out, "seven\n");
}

TEST(MpsDictionaryBadInput, NulByteKeepsFileAndLineInTheMessage)
{
    TempDir dir;
    writeFile(dir / "nul", std::string("a 1;\nb\0c 2 }\n", 13));
    auto r = tool({dir / "nul", "-keywords"});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"b\\x00c", dir / "nul:2:", "FOAM exiting"})) << r.out;
}

TEST(MpsDictionaryBadInput, ByteOrderMarkIsNotPartOfTheFirstKeyword)
{
    TempDir dir;
    writeFile(dir / "bom", "\xEF\xBB\xBF" "FoamFile\n{\n    object bom;\n}\na 1;\n");
    auto r = tool({dir / "bom", "-entry", "FoamFile.object", "-value"});
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "bom\n");
}

TEST_F(MpsDictionaryRefusals, SetValueWithACommentIsRefused)
{
    expectRefused({"-set", "endTime=1 // comment"}, "comments are not allowed in a value");
    expectRefused({"-set", "endTime=1 /* c */"}, "comments are not allowed in a value");
}

TEST_F(MpsDictionaryRefusals, SetInsideAValueIsRefused)
{
    expectRefused({"-set", "endTime.x=3"}, "endTime is not a dictionary");
}

TEST_F(MpsDictionaryRefusals, SetEmptyValueIsRefused)
{
    expectRefused({"-set", "endTime="}, "the value is empty");
    expectRefused({"-set", "endTime=  "}, "the value is empty");
    expectRefused({"-set", ""}, "-set expects KEY=VALUE");
}

TEST_F(MpsDictionaryRefusals, SetValueMustBeOneValue)
{
    expectRefused({"-set", "endTime=1; evil 2"}, "a value is one value");
    expectRefused({"-set", "endTime=(1 2"}, "'(' is never closed");
    expectRefused({"-set", "endTime=1 2)"}, "')' has no matching '('");
    expectRefused({"-set", "endTime={ a 1; } 2"}, "must be the whole value");
    expectRefused({"-set", "endTime=#include \"x\""}, "directives");
    // What is allowed: lists, strings with ';', blocks, commas inside quotes.
    auto r = tool({file, "-set", "endTime=(1 2), writeInterval=\"a;b, c\""});
    ASSERT_EQ(r.status, 0) << r.out;
    Dictionary d = Dictionary::readString(readFile(file), "check");
    EXPECT_EQ(d.get<std::vector<int>>("endTime"), (std::vector<int>{1, 2}));
    EXPECT_EQ(d.get<std::string>("writeInterval"), "a;b, c");
}

TEST_F(MpsDictionaryRefusals, ConflictingActionsAreRefused)
{
    expectRefused({"-set", "endTime=2", "-remove", "writeInterval"}, "-set and -remove cannot be combined");
    expectRefused({"-expand", "-keywords"}, "-expand and -keywords cannot be combined");
    expectRefused({"-expand", "-entry", "endTime"}, "cannot be combined");
    expectRefused({"-remove", "endTime", "-entry", "endTime"}, "cannot be combined");
    expectRefused({"-value"}, "-value prints the value of an -entry");
    // -set and -add together do both.
    auto r = tool({file, "-set", "endTime=2", "-add", "deltaT=0.5"});
    ASSERT_EQ(r.status, 0) << r.out;
    Dictionary d = Dictionary::readString(readFile(file), "check");
    EXPECT_EQ(d.get<int>("endTime"), 2);
    EXPECT_EQ(d.get<double>("deltaT"), 0.5);
}

TEST(MpsDictionaryCase, RelativeFileIsInTheCaseDirectory)
{
    TempDir caseDir, elsewhere;
    writeFile(caseDir / "system/controlDict", controlDict);
    auto r = tool({"-case", caseDir.path().string(), "system/controlDict", "-entry", "endTime", "-value"}, elsewhere.path().string());
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "1\n");
    r = tool({"-case", caseDir.path().string(), "system/controlDict", "-set", "endTime=3"}, elsewhere.path().string());
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(Dictionary::readFile(caseDir / "system/controlDict").get<int>("endTime"), 3);
    EXPECT_FALSE(std::filesystem::exists(elsewhere / "system"));
    // Without -case, relative to the current directory as before.
    r = tool({"system/controlDict", "-entry", "endTime", "-value"}, caseDir.path().string());
    EXPECT_EQ(r.out, "3\n");
}

TEST(MpsDictionaryExpand, DictionaryVariableInsideAValueIsRefusedNotWrittenUnreadable)
{
    TempDir dir;
    writeFile(dir / "d", "FoamFile { version 2.0; }\nmaxCo $FoamFile 0.2;\n");
    auto r = tool({dir / "d", "-expand"});
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_TRUE(mpsTest::containsAll(r.out, {"$FoamFile names a dictionary", dir / "d:2:"})) << r.out;
}

TEST(MpsDictionaryExpand, OutputReadsBackAsTheSameDictionary)
{
    TempDir dir;
    writeFile(dir / "d", "FoamFile { version 2.0; }\n\"a\\\"b\" 1;\n\"(U|p)Final\" { x 1; }\n"
                         "base { s PCG; }\np { $base; t 1; }\nq $base;\nl ($base 2);\nw ${p.t};\n");
    auto r = tool({dir / "d", "-expand"});
    ASSERT_EQ(r.status, 0) << r.out;
    Dictionary again = Dictionary::readString(r.out, "expanded");
    EXPECT_EQ(again.str(), r.out);
    EXPECT_EQ(again.get<int>("a\"b"), 1);
    EXPECT_EQ(again.subDict("q").get<std::string>("s"), "PCG");
}
