// Roll θ(t) = A sin(ω t) about `origin` (OpenFOAM's oscillatingRotatingMotion;
// `amplitude` in degrees, only its z component acts in 2D).

#include "MotionModel.hpp"

#include <cmath>

namespace mps {

class OscillatingRotatingMotion : public MotionModel {
public:
    OscillatingRotatingMotion(const Dictionary& coeffs, const std::string&)
        : omega_(coeffs.getChecked<double>("omega", [](const double& w) { return w > 0; }, "omega (rad/s) must be > 0"))
    {
        origin_ = coeffs.get<Vector>("origin");
        Vector a = coeffs.get<Vector>("amplitude");
        if (a.x != 0 || a.y != 0)
            coeffs.failValue("amplitude", "the solver is 2D (x-y plane): only the z rotation may be non-zero");
        amplitude_ = a.z * M_PI / 180.0;
    }
    RigidMotion at(double t) const override
    {
        RigidMotion m;
        m.theta = amplitude_ * std::sin(omega_ * t);
        m.omega = amplitude_ * omega_ * std::cos(omega_ * t);
        return m;
    }
    std::string describe() const override
    {
        return "oscillatingRotatingMotion, amplitude " + std::to_string(amplitude_ * 180 / M_PI) + " deg, omega " +
               std::to_string(omega_) + " rad/s";
    }

private:
    double omega_, amplitude_ = 0;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(MotionModel, OscillatingRotatingMotion, oscillatingRotatingMotion)

} // namespace mps
