#pragma once
// Lexical tokens of the OpenFOAM dictionary language.

#include <memory>
#include <string>
#include <vector>

namespace mps {

// The text of one input file, kept alive by every token read from it so that
// errors found long after parsing can still quote the offending line.
struct SourceFile {
    std::string name;   // as errors call it, e.g. "system/controlDict"
    std::string text;
    std::string path;   // where it was read from ("" for text not read from a file);
                        // #include paths are relative to this
};

struct Token {
    enum class Kind { Word, String, Number, Punct, Variable, Directive, Dimensions, Verbatim, End };

    Kind kind = Kind::End;
    std::string text;       // word, string contents, variable name, directive name, raw number text
    double number = 0;
    bool integer = false;
    char punct = 0;         // ; { } ( ) 
    int line = 0, col = 0;
    std::size_t begin = 0, end = 0;   // byte offsets in the source
    std::shared_ptr<const SourceFile> file;

    bool isPunct(char c) const { return kind == Kind::Punct && punct == c; }
    bool isWord() const { return kind == Kind::Word; }
    // Text as it would be written back into a dictionary.
    std::string str() const;
    // "file:line:col" and the quoted source line.
    std::string where() const;
    // Short human description: "word 'abc'", "number 3", "'('".
    std::string describe() const;
};

using TokenList = std::vector<Token>;

// Joins tokens the way OpenFOAM prints them: single spaces, none inside parentheses.
std::string joinTokens(const TokenList& tokens, std::size_t first = 0);

} // namespace mps
