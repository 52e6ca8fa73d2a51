#pragma once
// core/scene rigid transforms: a small value type for poses, kept free of
// Eigen so that every module can use it in public headers without pulling a
// heavy template library into each translation unit. Inside .cpp files the
// collision and motion modules convert to Eigen/FCL types where they need
// linear algebra.

#include <array>
#include <cmath>

namespace tasp::scene {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// Unit quaternion, scalar first.
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

// Row-major 3x3 rotation matrix.
struct Mat3 {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double operator()(int r, int c) const { return m[static_cast<std::size_t>(r * 3 + c)]; }
  double& operator()(int r, int c) { return m[static_cast<std::size_t>(r * 3 + c)]; }

  friend Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
    return r;
  }
  friend Vec3 operator*(const Mat3& a, Vec3 v) {
    return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
            a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
            a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
  }
  [[nodiscard]] Mat3 transposed() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = (*this)(j, i);
    return r;
  }
};

// Rotation of `angle` radians about the unit vector `axis` (Rodrigues).
inline Mat3 axisAngle(Vec3 axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  Mat3 r;
  r.m = {t * x * x + c,     t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c,
         t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c};
  return r;
}

// URDF convention: fixed-axis roll about X, then pitch about Y, then yaw
// about Z, i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Mat3 fromRpy(double roll, double pitch, double yaw) {
  return axisAngle({0, 0, 1}, yaw) * axisAngle({0, 1, 0}, pitch) * axisAngle({1, 0, 0}, roll);
}

inline Mat3 fromQuat(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
  Mat3 r;
  r.m = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
         2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
         2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  return r;
}

Quat toQuat(const Mat3& r);
// Roll, pitch, yaw with fromRpy(toRpy(R)) == R.
std::array<double, 3> toRpy(const Mat3& r);

// x' = R x + t: the pose of a child frame expressed in its parent frame.
struct Transform {
  Mat3 rotation;
  Vec3 translation;

  static Transform identity() { return {}; }
  static Transform fromTranslation(Vec3 t) { return {Mat3{}, t}; }
  // A planar pose (mobile bases): translation (x, y, z) and yaw about Z.
  static Transform planar(double x, double y, double yaw, double z = 0) {
    return {axisAngle({0, 0, 1}, yaw), {x, y, z}};
  }

  friend Transform operator*(const Transform& a, const Transform& b) {
    return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
  }
  friend Vec3 operator*(const Transform& a, Vec3 p) { return a.rotation * p + a.translation; }
  [[nodiscard]] Transform inverse() const {
    const Mat3 rt = rotation.transposed();
    return {rt, -1.0 * (rt * translation)};
  }
};

// An angle brought into [-pi, pi] (headings, yaw differences).
inline double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

// Rotation angle (radians, in [0, pi]) between two orientations.
double angleBetween(const Mat3& a, const Mat3& b);

// True when every entry is finite (rejects NaN and infinite poses).
bool isFinite(const Transform& t);

}  // namespace tasp::scene
