// Linear waves: the dispersion relation, regular-wave kinematics against the closed form,
// irregular seas against their spectrum, and one field for the whole farm.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <cstdio>
#include <complex>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "env/Bathymetry.hpp"
#include "env/CurrentField.hpp"
#include "env/Waves.hpp"
#include "model/Line.hpp"

using namespace moorfarm;

namespace {
constexpr double kG = 9.80665;

env::WaveField regular(double H, double T, double depth, double heading = 0.0, double phase = 0.0) {
  env::WaveSpec s;
  s.kind = env::WaveSpec::Kind::Regular;
  s.height = H, s.period = T, s.heading = heading, s.phase = phase;
  s.ramp = 0.0;  // the field itself, at full amplitude from t = 0 (the ramp has its own test)
  return env::WaveField(s, depth, kG);
}

env::WaveField jonswap(std::uint64_t seed, int n = 200) {
  env::WaveSpec s;
  s.kind = env::WaveSpec::Kind::Jonswap;
  s.hs = 6.0, s.tp = 10.0, s.gamma = 3.3, s.components = n, s.seed = seed;
  s.ramp = 0.0;
  return env::WaveField(s, 200.0, kG);
}
}  // namespace

TEST(Waves, DispersionRelationSolvedInDeepIntermediateAndShallowWater) {
  // (depth, period): k h from about 0.1 (shallow) through 1 to far beyond pi (deep).
  for (const auto [h, T] : {std::pair{1000.0, 5.0}, {200.0, 12.0}, {50.0, 10.0}, {20.0, 15.0}, {5.0, 20.0}, {1.0, 60.0}}) {
    const double w = 2.0 * M_PI / T;
    const double k = env::waveNumber(w, h, kG);
    EXPECT_LT(std::abs(kG * k * std::tanh(k * h) - w * w), 1e-10 * w * w) << "h " << h << " T " << T;
  }
  // The limits: deep water k = w^2 / g; shallow water k -> w / sqrt(g h) (k h = 0.033 here).
  EXPECT_NEAR(env::waveNumber(2.0 * M_PI / 5.0, 1000.0, kG), std::pow(2.0 * M_PI / 5.0, 2) / kG, 1e-15);
  const double w = 2.0 * M_PI / 60.0;
  EXPECT_NEAR(env::waveNumber(w, 1.0, kG), w / std::sqrt(kG * 1.0), 2e-4 * w / std::sqrt(kG));
}

TEST(Waves, RegularWaveKinematicsEqualTheClosedForm) {
  // Airy: eta = a cos(theta), u = a w cosh(k(z+h))/sinh(kh) cos(theta) along the heading,
  // w = a w sinh(k(z+h))/sinh(kh) sin(theta), accelerations their time derivatives; written
  // here with cosh and sinh directly (h = 50 m: no overflow) against the field's overflow-free
  // form, at points through the water column and times through a period.
  const double H = 4.0, T = 9.0, h = 50.0, b = 0.4, phi = 1.1;
  const auto f = regular(H, T, h, b, phi);
  const double a = H / 2, w = 2 * M_PI / T, k = env::waveNumber(w, h, kG);
  for (const Vec3 r : {Vec3(0, 0, -1), Vec3(37, -12, -10), Vec3(-250, 80, -30), Vec3(5, 5, -49.9)}) {
    for (double t : {0.0, 1.3, 4.4, 8.7, 100.2}) {
      const double theta = k * (r.x() * std::cos(b) + r.y() * std::sin(b)) - w * t + phi;
      const double C = std::cosh(k * (r.z() + h)) / std::sinh(k * h), S = std::sinh(k * (r.z() + h)) / std::sinh(k * h);
      const Vec3 dir(std::cos(b), std::sin(b), 0.0);
      const Vec3 u = a * w * C * std::cos(theta) * dir + Vec3(0, 0, a * w * S * std::sin(theta));
      const Vec3 acc = a * w * w * C * std::sin(theta) * dir + Vec3(0, 0, -a * w * w * S * std::cos(theta));
      Vec3 fu, fa;
      f.kinematics(r, t, fu, fa);
      EXPECT_LT((fu - u).norm(), 1e-12 * a * w) << r.transpose() << " t " << t;
      EXPECT_LT((fa - acc).norm(), 1e-12 * a * w * w) << r.transpose() << " t " << t;
      EXPECT_NEAR(f.elevation(r.x(), r.y(), t), a * std::cos(theta), 1e-12 * a);
    }
  }
  // Above the surface there is no water; below the quiet depth nothing is summed.
  Vec3 u, acc;
  f.kinematics(Vec3(0, 0, 2.5), 0.0, u, acc);  // crest at t = 0 is a cos(phi) = 0.9 m
  EXPECT_EQ(u.norm() + acc.norm(), 0.0);
}

TEST(Waves, ListedComponentsSumLinearWavesEachLikeARegularOne) {
  // A listed sea is the sum of its components, each the regular wave of its amplitude,
  // frequency, phase and heading (plus the sea's heading): one component alone is the regular
  // wave to the bit, two are the sum of the two regular fields (to rounding: the sum's order).
  const double h = 50.0;
  env::WaveSpec one;
  one.kind = env::WaveSpec::Kind::Listed;
  one.heading = 0.25;  // exact in binary, as 0.125 and their sum are: the same heading to the bit
  one.ramp = 0.0;
  one.kinematics = env::WaveSpec::Kinematics::Exact;
  one.listed = {{2.0 * M_PI / 9.0, 2.0, 1.1, 0.125}};
  const env::WaveField listed(one, h, kG), reg = regular(4.0, 9.0, h, 0.375, 1.1);
  env::WaveSpec two = one;
  two.listed.push_back({0.9, 0.7, -0.4, 1.2});
  const env::WaveField both(two, h, kG), second = regular(1.4, 2.0 * M_PI / 0.9, h, 1.45, -0.4);
  for (const Vec3 r : {Vec3(0, 0, -1), Vec3(37, -12, -10), Vec3(-250, 80, -30)}) {
    for (double t : {0.0, 1.3, 8.7, 100.2}) {
      Vec3 u1, a1, u2, a2, u, a, us, as;
      listed.kinematics(r, t, u1, a1);
      reg.kinematics(r, t, u2, a2);
      EXPECT_EQ(u1, u2) << r.transpose() << " t " << t;
      EXPECT_EQ(a1, a2) << r.transpose() << " t " << t;
      EXPECT_EQ(listed.elevation(r.x(), r.y(), t), reg.elevation(r.x(), r.y(), t));
      both.kinematics(r, t, u, a);
      second.kinematics(r, t, us, as);
      EXPECT_LT((u - u2 - us).norm(), 1e-12 * (u2.norm() + us.norm() + 1e-3)) << r.transpose() << " t " << t;
      EXPECT_LT((a - a2 - as).norm(), 1e-12 * (a2.norm() + as.norm() + 1e-3)) << r.transpose() << " t " << t;
      EXPECT_NEAR(both.elevation(r.x(), r.y(), t), reg.elevation(r.x(), r.y(), t) + second.elevation(r.x(), r.y(), t), 1e-13);
    }
  }
}

TEST(Waves, DynamicPressureIsTheClosedFormAndItsGradientIsMinusTheAcceleration) {
  // Airy: p / rho = g a cosh(k(z+h)) / cosh(kh) cos(theta); linearised Euler, grad p = -rho a,
  // checked by central differences (0.01 m: the error, k^2 dx^2 / 6 of the gradient, is 1e-7
  // of it) in x, y and z, in intermediate depth; zero above the surface.
  const double H = 4.0, T = 9.0, h = 50.0, b = 0.4, phi = 1.1;
  const auto f = regular(H, T, h, b, phi);
  const double a = H / 2, w = 2 * M_PI / T, k = env::waveNumber(w, h, kG);
  for (const Vec3 r : {Vec3(0, 0, -1), Vec3(37, -12, -10), Vec3(-250, 80, -30), Vec3(5, 5, -49.9)}) {
    for (double t : {0.0, 1.3, 4.4, 8.7}) {
      const double theta = k * (r.x() * std::cos(b) + r.y() * std::sin(b)) - w * t + phi;
      const double p = kG * a * std::cosh(k * (r.z() + h)) / std::cosh(k * h) * std::cos(theta);
      EXPECT_NEAR(f.pressure(r, t), p, 1e-12 * kG * a) << r.transpose() << " t " << t;
      Vec3 u, acc, grad;
      f.kinematics(r, t, u, acc);
      const double dx = 0.01;
      for (int j = 0; j < 3; ++j) {
        Vec3 e = Vec3::Zero();
        e[j] = dx;
        grad[j] = (f.pressure(r + e, t) - f.pressure(r - e, t)) / (2 * dx);
      }
      EXPECT_LT((grad + acc).norm(), 1e-6 * a * w * w) << r.transpose() << " t " << t;
    }
  }
  EXPECT_EQ(f.pressure(Vec3(0, 0, 2.5), 0.0), 0.0);  // above the crest (0.9 m at t = 0)
}

TEST(Waves, IrregularSeaHasTheRequestedHsAndPeakAndTheSeedFixesIt) {
  // JONSWAP Hs 6 m, Tp 10 s, gamma 3.3, 200 components. A 3-hour record of the elevation at
  // one point: 4 std(eta) within 3 % of Hs, and its periodogram (at the component
  // frequencies) peaks within one frequency bin of 2 pi / Tp.
  const auto sea = jonswap(42);
  const double dt = 0.5;
  const int n = static_cast<int>(3 * 3600 / dt);
  std::vector<double> eta(n);
  double mean = 0.0;
  for (int i = 0; i < n; ++i) mean += (eta[i] = sea.elevation(0.0, 0.0, i * dt)) / n;
  double var = 0.0;
  for (double e : eta) var += (e - mean) * (e - mean) / n;
  EXPECT_NEAR(4.0 * std::sqrt(var), 6.0, 0.03 * 6.0);
  RecordProperty("hs_measured", std::to_string(4.0 * std::sqrt(var)));
  // The periodogram at the component frequencies, band-averaged over 5 neighbours (a raw
  // periodogram scatters: the record is not a whole number of the sea's repeat period).
  std::vector<double> power(sea.components());
  for (int c = 0; c < sea.components(); ++c) {
    std::complex<double> sum = 0.0;
    for (int i = 0; i < n; ++i) sum += eta[i] * std::polar(1.0, sea.omega(c) * i * dt);
    power[c] = std::norm(sum);
  }
  int peak = 0;
  double best = 0.0;
  for (int c = 2; c + 2 < sea.components(); ++c) {
    const double band = power[c - 2] + power[c - 1] + power[c] + power[c + 1] + power[c + 2];
    if (band > best) best = band, peak = c;
  }
  const double bin = sea.omega(1) - sea.omega(0), wp = 2 * M_PI / 10.0;
  EXPECT_LE(std::abs(sea.omega(peak) - wp), bin);
  RecordProperty("peak_period", std::to_string(2 * M_PI / sea.omega(peak)));
  // The same seed gives the same sea to the bit; another seed another sea.
  const auto again = jonswap(42), other = jonswap(43);
  for (double t : {0.0, 17.3, 1234.5}) {
    EXPECT_EQ(again.elevation(100.0, -40.0, t), sea.elevation(100.0, -40.0, t));
    EXPECT_NE(other.elevation(100.0, -40.0, t), sea.elevation(100.0, -40.0, t));
  }
}

TEST(Waves, PlatformsDownstreamSeeTheSameWaveLaterByDistanceOverPhaseSpeed) {
  // One field for the farm: 600 m along the heading the regular wave arrives 600 / c later.
  const auto f = regular(3.0, 10.0, 200.0);
  const double w = 2 * M_PI / 10.0, k = env::waveNumber(w, 200.0, kG), c = w / k;
  for (double t : {100.0, 133.3, 250.0})
    EXPECT_NEAR(f.elevation(600.0, 0.0, t), f.elevation(0.0, 0.0, t - 600.0 / c), 1e-10);
  // And across the heading nothing changes.
  EXPECT_NEAR(f.elevation(0.0, 600.0, 77.0), f.elevation(0.0, 0.0, 77.0), 1e-12);
}

TEST(Waves, DeepNodesSkipTheSumAndDirectionalSpreadingKeepsTheEnergy) {
  const auto sea = jonswap(7);
  EXPECT_LT(sea.quietBelow(), -50.0);  // the longest component (20 s) decays slowest
  Vec3 u, a;
  sea.kinematics(Vec3(0, 0, sea.quietBelow() - 1.0), 10.0, u, a);
  EXPECT_EQ(u.norm(), 0.0);
  sea.kinematics(Vec3(0, 0, -5.0), 10.0, u, a);
  EXPECT_GT(u.norm(), 0.0);
  // Spread over 9 directions (cos^2s, s = 2): nine times the components, the same m0.
  env::WaveSpec s;
  s.kind = env::WaveSpec::Kind::Jonswap;
  s.hs = 6.0, s.tp = 10.0, s.components = 100, s.spreading = 2.0, s.directions = 9;
  const env::WaveField spread(s, 200.0, kG);
  EXPECT_EQ(spread.components(), 900);
  double m0 = 0.0;
  for (int i = 0; i < spread.components(); ++i) m0 += 0.5 * spread.amplitude(i) * spread.amplitude(i);
  EXPECT_NEAR(4.0 * std::sqrt(m0), 6.0, 1e-12);
}

// The cache (WaveProbe) against the exact sum along sites that move as mooring nodes do: a
// site near the surface orbiting with 1 m/s (a fairlead on a surging platform), one at mid depth
// and one crossing the surface. Every evaluation at a 2 ms step over 60 s, so the samples are
// refreshed both by the step and by the distance. The error is measured against the standard
// deviation of the exact values along the same path.
TEST(Waves, CachedKinematicsFollowTheExactSumAlongMovingSites) {
  env::WaveSpec spec;
  spec.kind = env::WaveSpec::Kind::Jonswap;
  spec.hs = 6.0, spec.tp = 10.0, spec.components = 200, spec.seed = 3, spec.spreading = 0.0;
  const env::WaveField sea(spec, 200.0, kG);
  ASSERT_TRUE(sea.cached());
  // The default step: half a radian of the fastest component.
  EXPECT_NEAR(sea.cacheStep(), 0.5 / (3.0 * 2.0 * M_PI / 10.0 * (1.0 - 0.5 / 200 * 2.5 / 3.0)), 1e-3);
  struct Path {
    double z0, dz;  // depth and vertical swing [m]
  };
  for (const Path path : {Path{-12.0, 2.0}, Path{-60.0, 1.0}, Path{-1.0, 4.0}}) {
    env::WaveProbe probe;
    double err_u = 0.0, err_a = 0.0, err_eta = 0.0, err_p = 0.0;
    Vec3 su = Vec3::Zero(), sa = Vec3::Zero();  // sums of the exact values and of their squares
    double su2 = 0.0, sa2 = 0.0, se = 0.0, se2 = 0.0, sp = 0.0, sp2 = 0.0;
    int n = 0, wet = 0;
    for (int i = 0; i <= 30000; ++i) {
      const double t = 0.002 * i;
      // 1 m/s around a 10 m circle in x-y, the vertical swing over 12 s.
      const Vec3 r(30.0 + 10.0 * std::cos(0.1 * t), 10.0 * std::sin(0.1 * t), path.z0 + path.dz * std::sin(0.52 * t));
      Vec3 u, a, ue, ae;
      sea.kinematics(r, t, u, a, probe);
      sea.kinematics(r, t, ue, ae);
      const double eta = sea.elevation(r, t, probe), eta_e = sea.elevation(r.x(), r.y(), t);
      err_eta = std::max(err_eta, std::abs(eta - eta_e));
      se += eta_e, se2 += eta_e * eta_e;
      ++n;
      if (ue.norm() == 0.0 && u.norm() == 0.0) continue;  // out of the water in both
      // Where the site is within the interpolation error of the surface, one may call it wet
      // and the other dry: those instants are left out (they are counted, and must be rare).
      if ((ue.norm() == 0.0) != (u.norm() == 0.0)) {
        EXPECT_LT(std::abs(r.z() - eta_e), 1e-3) << "t " << t;
        continue;
      }
      ++wet;
      err_u = std::max(err_u, (u - ue).norm()), err_a = std::max(err_a, (a - ae).norm());
      su += ue, su2 += ue.squaredNorm(), sa += ae, sa2 += ae.squaredNorm();
      // The dynamic pressure through the same cache (its gradient: minus the acceleration).
      const double pc = sea.pressure(r, t, probe), pe = sea.pressure(r, t);
      err_p = std::max(err_p, std::abs(pc - pe)), sp += pe, sp2 += pe * pe;
    }
    // The vector's standard deviation: the root of the three components' variances.
    const double std_u = std::sqrt(su2 / wet - su.squaredNorm() / wet / wet);
    const double std_a = std::sqrt(sa2 / wet - sa.squaredNorm() / wet / wet);
    const double std_eta = std::sqrt(se2 / n - se * se / n / n);
    ASSERT_GT(wet, n / 2);
    // Submerged sites: 1e-3 of the signal's standard deviation, the accuracy farm runs are held
    // to (fairlead tension within 0.1 % of its standard deviation of the exact-sum run). A site
    // crossing the surface sees the shortest waves undecayed, whose curvature over the cache
    // distance (0.05 rad of them: (0.05)^2 / 2 of their share) is the largest error: 2e-3 there
    // (measured 0.75e-3 in u, 1.5e-3 in a).
    const double tol = path.z0 + path.dz > 0.0 ? 2e-3 : 1e-3;
    EXPECT_LT(err_u / std_u, tol) << "z0 " << path.z0;
    EXPECT_LT(err_a / std_a, tol) << "z0 " << path.z0;
    EXPECT_LT(err_eta / std_eta, tol) << "z0 " << path.z0;
    const double std_p = std::sqrt(sp2 / wet - sp * sp / wet / wet);
    EXPECT_LT(err_p / std_p, tol) << "z0 " << path.z0;
    std::printf("cached pressure along the path at %g m: largest error %.2e of its std\n", path.z0, err_p / std_p);
  }
}

// A line's store (WaveSites: blocks of sites, coefficients in single precision) against one
// WaveProbe per site: the same samples at the same instants, so they differ only by the
// coefficients' rounding to float. Nine sites: one whole block, a partial one through the
// batch (three sites), and two sites one at a time (a line's end nodes), moving near the
// surface (crossing it), at mid depth and near the seabed.
TEST(Waves, LineStoreAgreesWithOneProbePerSite) {
  env::WaveSpec spec;
  spec.kind = env::WaveSpec::Kind::Jonswap;
  spec.hs = 6.0, spec.tp = 10.0, spec.components = 200, spec.seed = 5;
  const env::WaveField sea(spec, 200.0, kG);
  const int n = 9, batch = 7;
  env::WaveSites sites(n);
  std::vector<env::WaveProbe> probes(n);
  double err_u = 0.0, err_a = 0.0, err_eta = 0.0, max_u = 0.0, max_a = 0.0, max_eta = 0.0;
  int dry = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = 0.002 * i;
    double x[n], y[n], z[n], ux[n], uy[n], uz[n], ax[n], ay[n], az[n];
    for (int j = 0; j < n; ++j) {
      x[j] = 25.0 * j + 2.0 * std::sin(0.3 * t + j), y[j] = 5.0 * j;
      z[j] = j % 3 == 0 ? 1.5 * std::sin(0.4 * t + j) - 0.5 : j % 3 == 1 ? -60.0 + j : -195.0 + 0.1 * j;
      ux[j] = uy[j] = uz[j] = 0.0;
    }
    sea.kinematics(sites, batch, x, y, z, t, ux, uy, uz, ax, ay, az);
    for (int j = batch; j < n; ++j) {
      Vec3 u, a;
      sea.kinematics(Vec3(x[j], y[j], z[j]), t, u, a, sites, j);
      ux[j] = u.x(), uy[j] = u.y(), uz[j] = u.z(), ax[j] = a.x(), ay[j] = a.y(), az[j] = a.z();
    }
    for (int j = 0; j < n; ++j) {
      const Vec3 r(x[j], y[j], z[j]);
      Vec3 u, a;
      sea.kinematics(r, t, u, a, probes[j]);
      dry += u.norm() == 0.0;
      max_u = std::max(max_u, u.norm()), max_a = std::max(max_a, a.norm());
      err_u = std::max(err_u, (Vec3(ux[j], uy[j], uz[j]) - u).norm());
      err_a = std::max(err_a, (Vec3(ax[j], ay[j], az[j]) - a).norm());
      if (j % 3 == 0) {
        const double eta = sea.elevation(r, t, probes[j]);
        max_eta = std::max(max_eta, std::abs(eta));
        err_eta = std::max(err_eta, std::abs(sea.elevation(r, t, sites, j) - eta));
      }
    }
  }
  EXPECT_GT(dry, 1000);  // the surface sites were out of the water part of the time
  // Single-precision coefficients (relative rounding 6e-8), some twenty terms of up to a few
  // times the result each: 1e-6 of the largest value bounds the difference; a wrong layout or
  // a dropped gradient term would be of the order of the value itself.
  EXPECT_LT(err_u, 1e-6 * max_u);
  EXPECT_LT(err_a, 1e-6 * max_a);
  EXPECT_LT(err_eta, 1e-6 * max_eta);
  EXPECT_GT(max_u, 0.5);
}

TEST(Waves, ExactKinematicsAndWheelerStretchingSumEveryComponent) {
  env::WaveSpec spec;
  spec.kind = env::WaveSpec::Kind::Jonswap;
  spec.hs = 6.0, spec.tp = 10.0, spec.components = 50;
  spec.kinematics = env::WaveSpec::Kinematics::Exact;
  const env::WaveField exact(spec, 200.0, kG);
  spec.kinematics = env::WaveSpec::Kinematics::Cached, spec.stretching = env::WaveSpec::Stretching::Wheeler;
  const env::WaveField wheeler(spec, 200.0, kG);
  EXPECT_FALSE(exact.cached());
  EXPECT_FALSE(wheeler.cached());  // its depth mapping moves with the surface: summed exactly
  env::WaveProbe probe;
  for (const env::WaveField* sea : {&exact, &wheeler}) {
    Vec3 u, a, ue, ae;
    const Vec3 r(3.0, 4.0, -2.0);
    sea->kinematics(r, 7.3, u, a, probe);
    sea->kinematics(r, 7.3, ue, ae);
    EXPECT_EQ(u, ue);
    EXPECT_EQ(a, ae);
    EXPECT_EQ(probe.step, -1);  // the cache was never used
  }
}

#include "TestFarms.hpp"
#include "model/Rod.hpp"
#include "solve/Integrator.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

TEST(Waves, FixedVerticalCylinderFeelsTheMorisonInertiaForce) {
  // A fixed vertical cylinder (d 1 m, z from -20 to -2 m, no drag) in a regular wave: the
  // horizontal force is rho (1 + Ca) A times the integral of the water's horizontal
  // acceleration, a w^2 sin(theta) (sinh(k (z2 + h)) - sinh(k (z1 + h))) / (k sinh(k h)).
  // The slices take the acceleration at their centres (a midpoint rule), whose error is
  // (k dz)^2 / 24 relative for this exponential profile: 4.2e-5 with 36 segments (dz 0.5 m),
  // a quarter of that with 72. Both are checked, and so is the ratio (second order).
  env::Environment env;
  env.depth = 50.0;
  const double H = 3.0, T = 8.0;
  env::WaveSpec ws;
  ws.kind = env::WaveSpec::Kind::Regular;
  ws.height = H, ws.period = T, ws.ramp = 0.0;  // the closed form at full amplitude
  env.waves = env::WaveField(ws, env.depth, kG);
  model::Rod rod;
  rod.type.diameter = 1.0, rod.type.mass_per_length = 100.0, rod.type.Ca = 1.0;
  rod.end_a = Vec3(0, 0, -20), rod.end_b = Vec3(0, 0, -2);
  const double a = H / 2, w = 2 * M_PI / T, k = env::waveNumber(w, env.depth, kG), h = env.depth;
  const double area = M_PI / 4.0, rho = env.water_density;
  const double integral = (std::sinh(k * (-2.0 + h)) - std::sinh(k * (-20.0 + h))) / (k * std::sinh(k * h));
  const double scale = rho * 2.0 * area * a * w * w * integral;  // the force amplitude
  double err[2] = {0.0, 0.0};
  for (int pass = 0; pass < 2; ++pass) {
    rod.segments = pass == 0 ? 36 : 72;
    const double dz = 18.0 / rod.segments, bound = 1.2 * (k * dz) * (k * dz) / 24.0;
    for (double t : {0.0, 1.0, 2.5, 5.9}) {
      core::Vec6 f;
      core::Mat6 m;
      rod.loads(rod.end_a, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), env, f, m, t, true);
      const double expected = scale * std::sin(-w * t);
      EXPECT_NEAR(f[0], expected, bound * scale) << rod.segments << " segments, t " << t;
      err[pass] = std::max(err[pass], std::abs(f[0] - expected));
      // Waves off (as in the static solve): no horizontal force.
      rod.loads(rod.end_a, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), env, f, m, t, false);
      EXPECT_EQ(f[0], 0.0);
    }
  }
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.4);
}

TEST(Waves, ChainUnderARegularWaveConvergesWithTheTimeStep) {
  // The Lowe & Langley (2006) wave cases of MoorDyn's tests need digitised inputs we do not have; instead the
  // OC4 chains (fairleads held) under a 6 m, 10 s regular wave: the fairlead tension swings by
  // a few kN (the wave reaches the upper chain: drag and inertia on the nodes), and RK2 at 2 ms
  // follows RK4 at 0.5 ms over 30 s to within 1 % of that swing.
  auto spec = testfarms::oc4Spec(20);
  env::WaveSpec ws;
  ws.kind = env::WaveSpec::Kind::Regular;
  ws.height = 6.0, ws.period = 10.0;
  spec.environment.waves = env::WaveField(ws, spec.environment.depth, spec.environment.gravity);
  auto tensions = [&](const char* scheme, double dt) {
    system::System sys(spec);
    VecX x = sys.initialState();
    solve::solveStatics(sys, x, spec.statics, nullptr);
    auto integ = solve::makeIntegrator(scheme);
    struct Log : solve::Observer {
      std::vector<double> t;
      void record(double, const system::System& s) override { t.push_back(s.reportedTension(0, true)); }
    } log;
    solve::runDynamics(sys, x, *integ, dt, 30.0, std::lround(0.5 / dt), log);
    return log.t;
  };
  const auto coarse = tensions("rk2", 0.002), fine = tensions("rk4", 0.0005);
  ASSERT_EQ(coarse.size(), fine.size());
  double worst = 0.0, lo = 1e300, hi = 0.0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    worst = std::max(worst, std::abs(coarse[i] - fine[i]));
    lo = std::min(lo, fine[i]), hi = std::max(hi, fine[i]);
  }
  EXPECT_GT(hi - lo, 1e3);  // the wave does load the chain
  EXPECT_LT(worst, 0.01 * (hi - lo));
  RecordProperty("tension_range", std::to_string(hi - lo));
  RecordProperty("rk2_2ms_error_of_swing", std::to_string(worst / (hi - lo)));
}

#include "core/Error.hpp"
#include "io/FarmReader.hpp"

TEST(Waves, FloatingPlatformIsExcitedAsTheLongWaveModelSays) {
  // The OC4 system (configs/oc4_floating.yaml) at rest on its chains in a 4 m, 12 s regular
  // wave: at t = 0 the crest is over it, the water at the centre of buoyancy accelerates
  // downwards, and the platform's heave acceleration is
  //   [(rho V + A33) a_z + rho g sum_i A_i eta_i] / (M + A33):
  // Froude-Krylov on the volume and the added mass's share, and the wave's pressure on its
  // water plane (the default patch: at the reference point, the heave stiffness's area).
  // Its fairleads' end-node
  // masses and the chains' own wave loads change it by less than 0.5 %. (The configured OC4
  // has an excitation table, checked below; `excitation: none` goes back to this model.)
  auto spec = io::readFarm(testfarms::sourcePath("farm/oc4_floating.yaml"), {"templates.oc4_float.body.excitation=none"});
  system::System still(spec);
  VecX x = still.initialState();
  solve::solveStatics(still, x, spec.statics, nullptr);
  env::WaveSpec ws;
  ws.kind = env::WaveSpec::Kind::Regular;
  ws.height = 4.0, ws.period = 12.0, ws.ramp = 0.0;  // the crest at t = 0, at full amplitude
  spec.environment.waves = env::WaveField(ws, spec.environment.depth, spec.environment.gravity);
  system::System sys(spec);
  VecX d(x.size());
  sys.rhs(0.0, x, d);
  const int o = static_cast<int>(x.size()) - 13;  // the body's block
  Vec3 u, a;
  spec.environment.waves.kinematics(Vec3(x[o], x[o + 1], x[o + 2] - 13.15), 0.0, u, a);
  const double rho = 1025.0, V = 13917.0, M = 1.40727e7, A33 = 1.47e7;
  const auto patches = spec.bodies.back().waterplanePatches(spec.environment);
  ASSERT_EQ(patches.size(), 1u);
  double pressure = 0.0;  // rho g sum A eta over the patches (the platform is level at rest)
  for (const auto& patch : patches)
    pressure += rho * spec.environment.gravity * patch.area *
                spec.environment.waves.elevation(x[o] + patch.x, x[o + 1] + patch.y, 0.0);
  const double expected = ((rho * V + A33) * a.z() + pressure) / (M + A33);
  EXPECT_LT(a.z(), -0.05);  // a real excitation
  EXPECT_GT(pressure, 0.5 * (rho * V + A33) * -a.z());  // the water plane's term is not small
  EXPECT_NEAR(d[o + 9], expected, 0.005 * std::abs(expected));
}

TEST(Waves, FloatingPlatformIsExcitedAsItsExcitationTableSays) {
  // configs/oc4_floating.yaml's OC4 with its excitation table in the same 4 m, 12 s wave, at
  // the crest and a quarter period later: the heave acceleration is Re(X3 e^(-i w t)) a / (M +
  // A33) with X3 the table's heave coefficient at 12 s (its row: |X3| 1.2188e6 N/m, 178.42
  // deg: against the crest), the water plane's long-wave pressure gone. Within 0.5 % (the
  // fairleads' end-node masses and the chains' wave loads, as above) and 1e-4 m/s^2, the
  // static solve's residual (a quarter period on, the heave force is 36 times smaller).
  auto spec = io::readFarm(testfarms::sourcePath("farm/oc4_floating.yaml"));
  ASSERT_TRUE(spec.bodies.back().excitation.given());
  system::System still(spec);
  VecX x = still.initialState();
  solve::solveStatics(still, x, spec.statics, nullptr);
  env::WaveSpec ws;
  ws.kind = env::WaveSpec::Kind::Regular;
  ws.height = 4.0, ws.period = 12.0, ws.ramp = 0.0;
  spec.environment.waves = env::WaveField(ws, spec.environment.depth, spec.environment.gravity);
  system::System sys(spec);
  const int o = static_cast<int>(x.size()) - 13;
  const double w = 2.0 * kPi / 12.0, k = spec.environment.waves.waveNumberOf(0), M = 1.40727e7, A33 = 1.47e7;
  const std::complex<double> X3 = spec.bodies.back().excitation.at(w)[1];
  EXPECT_NEAR(std::abs(X3), 1.2188e6, 1.0);
  for (const double t : {0.0, 3.0}) {
    VecX d(x.size());
    sys.rhs(t, x, d);
    const double theta = k * x[o] - w * t;  // the wave's phase at the reference point
    const double expected = 2.0 * (X3.real() * std::cos(theta) + X3.imag() * std::sin(theta)) / (M + A33);
    EXPECT_NEAR(d[o + 9], expected, 0.005 * std::abs(expected) + 1e-4) << "t = " << t;
  }
}

TEST(Waves, AnExcitationTableIsReadByPeriodAndInterpolatedInFrequency) {
  // Two rows, 10 s and 20 s: between them the complex coefficients go linearly in frequency,
  // outside they hold; phases in degrees (90: the load leads the elevation by a quarter period).
  const std::string farm = testfarms::sourcePath("farm/oc4_floating.yaml");
  const auto spec = io::readFarm(farm, {"templates.oc4_float.body.excitation.rows=[[10, 2.0e6, 90, 1.0e6, 0, 4.0e7, -90], "
                                        "[20, 1.0e6, 90, 3.0e6, 0, 2.0e7, -90]]"});
  const model::WaveExcitation& e = spec.bodies.back().excitation;
  const double w10 = 2.0 * kPi / 10.0, w20 = 2.0 * kPi / 20.0, w = 0.25 * w10 + 0.75 * w20;
  EXPECT_NEAR(std::abs(e.at(w10)[0] - std::complex<double>(0.0, 2.0e6)), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(e.at(w)[1] - std::complex<double>(0.25 * 1.0e6 + 0.75 * 3.0e6, 0.0)), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(e.at(0.1 * w20)[2] - std::complex<double>(0.0, -2.0e7)), 0.0, 1e-6);  // held
  EXPECT_NEAR(std::abs(e.at(10.0 * w10)[2] - std::complex<double>(0.0, -4.0e7)), 0.0, 1e-6);
  auto error = [&](const std::string& rows) {
    try {
      io::readFarm(farm, {"templates.oc4_float.body.excitation.rows=" + rows});
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    ADD_FAILURE() << "no InputError for " << rows;
    return std::string();
  };
  std::string m = error("[[10, 1, 0, 1, 0, 1, 0]]");
  EXPECT_NE(m.find("a table needs at least 2 rows, found 1"), std::string::npos) << m;
  m = error("[[10, -1, 0, 1, 0, 1, 0], [12, 1, 0, 1, 0, 1, 0]]");
  EXPECT_NE(m.find("amplitudes must be >= 0"), std::string::npos) << m;
  m = error("[[12, 1, 0, 1, 0, 1, 0], [10, 1, 0, 1, 0, 1, 0]]");
  EXPECT_NE(m.find("increase strictly"), std::string::npos) << m;
  m = error("[[10, 1, 0, 1, 0, 1], [12, 1, 0, 1, 0, 1]]");
  EXPECT_NE(m.find("excitation"), std::string::npos) << m;
}

TEST(Waves, WheelerStretchingMapsTheSurfaceToTheMeanWaterLevel) {
  // At the instantaneous surface Wheeler gives the linear kinematics of z = 0, under a crest
  // and under a trough alike; without stretching a trough's surface point keeps its own depth.
  env::WaveSpec s;
  s.kind = env::WaveSpec::Kind::Regular;
  s.height = 4.0, s.period = 9.0, s.ramp = 0.0;  // a crest and a trough at full amplitude
  const env::WaveField plain(s, 60.0, kG);
  s.stretching = env::WaveSpec::Stretching::Wheeler;
  const env::WaveField wheeler(s, 60.0, kG);
  const double T = 9.0;
  for (double t : {0.0, 0.5 * T}) {  // crest (eta = +2 m), then trough (eta = -2 m) at x = 0
    const double eta = plain.elevation(0.0, 0.0, t);
    Vec3 u_top, a_top, u_plain, a_plain;
    wheeler.kinematics(Vec3(0, 0, eta - 1e-12), t, u_top, a_top);
    // The linear values at z = 0 (closed form; the field itself has no water there in a trough).
    const double a = 2.0, w = 2 * M_PI / T, k = env::waveNumber(w, 60.0, kG), theta = -w * t;
    const Vec3 u0(a * w * std::cosh(k * 60.0) / std::sinh(k * 60.0) * std::cos(theta), 0.0, a * w * std::sin(theta));
    EXPECT_LT((u_top - u0).norm(), 1e-9 * u0.norm()) << "t " << t;
    plain.kinematics(Vec3(0, 0, eta - 1e-12), t, u_plain, a_plain);
    // Without stretching: the z = 0 values up to a crest; at a trough the values of its own depth.
    const double zt = std::min(eta, 0.0);
    const Vec3 expected(a * w * std::cosh(k * (zt + 60.0)) / std::sinh(k * 60.0) * std::cos(theta), 0.0,
                        a * w * std::sinh(k * (zt + 60.0)) / std::sinh(k * 60.0) * std::sin(theta));
    EXPECT_LT((u_plain - expected).norm(), 1e-9 * u0.norm()) << "t " << t;
    if (eta < 0.0) EXPECT_GT((u_plain - u0).norm(), 0.05 * u0.norm());  // and the two differ there
  }
}

// The start-up ramp: the whole field times r(t) = (1 - cos(pi t / T_r)) / 2 until T_r (two peak
// periods by default), its acceleration the time derivative of its velocity (r a + r' u), and
// the field unchanged to the bit from T_r on.
TEST(Waves, StartUpRampScalesTheFieldAndKeepsItsAccelerationTheRateOfItsVelocity) {
  env::WaveSpec s;
  s.kind = env::WaveSpec::Kind::Jonswap;
  s.hs = 6.0, s.tp = 10.0, s.components = 100, s.seed = 5;
  s.kinematics = env::WaveSpec::Kinematics::Exact;
  const env::WaveField ramped(s, 200.0, kG);
  EXPECT_DOUBLE_EQ(ramped.rampDuration(), 20.0);  // the default: two peak periods
  s.ramp = 0.0;
  const env::WaveField plain(s, 200.0, kG);
  const Vec3 r(3.0, -2.0, -6.0);
  Vec3 u, a, u0, a0;
  ramped.kinematics(r, 0.0, u, a);
  EXPECT_EQ(u.norm() + a.norm() + std::abs(ramped.elevation(r.x(), r.y(), 0.0)), 0.0);  // still water at t = 0
  for (double t : {1.0, 5.0, 10.0, 15.0, 19.9}) {
    const double f = 0.5 * (1.0 - std::cos(M_PI * t / 20.0)), df = 0.5 * M_PI / 20.0 * std::sin(M_PI * t / 20.0);
    ramped.kinematics(r, t, u, a);
    plain.kinematics(r, t, u0, a0);
    // One multiplication apart: rounding.
    EXPECT_NEAR(ramped.elevation(r.x(), r.y(), t), f * plain.elevation(r.x(), r.y(), t), 1e-12) << t;
    EXPECT_LT((u - f * u0).norm(), 1e-12 * (1.0 + u0.norm())) << t;
    EXPECT_LT((a - (f * a0 + df * u0)).norm(), 1e-12 * (1.0 + a0.norm() + u0.norm())) << t;
    // The acceleration is the velocity's rate: central differences over +-1 ms (error h^2 u''' / 6,
    // below 1e-6 of the acceleration for the fastest component, w = 1.9 rad/s).
    Vec3 up, um, dummy;
    ramped.kinematics(r, t + 1e-3, up, dummy);
    ramped.kinematics(r, t - 1e-3, um, dummy);
    EXPECT_LT(((up - um) / 2e-3 - a).norm(), 1e-5 * (1.0 + a.norm())) << t;
  }
  for (double t : {20.0, 25.0, 60.0}) {
    ramped.kinematics(r, t, u, a);
    plain.kinematics(r, t, u0, a0);
    EXPECT_EQ(u, u0) << t;
    EXPECT_EQ(a, a0) << t;
    EXPECT_EQ(ramped.elevation(r.x(), r.y(), t), plain.elevation(r.x(), r.y(), t)) << t;
  }
}

namespace moorfarm {

TEST(CurrentField, MultilinearOnItsGridHeldBeyondIt) {
  // A field linear in each coordinate separately (a product of linear factors, which
  // multilinear interpolation reproduces exactly on any grid) on an uneven grid: the value
  // anywhere inside, the grid's edge value outside, and a single-valued axis uniform.
  auto f = [](double x, double y, double z, double t) {
    return Vec3((1 + 0.01 * x) * (2 - 0.1 * y) * (1 + 0.002 * z) * (1 + 0.05 * t), 0.3 * x - z, 1e-3 * t);
  };
  const std::vector<double> xs = {-50, -10, 35}, ys = {0}, zs = {-100, -60, -5, 0}, ts = {0, 3, 10};
  std::vector<Vec3> u;
  for (double x : xs)
    for (double y : ys)
      for (double z : zs)
        for (double t : ts) u.push_back(f(x, y, z, t));
  const env::CurrentField field({xs, ys, zs, ts}, u);
  for (double x : {-50.0, -31.0, 0.0, 35.0})
    for (double z : {-100.0, -77.0, -2.0})
      for (double t : {0.0, 1.0, 9.5}) {
        const Vec3 expected = f(x, 0.0, z, t);
        EXPECT_NEAR((field.at(x, 123.0, z, t) - expected).norm(), 0.0, 1e-12 * expected.norm()) << x << " " << z << " " << t;
      }
  EXPECT_EQ(field.at(-80, 0, -150, -1), f(-50, 0, -100, 0));  // held below every axis
  EXPECT_EQ(field.at(90, 0, 3, 20), f(35, 0, 0, 10));          // and above
  // The largest speed over time at a point is at one of the grid's times.
  double largest = 0.0;
  for (double t : ts) largest = std::max(largest, f(12, 0, -30, t).norm());
  EXPECT_NEAR(field.maxSpeedAt(12, 0, -30), largest, 1e-12 * largest);
  EXPECT_THROW(env::CurrentField({xs, ys, zs, ts}, std::vector<Vec3>(3)), std::invalid_argument);
  EXPECT_THROW(env::CurrentField({std::vector<double>{1, 1}, ys, zs, ts}, std::vector<Vec3>(24)), std::invalid_argument);
}

TEST(Bathymetry, BilinearOnItsGridHeldBeyondIt) {
  // A surface bilinear in x and y (which bilinear interpolation reproduces exactly on any
  // grid) on an uneven grid: the height and slopes anywhere inside, the edge's outside (slope 0
  // across a held axis), and the highest over a rectangle at or above any height sampled in it.
  auto z = [](double x, double y) { return -40.0 + 0.2 * x - 0.05 * y + 1e-3 * x * y; };
  const std::vector<double> xs = {-50, -20, 5, 40}, ys = {-10, 0, 30};
  std::vector<double> zs;
  for (double x : xs)
    for (double y : ys) zs.push_back(z(x, y));
  const env::Bathymetry bed(xs, ys, zs);
  for (double x : {-50.0, -31.0, 0.0, 39.0})
    for (double y : {-10.0, -3.0, 17.0}) {
      double dx, dy;
      EXPECT_NEAR(bed.height(x, y, dx, dy), z(x, y), 1e-12) << x << " " << y;
      EXPECT_NEAR(dx, 0.2 + 1e-3 * y, 1e-12) << x << " " << y;
      EXPECT_NEAR(dy, -0.05 + 1e-3 * x, 1e-12) << x << " " << y;
    }
  double dx, dy;
  EXPECT_EQ(bed.height(-80, 50, dx, dy), z(-50, 30));  // held beyond both edges
  EXPECT_EQ(dx, 0.0);
  EXPECT_EQ(dy, 0.0);
  EXPECT_NEAR(bed.height(60, 10, dx, dy), z(40, 10), 1e-12);  // held in x, bilinear in y
  EXPECT_EQ(dx, 0.0);
  EXPECT_NEAR(dy, -0.05 + 1e-3 * 40, 1e-12);
  const double top = bed.highestIn(-30, -25, -5, -2);  // within the cell [-50, -20] x [-10, 0]
  for (double x = -30; x <= -25; x += 0.25)
    for (double y = -5; y <= -2; y += 0.25) EXPECT_GE(top, bed.height(x, y));
  EXPECT_EQ(top, std::max({z(-50, -10), z(-50, 0), z(-20, -10), z(-20, 0)}));  // that cell's corners
  EXPECT_EQ(bed.highestIn(60, 70, -10, 30), std::max({z(40, -10), z(40, 0), z(40, 30)}));  // beyond: the edge's
  EXPECT_NEAR(bed.mean(), std::accumulate(zs.begin(), zs.end(), 0.0) / 12.0, 1e-12);
  EXPECT_THROW(env::Bathymetry(xs, ys, std::vector<double>(11)), std::invalid_argument);
  EXPECT_THROW(env::Bathymetry({0, 0}, ys, std::vector<double>(6)), std::invalid_argument);
}

TEST(Waves, RecordComponentsAreTheSamplesFourierSeries) {
  // A record of N samples (even: the alternating Nyquist term has half weight) starting at
  // t0 = 5 s: the components, summed, give back every sample less the mean, at t0 + n step.
  // N = 40 (2^3 x 5) takes the FFT directly, N = 106 and 2 x 1009 (large prime factors) by
  // Bluestein's transform.
  for (const int count : {40, 106, 2018}) {
    const double step = 0.25, t0 = 5.0;
    std::vector<double> t, eta;
    for (int n = 0; n <= count; ++n) {
      t.push_back(t0 + n * step);
      eta.push_back(0.1 + std::sin(0.7 * n) + 0.3 * ((n % 2) ? -1.0 : 1.0) + 0.2 * std::cos(0.05 * n * n));
    }
    double mean = 0.0;
    const auto comps = env::recordComponents(t, eta, t0, step, count, 1e9, 0.3, &mean);
    double sum = 0.0;
    for (int n = 0; n < count; ++n) sum += eta[n];
    EXPECT_NEAR(mean, sum / count, 1e-14);
    EXPECT_EQ(comps.size(), static_cast<std::size_t>(count / 2)) << count;  // every bin has an amplitude here
    for (int n = 0; n < count; ++n) {
      double series = mean;
      for (const auto& c : comps) series += c.amplitude * std::cos(-c.omega * t[n] + c.phase);  // at x' = 0
      // A sum of N / 2 terms of order 1 each, from transforms rounded at 1e-16 a step: 1e-12.
      EXPECT_NEAR(series, eta[n], 1e-12) << count << " samples, sample " << n;
    }
    for (const auto& c : comps) EXPECT_EQ(c.heading, 0.3);
    // max_omega keeps the bins at or below it: omega_k = 2 pi k / (count step), 5 of them
    // below 5.5 of that spacing.
    EXPECT_EQ(env::recordComponents(t, eta, t0, step, count, 2.0 * kPi * 5.5 / (count * step), 0.0).size(), 5u);
  }
}

}  // namespace moorfarm

TEST(Waves, ALineNodesWaterLoadIsContinuousAsItRisesThroughTheSurface) {
  // A node at the surface is wet where its half segments dip below it: its buoyancy, drag and
  // the water's inertia go with its wet fraction, which is continuous in its height. So must
  // the water's motion it feels: just above the surface its wet part moves with the surface
  // water, not with the still air (once a node there felt no water motion, and its load jumped
  // by its wet half's drag and inertia as it crossed). A slack two-segment line lying along the
  // surface of a regular wave, its middle node just below and just above the surface under it:
  // its accelerations agree to what the wet fraction's own change gives. With the waves summed
  // exactly, 1 um either side; through the cache, whose surface is its interpolation's, 1 mm.
  for (const auto kinematics : {env::WaveSpec::Kinematics::Exact, env::WaveSpec::Kinematics::Cached}) {
    const bool exact = kinematics == env::WaveSpec::Kinematics::Exact;
    env::Environment env;
    env.depth = 50.0;
    env::WaveSpec ws;
    ws.kind = env::WaveSpec::Kind::Regular;
    ws.height = 2.0, ws.period = 8.0, ws.ramp = 0.0, ws.kinematics = kinematics;
    env.waves = env::WaveField(ws, env.depth, kG);
    model::LineType type;
    type.diameter = 0.2, type.mass_per_length = 20.0, type.EA = 1e8, type.Cd = 1.2, type.Ca = 1.0, type.CdAx = 0.2;
    model::Line line("L", type, 10.0, 2, env);
    const double dz = exact ? 1e-6 : 1e-3;
    // The wet fraction of a half-submerged horizontal cylinder changes by 2 / (pi r) per metre:
    // over 2 dz, 1.3e-5 (exact) and 1.3e-2 (cached) of the node's wet loads; twice that allowed.
    // Without the water's motion above the surface the waves' share would jump by half.
    const double tolerance = 2.0 * 2.0 / (kPi * 0.1) * 2.0 * dz;
    for (const double t : {0.7, 2.0, 3.3, 6.1}) {
      const double eta = env.waves.elevation(0.0, 0.0, t);
      const Vec3 ra(-4.9, 0.0, env.waves.elevation(-4.9, 0.0, t)), rb(4.9, 0.0, env.waves.elevation(4.9, 0.0, t));
      const Vec3 v = Vec3::Zero();
      auto accel = [&](double offset, bool waves) {
        const double pos[3] = {0.0, 0.0, eta + offset}, vel[3] = {0.0, 0.0, 0.0};
        double acc[3];
        line.setClock(t, waves);
        line.evaluate(ra, v, rb, v, pos, vel, acc);
        return Vec3(acc[0], acc[1], acc[2]);
      };
      const Vec3 below = accel(-dz, true), above = accel(dz, true), still = accel(-dz, false);
      // The node's wet loads: the waves' share (drag and inertia) and its buoyancy (in still
      // water its acceleration is buoyancy's less gravity).
      const double share = (below - still).norm(), wet = share + (still + kG * Vec3::UnitZ()).norm();
      EXPECT_GT(share, 0.05) << "t " << t;
      EXPECT_LT((above - below).norm(), tolerance * wet)
          << (exact ? "exact" : "cached") << ", t " << t << ": below " << below.transpose() << ", above " << above.transpose();
    }
  }
}
