#pragma once
// A mode of an object's linearised dynamics, as the stable-step guard sees it: a complex
// eigenvalue lambda of x' = lambda x (an oscillator m x'' + c x' + k x = 0 has the pair
// omega (-zeta +- i sqrt(1 - zeta^2)), omega = sqrt(k / m), zeta = c / (2 sqrt(k m))). The
// guard (solve/Stability.hpp) holds lambda dt against each scheme's stability region.
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

namespace moorfarm::model {

struct Mode {
  std::complex<double> lambda;  ///< eigenvalue with Im >= 0 [1/s]
  const char* mechanism;        ///< what it is: "axial stiffness", "seabed stiffness", ...
  /// Growth rate [1/s] the mode may show without harm because quadratic drag bounds it: the
  /// drag's equivalent linear damping rate at the amplitude the mode may reach (lines: 1 % of
  /// the diameter). 0 where nothing bounds it.
  double bounded_growth = 0.0;
};

/// A mode of the scene: an object's mode with the object's name ("line L1", "point P").
struct SceneMode {
  Mode mode;
  std::string object;
};

/// The fastest eigenvalue of an oscillator of natural frequency omega and damping ratio zeta:
/// the complex pair's upper member when underdamped, the larger real root when overdamped.
inline std::complex<double> oscillatorEigenvalue(double omega, double zeta) {
  if (zeta >= 1.0) return {-omega * (zeta + std::sqrt(zeta * zeta - 1.0)), 0.0};
  return {-omega * zeta, omega * std::sqrt(std::max(0.0, 1.0 - zeta * zeta))};
}

}  // namespace moorfarm::model
