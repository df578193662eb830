#pragma once

#include <cmath>
#include <ostream>

namespace mps {

// A 3-component vector as OpenFOAM writes it, "(x y z)". The solver is 2D in the
// x-y plane; z is carried so files stay in OpenFOAM's format.
struct Vector {
    double x = 0, y = 0, z = 0;
};

inline Vector operator+(const Vector& a, const Vector& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vector operator-(const Vector& a, const Vector& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vector operator*(double s, const Vector& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double mag(const Vector& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
inline bool operator==(const Vector& a, const Vector& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

inline std::ostream& operator<<(std::ostream& os, const Vector& v)
{
    return os << '(' << v.x << ' ' << v.y << ' ' << v.z << ')';
}

} // namespace mps
