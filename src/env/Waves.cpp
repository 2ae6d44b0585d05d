// The sea's components (dispersion, spectrum, the field built from a spec) and the sums over
// them: elevation, kinematics and pressure exact, and sample(), a cache's samples at both ends of
// a step (WaveCache.cpp keeps and interpolates them). sample() stays here with the exact sums:
// they and it inline rampAt().
#include "env/Waves.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/Dispatch.hpp"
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

namespace {

/// The largest prime factor of n > 0.
long largestPrimeFactor(long n) {
  long largest = 1;
  for (long p = 2; p * p <= n; ++p)
    while (n % p == 0) largest = p, n /= p;
  return n > 1 ? n : largest;
}

/// X_k = sum_n x_n e^{-i 2 pi k n / N}, k = 0 .. N-1, by Eigen's FFT (kissfft): directly where N
/// has only small prime factors (kissfft's radices), else by Bluestein's chirp transform, a
/// convolution done with FFTs of a power of two >= 2N - 1 (kissfft on a large prime factor
/// is quadratic: 107998 samples, 2 x 53999, took 20 s). `check` of a farm with a 3-hour record
/// at 10 Hz and max_omega 0.5 rad/s: 0.58 s, against 1.9 s with the direct sum over the bins
/// kept (AMD EPYC, the README's build).
std::vector<std::complex<double>> dft(const std::vector<double>& x) {
  using C = std::complex<double>;
  const long n = static_cast<long>(x.size());
  Eigen::FFT<double> fft;
  std::vector<C> out;
  if (largestPrimeFactor(n) <= 7) {
    fft.fwd(out, x);
    return out;
  }
  // e^{-i pi k^2 / N}, the angle's k^2 reduced modulo 2N so that it stays exact.
  auto chirp = [n](long k) {
    const double angle = kPi * static_cast<double>((k * k) % (2 * n)) / static_cast<double>(n);
    return C(std::cos(angle), -std::sin(angle));
  };
  long m = 1;
  while (m < 2 * n - 1) m *= 2;
  std::vector<C> a(static_cast<std::size_t>(m), C(0.0, 0.0)), b(a.size(), C(0.0, 0.0)), fa, fb, conv;
  for (long k = 0; k < n; ++k) a[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(k)] * chirp(k);
  for (long k = 0; k < n; ++k) b[static_cast<std::size_t>(k)] = b[static_cast<std::size_t>((m - k) % m)] = std::conj(chirp(k));
  fft.fwd(fa, a);
  fft.fwd(fb, b);
  for (std::size_t k = 0; k < fa.size(); ++k) fa[k] *= fb[k];
  fft.inv(conv, fa);  // scaled by 1 / m: the circular convolution itself
  out.resize(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = chirp(k) * conv[static_cast<std::size_t>(k)];
  return out;
}

}  // namespace

std::vector<WaveComponent> recordComponents(const std::vector<double>& t, const std::vector<double>& eta, double start,
                                            double step, int count, double max_omega, double heading, double* mean) {
  std::vector<double> x(static_cast<std::size_t>(count));
  std::size_t j = 0;
  for (int n = 0; n < count; ++n) {  // the record at the sample times, linear between its rows, held beyond
    const double tn = start + n * step;
    while (j + 1 < t.size() && t[j + 1] <= tn) ++j;
    x[n] = tn <= t.front()     ? eta.front()
           : j + 1 < t.size() ? eta[j] + (tn - t[j]) / (t[j + 1] - t[j]) * (eta[j + 1] - eta[j])
                              : eta.back();
  }
  double sum = 0.0;
  for (double v : x) sum += v;
  if (mean) *mean = sum / count;
  double swing = 0.0;  // the samples' largest deviation from their mean
  for (double v : x) swing = std::max(swing, std::abs(v - sum / count));
  std::vector<WaveComponent> out;
  if (swing == 0.0) return out;  // a constant record: still water at its mean level
  const double dw = 2.0 * kPi / (count * step);
  const std::vector<std::complex<double>> X = dft(x);
  for (int k = 1; 2 * k <= count && k * dw <= max_omega; ++k) {
    const double re = X[static_cast<std::size_t>(k)].real(), im = X[static_cast<std::size_t>(k)].imag();
    const double a = (2 * k == count ? 1.0 : 2.0) * std::hypot(re, im) / count;
    if (a <= 1e-12 * swing) continue;  // round-off: a constant record's bins are 1e-17, not 0
    out.push_back({k * dw, a, k * dw * start - std::atan2(im, re), heading});
  }
  return out;
}

WaveField::WaveField(const WaveSpec& spec, double depth, double gravity)
    : spec_(spec), depth_(depth), gravity_(gravity) {
  using Kind = WaveSpec::Kind;
  if (spec.kind == Kind::None) return;
  if (spec.kind == Kind::Regular) {
    add(0.5 * spec.height, 2.0 * kPi / spec.period, spec.heading, spec.phase);
  } else if (spec.kind == Kind::Listed) {
    if (spec.listed.empty()) throw InputError("a listed sea (environment.waves type listed) needs a component");
    for (const WaveComponent& c : spec.listed) add(c.amplitude, c.omega, spec.heading + c.heading, c.phase);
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
  // The cache: steps short against the fastest component and a distance short against the
  // shortest wave, so the interpolation errors stay far below the field's own size (Waves
  // tests measure them).
  const double w_max = *std::max_element(omega_.begin(), omega_.end());
  const double k_max = *std::max_element(k_.begin(), k_.end());
  cached_ = spec.kinematics == WaveSpec::Kinematics::Cached && spec.stretching == WaveSpec::Stretching::None;
  cache_step_ = spec.cache_step > 0.0 ? spec.cache_step : 0.5 / w_max;
  inv_cache_step_ = 1.0 / cache_step_;
  cache_distance_ = spec.cache_distance > 0.0 ? spec.cache_distance : 0.05 / k_max;
  cos_wT_ = (w_ * cache_step_).cos(), sin_wT_ = (w_ * cache_step_).sin();
  const double w_min = *std::min_element(omega_.begin(), omega_.end());
  const double peak = spec.kind == Kind::Regular ? spec.period : spec.kind == Kind::Listed ? 2.0 * kPi / w_min : spec.tp;
  ramp_ = spec.ramp >= 0.0 ? spec.ramp : 2.0 * peak;
}

WaveField::Ramp WaveField::rampAt(double t) const {
  if (!(ramp_ > 0.0) || t >= ramp_) return {};
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  const double c = kPi / ramp_, x = c * t;
  return {0.5 * (1.0 - std::cos(x)), 0.5 * c * std::sin(x), 0.5 * c * c * std::cos(x)};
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
  pa_ = aw2_ / kk_;  // the dynamic pressure's scale over rho: g a tanh(k h) = a w^2 / k
  // The weights of sample()'s sums, one row per output, grouped by the product of depth factor
  // and phase they multiply (C cos, C sin, S cos, S sin; see there). With P = a w, and each
  // gradient by its five independent entries (potential flow: symmetric and traceless):
  //   C cos: u_x, u_y, da_x/dt, da_y/dt, da_x/dx, da_x/dy, da_y/dy, p / rho
  //   C sin: a_x, a_y, du_x/dx, du_x/dy, du_y/dy, d(p / rho)/dt
  //   S cos: a_z, du_x/dz, du_y/dz
  //   S sin: u_z, da_z/dt, da_x/dz, da_y/dz
  //   cos, sin (no depth factor): eta; d(eta)/dt, d(eta)/dx, d(eta)/dy
  const Eigen::ArrayXd P = a_ * w_, P2 = P * w_;
  // Rows come in fours (sample()'s sums take four rows at a time): those past the outputs are zero.
  by_Cc_.setZero(8, padded), by_Cs_.setZero(8, padded), by_Sc_.setZero(4, padded), by_Ss_.setZero(4, padded);
  by_sin_.setZero(4, padded), by_cos_.setZero(1, padded);
  auto rows = [](auto& m, std::initializer_list<Eigen::ArrayXd> r) {
    int i = 0;
    for (const Eigen::ArrayXd& v : r) m.row(i++) = v.matrix().transpose();
  };
  rows(by_Cc_, {P * cos_h_, P * sin_h_, -P2 * w_ * cos_h_, -P2 * w_ * sin_h_, P2 * cos_h_ * kx_, P2 * cos_h_ * ky_,
                P2 * sin_h_ * ky_, pa_});
  rows(by_Cs_, {P2 * cos_h_, P2 * sin_h_, -P * cos_h_ * kx_, -P * cos_h_ * ky_, -P * sin_h_ * ky_, pa_ * w_});
  rows(by_Sc_, {-P2, P * cos_h_ * kk_, P * sin_h_ * kk_});
  rows(by_Ss_, {P, -P2 * w_, P2 * cos_h_ * kk_, P2 * sin_h_ * kk_});
  rows(by_sin_, {a_ * w_, -a_ * kx_, -a_ * ky_});
  rows(by_cos_, {a_});
  // 1 / (1 - exp(-2 k h)): with it, C and S stay finite for any k h.
  inv_1m_e2kh_.resize(padded);
  for (Eigen::Index i = 0; i < padded; ++i) inv_1m_e2kh_[i] = 1.0 / -std::expm1(-2.0 * kk_[i] * depth_);
}

namespace {
using Block = Eigen::Array<double, WaveField::kBlock, 1>;  // on the stack: no allocation per call
Eigen::Map<const Block> block(const Eigen::ArrayXd& a, Eigen::Index i) { return Eigen::Map<const Block>(a.data() + i); }
}  // namespace

double WaveField::elevation(double x, double y, double t) const {
  const Ramp ramp = rampAt(t);
  if (ramp.r == 0.0) return 0.0;
  double eta = 0.0;
  for (Eigen::Index i = 0; i < a_.size(); i += kBlock)
    eta += (block(a_, i) * (block(kx_, i) * x + block(ky_, i) * y + (block(ph_, i) - block(w_, i) * t)).cos()).sum();
  return ramp.r * eta;
}

void WaveField::phaseSums(double x, double y, double t, int count, const double* const* re, const double* const* im,
                          double* out) const {
  for (int d = 0; d < count; ++d) out[d] = 0.0;
  for (Eigen::Index i = 0; i < a_.size(); i += kBlock) {
    const Block theta = block(kx_, i) * x + block(ky_, i) * y + (block(ph_, i) - block(w_, i) * t);
    const Block c = theta.cos(), s = theta.sin();
    for (int d = 0; d < count; ++d)
      out[d] += (Eigen::Map<const Block>(re[d] + i) * c + Eigen::Map<const Block>(im[d] + i) * s).sum();
  }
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
  // The ramped field r(t) u: its acceleration r a + r' u.
  const Ramp ramp = rampAt(t);
  u = ramp.r * Vec3(uh_x, uh_y, w);
  a = ramp.r * Vec3(ah_x, ah_y, aw) + ramp.dr * Vec3(uh_x, uh_y, w);
}

double WaveField::pressure(const Vec3& r, double t) const {
  // p / rho = sum g a cosh(k (z + h)) / cosh(k h) cos(theta) = sum (a w^2 / k) C cos(theta),
  // C as in kinematics(); the same depth mapping (Wheeler) and ramp.
  if (amp_.empty() || r.z() < quiet_below_) return 0.0;
  double z = std::min(r.z(), 0.0);
  if (r.z() > -amp_sum_ || spec_.stretching == WaveSpec::Stretching::Wheeler) {
    const double eta = elevation(r.x(), r.y(), t);
    if (r.z() > eta) return 0.0;
    if (spec_.stretching == WaveSpec::Stretching::Wheeler) z = (r.z() - eta) * depth_ / (depth_ + eta);
  }
  double p = 0.0;
  const double log_cutoff = spec_.cutoff > 0.0 ? std::log(spec_.cutoff) : -1e300;
  for (Eigen::Index i = 0; i < a_.size(); i += kBlock) {
    if (kk_[i] * z < log_cutoff) break;
    const Block theta = block(kx_, i) * r.x() + block(ky_, i) * r.y() + (block(ph_, i) - block(w_, i) * t);
    const Block up = (block(kk_, i) * z).exp(), down = (-block(kk_, i) * (z + 2.0 * depth_)).exp();
    p += (block(pa_, i) * (up + down) * block(inv_1m_e2kh_, i) * theta.cos()).sum();
  }
  return rampAt(t).r * p;
}

MOORFARM_HOT void WaveField::sample(const Vec3& r, std::int64_t step, WaveProbe& probe) const {
  // Each component's phase at the step's start from its sine and cosine, at the end by turning
  // them through w T; the field, its time derivatives and its gradient at both times from the
  // same terms. With P, Q the velocity-scale terms a w C (cos, sin) and a w S (cos, sin):
  //   u_h = P_c, u_z = Q_s, a_h = w P_s, a_z = -w Q_c, da_h/dt = -w^2 P_c, da_z/dt = -w^2 Q_s,
  //   d/dx of cos(theta) = -k_x sin(theta), d/dz of C = k S and of S = k C.
  struct End {
    double eta = 0.0, eta_t = 0.0, eta_x = 0.0, eta_y = 0.0, p = 0.0, p_t = 0.0;
    Vec3 u = Vec3::Zero(), a = Vec3::Zero(), a_t = Vec3::Zero();
    Mat3 grad_u = Mat3::Zero(), grad_a = Mat3::Zero();
  } end[2];
  const double t0 = static_cast<double>(step) * cache_step_;
  const double x = r.x(), y = r.y(), z = std::min(r.z(), 0.0);
  // The components above the cutoff at this depth: a leading run (they are sorted by k).
  const double log_cutoff = spec_.cutoff > 0.0 ? std::log(spec_.cutoff) : -1e300;
  const auto n = static_cast<Eigen::Index>(amp_.size());
  const Eigen::Index m = std::partition_point(kk_.data(), kk_.data() + n, [&](double k) { return !(k * z < log_cutoff); }) - kk_.data();
  // The elevation is a surface quantity: every component, for a site that may meet the surface
  // (elevation() sums exactly for deeper ones).
  const Eigen::Index me = r.z() > -amp_sum_ - cache_distance_ ? n : m, mp = std::max(m, me);
  // Phases and depth factors in one vector loop (vector sin, cos and exp), then each output as
  // a vector dot product over the components.
  thread_local Eigen::ArrayXd cs[2], sn[2], C, S;
  thread_local Eigen::ArrayXd Q[4][2];  // C cos, C sin, S cos, S sin at each end
  // Sized once for every component (a resize to another length would allocate at every sample).
  for (auto* v : {&cs[0], &sn[0], &cs[1], &sn[1], &C, &S, &Q[0][0], &Q[0][1], &Q[1][0], &Q[1][1], &Q[2][0], &Q[2][1],
                  &Q[3][0], &Q[3][1]})
    if (v->size() < a_.size()) v->resize(a_.size());
  const double *kx = kx_.data(), *ky = ky_.data(), *ph = ph_.data(), *w = w_.data(), *kk = kk_.data(),
               *inv = inv_1m_e2kh_.data(), *cT = cos_wT_.data(), *sT = sin_wT_.data();
  double *__restrict c0 = cs[0].data(), *__restrict s0 = sn[0].data(), *__restrict c1 = cs[1].data(),
                    *__restrict s1 = sn[1].data(), *__restrict Cp = C.data(), *__restrict Sp = S.data();
  const double h = depth_;
  // cos and sin in loops of their own: together GCC fuses them into a scalar sincos call.
  for (Eigen::Index i = 0; i < mp; ++i) c1[i] = kx[i] * x + ky[i] * y + (ph[i] - w[i] * t0);  // the phase
  for (Eigen::Index i = 0; i < mp; ++i) c0[i] = std::cos(c1[i]);
  for (Eigen::Index i = 0; i < mp; ++i) s0[i] = std::sin(c1[i]);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double up = std::exp(kk[i] * z), down = std::exp(-kk[i] * (z + 2.0 * h));
    Cp[i] = (up + down) * inv[i], Sp[i] = (up - down) * inv[i];
  }
  for (Eigen::Index i = 0; i < mp; ++i)  // turned through w T
    c1[i] = c0[i] * cT[i] + s0[i] * sT[i], s1[i] = s0[i] * cT[i] - c0[i] * sT[i];
  // Every output is one weighted sum over the components: the rows of a weight matrix (pack()
  // lists them) against the product of depth factor and phase they multiply, at both ends of
  // the step in one pass over the weights.
  for (int e = 0; e < 2; ++e) {
    Q[0][e].head(m) = C.head(m) * cs[e].head(m), Q[1][e].head(m) = C.head(m) * sn[e].head(m);
    Q[2][e].head(m) = S.head(m) * cs[e].head(m), Q[3][e].head(m) = S.head(m) * sn[e].head(m);
  }
  double rCc[8][2], rCs[8][2], rSc[4][2], rSs[4][2], rEs[4][2], rEc[1][2];
  // Four rows at a time: eight independent sums in one pass over the components. A row's two
  // sums alone wait on each multiply-add's latency (one chain of len / 4 vector steps); eight
  // keep both multiply-add pipes busy (a scratch benchmark of these 23 rows over 200
  // components: 1.15 us one row at a time, 0.60 us in fours).
  auto sums = [](const Weights& wt, const double* q0, const double* q1, Eigen::Index len, double(*out)[2]) {
    const Eigen::Index rows = wt.rows(), cols = wt.cols();
    Eigen::Index row = 0;
    for (; row + 4 <= rows; row += 4) {
      const double* __restrict w0 = wt.data() + row * cols;
      const double *__restrict w1 = w0 + cols, *__restrict w2 = w1 + cols, *__restrict w3 = w2 + cols;
      double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0, b0 = 0.0, b1 = 0.0, b2 = 0.0, b3 = 0.0;
      for (Eigen::Index i = 0; i < len; ++i) {
        a0 += w0[i] * q0[i], a1 += w1[i] * q0[i], a2 += w2[i] * q0[i], a3 += w3[i] * q0[i];
        b0 += w0[i] * q1[i], b1 += w1[i] * q1[i], b2 += w2[i] * q1[i], b3 += w3[i] * q1[i];
      }
      out[row][0] = a0, out[row + 1][0] = a1, out[row + 2][0] = a2, out[row + 3][0] = a3;
      out[row][1] = b0, out[row + 1][1] = b1, out[row + 2][1] = b2, out[row + 3][1] = b3;
    }
    for (; row < rows; ++row) {
      const double* __restrict wr = wt.data() + row * cols;
      double sum0 = 0.0, sum1 = 0.0;
      for (Eigen::Index i = 0; i < len; ++i) sum0 += wr[i] * q0[i], sum1 += wr[i] * q1[i];
      out[row][0] = sum0, out[row][1] = sum1;
    }
  };
  sums(by_Cc_, Q[0][0].data(), Q[0][1].data(), m, rCc);
  sums(by_Cs_, Q[1][0].data(), Q[1][1].data(), m, rCs);
  sums(by_Sc_, Q[2][0].data(), Q[2][1].data(), m, rSc);
  sums(by_Ss_, Q[3][0].data(), Q[3][1].data(), m, rSs);
  sums(by_sin_, sn[0].data(), sn[1].data(), me, rEs);
  sums(by_cos_, cs[0].data(), cs[1].data(), me, rEc);
  for (int e = 0; e < 2; ++e) {
    End& o = end[e];
    o.eta = rEc[0][e], o.eta_t = rEs[0][e], o.eta_x = rEs[1][e], o.eta_y = rEs[2][e];
    o.u = Vec3(rCc[0][e], rCc[1][e], rSs[0][e]);
    o.a = Vec3(rCs[0][e], rCs[1][e], rSc[0][e]);
    o.a_t = Vec3(rCc[2][e], rCc[3][e], rSs[1][e]);
    o.p = rCc[7][e], o.p_t = rCs[5][e];
    // The gradients of potential flow: symmetric, traceless.
    const double uxx = rCs[2][e], uxy = rCs[3][e], uyy = rCs[4][e], uxz = rSc[1][e], uyz = rSc[2][e];
    o.grad_u << uxx, uxy, uxz, uxy, uyy, uyz, uxz, uyz, -(uxx + uyy);
    const double axx = rCc[4][e], axy = rCc[5][e], ayy = rCc[6][e], axz = rSs[2][e], ayz = rSs[3][e];
    o.grad_a << axx, axy, axz, axy, ayy, ayz, axz, ayz, -(axx + ayy);
    // The start-up ramp r(t) on the whole field, its time derivatives by the product rule.
    const Ramp ramp = rampAt(t0 + e * cache_step_);
    if (ramp.r != 1.0 || ramp.dr != 0.0) {
      const double r = ramp.r, dr = ramp.dr, ddr = ramp.ddr;
      o.eta_t = r * o.eta_t + dr * o.eta, o.eta *= r, o.eta_x *= r, o.eta_y *= r;
      o.p_t = r * o.p_t + dr * o.p, o.p *= r;
      o.a_t = r * o.a_t + 2.0 * dr * o.a + ddr * o.u;
      o.a = r * o.a + dr * o.u, o.u *= r;
      o.grad_a = r * o.grad_a + dr * o.grad_u, o.grad_u *= r;
    }
  }
  // The Hermite cubic through (p0, T p0') and (p1, T p1') as coefficients of 1, s, s^2, s^3.
  const double T = cache_step_;
  auto cubic = [T](auto p0, auto d0, auto p1, auto d1, auto* c) {
    c[0] = p0, c[1] = T * d0;
    c[2] = 3.0 * (p1 - p0) - T * (2.0 * d0 + d1);
    c[3] = 2.0 * (p0 - p1) + T * (d0 + d1);
  };
  probe.step = step;
  probe.origin = r;
  cubic(end[0].eta, end[0].eta_t, end[1].eta, end[1].eta_t, probe.eta);
  cubic(end[0].p, end[0].p_t, end[1].p, end[1].p_t, probe.p);
  cubic(end[0].u, end[0].a, end[1].u, end[1].a, probe.u);
  cubic(end[0].a, end[0].a_t, end[1].a, end[1].a_t, probe.a);
  probe.eta_x[0] = end[0].eta_x, probe.eta_x[1] = end[1].eta_x - end[0].eta_x;
  probe.eta_y[0] = end[0].eta_y, probe.eta_y[1] = end[1].eta_y - end[0].eta_y;
  probe.grad_u[0] = end[0].grad_u, probe.grad_u[1] = end[1].grad_u - end[0].grad_u;
  probe.grad_a[0] = end[0].grad_a, probe.grad_a[1] = end[1].grad_a - end[0].grad_a;
}

}  // namespace moorfarm::env
