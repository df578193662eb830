#include "MotionModel.hpp"

#include <cmath>
#include <filesystem>

namespace mps {

std::unique_ptr<MotionModel> MotionModel::New(const std::string& caseDir)
{
    std::filesystem::path p = std::filesystem::path(caseDir) / "constant/motionProperties";
    if (!std::filesystem::exists(p)) {
        Dictionary empty("constant/motionProperties");
        return selectModel<MotionModel>(empty, "solidBodyMotionFunction", "none", caseDir);
    }
    // Models read their coefficients in the constructor; the dictionary may go after.
    Dictionary dict = Dictionary::readFile(p.string(), "constant/motionProperties");
    return selectModel<MotionModel>(dict, "solidBodyMotionFunction", "none", caseDir);
}

void MotionModel::place(const RigidMotion& m, double x0, double y0, double& x, double& y, double& u,
                        double& v) const
{
    double c = std::cos(m.theta), s = std::sin(m.theta);
    double rx = x0 - origin_.x, ry = y0 - origin_.y;
    double qx = c * rx - s * ry, qy = s * rx + c * ry;
    x = origin_.x + m.X + qx;
    y = origin_.y + m.Y + qy;
    u = m.U - m.omega * qy;
    v = m.V + m.omega * qx;
}

void MotionModel::restPosition(const RigidMotion& m, double x, double y, double& x0, double& y0) const
{
    double c = std::cos(m.theta), s = std::sin(m.theta);
    double qx = x - origin_.x - m.X, qy = y - origin_.y - m.Y;
    x0 = origin_.x + c * qx + s * qy;
    y0 = origin_.y - s * qx + c * qy;
}

} // namespace mps
