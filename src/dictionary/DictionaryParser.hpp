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
    // What one read may still do, shared with the parsers of its #include files.
    struct Budget {
        std::size_t expandedTokens = 0;  // copied by $variable expansion
        int includes = 0;
    };
    // Names being expanded (to report a cycle as a -> b -> a) and substitutions made.
    struct Expansion {
        std::vector<std::string> chain;
        std::size_t steps = 0;
    };
    DictionaryParser(std::shared_ptr<const SourceFile> file, int includeDepth, std::string caseDir,
                     std::shared_ptr<Budget> budget);
    void parseBody(Dictionary& dict, bool braced);
    void parseEntry(Dictionary& dict, Token keyword);
    void readValueTokens(Dictionary& scope, TokenList& out, const Token& keyword, std::size_t& lastEnd);
    // Appends the tokens of an #include inside a value ("value #include \"list\";").
    void includeInValue(Dictionary& scope, TokenList& out, const Token& tok);
    // topLevel: the token is outside any bracket of the value.
    void appendValueToken(Dictionary& scope, TokenList& out, Token t, bool wholeValue, bool topLevel);
    // Counts what a $variable copies against the read's budget, and checks
    // that the copy would not nest deeper than allowed at depth.
    void chargeCopy(const Dictionary& copied, int depth, const Token& at);
    void chargeTokens(std::size_t n, const Token& at);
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
    Resolved lookup(const Dictionary& scope, const std::string& name, const Token& at) const;
    std::string expandName(const Dictionary& scope, const std::string& raw, const Token& at, Expansion& ex) const;
    // The text a variable stands for inside a name, itself expanded.
    std::string nameValue(const Dictionary& scope, const std::string& name, const Token& at, Expansion& ex) const;
    std::string expandPath(const Dictionary& scope, const std::string& raw, const Token& at) const;

    Lexer lex_;
    std::shared_ptr<const SourceFile> file_;
    int includeDepth_;
    std::string caseDir_;  // what $FOAM_CASE and <case> stand for
    std::shared_ptr<Budget> budget_;
    struct Open {
        Token token;
        char close;
    };
};

} // namespace mps
