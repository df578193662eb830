#pragma once
// An OpenFOAM-syntax dictionary: ordered entries, each either a sub-dictionary
// or a token stream read on demand as the type the caller asks for.

#include "FoamError.hpp"
#include "InputLimits.hpp"
#include "Primitives.hpp"
#include "Token.hpp"

#include <functional>
#include <iosfwd>
#include <memory>
#include <regex>
#include <string>
#include <unordered_map>
#include <vector>

namespace mps {

class Dictionary;

// A keyword pattern as OpenFOAM compiles it: POSIX extended syntax, matched
// against the whole keyword; a leading "(?i)" makes it case-insensitive.
// Matching never backtracks (time grows with key length times pattern size),
// and patterns beyond limits::maxPattern* are refused before compiling.
// Throws std::regex_error when invalid, std::length_error when too complex.
std::regex keywordRegex(const std::string& pattern);

// Why a pattern is too complex to compile ("" when it is fine).
std::string patternComplexity(const std::string& pattern);

class Entry {
public:
    Entry(Token keyword, bool pattern);
    Entry(const Entry&) = delete;
    Entry& operator=(const Entry&) = delete;

    const std::string& keyword() const { return keyword_.text; }
    const Token& keywordToken() const { return keyword_; }
    bool isPattern() const { return pattern_; }
    bool matches(const std::string& key) const;

    bool isDict() const { return dict_ != nullptr; }
    const Dictionary& dict() const { return *dict_; }
    Dictionary& dict() { return *dict_; }
    const TokenList& tokens() const { return tokens_; }

    // Full dictionary path of this entry, e.g. "system/mpsSolution.solvers.p".
    std::string path() const;
    // Where the entry was written, for error messages.
    std::string where() const { return keyword_.where(); }

    template<class T> T get() const;

    std::unique_ptr<Entry> clone(const Dictionary* parent) const;

    // Byte offsets in the source file, for text-preserving edits.
    std::size_t valueBegin() const { return valueBegin_; }
    std::size_t valueEnd() const { return valueEnd_; }
    std::size_t entryEnd() const { return entryEnd_; }

private:
    friend class Dictionary;
    friend class DictionaryParser;
    // Takes over the value of e (same keyword), keeping this object's address.
    void replaceValue(Entry&& e);

    Token keyword_;
    bool pattern_;
    std::regex regex_;
    std::unique_ptr<Dictionary> dict_;
    TokenList tokens_;
    const Dictionary* owner_ = nullptr;
    // Byte span of the value in its file ("value" up to, not including, ';'),
    // and of the whole entry including ';' or '}', used by in-place editing.
    std::size_t valueBegin_ = 0, valueEnd_ = 0, entryEnd_ = 0;
};

class Dictionary {
public:
    explicit Dictionary(std::string name = "", const Dictionary* parent = nullptr);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(Dictionary&& other) noexcept;
    Dictionary(const Dictionary&) = delete;
    Dictionary& operator=(const Dictionary&) = delete;

    // Reads a file; displayName is what errors call it (defaults to the path).
    static Dictionary readFile(const std::string& path, const std::string& displayName = "");
    static Dictionary readString(const std::string& text, const std::string& displayName);

    const std::string& name() const { return name_; }
    const Dictionary* parent() const { return parent_; }
    const Dictionary& topDict() const;
    std::shared_ptr<const SourceFile> source() const { return source_; }

    // Exact keyword first, then regular-expression keywords, the last one first
    // (OpenFOAM's rule). Nullptr when absent.
    const Entry* find(const std::string& key) const;
    Entry* find(const std::string& key);
    // Variable-style lookup: "a.b", ":a.b" (from top), "..a" (parent), "a/b", "/a/b".
    const Entry* findScoped(const std::string& key, bool recursive = true) const;

    bool found(const std::string& key) const { return find(key) != nullptr; }
    bool isDict(const std::string& key) const;

    const Entry& entry(const std::string& key) const;  // error if missing
    const Dictionary& subDict(const std::string& key) const;
    // The sub-dictionary, or an empty one named as if present (optional Coeffs).
    const Dictionary& optionalSubDict(const std::string& key) const;

    template<class T> T get(const std::string& key) const { return entry(key).get<T>(); }
    template<class T> T getOrDefault(const std::string& key, const T& def) const
    {
        const Entry* e = find(key);
        return e ? e->get<T>() : def;
    }
    // A value that must satisfy a condition; the message says what is required.
    template<class T>
    T getChecked(const std::string& key, const std::function<bool(const T&)>& ok,
                 const std::string& requirement) const
    {
        T v = get<T>(key);
        if (!ok(v)) failValue(key, requirement);
        return v;
    }
    template<class T>
    T getCheckedOrDefault(const std::string& key, const T& def,
                          const std::function<bool(const T&)>& ok, const std::string& requirement) const
    {
        if (!found(key)) return def;
        return getChecked<T>(key, ok, requirement);
    }
    // One of a fixed set of words.
    std::string getWordOf(const std::string& key, const std::vector<std::string>& valid,
                          const std::string& def = "") const;

    std::vector<std::string> keys() const;
    const std::vector<std::unique_ptr<Entry>>& entries() const { return entries_; }
    bool empty() const { return entries_.empty(); }

    // Adds or replaces (OpenFOAM merge rules: dictionaries merge, values overwrite).
    Entry& add(std::unique_ptr<Entry> e);
    // Sets keyword to the tokens of valueText (parsed as dictionary input).
    void set(const std::string& key, const std::string& valueText);
    bool remove(const std::string& key);
    // Removes every entry whose keyword matches re; returns how many.
    std::size_t removeMatching(const std::regex& re);

    void write(std::ostream& os, int indent = 0) const;
    std::string str() const;

    [[noreturn]] void failMissing(const std::string& key) const;
    [[noreturn]] void failValue(const std::string& key, const std::string& requirement) const;

    std::unique_ptr<Dictionary> clone(const std::string& name, const Dictionary* parent) const;

    // Offset of the closing '}' in the source (npos for a file's top level).
    std::size_t closeBraceOffset() const { return closeBrace_; }

private:
    friend class DictionaryParser;
    friend class Entry;
    void reparentChildren();
    Entry& append(std::unique_ptr<Entry> e);
    void unindex(const Entry* e);

    std::string name_;
    const Dictionary* parent_;
    std::vector<std::unique_ptr<Entry>> entries_;
    // Lookup index over entries_, so that reading or adding an entry does not
    // scan the dictionary: keyword -> its entries in file order (a word and a
    // quoted pattern may share a keyword), and the pattern entries in file order.
    std::unordered_map<std::string, std::vector<Entry*>> index_;
    std::vector<Entry*> patterns_;
    std::shared_ptr<const SourceFile> source_;
    int line_ = 0;                   // line of '{' (0 for a file's top level)
    std::size_t closeBrace_ = std::string::npos;  // offset of '}' in source_ (npos at top level)
    // Empty stand-ins handed out by optionalSubDict, owned here so they live as long as this.
    mutable std::vector<std::unique_ptr<Dictionary>> absentSubDicts_;
};

// ---- value reading -------------------------------------------------------

// Walks an entry's tokens, converting them to the type asked for, with errors
// that name the entry and say what was expected.
class TokenReader {
public:
    TokenReader(const TokenList& tokens, const Entry& entry);
    const Token& peek() const;
    const Token& next();
    bool atEnd() const { return pos_ >= tokens_.size(); }
    void skipDimensions();  // "[0 2 -1 0 0 0 0]" or "name [..]" before a value
    void expectEnd() const;
    void expectPunct(char c);
    [[noreturn]] void fail(const std::string& expected) const;

private:
    const TokenList& tokens_;
    const Entry& entry_;
    std::size_t pos_ = 0;
};

void readValue(TokenReader& r, double& v);
void readValue(TokenReader& r, int& v);
void readValue(TokenReader& r, long& v);
void readValue(TokenReader& r, bool& v);
void readValue(TokenReader& r, std::string& v);
void readValue(TokenReader& r, Vector& v);

template<class T> void readValue(TokenReader& r, std::vector<T>& list)
{
    list.clear();
    const Token& first = r.peek();
    long count = -1;
    if (first.kind == Token::Kind::Number && first.integer) {
        readValue(r, count);
        if (count < 0) r.fail("a list size (not negative)");
        if (r.peek().isPunct('{')) {  // N{value}: uniform list
            if (count > limits::maxUniformListSize)
                r.fail("a uniform list of at most " + std::to_string(limits::maxUniformListSize) + " items");
            r.next();
            T v;
            readValue(r, v);
            r.expectPunct('}');
            list.assign(static_cast<std::size_t>(count), v);
            return;
        }
    }
    r.expectPunct('(');
    while (!r.peek().isPunct(')')) {
        if (r.atEnd()) r.fail("')' closing the list");
        T v;
        readValue(r, v);
        list.push_back(std::move(v));
    }
    r.next();
    if (count >= 0 && static_cast<long>(list.size()) != count)
        r.fail("a list of " + std::to_string(count) + " items (found " + std::to_string(list.size()) + ")");
}

template<class T> T Entry::get() const
{
    if (isDict())
        throw FoamError("Entry '" + path() + "' is a dictionary, but a value was expected\n  at " + where());
    TokenReader r(tokens_, *this);
    r.skipDimensions();
    T v;
    readValue(r, v);
    r.expectEnd();
    return v;
}

} // namespace mps
