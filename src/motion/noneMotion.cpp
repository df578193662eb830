// A fixed tank: nothing is computed for wall motion.

#include "MotionModel.hpp"

namespace mps {

class NoneMotion : public MotionModel {
public:
    NoneMotion(const Dictionary&, const std::string&) {}
    bool moving() const override { return false; }
    RigidMotion at(double) const override { return {}; }
    std::string describe() const override { return "none"; }
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(MotionModel, NoneMotion, none)

} // namespace mps
