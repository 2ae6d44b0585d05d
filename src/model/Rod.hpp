#pragma once
// A Rod (paper, "Rod objects"): a rigid cylinder from end A to end B, divided into segments
// whose nodes carry the rod's weight, buoyancy, Morison drag and added mass, with end effects
// at the two ends. Lines attach to its ends. Everything is lumped to end A (paper eqs. 4-8):
// the rod reports one force and moment about end A and one 6x6 mass matrix about it.
//
// Each node carries the slice of the rod nearest to it: node i of N sits at s_i = i L / N
// and carries [s_i - L/2N, s_i + L/2N] clipped to the rod (half slices at the ends). A slice's
// mass and added mass are moved to end A with its own length's rotational inertia, so the
// lumped 6x6 equals the closed-form cylinder for any N, and a partly submerged slice carries
// the submerged part only (buoyancy at the submerged centre: Archimedes, exact for a cylinder
// cut by the water plane through its side).
#include <string>

#include "core/RigidBody.hpp"
#include "core/Types.hpp"
#include "env/Environment.hpp"

namespace moorfarm::model {

struct RodType {
  std::string name;
  double diameter = 0.0;         ///< d [m]
  double mass_per_length = 0.0;  ///< [kg/m]
  double Cd = 0.0;               ///< transverse drag coefficient on the diameter [-]
  double Ca = 0.0;               ///< transverse added-mass coefficient [-]
  double CdAx = 0.0;             ///< axial (skin) drag coefficient on the circumference pi d [-]
  double CdEnd = 0.0;            ///< end drag coefficient on the end area pi d^2 / 4 [-]
  double CaEnd = 0.0;            ///< end added-mass coefficient on a hemisphere pi d^3 / 12 [-]
};

/// How a rod is held. Fixed: anchored. Coupled: moves rigidly with a prescribed platform.
/// Body: fixed rigidly to a free Body (its loads and mass join the body's). Pinned: end A rides
/// on a platform, a body or a fixed place, and the rod turns freely about it (3 rotational
/// DOFs). Free: 6 DOFs of its own.
enum class RodKind { Fixed, Coupled, Body, Pinned, Free };

struct Rod {
  std::string name;
  RodType type;
  RodKind kind = RodKind::Free;
  int platform = -1;  ///< coupled, or pinned to a platform: its index
  int body = -1;      ///< body, or pinned to a body: its index
  /// Ends: global for fixed and free rods (free: where they start; pinned with no parent:
  /// end A is the fixed pin); in the platform's or body's frame otherwise [m].
  Vec3 end_a = Vec3::Zero(), end_b = Vec3::Zero();
  int segments = 1;

  double length() const { return (end_b - end_a).norm(); }
  double mass() const { return type.mass_per_length * length(); }

  /// The wet part's added mass as loads() found it, for the velocity terms: transverse slices
  /// (sums of a, a s, a s^2 over them, s the arm from end A, and their own rotational inertia)
  /// and the end hemispheres at A and B (axial).
  struct AddedMass {
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, spin = 0.0, end_a = 0.0, end_b = 0.0;
  };

  /// The rod's own loads and mass about end A, in global axes, with end A at rA moving at vA,
  /// the axis unit vector q (A to B) and angular velocity w: weight, buoyancy and drag against
  /// the current; the structural and added mass of every node.
  /// At time t with `waves` on (the static solve turns them off), the water's wave motion
  /// adds to the relative velocity of the drag, its acceleration acts through Morison inertia
  /// across the axis (Froude-Krylov plus added mass, rho (1 + Ca)), along it through the
  /// dynamic pressure on each wet end face (Froude-Krylov) and rho CaEnd on the end
  /// hemispheres (added mass), and the wet length is measured to the wave surface.
  /// `added`, if given, receives the wet part's added mass for inertialTerms(); `probes`, if
  /// given, holds 2 (segments + 1) wave caches (env::WaveProbe), two per slice: the surface
  /// over its node and the kinematics at its wet part's centre, which can lie farther apart
  /// than a cache reaches.
  void loads(const Vec3& rA, const Vec3& q, const Vec3& vA, const Vec3& w, const env::Environment& env,
             core::Vec6& f, core::Mat6& m, double t = 0.0, bool waves = false, AddedMass* added = nullptr,
             env::WaveProbe* probes = nullptr) const;
  /// The velocity terms of the turning rod (centripetal force, gyroscopic moment) of its
  /// structure and of its added mass, about a reference point from which end A lies at `arm`;
  /// they go to the right-hand side of M a = f.
  core::Vec6 inertialTerms(const Vec3& q, const Vec3& w, const Vec3& arm, const AddedMass& added) const;
};

}  // namespace moorfarm::model
