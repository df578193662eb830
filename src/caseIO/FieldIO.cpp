#include "FieldIO.hpp"
#include "../dictionary/Dictionary.hpp"
#include "../dictionary/DictionaryParser.hpp"
#include "../dictionary/Lexer.hpp"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace mps {

std::string foamFileHeader(const FieldHeader& h)
{
    std::ostringstream os;
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       << "  mpsFoam particle field\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "FoamFile\n{\n"
       << "    format      " << (h.format == WriteFormat::binary ? "binary" : "ascii") << ";\n";
    if (h.format == WriteFormat::binary) os << "    arch        \"LSB;label=32;scalar=64\";\n";
    os << "    class       " << h.className << ";\n";
    if (!h.location.empty()) os << "    location    \"" << h.location << "\";\n";
    os << "    object      " << h.object << ";\n}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return os.str();
}

namespace {

std::ofstream openOut(const std::string& path)
{
    std::ofstream os(path, std::ios::binary);
    if (!os) throw FoamError("Cannot write field file " + path);
    return os;
}

void finish(std::ofstream& os, const std::string& path)
{
    os << "\n\n// ************************************************************************* //\n";
    if (!os) throw FoamError("Error writing field file " + path + " (disk full?)");
}

// A field file after its header: the format and the text position of the list.
struct FieldFile {
    std::string path;
    std::shared_ptr<const SourceFile> src;
    std::string className;
    WriteFormat format = WriteFormat::ascii;
    std::size_t pos = 0;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw FoamError("Cannot read field file " + path + ": " + what);
    }
    const std::string& s() const { return src->text; }
    void skipSpace()
    {
        const std::string& t = s();
        while (pos < t.size()) {
            if (std::isspace(static_cast<unsigned char>(t[pos]))) {
                ++pos;
            } else if (t.compare(pos, 2, "//") == 0) {
                while (pos < t.size() && t[pos] != '\n') ++pos;
            } else if (t.compare(pos, 2, "/*") == 0) {
                std::size_t e = t.find("*/", pos + 2);
                pos = e == std::string::npos ? t.size() : e + 2;
            } else {
                return;
            }
        }
    }
    void expect(char c)
    {
        skipSpace();
        if (pos >= s().size() || s()[pos] != c) fail(std::string("expected '") + c + "' at byte " + std::to_string(pos));
        ++pos;
    }
    double number()
    {
        skipSpace();
        const char* b = s().c_str() + pos;
        char* e = nullptr;
        double v = std::strtod(b, &e);
        if (e == b) fail("expected a number at byte " + std::to_string(pos));
        pos += static_cast<std::size_t>(e - b);
        return v;
    }
    template<class T> T raw()
    {
        if (pos + sizeof(T) > s().size()) fail("binary data ends early");
        T v;
        std::memcpy(&v, s().data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
};

FieldFile openField(const std::string& path, const std::string& expectedClass)
{
    FieldFile f;
    f.path = path;
    f.src = DictionaryParser::loadFile(path, path);
    Lexer lex(f.src);
    Token t = lex.next();
    if (!(t.isWord() && t.text == "FoamFile")) f.fail("missing FoamFile header");
    int depth = 0;
    std::size_t headerEnd = 0;
    for (Token k = lex.next(); k.kind != Token::Kind::End; k = lex.next()) {
        if (k.isPunct('{')) ++depth;
        if (k.isPunct('}') && --depth == 0) {
            headerEnd = k.end;
            break;
        }
    }
    if (!headerEnd) f.fail("unterminated FoamFile header");
    Dictionary header = Dictionary::readString(f.src->text.substr(0, headerEnd), path);
    const Dictionary& ff = header.subDict("FoamFile");
    f.className = ff.get<std::string>("class");
    f.format = ff.getWordOf("format", {"ascii", "binary"}) == "binary" ? WriteFormat::binary : WriteFormat::ascii;
    if (f.className != expectedClass) f.fail("class is " + f.className + ", expected " + expectedClass);
    f.pos = headerEnd;
    return f;
}

// Reads "N" and then either "N{value}" (uniform) or the list opening; returns N.
long listSize(FieldFile& f, bool& uniform)
{
    double n = f.number();
    if (n < 0 || n != static_cast<long>(n)) f.fail("list size must be a non-negative integer");
    f.skipSpace();
    uniform = f.pos < f.s().size() && f.s()[f.pos] == '{';
    f.expect(uniform ? '{' : '(');
    return static_cast<long>(n);
}

} // namespace

void writeScalarField(const std::string& path, const FieldHeader& h, const std::vector<double>& v, int precision)
{
    auto os = openOut(path);
    os << foamFileHeader(h) << v.size();
    if (h.format == WriteFormat::binary) {
        os << '(';
        os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
        os << ')';
    } else {
        os.precision(precision);
        os << "\n(\n";
        for (double x : v) os << x << '\n';
        os << ')';
    }
    finish(os, path);
}

void writeVectorField(const std::string& path, const FieldHeader& h, const std::vector<double>& x,
                      const std::vector<double>& y, int precision)
{
    auto os = openOut(path);
    os << foamFileHeader(h) << x.size();
    if (h.format == WriteFormat::binary) {
        os << '(';
        for (std::size_t i = 0; i < x.size(); ++i) {
            double c[3] = {x[i], y[i], 0.0};
            os.write(reinterpret_cast<const char*>(c), sizeof c);
        }
        os << ')';
    } else {
        os.precision(precision);
        os << "\n(\n";
        for (std::size_t i = 0; i < x.size(); ++i) os << '(' << x[i] << ' ' << y[i] << " 0)\n";
        os << ')';
    }
    finish(os, path);
}

void writeLabelField(const std::string& path, const FieldHeader& h, const std::vector<int>& v)
{
    auto os = openOut(path);
    os << foamFileHeader(h) << v.size();
    if (h.format == WriteFormat::binary) {
        os << '(';
        for (int l : v) {
            std::int32_t i = l;
            os.write(reinterpret_cast<const char*>(&i), sizeof i);
        }
        os << ')';
    } else {
        os << "\n(\n";
        for (int l : v) os << l << '\n';
        os << ')';
    }
    finish(os, path);
}

std::vector<double> readScalarField(const std::string& path)
{
    FieldFile f = openField(path, "scalarField");
    bool uniform;
    long n = listSize(f, uniform);
    std::vector<double> v(static_cast<std::size_t>(n));
    if (uniform) {
        double u = f.number();
        f.expect('}');
        std::fill(v.begin(), v.end(), u);
        return v;
    }
    for (auto& x : v) x = f.format == WriteFormat::binary ? f.raw<double>() : f.number();
    f.expect(')');
    return v;
}

void readVectorField(const std::string& path, std::vector<double>& x, std::vector<double>& y)
{
    FieldFile f = openField(path, "vectorField");
    bool uniform;
    long n = listSize(f, uniform);
    x.assign(static_cast<std::size_t>(n), 0.0);
    y.assign(static_cast<std::size_t>(n), 0.0);
    auto one = [&](std::size_t i) {
        if (f.format == WriteFormat::binary && !uniform) {
            x[i] = f.raw<double>();
            y[i] = f.raw<double>();
            f.raw<double>();
        } else {
            f.expect('(');
            x[i] = f.number();
            y[i] = f.number();
            f.number();
            f.expect(')');
        }
    };
    if (uniform) {
        one(0);
        f.expect('}');
        for (std::size_t i = 1; i < x.size(); ++i) {
            x[i] = x[0];
            y[i] = y[0];
        }
        return;
    }
    for (std::size_t i = 0; i < x.size(); ++i) one(i);
    f.expect(')');
}

std::vector<int> readLabelField(const std::string& path)
{
    FieldFile f = openField(path, "labelField");
    bool uniform;
    long n = listSize(f, uniform);
    std::vector<int> v(static_cast<std::size_t>(n));
    if (uniform) {
        int u = static_cast<int>(f.number());
        f.expect('}');
        std::fill(v.begin(), v.end(), u);
        return v;
    }
    for (auto& l : v) l = f.format == WriteFormat::binary ? f.raw<std::int32_t>() : static_cast<int>(f.number());
    f.expect(')');
    return v;
}

} // namespace mps
