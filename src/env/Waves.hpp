#pragma once
// Linear (Airy) waves over the whole farm: a sum of components, each with its amplitude,
// frequency, wave number from the finite-depth dispersion relation, heading and phase. One
// field for the farm, so every node sees the wave at its own position: a crest reaches a
// downstream platform later by distance over phase speed.
//
// A component a cos(k (x cos b + y sin b) - w t + phi) moves the water at depth z with
//   horizontal velocity a w C(z) cos(theta) along b,   vertical a w S(z) sin(theta),
//   horizontal acceleration a w^2 C(z) sin(theta),     vertical -a w^2 S(z) cos(theta),
// C = cosh(k (z + h)) / sinh(k h), S = sinh(k (z + h)) / sinh(k h), evaluated in an overflow-free
// form for any k h. Above the mean water level, `none` evaluates at z = 0 (and nothing above
// the surface), `wheeler` stretches [-h, eta] onto [-h, 0].
#include <cstdint>
#include <string>
#include <vector>

#include "core/Types.hpp"

#include <Eigen/Core>

namespace moorfarm::env {

/// k with w^2 = g k tanh(k h) (Newton, to round-off); h <= 0 or infinite means deep water.
double waveNumber(double omega, double depth, double gravity);

/// One linear wave component of a listed sea: eta = amplitude cos(k x' - omega t + phase),
/// x' along its heading.
struct WaveComponent {
  double omega = 0.0;      ///< [rad/s]
  double amplitude = 0.0;  ///< [m]
  double phase = 0.0;      ///< [rad]
  double heading = 0.0;    ///< direction it travels to, from +x towards +y [rad]
};

/// The sea whose elevation at the origin repeats a record every `count` x `step` seconds: the
/// record (times t strictly increasing, elevations eta) sampled at start + n step for n < count,
/// linear between its rows and held before and after them, and the discrete Fourier series of
/// those samples, eta_n = mean + sum_k a_k cos(omega_k (t_n - start) + arg X_k), omega_k = 2 pi k
/// / (count step) for 0 < k <= count / 2, a_k = 2 |X_k| / count (|X_k| / count for k = count / 2
/// of an even count, the alternating term). As moorfarm's components travelling along `heading`,
/// a = a_k, phase = omega_k start - arg X_k; those with omega above max_omega and those of an
/// amplitude below 1e-12 of the samples' largest deviation from their mean (round-off) are left
/// out, and `mean` returns the samples' mean (which no component holds).
std::vector<WaveComponent> recordComponents(const std::vector<double>& t, const std::vector<double>& eta, double start,
                                            double step, int count, double max_omega, double heading,
                                            double* mean = nullptr);

struct WaveSpec {
  enum class Kind { None, Regular, Jonswap, PiersonMoskowitz, Listed };
  Kind kind = Kind::None;
  std::vector<WaveComponent> listed;  ///< Listed: the components, as given
  double height = 0.0;   ///< regular: wave height H [m]
  double period = 0.0;   ///< regular: period T [s]
  double phase = 0.0;    ///< regular: phase [rad]
  double hs = 0.0;       ///< irregular: significant wave height [m]
  double tp = 0.0;       ///< irregular: peak period [s]
  double gamma = 3.3;    ///< JONSWAP peak enhancement [-]
  double heading = 0.0;  ///< direction the waves travel to, from +x towards +y [rad]
  int components = 200;  ///< irregular: frequencies, equally spaced over [w_min, w_max]
  double w_min_factor = 0.5, w_max_factor = 3.0;  ///< the range, as multiples of 2 pi / Tp
  std::uint64_t seed = 1;  ///< fixes the random phases
  double spreading = 0.0;  ///< cos^(2s) directional spreading exponent s; 0: long-crested
  int directions = 1;      ///< directions per frequency when spreading
  enum class Stretching { None, Wheeler };
  Stretching stretching = Stretching::None;
  /// A component whose motion at a node's depth has decayed below this fraction of its surface
  /// value, e^{k z} < cutoff, is left out of that node's sum (0: sum every component).
  double cutoff = 1e-6;
  /// How a node's kinematics are found: `Cached` samples the field at a site once per cache
  /// step (WaveProbe) and interpolates; `Exact` sums every component at every evaluation.
  enum class Kinematics { Cached, Exact };
  Kinematics kinematics = Kinematics::Cached;
  /// The start-up ramp [s]: the whole field (elevation, velocity, acceleration) is multiplied by
  /// r(t) = (1 - cos(pi t / ramp)) / 2 until t = ramp, so a sea starts from still water instead
  /// of at full amplitude; -1: two peak periods (Tp, the regular wave's period, or a listed
  /// sea's longest); 0: none.
  double ramp = -1.0;
  double cache_step = 0.0;      ///< [s]; 0: 0.5 / w_max (the highest component turns 0.5 rad)
  double cache_distance = 0.0;  ///< [m]; 0: 0.05 / k_max (0.05 rad of the shortest wave)
};

/// One site's wave kinematics (a line node, a rod slice, a body's centre of buoyancy), sampled
/// at a point at the start and end of one cache step and interpolated for any time in the step
/// and any position near the point: cubic Hermite in time (the field's value and its time
/// derivative at both ends are known exactly), kept as the cubic's coefficients in the step's
/// fraction s, plus the field's gradient (linear between the step's two ends) times the offset
/// from the point. A site that moves into the next step is sampled again where it is then; one
/// that moves farther than the cache distance within the step, ahead of it along the way it
/// moved (WaveField::ahead). The samples depend only on the site's own trajectory, so
/// every rank that owns the site gets the same numbers.
struct WaveProbe {
  std::int64_t step = -1;      ///< the cache step the samples are for (-1: none yet)
  Vec3 origin = Vec3::Zero();  ///< the site's position when sampled
  /// How far the site may move from the origin before it is sampled again [m]; 0: the field's
  /// cache distance. A body's few sites take a shorter one: their wave force is the whole
  /// platform's, and the platform moves fastest.
  double reach = 0.0;
  double eta[4] = {0.0, 0.0, 0.0, 0.0};  ///< elevation [m]: eta[0] + eta[1] s + eta[2] s^2 + eta[3] s^3
  double p[4] = {0.0, 0.0, 0.0, 0.0};    ///< dynamic pressure over density [m^2/s^2], likewise (gradient: -a)
  Vec3 u[4], a[4];                       ///< velocity [m/s] and acceleration [m/s^2], likewise
  /// The elevation's slope [-] and the gradients d(u_i)/d(x_j) [1/s], d(a_i)/d(x_j) [1/s^2], each
  /// linear over the step: [0] + s [1].
  double eta_x[2] = {0.0, 0.0}, eta_y[2] = {0.0, 0.0};
  Mat3 grad_u[2], grad_a[2];
};

/// The caches of many sites in one store: a line's nodes, whose kinematics the batched
/// WaveField::kinematics interpolates in one vector loop. The samples, their freshness and their
/// interpolation are those of WaveProbe (sampled through one), laid out for SIMD: sites in
/// blocks of kLanes, each block holding every field as kLanes consecutive values, so one vector
/// load reads one field of kLanes sites. Every evaluation reads every coefficient of every node,
/// so the coefficients are kept in single precision (relative rounding 6e-8, against the cache's
/// own interpolation error of 1e-5 to 1e-3 of the field; the origins, farm coordinates, in
/// double): 240 bytes a site with its step instead of 448, 0.8 MB for the 64-platform array's
/// 3360 nodes, small enough for a 1 MB L2 cache (a reason, not measured: on one OC4 mooring,
/// whose store fits L1 either way, a scratch benchmark found both precisions equally fast).
class WaveSites {
 public:
  static constexpr int kLanes = 4;
  using Coef = float;
  WaveSites() = default;
  explicit WaveSites(int n) { resize(n); }
  void resize(int n);  ///< n sites, none sampled
  int size() const { return n_; }
  // Coefficient offsets in a block: the elevation's cubic and slopes, the velocity's and the
  // acceleration's cubics (component i, power p at kU + 4 i + p) and gradients. A gradient of
  // linear potential flow is symmetric (u is the gradient of a potential, a its time
  // derivative) and traceless (div u = 0): five entries, xx, xy, xz, yy, yz (entry e, power p
  // at kGU + 2 e + p), zz = -(xx + yy).
  enum : int { kEta = 0, kEtaX = kEta + 4, kEtaY = kEtaX + 2, kU = kEtaY + 2, kA = kU + 12, kGU = kA + 12,
               kGA = kGU + 10, kCoefs = kGA + 10 };

 private:
  friend class WaveField;
  /// Site j's origin (x, y, z at [0], [kLanes], [2 kLanes]) and coefficients (c at [c kLanes]).
  double* origin(int j) { return origin_.data() + static_cast<std::size_t>(j / kLanes) * 3 * kLanes + j % kLanes; }
  Coef* coefs(int j) { return coefs_.data() + static_cast<std::size_t>(j / kLanes) * kCoefs * kLanes + j % kLanes; }
  void store(int j, const WaveProbe& p);  ///< site j takes a probe's samples
  int n_ = 0;
  std::vector<std::int64_t> step_;
  std::vector<double> origin_;
  std::vector<Coef> coefs_;
};

class WaveField {
 public:
  static constexpr int kBlock = 8;  ///< components summed per vector block
  WaveField() = default;  ///< still water
  WaveField(const WaveSpec& spec, double depth, double gravity);

  bool active() const { return !amp_.empty(); }
  int components() const { return static_cast<int>(amp_.size()); }
  /// Free-surface elevation at (x, y) and time t [m].
  double elevation(double x, double y, double t) const;
  /// Components counted in whole vector blocks (components() rounded up; the rest are zeros).
  Eigen::Index paddedComponents() const { return a_.size(); }
  /// sum over components of re[j] cos(theta_j) + im[j] sin(theta_j), with theta_j component
  /// j's phase at (x, y) at time t (its elevation a_j cos(theta_j) there, unramped), for `count`
  /// sets of weights of paddedComponents() values each (zero past components()): out[d]. A
  /// platform's excitation table (model::WaveExcitation) sums through it.
  void phaseSums(double x, double y, double t, int count, const double* const* re, const double* const* im,
                 double* out) const;
  /// Water velocity and acceleration at r and time t (zero above the surface).
  void kinematics(const Vec3& r, double t, Vec3& u, Vec3& a) const;
  /// The same through a site's cache (the exact sum when kinematics are `Exact`, or with
  /// Wheeler stretching, whose depth mapping moves with the surface).
  void kinematics(const Vec3& r, double t, Vec3& u, Vec3& a, WaveProbe& probe) const;
  /// The same for n sites at once: positions x, y, z, their caches (unused, may be null, when
  /// the kinematics are exact); the velocity is added to (ux, uy, uz) unless ux is null, the
  /// acceleration written to (ax, ay, az).
  void kinematics(int n, const double* x, const double* y, const double* z, double t, WaveProbe* probes,
                  double* ux, double* uy, double* uz, double* ax, double* ay, double* az) const;
  /// The same for sites [0, n) of a store (a line's nodes), in one vector loop over its blocks.
  void kinematics(WaveSites& sites, int n, const double* x, const double* y, const double* z, double t, double* ux,
                  double* uy, double* uz, double* ax, double* ay, double* az) const;
  /// One site of a store, through its block (blockPart).
  void kinematics(const Vec3& r, double t, Vec3& u, Vec3& a, WaveSites& sites, int j) const;
  /// The incident wave's dynamic pressure over the water density at r and time t [m^2/s^2]
  /// (zero above the surface): the exact sum, g a cosh(k (z + h)) / cosh(k h) cos(theta) per
  /// component. Its gradient is minus the water's acceleration.
  double pressure(const Vec3& r, double t) const;
  /// The same through a site's cache (the exact sum where kinematics are exact).
  double pressure(const Vec3& r, double t, WaveProbe& probe) const;
  /// Elevation over r through a site's cache.
  double elevation(const Vec3& r, double t, WaveProbe& probe) const;
  double elevation(const Vec3& r, double t, WaveSites& sites, int j) const;
  bool cached() const { return cached_; }
  /// The start-up ramp's duration [s] (0: none) and its factor with two time derivatives at t.
  double rampDuration() const { return ramp_; }
  /// The same sea with another start-up ramp [s] (0: none): what the accuracy pilot runs.
  void setRampDuration(double ramp) { ramp_ = ramp; }
  struct Ramp {
    double r = 1.0, dr = 0.0, ddr = 0.0;  ///< [-], [1/s], [1/s^2]
  };
  Ramp rampAt(double t) const;
  double cacheStep() const { return cache_step_; }
  double cacheDistance() const { return cache_distance_; }
  /// Below this depth every component's motion is below `cutoff` of its surface value (the
  /// longest wave decays slowest); nodes deeper than this skip the wave sum. -depth when the
  /// waves reach the seabed.
  double quietBelow() const { return quiet_below_; }
  /// No crest rises above this, nor any trough sinks below minus it: the sum of amplitudes [m].
  double maxCrest() const { return amp_sum_; }
  /// The components, for checks and output: amplitude [m], w [rad/s], k [1/m], heading and phase [rad].
  double amplitude(int i) const { return amp_[i]; }
  double omega(int i) const { return omega_[i]; }
  double waveNumberOf(int i) const { return k_[i]; }
  double headingOf(int i) const { return heading_[i]; }
  double phaseOf(int i) const { return phase_[i]; }
  /// One-sided spectral density S(w) the irregular sea was built from [m^2 s]; 0 for regular.
  double spectrum(double w) const;

 private:
  void add(double a, double w, double heading, double phase);
  void pack();  // the component lists into the arrays
  /// The probe ready for (r, t): sampled again when t is in another cache step or r has moved
  /// farther than the cache distance from where it was sampled.
  const WaveProbe& fresh(const Vec3& r, double t, WaveProbe& probe) const;
  /// The same for a cache step: sampled where r is at a new step, ahead of it (ahead()) when it
  /// moved beyond its reach within the step.
  void refresh(const Vec3& r, std::int64_t step, WaveProbe& probe) const;
  /// Sites [j, j + count) of one block of a store (fewer than a block, or one), freshened and
  /// interpolated through the block's lanes; the outputs indexed from 0.
  void blockPart(WaveSites& sites, int j, int count, const double* x, const double* y, const double* z,
                 std::int64_t step, double s, double* ux, double* uy, double* uz, double* ax, double* ay,
                 double* az) const;
  /// Sites [j, j + count) of a store, at x, y, z (indexed from 0), made fresh for the step as
  /// fresh() makes a probe; count at most kLanes, all in one block.
  void freshen(WaveSites& sites, int j, int count, const double* x, const double* y, const double* z,
               std::int64_t step) const;
  void sample(const Vec3& r, std::int64_t step, WaveProbe& probe) const;
  /// Where a site at r, stale by distance from `origin` within a cache step, is sampled next:
  /// ahead of it along the way it moved, so that moving on it crosses the whole reach on both
  /// sides before it is stale again (a platform's nodes move steadily through a cache step),
  /// and no farther than the reach from r.
  static Vec3 ahead(const Vec3& r, const Vec3& origin, double reach);
  bool cached_ = false;
  double ramp_ = 0.0;
  double cache_step_ = 0.0, inv_cache_step_ = 0.0, cache_distance_ = 0.0;
  WaveSpec spec_;
  double depth_ = 0.0, gravity_ = 9.80665, quiet_below_ = 0.0, norm_ = 1.0, amp_sum_ = 0.0;
  // Structure of arrays over components (headings folded into kx, ky): the sums over
  // components run as whole-array operations, which vectorise (Waves.cpp and WaveCache.cpp
  // are built with -ffast-math for that: vector sin, cos and exp).
  std::vector<double> amp_, omega_, k_, heading_, phase_;
  Eigen::ArrayXd a_, w_, kk_, kx_, ky_, cos_h_, sin_h_, ph_, aw_, aw2_, pa_, inv_1m_e2kh_;
  Eigen::ArrayXd cos_wT_, sin_wT_;  // each component's turn over one cache step
  using Weights = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Weights by_Cc_, by_Cs_, by_Sc_, by_Ss_, by_sin_, by_cos_;  // sample()'s sums as matrix rows (pack())
};

}  // namespace moorfarm::env
