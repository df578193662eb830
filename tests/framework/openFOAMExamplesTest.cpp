// Parses OpenFOAM's own tutorial dictionaries (Debian's openfoam-examples
// package, OpenFOAM v1912): every file that begins with a FoamFile header must
// read with Dictionary::readFile, except
//   - files using directives mpsFoam refuses on purpose (#includeEtc, #calc,
//     #codeStream, #{ #}, #eval, #if, ...), directly or through an #include;
//   - bare lists after the header (mesh and field data: points, faces, ...);
//   - m4 sources (blockMeshDict.m4 is input to m4, not a dictionary);
//   - include fragments that use variables of the file including them;
//   - files needing $FOAM_* variables that only a running OpenFOAM sets;
//   - a short list of tutorial files that are incomplete by themselves (they
//     include files their Allrun creates) or have a defect OpenFOAM tolerates.
// OpenFOAM's deliberately malformed IO/dictionary/fatal-*.dict must fail.
//
// Debian compresses large documentation files, so the tree is mirrored into a
// scratch folder (hard links) with the .gz dictionaries decompressed, which
// restores the tutorials as OpenFOAM ships them (#include "sampling" finds
// sampling, not sampling.gz).
//
// The package is unpacked by tests/getOpenFOAMExamples DIR; the test looks in
// $MPS_OPENFOAM_EXAMPLES, else in the build tree's openfoam-examples/.

#include "TestSupport.hpp"

#include "dictionary/Dictionary.hpp"
#include "dictionary/Lexer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <regex>
#include <set>

#ifdef MPS_HAVE_ZLIB
#include <zlib.h>
#endif

#ifndef MPS_OPENFOAM_EXAMPLES_DIR
#define MPS_OPENFOAM_EXAMPLES_DIR "openfoam-examples"
#endif

using namespace mps;
namespace fs = std::filesystem;

namespace {

std::string examplesBase()
{
    const char* env = std::getenv("MPS_OPENFOAM_EXAMPLES");
    return env && *env ? env : MPS_OPENFOAM_EXAMPLES_DIR;
}

// Where the tutorials are inside the unpacked package (or the folder itself).
fs::path tutorialsIn(const fs::path& base)
{
    for (const char* sub : {"usr/share/doc/openfoam-examples/examples", "usr/share/openfoam/tutorials",
                            "usr/lib/openfoam/openfoam/tutorials", "tutorials", ""}) {
        fs::path p = base / sub;
        std::error_code ec;
        if (fs::is_directory(p, ec) && fs::is_directory(p / "incompressible", ec)) return p;
    }
    return {};
}

bool endsWith(const std::string& s, const std::string& tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool readAll(const fs::path& p, std::string& out, std::size_t limit = std::string::npos)
{
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    if (limit == std::string::npos) {
        std::ostringstream ss;
        ss << in.rdbuf();
        out = ss.str();
    } else {
        out.resize(limit);
        in.read(out.data(), static_cast<std::streamsize>(limit));
        out.resize(static_cast<std::size_t>(in.gcount()));
    }
    return true;
}

#ifdef MPS_HAVE_ZLIB
// The uncompressed size gzip records at the end of the file (modulo 4 GiB).
std::uintmax_t gzipSize(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() < 4) return 0;
    in.seekg(-4, std::ios::end);
    unsigned char b[4] = {0, 0, 0, 0};
    in.read(reinterpret_cast<char*>(b), 4);
    return std::uintmax_t(b[0]) | std::uintmax_t(b[1]) << 8 | std::uintmax_t(b[2]) << 16 | std::uintmax_t(b[3]) << 24;
}

// Decompresses a .gz file, or only its first `limit` bytes.
bool gunzip(const fs::path& p, std::string& out, std::size_t limit = std::string::npos)
{
    gzFile f = gzopen(p.string().c_str(), "rb");
    if (!f) return false;
    out.clear();
    std::vector<char> buf(1 << 16);
    int n = 0;
    while (out.size() < limit && (n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()))) > 0)
        out.append(buf.data(), static_cast<std::size_t>(n));
    bool ok = n >= 0;
    gzclose(f);
    if (out.size() > limit) out.resize(limit);
    return ok;
}
#endif

// True when the text, after leading white space and comments, starts with a
// FoamFile header.
bool beginsWithFoamFile(const std::string& s)
{
    std::size_t i = 0;
    while (i < s.size()) {
        if (std::isspace(static_cast<unsigned char>(s[i]))) {
            ++i;
        } else if (s.compare(i, 2, "//") == 0) {
            i = s.find('\n', i);
            if (i == std::string::npos) return false;
        } else if (s.compare(i, 2, "/*") == 0) {
            i = s.find("*/", i + 2);
            if (i == std::string::npos) return false;
            i += 2;
        } else {
            break;
        }
    }
    if (s.compare(i, 8, "FoamFile") != 0) return false;
    char next = i + 8 < s.size() ? s[i + 8] : '\0';
    return std::isspace(static_cast<unsigned char>(next)) || next == '{' || next == '/';
}

// Directives mpsFoam implements; every other one is refused on purpose.
const std::set<std::string> supportedDirectives = {"include", "sinclude", "includeIfPresent", "remove",
                                                   "inputMode"};

const std::string listReason = "top-level list after the header (mesh or field data, not a dictionary)";

// True when the first token after the FoamFile header starts a list. Only
// the beginning of the text is needed.
bool isTopLevelList(const std::string& text)
{
    auto src = std::make_shared<SourceFile>();
    src->name = "prefix";
    src->text = text;
    try {
        Lexer lex(src);
        Token t = lex.next();
        if (!(t.isWord() && t.text == "FoamFile") || !lex.next().isPunct('{')) return false;
        for (int depth = 1; depth > 0;) {
            Token h = lex.next();
            if (h.kind == Token::Kind::End) return false;
            if (h.isPunct('{')) ++depth;
            if (h.isPunct('}')) --depth;
        }
        const Token& first = lex.peek();
        return first.kind == Token::Kind::Number || first.isPunct('(');
    } catch (const FoamError&) {
        return false;  // a lexical error in the prefix: let the parser report it
    }
}

// A refused directive used in the file itself, or "".
std::string refusedDirective(const std::shared_ptr<SourceFile>& src)
{
    Lexer lex(src);
    for (Token k = lex.next(); k.kind != Token::Kind::End; k = lex.next()) {
        if (k.kind == Token::Kind::Verbatim) return "#{ ... #} code block";
        if (k.kind == Token::Kind::Directive && !supportedDirectives.count(k.text)) return "#" + k.text;
    }
    return "";
}

// Tutorial files that cannot be read on their own, with the message they must
// fail with (so a parser change that alters why they fail is noticed).
struct KnownDefect {
    const char* file;
    const char* message;
    const char* reason;
};
const std::vector<KnownDefect> knownDefects = {
    {"multiphase/overInterDyMFoam/twoSimpleRotors/system/fvSolution", "Undefined variable $p ",
     "merges $p, which is defined nowhere (OpenFOAM silently ignores an undefined $var; merge)"},
    {"lagrangian/reactingParcelFoam/verticalChannelLTS/system/fvSolution", "Undefined variable $p ",
     "merges $p, which is defined nowhere (OpenFOAM silently ignores an undefined $var; merge)"},
    {"heatTransfer/buoyantSimpleFoam/circuitBoardCooling/system/createBafflesDict", "Cannot open included file",
     "includes ./0/include/..., which exists only once Allrun has copied 0.orig to 0"},
    {"verificationAndValidation/turbulentInflow/0.orig/U", "Cannot open included file",
     "includes inlet/U, which Allrun creates"},
    {"mesh/foamyHexMesh/flange/system/faceSetDict", "Cannot open included file",
     "includes ../facesToBeRemoved, which Allrun creates"},
    {"incompressible/pisoFoam/LES/motorBike/lesFiles/controlDict", "Cannot open included file",
     "a template Allrun copies into the motorBike case, where its #include files are"},
    {"compressible/rhoPimpleFoam/laminar/helmholtzResonance/system/blockMeshDict", "Cannot open included file",
     "includes blockMeshDict.caseBlocks, a link Allrun makes"},
    {"combustion/PDRFoam/pipeLattice/system/topoSetDict", "Cannot open included file",
     "includes <constant>/ignitionPoint, a file generated while the case is set up"},
};

// Bigger files are mesh or field values (e.g. 60 MB of adjoint pointTensorFields):
// they add nothing to the grammar covered and would dominate the run time.
constexpr std::uintmax_t largeFile = 256u << 10;
const std::string largeReason = "larger than 256 KiB (mesh/field values), skipped for time";

struct Tally {
    long candidates = 0, parsed = 0, expectedFailures = 0;
    std::map<std::string, long> skipped;
    std::map<std::string, std::vector<std::string>> examples;  // a few files per reason
    std::vector<std::string> failures;
    void skip(const std::string& why, const std::string& file = "")
    {
        ++skipped[why];
        if (!file.empty() && examples[why].size() < 4) examples[why].push_back(file);
    }
};

// The tutorials with decompressed .gz dictionaries, as hard links (or copies).
void mirror(const fs::path& root, const fs::path& out, Tally& tally)
{
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const fs::path rel = it->path().lexically_relative(root);
        if (it->is_directory(ec)) {
            fs::create_directories(out / rel, ec);
            continue;
        }
        if (!it->is_regular_file(ec)) continue;
        std::string name = rel.string();
        if (!endsWith(name, ".gz")) {
            fs::create_hard_link(it->path(), out / rel, ec);
            if (ec) fs::copy_file(it->path(), out / rel, ec);
            continue;
        }
#ifdef MPS_HAVE_ZLIB
        // Dictionaries and files that may be #include'd start with a comment
        // or the header; surfaces (.obj, .stl) and tables do not.
        std::string head;
        if (!gunzip(it->path(), head, 1 << 14)) continue;
        std::size_t first = head.find_first_not_of(" \t\r\n");
        if (first == std::string::npos || (head.compare(first, 2, "/*") != 0 && head.compare(first, 2, "//") != 0 &&
                                           head.compare(first, 8, "FoamFile") != 0))
            continue;
        if (beginsWithFoamFile(head) && isTopLevelList(head)) {
            ++tally.candidates;
            tally.skip(listReason);
            continue;
        }
        if (beginsWithFoamFile(head) && gzipSize(it->path()) > largeFile) {
            ++tally.candidates;
            tally.skip(largeReason);
            continue;
        }
        std::string text;
        if (!gunzip(it->path(), text)) continue;
        std::ofstream os(out / name.substr(0, name.size() - 3), std::ios::binary);
        os << text;
#else
        tally.skip("compressed by Debian (.gz) and the test was built without zlib");
#endif
    }
}

// "#include "x"" targets in a file, by file name, for spotting include fragments.
void collectIncludes(const std::string& text, const fs::path& file, std::multimap<std::string, fs::path>& out)
{
    static const std::regex inc(R"re(#s?include(IfPresent)?\s+"([^"]+)")re");
    for (std::sregex_iterator m(text.begin(), text.end(), inc), end; m != end; ++m)
        out.emplace(fs::path((*m)[2].str()).filename().string(), file.parent_path());
}

// The tutorial case a file belongs to: the nearest folder above it with a system/.
fs::path caseOf(const fs::path& file)
{
    std::error_code ec;
    for (fs::path d = file.parent_path(); !d.empty() && d != d.parent_path(); d = d.parent_path())
        if (fs::is_directory(d / "system", ec)) return d;
    return file.parent_path();
}

} // namespace

TEST(OpenFOAMExamples, AllSupportedTutorialDictionariesParse)
{
    const std::string base = examplesBase();
    const fs::path root = tutorialsIn(base);
    if (root.empty())
        GTEST_SKIP() << "OpenFOAM tutorials not found under '" << base << "'.\n"
                     << "  Get them (Debian's openfoam-examples package, no OpenFOAM install needed) with\n"
                     << "      tests/getOpenFOAMExamples " << base << "\n"
                     << "  or set MPS_OPENFOAM_EXAMPLES to a folder holding OpenFOAM's tutorials.";

    const auto t0 = std::chrono::steady_clock::now();
    ::unsetenv("FOAM_CASE");
    Tally tally;
    mpsTest::TempDir scratch;
    const fs::path tree = scratch.path() / "tutorials";
    mirror(root, tree, tally);
    const double mirrorSecs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    struct Failed {
        fs::path file;
        std::string rel, message;
    };
    std::vector<Failed> failed;
    std::multimap<std::string, fs::path> includedNames;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(tree, ec); it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (ec) break;
        if (!it->is_regular_file(ec)) continue;
        const fs::path p = it->path();
        std::string head;
        if (!readAll(p, head, 4096) || !beginsWithFoamFile(head)) continue;
        ++tally.candidates;
        const std::string rel = p.lexically_relative(tree).string();
        if (it->file_size(ec) > largeFile) {
            tally.skip(largeReason, rel);
            continue;
        }
        std::string text;
        readAll(p, text);
        collectIncludes(text, p, includedNames);

        if (endsWith(rel, ".m4")) {
            tally.skip("m4 source (input to m4, not a dictionary)", rel);
            continue;
        }
        if (isTopLevelList(text.substr(0, 1 << 14))) {
            tally.skip(listReason, rel);
            continue;
        }
        auto src = std::make_shared<SourceFile>();
        src->name = p.string();
        src->text = text;
        try {
            if (std::string why = refusedDirective(src); !why.empty()) {
                tally.skip(why, rel);
                continue;
            }
        } catch (const FoamError&) {
            // Lexical error: readFile below reports it.
        }
        try {
            Dictionary::readFile(p.string());
            if (fs::path(rel).filename().string().rfind("fatal-", 0) == 0)
                tally.failures.push_back(rel + "\n      is deliberately malformed but was accepted");
            else
                ++tally.parsed;
        } catch (const FoamError& e) {
            failed.push_back({p, rel, e.what()});
        }
    }

    // Sort the failures into expected ones and real ones.
    std::set<std::string> defectsSeen;
    for (const auto& f : failed) {
        const std::string& msg = f.message;
        const std::string fileName = f.file.filename().string();
        if (fileName.rfind("fatal-", 0) == 0 && msg.find("Syntax error") != std::string::npos) {
            ++tally.expectedFailures;  // OpenFOAM's own malformed-input tests
            continue;
        }
        if (msg.rfind("Unsupported directive #", 0) == 0 || msg.rfind("Unsupported #{", 0) == 0) {
            std::string d = msg.rfind("Unsupported #{", 0) == 0 ? "#{ ... #}" : msg.substr(22, msg.find(':') - 22);
            tally.skip("includes a file using " + d, f.rel);
            continue;
        }
        if (msg.find("Undefined variable $FOAM_") != std::string::npos) {
            tally.skip("needs $FOAM_* variables set only inside a running OpenFOAM application", f.rel);
            continue;
        }
        auto known = std::find_if(knownDefects.begin(), knownDefects.end(),
                                  [&](const KnownDefect& k) { return f.rel == k.file; });
        if (known != knownDefects.end()) {
            if (msg.find(known->message) != std::string::npos) {
                defectsSeen.insert(known->file);
                tally.skip(std::string("tutorial file incomplete or defective on its own: ") + known->reason, f.rel);
                continue;
            }
        }
        if (msg.find("Undefined variable") != std::string::npos) {
            // A fragment #include'd by a file of the same case, using that file's variables.
            fs::path c = caseOf(f.file);
            auto range = includedNames.equal_range(fileName);
            bool fragment = std::any_of(range.first, range.second, [&](const auto& kv) {
                return kv.second.string().rfind(c.string(), 0) == 0;
            });
            if (fragment) {
                tally.skip("include fragment: uses variables of the file that #includes it", f.rel);
                continue;
            }
        }
        tally.failures.push_back(f.rel + "\n      " + msg.substr(0, msg.find('\n', msg.find('\n') + 1)));
    }
    for (const auto& k : knownDefects)
        if (!defectsSeen.count(k.file))
            std::cout << "note: known tutorial defect not met (fixed upstream, or parsed now?): " << k.file << '\n';
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    long nSkipped = 0;
    std::ostringstream report;
    for (const auto& [why, n] : tally.skipped) {
        report << "    " << n << "  " << why << '\n';
        if (n <= 4)
            for (const auto& f : tally.examples[why]) report << "          " << f << '\n';
        nSkipped += n;
    }
    std::cout << "OpenFOAM tutorials in " << root.string() << ":\n"
              << "  files with a FoamFile header: " << tally.candidates << "\n"
              << "  parsed:  " << tally.parsed << "\n"
              << "  malformed on purpose (IO/dictionary/fatal-*), rejected as they must be: "
              << tally.expectedFailures << "\n"
              << "  skipped: " << nSkipped << "\n" << report.str()
              << "  failed:  " << tally.failures.size() << "\n"
              << "  (" << secs << " s, of which " << mirrorSecs << " s unpacking the tree)\n";
    RecordProperty("parsed", static_cast<int>(tally.parsed));
    RecordProperty("skipped", static_cast<int>(nSkipped));
    RecordProperty("failed", static_cast<int>(tally.failures.size()));

    std::ostringstream list;
    for (const auto& f : tally.failures) list << "  " << f << '\n';
    EXPECT_TRUE(tally.failures.empty()) << tally.failures.size() << " tutorial files failed to parse:\n"
                                        << list.str();
    EXPECT_EQ(tally.parsed + nSkipped + tally.expectedFailures + static_cast<long>(tally.failures.size()),
              tally.candidates);
    // The walk must actually have found the tutorials.
    EXPECT_GT(tally.parsed, 5000) << "suspiciously few files parsed under " << root.string();
    EXPECT_GT(tally.expectedFailures, 0) << "OpenFOAM's malformed test dictionaries were not rejected";
}
