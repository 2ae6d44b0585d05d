#include "env/Wind.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include <unsupported/Eigen/FFT>

#include "core/Random.hpp"

namespace moorfarm::env {

namespace {

/// The smallest n >= m whose prime factors are 2, 3 and 5 (a fast FFT length).
int smoothLength(int m) {
  for (int n = std::max(m, 2);; ++n) {
    int r = n;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return n;
  }
}

}  // namespace

Vec3 WindSpec::direction() const { return Vec3(std::cos(heading), std::sin(heading), 0.0); }

double iecLengthScale(double hub_height) { return 8.1 * 0.7 * std::clamp(hub_height, 0.0, 60.0); }

double kaimalSpectrum(double f, double u, double sigma, double length_scale) {
  const double a = length_scale / u;
  return 4.0 * sigma * sigma * a / std::pow(1.0 + 6.0 * f * a, 5.0 / 3.0);
}

WindSeries::WindSeries(const WindSpec& spec, int index, double length_scale, double period)
    : mean_(spec.speed), period_(period), ramp_(spec.ramp) {
  const double sigma = spec.turbulence * spec.speed;
  if (!(sigma > 0.0)) return;
  harmonics_ = std::max(1, static_cast<int>(std::floor(spec.cutoff * period + 1e-9)));
  // Grid: at most 0.1 s and at least 20 steps over the fastest harmonic's period, so cubic
  // Hermite interpolation errs by (w h)^4 / 384 < 2.5e-5 of that harmonic's amplitude.
  const double want = std::min(0.1, 1.0 / (20.0 * spec.cutoff));
  const int n = smoothLength(std::max(static_cast<int>(std::ceil(period / want)), 2 * harmonics_ + 2));
  step_ = period / n;
  std::mt19937_64 rng(core::splitmix64(spec.seed ^ core::splitmix64(static_cast<std::uint64_t>(index) + 1)));
  std::vector<std::complex<double>> c(n), dc(n);
  for (int k = 1; k <= harmonics_; ++k) {
    const double f = k / period, w = 2.0 * kPi * f;
    const double a = std::sqrt(2.0 * kaimalSpectrum(f, spec.speed, sigma, length_scale) / period);
    const double phase = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 * kPi;  // as the waves draw theirs
    c[k] = std::polar(a, phase);
    dc[k] = std::complex<double>(0.0, w) * c[k];
    variance_ += 0.5 * a * a;
  }
  // u(t_j) = Re sum_k c_k e^(i 2 pi k j / n): one inverse transform, unscaled, and one for du/dt.
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<std::complex<double>> u(n), du(n);
  fft.inv(u, c);
  fft.inv(du, dc);
  value_.resize(n + 1);
  rate_.resize(n + 1);
  for (int j = 0; j < n; ++j) value_[j] = u[j].real(), rate_[j] = du[j].real();
  value_[n] = value_[0], rate_[n] = rate_[0];
}

double WindSeries::speed(double t) const {
  if (value_.empty()) return mean_;
  // Cubic Hermite between the grid's values and rates, the series periodic in `period_`.
  double tau = std::fmod(t, period_);
  if (tau < 0.0) tau += period_;
  const double s = tau / step_;
  const std::size_t n = value_.size() - 1;
  const std::size_t j = std::min(static_cast<std::size_t>(s), n - 1);
  const double x = s - static_cast<double>(j), x2 = x * x, x3 = x2 * x;
  const double u = (2 * x3 - 3 * x2 + 1) * value_[j] + (x3 - 2 * x2 + x) * step_ * rate_[j] +
                   (-2 * x3 + 3 * x2) * value_[j + 1] + (x3 - x2) * step_ * rate_[j + 1];
  const double r = ramp_ > 0.0 && t < ramp_ ? 0.5 * (1.0 - std::cos(kPi * std::max(t, 0.0) / ramp_)) : 1.0;
  return mean_ + r * u;
}

}  // namespace moorfarm::env
