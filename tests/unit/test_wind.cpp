// The wind at a rotor's hub (env/Wind.hpp): a series with the Kaimal spectrum of IEC 61400-1,
// read through its interpolation at times off its grid, and a ramp from the mean.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "env/Wind.hpp"

using namespace moorfarm;

namespace {

env::WindSpec iecClassB() {
  env::WindSpec w;  // rated wind of the NREL 5 MW turbine, IEC class B normal turbulence near it
  w.speed = 11.4;
  w.turbulence = 0.14;
  w.ramp = 0.0;
  w.seed = 7;
  return w;
}

/// The series sampled every `dt` over one period.
std::vector<double> samples(const env::WindSeries& s, double dt) {
  const int n = static_cast<int>(std::lround(s.period() / dt));
  std::vector<double> u(n);
  for (int j = 0; j < n; ++j) u[j] = s.speed(j * dt);
  return u;
}

}  // namespace

TEST(Wind, TheSeriesHasTheKaimalSpectrumAtEveryHarmonic) {
  // The IEC length scale at a 90 m hub (8.1 x 42 m), a 600 s series cut at 0.5 Hz: 300
  // harmonics. Sampled every 0.125 s (the grid's step is 0.1 s, so most samples fall between
  // its points and go through the Hermite interpolation), the discrete Fourier transform at
  // harmonic k gives its amplitude a_k, and P a_k^2 / 2 must be S(f_k), written out here from
  // the standard: S(f) = 4 sigma^2 (L/U) / (1 + 6 f L/U)^(5/3). Tolerance 1e-3: the
  // interpolation's error is (w h)^4 / 384 <= 2.5e-5 of a harmonic at the cutoff and far less
  // below it, and the 0.125 s samples resolve up to 4 Hz, so nothing aliases onto the harmonics.
  const env::WindSpec w = iecClassB();
  const double L = env::iecLengthScale(90.0), P = 600.0, sigma = w.turbulence * w.speed;
  EXPECT_DOUBLE_EQ(L, 8.1 * 42.0);
  EXPECT_DOUBLE_EQ(env::iecLengthScale(40.0), 8.1 * 0.7 * 40.0);
  const env::WindSeries s(w, 0, L, P);
  ASSERT_EQ(s.harmonics(), 300);
  const double dt = 0.125;
  const std::vector<double> u = samples(s, dt);
  const int n = static_cast<int>(u.size());
  double mean = 0.0;
  for (double v : u) mean += v / n;
  EXPECT_NEAR(mean, w.speed, 1e-9);  // no harmonic has a mean over the period
  double worst = 0.0;
  for (int k = 1; k <= s.harmonics(); ++k) {
    std::complex<double> x = 0.0;
    for (int j = 0; j < n; ++j) x += (u[j] - w.speed) * std::polar(1.0, -2.0 * kPi * k * j / n);
    const double a = 2.0 * std::abs(x) / n, f = k / P;
    const double kaimal = 4.0 * sigma * sigma * (L / w.speed) / std::pow(1.0 + 6.0 * f * L / w.speed, 5.0 / 3.0);
    worst = std::max(worst, std::abs(P * a * a / 2.0 / kaimal - 1.0));
  }
  RecordProperty("worst_relative_spectrum_error", std::to_string(worst));
  EXPECT_LT(worst, 1e-3);
  // Its variance is the sum of the harmonics' (Parseval), which is the Kaimal integral's
  // rectangle sum on the harmonics: below sigma^2 (1 - (1 + 6 f_c L / U)^(-2/3)) = 0.953
  // sigma^2, the part under 0.5 Hz, by what the lowest harmonic at 1/600 Hz leaves out.
  double var = 0.0;
  for (double v : u) var += (v - w.speed) * (v - w.speed) / n;
  EXPECT_NEAR(var, s.variance(), 1e-4 * s.variance());
  const double below_cutoff = sigma * sigma * (1.0 - std::pow(1.0 + 6.0 * 0.5 * L / w.speed, -2.0 / 3.0));
  RecordProperty("variance_over_kaimal_below_cutoff", std::to_string(s.variance() / below_cutoff));
  EXPECT_LT(s.variance(), below_cutoff);
  EXPECT_GT(s.variance(), 0.7 * below_cutoff);
}

TEST(Wind, EachTurbineHasItsOwnSeriesTheSameOnEveryBuild) {
  const env::WindSpec w = iecClassB();
  const env::WindSeries a(w, 0, 340.2, 600.0), again(w, 0, 340.2, 600.0), b(w, 1, 340.2, 600.0);
  double same = 0.0, differs = 0.0;
  for (double t = 0.0; t < 600.0; t += 0.37) {
    same = std::max(same, std::abs(a.speed(t) - again.speed(t)));
    differs = std::max(differs, std::abs(a.speed(t) - b.speed(t)));
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(differs, 1.0);  // m/s: two series of sigma 1.6 m/s apart
  // Periodic: the series repeats after its period.
  EXPECT_NEAR(a.speed(123.4), a.speed(723.4), 1e-9);
}

TEST(Wind, TheFluctuationFadesInFromTheMeanOverTheRamp) {
  env::WindSpec w = iecClassB();
  const env::WindSeries plain(w, 0, 340.2, 600.0);
  w.ramp = 60.0;
  const env::WindSeries ramped(w, 0, 340.2, 600.0);
  EXPECT_DOUBLE_EQ(ramped.speed(0.0), w.speed);  // the mean the static solve balances
  for (double t : {10.0, 30.0, 50.0}) {
    const double r = 0.5 * (1.0 - std::cos(kPi * t / 60.0));
    EXPECT_NEAR(ramped.speed(t) - w.speed, r * (plain.speed(t) - w.speed), 1e-12);
  }
  for (double t : {60.0, 61.0, 300.0}) EXPECT_DOUBLE_EQ(ramped.speed(t), plain.speed(t));
  // Steady wind: no turbulence, the mean at every time.
  w.turbulence = 0.0;
  const env::WindSeries steady(w, 0, 340.2, 600.0);
  EXPECT_EQ(steady.harmonics(), 0);
  EXPECT_DOUBLE_EQ(steady.speed(123.0), w.speed);
}
