#include "env/Waves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/Error.hpp"

namespace moorfarm::env {

double waveNumber(double omega, double depth, double g) {
  const double k0 = omega * omega / g;  // deep water
  if (!(depth > 0.0) || k0 * depth > 40.0) return k0;  // tanh(40) = 1 to 1e-34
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
  pack();
  double k_min = std::numeric_limits<double>::infinity();
  for (double k : k_) k_min = std::min(k_min, k);
  for (double a : amp_) amp_sum_ += a;  // no crest rises above this
  quiet_below_ = spec.cutoff > 0.0 ? std::max(-depth_, std::log(spec.cutoff) / k_min) : -depth_;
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
  amp_.push_back(a);
  omega_.push_back(w);
  k_.push_back(waveNumber(w, depth_, gravity_));
  heading_.push_back(heading);
  phase_.push_back(phase);
}

void WaveField::pack() {
  // Sorted by wave number, so a deep node can stop at the first component that has decayed
  // below the cutoff (every later one has decayed more).
  std::vector<std::size_t> order(amp_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return k_[p] < k_[q]; });
  auto sorted = [&](std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[order[i]];
    v = out;
  };
  sorted(amp_), sorted(omega_), sorted(k_), sorted(heading_), sorted(phase_);
  // Padded to whole blocks of kBlock with zero-amplitude components (they add exact zeros).
  const auto n = static_cast<Eigen::Index>(amp_.size());
  const Eigen::Index padded = (n + kBlock - 1) / kBlock * kBlock;
  auto arr = [&](const std::vector<double>& v, double fill) {
    Eigen::ArrayXd out = Eigen::ArrayXd::Constant(padded, fill);
    out.head(n) = Eigen::Map<const Eigen::ArrayXd>(v.data(), n);
    return out;
  };
  a_ = arr(amp_, 0.0), w_ = arr(omega_, omega_.back()), kk_ = arr(k_, k_.back()), ph_ = arr(phase_, 0.0);
  const Eigen::ArrayXd hd = arr(heading_, 0.0);
  cos_h_ = hd.cos(), sin_h_ = hd.sin();
  kx_ = kk_ * cos_h_, ky_ = kk_ * sin_h_;
  aw_ = a_ * w_, aw2_ = a_ * w_ * w_;
  // 1 / (1 - exp(-2 k h)): with it, C and S stay finite for any k h.
  inv_1m_e2kh_.resize(padded);
  for (Eigen::Index i = 0; i < padded; ++i) inv_1m_e2kh_[i] = 1.0 / -std::expm1(-2.0 * kk_[i] * depth_);
}

namespace {
using Block = Eigen::Array<double, WaveField::kBlock, 1>;  // on the stack: no allocation per call
Eigen::Map<const Block> block(const Eigen::ArrayXd& a, Eigen::Index i) { return Eigen::Map<const Block>(a.data() + i); }
}  // namespace

double WaveField::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (Eigen::Index i = 0; i < a_.size(); i += kBlock)
    eta += (block(a_, i) * (block(kx_, i) * x + block(ky_, i) * y + (block(ph_, i) - block(w_, i) * t)).cos()).sum();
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
  // C = (e^{kz} + e^{-k(z+2h)}) / (1 - e^{-2kh}), S likewise with a minus: both exponents
  // are <= 0, so nothing overflows at any depth.
  double uh_x = 0.0, uh_y = 0.0, w = 0.0, ah_x = 0.0, ah_y = 0.0, aw = 0.0;
  const double log_cutoff = spec_.cutoff > 0.0 ? std::log(spec_.cutoff) : -1e300;
  for (Eigen::Index i = 0; i < a_.size(); i += kBlock) {
    if (kk_[i] * z < log_cutoff) break;  // this block and all after it have decayed below the cutoff
    const Block theta = block(kx_, i) * r.x() + block(ky_, i) * r.y() + (block(ph_, i) - block(w_, i) * t);
    const Block c = theta.cos(), s = theta.sin();
    const Block up = (block(kk_, i) * z).exp(), down = (-block(kk_, i) * (z + 2.0 * depth_)).exp();
    const Block C = (up + down) * block(inv_1m_e2kh_, i), S = (up - down) * block(inv_1m_e2kh_, i);
    const Block horiz = block(aw_, i) * C * c, hacc = block(aw2_, i) * C * s;
    uh_x += (horiz * block(cos_h_, i)).sum(), uh_y += (horiz * block(sin_h_, i)).sum();
    w += (block(aw_, i) * S * s).sum();
    ah_x += (hacc * block(cos_h_, i)).sum(), ah_y += (hacc * block(sin_h_, i)).sum();
    aw -= (block(aw2_, i) * S * c).sum();
  }
  u = Vec3(uh_x, uh_y, w);
  a = Vec3(ah_x, ah_y, aw);
}

}  // namespace moorfarm::env
