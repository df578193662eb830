#include "Lexer.hpp"
#include "FoamError.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

namespace mps {

namespace {
bool isControl(unsigned char c) { return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f; }
// UTF-8 continuation bytes do not start a character (nor a column).
bool startsCharacter(unsigned char c) { return (c & 0xC0) != 0x80; }
} // namespace

std::string printable(const std::string& text)
{
    static const char hex[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (unsigned char c : text) {
        if (!isControl(c)) {
            out += static_cast<char>(c);
            continue;
        }
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
    }
    return out;
}

std::string sourceContext(const std::string& fileName, const std::string& text, int line, int col)
{
    std::ostringstream os;
    os << fileName << ':' << line << ':' << col;
    std::size_t start = 0;
    for (int l = 1; l < line && start != std::string::npos; ++l) {
        start = text.find('\n', start);
        if (start != std::string::npos) ++start;
    }
    if (start == std::string::npos || start > text.size()) return os.str();
    std::size_t stop = text.find('\n', start);
    std::string src = text.substr(start, stop == std::string::npos ? std::string::npos : stop - start);
    if (!src.empty() && src.back() == '\r') src.pop_back();
    // A long line is quoted only around the column, so that a generated file's
    // one-line megabyte does not become the message.
    constexpr int window = 70;
    auto byteOfColumn = [&](int column) {
        std::size_t b = 0;
        for (int c = 1; b < src.size() && c < column; ++c)
            do ++b; while (b < src.size() && !startsCharacter(static_cast<unsigned char>(src[b])));
        return b;
    };
    if (col > window + 10) {
        src = "..." + src.substr(byteOfColumn(col - window));
        col = window + 4;  // the window's first column, after "..."
    }
    if (std::size_t end = byteOfColumn(col + window); end < src.size()) src = src.substr(0, end) + "...";
    // The caret goes under column col of the line as printed: control bytes
    // shown as \xNN, tabs kept so that the caret lines up with them.
    std::string shown, pad;
    int c = 1;
    for (unsigned char b : src) {
        std::string piece = printable(std::string(1, static_cast<char>(b)));
        shown += piece;
        if (c < col) {
            if (b == '\t') pad += '\t';
            else if (startsCharacter(b)) pad += std::string(piece.size(), ' ');
        }
        if (startsCharacter(b)) ++c;
    }
    os << "\n    " << shown << "\n    " << pad << '^';
    return os.str();
}

std::string Token::where() const
{
    if (!file) return "<unknown>";
    return sourceContext(file->name, file->text, line, col);
}

std::string Token::str() const
{
    switch (kind) {
    case Kind::String: {
        std::string out = "\"";
        for (char c : text) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + '"';
    }
    case Kind::Punct: return std::string(1, punct);
    case Kind::Variable: return "$" + text;
    case Kind::Directive: return "#" + text;
    case Kind::Dimensions: return "[" + text + "]";
    case Kind::Verbatim: return "#{" + text + "#}";
    case Kind::End: return "";
    default: return text;
    }
}

std::string Token::describe() const
{
    switch (kind) {
    case Kind::Word: return "word '" + text + "'";
    case Kind::String: return "string \"" + text + "\"";
    case Kind::Number: return "number " + text;
    case Kind::Punct: return std::string("'") + punct + "'";
    case Kind::Variable: return "variable $" + text;
    case Kind::Directive: return "directive #" + text;
    case Kind::Dimensions: return "dimensions [" + text + "]";
    case Kind::Verbatim: return "verbatim code block";
    case Kind::End: return "end of input";
    }
    return "token";
}

std::string joinTokens(const TokenList& tokens, std::size_t first)
{
    std::string out;
    bool prevOpen = true;
    for (std::size_t i = first; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        bool close = t.isPunct(')') || t.isPunct(';');
        if (!prevOpen && !close) out += ' ';
        out += t.str();
        prevOpen = t.isPunct('(');
    }
    return out;
}

namespace {
bool isWordChar(char c)
{
    return !std::isspace(static_cast<unsigned char>(c)) && c != '"' && c != '\'' && c != ';' &&
           c != '{' && c != '}' && c != '[' && c != ']';
}
bool isNumberChar(char c)
{
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
           c == '+' || c == '-';
}
} // namespace

Lexer::Lexer(std::shared_ptr<const SourceFile> file) : file_(std::move(file)), s_(file_->text)
{
    // A UTF-8 byte-order mark (editors on Windows write one) is not text.
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
}

void Lexer::advance()
{
    if (s_[pos_] == '\n') {
        ++line_;
        col_ = 1;
    } else if (startsCharacter(static_cast<unsigned char>(s_[pos_]))) {
        ++col_;
    }
    ++pos_;
}

void Lexer::fail(const std::string& what, int line, int col) const
{
    throw FoamError("Syntax error: " + what + "\n  at " + sourceContext(file_->name, s_, line, col));
}

void Lexer::skipSpaceAndComments()
{
    while (pos_ < s_.size()) {
        char c = s_[pos_];
        if (std::isspace(static_cast<unsigned char>(c))) {
            advance();
        } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
            while (pos_ < s_.size() && s_[pos_] != '\n') advance();
        } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
            int l = line_, cc = col_;
            advance();
            advance();
            while (pos_ + 1 < s_.size() && !(s_[pos_] == '*' && s_[pos_ + 1] == '/')) advance();
            if (pos_ + 1 >= s_.size()) fail("unterminated /* comment", l, cc);
            advance();
            advance();
        } else {
            return;
        }
    }
}

Token Lexer::make(Token::Kind kind, std::size_t begin) const
{
    Token t;
    t.kind = kind;
    t.line = tokLine_;
    t.col = tokCol_;
    t.begin = begin;
    t.end = pos_;
    t.file = file_;
    return t;
}

const Token& Lexer::peek()
{
    if (!havePeek_) {
        peeked_ = next();
        havePeek_ = true;
    }
    return peeked_;
}

Token Lexer::next()
{
    if (havePeek_) {
        havePeek_ = false;
        return std::move(peeked_);
    }
    skipSpaceAndComments();
    tokLine_ = line_;
    tokCol_ = col_;
    std::size_t begin = pos_;
    if (pos_ >= s_.size()) return make(Token::Kind::End, begin);

    char c = s_[pos_];
    switch (c) {
    case ';': case '{': case '}': case '(': case ')': {
        advance();
        Token t = make(Token::Kind::Punct, begin);
        t.punct = c;
        t.text = std::string(1, c);
        return t;
    }
    case ']': fail("unmatched ']'", tokLine_, tokCol_);
    case '[': return readDimensions(begin);
    case '"': return readString(begin);
    case '$': return readVariable(begin);
    case '#': return readDirective(begin);
    case '\'': fail("single quotes are not valid in OpenFOAM dictionaries; use double quotes", tokLine_, tokCol_);
    default: return readWord(begin);
    }
}

Token Lexer::readString(std::size_t begin)
{
    advance();
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != '"') {
        if (s_[pos_] == '\\' && pos_ + 1 < s_.size()) {
            char n = s_[pos_ + 1];
            if (n == '"' || n == '\\') {
                advance();
            } else if (n == '\n') { // line continuation
                advance();
                advance();
                continue;
            }
        }
        out += s_[pos_];
        advance();
    }
    if (pos_ >= s_.size()) fail("unterminated string (missing closing \")", tokLine_, tokCol_);
    advance();
    Token t = make(Token::Kind::String, begin);
    t.text = std::move(out);
    return t;
}

Token Lexer::readWord(std::size_t begin)
{
    // Numbers: digits, sign or point followed by digit.
    char c = s_[pos_];
    bool numberStart = std::isdigit(static_cast<unsigned char>(c)) ||
                       ((c == '-' || c == '+' || c == '.') && pos_ + 1 < s_.size() &&
                        (std::isdigit(static_cast<unsigned char>(s_[pos_ + 1])) || s_[pos_ + 1] == '.'));
    if (numberStart) {
        std::size_t p = pos_;
        while (p < s_.size() && isNumberChar(s_[p])) ++p;
        // "2(" starts a counted list and "3{" a uniform list: the number ends there.
        bool delimited = p >= s_.size() || !isWordChar(s_[p]) || s_[p] == '(' || s_[p] == ')' ||
                         (s_[p] == '/' && p + 1 < s_.size() && (s_[p + 1] == '/' || s_[p + 1] == '*'));
        std::string text = s_.substr(pos_, p - pos_);
        char* endp = nullptr;
        double v = std::strtod(text.c_str(), &endp);
        if (delimited && endp && *endp == '\0') {
            while (pos_ < p) advance();
            Token t = make(Token::Kind::Number, begin);
            t.text = text;
            t.number = v;
            t.integer = text.find_first_of(".eE") == std::string::npos;
            return t;
        }
    }
    int depth = 0;
    while (pos_ < s_.size() && isWordChar(s_[pos_])) {
        char w = s_[pos_];
        if (w == '/' && pos_ + 1 < s_.size() && (s_[pos_ + 1] == '/' || s_[pos_ + 1] == '*')) break;
        if (w == '(') {
            if (pos_ == begin) break;
            ++depth;
        } else if (w == ')') {
            if (depth == 0) break;
            --depth;
        }
        advance();
    }
    if (pos_ == begin) fail(std::string("unexpected character '") + s_[pos_] + "'", tokLine_, tokCol_);
    // "a(b" would swallow the ')' after it once written next to one: as
    // OpenFOAM has it, a word holds balanced parentheses only.
    if (depth > 0)
        fail("the word '" + s_.substr(begin, pos_ - begin) + "' has a '(' that is never closed: a word may "
             "hold balanced parentheses only, such as div(phi,U)",
             tokLine_, tokCol_);
    Token t = make(Token::Kind::Word, begin);
    t.text = s_.substr(begin, pos_ - begin);
    // Invisible, and it would not survive being written at the start of a file.
    if (std::size_t bom = t.text.find("\xEF\xBB\xBF"); bom != std::string::npos)
        fail("a byte-order mark (U+FEFF, invisible) inside the word '" + t.text +
                 "': delete it (were two files joined together?)",
             tokLine_, tokCol_ + static_cast<int>(std::count_if(t.text.begin(), t.text.begin() + static_cast<long>(bom),
                                                                [](char c) { return startsCharacter(static_cast<unsigned char>(c)); })));
    return t;
}

Token Lexer::readVariable(std::size_t begin)
{
    advance();
    std::string name;
    if (pos_ < s_.size() && s_[pos_] == '{') {
        // ${a.b}, and nested names such as ${_${FOAM_EXECUTABLE}}.
        advance();
        int depth = 1;
        while (pos_ < s_.size() && s_[pos_] != '\n' && s_[pos_] != ';') {
            if (s_[pos_] == '{') ++depth;
            if (s_[pos_] == '}' && --depth == 0) break;
            name += s_[pos_];
            advance();
        }
        if (pos_ >= s_.size() || s_[pos_] != '}') fail("unterminated ${...}", tokLine_, tokCol_);
        advance();
    } else {
        while (pos_ < s_.size() && isWordChar(s_[pos_]) && s_[pos_] != '(' && s_[pos_] != ')') {
            name += s_[pos_];
            advance();
        }
    }
    if (name.empty()) fail("'$' must be followed by a variable name", tokLine_, tokCol_);
    Token t = make(Token::Kind::Variable, begin);
    t.text = std::move(name);
    return t;
}

Token Lexer::readDirective(std::size_t begin)
{
    advance();
    if (pos_ < s_.size() && s_[pos_] == '{') {
        advance();
        std::size_t close = s_.find("#}", pos_);
        if (close == std::string::npos) fail("unterminated #{ code block (missing #})", tokLine_, tokCol_);
        std::string body = s_.substr(pos_, close - pos_);
        while (pos_ < close + 2) advance();
        Token t = make(Token::Kind::Verbatim, begin);
        t.text = std::move(body);
        return t;
    }
    std::string name;
    while (pos_ < s_.size() && std::isalnum(static_cast<unsigned char>(s_[pos_]))) {
        name += s_[pos_];
        advance();
    }
    if (name.empty()) fail("'#' must start a directive such as #include", tokLine_, tokCol_);
    Token t = make(Token::Kind::Directive, begin);
    t.text = std::move(name);
    return t;
}

Token Lexer::readDimensions(std::size_t begin)
{
    advance();
    std::string body;
    while (pos_ < s_.size() && s_[pos_] != ']') {
        if (s_[pos_] == '\n' || s_[pos_] == ';') fail("unterminated dimension set (missing ']')", tokLine_, tokCol_);
        body += s_[pos_];
        advance();
    }
    if (pos_ >= s_.size()) fail("unterminated dimension set (missing ']')", tokLine_, tokCol_);
    advance();
    Token t = make(Token::Kind::Dimensions, begin);
    // Normalise spacing so the set prints as OpenFOAM writes it.
    std::istringstream is(body);
    std::string w, norm;
    while (is >> w) norm += (norm.empty() ? "" : " ") + w;
    t.text = norm;
    return t;
}

} // namespace mps
