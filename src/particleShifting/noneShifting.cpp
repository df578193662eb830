// No particle shifting: particles move with their velocity only (the paper's method).

#include "ParticleShiftingModel.hpp"

namespace mps {

class NoneShifting : public ParticleShiftingModel {
public:
    NoneShifting(const Dictionary&, const MpsParameters&) {}
    bool active() const override { return false; }
    void shift(const MpsFields&, double, std::vector<double>&, std::vector<double>&) const override {}
    std::string describe() const override { return "none"; }
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(ParticleShiftingModel, NoneShifting, none)

} // namespace mps
