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
  Mat6 t = Mat6::Identity();
  t.topRightCorner<3, 3>() = skew(d);
  return t.transpose() * m * t;
}

Mat6 rotateMass(const Mat6& m, const Mat3& r) {
  Mat6 big = Mat6::Zero();
  big.topLeftCorner<3, 3>() = r;
  big.bottomRightCorner<3, 3>() = r;
  return big * m * big.transpose();
}

Mat6 pointMassAbout(const Mat3& m, const Vec3& d) {
  // The point mass about itself is [m 0; 0 0]; seen from the reference point, the point sits at
  // +d, so the reference point is at -d from it.
  Mat6 own = Mat6::Zero();
  own.topLeftCorner<3, 3>() = m;
  return translateMass(own, -d);
}

}  // namespace moorfarm::core
