// The kinematics through caches: a site's samples (WaveProbe, or one slot of a WaveSites store)
// kept for a cache step and interpolated in time and space; sampled again (sample(), in
// Waves.cpp) at a new step or when the site has moved beyond its reach. Built with the same
// options as Waves.cpp (src/CMakeLists.txt).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/Dispatch.hpp"
#include "env/Waves.hpp"

namespace moorfarm::env {

void WaveField::refresh(const Vec3& r, std::int64_t step, WaveProbe& probe) const {
  const double reach = probe.reach > 0.0 ? probe.reach : cache_distance_;
  if (step != probe.step) {
    sample(r, step, probe);
  } else if ((r - probe.origin).squaredNorm() > reach * reach) {
    sample(ahead(r, probe.origin, reach), step, probe);
  }
}

const WaveProbe& WaveField::fresh(const Vec3& r, double t, WaveProbe& probe) const {
  refresh(r, static_cast<std::int64_t>(std::floor(t * inv_cache_step_)), probe);
  return probe;
}

Vec3 WaveField::ahead(const Vec3& r, const Vec3& origin, double reach) {
  // 0.9 of the reach, not all of it: a site left on the edge of its reach would be stale again
  // at once, by rounding (and then differently in a store's vector test and a probe's).
  const Vec3 d = r - origin;
  const double n = d.norm();
  return n > 0.0 ? Vec3(r + (0.9 * reach / n) * d) : r;
}

namespace {
/// The powers 1, s, s^2, s^3 of a cache step's fraction s.
struct Powers {
  double p1, p2, p3;
  explicit Powers(double s) : p1(s), p2(s * s), p3(s * s * s) {}
};
template <class V>
inline V lineAt(const V* c, const Powers& s) {
  return c[0] + s.p1 * c[1];
}
template <class V>
inline V cubicAt(const V* c, const Powers& s) {
  return c[0] + s.p1 * c[1] + s.p2 * c[2] + s.p3 * c[3];
}
}  // namespace

double WaveField::elevation(const Vec3& r, double t, WaveProbe& probe) const {
  if (!cached_ || r.z() < -amp_sum_ - cache_distance_) return elevation(r.x(), r.y(), t);
  const WaveProbe& p = fresh(r, t, probe);
  const Powers s(t * inv_cache_step_ - static_cast<double>(p.step));
  return cubicAt(p.eta, s) + lineAt(p.eta_x, s) * (r.x() - p.origin.x()) + lineAt(p.eta_y, s) * (r.y() - p.origin.y());
}

double WaveField::pressure(const Vec3& r, double t, WaveProbe& probe) const {
  if (!cached_ || amp_.empty()) return pressure(r, t);
  if (r.z() < quiet_below_) return 0.0;
  const WaveProbe& p = fresh(r, t, probe);
  const Powers s(t * inv_cache_step_ - static_cast<double>(p.step));
  const Vec3 d(r.x() - p.origin.x(), r.y() - p.origin.y(), std::min(r.z(), 0.0) - std::min(p.origin.z(), 0.0));
  if (r.z() > -amp_sum_ && r.z() > cubicAt(p.eta, s) + lineAt(p.eta_x, s) * d.x() + lineAt(p.eta_y, s) * d.y()) return 0.0;
  // Its gradient is minus the acceleration (linearised Euler).
  return cubicAt(p.p, s) - cubicAt(p.a, s).dot(d);
}

void WaveField::kinematics(const Vec3& r, double t, Vec3& u, Vec3& a, WaveProbe& probe) const {
  if (!cached_) return kinematics(r, t, u, a);
  double ux = 0.0, uy = 0.0, uz = 0.0;
  double ax, ay, az;
  kinematics(1, &r.x(), &r.y(), &r.z(), t, &probe, &ux, &uy, &uz, &ax, &ay, &az);
  u = Vec3(ux, uy, uz), a = Vec3(ax, ay, az);
}

MOORFARM_HOT void WaveField::kinematics(int n, const double* x, const double* y, const double* z, double t, WaveProbe* probes,
                           double* ux, double* uy, double* uz, double* ax, double* ay, double* az) const {
  if (!cached_ || amp_.empty()) {
    for (int j = 0; j < n; ++j) {
      Vec3 u, a;
      kinematics(Vec3(x[j], y[j], z[j]), t, u, a);
      if (ux) ux[j] += u.x(), uy[j] += u.y(), uz[j] += u.z();
      ax[j] = a.x(), ay[j] = a.y(), az[j] = a.z();
    }
    return;
  }
  // Every site's samples are for the same cache step once fresh: one fraction s for all.
  const double tau = t * inv_cache_step_;
  const auto step = static_cast<std::int64_t>(std::floor(tau));
  const Powers s(tau - static_cast<double>(step));
  for (int j = 0; j < n; ++j) {
    const Vec3 r(x[j], y[j], z[j]);
    if (r.z() < quiet_below_) {  // every component has decayed below the cutoff here
      ax[j] = ay[j] = az[j] = 0.0;
      continue;
    }
    WaveProbe& p = probes[j];
    refresh(r, step, p);
    const Vec3 d(r.x() - p.origin.x(), r.y() - p.origin.y(), std::min(r.z(), 0.0) - std::min(p.origin.z(), 0.0));
    // Near the surface: out of the water above it.
    if (r.z() > -amp_sum_ && r.z() > cubicAt(p.eta, s) + lineAt(p.eta_x, s) * d.x() + lineAt(p.eta_y, s) * d.y()) {
      ax[j] = ay[j] = az[j] = 0.0;
      continue;
    }
    const Vec3 u = cubicAt(p.u, s) + p.grad_u[0] * d + s.p1 * (p.grad_u[1] * d);
    const Vec3 a = cubicAt(p.a, s) + p.grad_a[0] * d + s.p1 * (p.grad_a[1] * d);
    if (ux) ux[j] += u.x(), uy[j] += u.y(), uz[j] += u.z();
    ax[j] = a.x(), ay[j] = a.y(), az[j] = a.z();
  }
}

void WaveSites::resize(int n) {
  n_ = n;
  step_.assign(n, -1);
  const auto blocks = static_cast<std::size_t>((n + kLanes - 1) / kLanes);
  origin_.assign(blocks * 3 * kLanes, 0.0);
  coefs_.assign(blocks * kCoefs * kLanes, 0.0f);
}

void WaveSites::store(int j, const WaveProbe& p) {
  step_[j] = p.step;
  double* o = origin(j);
  o[0] = p.origin.x(), o[kLanes] = p.origin.y(), o[2 * kLanes] = p.origin.z();
  Coef* c = coefs(j);
  auto at = [&](int f) -> Coef& { return c[f * kLanes]; };
  for (int q = 0; q < 4; ++q) at(kEta + q) = static_cast<Coef>(p.eta[q]);
  for (int q = 0; q < 2; ++q)
    at(kEtaX + q) = static_cast<Coef>(p.eta_x[q]), at(kEtaY + q) = static_cast<Coef>(p.eta_y[q]);
  for (int i = 0; i < 3; ++i)
    for (int q = 0; q < 4; ++q)
      at(kU + 4 * i + q) = static_cast<Coef>(p.u[q][i]), at(kA + 4 * i + q) = static_cast<Coef>(p.a[q][i]);
  // The five independent entries of each gradient (sample() builds them symmetric, traceless).
  const int row[5] = {0, 0, 0, 1, 1}, col[5] = {0, 1, 2, 1, 2};
  for (int e = 0; e < 5; ++e)
    for (int q = 0; q < 2; ++q) {
      at(kGU + 2 * e + q) = static_cast<Coef>(p.grad_u[q](row[e], col[e]));
      at(kGA + 2 * e + q) = static_cast<Coef>(p.grad_a[q](row[e], col[e]));
    }
}

namespace {
// One block's kLanes values as one vector (GCC and Clang vector extensions: AVX registers where
// the build has them, SSE pairs where not).
using Lanes = double __attribute__((vector_size(WaveSites::kLanes * sizeof(double))));
using Steps = std::int64_t __attribute__((vector_size(WaveSites::kLanes * sizeof(std::int64_t))));
MOORFARM_INLINE Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
MOORFARM_INLINE void save(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }
/// kLanes coefficients to double, written element by element: GCC 12 makes this one vcvtps2pd
/// from memory with AVX (in a clone too) and two cvtps2pd without; __builtin_convertvector of
/// a loaded float vector became two converts and an insert per field.
MOORFARM_INLINE Lanes widen(const WaveSites::Coef* p) {
  static_assert(WaveSites::kLanes == 4, "four elements");
  return Lanes{p[0], p[1], p[2], p[3]};
}
/// The freshness test of WaveField::stale for sites of a store, on one site (bools) or a block
/// (vector masks): a new cache step, or moved farther than the reach; never below the quiet depth.
template <class Step, class D>
MOORFARM_INLINE auto staleAt(Step last, std::int64_t step, D dx, D dy, D dz, double reach2, D z, double quiet) {
  return ((last != step) | (dx * dx + dy * dy + dz * dz > reach2)) & (z >= quiet);
}

/// The block's sites whose samples are fresh (o and c its origins and coefficients; x ... az
/// its kLanes sites' positions and outputs): the interpolation of WaveField::kinematics for one
/// probe, one vector operation per term for the block. A site below `quiet`, or above `low` and
/// above the surface, gets zero.
template <bool Velocity>
MOORFARM_INLINE void interpolate(const double* o, const WaveSites::Coef* c, const double* x, const double* y, const double* z,
                        double quiet, double low, double s1, double* ux, double* uy, double* uz, double* ax,
                        double* ay, double* az) {
  using S = WaveSites;
  constexpr int L = S::kLanes;
  const double s2 = s1 * s1, s3 = s2 * s1;
  auto at = [&](int f) MOORFARM_INLINE_LAMBDA { return widen(c + f * L); };
  auto cubic = [&](int f) MOORFARM_INLINE_LAMBDA { return at(f) + s1 * at(f + 1) + s2 * at(f + 2) + s3 * at(f + 3); };
  auto line = [&](int f) MOORFARM_INLINE_LAMBDA { return at(f) + s1 * at(f + 1); };
  const Lanes zero = {}, Z = load(z), oz = load(o + 2 * L);
  const Lanes dx = load(x) - load(o), dy = load(y) - load(o + L);
  const Lanes dz = (Z < zero ? Z : zero) - (oz < zero ? oz : zero);
  const Lanes eta = cubic(S::kEta) + line(S::kEtaX) * dx + line(S::kEtaY) * dy;
  const auto dry = (Z < quiet) | ((Z > low) & (Z > eta));
  const Lanes keep = dry ? zero : zero + 1.0;
  // The velocity and the acceleration: the cubic in time plus the gradient (linear in time)
  // times the offset, the gradient symmetric and traceless (WaveSites).
  auto value = [&](int cubic_at, int g, double* vx, double* vy, double* vz, bool add) MOORFARM_INLINE_LAMBDA {
    const Lanes xx = line(g), xy = line(g + 2), xz = line(g + 4), yy = line(g + 6), yz = line(g + 8);
    const Lanes v0 = keep * (cubic(cubic_at) + xx * dx + xy * dy + xz * dz);
    const Lanes v1 = keep * (cubic(cubic_at + 4) + xy * dx + yy * dy + yz * dz);
    const Lanes v2 = keep * (cubic(cubic_at + 8) + xz * dx + yz * dy - (xx + yy) * dz);
    save(vx, add ? load(vx) + v0 : v0), save(vy, add ? load(vy) + v1 : v1), save(vz, add ? load(vz) + v2 : v2);
  };
  if (Velocity) value(S::kU, S::kGU, ux, uy, uz, true);
  value(S::kA, S::kGA, ax, ay, az, false);
}
}  // namespace

void WaveField::freshen(WaveSites& sites, int j, int count, const double* x, const double* y, const double* z,
                        std::int64_t step) const {
  // The sites' freshness tests first, without a branch (one vector compare for a block), then
  // the rare stale ones sampled.
  using S = WaveSites;
  constexpr int L = S::kLanes;
  const double* o = sites.origin(j);
  const std::int64_t* steps = sites.step_.data() + j;
  const double reach2 = cache_distance_ * cache_distance_;
  bool stale[L] = {};
  bool any = false;
  for (int l = 0; l < count; ++l) {
    stale[l] = staleAt(steps[l], step, x[l] - o[l], y[l] - o[L + l], z[l] - o[2 * L + l], reach2, z[l], quiet_below_);
    any |= stale[l];
  }
  if (!any) return;
  for (int l = 0; l < count; ++l) {
    if (!stale[l]) continue;
    WaveProbe probe;
    const Vec3 r(x[l], y[l], z[l]);
    const bool moved = steps[l] == step;  // stale by distance within the step
    sample(moved ? ahead(r, Vec3(o[l], o[L + l], o[2 * L + l]), cache_distance_) : r, step, probe);
    sites.store(j + l, probe);
  }
}

MOORFARM_HOT void WaveField::kinematics(WaveSites& sites, int n, const double* x, const double* y, const double* z, double t,
                           double* ux, double* uy, double* uz, double* ax, double* ay, double* az) const {
  if (!cached_ || amp_.empty()) {
    kinematics(n, x, y, z, t, nullptr, ux, uy, uz, ax, ay, az);  // the exact sum (no probes used)
    return;
  }
  const double tau = t * inv_cache_step_;
  const auto step = static_cast<std::int64_t>(std::floor(tau));
  const double s = tau - static_cast<double>(step), quiet = quiet_below_, low = -amp_sum_;
  constexpr int L = WaveSites::kLanes;
  const double reach2 = cache_distance_ * cache_distance_;
  int j = 0;
  for (; j + L <= n; j += L) {  // whole blocks
    // Freshness in one vector test for the block (sampling is rare: at a new cache step, or a
    // node that moved farther than the cache distance).
    const double* o = sites.origin(j);
    const Lanes Z = load(z + j);
    Steps last;
    std::memcpy(&last, sites.step_.data() + j, sizeof last);
    const auto stale = staleAt(last, step, load(x + j) - load(o), load(y + j) - load(o + L), Z - load(o + 2 * L),
                               reach2, Z, quiet);
    bool any = false;
    for (int l = 0; l < L; ++l) any |= stale[l] != 0;
    if (any) freshen(sites, j, L, x + j, y + j, z + j, step);
    if (ux)
      interpolate<true>(sites.origin(j), sites.coefs(j), x + j, y + j, z + j, quiet, low, s, ux + j, uy + j, uz + j,
                        ax + j, ay + j, az + j);
    else
      interpolate<false>(sites.origin(j), sites.coefs(j), x + j, y + j, z + j, quiet, low, s, ux, uy, uz, ax + j,
                         ay + j, az + j);
  }
  if (j < n) blockPart(sites, j, n - j, x + j, y + j, z + j, step, s, ux ? ux + j : nullptr, uy + j, uz + j, ax + j,
                       ay + j, az + j);
}

MOORFARM_HOT void WaveField::blockPart(WaveSites& sites, int j, int count, const double* x, const double* y, const double* z,
                          std::int64_t step, double s, double* ux, double* uy, double* uz, double* ax, double* ay,
                          double* az) const {
  // Sites [j, j + count) of one block through copies into the block's lanes; the block's other
  // lanes (other sites of the store, or padding) are read but placed below the quiet depth, so
  // that they give zero and nothing is written to them.
  constexpr int L = WaveSites::kLanes;
  freshen(sites, j, count, x, y, z, step);
  const int first = j % L;
  double px[L], py[L], pz[L], pu[3][L], pa[3][L];
  for (int l = 0; l < L; ++l) {  // whole-block loops with selects (no copies of variable length)
    const int k = l - first;
    const bool in = k >= 0 && k < count;
    px[l] = in ? x[k] : 0.0, py[l] = in ? y[k] : 0.0, pz[l] = in ? z[k] : quiet_below_ - 1.0;
    pu[0][l] = in && ux ? ux[k] : 0.0, pu[1][l] = in && ux ? uy[k] : 0.0, pu[2][l] = in && ux ? uz[k] : 0.0;
  }
  interpolate<true>(sites.origin(j - first), sites.coefs(j - first), px, py, pz, quiet_below_, -amp_sum_, s, pu[0],
                    pu[1], pu[2], pa[0], pa[1], pa[2]);
  for (int l = 0; l < L; ++l) {
    const int k = l - first;
    if (k < 0 || k >= count) continue;
    if (ux) ux[k] = pu[0][l], uy[k] = pu[1][l], uz[k] = pu[2][l];
    ax[k] = pa[0][l], ay[k] = pa[1][l], az[k] = pa[2][l];
  }
}

void WaveField::kinematics(const Vec3& r, double t, Vec3& u, Vec3& a, WaveSites& sites, int j) const {
  if (!cached_) return kinematics(r, t, u, a);
  const double tau = t * inv_cache_step_;
  const auto step = static_cast<std::int64_t>(std::floor(tau));
  double ux = 0.0, uy = 0.0, uz = 0.0, ax, ay, az;
  blockPart(sites, j, 1, &r.x(), &r.y(), &r.z(), step, tau - static_cast<double>(step), &ux, &uy, &uz, &ax, &ay, &az);
  u = Vec3(ux, uy, uz), a = Vec3(ax, ay, az);
}

double WaveField::elevation(const Vec3& r, double t, WaveSites& sites, int j) const {
  if (!cached_ || r.z() < -amp_sum_ - cache_distance_) return elevation(r.x(), r.y(), t);
  const double tau = t * inv_cache_step_;
  const auto step = static_cast<std::int64_t>(std::floor(tau));
  freshen(sites, j, 1, &r.x(), &r.y(), &r.z(), step);
  using S = WaveSites;
  const Powers s(tau - static_cast<double>(step));
  const WaveSites::Coef* c = sites.coefs(j);
  const double* o = sites.origin(j);
  auto at = [&](int f) { return static_cast<double>(c[f * S::kLanes]); };
  return at(S::kEta) + s.p1 * at(S::kEta + 1) + s.p2 * at(S::kEta + 2) + s.p3 * at(S::kEta + 3) +
         (at(S::kEtaX) + s.p1 * at(S::kEtaX + 1)) * (r.x() - o[0]) +
         (at(S::kEtaY) + s.p1 * at(S::kEtaY + 1)) * (r.y() - o[S::kLanes]);
}

}  // namespace moorfarm::env
