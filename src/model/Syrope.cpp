#include "model/Syrope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moorfarm::model {
namespace {

/// The root of an increasing function h on [lo, hi] (hi may be infinite) from x: Newton's
/// steps, and bisection whenever a step leaves the bracket that the signs of h keep. `eval`
/// returns h and sets its derivative. To the last bits of x.
template <class Eval>
double increasingRoot(Eval eval, double lo, double hi, double x) {
  for (int it = 0; it < 100; ++it) {
    double dh = 0.0;
    const double h = eval(x, dh);
    if (h == 0.0) return x;
    (h < 0.0 ? lo : hi) = x;
    double next = dh > 0.0 ? x - h / dh : std::numeric_limits<double>::quiet_NaN();
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : x + std::max(std::abs(x), 1.0);
    const bool done = std::abs(next - x) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), 1e-300);
    x = next;
    if (done || !(hi > lo)) break;
  }
  return x;
}

}  // namespace

SyropeCurves::SyropeCurves(const LineType& type)
    : wc_(type.working_curve), strain_of_(type.EA_table.y(), type.EA_table.x()), tension_of_(type.EA_table),
      eps_(type.EA_table.x()), ten_(type.EA_table.y()), alpha_(type.EA_dynamic), beta_(type.EA_dynamic_slope) {
  z_.resize(eps_.size());
  for (std::size_t k = 0; k < eps_.size(); ++k) z_[k] = eps_[k] - dynamicStrain(ten_[k]);
}

double SyropeCurves::dynamicStrain(double T) const {
  if (!(T > 0.0)) return 0.0;
  return beta_ > 0.0 ? std::log1p(beta_ * T / alpha_) / beta_ : T / alpha_;
}

double SyropeCurves::originalStrain(double T) const { return strain_of_(T); }

double SyropeCurves::originalTension(double z, double* slope) const {
  if (slope) *slope = 0.0;
  if (z <= originalStrain(0.0)) return 0.0;  // short of the curve's zero tension: slack
  // The piece that holds z; the first and last pieces extend beyond the table.
  const auto it = std::upper_bound(z_.begin(), z_.end(), z);
  const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - z_.begin(), 1) - 1, z_.size() - 2);
  const double s = (ten_[k + 1] - ten_[k]) / (eps_[k + 1] - eps_[k]);  // the piece's slope [N]
  // On the piece eps = eps_k + (T - T_k) / s, so z(T) = eps_k + (T - T_k) / s - D(T).
  auto h = [&](double T, double& dh) {
    dh = 1.0 / s - 1.0 / dynamicEA(T);
    return eps_[k] + (T - ten_[k]) / s - dynamicStrain(T) - z;
  };
  const bool last = k + 2 == z_.size();
  const double guess = ten_[k] + (z - z_[k]) / (z_[k + 1] - z_[k]) * (ten_[k + 1] - ten_[k]);
  const double lo = k == 0 ? 0.0 : ten_[k];
  const double T = increasingRoot(h, lo, last ? std::numeric_limits<double>::infinity() : ten_[k + 1],
                                  std::max(guess, lo));
  if (slope) {
    double dh = 0.0;
    h(T, dh);
    *slope = 1.0 / dh;
  }
  return T;
}

SyropeCurves::Working SyropeCurves::working(double tmax) const {
  Working w;
  const double eps0 = eps_.front();
  if (!(tmax > 0.0)) {
    w.eps_min = w.eps_max = originalStrain(0.0);
    return w;
  }
  w.tmax = tmax;
  w.eps_max = originalStrain(tmax);
  w.eps_min = wc_.stiffness > 0.0 ? w.eps_max - tmax / wc_.stiffness : eps0 + wc_.unloaded_fraction * (w.eps_max - eps0);
  return w;
}

double SyropeCurves::shape(double xi) const {
  const double k2 = wc_.curvature;
  switch (wc_.shape) {
    case WorkingCurve::Shape::kQuadratic:
      return xi * (k2 * xi + 1.0 - k2);
    case WorkingCurve::Shape::kExponential:
      return std::expm1(k2 * xi) / std::expm1(k2);
    default:
      return xi;
  }
}

double SyropeCurves::shapeSlope(double xi) const {
  const double k2 = wc_.curvature;
  switch (wc_.shape) {
    case WorkingCurve::Shape::kQuadratic:
      return 2.0 * k2 * xi + 1.0 - k2;
    case WorkingCurve::Shape::kExponential:
      return k2 * std::exp(k2 * xi) / std::expm1(k2);
    default:
      return 1.0;
  }
}

double SyropeCurves::shapeInverse(double u) const {
  const double k2 = wc_.curvature;
  switch (wc_.shape) {
    case WorkingCurve::Shape::kQuadratic:
      // k2 xi^2 + (1 - k2) xi = u, the root in [0, 1], written to keep its digits as k2 -> 0.
      return 2.0 * u / ((1.0 - k2) + std::sqrt((1.0 - k2) * (1.0 - k2) + 4.0 * k2 * u));
    case WorkingCurve::Shape::kExponential:
      return std::log1p(u * std::expm1(k2)) / k2;
    default:
      return u;
  }
}

double SyropeCurves::meanTension(double z, double z_max, const Working& w, double* slope) const {
  if (z >= z_max || !(w.tmax > 0.0)) return originalTension(z, slope);
  if (slope) *slope = 0.0;
  if (z <= w.eps_min) return 0.0;  // below the working curve's zero: the branch is slack
  // On the working curve eps = eps_min + span xi carries T = Tmax f(xi): z = eps - D(T).
  const double span = w.eps_max - w.eps_min;
  auto h = [&](double xi, double& dh) {
    const double T = w.tmax * shape(xi);
    dh = span - w.tmax * shapeSlope(xi) / dynamicEA(T);
    return w.eps_min + span * xi - dynamicStrain(T) - z;
  };
  const double z_top = w.eps_max - dynamicStrain(w.tmax);
  const double xi = increasingRoot(h, 0.0, 1.0, std::clamp((z - w.eps_min) / (z_top - w.eps_min), 0.0, 1.0));
  if (slope) {
    double dh = 0.0;
    h(xi, dh);
    *slope = w.tmax * shapeSlope(xi) / dh;
  }
  return w.tmax * shape(xi);
}

double SyropeCurves::slowStrain(double T, const Working& w) const {
  if (T >= w.tmax) return originalSlowStrain(T);
  if (!(T > 0.0)) return w.eps_min;
  return w.eps_min + (w.eps_max - w.eps_min) * shapeInverse(T / w.tmax) - dynamicStrain(T);
}

double SyropeCurves::restTension(double e, const Working& w) const {
  if (w.tmax > 0.0 && e < w.eps_max)
    return e <= w.eps_min ? 0.0 : w.tmax * shape((e - w.eps_min) / (w.eps_max - w.eps_min));
  return std::max(0.0, tension_of_(e));
}

double SyropeCurves::stiffest(double t_lower, double t_upper, const Working& low, const Working& high) const {
  double most = 0.0;
  for (std::size_t k = 0; k + 1 < ten_.size() && (k == 0 || ten_[k] <= t_upper); ++k) {
    if (k + 2 < ten_.size() && ten_[k + 1] < t_lower) continue;
    const double s = (ten_[k + 1] - ten_[k]) / (eps_[k + 1] - eps_[k]);
    for (const double T : {std::max(ten_[k], t_lower), ten_[k + 1]}) most = std::max(most, 1.0 / (1.0 / s - 1.0 / dynamicEA(T)));
  }
  for (const Working* w : {&low, &high}) {
    const double span = w->eps_max - w->eps_min;
    if (w->tmax > 0.0 && span > 0.0)
      for (int j = 0; j <= 64; ++j) {
        const double xi = j / 64.0, slope = w->tmax * shapeSlope(xi);
        most = std::max(most, slope / (span - slope / dynamicEA(w->tmax * shape(xi))));
      }
  }
  return most;
}

double SyropeCurves::firstStiffPlace(double tmax0, const char** what) const {
  for (std::size_t k = 0; k + 1 < ten_.size(); ++k) {
    if (k + 2 < ten_.size() && ten_[k + 1] <= tmax0) continue;  // never used
    const double s = (ten_[k + 1] - ten_[k]) / (eps_[k + 1] - eps_[k]);
    const double T = std::max(ten_[k], tmax0);
    if (!(s < dynamicEA(T))) {
      *what = "the original working curve (EA's table) at T =";
      return T;
    }
  }
  std::vector<double> tmax{tmax0};
  for (std::size_t k = 0; k < ten_.size(); ++k) {
    if (k > 0) tmax.push_back(0.5 * (ten_[k - 1] + ten_[k]));
    tmax.push_back(ten_[k]);
  }
  for (const double t : tmax) {
    if (!(t > 0.0) || t < tmax0) continue;
    const Working w = working(t);
    const double span = w.eps_max - w.eps_min;
    for (int j = 0; j <= 64; ++j) {
      const double xi = j / 64.0;
      if (!(span > 0.0) || !(t * shapeSlope(xi) / span < dynamicEA(t * shape(xi)))) {
        *what = "the working curve of Tmax =";
        return t;
      }
    }
  }
  return -1.0;
}

}  // namespace moorfarm::model
