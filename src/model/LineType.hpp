#pragma once
// Material and hydrodynamic properties shared by every line of one type.
#include <string>

#include "core/Curve.hpp"

namespace moorfarm::model {

/// A polyester rope's working curves (the Syrope model): the static branch of a viscoelastic
/// line (LineType::EA_dynamic) follows its original working curve, the table `EA_table` of
/// tension against total strain, while it is loaded beyond the largest mean tension it has
/// known, Tmax, and below Tmax a stiffer working curve from zero tension at strain eps_min to
/// Tmax at eps_max = EA_table^-1(Tmax): with xi = (eps - eps_min) / (eps_max - eps_min),
/// T / Tmax = xi (linear), xi (k2 xi + 1 - k2) (quadratic) or (e^(k2 xi) - 1) / (e^k2 - 1)
/// (exponential). eps_min = eps_0 + k1 (eps_max - eps_0), eps_0 the table's first strain (its
/// zero tension, for a table that starts there), or, for a linear curve given its stiffness,
/// eps_max - Tmax / stiffness. The table's end pieces extend beyond it (to zero tension below).
struct WorkingCurve {
  enum class Shape { kNone, kLinear, kQuadratic, kExponential };
  Shape shape = Shape::kNone;
  double unloaded_fraction = 0.0;  ///< k1 in [0, 1): where the curve leaves zero tension [-]
  double stiffness = 0.0;          ///< a linear curve's slope instead of k1, when > 0 [N]
  double curvature = 0.0;          ///< k2: quadratic in [-1, 1], exponential != 0 [-]
};

/// Vortex-induced vibration across the flow (the synchronisation model): every internal node
/// carries the phase phi of its vortex shedding, phi' = 2 pi (cF + dF sin(phi_y - phi)) |u_n| / d,
/// which locks onto the phase phi_y of the node's own motion across the flow when its frequency
/// is within the range cF +- dF (as a Strouhal number); the shedding pulls the node across the
/// flow with the lift 1/2 rho d Cl |u_n|^2 cos(phi) per length, u_n the water's velocity
/// relative to the node normal to the line. phi_y = atan2(-a_y / a_rms, v_y / v_rms) from the
/// node's velocity and acceleration across the flow and their running RMS over `rms_window`.
struct Viv {
  double Cl = 0.0;            ///< lift coefficient on the diameter [-]; 0: no VIV
  double cF = 0.18;           ///< centre of the synchronisation range, a Strouhal number [-]
  double dF = 0.08;           ///< half-width of the range [-]
  double rms_window = 0.05;   ///< time constant of the running mean squares [s]
};

struct LineType {
  std::string name;
  double diameter = 0.0;         ///< volume-equivalent diameter d [m]
  double mass_per_length = 0.0;  ///< dry mass per unit unstretched length w [kg/m]
  double EA = 0.0;               ///< axial stiffness [N], used when EA_table is empty
  core::Curve EA_table;          ///< axial tension [N] against strain [-]; tension-only either way
  /// Internal axial damping. BA >= 0: coefficient [N s] multiplying the strain rate.
  /// BA < 0: -BA is the damping ratio of a segment's axial mode (-1 = critical).
  double BA = 0.0;
  core::Curve BA_table;  ///< damping force [N] against strain rate [1/s], replaces BA when set
  double Cd = 0.0;       ///< transverse drag coefficient on the diameter [-]
  double Ca = 0.0;       ///< transverse added-mass coefficient [-]
  double CdAx = 0.0;     ///< tangential drag coefficient on the circumference pi*d [-]
  double CaAx = 0.0;     ///< tangential added-mass coefficient [-]
  double EI = 0.0;       ///< bending stiffness [N m^2]; 0 means no bending
  double breaking_strength = 0.0;  ///< minimum breaking load [N]; 0 means not given
  /// Viscoelastic (EA_dynamic > 0): each segment is a static branch, a spring EA_1 with BA in
  /// parallel, in series with a dynamic one, the spring EA_2 = EA_dynamic + EA_dynamic_slope x
  /// the static branch's tension with BA_dynamic in parallel; EA_1 makes the two springs in
  /// series EA, the static stiffness. The static branch's stretch is a state of the segment.
  double EA_dynamic = 0.0;        ///< [N]; 0: elastic
  double EA_dynamic_slope = 0.0;  ///< [-]: dynamic stiffness gained per newton of mean tension
  double BA_dynamic = 0.0;        ///< [N s]
  bool viscoelastic() const { return EA_dynamic > 0.0; }
  WorkingCurve working_curve;  ///< a Syrope rope's (viscoelastic, EA_table its original curve)
  bool syrope() const { return working_curve.shape != WorkingCurve::Shape::kNone; }
  Viv viv;  ///< vortex-induced vibration across the flow (Cl > 0)
  bool hasViv() const { return viv.Cl > 0.0; }

  /// Largest tangent axial stiffness the line can reach [N]: EA, or the table's steepest slope;
  /// a Syrope rope's dynamic stiffness at its table's largest tension, which bounds its working
  /// curves' slopes too (the reader checks them against it).
  double maxAxialStiffness() const {
    if (syrope()) return EA_dynamic + EA_dynamic_slope * EA_table.y().back();
    return EA_table.empty() ? EA : EA_table.maxSlope();
  }
};

}  // namespace moorfarm::model
