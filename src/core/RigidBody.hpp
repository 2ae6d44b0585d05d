#pragma once
// 6-DOF algebra for rigid objects (paper eqs. 2-11): 6x6 mass matrices [M J; J^T I] about a
// reference point, moved to another reference point and rotated to other axes.
#include "core/Types.hpp"

namespace moorfarm::core {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// The cross-product matrix: skew(d) v = d x v.
Mat3 skew(const Vec3& d);

/// A 6x6 mass matrix about point P, re-expressed about P + d (paper eqs. 6-8). With the rigid
/// motion v_P = v_{P+d} + d x omega, i.e. T = [I skew(d); 0 I], the result is T^T M T, which is
/// symmetric whenever M is.
Mat6 translateMass(const Mat6& m, const Vec3& d);

/// A 6x6 mass matrix in axes rotated by R (paper eqs. 9-11): every 3x3 block becomes R B R^T.
Mat6 rotateMass(const Mat6& m, const Mat3& r);

/// A point mass matrix (3x3, e.g. a line end node's mass plus added mass) at offset d from the
/// reference point, as a 6x6 about the reference point.
Mat6 pointMassAbout(const Mat3& m, const Vec3& d);

/// Force f applied at offset d from the reference point, as force and moment (paper eq. 4).
inline Vec6 wrench(const Vec3& f, const Vec3& d) {
  Vec6 w;
  w << f, d.cross(f);
  return w;
}

}  // namespace moorfarm::core
