#pragma once
// The wind a rotor feels: the longitudinal wind speed at its hub, one series per turbine.
//
// A mean speed U and, with turbulence, a fluctuation u(t) drawn from the Kaimal spectrum of
// IEC 61400-1 (ed. 3, Annex B, the longitudinal component):
//   S(f) = 4 sigma^2 (L / U) / (1 + 6 f L / U)^(5/3),   sigma = I U,
// L the integral length scale (IEC: 8.1 Lambda_1, Lambda_1 = 0.7 min(z_hub, 60 m)). Its
// integral over all f is sigma^2; below a cutoff f_c it is sigma^2 (1 - (1 + 6 f_c L / U)^(-2/3)),
// the variance a series cut there holds. The series is a sum of harmonics at f_k = k / P
// (k = 1 .. f_c P) with amplitudes sqrt(2 S(f_k) / P) and random phases, so it repeats after
// P seconds and has exactly that discrete spectrum. It is sampled once, at construction, on a
// grid of steps short against the fastest harmonic (value and time derivative), and read at
// any time by cubic Hermite interpolation: smooth to the integrators, one lookup a call.
//
// Each turbine's series is its own (the turbines of a farm hundreds of metres apart, where the
// coherence of the fluctuations that move a platform is small): the phases come from the wind's
// seed and the turbine's index alone, the same on every rank, platform and library.
// The fluctuation fades in over a ramp, r(t) = (1 - cos(pi t / ramp)) / 2, from the mean the
// static solve balances, so a run starts in equilibrium with the mean thrust.
#include <cstdint>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::env {

struct WindSpec {
  double speed = 0.0;         ///< mean wind speed at hub height [m/s]; 0: no wind
  double heading = 0.0;       ///< direction the wind blows to, from +x towards +y [rad]
  double turbulence = 0.0;    ///< intensity sigma / U [-]; 0: steady
  double length_scale = 0.0;  ///< Kaimal integral length scale L [m]; 0: IEC's, from each hub height
  double cutoff = 0.5;        ///< highest frequency of the series [Hz]
  double period = 0.0;        ///< the series repeats after this [s]; 0: max(600 s, the run)
  double ramp = 60.0;         ///< the fluctuation fades in over this [s]; 0: from the start
  std::uint64_t seed = 1;
  bool active() const { return speed > 0.0; }
  Vec3 direction() const;  ///< unit vector the wind blows along (horizontal)
};

/// IEC 61400-1's Kaimal length scale of the longitudinal component at hub height z [m].
double iecLengthScale(double hub_height);

/// The Kaimal spectral density S(f) [m^2/s^2 / Hz] for mean speed u, standard deviation sigma
/// and length scale L.
double kaimalSpectrum(double f, double u, double sigma, double length_scale);

class WindSeries {
 public:
  WindSeries() = default;
  /// Turbine `index`'s series for `spec`, length scale `length_scale` (> 0) and repeat period
  /// `period` (> 0).
  WindSeries(const WindSpec& spec, int index, double length_scale, double period);

  /// The wind speed at the hub at time t >= 0 [m/s]: the mean plus the ramped fluctuation.
  double speed(double t) const;
  double mean() const { return mean_; }
  /// The fluctuation's variance the series holds (sum of its harmonics' a^2 / 2) [m^2/s^2].
  double variance() const { return variance_; }
  int harmonics() const { return harmonics_; }
  double period() const { return period_; }

 private:
  double mean_ = 0.0, period_ = 0.0, step_ = 0.0, ramp_ = 0.0, variance_ = 0.0;
  int harmonics_ = 0;
  std::vector<double> value_, rate_;  ///< u and du/dt at t = j step, j = 0 .. n (periodic)
};

}  // namespace moorfarm::env
