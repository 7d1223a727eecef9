#pragma once

#include <cmath>

namespace beltsim::dem {

// A 3-vector of plain doubles with the few operations the contact laws use.  GCC vectorises loops
// over such values across iterations (one contact per SIMD lane), which it does not do through
// Eigen's fixed-size types; the force loops use it for exactly that.
struct PlainVec3
{
  double x = 0.0, y = 0.0, z = 0.0;

  static PlainVec3 Zero() { return {}; }
  void setZero() { x = y = z = 0.0; }
  double& operator[](int a) { return a == 0 ? x : a == 1 ? y : z; }
  double operator[](int a) const { return a == 0 ? x : a == 1 ? y : z; }
  double dot(const PlainVec3& b) const { return x * b.x + y * b.y + z * b.z; }
  double squaredNorm() const { return dot(*this); }
  double norm() const { return std::sqrt(squaredNorm()); }
  PlainVec3 cross(const PlainVec3& b) const
  {
    return {y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x};
  }
  PlainVec3& operator+=(const PlainVec3& b) { return x += b.x, y += b.y, z += b.z, *this; }
  PlainVec3& operator-=(const PlainVec3& b) { return x -= b.x, y -= b.y, z -= b.z, *this; }
  PlainVec3& operator*=(double s) { return x *= s, y *= s, z *= s, *this; }
};

inline PlainVec3 operator+(PlainVec3 a, const PlainVec3& b)
{
  return a += b;
}
inline PlainVec3 operator-(PlainVec3 a, const PlainVec3& b)
{
  return a -= b;
}
inline PlainVec3 operator-(const PlainVec3& a)
{
  return {-a.x, -a.y, -a.z};
}
inline PlainVec3 operator*(double s, PlainVec3 a)
{
  return a *= s;
}
inline PlainVec3 operator*(PlainVec3 a, double s)
{
  return a *= s;
}
inline PlainVec3 operator/(const PlainVec3& a, double s)
{
  return {a.x / s, a.y / s, a.z / s};
}

} // namespace beltsim::dem
