#pragma once
// Material and hydrodynamic properties shared by every line of one type.
#include <string>

#include "core/Curve.hpp"

namespace moorfarm::model {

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

  /// Largest tangent axial stiffness the line can reach [N]: EA, or the table's steepest slope.
  double maxAxialStiffness() const { return EA_table.empty() ? EA : EA_table.maxSlope(); }
};

}  // namespace moorfarm::model
