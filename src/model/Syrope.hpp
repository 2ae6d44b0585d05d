#pragma once
// The Syrope model of a polyester rope (model/LineType.hpp, WorkingCurve): the curves that tie
// a viscoelastic segment's static-branch strain z to the mean tension it carries.
//
// A segment is a static branch (tension T_m(z), the dashpot BA beside it) in series with a
// dynamic branch whose stiffness grows with the load it carries, EA_d(T) = alpha + beta T
// (LineType::EA_dynamic and EA_dynamic_slope). Loaded so slowly that nothing flows between
// the branches, the dynamic branch carrying T is stretched by D(T) = integral_0^T dT' /
// EA_d(T') = ln(1 + beta T / alpha) / beta, so a curve of tension against total strain eps(T)
// (the original working curve, or a working curve) is the static branch's curve
// z(T) = eps(T) - D(T). Which curve: the original one while z is at or beyond the largest
// static strain the segment has reached, z_max (its memory: Tmax = T on the original curve at
// z_max), and the working curve of Tmax below it. Faster, the dynamic branch answers about the
// mean tension with its stiffness there: the segment's force is T_m + EA_d(T_m) (e - z -
// D(T_m)) + BA_d (e' - z') = T_m + BA z', which sets the flow z'.
//
// T_m(z) is exact for the curves as defined (the table linear between its rows, the working
// curve's closed form): a safeguarded Newton iteration on a function that rises monotonically,
// because every curve is softer than the dynamic stiffness (the reader checks it).
#include <vector>

#include "core/Curve.hpp"
#include "model/LineType.hpp"

namespace moorfarm::model {

class SyropeCurves {
 public:
  /// `type`: a Syrope rope (LineType::syrope()), checked by the reader.
  explicit SyropeCurves(const LineType& type);

  /// The working curve of a largest mean tension Tmax: its ends eps_min (zero tension) and
  /// eps_max (Tmax, on the original curve) [-].
  struct Working {
    double tmax = 0.0, eps_min = 0.0, eps_max = 0.0;
  };
  Working working(double tmax) const;

  /// The dynamic branch's stiffness while it carries T [N].
  double dynamicEA(double T) const { return alpha_ + beta_ * (T > 0.0 ? T : 0.0); }
  /// Its stretch carrying T, D(T) [-].
  double dynamicStrain(double T) const;
  /// The original curve's total strain at tension T >= 0 [-] (linear in its table).
  double originalStrain(double T) const;
  /// The static branch's strain on the original curve at tension T, z(T) = eps(T) - D(T) [-].
  double originalSlowStrain(double T) const { return originalStrain(T) - dynamicStrain(T); }
  /// The static branch's tension at strain z on the original curve (0 below its start) [N].
  double originalTension(double z, double* slope = nullptr) const;

  /// The static branch's tension at strain z with memory z_max (w the working curve of z_max's
  /// Tmax), and with `slope` its tangent dT_m/dz [N].
  double meanTension(double z, double z_max, const Working& w, double* slope = nullptr) const;
  /// The static branch's strain at rest carrying T (its curve for Tmax w.tmax) [-].
  double slowStrain(double T, const Working& w) const;
  /// The tension of a segment at rest at total strain e: the working curve below w.eps_max,
  /// the original curve beyond [N].
  double restTension(double e, const Working& w) const;

  /// The stiffest the static branch gets, dT_m/dz [N]: on the original curve from tension
  /// t_lower (the least memory's Tmax: below it the curve is never used) up to t_upper (at its
  /// pieces' ends), and on the working curves of Tmax `low` and `high` (at 65 points each).
  double stiffest(double t_lower, double t_upper, const Working& low, const Working& high) const;

  /// The first place (a tension) where a curve a segment with a largest mean tension of at
  /// least tmax0 can be on is not softer than the dynamic stiffness, or a negative number when
  /// none: the original curve's pieces beyond tmax0, and the working curves of tmax0 and of
  /// the table's tensions beyond it (and halfway between them) at 65 points each. `what` says
  /// which. A curve as stiff would leave the static branch's strain falling as its tension
  /// rises, and T_m(z) undefined.
  double firstStiffPlace(double tmax0, const char** what) const;

 private:
  double shape(double xi) const;       // T / Tmax at xi
  double shapeSlope(double xi) const;  // d(T / Tmax)/d xi
  double shapeInverse(double u) const;  // xi at T / Tmax = u

  WorkingCurve wc_;
  core::Curve strain_of_;  // the original curve read the other way: total strain against tension
  core::Curve tension_of_;  // and as given (its end pieces extend beyond it)
  std::vector<double> eps_, ten_, z_;  // the original curve's rows and their static strains
  double alpha_, beta_;
};

}  // namespace moorfarm::model
