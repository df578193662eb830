#include "Dimensioned.hpp"

#include <cstdlib>
#include <sstream>

namespace mps {

std::string DimensionSet::str() const
{
    std::ostringstream os;
    os << '[';
    for (std::size_t i = 0; i < exponents.size(); ++i) os << (i ? " " : "") << exponents[i];
    os << ']';
    return os.str();
}

namespace {

// The dimension set token of an entry: "[..] value" or "name [..] value".
const Token* dimensionsToken(const Entry& e)
{
    const TokenList& t = e.tokens();
    if (!t.empty() && t[0].kind == Token::Kind::Dimensions) return &t[0];
    if (t.size() >= 2 && t[0].isWord() && t[1].kind == Token::Kind::Dimensions) return &t[1];
    return nullptr;
}

// OpenFOAM writes 7 exponents, or 5 (no current, no luminous intensity).
bool parseExponents(const std::string& text, DimensionSet& out)
{
    std::istringstream is(text);
    std::size_t n = 0;
    for (std::string w; is >> w; ++n) {
        char* end = nullptr;
        double v = std::strtod(w.c_str(), &end);
        if (n >= 7 || end == w.c_str() || *end != '\0') return false;
        out.exponents[n] = v;
    }
    return n == 5 || n == 7;
}

} // namespace

void checkDimensions(const Dictionary& d, const std::string& key, const DimensionSet& expected)
{
    const Entry* e = d.find(key);
    if (!e || e->isDict()) return;
    const Token* t = dimensionsToken(*e);
    if (!t) return;
    DimensionSet given;
    if (!parseExponents(t->text, given))
        throw FoamError("Cannot read the dimension set [" + t->text + "] of entry '" + e->path() +
                        "': write it as 7 exponents [mass length time temperature moles current luminosity], " +
                        "expected " + expected.str() + "\n  at " + t->where());
    if (!(given == expected))
        throw FoamError("Wrong dimensions for entry '" + e->path() + "': given [" + t->text + "], expected " +
                        expected.str() + "\n  Fix the dimension set (or the keyword) in " + d.topDict().name() +
                        "\n  at " + t->where());
}

} // namespace mps
