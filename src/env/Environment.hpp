#pragma once
// Water, seabed and current: what every object needs to know about its surroundings.
// This layer answers "what is the water doing at (x, t)".
#include <cmath>
#include <limits>
#include <vector>

#include "core/Types.hpp"
#include "env/Bathymetry.hpp"
#include "env/CurrentField.hpp"
#include "env/Waves.hpp"
#include "env/Wind.hpp"

namespace moorfarm::env {

/// The seabed: the plane z = -depth, or a bathymetry's surface, acting on line nodes below it
/// as a spring-damper per unit area of contact (diameter x node length) along its normal, with
/// Coulomb-like friction in its plane.
struct Seabed {
  double stiffness = 3.0e6;         ///< kbot [Pa/m]
  double damping = 3.0e5;           ///< cbot [Pa s/m]
  double friction = 0.0;            ///< Coulomb coefficient mu [-] (across a line)
  double friction_velocity = 0.01;  ///< sliding speed at which full friction develops [m/s]
  /// The friction's slope below full sliding per node [N s/m]: mu min(c |v|, N) (MoorDyn's
  /// FricDamp), so full friction develops at |v| = N / c; 0: over friction_velocity instead.
  double friction_damping = 0.0;
  /// Coulomb coefficient along a line's axis [-]; NaN: `friction` (isotropic).
  double friction_axial = std::numeric_limits<double>::quiet_NaN();
  /// On a bathymetry, contact along the seabed's normal (false) or vertical (true: as if the
  /// seabed were level under each node; friction horizontal), MoorDyn's contact model.
  bool vertical_contact = false;
  double axialFriction() const { return std::isnan(friction_axial) ? friction : friction_axial; }
};

/// A current given as velocity at a list of depths, linear in between and constant beyond.
class CurrentProfile {
 public:
  CurrentProfile() = default;
  /// z strictly decreasing from the top (z <= 0) downwards.
  CurrentProfile(std::vector<double> z, std::vector<Vec3> velocity);
  bool active() const { return !z_.empty(); }
  Vec3 at(double z) const;

 private:
  std::vector<double> z_;  // decreasing
  std::vector<Vec3> u_;
};

struct Environment {
  double depth = 200.0;           ///< water depth [m]: of the waves, and the seabed's without a bathymetry
  double water_density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.80665;       ///< g [m/s^2]
  Seabed seabed;
  /// The seabed's height over the farm (environment.seabed.bathymetry); inactive: the plane
  /// z = -depth.
  Bathymetry bathymetry;
  CurrentProfile current;
  /// The current's profile scaled in time: factor against time [s], piecewise linear, held
  /// beyond the ends; empty: steady.
  std::vector<double> current_times, current_factors;
  /// A current on a grid in x, y, z and t instead (environment.current_field; the two exclude
  /// each other).
  CurrentField current_field;
  WaveField waves;  ///< still water unless environment.waves says otherwise
  WindSpec wind;    ///< no wind unless environment.wind says otherwise (the rotors' series: System)

  /// The seabed's height below (x, y) [m].
  double seabedAt(double x, double y) const { return bathymetry.active() ? bathymetry.height(x, y) : -depth; }
  /// The highest the seabed reaches over the rectangle [x0, x1] x [y0, y1] (or above: never below) [m].
  double highestSeabedIn(double x0, double x1, double y0, double y1) const {
    return bathymetry.active() ? bathymetry.highestIn(x0, x1, y0, y1) : -depth;
  }
  bool hasCurrent() const { return current.active() || current_field.active(); }
  /// Current velocity at (x, y, z) and time t [m/s].
  Vec3 currentAt(double x, double y, double z, double t) const;
  /// The largest current speed at (x, y, z) over the whole run [m/s] (what bounds a drag
  /// rate for the stability guard).
  double maxCurrentSpeedAt(double x, double y, double z) const;
};

}  // namespace moorfarm::env
