#include "Dictionary.hpp"
#include "DictionaryParser.hpp"

#include "InputLimits.hpp"

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <sstream>

namespace mps {

// ---- Entry -----------------------------------------------------------------

namespace {

// The pattern as an error message quotes it: long ones are cut.
std::string shownPattern(const std::string& p)
{
    return p.size() <= 60 ? p : p.substr(0, 60) + "...";
}

// A counted repetition "{n}", "{n,}" or "{n,m}" at p[i]: how many copies of
// its atom the compiler makes. Moves i to the closing '}'.
std::size_t repetitionCopies(const std::string& p, std::size_t& i)
{
    std::size_t copies = 0, cap = limits::maxPatternStates + 1;
    auto number = [&]() {
        std::size_t n = 0;
        while (i < p.size() && std::isdigit(static_cast<unsigned char>(p[i])))
            n = std::min(cap, n * 10 + static_cast<std::size_t>(p[i++] - '0'));
        return n;
    };
    ++i;
    copies = number();
    if (i < p.size() && p[i] == ',') {
        ++i;
        copies = std::max(copies + 1, number());
    }
    return std::max<std::size_t>(copies, 1);
}

// Index of the ']' closing the bracket expression opened at p[i] ("[]a]",
// "[^]a]" and "[[:alpha:]]" included); p.size() when unterminated.
std::size_t bracketEnd(const std::string& p, std::size_t i)
{
    std::size_t j = i + 1;
    if (j < p.size() && p[j] == '^') ++j;
    if (j < p.size() && p[j] == ']') ++j;
    while (j < p.size() && p[j] != ']') {
        if (p[j] == '[' && j + 1 < p.size() && (p[j + 1] == ':' || p[j + 1] == '.' || p[j + 1] == '=')) {
            std::size_t close = p.find(std::string(1, p[j + 1]) + "]", j + 2);
            j = close == std::string::npos ? p.size() : close + 2;
        } else {
            ++j;
        }
    }
    return j;
}

} // namespace

std::string patternComplexity(const std::string& pattern)
{
    // std::regex compiles recursively (one level per group and per term) and
    // copies the atom of every counted repetition: bound all three.
    using namespace limits;
    if (pattern.size() > maxPatternLength)
        return "it is " + std::to_string(pattern.size()) + " characters long (the limit is " +
               std::to_string(maxPatternLength) + ")";
    std::vector<std::size_t> outer;  // states before each open group
    std::size_t states = 0, last = 1;  // so far; of the last atom
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        char c = pattern[i];
        if (c == '(') {
            outer.push_back(states);
            states = 0;
            if (outer.size() > static_cast<std::size_t>(maxPatternNesting))
                return "its groups are nested more than " + std::to_string(maxPatternNesting) + " deep";
            continue;
        }
        if (c == ')' && !outer.empty()) {
            last = states + 1;
            states = outer.back() + last;
            outer.pop_back();
        } else if (c == '{') {
            std::size_t copies = repetitionCopies(pattern, i);
            states += last * (copies - 1);
            last *= copies;
        } else if (c == '*' || c == '+' || c == '?' || c == '|') {
            ++states;
        } else {
            if (c == '\\') ++i;
            if (c == '[') i = bracketEnd(pattern, i);
            ++states;
            last = 1;
        }
        if (states > maxPatternStates || last > maxPatternStates)
            return "it expands to more than " + std::to_string(maxPatternStates) +
                   " states (counted repetitions such as {100} multiply)";
    }
    return "";
}

std::regex keywordRegex(const std::string& pattern)
{
    if (std::string why = patternComplexity(pattern); !why.empty())
        throw std::length_error("the pattern is too complex: " + why);
    bool icase = pattern.compare(0, 4, "(?i)") == 0;
    auto flags = std::regex::extended;
    if (icase) flags |= std::regex::icase;
#ifdef __GLIBCXX__
    // libstdc++'s breadth-first matcher: no backtracking, so "(a*)*b" cannot
    // take exponential time, and no recursion per character of the key.
    flags |= std::regex_constants::__polynomial;
#endif
    return std::regex(icase ? pattern.substr(4) : pattern, flags);
}

Entry::Entry(Token keyword, bool pattern) : keyword_(std::move(keyword)), pattern_(pattern)
{
    if (pattern_) {
        try {
            regex_ = keywordRegex(keyword_.text);
        } catch (const std::length_error& err) {
            throw FoamError("Regular-expression keyword \"" + shownPattern(keyword_.text) + "\" refused: " +
                            err.what() + "\n  at " + keyword_.where() +
                            "\n  Simplify the pattern, or write the keywords it stands for one by one.");
        } catch (const std::regex_error& err) {
            throw FoamError("Invalid regular-expression keyword \"" + shownPattern(keyword_.text) + "\": " +
                            err.what() + "\n  at " + keyword_.where());
        }
    }
}

bool Entry::matches(const std::string& key) const
{
    return pattern_ ? std::regex_match(key, regex_) : key == keyword_.text;
}

void Entry::replaceValue(Entry&& e)
{
    keyword_ = std::move(e.keyword_);
    regex_ = std::move(e.regex_);
    dict_ = std::move(e.dict_);
    tokens_ = std::move(e.tokens_);
    valueBegin_ = e.valueBegin_;
    valueEnd_ = e.valueEnd_;
    entryEnd_ = e.entryEnd_;
}

std::string Entry::path() const
{
    return owner_ ? owner_->name() + "." + keyword() : keyword();
}

std::unique_ptr<Entry> Entry::clone(const Dictionary* parent) const
{
    auto e = std::make_unique<Entry>(keyword_, pattern_);
    e->owner_ = parent;
    e->tokens_ = tokens_;
    if (dict_) e->dict_ = dict_->clone((parent ? parent->name() + "." : "") + keyword(), parent);
    e->valueBegin_ = valueBegin_;
    e->valueEnd_ = valueEnd_;
    e->entryEnd_ = entryEnd_;
    return e;
}

// ---- Dictionary ------------------------------------------------------------

Dictionary::Dictionary(std::string name, const Dictionary* parent) : name_(std::move(name)), parent_(parent) {}

Dictionary::Dictionary(Dictionary&& o) noexcept
    : name_(std::move(o.name_)), parent_(o.parent_), entries_(std::move(o.entries_)),
      index_(std::move(o.index_)), patterns_(std::move(o.patterns_)), source_(std::move(o.source_)), line_(o.line_), closeBrace_(o.closeBrace_),
      absentSubDicts_(std::move(o.absentSubDicts_))
{
    reparentChildren();
}

Dictionary& Dictionary::operator=(Dictionary&& o) noexcept
{
    name_ = std::move(o.name_);
    parent_ = o.parent_;
    entries_ = std::move(o.entries_);
    index_ = std::move(o.index_);
    patterns_ = std::move(o.patterns_);
    source_ = std::move(o.source_);
    line_ = o.line_;
    closeBrace_ = o.closeBrace_;
    absentSubDicts_ = std::move(o.absentSubDicts_);
    reparentChildren();
    return *this;
}

void Dictionary::reparentChildren()
{
    for (auto& d : absentSubDicts_) d->parent_ = this;
    for (auto& e : entries_) {
        e->owner_ = this;
        if (e->dict_) e->dict_->parent_ = this;
    }
}

Dictionary Dictionary::readFile(const std::string& path, const std::string& displayName)
{
    auto file = DictionaryParser::loadFile(path, displayName);
    Dictionary d(file->name);
    DictionaryParser::parseInto(d, file);
    return d;
}

Dictionary Dictionary::readString(const std::string& text, const std::string& displayName)
{
    auto file = std::make_shared<SourceFile>();
    file->name = displayName;
    file->text = text;
    Dictionary d(displayName);
    DictionaryParser::parseInto(d, file);
    return d;
}

const Dictionary& Dictionary::topDict() const
{
    const Dictionary* d = this;
    while (d->parent_) d = d->parent_;
    return *d;
}

const Entry* Dictionary::find(const std::string& key) const
{
    // Literal keyword first, patterns included (OpenFOAM's hashed lookup), so
    // "div(phi,U)" finds a quoted "div(phi,U)" that as a regex would not match it.
    if (auto it = index_.find(key); it != index_.end()) return it->second.front();
    for (auto it = patterns_.rbegin(); it != patterns_.rend(); ++it)
        if ((*it)->matches(key)) return *it;
    return nullptr;
}

Entry* Dictionary::find(const std::string& key)
{
    return const_cast<Entry*>(static_cast<const Dictionary*>(this)->find(key));
}

const Entry* Dictionary::findScoped(const std::string& key, bool recursive) const
{
    if (key.empty()) return nullptr;
    auto findUp = [](const Dictionary* d, const std::string& k) -> const Entry* {
        for (; d; d = d->parent_)
            if (const Entry* e = d->find(k)) return e;
        return nullptr;
    };
    if (const Entry* e = recursive ? findUp(this, key) : find(key)) return e;

    const Dictionary* d = this;
    std::string rest = key;
    if (rest[0] == ':' || rest[0] == '/') {
        d = &topDict();
        rest.erase(0, 1);
        recursive = false;
    } else if (rest[0] == '.' && rest.find('/') == std::string::npos) {
        std::size_t dots = rest.find_first_not_of('.');
        if (dots == std::string::npos) return nullptr;
        for (std::size_t up = 1; up < dots; ++up) {
            d = d->parent_;
            if (!d) return nullptr;
        }
        rest.erase(0, dots);
        recursive = false;
    }
    char sep = rest.find('/') != std::string::npos ? '/' : '.';
    std::vector<std::string> parts;
    std::stringstream ss(rest);
    for (std::string p; std::getline(ss, p, sep);) parts.push_back(p);

    bool first = true;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string& part = parts[i];
        if (part == "..") {
            d = d->parent_;
            if (!d) return nullptr;
            first = false;
            continue;
        }
        if (part == "." || part.empty()) continue;
        const Entry* e = (first && recursive) ? findUp(d, part) : d->find(part);
        first = false;
        if (!e) return nullptr;
        if (i + 1 == parts.size()) return e;
        if (!e->isDict()) return nullptr;
        d = &e->dict();
    }
    return nullptr;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = find(key);
    return e && e->isDict();
}

const Entry& Dictionary::entry(const std::string& key) const
{
    const Entry* e = find(key);
    if (!e) failMissing(key);
    return *e;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.isDict())
        throw FoamError("Entry '" + e.path() + "' is not a dictionary: write it as '" + key +
                        " { ... }'\n  at " + e.where());
    return e.dict();
}

const Dictionary& Dictionary::optionalSubDict(const std::string& key) const
{
    const Entry* e = find(key);
    if (e) return subDict(key);
    // An empty dictionary named as if present: models read their defaults from it.
    std::string nm = name_ + "." + key;
    for (auto& d : absentSubDicts_)
        if (d->name_ == nm) return *d;
    absentSubDicts_.push_back(std::make_unique<Dictionary>(nm, this));
    absentSubDicts_.back()->source_ = source_;
    return *absentSubDicts_.back();
}

std::string Dictionary::getWordOf(const std::string& key, const std::vector<std::string>& valid,
                                  const std::string& def) const
{
    std::string v;
    if (!found(key) && !def.empty()) return def;
    v = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), v) != valid.end()) return v;
    std::string list;
    for (const auto& s : valid) list += " " + s;
    throw FoamError("Unknown value '" + v + "' for '" + entry(key).path() + "'. Valid values are: (" + list +
                    " )\n  at " + entry(key).where());
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    for (const auto& e : entries_) k.push_back(e->keyword());
    return k;
}

Entry& Dictionary::append(std::unique_ptr<Entry> e)
{
    e->owner_ = this;
    if (e->dict_) e->dict_->parent_ = this;
    Entry* p = e.get();
    entries_.push_back(std::move(e));
    index_[p->keyword()].push_back(p);
    if (p->isPattern()) patterns_.push_back(p);
    return *p;
}

void Dictionary::unindex(const Entry* e)
{
    auto it = index_.find(e->keyword());
    auto& same = it->second;
    same.erase(std::find(same.begin(), same.end(), e));
    if (same.empty()) index_.erase(it);
    if (e->isPattern()) patterns_.erase(std::find(patterns_.begin(), patterns_.end(), e));
}

Entry& Dictionary::add(std::unique_ptr<Entry> e)
{
    Entry* old = nullptr;
    if (auto it = index_.find(e->keyword()); it != index_.end())
        for (Entry* same : it->second)
            if (same->isPattern() == e->isPattern()) old = same;
    if (!old) return append(std::move(e));
    if (old->isDict() && e->isDict()) {
        for (auto& sub : e->dict_->entries_) old->dict_->add(std::move(sub));
        old->dict_->closeBrace_ = e->dict_->closeBrace_;
        return *old;
    }
    old->replaceValue(std::move(*e));
    if (old->dict_) old->dict_->parent_ = this;
    return *old;
}

void Dictionary::set(const std::string& key, const std::string& valueText)
{
    std::size_t dot = key.find('.');
    if (dot != std::string::npos) {
        std::string head = key.substr(0, dot);
        Entry* e = find(head);
        if (!e || !e->isDict()) {
            Token kw;
            kw.kind = Token::Kind::Word;
            kw.text = head;
            auto ne = std::make_unique<Entry>(kw, false);
            ne->dict_ = std::make_unique<Dictionary>(name_ + "." + head, this);
            e = &add(std::move(ne));
        }
        e->dict().set(key.substr(dot + 1), valueText);
        return;
    }
    Dictionary tmp = readString(key + " " + valueText + ";", name_ + "." + key);
    for (auto& ne : tmp.entries_) add(std::move(ne));
}

bool Dictionary::remove(const std::string& key)
{
    auto it = index_.find(key);
    if (it == index_.end()) return false;
    const Entry* e = it->second.front();
    unindex(e);
    entries_.erase(std::find_if(entries_.begin(), entries_.end(), [&](const auto& p) { return p.get() == e; }));
    return true;
}

std::size_t Dictionary::removeMatching(const std::regex& re)
{
    std::size_t before = entries_.size();
    auto gone = std::stable_partition(entries_.begin(), entries_.end(),
                                      [&](const auto& e) { return !std::regex_match(e->keyword(), re); });
    for (auto it = gone; it != entries_.end(); ++it) unindex(it->get());
    entries_.erase(gone, entries_.end());
    return before - entries_.size();
}

void Dictionary::write(std::ostream& os, int indent) const
{
    std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    for (const auto& e : entries_) {
        // Quoted keywords stay quoted (and escaped) so that they read back the same.
        std::string kw = e->keywordToken().str();
        if (e->isDict()) {
            os << pad << kw << '\n' << pad << "{\n";
            e->dict().write(os, indent + 1);
            os << pad << "}\n";
        } else {
            os << pad << kw;
            if (!e->tokens().empty()) {
                int width = std::max<int>(static_cast<int>(kw.size()) + 1, 16);
                os << std::string(static_cast<std::size_t>(width) - kw.size(), ' ') << joinTokens(e->tokens());
            }
            os << ";\n";
        }
    }
}

std::string Dictionary::str() const
{
    std::ostringstream os;
    write(os);
    return os.str();
}

void Dictionary::failMissing(const std::string& key) const
{
    std::ostringstream os;
    os << "Keyword '" << key << "' is undefined in dictionary '" << name_ << "'";
    if (source_) os << "\n  file: " << source_->name;
    if (line_ > 0) os << " (dictionary starting at line " << line_ << ")";
    os << "\n  Add an entry: " << key << " <value>;";
    throw FoamError(os.str());
}

void Dictionary::failValue(const std::string& key, const std::string& requirement) const
{
    const Entry& e = entry(key);
    throw FoamError("Invalid value '" + joinTokens(e.tokens()) + "' for '" + e.path() + "': " + requirement +
                    "\n  at " + e.where());
}

std::unique_ptr<Dictionary> Dictionary::clone(const std::string& name, const Dictionary* parent) const
{
    auto d = std::make_unique<Dictionary>(name, parent);
    d->source_ = source_;
    d->line_ = line_;
    d->closeBrace_ = closeBrace_;
    for (const auto& e : entries_) d->append(e->clone(d.get()));
    return d;
}

// ---- TokenReader -----------------------------------------------------------

TokenReader::TokenReader(const TokenList& tokens, const Entry& entry) : tokens_(tokens), entry_(entry) {}

const Token& TokenReader::peek() const
{
    static const Token end;
    return pos_ < tokens_.size() ? tokens_[pos_] : end;
}

const Token& TokenReader::next()
{
    const Token& t = peek();
    if (pos_ < tokens_.size()) ++pos_;
    return t;
}

void TokenReader::skipDimensions()
{
    if (tokens_.size() >= 2 && tokens_[0].kind == Token::Kind::Word && tokens_[1].kind == Token::Kind::Dimensions)
        pos_ = 2;
    else if (!tokens_.empty() && tokens_[0].kind == Token::Kind::Dimensions)
        pos_ = 1;
}

void TokenReader::fail(const std::string& expected) const
{
    const Token& t = peek();
    std::string found = t.kind == Token::Kind::End ? "end of entry" : t.describe();
    std::string where = t.kind == Token::Kind::End ? entry_.where() : t.where();
    throw FoamError("Wrong type for entry '" + entry_.path() + "': expected " + expected + ", found " + found +
                    "\n  at " + where);
}

void TokenReader::expectEnd() const
{
    if (!atEnd()) fail("end of entry (one value)");
}

void TokenReader::expectPunct(char c)
{
    if (!peek().isPunct(c)) fail(std::string("'") + c + "'");
    next();
}

void readValue(TokenReader& r, double& v)
{
    if (r.peek().kind != Token::Kind::Number) r.fail("a number");
    v = r.next().number;
}

namespace {
// An integer token within [lo, hi]; the message says which range.
long integerIn(TokenReader& r, double lo, double hi, const char* what)
{
    const Token& t = r.peek();
    if (t.kind != Token::Kind::Number || !t.integer) r.fail("an integer");
    if (!(t.number >= lo && t.number <= hi)) r.fail(what);
    return static_cast<long>(r.next().number);
}
} // namespace

void readValue(TokenReader& r, long& v)
{
    // 2^63 is the first double beyond long's range.
    v = integerIn(r, -9223372036854775808.0, 9223372036854774784.0, "an integer (64-bit)");
}

void readValue(TokenReader& r, int& v)
{
    v = static_cast<int>(integerIn(r, -2147483648.0, 2147483647.0, "an integer (32-bit)"));
}

void readValue(TokenReader& r, bool& v)
{
    const Token& t = r.peek();
    if (t.kind == Token::Kind::Word) {
        const std::string& w = t.text;
        if (w == "on" || w == "yes" || w == "true" || w == "y") { v = true; r.next(); return; }
        if (w == "off" || w == "no" || w == "false" || w == "n" || w == "none") { v = false; r.next(); return; }
    } else if (t.kind == Token::Kind::Number && t.integer && (t.number == 0 || t.number == 1)) {
        v = t.number == 1;
        r.next();
        return;
    }
    r.fail("a switch (on/off, yes/no, true/false)");
}

void readValue(TokenReader& r, std::string& v)
{
    const Token& t = r.peek();
    if (t.kind != Token::Kind::Word && t.kind != Token::Kind::String) r.fail("a word");
    v = r.next().text;
}

void readValue(TokenReader& r, Vector& v)
{
    r.expectPunct('(');
    readValue(r, v.x);
    readValue(r, v.y);
    readValue(r, v.z);
    r.expectPunct(')');
}

} // namespace mps
