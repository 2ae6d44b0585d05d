#pragma once
// A piecewise-linear lookup table y(x), used for strain->tension and strain-rate->damping curves.
#include <vector>

namespace moorfarm::core {

class Curve {
 public:
  Curve() = default;
  /// x strictly increasing (the YAML reader checks this and reports where it is not).
  Curve(std::vector<double> x, std::vector<double> y);

  /// Linear interpolation inside the table and linear extrapolation with the end slopes outside.
  double operator()(double x) const;
  /// Largest slope dy/dx over the table: the stiffest the curve gets (for the stable time step).
  double maxSlope() const;
  /// The slopes of the table's pieces that [a, b] overlaps (the end pieces also beyond the
  /// table, where they extrapolate), in table order.
  std::vector<double> slopesOver(double a, double b) const;
  bool empty() const { return x_.empty(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_;
};

}  // namespace moorfarm::core
