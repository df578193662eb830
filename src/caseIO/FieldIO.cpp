#include "FieldIO.hpp"
#include "../dictionary/Dictionary.hpp"
#include "../dictionary/DictionaryParser.hpp"
#include "../dictionary/Lexer.hpp"

#include <algorithm>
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

using limits::maxUniformListSize;
constexpr long maxLabel = 2147483647;

// A field file after its header: the format and the text position of the list.
struct FieldFile {
    std::string path;
    std::shared_ptr<const SourceFile> src;
    std::string className;
    WriteFormat format = WriteFormat::ascii;
    std::size_t pos = 0;
    std::size_t listPos = 0;  // where the item count is
    long declared = 0;

    int lineAt(std::size_t at) const
    {
        const std::string& t = s();
        return 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(std::min(at, t.size())), '\n'));
    }
    [[noreturn]] void failAt(std::size_t at, const std::string& what) const
    {
        throw FoamError("Cannot read field file " + path + ": " + what + "\n  at " + path + ":" +
                        std::to_string(lineAt(at)));
    }
    [[noreturn]] void fail(const std::string& what) const { failAt(pos, what); }
    [[noreturn]] void failCount(std::size_t found) const
    {
        failAt(listPos, "the list declares " + std::to_string(declared) + " items, found " +
                            std::to_string(found) + "; correct the count before the list");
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
    bool at(char c)
    {
        skipSpace();
        return pos < s().size() && s()[pos] == c;
    }
    void expect(char c)
    {
        if (!at(c)) fail(std::string("expected '") + c + "'" + (pos < s().size() ? "" : ", found the end of the file"));
        ++pos;
    }
    double number()
    {
        skipSpace();
        // strtod needs a terminated string: copy the number's characters.
        std::size_t e = pos;
        while (e < s().size() && e - pos < 64 && (std::isalnum(static_cast<unsigned char>(s()[e])) ||
                                                 s()[e] == '.' || s()[e] == '-' || s()[e] == '+'))
            ++e;
        std::string text = s().substr(pos, e - pos);
        char* end = nullptr;
        double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str()) fail("expected a number");
        pos += static_cast<std::size_t>(end - text.c_str());
        return v;
    }
    int label()
    {
        std::size_t start = pos;
        double v = number();
        if (v != std::floor(v) || v > maxLabel || v < -maxLabel - 1)
            failAt(start, "expected an integer label (32-bit)");
        return static_cast<int>(v);
    }
    template<class T> T raw()
    {
        if (pos + sizeof(T) > s().size()) fail("binary data ends early");
        T v;
        std::memcpy(&v, s().data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
    // Binary lists: the declared items must fit in what is left of the file.
    void requireBytes(std::size_t itemSize) const
    {
        std::size_t left = s().size() - pos;
        if (static_cast<std::size_t>(declared) > left / itemSize)
            failAt(listPos, "the list declares " + std::to_string(declared) + " items (" +
                                std::to_string(itemSize) + " bytes each), but only " + std::to_string(left) +
                                " bytes follow");
    }
    // Ascii lists: items up to ')', however many there are, then the count check.
    template<class Item> void readItems(Item item)
    {
        std::size_t n = 0;
        for (; !at(')'); ++n) {
            if (pos >= s().size()) failAt(listPos, "the list is never closed with ')' (declares " +
                                                       std::to_string(declared) + " items, found " +
                                                       std::to_string(n) + ")");
            item();
        }
        ++pos;
        if (n != static_cast<std::size_t>(declared)) failCount(n);
    }
};

FieldFile openField(const std::shared_ptr<const SourceFile>& src, const std::string& expectedClass)
{
    FieldFile f;
    f.path = src->name;
    f.src = src;
    Lexer lex(f.src);
    Token t = lex.next();
    if (!(t.isWord() && t.text == "FoamFile")) f.failAt(t.begin, "missing FoamFile header");
    int depth = 0;
    std::size_t headerEnd = 0;
    for (Token k = lex.next(); k.kind != Token::Kind::End; k = lex.next()) {
        if (k.isPunct('{')) ++depth;
        if (k.isPunct('}') && --depth == 0) {
            headerEnd = k.end;
            break;
        }
    }
    if (!headerEnd) f.failAt(t.begin, "unterminated FoamFile header");
    Dictionary header = Dictionary::readString(f.src->text.substr(0, headerEnd), f.path);
    const Dictionary& ff = header.subDict("FoamFile");
    f.className = ff.get<std::string>("class");
    f.format = ff.getWordOf("format", {"ascii", "binary"}) == "binary" ? WriteFormat::binary : WriteFormat::ascii;
    if (f.className != expectedClass) f.failAt(t.begin, "class is " + f.className + ", expected " + expectedClass);
    f.pos = headerEnd;
    return f;
}

// Reads "N" and then either "N{value}" (uniform) or the list opening; returns N.
std::size_t listSize(FieldFile& f, bool& uniform)
{
    f.skipSpace();
    f.listPos = f.pos;
    double n = f.number();
    if (n < 0 || n != std::floor(n) || n > maxLabel) f.failAt(f.listPos, "list size must be a non-negative integer");
    f.declared = static_cast<long>(n);
    uniform = f.at('{');
    if (uniform && f.declared > maxUniformListSize)
        f.failAt(f.listPos, "a uniform list N{value} may hold at most " + std::to_string(maxUniformListSize) +
                                " items, this one declares " + std::to_string(f.declared));
    f.expect(uniform ? '{' : '(');
    return static_cast<std::size_t>(f.declared);
}

std::shared_ptr<const SourceFile> loadField(const std::string& path) { return DictionaryParser::loadFile(path, path); }

std::shared_ptr<const SourceFile> textField(const std::string& name, const std::string& text)
{
    auto f = std::make_shared<SourceFile>();
    f->name = name;
    f->text = text;
    return f;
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

namespace {

std::vector<double> scalarField(const std::shared_ptr<const SourceFile>& src)
{
    FieldFile f = openField(src, "scalarField");
    bool uniform;
    std::size_t n = listSize(f, uniform);
    std::vector<double> v;
    if (uniform) {
        v.assign(n, f.number());
        f.expect('}');
    } else if (f.format == WriteFormat::binary) {
        f.requireBytes(sizeof(double));
        v.resize(n);
        for (auto& x : v) x = f.raw<double>();
        f.expect(')');
    } else {
        f.readItems([&]() { v.push_back(f.number()); });
    }
    return v;
}

void vectorField(const std::shared_ptr<const SourceFile>& src, std::vector<double>& x, std::vector<double>& y)
{
    FieldFile f = openField(src, "vectorField");
    bool uniform;
    std::size_t n = listSize(f, uniform);
    x.clear();
    y.clear();
    auto one = [&]() {
        f.expect('(');
        x.push_back(f.number());
        y.push_back(f.number());
        f.number();
        f.expect(')');
    };
    if (uniform) {
        one();
        f.expect('}');
        x.assign(n, x[0]);
        y.assign(n, y[0]);
    } else if (f.format == WriteFormat::binary) {
        f.requireBytes(3 * sizeof(double));
        for (std::size_t i = 0; i < n; ++i) {
            x.push_back(f.raw<double>());
            y.push_back(f.raw<double>());
            f.raw<double>();
        }
        f.expect(')');
    } else {
        f.readItems(one);
    }
}

std::vector<int> labelField(const std::shared_ptr<const SourceFile>& src)
{
    FieldFile f = openField(src, "labelField");
    bool uniform;
    std::size_t n = listSize(f, uniform);
    std::vector<int> v;
    if (uniform) {
        v.assign(n, f.label());
        f.expect('}');
    } else if (f.format == WriteFormat::binary) {
        f.requireBytes(sizeof(std::int32_t));
        v.resize(n);
        for (auto& l : v) l = f.raw<std::int32_t>();
        f.expect(')');
    } else {
        f.readItems([&]() { v.push_back(f.label()); });
    }
    return v;
}

} // namespace

std::vector<double> readScalarField(const std::string& path) { return scalarField(loadField(path)); }
void readVectorField(const std::string& path, std::vector<double>& x, std::vector<double>& y)
{
    vectorField(loadField(path), x, y);
}
std::vector<int> readLabelField(const std::string& path) { return labelField(loadField(path)); }

std::vector<double> parseScalarField(const std::string& name, const std::string& text)
{
    return scalarField(textField(name, text));
}
void parseVectorField(const std::string& name, const std::string& text, std::vector<double>& x,
                      std::vector<double>& y)
{
    vectorField(textField(name, text), x, y);
}
std::vector<int> parseLabelField(const std::string& name, const std::string& text)
{
    return labelField(textField(name, text));
}

namespace {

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

// Smallest size of one list item: binary, and ascii with its separator.
struct ItemBytes {
    std::size_t binary, ascii;
};

ItemBytes itemBytes(const std::string& className)
{
    if (className == "vectorField") return {24, 7};
    if (className == "labelField") return {4, 2};
    return {8, 2};
}

} // namespace

long readFieldSize(const std::string& path, const std::string& className)
{
    FieldFile f = openField(loadHead(path, 65536), className);
    bool uniform;
    const std::size_t n = listSize(f, uniform);
    if (uniform) return static_cast<long>(n);
    // A size the rest of the file cannot hold is refused before the caller
    // allocates for it (a truncated file, or a corrupt count).
    std::error_code ec;
    const auto fileSize = static_cast<double>(std::filesystem::file_size(path, ec));
    const ItemBytes item = itemBytes(className);
    const double room = fileSize - static_cast<double>(f.pos) + 1;
    const double need = static_cast<double>(n) * static_cast<double>(f.format == WriteFormat::binary ? item.binary : item.ascii);
    if (need > room + static_cast<double>(item.ascii))
        f.failAt(f.listPos, std::string(f.format == WriteFormat::binary ? "binary data ends early: " : "") +
                                "the list size " + std::to_string(n) + " is larger than the file holds (" +
                                std::to_string(static_cast<long>(fileSize)) +
                                " bytes): the file is truncated or its size is wrong. "
                                "Regenerate it (mpsBlockParticles) or fix the size");
    return static_cast<long>(n);
}


} // namespace mps
