// A small 3-vector for contact laws in three dimensions (millsim/sdk.hpp, ABI 1.2): plain
// doubles x, y, z, laid out as the ABI's vectors are (three doubles back to back), with the
// few operations a law needs. Header only, no alignment requirements.
#pragma once

#include <cmath>

namespace millsim::sdk {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  // The vector at p[0], p[1], p[2] (one entry of an ABI vector array is p = array + 3c).
  static constexpr Vec3 load(const double* p) { return {p[0], p[1], p[2]}; }
  constexpr void store(double* p) const {
    p[0] = x;
    p[1] = y;
    p[2] = z;
  }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
// Division, not a multiplication by 1 / s: a vector along an axis divided by its norm is then
// exactly the unit vector, so 3D laws reproduce 2D numbers bit for bit on such contacts.
constexpr Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr Vec3& operator+=(Vec3& a, const Vec3& b) { return a = a + b; }
constexpr Vec3& operator-=(Vec3& a, const Vec3& b) { return a = a - b; }

constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// The part of `a` in the plane normal to the unit vector n: a - (a . n) n.
constexpr Vec3 in_plane(const Vec3& a, const Vec3& n) { return a - dot(a, n) * n; }

} // namespace millsim::sdk
