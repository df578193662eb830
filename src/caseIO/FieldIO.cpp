#include "FieldIO.hpp"
#include "../dictionary/Dictionary.hpp"
#include "../dictionary/DictionaryParser.hpp"
#include "../dictionary/Lexer.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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
    std::size_t fileSize = 0;  // of the whole file (src may hold only its head)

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

// The first `bytes` of a file: enough for the header and the list size.
std::shared_ptr<const SourceFile> loadHead(const std::string& path, std::size_t bytes)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FoamError("Cannot open file '" + path + "': it does not exist or is not readable");
    auto f = std::make_shared<SourceFile>();
    f->name = f->path = path;
    f->text.resize(bytes);
    in.read(f->text.data(), static_cast<std::streamsize>(bytes));
    f->text.resize(static_cast<std::size_t>(in.gcount()));
    return f;
}

// src: the file's text, or only its head (loadHead); null loads the whole file.
FieldFile openField(const std::string& path, const std::string& expectedClass,
                    std::shared_ptr<const SourceFile> src = nullptr)
{
    FieldFile f;
    f.path = path;
    f.src = src ? src : DictionaryParser::loadFile(path, path);
    std::error_code ec;
    f.fileSize = src ? static_cast<std::size_t>(std::filesystem::file_size(path, ec)) : f.src->text.size();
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

// Smallest size of one list item: binary, and ascii with its separator.
struct ItemBytes {
    std::size_t binary, ascii;
};
constexpr ItemBytes scalarBytes{8, 2}, vectorBytes{24, 7}, labelBytes{4, 2};

// Reads "N" and then either "N{value}" (uniform) or the list opening; returns N.
// N must fit the rest of the file, so a wrong or corrupt size is an error
// before anything is allocated for it.
long listSize(FieldFile& f, bool& uniform, ItemBytes item)
{
    double n = f.number();
    if (!(n >= 0) || n != std::floor(n) || n > 2147483647.0)
        f.fail("list size must be an integer between 0 and 2147483647");
    f.skipSpace();
    uniform = f.pos < f.s().size() && f.s()[f.pos] == '{';
    f.expect(uniform ? '{' : '(');
    const double room = static_cast<double>(f.fileSize - std::min(f.fileSize, f.pos)) + 1;
    const double need = n * static_cast<double>(f.format == WriteFormat::binary ? item.binary : item.ascii);
    if (!uniform && need > room + static_cast<double>(item.ascii))
        f.fail(std::string(f.format == WriteFormat::binary ? "binary data ends early: " : "") + "the list size " +
               std::to_string(static_cast<long>(n)) + " is larger than the file holds (" +
               std::to_string(f.fileSize) + " bytes): the file is truncated or its size is wrong. "
               "Regenerate it (mpsBlockParticles) or fix the size");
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
    long n = listSize(f, uniform, scalarBytes);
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
    long n = listSize(f, uniform, vectorBytes);
    x.assign(static_cast<std::size_t>(n), 0.0);
    y.assign(static_cast<std::size_t>(n), 0.0);
    auto one = [&](double& xi, double& yi) {
        if (f.format == WriteFormat::binary && !uniform) {
            xi = f.raw<double>();
            yi = f.raw<double>();
            f.raw<double>();
        } else {
            f.expect('(');
            xi = f.number();
            yi = f.number();
            f.number();
            f.expect(')');
        }
    };
    if (uniform) {
        double ux = 0, uy = 0;  // read even for N = 0, which has no element to hold it
        one(ux, uy);
        f.expect('}');
        std::fill(x.begin(), x.end(), ux);
        std::fill(y.begin(), y.end(), uy);
        return;
    }
    for (std::size_t i = 0; i < x.size(); ++i) one(x[i], y[i]);
    f.expect(')');
}

std::vector<int> readLabelField(const std::string& path)
{
    FieldFile f = openField(path, "labelField");
    bool uniform;
    long n = listSize(f, uniform, labelBytes);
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

long readFieldSize(const std::string& path, const std::string& className)
{
    FieldFile f = openField(path, className, loadHead(path, 65536));
    bool uniform;
    const ItemBytes item = className == "vectorField" ? vectorBytes : className == "labelField" ? labelBytes : scalarBytes;
    return listSize(f, uniform, item);
}

} // namespace mps
