// Every way reading a dictionary can fail, and what the message tells the user.

#include "TestSupport.hpp"

#include "dictionary/Dictionary.hpp"

#include <functional>

using namespace mps;
using mpsTest::errorOf;
using mpsTest::TempDir;
using mpsTest::writeFile;

namespace {

Dictionary parse(const std::string& text, const std::string& name)
{
    return Dictionary::readString(text, name);
}

} // namespace

// ---- syntax errors: file, line, column and the line itself -----------------

TEST(DictionaryErrors, MissingSemicolonBeforeClosingBrace)
{
    std::string msg = errorOf([] {
        parse("solvers\n{\n    p\n    {\n        solver PCG\n    }\n}\n", "system/mpsSolution");
    });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"Syntax error", "missing ';' after entry 'solver' (line 5) before '}'",
                                           "system/mpsSolution:6:5", "\n        }\n        ^"}));
}

TEST(DictionaryErrors, UnterminatedString)
{
    std::string msg = errorOf([] { parse("a 1;\nname \"abc;\nb 2;\n", "f"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"unterminated string", "f:2:6", "\n    name \"abc;\n         ^"}));
}

TEST(DictionaryErrors, UnmatchedClosingBrace)
{
    std::string msg = errorOf([] { parse("a 1;\nb { c 2; }\n}\n", "f"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"unmatched '}'", "f:3:1", "\n    }\n    ^"}));
}

TEST(DictionaryErrors, MissingClosingBraceAtEndOfFile)
{
    std::string msg = errorOf([] { parse("a 1;\nouter\n{\n    inner\n    {\n        b 1;\n    }\n", "f"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"missing '}' closing dictionary 'f.outer' opened at line 3", "f:8:1"}));
}

TEST(DictionaryErrors, MissingSemicolonAtEndOfFile)
{
    std::string msg = errorOf([] { parse("a 1;\nendTime 5\n", "f"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"missing ';' at the end of entry 'endTime'", "f:2:1", "endTime 5"}));
}

TEST(DictionaryErrors, UnclosedParenthesisNamesWhereItWasOpened)
{
    std::string msg = errorOf([] { parse("a 1;\nlist (1 2;\nb 3;\n", "f"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"'(' opened at f:2:6", "never closed", "'list'"}));
    // A '}' cannot close a '('.
    msg = errorOf([] { parse("d\n{\n    list (1 2;\n}\n", "g"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"'}' does not match '(' opened at line 3", "g:4:1"}));
}

TEST(DictionaryErrors, OtherLexicalErrors)
{
    EXPECT_FOAM_ERROR(parse("a 1; /* open\n comment", "f"), "unterminated /* comment", "f:1:6");
    EXPECT_FOAM_ERROR(parse("nu [0 2 -1 0 0 0 0 1e-6;\n", "f"), "unterminated dimension set", "f:1:4");
    EXPECT_FOAM_ERROR(parse("a 1];\n", "f"), "unmatched ']'", "f:1:4");
    EXPECT_FOAM_ERROR(parse("a 'x';\n", "f"), "single quotes", "use double quotes", "f:1:3");
    EXPECT_FOAM_ERROR(parse("a 1;\n 2 3;\n", "f"), "expected a keyword, found number 2", "f:2:2");
    EXPECT_FOAM_ERROR(parse("(1 2);\n", "f"), "expected a keyword, found '('", "f:1:1");
    EXPECT_FOAM_ERROR(parse("a ${b;\n", "f"), "unterminated ${...}", "f:1:3");
    EXPECT_FOAM_ERROR(parse("a $;\n", "f"), "'$' must be followed by a variable name", "f:1:3");
    EXPECT_FOAM_ERROR(parse("# 1;\n", "f"), "'#' must start a directive", "f:1:1");
    EXPECT_FOAM_ERROR(parse("\"(a\" 1;\n", "f"), "Invalid regular-expression keyword", "f:1:1");
}

TEST(DictionaryErrors, SyntaxErrorInIncludedFileNamesThatFile)
{
    TempDir dir;
    writeFile(dir / "case/system/controlDict", "a 1;\n#include \"common\"\n");
    writeFile(dir / "case/system/common", "b 2;\nc { d 3 }\n");
    std::string msg = errorOf([&] { Dictionary::readFile(dir / "case/system/controlDict", "system/controlDict"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"system/common:2:9", "missing ';' after entry 'd'", "c { d 3 }"}));
}

TEST(DictionaryErrors, MissingFile)
{
    TempDir dir;
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir / "system/controlDict", "system/controlDict"),
                      "Cannot open file 'system/controlDict'", "does not exist");
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir.str(), "aFolder"), "Cannot open file 'aFolder'");
}

// ---- missing keywords --------------------------------------------------------

TEST(DictionaryErrors, MissingKeywordNamesDictionaryPathAndKeyword)
{
    TempDir dir;
    writeFile(dir / "system/mpsSolution", "solvers\n{\n    p\n    {\n        solver PCG;\n    }\n}\n");
    Dictionary d = Dictionary::readFile(dir / "system/mpsSolution", "system/mpsSolution");
    const Dictionary& p = d.subDict("solvers").subDict("p");
    EXPECT_FOAM_ERROR(p.get<double>("tolerance"), "Keyword 'tolerance' is undefined",
                      "dictionary 'system/mpsSolution.solvers.p'", "file: system/mpsSolution",
                      "starting at line 4", "tolerance <value>;");
    EXPECT_FOAM_ERROR(d.subDict("solvers").subDict("U"), "Keyword 'U' is undefined",
                      "dictionary 'system/mpsSolution.solvers'");
    EXPECT_FOAM_ERROR(d.entry("relaxationFactors"), "Keyword 'relaxationFactors' is undefined",
                      "dictionary 'system/mpsSolution'");
}

// ---- wrong types ---------------------------------------------------------------

TEST(DictionaryErrors, WrongTypeSaysWhatWasExpected)
{
    Dictionary d = parse("startTime 0;\ndeltaT abc;\nn 1.5;\nw 5;\ntwo 0.1 0.2;\nempty ;\nsub { a 1; }\n",
                         "system/controlDict");
    std::string msg = errorOf([&] { d.get<double>("deltaT"); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"Wrong type for entry 'system/controlDict.deltaT'",
                                           "expected a number, found word 'abc'", "system/controlDict:2:8",
                                           "\n    deltaT abc;\n           ^"}));
    EXPECT_FOAM_ERROR(d.get<int>("n"), "expected an integer, found number 1.5", "system/controlDict:3:3");
    EXPECT_FOAM_ERROR(d.get<std::string>("w"), "expected a word, found number 5");
    EXPECT_FOAM_ERROR(d.get<double>("two"), "expected end of entry (one value), found number 0.2");
    EXPECT_FOAM_ERROR(d.get<double>("empty"), "expected a number, found end of entry", "system/controlDict:6:1");
    EXPECT_FOAM_ERROR(d.get<double>("sub"), "'system/controlDict.sub' is a dictionary, but a value was expected");
    EXPECT_FOAM_ERROR(d.subDict("deltaT"), "'system/controlDict.deltaT' is not a dictionary", "deltaT { ... }");
    EXPECT_FOAM_ERROR(d.optionalSubDict("deltaT"), "is not a dictionary");
    // getOrDefault only defaults a missing entry, never a bad one.
    EXPECT_FOAM_ERROR(d.getOrDefault<double>("deltaT", 1.0), "expected a number, found word 'abc'");
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("missing", 1.0), 1.0);
}

TEST(DictionaryErrors, GetWordOfListsTheValidValues)
{
    Dictionary d = parse("a\n{\n    scheme  foo;\n    good    rk2;\n}\n", "system/mpsSchemes");
    const Dictionary& a = d.subDict("a");
    std::string msg = errorOf([&] { a.getWordOf("scheme", {"euler", "rk2", "symplectic"}); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"Unknown value 'foo' for 'system/mpsSchemes.a.scheme'",
                                           "Valid values are: ( euler rk2 symplectic )", "system/mpsSchemes:3:5"}));
    EXPECT_EQ(a.getWordOf("good", {"euler", "rk2"}), "rk2");
    EXPECT_EQ(a.getWordOf("absent", {"euler", "rk2"}, "euler"), "euler");
    EXPECT_FOAM_ERROR(a.getWordOf("absent", {"euler", "rk2"}), "Keyword 'absent' is undefined");
    // The default does not hide a bad value.
    EXPECT_FOAM_ERROR(a.getWordOf("scheme", {"euler"}, "euler"), "Unknown value 'foo'");
}

TEST(DictionaryErrors, CheckedValuesSayWhatIsRequired)
{
    Dictionary d = parse("dt -1;\nok 2;\n", "system/controlDict");
    auto positive = [](const double& v) { return v > 0; };
    EXPECT_FOAM_ERROR(d.getChecked<double>("dt", positive, "deltaT must be > 0"),
                      "Invalid value '-1' for 'system/controlDict.dt': deltaT must be > 0", "system/controlDict:1:1");
    EXPECT_DOUBLE_EQ(d.getChecked<double>("ok", positive, "must be > 0"), 2.0);
    EXPECT_DOUBLE_EQ(d.getCheckedOrDefault<double>("absent", 3.0, positive, "must be > 0"), 3.0);
    EXPECT_FOAM_ERROR(d.getCheckedOrDefault<double>("dt", 3.0, positive, "must be > 0"), "Invalid value '-1'");
}
