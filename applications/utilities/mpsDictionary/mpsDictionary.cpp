// mpsDictionary: print, edit in place and expand OpenFOAM-syntax dictionaries,
// after OpenFOAM's foamDictionary.

#include "caseIO/ArgList.hpp"
#include "caseIO/TimeFolders.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/DictionaryEdit.hpp"
#include "dictionary/DictionaryParser.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

using namespace mps;

namespace {

// "a=1, b.c=(1 2 3)" -> {{"a","1"},{"b.c","(1 2 3)"}}; commas inside (), {} or "" stay.
std::vector<std::pair<std::string, std::string>> parseAssignments(const std::string& s)
{
    std::vector<std::pair<std::string, std::string>> out;
    std::string cur;
    int depth = 0;
    auto flush = [&]() {
        std::size_t eq = cur.find('=');
        if (eq == std::string::npos)
            throw FoamError("-set expects KEY=VALUE, got '" + cur + "'");
        auto trim = [](std::string t) {
            std::size_t b = t.find_first_not_of(" \t"), e = t.find_last_not_of(" \t");
            return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
        };
        out.emplace_back(trim(cur.substr(0, eq)), trim(cur.substr(eq + 1)));
        cur.clear();
    };
    bool quoted = false;
    for (char c : s) {
        if (c == '"' && (cur.empty() || cur.back() != '\\')) quoted = !quoted;
        if (!quoted && (c == '(' || c == '{')) ++depth;
        if (!quoted && (c == ')' || c == '}')) --depth;
        if (c == ',' && depth == 0 && !quoted) {
            flush();
            continue;
        }
        cur += c;
    }
    if (!cur.empty()) flush();
    if (out.empty()) throw FoamError("-set expects KEY=VALUE[, KEY=VALUE ...], got '" + s + "'");
    return out;
}

void printEntry(const Entry& e, bool valueOnly)
{
    if (e.isDict()) {
        if (!valueOnly) std::cout << e.keyword() << '\n';
        std::cout << "{\n";
        e.dict().write(std::cout, 1);
        std::cout << "}\n";
    } else if (valueOnly) {
        std::cout << joinTokens(e.tokens()) << '\n';
    } else {
        std::cout << e.keyword() << ' ' << joinTokens(e.tokens()) << ";\n";
    }
}

// One action per run: an option that would be ignored is an error, not a surprise.
void checkOptionCombination(const ArgList& args)
{
    std::vector<std::string> actions;
    if (args.found("set") || args.found("add")) actions.push_back(args.found("set") ? "-set" : "-add");
    for (const char* opt : {"remove", "expand", "keywords", "entry"})
        if (args.found(opt)) actions.push_back(std::string("-") + opt);
    bool entryKeywords = actions.size() == 2 && args.found("entry") && args.found("keywords");
    if (actions.size() > 1 && !entryKeywords) {
        std::string list;
        for (const auto& a : actions) list += (list.empty() ? "" : " and ") + a;
        throw FoamError("Options " + list + " cannot be combined: each run does one of -set/-add, -remove, "
                        "-expand, -entry (optionally with -keywords or -value) or -keywords.\n"
                        "  Run mpsDictionary once for each.");
    }
    if (args.found("value") && (!args.found("entry") || args.found("keywords")))
        throw FoamError("Option -value prints the value of an -entry: use it as -entry KEY -value "
                        "(and not with -keywords)");
}

// The dictionary file: a relative path is relative to the case directory
// (-case DIR), as foamDictionary has it.
std::string dictionaryPath(const ArgList& args)
{
    const std::string& file = args.args()[0];
    if (!args.found("case") || file.empty() || file[0] == '/') return file;
    return (std::filesystem::path(args.caseDir()) / file).lexically_normal().string();
}

int run(int argc, char** argv)
{
    ArgList args(argc, argv,
                 {"mpsDictionary",
                  "Print, edit in place or expand an OpenFOAM-syntax dictionary.\n"
                  "Keys are scoped with '.' or '/': -entry solvers.p.tolerance",
                  {{"entry", "key", "Print the entry (or, with -keywords, the keywords of that dictionary)"},
                   {"value", "", "With -entry, print only the value"},
                   {"keywords", "", "List the keywords of the dictionary (or of -entry)"},
                   {"set", "key=value,...", "Set entries in place, keeping comments and layout"},
                   {"add", "key=value,...", "Same as -set (creates missing entries)"},
                   {"remove", "key", "Remove an entry in place"},
                   {"expand", "", "Print the dictionary with #include and $variables expanded"}},
                  {},
                  {"dictionary"}});
    checkOptionCombination(args);
    const std::string file = dictionaryPath(args);

    if (args.found("set") || args.found("add")) {
        auto src = DictionaryParser::loadFile(file, file);
        std::string text = src->text;
        for (const char* opt : {"set", "add"})
            if (args.found(opt))
                for (const auto& [k, v] : parseAssignments(args.option(opt))) text = setEntryText(text, file, k, v);
        writeFileAtomically(file, text);
        return 0;
    }
    if (args.found("remove")) {
        auto src = DictionaryParser::loadFile(file, file);
        writeFileAtomically(file, removeEntryText(src->text, file, args.option("remove")));
        return 0;
    }

    Dictionary dict = Dictionary::readFile(file, file);
    if (args.found("expand")) {
        dict.write(std::cout);
        return 0;
    }
    if (args.found("entry")) {
        const std::string key = args.option("entry");
        const Entry* e = dict.findScoped(key, false);
        if (!e) throw FoamError("Cannot find entry '" + key + "' in " + file);
        if (args.found("keywords")) {
            if (!e->isDict()) throw FoamError("Entry '" + key + "' in " + file + " is not a dictionary");
            for (const auto& k : e->dict().keys()) std::cout << k << '\n';
        } else {
            printEntry(*e, args.found("value"));
        }
        return 0;
    }
    if (args.found("keywords")) {
        for (const auto& k : dict.keys()) std::cout << k << '\n';
        return 0;
    }
    dict.write(std::cout);
    return 0;
}

} // namespace

int main(int argc, char** argv) { return runGuarded(run, argc, argv); }
