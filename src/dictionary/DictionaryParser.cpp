#include "DictionaryParser.hpp"
#include "InputLimits.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {

using limits::maxIncludeDepth;

bool hasRegexMeta(const std::string& s)
{
    return s.find_first_of("()[]{}|*+?^$\\.") != std::string::npos;
}

// A token as it stands in its file ("${${a}}"), for messages.
std::string asWritten(const Token& t)
{
    if (t.file && t.end > t.begin && t.end <= t.file->text.size()) return t.file->text.substr(t.begin, t.end - t.begin);
    return t.str();
}

[[noreturn]] void failAt(const Token& t, const std::string& what)
{
    throw FoamError("Syntax error: " + what + "\n  at " + t.where());
}

[[noreturn]] void refuseDirective(const Token& t)
{
    if (t.kind == Token::Kind::Verbatim)
        throw FoamError("Unsupported #{ ... #} code block: code and calculation directives are not supported; "
                        "write the value out\n  at " + t.where());
    const std::string& d = t.text;
    std::string why;
    if (d == "includeEtc")
        why = "mpsFoam has no OpenFOAM etc/ tree; copy the entries you need into this file";
    else if (d == "includeFunc" || d == "includeFuncIfPresent" || d == "includeModel")
        why = "configure function objects as sub-dictionaries of 'functions' in system/controlDict";
    else
        why = "code and calculation directives are not supported; write the value out";
    throw FoamError("Unsupported directive #" + d + ": " + why + "\n  at " + t.where());
}

// How many dictionaries enclose d (0 for a file's top level).
int depthOf(const Dictionary& d)
{
    int n = 0;
    for (const Dictionary* p = d.parent(); p; p = p->parent()) ++n;
    return n;
}

[[noreturn]] void failNesting(const Token& t)
{
    throw FoamError("Nesting too deep: sub-dictionaries and lists may be nested at most " +
                    std::to_string(limits::maxNesting) + " levels deep\n  at " + t.where() +
                    "\n  Flatten the input, or look for '{' or '(' that are never closed.");
}

// Tokens and nesting levels a copy of d makes.
struct Extent {
    std::size_t tokens = 0;
    int depth = 0;
};
Extent extentOf(const Dictionary& d)
{
    Extent x;
    for (const auto& e : d.entries()) {
        x.tokens += 1 + e->tokens().size();
        if (e->isDict()) {
            Extent sub = extentOf(e->dict());
            x.tokens += sub.tokens + 2;
            x.depth = std::max(x.depth, sub.depth + 1);
        }
    }
    return x;
}

} // namespace

std::shared_ptr<const SourceFile> DictionaryParser::loadFile(const std::string& path, const std::string& displayName)
{
    std::error_code ec;
    std::ifstream in(path, std::ios::binary);
    if (!in || fs::is_directory(path, ec))
        throw FoamError("Cannot open file '" + (displayName.empty() ? path : displayName) +
                        "' (" + path + "): it does not exist or is not readable");
    std::ostringstream ss;
    ss << in.rdbuf();
    auto f = std::make_shared<SourceFile>();
    f->name = displayName.empty() ? path : displayName;
    f->text = ss.str();
    f->path = path;
    return f;
}

namespace {

// The file a source was read from: its path, or its name for text that was
// not read from disk.
fs::path filePath(const SourceFile& f) { return f.path.empty() ? fs::path(f.name) : fs::path(f.path); }

// The case folder holding a file: the nearest folder above it with a system/
// folder (so constant/polyMesh/blockMeshDict works too), else the folder above
// the file's own folder (the usual <case>/system/<file>).
std::string caseDirOf(const SourceFile& f)
{
    std::error_code ec;
    fs::path dir = fs::absolute(filePath(f), ec).parent_path();
    fs::path d = dir;
    for (int up = 0; up < 4 && !d.empty(); ++up, d = d.parent_path()) {
        if (fs::is_directory(d / "system", ec)) return d.lexically_normal().string();
        if (d == d.parent_path()) break;
    }
    return dir.parent_path().lexically_normal().string();
}

} // namespace

void DictionaryParser::parseInto(Dictionary& dict, std::shared_ptr<const SourceFile> file, int includeDepth)
{
    if (!dict.source_) dict.source_ = file;
    std::string caseDir = caseDirOf(*file);
    DictionaryParser p(std::move(file), includeDepth, std::move(caseDir), std::make_shared<Budget>());
    p.parseBody(dict, false);
}

DictionaryParser::DictionaryParser(std::shared_ptr<const SourceFile> file, int includeDepth, std::string caseDir,
                                   std::shared_ptr<Budget> budget)
    : lex_(file), file_(std::move(file)), includeDepth_(includeDepth), caseDir_(std::move(caseDir)),
      budget_(std::move(budget))
{
}

void DictionaryParser::chargeTokens(std::size_t n, const Token& at)
{
    budget_->expandedTokens += n;
    if (budget_->expandedTokens > limits::maxExpandedTokens)
        failAt(at, asWritten(at) + " takes the variable expansions of this file past " +
                       std::to_string(limits::maxExpandedTokens) +
                       " copied tokens: a chain of variables that each repeat the one before? "
                       "Write the values out instead");
}

void DictionaryParser::chargeCopy(const Dictionary& copied, int depth, const Token& at)
{
    Extent x = extentOf(copied);
    if (depth + x.depth + 1 > limits::maxNesting) failNesting(at);
    chargeTokens(x.tokens, at);
}

void DictionaryParser::parseBody(Dictionary& dict, bool braced)
{
    for (;;) {
        Token t = lex_.next();
        switch (t.kind) {
        case Token::Kind::End:
            if (braced)
                throw FoamError("Syntax error: missing '}' closing dictionary '" + dict.name() +
                                "' opened at line " + std::to_string(dict.line_) + "\n  at " + t.where());
            return;
        case Token::Kind::Punct:
            if (t.punct == '}') {
                if (!braced) failAt(t, "unmatched '}'");
                dict.closeBrace_ = t.begin;
                return;
            }
            if (t.punct == ';') continue;
            failAt(t, "expected a keyword, found " + t.describe());
        case Token::Kind::Directive: directive(dict, t); continue;
        case Token::Kind::Variable:
            mergeVariable(dict, t);
            if (lex_.peek().isPunct(';')) lex_.next();
            continue;
        case Token::Kind::Word:
        case Token::Kind::String: parseEntry(dict, std::move(t)); continue;
        default: failAt(t, "expected a keyword, found " + t.describe());
        }
    }
}

void DictionaryParser::parseEntry(Dictionary& dict, Token keyword)
{
    bool pattern = keyword.kind == Token::Kind::String && hasRegexMeta(keyword.text);
    auto e = std::make_unique<Entry>(keyword, pattern);
    e->owner_ = &dict;
    if (lex_.peek().isPunct('{')) {
        Token open = lex_.next();
        if (depthOf(dict) + 1 > limits::maxNesting) failNesting(open);
        e->dict_ = std::make_unique<Dictionary>(dict.name() + "." + keyword.text, &dict);
        e->dict_->source_ = file_;
        e->dict_->line_ = open.line;
        e->valueBegin_ = open.begin;
        parseBody(*e->dict_, true);
        e->valueEnd_ = e->dict_->closeBrace_ + 1;
        e->entryEnd_ = e->valueEnd_;
    } else {
        std::size_t last = keyword.end;
        e->valueBegin_ = lex_.peek().begin;
        readValueTokens(dict, e->tokens_, keyword, last);
        e->valueEnd_ = last;
        e->entryEnd_ = last + 1;
        // "key $someDict;" makes key a copy of that dictionary.
        if (e->tokens_.size() == 1 && e->tokens_[0].kind == Token::Kind::Variable) {
            const Entry* src = dict.findScoped(e->tokens_[0].text);  // resolved by readValueTokens
            chargeCopy(src->dict(), depthOf(dict), e->tokens_[0]);
            e->dict_ = src->dict().clone(dict.name() + "." + keyword.text, &dict);
            e->tokens_.clear();
        }
    }
    dict.add(std::move(e));
}

void DictionaryParser::readValueTokens(Dictionary& scope, TokenList& out, const Token& keyword, std::size_t& lastEnd)
{
    // Open brackets of the value; ';' ends the entry only outside them.
    std::vector<Open> open;
    for (;;) {
        Token t = lex_.next();
        if (t.kind == Token::Kind::End) {
            if (!open.empty()) {
                const Token& o = open.back().token;
                failAt(o, std::string("missing '") + open.back().close + "': the '" + o.punct + "' opened at " +
                              o.file->name + ":" + std::to_string(o.line) + ":" + std::to_string(o.col) +
                              " is never closed (in entry '" + keyword.text + "')");
            }
            failAt(keyword, "missing ';' at the end of entry '" + keyword.text + "'");
        }
        if (t.kind == Token::Kind::Punct) {
            if (t.punct == ';' && open.empty()) {
                lastEnd = t.begin;
                return;
            }
            if (t.punct == '(') open.push_back({t, ')'});
            if (t.punct == '{') open.push_back({t, '}'});
            if ((t.punct == '(' || t.punct == '{') && depthOf(scope) + static_cast<int>(open.size()) > limits::maxNesting)
                failNesting(t);
            if (t.punct == ')' || t.punct == '}') {
                if (open.empty()) failAt(t, "missing ';' after entry '" + keyword.text + "' (line " +
                                                std::to_string(keyword.line) + ") before " + t.describe());
                if (open.back().close != t.punct)
                    failAt(t, std::string("'") + t.punct + "' does not match '" + open.back().token.punct +
                                  "' opened at line " + std::to_string(open.back().token.line) + " (in entry '" +
                                  keyword.text + "')");
                open.pop_back();
            }
        }
        if (t.kind == Token::Kind::Directive &&
            (t.text == "include" || t.text == "sinclude" || t.text == "includeIfPresent")) {
            includeInValue(scope, out, t);
            continue;
        }
        bool whole = out.empty() && t.kind == Token::Kind::Variable && lex_.peek().isPunct(';');
        if (t.kind != Token::Kind::Variable) {
            appendValueToken(scope, out, std::move(t), whole, open.empty());
            continue;
        }
        // An expanded variable brings its own brackets: they count where it is used.
        const Token var = t;
        std::size_t before = out.size();
        appendValueToken(scope, out, std::move(t), whole, open.empty());
        int depth = depthOf(scope) + static_cast<int>(open.size());
        for (std::size_t i = before, level = 0; i < out.size(); ++i) {
            if ((out[i].isPunct('{') || out[i].isPunct('(')) && depth + static_cast<int>(++level) > limits::maxNesting)
                failNesting(var);
            if ((out[i].isPunct('}') || out[i].isPunct(')')) && level > 0) --level;
        }
    }
}

namespace {

// The entries of a dictionary as the tokens that would write them, for a
// dictionary variable used inside a value (OpenFOAM expands it in place).
void dictTokens(const Dictionary& d, const Token& at, TokenList& out)
{
    auto punct = [&](char c) {
        Token p = at;
        p.kind = Token::Kind::Punct;
        p.punct = c;
        p.text = std::string(1, c);
        return p;
    };
    for (const auto& e : d.entries()) {
        out.push_back(e->keywordToken());
        if (e->isDict()) {
            out.push_back(punct('{'));
            dictTokens(e->dict(), at, out);
            out.push_back(punct('}'));
        } else {
            out.insert(out.end(), e->tokens().begin(), e->tokens().end());
            out.push_back(punct(';'));
        }
    }
}

} // namespace

void DictionaryParser::appendValueToken(Dictionary& scope, TokenList& out, Token t, bool wholeValue, bool topLevel)
{
    if (t.kind == Token::Kind::Directive || t.kind == Token::Kind::Verbatim) refuseDirective(t);
    if (t.kind != Token::Kind::Variable) {
        out.push_back(std::move(t));
        return;
    }
    Resolved v = resolveVariable(scope, t);
    if (!v.entry) {
        chargeTokens(v.tokens.size(), t);
        out.insert(out.end(), v.tokens.begin(), v.tokens.end());
    } else if (v.entry->isDict()) {
        if (wholeValue) {
            t.text = v.name;
            out.push_back(std::move(t));  // "key $dict;": parseEntry makes key a copy
        } else if (topLevel) {
            // Its entries' ';' would end this entry when the value is read again.
            failAt(t, "$" + v.name + " names a dictionary: inside a value it can only stand within ( ) or "
                      "{ }, or alone as the whole value (key $" + v.name + ";) to copy the dictionary");
        } else {
            chargeTokens(extentOf(v.entry->dict()).tokens, t);
            dictTokens(v.entry->dict(), t, out);
        }
    } else {
        chargeTokens(v.entry->tokens().size(), t);
        out.insert(out.end(), v.entry->tokens().begin(), v.entry->tokens().end());
    }
}

void DictionaryParser::includeInValue(Dictionary& scope, TokenList& out, const Token& tok)
{
    auto file = openInclude(scope, tok, tok.text != "include");
    if (!file) return;
    Lexer lex(file);
    for (Token t = lex.next(); t.kind != Token::Kind::End && !t.isPunct(';'); t = lex.next()) {
        if (t.kind == Token::Kind::Directive && t.text.rfind("include", 0) == 0)
            failAt(t, "#include inside an #include'd value is not supported");
        appendValueToken(scope, out, std::move(t), false, false);
    }
}

std::string DictionaryParser::expandName(const Dictionary& scope, const std::string& raw, const Token& at,
                                         Expansion& ex) const
{
    // "_${FOAM_EXECUTABLE}" -> "_simpleFoam", "${:$LESModel}" -> "${:kEqn}" -> its value.
    std::string name;
    for (std::size_t i = 0; i < raw.size();) {
        if (raw[i] != '$') {
            name += raw[i++];
            continue;
        }
        std::string inner;
        if (i + 1 < raw.size() && raw[i + 1] == '{') {
            std::size_t close = i + 2;
            for (int depth = 1; close < raw.size(); ++close) {
                if (raw[close] == '{') ++depth;
                if (raw[close] == '}' && --depth == 0) break;
            }
            if (close >= raw.size()) failAt(at, "unterminated ${ in variable $" + raw);
            inner = expandName(scope, raw.substr(i + 2, close - i - 2), at, ex);
            i = close + 1;
        } else {
            std::size_t e = i + 1;
            while (e < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[e])) || raw[e] == '_')) ++e;
            if (e == i + 1) failAt(at, "'$' in variable $" + raw + " must be followed by a name");
            inner = raw.substr(i + 1, e - i - 1);
            i = e;
        }
        name += nameValue(scope, inner, at, ex);
        if (name.size() > limits::maxExpandedNameLength)
            failAt(at, "variable " + asWritten(at) + " expands to a name longer than " +
                           std::to_string(limits::maxExpandedNameLength) + " characters");
    }
    return name;
}

std::string DictionaryParser::nameValue(const Dictionary& scope, const std::string& name, const Token& at,
                                        Expansion& ex) const
{
    auto chainText = [&]() {
        std::string c;
        for (const auto& n : ex.chain) c += n + " -> ";
        return c + name;
    };
    if (std::find(ex.chain.begin(), ex.chain.end(), name) != ex.chain.end())
        failAt(at, "variable " + asWritten(at) + " refers to itself: " + chainText() +
                       ". Break the cycle: one of these variables must not use the others");
    if (ex.chain.size() >= static_cast<std::size_t>(limits::maxExpansionDepth))
        failAt(at, "variable " + asWritten(at) + " is built from variables nested more than " +
                       std::to_string(limits::maxExpansionDepth) + " deep: " + chainText());
    if (++ex.steps > limits::maxExpansionSteps)
        failAt(at, "variable " + asWritten(at) + " takes more than " + std::to_string(limits::maxExpansionSteps) +
                       " substitutions to expand; write the name out instead");
    Resolved v = lookup(scope, name, at);
    if (v.entry && v.entry->isDict())
        failAt(at, "variable $" + name + " is a dictionary and cannot be part of a name");
    std::string value;
    for (const auto& k : v.entry ? v.entry->tokens() : v.tokens) value += k.text;
    if (value.find('$') == std::string::npos) return value;
    ex.chain.push_back(name);
    value = expandName(scope, value, at, ex);
    ex.chain.pop_back();
    return value;
}

DictionaryParser::Resolved DictionaryParser::resolveVariable(const Dictionary& scope, const Token& var) const
{
    Expansion ex;
    std::string name = var.text.find('$') != std::string::npos ? expandName(scope, var.text, var, ex) : var.text;
    return lookup(scope, name, var);
}

DictionaryParser::Resolved DictionaryParser::lookup(const Dictionary& scope, const std::string& name,
                                                    const Token& at) const
{
    Resolved r;
    r.name = name;
    r.entry = scope.findScoped(r.name);
    if (r.entry) return r;
    // OpenFOAM falls back to the environment for names that are not entries.
    if (const char* env = std::getenv(r.name.c_str()); env && *env) {
        auto f = std::make_shared<SourceFile>();
        f->name = "$" + r.name + " (environment)";
        f->text = env;
        Lexer lex(f);
        int depth = 0;
        for (Token t = lex.next(); t.kind != Token::Kind::End; t = lex.next()) {
            // Plain values only: anything else would change the entry's structure.
            depth += t.isPunct('(') ? 1 : t.isPunct(')') ? -1 : 0;
            if (t.kind == Token::Kind::Variable || t.kind == Token::Kind::Directive ||
                t.kind == Token::Kind::Verbatim || t.isPunct(';') || t.isPunct('{') || t.isPunct('}') || depth < 0)
                failAt(at, "environment variable " + r.name + " holds " + t.describe() +
                               "; only plain values can come from the environment");
            r.tokens.push_back(std::move(t));
        }
        if (depth != 0)
            failAt(at, "environment variable " + r.name + " holds a '(' that is never closed");
        return r;
    }
    throw FoamError("Undefined variable $" + r.name + " (looked up from dictionary '" + scope.name() +
                    "' and its parents, and in the environment; define it before it is used)\n  at " + at.where());
}

void DictionaryParser::mergeVariable(Dictionary& dict, const Token& var)
{
    Resolved v = resolveVariable(dict, var);
    if (!v.entry || !v.entry->isDict())
        failAt(var, "$" + var.text + " stands alone as an entry, so it must name a dictionary to merge");
    chargeCopy(v.entry->dict(), depthOf(dict) - 1, var);
    // Copy first: merging may add to the very dictionary being copied
    // ("c { d { d { x 1; } } $d; }" merges into c.d while reading c.d).
    std::vector<std::unique_ptr<Entry>> copies;
    for (const auto& sub : v.entry->dict().entries()) copies.push_back(sub->clone(&dict));
    for (auto& e : copies) dict.add(std::move(e));
}

std::string DictionaryParser::expandPath(const Dictionary& scope, const std::string& raw, const Token& at) const
{
    std::string out;
    std::size_t i = 0;
    // OpenFOAM's leading tags: <case>, <constant>, <system>.
    for (const char* tag : {"<case>", "<constant>", "<system>"}) {
        std::string t = tag;
        if (raw.compare(0, t.size(), t) == 0) {
            out = caseDir_;
            if (t != "<case>") out += "/" + t.substr(1, t.size() - 2);
            i = t.size();
            break;
        }
    }
    if (raw.compare(0, 5, "<etc>") == 0)
        failAt(at, "<etc> in a file name refers to OpenFOAM's etc/ tree, which mpsFoam does not have");
    for (; i < raw.size(); ++i) {
        if (raw[i] != '$') {
            out += raw[i];
            continue;
        }
        std::size_t j = i + 1;
        bool braces = j < raw.size() && raw[j] == '{';
        if (braces) ++j;
        std::size_t k = j;
        if (braces) {
            k = raw.find('}', j);
            if (k == std::string::npos) failAt(at, "unterminated ${ in path");
        } else {
            while (k < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[k])) || raw[k] == '_' ||
                                      raw[k] == '.' || raw[k] == ':'))
                ++k;
            while (k > j && raw[k - 1] == '.') --k;  // "$dir./file" -> "$dir" then "./file"
        }
        std::string name = raw.substr(j, k - j);
        i = braces ? k : k - 1;
        if (name.empty()) {
            out += '$';
            continue;
        }
        if (const char* env = std::getenv(name.c_str())) {
            out += env;
        } else if (name == "FOAM_CASE" || name == "FOAM_CASENAME") {
            fs::path p = caseDir_;
            out += name == "FOAM_CASE" ? p.string() : p.filename().string();
        } else if (const Entry* e = scope.findScoped(name); e && !e->isDict()) {
            // As in OpenFOAM, file names may use the dictionary's own variables.
            for (const auto& t : e->tokens()) out += t.text;
        } else {
            failAt(at, "$" + name + " in the file name is neither an entry nor a set environment variable");
        }
    }
    return out;
}

std::shared_ptr<const SourceFile> DictionaryParser::openInclude(const Dictionary& scope, const Token& tok, bool optional)
{
    Token name = lex_.next();
    if (name.kind != Token::Kind::String && name.kind != Token::Kind::Word)
        failAt(name, "#" + tok.text + " must be followed by a file name in double quotes");
    fs::path p = expandPath(scope, name.text, name);
    // Relative to the including file; errors name it relative to that file's name.
    fs::path shown = p;
    if (p.is_relative()) {
        shown = (fs::path(file_->name).parent_path() / p).lexically_normal();
        p = filePath(*file_).parent_path() / p;
    }
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
        if (optional) return nullptr;
        throw FoamError("Cannot open included file '" + p.lexically_normal().string() +
                        "' (use #sinclude for an optional file)\n  at " + name.where());
    }
    if (includeDepth_ >= maxIncludeDepth)
        failAt(tok, "#include nested more than " + std::to_string(maxIncludeDepth) + " deep (recursive include?)");
    if (++budget_->includes > limits::maxIncludes)
        failAt(tok, "more than " + std::to_string(limits::maxIncludes) +
                        " #include directives in one file and the files it includes (a file included twice by "
                        "itself?)");
    return loadFile(p.string(), shown.string());
}

void DictionaryParser::include(Dictionary& dict, const Token& tok, bool optional)
{
    auto file = openInclude(dict, tok, optional);
    if (!file) return;
    DictionaryParser sub(file, includeDepth_ + 1, caseDir_, budget_);
    sub.parseBody(dict, false);
}

void DictionaryParser::directive(Dictionary& dict, const Token& tok)
{
    const std::string& d = tok.text;
    if (d == "include") return include(dict, tok, false);
    if (d == "sinclude" || d == "includeIfPresent") return include(dict, tok, true);
    if (d == "inputMode") {
        lex_.next();
        return;
    }
    if (d == "remove") {
        Token t = lex_.next();
        TokenList names;
        if (t.isPunct('(')) {
            for (Token n = lex_.next(); !n.isPunct(')'); n = lex_.next()) {
                if (n.kind == Token::Kind::End) failAt(t, "unterminated #remove list");
                names.push_back(n);
            }
        } else {
            names.push_back(t);
        }
        for (const Token& n : names) {
            if (n.kind == Token::Kind::String && hasRegexMeta(n.text)) {
                std::regex re;
                try {
                    re = keywordRegex(n.text);
                } catch (const std::exception& err) {
                    failAt(n, "invalid regular expression in #remove: " + std::string(err.what()));
                }
                dict.removeMatching(re);
            } else {
                dict.remove(n.text);
            }
        }
        return;
    }
    refuseDirective(tok);
}

} // namespace mps
