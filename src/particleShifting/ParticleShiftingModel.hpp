#pragma once
// Particle shifting, run-time selected by `particleShiftingModel` in
// system/mpsSchemes (default none). After the pressure correction a model may
// move fluid particles a little, without changing their velocities, to undo
// the clustering the correction leaves: a pair pressed closer than the
// lattice (a roof impact) otherwise gets a pressure spike that throws one
// particle out of the flow (docs/stability.md).

#include "mpsFields/MpsFields.hpp"
#include "runTimeSelection/RunTimeSelection.hpp"

#include <string>
#include <vector>

namespace mps {

class ParticleShiftingModel {
public:
    using Table = RunTimeSelectionTable<ParticleShiftingModel, const Dictionary&, const MpsParameters&>;
    virtual ~ParticleShiftingModel() = default;

    static std::unique_ptr<ParticleShiftingModel> New(const Dictionary& schemes, const MpsParameters& params)
    {
        return selectModel<ParticleShiftingModel>(schemes, "particleShiftingModel", "none", params);
    }

    // False for `none`: the solver then skips the stage (it costs nothing).
    virtual bool active() const { return true; }
    // The shift (sx, sy) of every fluid row for a step of dt, from the
    // positions, velocities and free-surface flags of f.
    virtual void shift(const MpsFields& f, double dt, std::vector<double>& sx, std::vector<double>& sy) const = 0;
    virtual std::string describe() const = 0;
};

} // namespace mps
