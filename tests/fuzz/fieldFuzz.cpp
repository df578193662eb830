// libFuzzer target: the particle field-file readers (scalar, vector, label;
// ascii and binary) on arbitrary bytes. Bad input must end in a FoamError.

#include "caseIO/FieldIO.hpp"
#include "dictionary/FoamError.hpp"

#include <cstdint>
#include <string>
#include <vector>

using namespace mps;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try { parseScalarField("fuzz/0/p", text); } catch (const FoamError&) {}
    try {
        std::vector<double> x, y;
        parseVectorField("fuzz/0/positions", text, x, y);
        if (x.size() != y.size()) __builtin_trap();
    } catch (const FoamError&) {}
    try { parseLabelField("fuzz/0/particleType", text); } catch (const FoamError&) {}
    return 0;
}
