// Bad dictionary and field-file input ends in a clear error (file, line, the
// limit and the fix), never in a crash, a wrong value or lost context (issue 12).

#include "TestSupport.hpp"

#include "caseIO/FieldIO.hpp"
#include "dictionary/Dictionary.hpp"

#include <cstdlib>
#include <string>

using namespace mps;
using mpsTest::TempDir;
using mpsTest::writeFile;

namespace {

std::string repeat(const std::string& s, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

} // namespace

TEST(DictionaryLimits, DeeplyNestedSubDictionariesAreAnErrorNotAStackOverflow)
{
    std::string text = "top 1;\n" + repeat("a {", 20000) + repeat("}", 20000) + "\n";
    EXPECT_FOAM_ERROR(Dictionary::readString(text, "system/deep"), "Nesting too deep", "at most 200 levels",
                      "system/deep:2:", "Flatten the input");
    // 200 levels are fine.
    Dictionary d = Dictionary::readString(repeat("a {", 200) + "x 1;" + repeat("}", 200), "system/ok");
    const Dictionary* s = &d;
    for (int i = 0; i < 200; ++i) s = &s->subDict("a");
    EXPECT_EQ(s->get<int>("x"), 1);
}

TEST(DictionaryLimits, DeeplyNestedListsAreAnError)
{
    std::string text = "x\n" + repeat("(", 20000) + repeat(")", 20000) + ";\n";
    EXPECT_FOAM_ERROR(Dictionary::readString(text, "system/lists"), "Nesting too deep", "system/lists:2:");
    std::string mixed = repeat("a {", 150) + "x " + repeat("({", 30) + repeat("})", 30) + ";" + repeat("}", 150);
    EXPECT_FOAM_ERROR(Dictionary::readString(mixed, "system/mixed"), "Nesting too deep", "system/mixed:1:");
    // A variable's brackets count where it is used.
    std::string copied = "l " + repeat("(", 150) + repeat(")", 150) + ";\nm " + repeat("(", 100) + "$l" +
                         repeat(")", 100) + ";\n";
    EXPECT_FOAM_ERROR(Dictionary::readString(copied, "system/copied"), "Nesting too deep", "system/copied:2:");
}

TEST(DictionaryLimits, EnvironmentVariablesHoldPlainValuesOnly)
{
    for (const char* value : {")", "(1 2", "1; b 2", "{ a 1; }", "$HOME"}) {
        SCOPED_TRACE(value);
        setenv("MPS_ROBUSTNESS_TEST", value, 1);
        EXPECT_FOAM_ERROR(Dictionary::readString("a $MPS_ROBUSTNESS_TEST;", "system/env"),
                          "environment variable MPS_ROBUSTNESS_TEST holds", "system/env:1:3");
    }
    setenv("MPS_ROBUSTNESS_TEST", "(1 2) 3", 1);
    EXPECT_EQ(Dictionary::readString("a $MPS_ROBUSTNESS_TEST;", "system/env").entry("a").tokens().size(), 5u);
    unsetenv("MPS_ROBUSTNESS_TEST");
}

TEST(DictionaryLimits, RegexKeywordTooDeepOrTooLongIsRefusedBeforeCompiling)
{
    std::string deep = "\"" + repeat("(", 20000) + "a" + repeat(")", 20000) + "\" 1;\n";
    EXPECT_FOAM_ERROR(Dictionary::readString("ok 1;\n" + deep, "system/rx"), "Regular-expression keyword",
                      "refused", "40001 characters long", "system/rx:2:1", "Simplify the pattern");
    std::string nested = "\"" + repeat("(", 40) + "a" + repeat(")", 40) + "\" 1;\n";
    EXPECT_FOAM_ERROR(Dictionary::readString(nested, "system/rx"), "nested more than 32 deep", "system/rx:1:1");
    std::string longOne = "\"" + repeat("a|", 3000) + "b\" 1;";
    EXPECT_FOAM_ERROR(Dictionary::readString(longOne, "system/rx"), "6001 characters long", "limit is 1000");
    EXPECT_FOAM_ERROR(Dictionary::readString("\"((a{100}){100}){100}\" 1;", "system/rx"),
                      "more than 2000 states");
    // Ordinary patterns still work.
    Dictionary d = Dictionary::readString("\"(U|k|epsilon)Final\" 1;\n\"div\\(.*\\)\" 2;\n\"a{3}\" 3;", "ok");
    EXPECT_EQ(d.get<int>("kFinal"), 1);
    EXPECT_EQ(d.get<int>("div(phi,U)"), 2);
    EXPECT_EQ(d.get<int>("aaa"), 3);
}

TEST(DictionaryLimits, ControlBytesAreShownEscapedAndKeepFileAndLine)
{
    std::string text = std::string("a 1;\nke\0y 2 }\n", 14);
    std::string msg = mpsTest::errorOf([&]() { Dictionary::readString(text, "system/nul"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"ke\\x00y", "system/nul:2:", "^"})) << msg;
    EXPECT_EQ(msg.find('\0'), std::string::npos);
}

TEST(DictionaryLimits, LongSourceLinesAreQuotedAroundTheErrorOnly)
{
    std::string text = "a " + std::string(5000, 'x') + " }";
    std::string msg = mpsTest::errorOf([&]() { Dictionary::readString(text, "system/long"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"system/long:1:5004", "    ...xxx", "xxx }\n", "^"})) << msg;
    EXPECT_LT(msg.size(), 600u) << msg;
}

TEST(DictionaryLimits, ByteOrderMarkIsSkipped)
{
    Dictionary d = Dictionary::readString("\xEF\xBB\xBF" "FoamFile { object x; }\na 1;\n", "system/bom");
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "x");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "a"}));
    EXPECT_FOAM_ERROR(Dictionary::readString("\xEF\xBB\xBF}", "system/bom"), "unmatched '}'", "system/bom:1:1\n");
    // Found by fuzzing: a second mark (two files joined) would become part of a keyword
    // that, written at the start of a file, reads back without it.
    EXPECT_FOAM_ERROR(Dictionary::readString("\xEF\xBB\xBF\xEF\xBB\xBF" "FoamFile { }", "system/bom2"),
                      "byte-order mark (U+FEFF, invisible) inside the word", "system/bom2:1:1\n");
    EXPECT_FOAM_ERROR(Dictionary::readString("a 1;\nb\xEF\xBB\xBF 2;", "system/bom3"), "system/bom3:2:2\n");
}

TEST(DictionaryLimits, NumbersOutOfRangeAreErrorsNotWrongValues)
{
    Dictionary d = Dictionary::readString("big 99999999999999999999;\nint 3000000000;\n"
                                          "list 100000000000{1};\nneg -2(1 2);\nhuge " +
                                              std::string(100, '4') + "(1);\n",
                                          "system/numbers");
    EXPECT_FOAM_ERROR(d.get<long>("big"), "an integer (64-bit)", "system/numbers:1:");
    EXPECT_FOAM_ERROR(d.get<int>("int"), "an integer (32-bit)", "system/numbers:2:");
    EXPECT_EQ(d.get<long>("int"), 3000000000L);
    EXPECT_FOAM_ERROR(d.get<std::vector<double>>("list"), "uniform list of at most 10000000 items");
    EXPECT_FOAM_ERROR(d.get<std::vector<double>>("neg"), "list size (not negative)");
    EXPECT_FOAM_ERROR(d.get<std::vector<double>>("huge"), "an integer (64-bit)");
}

TEST(FieldFileLimits, CountMismatchGivesLineAndBothCounts)
{
    TempDir c;
    std::string items;
    for (int i = 0; i < 99; ++i) items += std::to_string(i) + "\n";
    writeFile(c / "p", "FoamFile\n{\n    format ascii;\n    class scalarField;\n}\n\n100\n(\n" + items + ")\n");
    EXPECT_FOAM_ERROR(readScalarField(c / "p"), "Cannot read field file " + (c / "p"),
                      "declares 100 items, found 99", (c / "p") + ":7");
    writeFile(c / "U", "FoamFile\n{\n    format ascii;\n    class vectorField;\n}\n2\n(\n(1 2 0)\n(3 4 0)\n(5 6 0)\n)\n");
    std::vector<double> x, y;
    EXPECT_FOAM_ERROR(readVectorField(c / "U", x, y), "declares 2 items, found 3", (c / "U") + ":6");
    writeFile(c / "id", "FoamFile\n{\n    format ascii;\n    class labelField;\n}\n3\n(\n1\n2\n1e40\n)\n");
    EXPECT_FOAM_ERROR(readLabelField(c / "id"), "expected an integer label", (c / "id") + ":10");
    writeFile(c / "uniform", "FoamFile\n{\n    format ascii;\n    class vectorField;\n}\n20000000{(1 2 0)}\n");
    EXPECT_FOAM_ERROR(readVectorField(c / "uniform", x, y), "at most 10000000 items", (c / "uniform") + ":6");
    writeFile(c / "zero", "FoamFile\n{\n    format ascii;\n    class vectorField;\n}\n0{(1 2 0)}\n");
    readVectorField(c / "zero", x, y);
    EXPECT_TRUE(x.empty() && y.empty());
}

namespace {

// What mpsDictionary -expand prints for d reads back as the same dictionary.
::testing::AssertionResult writesBackTheSame(const Dictionary& d)
{
    std::string written = d.str();
    std::string again;
    try {
        again = Dictionary::readString(written, "expanded").str();
    } catch (const FoamError& e) {
        return ::testing::AssertionFailure() << "does not read back: " << e.what() << "\n" << written;
    }
    if (again != written) return ::testing::AssertionFailure() << "reads back as\n" << again << "\nnot\n" << written;
    return ::testing::AssertionSuccess();
}

} // namespace

TEST(DictionaryExpand, TutorialDictionariesWriteBackTheSame)
{
    namespace fs = std::filesystem;
    int checked = 0;
    for (const auto& f : fs::recursive_directory_iterator(fs::path(MPS_SOURCE_DIR) / "tutorials")) {
        std::string parent = f.path().parent_path().filename().string();
        if (!f.is_regular_file() || (parent != "system" && parent != "constant")) continue;
        SCOPED_TRACE(f.path().string());
        EXPECT_TRUE(writesBackTheSame(Dictionary::readFile(f.path().string())));
        ++checked;
    }
    EXPECT_GE(checked, 10);
}

TEST(DictionaryExpand, TrickyExpansionsWriteBackTheSameOrAreRefused)
{
    const char* cases[] = {
        "\"a\\\"b\" 1;\n\"e\\\\.f\" 2;",                          // quotes and backslashes in keywords
        "base { s PCG; t 1; }\np { $base; t 2; }\nq $base;",      // $dict; merges, key $dict; copies
        "base { s PCG; }\nl ($base 2);\nm { n ($base); }",        // a dictionary inside a list
        "a 1;\nb { c $..a; d ${:a}; }\ne $b.c;",                  // scoped names
        "x 3;\nv \"x\";\nn ${$v};",                                // names built from names
        "\"(U|p)Final\" { x 1; }\nUFinal { y 2; }",              // patterns and literals
        "s \"with;semi\";\nt \"line\nbreak\";\nu \"tab\there\";", // strings that look like syntax
        "d [0 1 -1 0 0 0 0] 0.1;\nw word(with,commas);\ne ;",     // dimensions, words, empty value
        // Found by fuzzing (use after free): the merge adds to the dictionary it copies.
        "c { d { d { a 1; b 2; c 3; e 4; f 5; } g 6; } $d; }",
    };
    for (const char* text : cases) {
        SCOPED_TRACE(text);
        EXPECT_TRUE(writesBackTheSame(Dictionary::readString(text, "system/tricky")));
    }
    Dictionary merged = Dictionary::readString("c { d { d { a 1; b 2; } g 6; } $d; }", "system/t");
    EXPECT_EQ(merged.subDict("c").subDict("d").keys(), (std::vector<std::string>{"d", "g", "a", "b"}));
    EXPECT_EQ(merged.subDict("c").keys(), (std::vector<std::string>{"d", "g"}));
    // Found by fuzzing: a word with an unclosed '(' would take the ')' written after it.
    EXPECT_FOAM_ERROR(Dictionary::readString("a 1x(y;\nl (1 ($a));", "system/t"), "the word '1x(y' has a '('",
                      "system/t:1:3", "balanced parentheses only");
    // A dictionary spliced into a value would write an entry that reads back differently.
    EXPECT_FOAM_ERROR(Dictionary::readString("FoamFile { version 2.0; }\nmaxCo $FoamFile 0.2;", "system/t"),
                      "$FoamFile names a dictionary", "system/t:2:7", "alone as the whole value");
}
