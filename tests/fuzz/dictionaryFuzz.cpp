// libFuzzer target: the dictionary reader on arbitrary text. Bad input must
// end in a FoamError; anything else (a crash, a sanitizer report, another
// exception, a hang, a write that does not read back the same) is a finding.

#include "dictionary/Dictionary.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace mps;

namespace {

[[noreturn]] void finding(const std::string& what)
{
    std::fprintf(stderr, "dictionaryFuzz: %s\n", what.c_str());
    std::abort();
}

// Every way the solver looks entries up, on keys the input itself names.
void lookUp(const Dictionary& d, int depth)
{
    static const char* probes[] = {"FoamFile", "a", "a.b", ":a", "..a", "a/b", "div(phi,U)",
                                   "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"};
    for (const char* k : probes) {
        d.find(k);
        d.findScoped(k);
    }
    for (const auto& e : d.entries()) {
        d.find(e->keyword());
        d.findScoped(e->keyword());
        if (e->isDict()) {
            if (depth < 8) lookUp(e->dict(), depth + 1);
            continue;
        }
        try { (void)e->get<double>(); } catch (const FoamError&) {}
        try { (void)e->get<std::string>(); } catch (const FoamError&) {}
        try { (void)e->get<Vector>(); } catch (const FoamError&) {}
        try { (void)e->get<std::vector<double>>(); } catch (const FoamError&) {}
        try { (void)e->get<bool>(); } catch (const FoamError&) {}
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string written;
    try {
        Dictionary d = Dictionary::readString(text, "fuzz/system/dict");
        lookUp(d, 0);
        written = d.str();
    } catch (const FoamError&) {
        return 0;  // a clear error is the right answer to bad input
    }
    // What mpsDictionary -expand writes must read back as the same dictionary.
    try {
        std::string again = Dictionary::readString(written, "fuzz/system/expanded").str();
        if (again != written) finding("written dictionary reads back differently:\n" + written + "\n---\n" + again);
    } catch (const FoamError& e) {
        finding(std::string("written dictionary does not read back: ") + e.what() + "\n" + written);
    }
    return 0;
}
