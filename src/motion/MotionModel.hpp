#pragma once
// Rigid tank motion, run-time selected by `solidBodyMotionFunction` in
// constant/motionProperties (OpenFOAM's names where they fit). Wall and dummy
// particles follow the law exactly: position and velocity from X(t), θ(t).

#include "dictionary/Primitives.hpp"
#include "runTimeSelection/RunTimeSelection.hpp"

namespace mps {

// Translation (X, Y) and rotation θ (rad, anticlockwise about `origin`), and their rates.
struct RigidMotion {
    double X = 0, Y = 0, theta = 0;
    double U = 0, V = 0, omega = 0;
};

class MotionModel {
public:
    using Table = RunTimeSelectionTable<MotionModel, const Dictionary&, const std::string&>;
    virtual ~MotionModel() = default;

    // Reads constant/motionProperties when present; no file means no motion.
    static std::unique_ptr<MotionModel> New(const std::string& caseDir);

    virtual bool moving() const { return true; }
    virtual RigidMotion at(double t) const = 0;
    virtual std::string describe() const = 0;
    Vector origin() const { return origin_; }

    // Position and velocity at time t of a point whose position at rest is (x0, y0).
    void place(const RigidMotion& m, double x0, double y0, double& x, double& y, double& u, double& v) const;
    // Inverse of place: position at rest of a point at (x, y) under m.
    void restPosition(const RigidMotion& m, double x, double y, double& x0, double& y0) const;

protected:
    Vector origin_;
};

} // namespace mps
