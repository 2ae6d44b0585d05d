#include "env/Bathymetry.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace moorfarm::env {
namespace {

/// Along a grid axis g at v: the cell [g[i], g[i + 1]] it is in (the nearest one beyond the
/// ends), the weight s of g[i + 1], and whether the value is held there (beyond the ends, or an
/// axis of one value: i = 0 and s = 0 then).
struct Cell {
  std::size_t i = 0;
  double s = 0.0;
  bool held = true;
};
Cell locate(const std::vector<double>& g, double v) {
  Cell c;
  if (g.size() == 1) return c;
  if (v < g.front()) return c;
  if (v > g.back()) {
    c.i = g.size() - 2, c.s = 1.0;
    return c;
  }
  c.i = std::min(static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1, g.size() - 2);
  c.s = (v - g[c.i]) / (g[c.i + 1] - g[c.i]);
  c.held = false;
  return c;
}

/// The indices of the grid values bracketing [lo, hi]: those of the cells the interval
/// overlaps (one index where it lies beyond an end).
void span(const std::vector<double>& g, double lo, double hi, std::size_t& first, std::size_t& last) {
  const Cell a = locate(g, lo), b = locate(g, hi);
  first = a.s < 1.0 ? a.i : a.i + 1;
  last = b.s > 0.0 ? b.i + 1 : b.i;
}

}  // namespace

Bathymetry::Bathymetry(std::vector<double> x, std::vector<double> y, std::vector<double> z)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)) {
  for (const auto* a : {&x_, &y_}) {
    if (a->empty()) throw std::invalid_argument("a bathymetry's axis has no values");
    for (std::size_t k = 1; k < a->size(); ++k)
      if (!((*a)[k] > (*a)[k - 1])) throw std::invalid_argument("a bathymetry's axis must increase strictly");
  }
  if (z_.size() != x_.size() * y_.size()) throw std::invalid_argument("a bathymetry needs one height per grid point");
}

double Bathymetry::height(double x, double y) const {
  double dx, dy;
  return height(x, y, dx, dy);
}

double Bathymetry::height(double x, double y, double& dzdx, double& dzdy) const {
  const Cell cx = locate(x_, x), cy = locate(y_, y);
  const std::size_t i = cx.i, j = cy.i, i1 = x_.size() > 1 ? i + 1 : i, j1 = y_.size() > 1 ? j + 1 : j;
  const double s = cx.s, t = cy.s;
  const double z00 = at(i, j), z10 = at(i1, j), z01 = at(i, j1), z11 = at(i1, j1);
  // z = z00 (1-s)(1-t) + z10 s (1-t) + z01 (1-s) t + z11 s t, s and t linear in x and y.
  dzdx = cx.held ? 0.0 : ((z10 - z00) * (1.0 - t) + (z11 - z01) * t) / (x_[i1] - x_[i]);
  dzdy = cy.held ? 0.0 : ((z01 - z00) * (1.0 - s) + (z11 - z10) * s) / (y_[j1] - y_[j]);
  return (1.0 - t) * ((1.0 - s) * z00 + s * z10) + t * ((1.0 - s) * z01 + s * z11);
}

double Bathymetry::highestIn(double x0, double x1, double y0, double y1) const {
  std::size_t i0, i1, j0, j1;
  span(x_, std::min(x0, x1), std::max(x0, x1), i0, i1);
  span(y_, std::min(y0, y1), std::max(y0, y1), j0, j1);
  double top = at(i0, j0);
  for (std::size_t i = i0; i <= i1; ++i)
    for (std::size_t j = j0; j <= j1; ++j) top = std::max(top, at(i, j));
  return top;
}

double Bathymetry::mean() const { return std::accumulate(z_.begin(), z_.end(), 0.0) / static_cast<double>(z_.size()); }

}  // namespace moorfarm::env
