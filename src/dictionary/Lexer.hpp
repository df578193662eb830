#pragma once

#include "Token.hpp"

namespace mps {

// Splits OpenFOAM dictionary text into tokens. Word rules follow OpenFOAM's
// ISstream: a word may contain balanced parentheses and commas ("div(phi,U)").
class Lexer {
public:
    explicit Lexer(std::shared_ptr<const SourceFile> file);

    Token next();
    const Token& peek();

private:
    Token make(Token::Kind kind, std::size_t begin) const;
    void skipSpaceAndComments();
    Token readString(std::size_t begin);
    Token readWord(std::size_t begin);
    Token readVariable(std::size_t begin);
    Token readDirective(std::size_t begin);
    Token readDimensions(std::size_t begin);
    void advance();
    [[noreturn]] void fail(const std::string& what, int line, int col) const;

    std::shared_ptr<const SourceFile> file_;
    const std::string& s_;
    std::size_t pos_ = 0;
    int line_ = 1, col_ = 1;
    int tokLine_ = 1, tokCol_ = 1;
    bool havePeek_ = false;
    Token peeked_;
};

} // namespace mps
