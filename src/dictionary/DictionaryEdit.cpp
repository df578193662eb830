#include "DictionaryEdit.hpp"
#include "Dictionary.hpp"
#include "Lexer.hpp"

#include <sstream>
#include <vector>

namespace mps {

namespace {

std::vector<std::string> splitKey(const std::string& key)
{
    char sep = key.find('/') != std::string::npos ? '/' : '.';
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, sep);)
        if (!p.empty()) parts.push_back(p);
    if (parts.empty()) throw FoamError("Empty entry name");
    return parts;
}

void requireSameFile(const Dictionary& top, const Entry& e, const std::string& key)
{
    if (e.keywordToken().file != top.source())
        throw FoamError("Entry '" + key + "' is defined in an included file, " + e.keywordToken().file->name +
                        "; edit that file instead");
}

std::size_t lineStart(const std::string& text, std::size_t pos)
{
    std::size_t nl = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    return nl == std::string::npos ? 0 : nl + 1;
}

std::string indentOf(const std::string& text, std::size_t pos)
{
    std::size_t b = lineStart(text, pos);
    std::size_t e = b;
    while (e < text.size() && (text[e] == ' ' || text[e] == '\t')) ++e;
    return text.substr(b, e - b);
}

bool isBlock(const std::string& value)
{
    std::size_t p = value.find_first_not_of(" \t\n");
    return p != std::string::npos && value[p] == '{';
}

[[noreturn]] void refuseValue(const std::string& key, const std::string& fileName, const std::string& value,
                              const std::string& why)
{
    throw FoamError("Cannot set '" + key + "' in " + fileName + " to '" + value + "': " + why);
}

} // namespace

void checkValueText(const std::string& key, const std::string& fileName, const std::string& value)
{
    if (value.find_first_not_of(" \t\r\n") == std::string::npos)
        refuseValue(key, fileName, value, "the value is empty; give a value, or remove the entry instead");
    auto src = std::make_shared<SourceFile>();
    src->name = "the value of '" + key + "'";
    src->text = value;
    Lexer lex(src);
    std::vector<Token> open;
    std::size_t prevEnd = 0, blockEnd = std::string::npos;
    bool firstIsBrace = lex.peek().isPunct('{');
    for (Token t = lex.next(); t.kind != Token::Kind::End; t = lex.next()) {
        // Between tokens only blanks: a comment would swallow what follows it in the file.
        if (value.find_first_not_of(" \t\r\n", prevEnd) < t.begin)
            refuseValue(key, fileName, value, "comments are not allowed in a value");
        prevEnd = t.end;
        if (blockEnd != std::string::npos)
            refuseValue(key, fileName, value, "a { ... } value must be the whole value");
        if (t.isPunct(';') && open.empty())
            refuseValue(key, fileName, value, "a value is one value: ';' would end the entry and start another");
        if (t.isPunct('(') || t.isPunct('{')) open.push_back(t);
        if (t.isPunct(')') || t.isPunct('}')) {
            char want = t.punct == ')' ? '(' : '{';
            if (open.empty() || open.back().punct != want)
                refuseValue(key, fileName, value, std::string("'") + t.punct + "' has no matching '" + want + "'");
            open.pop_back();
            if (open.empty() && firstIsBrace) blockEnd = t.end;
        }
        if (t.kind == Token::Kind::Directive || t.kind == Token::Kind::Verbatim)
            refuseValue(key, fileName, value, "directives (#...) are not allowed in a value");
    }
    if (value.find_first_not_of(" \t\r\n", prevEnd) != std::string::npos)
        refuseValue(key, fileName, value, "comments are not allowed in a value");
    if (!open.empty())
        refuseValue(key, fileName, value, std::string("'") + open.back().punct + "' is never closed");
}

std::string setEntryText(const std::string& text, const std::string& fileName, const std::string& key,
                         const std::string& value)
{
    Dictionary top = Dictionary::readString(text, fileName);
    auto parts = splitKey(key);
    const Dictionary* d = &top;
    std::size_t i = 0;
    checkValueText(key, fileName, value);
    for (; i + 1 < parts.size(); ++i) {
        const Entry* e = d->find(parts[i]);
        if (!e) break;
        if (!e->isDict())
            throw FoamError("Cannot set '" + key + "': " + e->path() + " is not a dictionary (it is '" +
                            e->keyword() + " " + joinTokens(e->tokens()) + ";')\n  at " + e->where() +
                            "\n  Set " + e->keyword() + " itself, or remove it first to make it a dictionary.");
        d = &e->dict();
    }
    std::string out = text;
    if (i + 1 == parts.size()) {
        if (const Entry* e = d->find(parts.back()); e && !e->isPattern()) {
            requireSameFile(top, *e, key);
            bool block = isBlock(value);
            if (e->isDict() || block) {
                std::string repl = block ? value : value + ";";
                out.replace(e->valueBegin(), e->entryEnd() - e->valueBegin(), repl);
            } else if (e->valueBegin() == e->valueEnd()) {
                out.insert(e->valueBegin(), " " + value);
            } else {
                out.replace(e->valueBegin(), e->valueEnd() - e->valueBegin(), value);
            }
            Dictionary::readString(out, fileName);  // the result must still parse
            return out;
        }
    }
    // Build the missing part of the path as text and put it at the end of the
    // deepest existing dictionary.
    std::string body = parts.back() + " " + value + (isBlock(value) ? "" : ";");
    for (std::size_t k = parts.size() - 1; k-- > i;) {
        std::string inner = "    ";
        for (char ch : body) inner += ch == '\n' ? std::string("\n    ") : std::string(1, ch);
        body = parts[k] + "\n{\n" + inner + "\n}";
    }
    if (d == &top) {
        if (!out.empty() && out.back() != '\n') out += '\n';
        out += body + "\n";
    } else {
        if (d->source() != top.source() || d->closeBraceOffset() == std::string::npos)
            throw FoamError("Dictionary '" + d->name() + "' is defined in an included file; edit that file instead");
        std::string ind = indentOf(out, d->closeBraceOffset());
        std::string inner = ind + "    ";
        std::string indented;
        for (char c : body) indented += c == '\n' ? "\n" + inner : std::string(1, c);
        std::size_t at = lineStart(out, d->closeBraceOffset());
        bool braceAlone = out.find_first_not_of(" \t", at) == d->closeBraceOffset();
        if (braceAlone)
            out.insert(at, inner + indented + "\n");
        else
            out.insert(d->closeBraceOffset(), " " + indented + " ");
    }
    Dictionary::readString(out, fileName);
    return out;
}

std::string removeEntryText(const std::string& text, const std::string& fileName, const std::string& key)
{
    Dictionary top = Dictionary::readString(text, fileName);
    const Entry* e = top.findScoped(key, false);
    if (!e) throw FoamError("Cannot remove '" + key + "': no such entry in " + fileName);
    requireSameFile(top, *e, key);
    std::size_t b = e->keywordToken().begin;
    std::size_t end = e->entryEnd();
    // Take the whole line when the entry is alone on it.
    std::size_t ls = lineStart(text, b);
    if (text.find_first_not_of(" \t", ls) == b) {
        std::size_t nl = text.find_first_not_of(" \t", end);
        if (nl != std::string::npos && text[nl] == '\n') {
            b = ls;
            end = nl + 1;
        }
    }
    std::string out = text;
    out.erase(b, end - b);
    return out;
}

} // namespace mps
