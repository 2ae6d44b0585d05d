#pragma once
// The elastic catenary of a uniform line hanging between two points (Irvine), optionally lying
// partly on a flat seabed with Coulomb friction. Used for initial line shapes and as the
// analytic reference the statics are checked against.
namespace moorfarm::model {

struct CatenaryProblem {
  double span_x = 0.0;     ///< horizontal distance from the lower end to the upper end [m]
  double span_z = 0.0;     ///< height of the upper end above the lower end [m], >= 0
  double length = 0.0;     ///< unstretched length L [m]
  double weight = 0.0;     ///< wet weight per unit length w [N/m], > 0
  double EA = 0.0;         ///< axial stiffness [N]
  bool seabed = false;     ///< the lower end lies on the seabed, so the line may touch down
  double friction = 0.0;   ///< seabed friction coefficient CB [-]
};

struct CatenarySolution {
  bool converged = false;
  double H = 0.0;          ///< horizontal force at the upper end [N]
  double V = 0.0;          ///< vertical force at the upper end [N]
  double H_lower = 0.0;    ///< horizontal force at the lower end [N]
  double V_lower = 0.0;    ///< vertical force at the lower end [N]
  double grounded = 0.0;   ///< length lying on the seabed [m]
  int iterations = 0;

  /// Position (horizontal, vertical) relative to the lower end of the point at unstretched arc
  /// length s from the lower end (friction is ignored in the shape of the grounded part).
  void shapeAt(const CatenaryProblem& p, double s, double& x, double& z) const;
};

/// Newton iteration on (H, V) to 1e-10 of the spans.
CatenarySolution solveCatenary(const CatenaryProblem& p);

/// The spans (x, z) the catenary equations give for end forces (H, V): the residual function.
void catenarySpans(const CatenaryProblem& p, double H, double V, double& x, double& z);

}  // namespace moorfarm::model
