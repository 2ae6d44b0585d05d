#include "env/Waves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/Error.hpp"

namespace moorfarm::env {

double waveNumber(double omega, double depth, double g) {
  const double k0 = omega * omega / g;  // deep water
  if (!(depth > 0.0) || !std::isfinite(depth) || k0 * depth > 40.0) return k0;  // tanh(40) = 1 to 1e-34
  // Newton on f(k) = g k tanh(k h) - w^2 from Eckart's approximation k0 / sqrt(tanh(k0 h)).
  double k = k0 / std::sqrt(std::tanh(k0 * depth));
  for (int it = 0; it < 100; ++it) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1.0 - th * th);
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-16 * k) break;
  }
  return k;
}

WaveField::WaveField(const WaveSpec& spec, double depth, double gravity)
    : spec_(spec), depth_(depth), gravity_(gravity) {
  using Kind = WaveSpec::Kind;
  if (spec.kind == Kind::None) return;
  if (spec.kind == Kind::Regular) {
    add(0.5 * spec.height, 2.0 * kPi / spec.period, spec.heading, spec.phase);
  } else {
    // Equally spaced frequencies over [w_min, w_max]; each one's energy S(w) dw split over
    // the spreading directions; random phases from the seed alone (the top 53 bits of a
    // 64-bit Mersenne twister: the same phases on every platform and library).
    const double wp = 2.0 * kPi / spec.tp;
    const double w0 = spec.w_min_factor * wp, w1 = spec.w_max_factor * wp;
    const int n = spec.components, nd = spec.spreading > 0.0 ? std::max(1, spec.directions) : 1;
    const double dw = (w1 - w0) / n;
    // Normalise the discrete spectrum to m0 = Hs^2 / 16 exactly.
    double m0 = 0.0;
    for (int i = 0; i < n; ++i) m0 += spectrum(w0 + (i + 0.5) * dw) * dw;
    norm_ = spec.hs * spec.hs / 16.0 / m0;
    std::vector<double> dirs, weights;
    double wsum = 0.0;
    for (int j = 0; j < nd; ++j) {
      const double rel = nd == 1 ? 0.0 : -0.5 * kPi + (j + 0.5) * kPi / nd;
      dirs.push_back(spec.heading + rel);
      weights.push_back(nd == 1 ? 1.0 : std::pow(std::cos(rel), 2.0 * spec.spreading));
      wsum += weights.back();
    }
    std::mt19937_64 rng(spec.seed);
    for (int i = 0; i < n; ++i) {
      const double w = w0 + (i + 0.5) * dw;
      const double energy = spectrum(w) * dw;
      for (int j = 0; j < nd; ++j) {
        const double phase = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 * kPi;
        add(std::sqrt(2.0 * energy * weights[j] / wsum), w, dirs[j], phase);
      }
    }
  }
  double k_min = std::numeric_limits<double>::infinity();
  for (double k : k_) k_min = std::min(k_min, k);
  for (double a : amp_) amp_sum_ += a;  // no crest rises above this
  quiet_below_ = std::max(-depth_, std::log(1e-4) / k_min);
}

double WaveField::spectrum(double w) const {
  using Kind = WaveSpec::Kind;
  if (spec_.kind != Kind::Jonswap && spec_.kind != Kind::PiersonMoskowitz) return 0.0;
  // Pierson-Moskowitz in Hs and Tp; JONSWAP multiplies it by gamma^r (and the whole is
  // scaled to the requested Hs over the discretised range by norm_).
  const double wp = 2.0 * kPi / spec_.tp, hs = spec_.hs;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4));
  if (spec_.kind == Kind::PiersonMoskowitz) return norm_ * pm;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double r = std::exp(-(w - wp) * (w - wp) / (2.0 * sigma * sigma * wp * wp));
  return norm_ * pm * std::pow(spec_.gamma, r);
}

void WaveField::add(double a, double w, double heading, double phase) {
  const double k = waveNumber(w, depth_, gravity_);
  amp_.push_back(a);
  omega_.push_back(w);
  k_.push_back(k);
  heading_.push_back(heading);
  cos_h_.push_back(std::cos(heading));
  sin_h_.push_back(std::sin(heading));
  kx_.push_back(k * std::cos(heading));
  ky_.push_back(k * std::sin(heading));
  phase_.push_back(phase);
  aw_.push_back(a * w);
  aw2_.push_back(a * w * w);
  // 1 / (1 - exp(-2 k h)): with it, C and S stay finite for any k h.
  inv_1m_e2kh_.push_back(1.0 / -std::expm1(-2.0 * k * depth_));
}

double WaveField::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (std::size_t i = 0; i < amp_.size(); ++i) eta += amp_[i] * std::cos(kx_[i] * x + ky_[i] * y - omega_[i] * t + phase_[i]);
  return eta;
}

void WaveField::kinematics(const Vec3& r, double t, Vec3& u, Vec3& a) const {
  u.setZero();
  a.setZero();
  if (amp_.empty() || r.z() < quiet_below_) return;
  double z = std::min(r.z(), 0.0);
  if (r.z() > -amp_sum_ || spec_.stretching == WaveSpec::Stretching::Wheeler) {
    // Near the surface: out of the water above it; Wheeler maps [-h, eta] onto [-h, 0].
    const double eta = elevation(r.x(), r.y(), t);
    if (r.z() > eta) return;
    if (spec_.stretching == WaveSpec::Stretching::Wheeler) z = (r.z() - eta) * depth_ / (depth_ + eta);
  }
  const double h = depth_;
  double uh_x = 0.0, uh_y = 0.0, w = 0.0, ah_x = 0.0, ah_y = 0.0, aw = 0.0;
  for (std::size_t i = 0; i < amp_.size(); ++i) {
    const double theta = kx_[i] * r.x() + ky_[i] * r.y() - omega_[i] * t + phase_[i];
    const double c = std::cos(theta), s = std::sin(theta);
    // C = e^{kz} (1 + e^{-2k(z+h)}) / (1 - e^{-2kh}), S likewise with a minus.
    const double e = std::exp(k_[i] * z), e2 = std::exp(-2.0 * k_[i] * (z + h));
    const double C = e * (1.0 + e2) * inv_1m_e2kh_[i], S = e * (1.0 - e2) * inv_1m_e2kh_[i];
    const double horiz = aw_[i] * C * c, hacc = aw2_[i] * C * s;
    uh_x += horiz * cos_h_[i], uh_y += horiz * sin_h_[i];
    ah_x += hacc * cos_h_[i], ah_y += hacc * sin_h_[i];
    w += aw_[i] * S * s;
    aw += -aw2_[i] * S * c;
  }
  u = Vec3(uh_x, uh_y, w);
  a = Vec3(ah_x, ah_y, aw);
}

}  // namespace moorfarm::env
