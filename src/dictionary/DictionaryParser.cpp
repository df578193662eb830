#include "DictionaryParser.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {

constexpr int maxIncludeDepth = 32;

bool hasRegexMeta(const std::string& s)
{
    return s.find_first_of("()[]{}|*+?^$\\.") != std::string::npos;
}

[[noreturn]] void failAt(const Token& t, const std::string& what)
{
    throw FoamError("Syntax error: " + what + "\n  at " + t.where());
}

[[noreturn]] void refuseDirective(const Token& t)
{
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

} // namespace

std::shared_ptr<const SourceFile> DictionaryParser::loadFile(const std::string& path, const std::string& displayName)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw FoamError("Cannot open file '" + (displayName.empty() ? path : displayName) +
                        "' (" + path + "): it does not exist or is not readable");
    std::ostringstream ss;
    ss << in.rdbuf();
    auto f = std::make_shared<SourceFile>();
    f->name = displayName.empty() ? path : displayName;
    f->text = ss.str();
    return f;
}

void DictionaryParser::parseInto(Dictionary& dict, std::shared_ptr<const SourceFile> file, int includeDepth)
{
    if (!dict.source_) dict.source_ = file;
    DictionaryParser p(dict, std::move(file), includeDepth);
    p.parseBody(dict, false);
}

DictionaryParser::DictionaryParser(Dictionary&, std::shared_ptr<const SourceFile> file, int includeDepth)
    : lex_(file), file_(std::move(file)), includeDepth_(includeDepth)
{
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
            const Entry& src = lookupVariable(dict, e->tokens_[0]);
            e->dict_ = src.dict().clone(dict.name() + "." + keyword.text, &dict);
            e->tokens_.clear();
        }
    }
    dict.add(std::move(e));
}

void DictionaryParser::readValueTokens(Dictionary& scope, TokenList& out, const Token& keyword, std::size_t& lastEnd)
{
    int depth = 0;
    for (;;) {
        Token t = lex_.next();
        if (t.kind == Token::Kind::End)
            failAt(keyword, "missing ';' at the end of entry '" + keyword.text + "'");
        if (t.kind == Token::Kind::Punct) {
            if (t.punct == ';' && depth == 0) {
                lastEnd = t.begin;
                return;
            }
            if (t.punct == '(' || t.punct == '{') ++depth;
            if (t.punct == ')' || t.punct == '}') {
                if (depth == 0) failAt(t, "missing ';' after entry '" + keyword.text + "' (line " +
                                              std::to_string(keyword.line) + ") before " + t.describe());
                --depth;
            }
        }
        if (t.kind == Token::Kind::Directive || t.kind == Token::Kind::Verbatim) refuseDirective(t);
        if (t.kind == Token::Kind::Variable) {
            const Entry& src = lookupVariable(scope, t);
            if (src.isDict()) {
                if (!out.empty() || !lex_.peek().isPunct(';'))
                    failAt(t, "variable $" + t.text + " is a dictionary and cannot be used inside a value");
                out.push_back(t);  // resolved by parseEntry
                continue;
            }
            out.insert(out.end(), src.tokens().begin(), src.tokens().end());
            continue;
        }
        out.push_back(std::move(t));
    }
}

const Entry& DictionaryParser::lookupVariable(const Dictionary& scope, const Token& var) const
{
    const Entry* e = scope.findScoped(var.text);
    if (!e)
        throw FoamError("Undefined variable $" + var.text + " (looked up from dictionary '" + scope.name() +
                        "' and its parents; define it before it is used)\n  at " + var.where());
    return *e;
}

void DictionaryParser::mergeVariable(Dictionary& dict, const Token& var)
{
    const Entry& src = lookupVariable(dict, var);
    if (!src.isDict())
        failAt(var, "$" + var.text + " stands alone as an entry, so it must name a dictionary to merge");
    for (const auto& sub : src.dict().entries()) dict.add(sub->clone(&dict));
}

std::string DictionaryParser::expandPath(const std::string& raw, const Token& at) const
{
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '$') {
            out += raw[i];
            continue;
        }
        std::size_t j = i + 1;
        bool braces = j < raw.size() && raw[j] == '{';
        if (braces) ++j;
        std::size_t k = j;
        while (k < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[k])) || raw[k] == '_')) ++k;
        std::string name = raw.substr(j, k - j);
        if (braces && (k >= raw.size() || raw[k] != '}')) failAt(at, "unterminated ${ in path");
        i = braces ? k : k - 1;
        const char* env = std::getenv(name.c_str());
        if (env) {
            out += env;
        } else if (name == "FOAM_CASE" || name == "FOAM_CASENAME") {
            // The case is the folder above system/ or constant/ holding the file.
            fs::path p = fs::absolute(file_->name).parent_path().parent_path();
            out += name == "FOAM_CASE" ? p.string() : p.filename().string();
        } else {
            failAt(at, "environment variable $" + name + " in the path is not set");
        }
    }
    return out;
}

void DictionaryParser::include(Dictionary& dict, const Token& tok, bool optional)
{
    Token name = lex_.next();
    if (name.kind != Token::Kind::String && name.kind != Token::Kind::Word)
        failAt(name, "#" + tok.text + " must be followed by a file name in double quotes");
    fs::path p = expandPath(name.text, name);
    if (p.is_relative()) p = fs::path(file_->name).parent_path() / p;
    if (!fs::exists(p)) {
        if (optional) return;
        throw FoamError("Cannot open included file '" + p.string() + "' (use #sinclude for an optional file)\n  at " +
                        name.where());
    }
    if (includeDepth_ >= maxIncludeDepth)
        failAt(tok, "#include nested more than " + std::to_string(maxIncludeDepth) + " deep (recursive include?)");
    auto file = loadFile(p.string(), p.string());
    DictionaryParser sub(dict, file, includeDepth_ + 1);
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
                std::regex re(n.text, std::regex::extended);
                for (const auto& k : dict.keys())
                    if (std::regex_match(k, re)) dict.remove(k);
            } else {
                dict.remove(n.text);
            }
        }
        return;
    }
    refuseDirective(tok);
}

} // namespace mps
