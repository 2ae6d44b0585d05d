#include "model/Cylinder.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::model {
namespace {


/// Antiderivatives in x = (depth of a disk's centre below the chord) / R, for x from -1 (dry) to
/// 1 (wet) and continued outside: of the wet area / R^2, of x times it, and of the first moment
/// of the wet area along u, over -(2/3) R^3.
double areaPrimitive(double x) {
  if (x <= -1.0) return 0.0;
  if (x >= 1.0) return M_PI * x;
  const double r = std::sqrt(1.0 - x * x);
  return x * std::acos(-x) + r - r * r * r / 3.0;
}
double areaMomentPrimitive(double x) {
  if (x <= -1.0) return M_PI / 16.0;
  if (x >= 1.0) return M_PI * x * x / 2.0 - M_PI / 16.0;
  const double r = std::sqrt(1.0 - x * x), as = std::asin(x);
  return 0.5 * x * x * std::acos(-x) - 0.25 * (as - x * r) + 0.125 * (x * (2.0 * x * x - 1.0) * r + as);
}
double lateralPrimitive(double x) {
  x = std::clamp(x, -1.0, 1.0);
  return 0.125 * (x * (5.0 - 2.0 * x * x) * std::sqrt(1.0 - x * x) + 3.0 * std::asin(x));
}

}  // namespace

/// zA: end A's height above the water plane; qz: the axis' (A to B) vertical component,
/// sin_tilt = sqrt(1 - qz^2) its tilt from vertical.
WetPart wetPart(double a, double b, double zA, double qz, double sin_tilt, double R) {
  WetPart w;
  const double area = M_PI * R * R;
  if (sin_tilt * R < 1e-12 * std::max(R, 1.0)) {
    // Vertical: each disk is wet or dry; the axis crosses the plane at s0.
    double lo = a, hi = b;
    if (qz == 0.0) {
      if (zA >= 0.0) hi = lo;
    } else {
      const double s0 = -zA / qz;
      if (qz > 0.0) hi = std::min(b, s0);
      else lo = std::max(a, s0);
    }
    if (hi > lo) w.volume = area * (hi - lo), w.axial = 0.5 * area * (hi * hi - lo * lo);
    return w;
  }
  // The disk at s has its centre at depth -(zA + s qz); across the disk that is h(s) = h0 + k s
  // of chord distance, x = h / R.
  const double h0 = -zA / sin_tilt, k = -qz / sin_tilt;
  const double xa = (h0 + k * a) / R, xb = (h0 + k * b) / R;
  // Wholly wet or wholly dry: exact. (The closed form below is a difference of primitives
  // divided by k^2; for a nearly level slice well under the surface it lost every digit: a
  // brace at 17 m depth tilted by 1e-7 rad had its buoyancy's moment wrong by up to 1e5 N m,
  // changing from one evaluation to the next.)
  if (std::min(xa, xb) >= 1.0) {
    w.volume = area * (b - a);
    w.axial = 0.5 * area * (b * b - a * a);
    return w;
  }
  if (std::max(xa, xb) <= -1.0) return w;
  if (std::abs(xb - xa) < 1e-4) {
    // (Nearly) level: the disk at the slice's middle (relative error ~ (xb-xa)^2, below 1e-8
    // here; the closed form's rounding, ~1e-16 / (xb-xa)^2, is below that beyond this bound).
    const double x = std::clamp(0.5 * (xa + xb), -1.0, 1.0), r = std::sqrt(1.0 - x * x);
    const double wet_area = R * R * (std::acos(-x) + x * r);
    w.volume = wet_area * (b - a);
    // The first moment keeps the wet area's slope along the slice (d area / dx = 2 R^2 r): the
    // midpoint disk alone is wrong to first order in it (7e-6 of the moment at xb - xa = 1e-4).
    const double slope = 2.0 * R * R * r * (xb - xa) / (b - a);
    w.axial = 0.5 * wet_area * (b * b - a * a) + slope * (b - a) * (b - a) * (b - a) / 12.0;
    w.lateral = -(2.0 / 3.0) * R * R * R * r * r * r * (b - a);
    return w;
  }
  // ds = (R / k) dx; s = (R x - h0) / k.
  const double dG = areaPrimitive(xb) - areaPrimitive(xa);
  const double dH = areaMomentPrimitive(xb) - areaMomentPrimitive(xa);
  w.volume = R * R * R / k * dG;
  w.axial = R * R * R / (k * k) * (R * dH - h0 * dG);
  w.lateral = -(2.0 / 3.0) * std::pow(R, 4) / k * (lateralPrimitive(xb) - lateralPrimitive(xa));
  return w;
}


double wetFraction(double l, double zA, double qz, double R) {
  if (!(l > 0.0) || !(R > 0.0)) return zA + 0.5 * l * qz < 0.0 ? 1.0 : 0.0;
  const double top = std::max(zA, zA + l * qz), bottom = std::min(zA, zA + l * qz);
  const double sin_tilt = std::sqrt(std::max(0.0, 1.0 - qz * qz));
  if (top + R * sin_tilt <= 0.0) return 1.0;  // wholly below the plane
  if (bottom - R * sin_tilt >= 0.0) return 0.0;
  const WetPart w = wetPart(0.0, l, zA, qz, sin_tilt, R);
  return std::clamp(w.volume / (M_PI * R * R * l), 0.0, 1.0);
}

}  // namespace moorfarm::model
