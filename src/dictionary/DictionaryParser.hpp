#pragma once

#include "Dictionary.hpp"
#include "Lexer.hpp"

namespace mps {

// Builds a Dictionary from text: entries, sub-dictionaries, #include,
// #remove and $variable expansion in the scope being built (as OpenFOAM does,
// a variable must be defined before it is used). The parser is single-pass:
// every variable is resolved when it is read.
class DictionaryParser {
public:
    static std::shared_ptr<const SourceFile> loadFile(const std::string& path, const std::string& displayName);
    static void parseInto(Dictionary& dict, std::shared_ptr<const SourceFile> file, int includeDepth = 0);

private:
    DictionaryParser(Dictionary& top, std::shared_ptr<const SourceFile> file, int includeDepth,
                     std::string caseDir);
    void parseBody(Dictionary& dict, bool braced);
    void parseEntry(Dictionary& dict, Token keyword);
    void readValueTokens(Dictionary& scope, TokenList& out, const Token& keyword, std::size_t& lastEnd);
    // Appends the tokens of an #include inside a value ("value #include \"list\";").
    void includeInValue(Dictionary& scope, TokenList& out, const Token& tok);
    void appendValueToken(Dictionary& scope, TokenList& out, Token t, bool wholeValue);
    void directive(Dictionary& dict, const Token& tok);
    void include(Dictionary& dict, const Token& tok, bool optional);
    // The file named after an #include: empty when absent and optional.
    std::shared_ptr<const SourceFile> openInclude(const Dictionary& scope, const Token& tok, bool optional);
    void mergeVariable(Dictionary& dict, const Token& var);
    // A $variable: the entry it names, or (as in OpenFOAM) the tokens of an
    // environment variable of that name. Nested ${a${b}} names are expanded first.
    struct Resolved {
        const Entry* entry = nullptr;
        TokenList tokens;  // from the environment when entry is null
        std::string name;
    };
    Resolved resolveVariable(const Dictionary& scope, const Token& var) const;
    std::string expandName(const Dictionary& scope, const std::string& raw, const Token& at) const;
    std::string expandPath(const Dictionary& scope, const std::string& raw, const Token& at) const;

    Lexer lex_;
    std::shared_ptr<const SourceFile> file_;
    int includeDepth_;
    std::string caseDir_;  // what $FOAM_CASE and <case> stand for
    struct Open {
        Token token;
        char close;
    };
};

} // namespace mps
