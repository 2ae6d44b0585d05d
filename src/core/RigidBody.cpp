#include "core/RigidBody.hpp"

namespace moorfarm::core {

Mat3 skew(const Vec3& d) {
  Mat3 s;
  s << 0.0, -d.z(), d.y(),  //
      d.z(), 0.0, -d.x(),   //
      -d.y(), d.x(), 0.0;
  return s;
}

Mat6 translateMass(const Mat6& m, const Vec3& d) {
  // T^T M T with T = [I S; 0 I], S = skew(d), M = [A B; C D], block by block (3x3 products
  // only; the 6x6 product costs twice as much and is on every body's path every evaluation):
  //   [ A          A S + B               ]
  //   [ S^T A + C  S^T (A S + B) + C S + D ]
  const Mat3 s = skew(d);
  const Mat3 a = m.topLeftCorner<3, 3>();
  const Mat3 as_b = a * s + m.topRightCorner<3, 3>();
  Mat6 out;
  out.topLeftCorner<3, 3>() = a;
  out.topRightCorner<3, 3>() = as_b;
  out.bottomLeftCorner<3, 3>() = s.transpose() * a + m.bottomLeftCorner<3, 3>();
  out.bottomRightCorner<3, 3>() = s.transpose() * as_b + m.bottomLeftCorner<3, 3>() * s + m.bottomRightCorner<3, 3>();
  return out;
}

Mat6 rotateMass(const Mat6& m, const Mat3& r) {
  Mat6 big = Mat6::Zero();
  big.topLeftCorner<3, 3>() = r;
  big.bottomRightCorner<3, 3>() = r;
  return big * m * big.transpose();
}

Mat6 pointMassAbout(const Mat3& m, const Vec3& d) {
  // The point mass about itself is [m 0; 0 0]; seen from the reference point, the point sits at
  // +d, so the reference point is at -d from it: translateMass([m 0; 0 0], -d) written out,
  // [m, m S; S^T m, S^T m S] with S = skew(-d).
  const Mat3 s = -skew(d);
  const Mat3 ms = m * s;
  Mat6 out;
  out.topLeftCorner<3, 3>() = m;
  out.topRightCorner<3, 3>() = ms;
  out.bottomLeftCorner<3, 3>() = s.transpose() * m;
  out.bottomRightCorner<3, 3>() = s.transpose() * ms;
  return out;
}

}  // namespace moorfarm::core
