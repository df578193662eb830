// Sway/heave X(t) = A sin(ω t) (OpenFOAM's oscillatingLinearMotion).

#include "MotionModel.hpp"

#include <cmath>

namespace mps {

class OscillatingLinearMotion : public MotionModel {
public:
    OscillatingLinearMotion(const Dictionary& coeffs, const std::string&)
        : A_(coeffs.get<Vector>("amplitude")),
          omega_(coeffs.getChecked<double>("omega", [](const double& w) { return w > 0; }, "omega (rad/s) must be > 0"))
    {
    }
    RigidMotion at(double t) const override
    {
        RigidMotion m;
        double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
        m.X = A_.x * s;
        m.Y = A_.y * s;
        m.U = A_.x * omega_ * c;
        m.V = A_.y * omega_ * c;
        return m;
    }
    std::string describe() const override
    {
        return "oscillatingLinearMotion, amplitude (" + std::to_string(A_.x) + " " + std::to_string(A_.y) +
               "), omega " + std::to_string(omega_) + " rad/s";
    }

private:
    Vector A_;
    double omega_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(MotionModel, OscillatingLinearMotion, oscillatingLinearMotion)

} // namespace mps
