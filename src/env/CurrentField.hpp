#pragma once
// A current given on a rectilinear grid in x, y, z and time: the velocity at every grid point,
// multilinear in between and held beyond the grid's ends. An axis of one value makes the
// current uniform along it, so one class holds a depth profile, a profile that changes in
// time, and a current that varies over the farm (environment.current_field).
#include <array>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::env {

class CurrentField {
 public:
  enum Axis { X = 0, Y = 1, Z = 2, T = 3 };
  CurrentField() = default;
  /// axes[a]: strictly increasing values (at least one each); velocity[index(ix, iy, iz, it)]
  /// the current there. Throws std::invalid_argument if the sizes do not match.
  CurrentField(std::array<std::vector<double>, 4> axes, std::vector<Vec3> velocity);
  bool active() const { return !u_.empty(); }
  /// The current at (x, y, z) at time t [m/s].
  Vec3 at(double x, double y, double z, double t) const;
  /// The largest speed the current reaches at (x, y, z) at any time [m/s]: linear in time
  /// between the grid's times, so the largest is at one of them.
  double maxSpeedAt(double x, double y, double z) const;
  const std::vector<double>& axis(Axis a) const { return axes_[a]; }
  std::size_t index(std::size_t ix, std::size_t iy, std::size_t iz, std::size_t it) const {
    return ((ix * axes_[Y].size() + iy) * axes_[Z].size() + iz) * axes_[T].size() + it;
  }

 private:
  /// Along axis a at v: the lower grid index and the weight of the one above (0 when held).
  void locate(Axis a, double v, std::size_t& i, double& s) const;
  /// The multilinear value with the time axis at (it, st) given.
  Vec3 atTime(const std::size_t (&i)[3], const double (&s)[3], std::size_t it, double st) const;
  std::array<std::vector<double>, 4> axes_;
  std::vector<Vec3> u_;
};

}  // namespace moorfarm::env
