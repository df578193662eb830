#pragma once
// PPE source term, run-time selected by `ppeSourceModel` in system/mpsSchemes.
// Models fill b of the negated PPE, -∇²p = b, for the unknown rows.

#include "mpsSolver/MpsFields.hpp"
#include "runTimeSelection/RunTimeSelection.hpp"

namespace mps {

class PpeSourceModel {
public:
    using Table = RunTimeSelectionTable<PpeSourceModel, const Dictionary&, const MpsParameters&>;
    virtual ~PpeSourceModel() = default;

    static std::unique_ptr<PpeSourceModel> New(const Dictionary& schemes, const MpsParameters& params)
    {
        return selectModel<PpeSourceModel>(schemes, "ppeSourceModel", "mixed", params);
    }

    // Whether the solver must compute ∇·u* for this model.
    virtual bool needsDivergence() const = 0;
    virtual void source(const MpsFields& f, double dt, double rho, std::vector<double>& b) const = 0;
    virtual std::string describe() const = 0;
};

} // namespace mps
