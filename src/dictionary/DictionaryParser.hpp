#pragma once

#include "Dictionary.hpp"
#include "Lexer.hpp"

namespace mps {

// Builds a Dictionary from text: entries, sub-dictionaries, #include,
// #remove and $variable expansion in the scope being built (as OpenFOAM does,
// a variable must be defined before it is used).
class DictionaryParser {
public:
    static std::shared_ptr<const SourceFile> loadFile(const std::string& path, const std::string& displayName);
    static void parseInto(Dictionary& dict, std::shared_ptr<const SourceFile> file, int includeDepth = 0);

private:
    DictionaryParser(Dictionary& top, std::shared_ptr<const SourceFile> file, int includeDepth);
    void parseBody(Dictionary& dict, bool braced);
    void parseEntry(Dictionary& dict, Token keyword);
    void readValueTokens(Dictionary& scope, TokenList& out, const Token& keyword, std::size_t& lastEnd);
    void directive(Dictionary& dict, const Token& tok);
    void include(Dictionary& dict, const Token& tok, bool optional);
    void mergeVariable(Dictionary& dict, const Token& var);
    const Entry& lookupVariable(const Dictionary& scope, const Token& var) const;
    std::string expandPath(const std::string& raw, const Token& at) const;

    Lexer lex_;
    std::shared_ptr<const SourceFile> file_;
    int includeDepth_;
};

} // namespace mps
