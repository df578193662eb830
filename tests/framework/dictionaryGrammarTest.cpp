// The OpenFOAM dictionary grammar as read by mps::Dictionary.

#include "TestSupport.hpp"

#include "dictionary/Dictionary.hpp"

#include <cstdlib>

using namespace mps;
using mpsTest::TempDir;
using mpsTest::writeFile;

namespace {

Dictionary parse(const std::string& text, const std::string& name = "test")
{
    return Dictionary::readString(text, name);
}

} // namespace

// ---- header, entries, sub-dictionaries -------------------------------------

TEST(DictionaryGrammar, FoamFileHeader)
{
    Dictionary d = parse(R"(/*--------------------------------*- C++ -*----------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      transportProperties;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

transportModel  Newtonian;
)",
                         "constant/transportProperties");
    ASSERT_TRUE(d.isDict("FoamFile"));
    const Dictionary& h = d.subDict("FoamFile");
    EXPECT_DOUBLE_EQ(h.get<double>("version"), 2.0);
    EXPECT_EQ(h.get<std::string>("format"), "ascii");
    EXPECT_EQ(h.get<std::string>("class"), "dictionary");
    EXPECT_EQ(h.get<std::string>("location"), "constant");
    EXPECT_EQ(h.get<std::string>("object"), "transportProperties");
    EXPECT_EQ(h.name(), "constant/transportProperties.FoamFile");
    EXPECT_EQ(d.get<std::string>("transportModel"), "Newtonian");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "transportModel"}));
}

TEST(DictionaryGrammar, KeywordValueEntries)
{
    Dictionary d = parse("a 1;\nb   2.5 ;\nc word;\n  d \"two words\";\ne;\n");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_DOUBLE_EQ(d.get<double>("b"), 2.5);
    EXPECT_EQ(d.get<std::string>("c"), "word");
    EXPECT_EQ(d.get<std::string>("d"), "two words");
    ASSERT_TRUE(d.found("e"));
    EXPECT_TRUE(d.entry("e").tokens().empty());
    EXPECT_FALSE(d.found("f"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "d", "e"}));
    // Entry tokens keep their place in the source.
    EXPECT_EQ(d.entry("c").keywordToken().line, 3);
    EXPECT_EQ(d.entry("d").keywordToken().col, 3);
}

TEST(DictionaryGrammar, LaterEntryOverwritesEarlierAndDictionariesMerge)
{
    Dictionary d = parse("a 1; s { x 1; y 2; } a 2; s { y 3; z 4; }");
    EXPECT_EQ(d.get<int>("a"), 2);
    const Dictionary& s = d.subDict("s");
    EXPECT_EQ(s.get<int>("x"), 1);
    EXPECT_EQ(s.get<int>("y"), 3);
    EXPECT_EQ(s.get<int>("z"), 4);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "s"}));
}

TEST(DictionaryGrammar, NestedDictionaries)
{
    Dictionary d = parse("solvers\n{\n    p\n    {\n        solver PCG;\n        tolerance 1e-6;\n    }\n}\n",
                         "system/mpsSolution");
    const Dictionary& p = d.subDict("solvers").subDict("p");
    EXPECT_EQ(p.get<std::string>("solver"), "PCG");
    EXPECT_DOUBLE_EQ(p.get<double>("tolerance"), 1e-6);
    EXPECT_EQ(p.name(), "system/mpsSolution.solvers.p");
    EXPECT_EQ(p.entry("solver").path(), "system/mpsSolution.solvers.p.solver");
    EXPECT_EQ(p.parent(), &d.subDict("solvers"));
    EXPECT_EQ(&p.topDict(), &d);
    EXPECT_TRUE(d.isDict("solvers"));
    EXPECT_FALSE(p.isDict("solver"));
    // Empty dictionary.
    Dictionary e = parse("empty {}");
    EXPECT_TRUE(e.subDict("empty").empty());
}

// ---- numbers, words, strings, switches -------------------------------------

TEST(DictionaryGrammar, IntegersAndFloatsAreDistinguished)
{
    Dictionary d = parse("i 3; f 3.0; e 1e3; n -2; p +4; h .5; m -.25; big 1.5E+10;");
    EXPECT_TRUE(d.entry("i").tokens()[0].integer);
    EXPECT_FALSE(d.entry("f").tokens()[0].integer);
    EXPECT_FALSE(d.entry("e").tokens()[0].integer);
    EXPECT_EQ(d.get<int>("i"), 3);
    EXPECT_EQ(d.get<long>("n"), -2);
    EXPECT_EQ(d.get<int>("p"), 4);
    EXPECT_DOUBLE_EQ(d.get<double>("i"), 3.0);  // an integer is a valid double
    EXPECT_DOUBLE_EQ(d.get<double>("e"), 1000.0);
    EXPECT_DOUBLE_EQ(d.get<double>("h"), 0.5);
    EXPECT_DOUBLE_EQ(d.get<double>("m"), -0.25);
    EXPECT_DOUBLE_EQ(d.get<double>("big"), 1.5e10);
    EXPECT_FOAM_ERROR(d.get<int>("f"), "expected an integer, found number 3.0", "test.f");
    EXPECT_FOAM_ERROR(d.get<long>("e"), "expected an integer, found number 1e3");
}

TEST(DictionaryGrammar, WordsThatLookLikeNumbers)
{
    Dictionary d = parse("a 10mm; b -x; c 1.2.3; d e5; f 2a;");
    for (const char* k : {"a", "b", "c", "d", "f"}) {
        ASSERT_EQ(d.entry(k).tokens().size(), 1u) << k;
        EXPECT_EQ(d.entry(k).tokens()[0].kind, Token::Kind::Word) << k;
    }
    EXPECT_EQ(d.get<std::string>("a"), "10mm");
    EXPECT_EQ(d.get<std::string>("c"), "1.2.3");
    EXPECT_FOAM_ERROR(d.get<double>("a"), "expected a number, found word '10mm'");
}

TEST(DictionaryGrammar, QuotedStringsWithEscapes)
{
    Dictionary d = parse(R"(s "say \"hi\" and back\\slash";
t "a;b{c}(d)[e] // not a comment /* nor this */ $notAVariable #notADirective";
u "";
v "line one \
continued";
)");
    EXPECT_EQ(d.get<std::string>("s"), "say \"hi\" and back\\slash");
    EXPECT_EQ(d.get<std::string>("t"), "a;b{c}(d)[e] // not a comment /* nor this */ $notAVariable #notADirective");
    EXPECT_EQ(d.get<std::string>("u"), "");
    EXPECT_EQ(d.get<std::string>("v"), "line one continued");
    EXPECT_EQ(d.entry("s").tokens()[0].kind, Token::Kind::String);
    // Written back, the escapes are restored.
    EXPECT_EQ(d.entry("s").tokens()[0].str(), R"("say \"hi\" and back\\slash")");
    Dictionary again = parse(d.str());
    EXPECT_EQ(again.get<std::string>("s"), d.get<std::string>("s"));
    EXPECT_EQ(again.get<std::string>("t"), d.get<std::string>("t"));
}

TEST(DictionaryGrammar, Switches)
{
    Dictionary d = parse("a on; b off; c yes; d no; e true; f false; g maybe; h 1; i 0;");
    EXPECT_TRUE(d.get<bool>("a"));
    EXPECT_FALSE(d.get<bool>("b"));
    EXPECT_TRUE(d.get<bool>("c"));
    EXPECT_FALSE(d.get<bool>("d"));
    EXPECT_TRUE(d.get<bool>("e"));
    EXPECT_FALSE(d.get<bool>("f"));
    EXPECT_TRUE(d.get<bool>("h"));
    EXPECT_FALSE(d.get<bool>("i"));
    EXPECT_FOAM_ERROR(d.get<bool>("g"), "expected a switch", "found word 'maybe'", "test.g");
    EXPECT_TRUE(d.getOrDefault<bool>("missing", true));
}

TEST(DictionaryGrammar, WordsWithParentheses)
{
    Dictionary d = parse(R"(divSchemes
{
    default         none;
    div(phi,U)      Gauss linearUpwind grad(U);
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
    div(phi,k)	Gauss upwind;
    div(phi,R)Gauss upwind;
}
laplacianSchemes { laplacian(nuEff,U) Gauss linear corrected; }
fields (p U);
)");
    const Dictionary& div = d.subDict("divSchemes");
    EXPECT_EQ(div.keys(), (std::vector<std::string>{"default", "div(phi,U)", "div((nuEff*dev2(T(grad(U)))))",
                                                    "div(phi,k)",
                                                    "div(phi,R)Gauss"}));
    const TokenList& t = div.entry("div(phi,U)").tokens();
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].text, "Gauss");
    EXPECT_EQ(t[2].text, "grad(U)");
    EXPECT_EQ(t[2].kind, Token::Kind::Word);
    EXPECT_EQ(joinTokens(div.entry("div(phi,k)").tokens()), "Gauss upwind");
    // As in OpenFOAM, a word does not end where its parentheses close.
    EXPECT_EQ(joinTokens(div.entry("div(phi,R)Gauss").tokens()), "upwind");
    EXPECT_EQ(joinTokens(d.subDict("laplacianSchemes").entry("laplacian(nuEff,U)").tokens()),
              "Gauss linear corrected");
    // A list starting with '(' is not a word.
    EXPECT_EQ(d.get<std::vector<std::string>>("fields"), (std::vector<std::string>{"p", "U"}));
}

// ---- lists and vectors -----------------------------------------------------

TEST(DictionaryGrammar, Lists)
{
    Dictionary d = parse(R"(
plain   (1 2 3);
counted 3(4 5 6);
spaced  3 ( 7 8 9 );
uniform 4{2.5};
empty   ();
zero    0();
words   (a "b c" d(e));
nested  ((1 2) (3 4 5) ());
countedNested 2(2(1 2) 1(3));
multiLine
(
    10   // ten
    20   /* twenty */
);
)");
    EXPECT_EQ(d.get<std::vector<double>>("plain"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<int>>("counted"), (std::vector<int>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<int>>("spaced"), (std::vector<int>{7, 8, 9}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
    EXPECT_TRUE(d.get<std::vector<double>>("empty").empty());
    EXPECT_TRUE(d.get<std::vector<int>>("zero").empty());
    EXPECT_EQ(d.get<std::vector<std::string>>("words"), (std::vector<std::string>{"a", "b c", "d(e)"}));
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("nested"),
              (std::vector<std::vector<int>>{{1, 2}, {3, 4, 5}, {}}));
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("countedNested"), (std::vector<std::vector<int>>{{1, 2}, {3}}));
    EXPECT_EQ(d.get<std::vector<int>>("multiLine"), (std::vector<int>{10, 20}));
    EXPECT_EQ(joinTokens(d.entry("nested").tokens()), "((1 2) (3 4 5) ())");
}

TEST(DictionaryGrammar, ListErrors)
{
    Dictionary d = parse("wrongCount 2(1 2 3); notList 5; mixed (1 two 3); ints (1 2.5);");
    EXPECT_FOAM_ERROR(d.get<std::vector<int>>("wrongCount"), "a list of 2 items (found 3)", "test.wrongCount");
    EXPECT_FOAM_ERROR(d.get<std::vector<int>>("notList"), "expected '('", "end of entry");
    EXPECT_FOAM_ERROR(d.get<std::vector<double>>("mixed"), "expected a number, found word 'two'", "test:1:");
    EXPECT_FOAM_ERROR(d.get<std::vector<int>>("ints"), "expected an integer, found number 2.5");
}

TEST(DictionaryGrammar, Vectors)
{
    Dictionary d = parse("g (0 -9.81 0);\npoints 3((0 0 0) (1 0 0) (0.5 1 -1e-3));\nshort (1 2);\nlong (1 2 3 4);");
    Vector g = d.get<Vector>("g");
    EXPECT_EQ(g.x, 0);
    EXPECT_DOUBLE_EQ(g.y, -9.81);
    EXPECT_EQ(g.z, 0);
    auto pts = d.get<std::vector<Vector>>("points");
    ASSERT_EQ(pts.size(), 3u);
    EXPECT_EQ(pts[1], (Vector{1, 0, 0}));
    EXPECT_DOUBLE_EQ(pts[2].z, -1e-3);
    EXPECT_FOAM_ERROR(d.get<Vector>("short"), "expected a number, found ')'", "test.short", "test:3:");
    EXPECT_FOAM_ERROR(d.get<Vector>("long"), "expected ')', found number 4");
}

TEST(DictionaryGrammar, DimensionedEntries)
{
    Dictionary d = parse(R"(
nu      [0 2 -1 0 0 0 0] 1e-06;
nu2     nu [0 2 -1 0 0 0 0] 1e-06;
rho     rho [ 1 -3  0 0 0 0 0 ] 1000;
g       [0 1 -2 0 0 0 0] (0 -9.81 0);
units   [m^2/s] 1.5;
)");
    EXPECT_DOUBLE_EQ(d.get<double>("nu"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("nu2"), 1e-6);
    EXPECT_EQ(d.get<int>("rho"), 1000);
    EXPECT_DOUBLE_EQ(d.get<Vector>("g").y, -9.81);
    EXPECT_DOUBLE_EQ(d.get<double>("units"), 1.5);
    const TokenList& t = d.entry("rho").tokens();
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[1].kind, Token::Kind::Dimensions);
    EXPECT_EQ(t[1].text, "1 -3 0 0 0 0 0");  // spacing normalised
    EXPECT_EQ(joinTokens(d.entry("nu2").tokens()), "nu [0 2 -1 0 0 0 0] 1e-06");
}

// ---- regular-expression keywords -------------------------------------------

TEST(DictionaryGrammar, RegexKeywordsFollowOpenFOAMMatchOrder)
{
    Dictionary d = parse(R"(
solvers
{
    "(U|k).*"   { solver smoothSolver; }
    p           { solver GAMG; }
    "U.*"       { solver PBiCG; }
    UFinal      { solver exact; }
    "p.*"       { solver PCG; }
}
)");
    const Dictionary& s = d.subDict("solvers");
    auto solverOf = [&](const std::string& k) { return s.subDict(k).get<std::string>("solver"); };
    EXPECT_EQ(solverOf("UFinal"), "exact");        // exact match beats any pattern
    EXPECT_EQ(solverOf("p"), "GAMG");              // exact, although "p.*" (later) also matches
    EXPECT_EQ(solverOf("Ux"), "PBiCG");            // both patterns match: the last one wins
    EXPECT_EQ(solverOf("U"), "PBiCG");
    EXPECT_EQ(solverOf("kFinal"), "smoothSolver"); // only the first pattern matches
    EXPECT_EQ(solverOf("pFinal"), "PCG");
    EXPECT_FALSE(s.found("xU"));                   // whole-string match, not search
    EXPECT_FALSE(s.found("epsilon"));
    EXPECT_TRUE(s.entry("Uy").isPattern());
    EXPECT_FALSE(s.entry("p").isPattern());
}

TEST(DictionaryGrammar, CaseInsensitivePatterns)
{
    // OpenFOAM's "(?i)" prefix, used by snappyHexMesh and boundary tutorials.
    Dictionary d = parse("patches { \"(?i).*walls\" { type wall; } \"inlet.*\" { type patch; } }");
    const Dictionary& p = d.subDict("patches");
    EXPECT_TRUE(p.found("sideWalls"));
    EXPECT_TRUE(p.found("SIDEWALLS"));
    EXPECT_TRUE(p.found("inletA"));
    EXPECT_FALSE(p.found("InletA"));  // case-sensitive without the prefix
    EXPECT_FALSE(p.found("wallsX"));
}

TEST(DictionaryGrammar, QuotedKeywordAlsoMatchesItsOwnText)
{
    // OpenFOAM looks a keyword up literally first, so a quoted keyword that is
    // not a valid pattern for its own text is still found by that text.
    Dictionary d = parse("divSchemes { \"div(phi,U)\" Gauss linear; \"(U|k).*\" one; }");
    const Dictionary& s = d.subDict("divSchemes");
    ASSERT_TRUE(s.found("div(phi,U)"));
    EXPECT_EQ(joinTokens(s.entry("div(phi,U)").tokens()), "Gauss linear");
    EXPECT_EQ(s.get<std::string>("(U|k).*"), "one");
    EXPECT_EQ(s.get<std::string>("kEpsilon"), "one");
}

// ---- comments --------------------------------------------------------------

TEST(DictionaryGrammar, Comments)
{
    Dictionary d = parse(R"(// leading line comment
/* block
   comment a 99; */
a 1; // trailing
b /* between */ 2;
c word// right after a word
;
/* d 4; */ e (1 /* inside a list */ 2);
f 3;/**/
g "x" ; // "quoted in comment
)");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "e", "f", "g"}));
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    EXPECT_EQ(d.get<std::string>("c"), "word");
    EXPECT_EQ(d.get<std::vector<int>>("e"), (std::vector<int>{1, 2}));
    EXPECT_EQ(d.get<int>("f"), 3);
    EXPECT_EQ(d.entry("b").keywordToken().line, 5);
}

// ---- #include and friends --------------------------------------------------

TEST(DictionaryGrammar, IncludeIsRelativeToTheIncludingFile)
{
    TempDir dir;
    writeFile(dir / "case/system/main", "a 1;\n#include \"sub/inc\"\nd $b;\nsd { #include \"sub/dictBody\" }\n");
    writeFile(dir / "case/system/sub/inc", "b 2;\n#include \"inc2\"\n");   // inc2 is next to inc, in sub/
    writeFile(dir / "case/system/sub/inc2", "c 3;\n");
    writeFile(dir / "case/system/inc2", "c 999;\n");                       // must not be picked up
    writeFile(dir / "case/system/sub/dictBody", "x 10;\ny $a;\n");
    Dictionary d = Dictionary::readFile(dir / "case/system/main", "system/main");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    EXPECT_EQ(d.get<int>("c"), 3);
    EXPECT_EQ(d.get<int>("d"), 2);
    EXPECT_EQ(d.subDict("sd").get<int>("x"), 10);
    EXPECT_EQ(d.subDict("sd").get<int>("y"), 1);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "d", "sd"}));
    // Errors in included values point into the included file.
    EXPECT_NE(d.entry("c").where().find("sub/inc2:1:1"), std::string::npos) << d.entry("c").where();
}

TEST(DictionaryGrammar, IncludeWithFoamCase)
{
    TempDir dir;
    ::unsetenv("FOAM_CASE");
    writeFile(dir / "myCase/system/controlDict", "#include \"$FOAM_CASE/constant/extra\"\n"
                                                 "#include \"${FOAM_CASE}/constant/extra2\"\n");
    writeFile(dir / "myCase/constant/extra", "fromExtra 5;\n");
    writeFile(dir / "myCase/constant/extra2", "fromExtra2 6;\n");
    Dictionary d = Dictionary::readFile(dir / "myCase/system/controlDict");
    EXPECT_EQ(d.get<int>("fromExtra"), 5);
    EXPECT_EQ(d.get<int>("fromExtra2"), 6);
}

TEST(DictionaryGrammar, IncludePathTagsAndVariables)
{
    TempDir dir;
    ::unsetenv("FOAM_CASE");
    writeFile(dir / "c/constant/fromConstant", "k 1;\n");
    writeFile(dir / "c/system/fromSystem", "l 2;\n");
    writeFile(dir / "c/top", "m 3;\n");
    writeFile(dir / "c/system/name5", "n 5;\n");
    writeFile(dir / "c/constant/polyMesh/blockMeshDict",
              "#include \"<constant>/fromConstant\"\n#include \"<system>/fromSystem\"\n"
              "#include \"<case>/top\"\nfile name5;\n#include \"$FOAM_CASE/system/$file\"\n");
    // The case is found from a file deeper than <case>/system.
    Dictionary d = Dictionary::readFile(dir / "c/constant/polyMesh/blockMeshDict");
    EXPECT_EQ(d.get<int>("k"), 1);
    EXPECT_EQ(d.get<int>("l"), 2);
    EXPECT_EQ(d.get<int>("m"), 3);
    EXPECT_EQ(d.get<int>("n"), 5);
    writeFile(dir / "c/system/etc", "#include \"<etc>/caseDicts/x\"\n");
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir / "c/system/etc"), "<etc>");
    writeFile(dir / "c/system/unset", "#include \"$MPS_NOT_SET_ANYWHERE/x\"\n");
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir / "c/system/unset"), "$MPS_NOT_SET_ANYWHERE",
                      "neither an entry nor a set environment variable");
}

TEST(DictionaryGrammar, IncludeInsideAValue)
{
    TempDir dir;
    writeFile(dir / "labels", "// face labels\n3(1 2 $n)\n");
    writeFile(dir / "main", "n 7;\nsrc { value #include \"labels\"; }\nopt #sinclude \"absent\";\n");
    Dictionary d = Dictionary::readFile(dir / "main");
    EXPECT_EQ(d.subDict("src").get<std::vector<int>>("value"), (std::vector<int>{1, 2, 7}));
    EXPECT_TRUE(d.entry("opt").tokens().empty());
}

TEST(DictionaryGrammar, IncludeOfMissingFileIsAnErrorButSincludeIsNot)
{
    TempDir dir;
    writeFile(dir / "present", "p 1;\n");
    writeFile(dir / "main", "#sinclude \"absent\"\n#sinclude \"present\"\n#includeIfPresent \"absent2\"\nq 2;\n");
    Dictionary d = Dictionary::readFile(dir / "main", "main");
    EXPECT_EQ(d.get<int>("p"), 1);
    EXPECT_EQ(d.get<int>("q"), 2);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"p", "q"}));

    writeFile(dir / "bad", "x 1;\n#include \"absent\"\n");
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir / "bad", "bad"), "Cannot open included file", "absent", "bad:2:",
                      "#sinclude");
}

TEST(DictionaryGrammar, RecursiveIncludeIsCaught)
{
    TempDir dir;
    writeFile(dir / "self", "a 1;\n#include \"self\"\n");
    EXPECT_FOAM_ERROR(Dictionary::readFile(dir / "self"), "nested more than");
}

TEST(DictionaryGrammar, RemoveDirective)
{
    Dictionary d = parse("a 1; b 2; c 3; d 4; xa 5; xb 6; keep 7;\n#remove b\n#remove (a d)\n#remove \"x.*\"\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"c", "keep"}));
    Dictionary s = parse("sub { a 1; b 2; #remove a }");
    EXPECT_EQ(s.subDict("sub").keys(), (std::vector<std::string>{"b"}));
}

TEST(DictionaryGrammar, RefusedDirectivesNameTheDirectiveAndPlace)
{
    struct Case {
        std::string text, directive, where;
    };
    std::vector<Case> cases = {
        {"a 1;\n#includeEtc \"caseDicts/setConstraintTypes\"\n", "#includeEtc", "refused:2:1"},
        {"functions\n{\n    #includeFunc streamlines\n}\n", "#includeFunc", "refused:3:5"},
        {"a 1;\nb #calc \"$a*2\";\n", "#calc", "refused:2:3"},
        {"a\n{\n  #codeStream { code #{ os << 1; #}; }\n}\n", "#codeStream", "refused:3:3"},
        {"a 1;\n  b #eval{ 2*$a };\n", "#eval", "refused:2:5"},
        {"#if ${FOAM_API}\nx 1;\n#endif\n", "#if", "refused:1:1"},
        {"c #neg $a;\n", "#neg", "refused:1:3"},
        {"code\n    #{\n        x = 1;\n    #};\n", "#{", "refused:2:5"},
    };
    for (const auto& c : cases) {
        std::string msg = mpsTest::errorOf([&] { parse(c.text, "refused"); });
        EXPECT_TRUE(mpsTest::containsAll(msg, {"Unsupported", c.directive, c.where})) << c.text;
    }
    EXPECT_FOAM_ERROR(parse("code #{ x = 1; #};\n", "v"), "Unsupported #{ ... #} code block", "v:1:6");
    // The message shows the line it was found on.
    EXPECT_FOAM_ERROR(parse("a 1;\n#includeEtc \"caseDicts/setConstraintTypes\"\n", "f"),
                      "#includeEtc \"caseDicts/setConstraintTypes\"");
}

// ---- $variables ------------------------------------------------------------

TEST(DictionaryGrammar, MacroSubstitution)
{
    Dictionary d = parse(R"(
a       1;
vec     (0 0 1);
top     7;
dict    { sub { v 5; w (1 2); } name inner; }
b       $a;
list    ($a 2 $a);
v1      $dict.sub.v;
v2      ${dict.sub.v};
v3      $dict/sub/v;
v4      $vec;
outer
{
    top     8;
    inner
    {
        fromTop     $:dict.sub.v;
        fromTop2    $:top;
        parent      $..top;
        grandParent $...top;
        recursive   $a;
        nearest     $top;
        slashTop    $/dict/sub/w;
    }
}
)");
    EXPECT_EQ(d.get<int>("b"), 1);
    EXPECT_EQ(d.get<std::vector<int>>("list"), (std::vector<int>{1, 2, 1}));
    EXPECT_EQ(d.get<int>("v1"), 5);
    EXPECT_EQ(d.get<int>("v2"), 5);
    EXPECT_EQ(d.get<int>("v3"), 5);
    EXPECT_EQ(d.get<Vector>("v4"), (Vector{0, 0, 1}));
    const Dictionary& in = d.subDict("outer").subDict("inner");
    EXPECT_EQ(in.get<int>("fromTop"), 5);
    EXPECT_EQ(in.get<int>("fromTop2"), 7);
    EXPECT_EQ(in.get<int>("parent"), 8);
    EXPECT_EQ(in.get<int>("grandParent"), 7);
    EXPECT_EQ(in.get<int>("recursive"), 1);
    EXPECT_EQ(in.get<int>("nearest"), 8);
    EXPECT_EQ(in.get<std::vector<int>>("slashTop"), (std::vector<int>{1, 2}));
}

TEST(DictionaryGrammar, DictionaryMergeAndCopy)
{
    Dictionary d = parse(R"(
base    { a 1; b 2; sub { x 1; } }
derived { $base; b 3; sub { y 2; } }
copy    $base;
base    { a 10; }
)");
    const Dictionary& der = d.subDict("derived");
    EXPECT_EQ(der.get<int>("a"), 1);
    EXPECT_EQ(der.get<int>("b"), 3);
    EXPECT_EQ(der.subDict("sub").get<int>("x"), 1);
    EXPECT_EQ(der.subDict("sub").get<int>("y"), 2);
    EXPECT_EQ(der.keys(), (std::vector<std::string>{"a", "b", "sub"}));
    ASSERT_TRUE(d.isDict("copy"));
    const Dictionary& cp = d.subDict("copy");
    EXPECT_EQ(cp.get<int>("a"), 1);  // a copy, not a reference: the later change of base does not reach it
    EXPECT_EQ(cp.get<int>("b"), 2);
    EXPECT_EQ(cp.name(), "test.copy");
    EXPECT_EQ(d.subDict("base").get<int>("a"), 10);
    EXPECT_FALSE(d.subDict("base").subDict("sub").found("y"));
}

TEST(DictionaryGrammar, VariableMustBeDefinedBeforeUse)
{
    EXPECT_FOAM_ERROR(parse("b $a;\na 1;\n", "early"), "Undefined variable $a", "define it before it is used",
                      "early:1:3");
    EXPECT_FOAM_ERROR(parse("x { y $nope; }", "undef"), "Undefined variable $nope", "'undef.x'", "undef:1:7");
    EXPECT_FOAM_ERROR(parse("d { v 1; }\nw $d.missing;\n", "m"), "Undefined variable $d.missing", "m:2:3");
    // Standing alone, a variable must name a dictionary.
    EXPECT_FOAM_ERROR(parse("a 1;\ns { $a; }\n", "s"), "must name a dictionary", "s:2:5");
    // Nested names resolve the inner variable first; an undefined inner one is named.
    EXPECT_FOAM_ERROR(parse("${_${noSuchVariable}};\n", "n"), "Undefined variable $noSuchVariable", "n:1:1");
}

TEST(DictionaryGrammar, DictionaryVariableInsideAValueExpandsToItsEntries)
{
    // OpenFOAM splices the entries of a dictionary used inside a value, e.g.
    // obstacle lists of PDRFoam: ( cyl { point (..); $zpipe; } ).
    Dictionary d = parse(R"(
zpipe   { direction z; length 2.5; sub { a 1; } }
obstacles
(
    cyl { point (1 0 0); $zpipe; }
    cyl { point (2 0 0); $zpipe; }
);
)");
    EXPECT_EQ(joinTokens(d.entry("obstacles").tokens()),
              "(cyl { point (1 0 0); direction z; length 2.5; sub { a 1; }; } "
              "cyl { point (2 0 0); direction z; length 2.5; sub { a 1; }; })");  // the ";" after $zpipe stays
    // The written form reads back as the same value.
    Dictionary again = parse(d.str());
    EXPECT_EQ(joinTokens(again.entry("obstacles").tokens()), joinTokens(d.entry("obstacles").tokens()));
}

TEST(DictionaryGrammar, NestedVariableNames)
{
    Dictionary d = parse(R"(
solver  simple;
_simple { endTime 500; }
_pimple { endTime 1; }
${_${solver}};
which   ${_${solver}.endTime};
kEqn    { delta cubeRootVol; }
LES
{
    LESModel kEqn;
    ${:$LESModel}
}
)");
    EXPECT_EQ(d.get<int>("endTime"), 500);
    EXPECT_EQ(d.get<int>("which"), 500);
    EXPECT_EQ(d.subDict("LES").get<std::string>("delta"), "cubeRootVol");
}

TEST(DictionaryGrammar, EnvironmentVariablesAreTheFallback)
{
    ::setenv("MPS_TEST_ENV_VALUE", "(1 2 3)", 1);
    Dictionary d = parse("a $MPS_TEST_ENV_VALUE;\nMPS_TEST_ENV_VALUE 7;\nb $MPS_TEST_ENV_VALUE;\n");
    EXPECT_EQ(d.get<std::vector<int>>("a"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<int>("b"), 7);  // an entry of that name wins
    ::unsetenv("MPS_TEST_ENV_VALUE");
    EXPECT_FOAM_ERROR(parse("a $MPS_TEST_ENV_VALUE;\n", "e"), "Undefined variable $MPS_TEST_ENV_VALUE");
}

// ---- programmatic edits and writing ----------------------------------------

TEST(DictionaryGrammar, SetRemoveAndWriteRoundTrip)
{
    Dictionary d = parse("a 1; s { b 2; }");
    d.set("a", "(1 2 3)");
    d.set("s.c", "word");
    d.set("n.m.k", "4");
    EXPECT_EQ(d.get<std::vector<int>>("a"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.subDict("s").get<std::string>("c"), "word");
    EXPECT_EQ(d.subDict("n").subDict("m").get<int>("k"), 4);
    EXPECT_TRUE(d.remove("a"));
    EXPECT_FALSE(d.remove("a"));
    Dictionary again = parse(d.str());
    EXPECT_EQ(again.keys(), (std::vector<std::string>{"s", "n"}));
    EXPECT_EQ(again.subDict("s").get<int>("b"), 2);
    EXPECT_EQ(again.subDict("n").subDict("m").get<int>("k"), 4);
}
