#pragma once
// The seabed's height over a rectilinear grid in x and y (environment.seabed.bathymetry):
// bilinear in each cell, held beyond the grid's edges. Without one the seabed is the plane
// z = -depth (Environment::seabedAt).
#include <vector>

namespace moorfarm::env {

class Bathymetry {
 public:
  Bathymetry() = default;
  /// x, y: strictly increasing (at least one value each); z[ix * y.size() + iy]: the seabed's
  /// height there [m] (negative below the still surface). Throws std::invalid_argument if the
  /// sizes do not match.
  Bathymetry(std::vector<double> x, std::vector<double> y, std::vector<double> z);
  bool active() const { return !z_.empty(); }
  /// The seabed's height at (x, y) [m].
  double height(double x, double y) const;
  /// The height, and its slopes dz/dx and dz/dy there (those of the cell's bilinear patch; 0
  /// along an axis where the grid is held, beyond it or with one value).
  double height(double x, double y, double& dzdx, double& dzdy) const;
  /// The highest the seabed reaches over the rectangle [x0, x1] x [y0, y1]: the largest
  /// corner of the cells it overlaps (a bilinear patch lies within its corners' range), so
  /// never below the true highest.
  double highestIn(double x0, double x1, double y0, double y1) const;
  /// The mean of the grid's heights [m].
  double mean() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  double at(std::size_t ix, std::size_t iy) const { return z_[ix * y_.size() + iy]; }
  std::vector<double> x_, y_, z_;
};

}  // namespace moorfarm::env
