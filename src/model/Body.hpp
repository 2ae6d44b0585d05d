#pragma once
// A free rigid Body (paper, "Body objects"): 6 DOF about a reference point, with mass and
// inertia at its centre of mass, displaced volume at the reference point, and drag and added
// mass per body axis. Points (and through them lines) attach anywhere on it. A Body holds
// parameters only; its pose and velocities live in the state vector:
//   [ position (3), orientation quaternion w x y z (4) | velocity (3), angular velocity (3) ]
// with the angular velocity in global axes.
#include <algorithm>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/Curve.hpp"
#include "core/RigidBody.hpp"
#include "core/Types.hpp"
#include "env/Environment.hpp"

namespace moorfarm::model {

/// A load on a body at a point fixed in it (a rotor's thrust at the hub, say): force and
/// moment in global axes, constant or a time table (piecewise linear, held outside it).
struct ExternalLoad {
  Vec3 at = Vec3::Zero();  ///< where it acts, body frame from the reference point [m]
  core::Vec6 constant = core::Vec6::Zero();  ///< force [N] and moment [N m] when there is no table
  std::vector<double> times;                 ///< [s], strictly increasing
  std::vector<core::Vec6> values;            ///< one force and moment per time
  core::Vec6 value(double t) const;
};

/// A wind turbine's rotor on a body: its thrust, from a steady thrust curve (thrust against
/// wind speed, as a turbine's own controller holds it), acts at the hub along the wind. With
/// `relative`, the curve is read at the wind speed relative to the hub's motion along the wind,
/// U - v_hub . n: a platform moving downwind feels less thrust, which damps its surge and pitch
/// by the curve's slope dT/dU (aerodynamic damping; above rated speed a pitch-regulated
/// curve falls with U, so its damping there is negative, as a floating turbine with an
/// onshore controller has). Outside the table the thrust is held at its end values.
struct Rotor {
  Vec3 hub = Vec3::Zero();  ///< body frame, from the reference point [m]
  core::Curve curve;        ///< thrust [N] against wind speed [m/s], speeds strictly increasing
  bool relative = true;
  /// The curve at the wind speed, held at its end values outside the table.
  double thrust(double wind_speed) const {
    return curve(std::clamp(wind_speed, curve.x().front(), curve.x().back()));
  }
  /// The steepest slope |dT/dU| of the curve [N s/m]: the most damping (either sign) it gives.
  double steepestSlope() const;
};

/// A floating platform's first-order wave excitation from a coefficient table (an RAO-style
/// input): per wave frequency, the surge force, heave force and pitch moment about the
/// reference point per metre of wave amplitude, each with its phase lead over the wave's
/// elevation at the reference point, for waves along the body's x axis. A wave component of
/// amplitude a, phase theta(t) at the reference point (elevation a cos theta) and heading beta
/// excites F = |X| a cos(theta - phi) per direction, surge along beta and pitch about the
/// horizontal axis across it: the platform is taken alike from every side (OC4's threefold
/// symmetry makes it nearly so). Between rows the complex coefficients are interpolated
/// linearly in frequency; outside the table they are held at its ends.
struct WaveExcitation {
  std::vector<double> omega;                           ///< [rad/s], strictly increasing
  std::vector<std::array<std::complex<double>, 3>> X;  ///< surge [N/m], heave [N/m], pitch [N m/m]
  bool given() const { return !omega.empty(); }
  /// The coefficients at wave frequency w.
  std::array<std::complex<double>, 3> at(double w) const;

  /// The table read at every component of a wave field, with the component's amplitude and
  /// heading folded in: per component, the real and imaginary parts of its force along x and
  /// y, up, and its moment about x and y (global axes, about the reference point).
  struct Sampled {
    std::array<Eigen::ArrayXd, 5> re, im;  ///< env::WaveField::paddedComponents() values each
  };
  Sampled sample(const env::WaveField& waves) const;
  /// The excitation (force and moment, global axes, about the reference point) of `waves` on
  /// a platform whose reference point is at (x, y) at time t.
  static core::Vec6 load(const Sampled& s, const env::WaveField& waves, double x, double y, double t);
};

struct Body {
  std::string name;
  Vec3 position = Vec3::Zero();     ///< initial reference-point position [m]
  Vec3 orientation = Vec3::Zero();  ///< initial roll, pitch, yaw [rad]
  double mass = 0.0;                ///< [kg]
  Vec3 cg = Vec3::Zero();           ///< centre of mass, body frame, from the reference point [m]
  double volume = 0.0;              ///< displaced volume [m^3]
  Vec3 cb = Vec3::Zero();           ///< centre of buoyancy, body frame, from the reference point [m]
  Vec3 inertia = Vec3::Zero();      ///< principal moments about the centre of mass, body axes [kg m^2]
  Vec3 CdA = Vec3::Zero();          ///< drag coefficient x area along each body axis [m^2]
  Vec3 Ca = Vec3::Zero();           ///< added-mass coefficient on the volume along each body axis [-]
  /// Quadratic drag against turning about each body axis: moment -c |w| w [N m s^2/rad^2].
  Vec3 rotational_drag = Vec3::Zero();
  Vec3 added_inertia = Vec3::Zero();  ///< added moment of inertia about each body axis [kg m^2]
  std::vector<ExternalLoad> external_loads;
  /// Pinned (bodies.NAME.pin): the reference point rides on platform `pin_platform` at
  /// `pin_local` (the platform's frame, from its reference point) and the body turns freely
  /// about it (3 rotational DOFs); -1: free (6 DOFs).
  int pin_platform = -1;
  Vec3 pin_local = Vec3::Zero();
  std::vector<Rotor> rotors;  ///< none, or the turbine's rotor (at most one: the reader's rule)

  // A floating platform's simplified hydrodynamics, about the reference point, in global axes,
  // for motions from its rest pose (by default where it starts): all zero for a plain body.
  Vec3 rest_position = Vec3::Zero();     ///< [m]
  Vec3 rest_orientation = Vec3::Zero();  ///< roll, pitch, yaw [rad]
  core::Mat6 hydrostatic = core::Mat6::Zero();  ///< restoring matrix [N/m, N/rad, N m/m, N m/rad]
  core::Mat6 added_mass = core::Mat6::Zero();   ///< constant added-mass matrix [kg, kg m, kg m^2]
  core::Mat6 damping_linear = core::Mat6::Zero();     ///< linear (radiation) damping matrix [N s/m, N s/rad, N m s/m, N m s/rad]
  core::Vec6 damping_quadratic = core::Vec6::Zero();  ///< per DOF [N s^2/m^2, N m s^2/rad^2]
  core::Vec6 external = core::Vec6::Zero();           ///< constant force and moment [N, N m]
  /// The water plane the waves press on: patches in the body frame at the reference point's
  /// height, each with its area. Empty: one patch at the reference point with the area of the
  /// heave stiffness, hydrostatic(2, 2) / (rho g).
  struct WaterplanePatch {
    double x = 0.0, y = 0.0;  ///< body frame from the reference point [m]
    double area = 0.0;        ///< [m^2]
  };
  std::vector<WaterplanePatch> waterplane;
  /// Given: the wave excitation comes from this table instead of the long-wave model (the
  /// Froude-Krylov and added-mass terms at the centre of buoyancy and the water plane's
  /// pressure).
  WaveExcitation excitation;
  /// The patches the waves press on: `waterplane`, or the default one (none for a body with
  /// no heave stiffness).
  std::vector<WaterplanePatch> waterplanePatches(const env::Environment& env) const;

  static constexpr int kStateSize = 13;
  static constexpr int kPositionPart = 7;  ///< position + quaternion; then 6 velocities

  /// The body's own loads and mass about its reference point at time t, at pose (r, R) and
  /// velocities (v, w): weight at the centre of mass, buoyancy at the centre of buoyancy, drag
  /// against the current `u` and against turning, external loads, and the centripetal and
  /// gyroscopic terms of a rotating body (which go to the right-hand side of M a = f). Mass:
  /// mass and inertia at the centre of mass plus added mass and added inertia.
  /// `wave_accel` is the waves' water acceleration at the centre of buoyancy: in the long-wave
  /// limit (a body small against the wave length) it excites the body through Froude-Krylov,
  /// rho V a, and through its added mass, A [a; 0] (added_mass and the body-axis Ca alike).
  /// `inertial_scale` multiplies the velocity-only inertial terms (centripetal, gyroscopic):
  /// the static solve scales a body's whole mass matrix by it, these with it.
  /// `patch_eta`, for a floating body in waves, holds the wave elevation over each patch of
  /// waterplanePatches(): the incident wave's pressure on the mean water plane, rho g eta per
  /// patch, pushes up there (the surface term of Froude-Krylov, which with rho V a above is
  /// its long-wave form: for a column of draft T in deep water, rho g A eta e^(-k T)).
  void ownLoads(double t, const Vec3& r, const Mat3& R, const Vec3& v, const Vec3& w, const Vec3& u,
                const env::Environment& env, core::Vec6& f, core::Mat6& m,
                const Vec3& wave_accel = Vec3::Zero(), double inertial_scale = 1.0,
                const std::vector<double>* patch_eta = nullptr) const;
  bool floating() const { return !hydrostatic.isZero() || !added_mass.isZero() ||
                                 !damping_linear.isZero() || !damping_quadratic.isZero() || !external.isZero(); }

};

}  // namespace moorfarm::model
