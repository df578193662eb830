#pragma once
// PPE source term, run-time selected by `ppeSourceModel` in system/mpsSchemes.
// Models fill b of the negated PPE, -∇²p = b, for the unknown rows, from
// n* and the intermediate velocities u* (each model its own discretisation).

#include "mpsFields/MpsFields.hpp"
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

    virtual void source(const MpsFields& f, double dt, double rho, std::vector<double>& b) const = 0;
    virtual std::string describe() const = 0;
    // Whether the pressure answers a velocity divergence (scales as 1/Δt), so
    // that a shorter step shortens the correction's move and maxAccelerationCo
    // applies. A pure number-density source scales as 1/Δt²: its move per
    // step is fixed by the compression, and a shorter step only turns that
    // move into a faster velocity (the traditional roof slam at 2 m/s: 2.2
    // m/s without the limit, 5.6 with it; docs/stability.md).
    virtual bool divergenceDriven() const { return true; }
};

} // namespace mps
