#pragma once
// Run-time selection tables, OpenFOAM style: each model family owns a table of
// named constructors; each model adds itself from its own source file, so no
// central switch lists the models.
//
//   class FreeSurfaceModel {
//   public:
//       using Table = RunTimeSelectionTable<FreeSurfaceModel, const Dictionary&, const MpsContext&>;
//       static constexpr const char* typeKeyword = "freeSurfaceModel";
//   };
//   MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(FreeSurfaceModel, SurfaceVector, surfaceVector)
//
// and a user selects it with "freeSurfaceModel surfaceVector;" plus an optional
// "surfaceVectorCoeffs { ... }" sub-dictionary.

#include "../dictionary/Dictionary.hpp"

#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>

namespace mps {

template<class Base, class... Args>
class RunTimeSelectionTable {
public:
    using Creator = std::function<std::unique_ptr<Base>(Args...)>;

    static bool add(const std::string& name, Creator creator)
    {
        table()[name] = std::move(creator);
        return true;
    }

    static std::vector<std::string> names()
    {
        std::vector<std::string> n;
        for (const auto& kv : table()) n.push_back(kv.first);
        return n;
    }

    static bool found(const std::string& name) { return table().count(name) != 0; }

    // Builds model `name`; on a miss the error lists the valid names (sorted, as
    // OpenFOAM prints them) and says where the name was read.
    static std::unique_ptr<Base> New(const std::string& family, const std::string& name,
                                     const std::string& where, Args... args)
    {
        auto it = table().find(name);
        if (it == table().end()) {
            std::ostringstream os;
            os << "Unknown " << family << " type '" << name << "'";
            if (!where.empty()) os << "\n  at " << where;
            os << "\n\nValid " << family << " types are:\n" << table().size() << "\n(\n";
            for (const auto& kv : table()) os << "    " << kv.first << '\n';
            os << ")";
            throw FoamError(os.str());
        }
        return it->second(std::forward<Args>(args)...);
    }

private:
    static std::map<std::string, Creator>& table()
    {
        static std::map<std::string, Creator> t;
        return t;
    }
};

// Selects a model from `dict`: reads the model name from `keyword` (or `def`
// when absent and def is not empty) and passes `<name>Coeffs` (empty if
// absent) as the model's own dictionary.
template<class Base, class... Args>
std::unique_ptr<Base> selectModel(const Dictionary& dict, const std::string& keyword, const std::string& def,
                                  Args&&... args)
{
    std::string name = def.empty() ? dict.get<std::string>(keyword) : dict.getOrDefault<std::string>(keyword, def);
    const Entry* e = dict.find(keyword);
    std::string where = e ? e->where() : "default of " + dict.name() + "." + keyword;
    const Dictionary& coeffs = dict.optionalSubDict(name + "Coeffs");
    return Base::Table::New(keyword, name, where, coeffs, std::forward<Args>(args)...);
}

} // namespace mps

#define MPS_RTS_CAT2(a, b) a##b
#define MPS_RTS_CAT(a, b) MPS_RTS_CAT2(a, b)

// Registers `Model` under `name` in `Base`'s table; the model's constructor
// takes the table's argument list.
#define MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(Base, Model, name)                                      \
    namespace {                                                                                     \
    const bool MPS_RTS_CAT(registered_, Model) = Base::Table::add(                                  \
        #name, [](auto&&... args) -> std::unique_ptr<Base> {                                        \
            return std::make_unique<Model>(std::forward<decltype(args)>(args)...);                 \
        });                                                                                         \
    }
