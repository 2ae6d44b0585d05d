#include "core/Curve.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace moorfarm::core {

Curve::Curve(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
}

double Curve::operator()(double x) const {
  // Segment k spans [x_k, x_{k+1}]; clamp to the end segments so the end slopes extrapolate.
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - x_.begin(), 1)) - 1;
  k = std::min(k, x_.size() - 2);
  const double s = (x - x_[k]) / (x_[k + 1] - x_[k]);
  return y_[k] + s * (y_[k + 1] - y_[k]);
}

double Curve::maxSlope() const {
  double m = 0.0;
  for (std::size_t k = 0; k + 1 < x_.size(); ++k)
    m = std::max(m, (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]));
  return m;
}

std::vector<double> Curve::slopesOver(double a, double b) const {
  std::vector<double> out;
  const std::size_t pieces = x_.size() - 1;
  for (std::size_t k = 0; k < pieces; ++k) {
    const double lo = k == 0 ? -std::numeric_limits<double>::infinity() : x_[k];
    const double hi = k + 1 == pieces ? std::numeric_limits<double>::infinity() : x_[k + 1];
    if (b >= lo && a <= hi) out.push_back((y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]));
  }
  return out;
}

}  // namespace moorfarm::core
