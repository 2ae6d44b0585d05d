#include "model/Line.hpp"

#include "core/Dispatch.hpp"
#include "model/Cylinder.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <type_traits>

namespace moorfarm::model {
namespace {

/// What acts on a node besides its segments' axial forces and bending, per node of a whole
/// segment's length: optional coefficients are zero when their term is off.
struct NodeCoefficients {
  double weight_z = 0.0;                        // (rho A - w) g l0 [N]: weight and buoyancy
  double buoyancy_z = 0.0, dry_weight_z = 0.0;  // rho A g l0, w g l0 [N] (at the free surface)
  double drag_n = 0.0, drag_t = 0.0;            // 0.5 rho Cd d l0, 0.5 rho CdAx pi d l0 [kg/m]
  double inertia_n = 0.0, inertia_t = 0.0;      // rho V (1 + Ca), rho V (1 + CaAx) [kg]
  double z_bed = 0.0, bed_k = 0.0, bed_c = 0.0;  // seabed height [m], contact stiffness, damping
  double mu = 0.0, v_slip = 1.0;                 // friction coefficient, friction velocity [m/s]
};

/// The one definition of a node's load (paper eqs. 3-4 and the seabed), added to f, which
/// holds the segments' axial forces: weight and buoyancy, Morison drag on the water's velocity
/// relative to the node split along and across the unit tangent t, seabed contact with
/// regularised Coulomb friction, and the Morison inertia of the accelerating water. `share` is
/// the node's part of a segment's length (1 inside, 1/2 at an end), `wet` the wet part of it,
/// which carries buoyancy, drag and the water's inertia (the node's own weight stays whole).
/// The internal nodes' SIMD loop and the end nodes both call it: each term switched off at
/// compile time is one the scene does not have (a run-time condition in the loop keeps GCC
/// from vectorising it). Scalar and branch-free, so it inlines into the loop's lanes; forced
/// to (GCC 12 left the OC4 line's evaluation 4-6 % slower at 20 and 40 segments otherwise,
/// tests/bench/bench_line_kernel).
template <bool Drag, bool Grounded, bool Surface, bool Current, bool Inertia>
[[gnu::always_inline]] inline void addNodeLoad(const NodeCoefficients& k, double share, double wet, double tx, double ty, double tz,
                        double z, double vx, double vy, double vz, double cx, double cy, double cz, double wax,
                        double way, double waz, double& fx, double& fy, double& fz) {
  const double f = Surface ? wet : 1.0;
  fz += share * (Surface ? f * k.buoyancy_z - k.dry_weight_z : k.weight_z);
  if constexpr (Drag) {
    double ux = -vx, uy = -vy, uz = -vz;
    if constexpr (Current) ux += cx, uy += cy, uz += cz;
    const double ut = ux * tx + uy * ty + uz * tz;
    ux -= ut * tx;
    uy -= ut * ty;
    uz -= ut * tz;
    const double sf = share * f;
    const double cn = sf * k.drag_n * std::sqrt(ux * ux + uy * uy + uz * uz);
    const double ct = sf * k.drag_t * std::abs(ut) * ut;
    fx += cn * ux + ct * tx;
    fy += cn * uy + ct * ty;
    fz += cn * uz + ct * tz;
  }
  if constexpr (Grounded) {
    // Spring-damper over the contact area d*l below the seabed (it never pulls), and
    // regularised Coulomb friction (mu = 0 when the scene has none).
    const double pen = k.z_bed - z;
    const double spring = k.bed_k * pen - k.bed_c * vz;
    const double normal = pen > 0.0 && spring > 0.0 ? share * spring : 0.0;
    fz += normal;
    const double vh = std::sqrt(vx * vx + vy * vy);
    const double c = k.mu * normal / (vh > k.v_slip ? vh : k.v_slip);
    fx -= c * vx;
    fy -= c * vy;
  }
  if constexpr (Inertia) {
    // Froude-Krylov plus added mass, across and along the tangent.
    const double at = wax * tx + way * ty + waz * tz;
    const double fn = share * f * k.inertia_n, ft = share * f * k.inertia_t;
    fx += fn * (wax - at * tx) + ft * at * tx;
    fy += fn * (way - at * ty) + ft * at * ty;
    fz += fn * (waz - at * tz) + ft * at * tz;
  }
}

/// Everything the internal-node loop reads, as plain pointers and numbers, so that the loop
/// compiles to SIMD code. Bending forces are zeros without bending stiffness; the water's
/// velocity and acceleration are read only by the kernels with current or inertia.
struct NodeKernel {
  int m = 0;  // internal nodes
  const double *sx, *sy, *sz, *ten;            // segments 0..N-1
  const double *vx, *vy, *vz, *pz;             // nodes 0..N
  const double *bx, *by, *bz;                  // bending forces on nodes 0..N
  const double *cx, *cy, *cz;                  // water velocity at internal nodes
  const double *wx, *wy, *wz;                  // water acceleration at internal nodes
  double *ax, *ay, *az;                        // accelerations of internal nodes
  NodeCoefficients load;
  double axial_fraction, inv_mass;
  // Nodes at the free surface: each node's wet fraction (nodes 0..N) scales its buoyancy,
  // added mass, drag and the water's inertia force; the node's own weight and mass stay.
  const double* wet = nullptr;
  double dry_mass = 0.0, added_iso = 0.0, added_axial = 0.0;  // w l0, rho V Ca, rho V (CaAx - Ca) [kg]
};

// One loop per combination of terms, each compiled without the others.
template <bool Drag, bool Grounded, bool Surface, bool Current, bool Inertia>
MOORFARM_HOT void runNodeKernel(const NodeKernel& k) {
  const int m = k.m;
  const double* __restrict sx = k.sx;
  const double* __restrict sy = k.sy;
  const double* __restrict sz = k.sz;
  const double* __restrict ten = k.ten;
  const double* __restrict vx = k.vx;
  const double* __restrict vy = k.vy;
  const double* __restrict vz = k.vz;
  const double* __restrict pz = k.pz;
  double* __restrict ax = k.ax;
  double* __restrict ay = k.ay;
  double* __restrict az = k.az;
  const NodeCoefficients load = k.load;
  const double frac = k.axial_fraction, inv_mass = k.inv_mass;
  const double* __restrict cx = k.cx;
  const double* __restrict cy = k.cy;
  const double* __restrict cz = k.cz;
  const double* __restrict bx = k.bx;  // never null: zeros without bending
  const double* __restrict by = k.by;
  const double* __restrict bz = k.bz;
  const double* __restrict wax = k.wx;
  const double* __restrict way = k.wy;
  const double* __restrict waz = k.wz;
  const double* __restrict wet = k.wet;
  const double m_dry = k.dry_mass, m_add = k.added_iso, m_ax = k.added_axial;
#pragma omp simd
  for (int j = 0; j < m; ++j) {
    const int i = j + 1;  // node i sits between segments j and i
    double f = 1.0;       // the node's wet fraction
    if constexpr (Surface) f = wet[i];
    // Tangent: normalised sum of the two segment directions (the next segment's where the
    // line folds back on itself).
    double tx = sx[j] + sx[i], ty = sy[j] + sy[i], tz = sz[j] + sz[i];
    const double t2 = tx * tx + ty * ty + tz * tz;
    const bool ok = t2 > 1e-24;
    const double it = 1.0 / std::sqrt(ok ? t2 : 1.0);
    tx = ok ? tx * it : sx[i];
    ty = ok ? ty * it : sy[i];
    tz = ok ? tz * it : sz[i];
    // Axial forces of the two segments, then the node's own load.
    double fx = ten[i] * sx[i] - ten[j] * sx[j];
    double fy = ten[i] * sy[i] - ten[j] * sy[j];
    double fz = ten[i] * sz[i] - ten[j] * sz[j];
    addNodeLoad<Drag, Grounded, Surface, Current, Inertia>(
        load, 1.0, f, tx, ty, tz, pz[i], vx[i], vy[i], vz[i], Current ? cx[j] : 0.0, Current ? cy[j] : 0.0,
        Current ? cz[j] : 0.0, Inertia ? wax[j] : 0.0, Inertia ? way[j] : 0.0, Inertia ? waz[j] : 0.0, fx, fy, fz);
    fx += bx[i], fy += by[i], fz += bz[i];  // zero without bending stiffness
    // (a I + b t t^T)^-1 f = (f - b/(a+b) t (t.f)) / a   (paper eq. 5 added mass; frac = 0
    // when Ca = CaAx)
    double node_frac = frac, node_inv_mass = inv_mass;
    if constexpr (Surface) {
      const double mi = m_dry + f * m_add, ma = f * m_ax;
      node_inv_mass = 1.0 / mi;
      node_frac = ma / (mi + ma);
    }
    const double tf = node_frac * (tx * fx + ty * fy + tz * fz);
    ax[j] = (fx - tf * tx) * node_inv_mass;
    ay[j] = (fy - tf * ty) * node_inv_mass;
    az[j] = (fz - tf * tz) * node_inv_mass;
  }
}

/// f(std::true_type) or f(std::false_type): a run-time switch turned into a template argument.
template <class F>
void withFlag(bool flag, F&& f) {
  if (flag) f(std::true_type{});
  else f(std::false_type{});
}

}  // namespace

Line::Line(std::string name, const LineType& type, double unstretched_length, int segments,
           const env::Environment& env)
    : name_(std::move(name)),
      type_(type),
      env_(&env),
      n_(segments),
      length_(unstretched_length),
      l0_(unstretched_length / segments),
      inv_l0_(segments / unstretched_length),
      px_(segments + 1), py_(segments + 1), pz_(segments + 1),
      vx_(segments + 1), vy_(segments + 1), vz_(segments + 1),
      sx_(segments), sy_(segments), sz_(segments), len_(segments), rate_(segments), ten_(segments),
      fx_(segments - 1), fy_(segments - 1), fz_(segments - 1),
      ux_(segments + 1), uy_(segments + 1), uz_(segments + 1),
      wx_(segments + 1), wy_(segments + 1), wz_(segments + 1) {
  ten_.setZero();
  len_.setZero();
  wet_.setOnes(segments + 1);
  waves_.resize(segments + 1);
  ux_.setZero(), uy_.setZero(), uz_.setZero(), wx_.setZero(), wy_.setZero(), wz_.setZero();
  assert(segments >= 1 && unstretched_length > 0.0);
  const double rho = env.water_density;
  const double d = type.diameter;
  const double area = 0.25 * kPi * d * d;
  const double volume = area * l0_;
  weight_z_ = (rho * area - type.mass_per_length) * env.gravity * l0_;
  buoyancy_z_ = rho * area * env.gravity * l0_;
  dry_mass_ = type.mass_per_length * l0_;
  drag_n_ = 0.5 * rho * type.Cd * d * l0_;
  drag_t_ = 0.5 * rho * type.CdAx * kPi * d * l0_;
  mass_iso_ = type.mass_per_length * l0_ + rho * volume * type.Ca;
  mass_axial_ = rho * volume * (type.CaAx - type.Ca);
  inertia_n_ = rho * volume * (1.0 + type.Ca);
  inertia_t_ = rho * volume * (1.0 + type.CaAx);
  bed_k_ = env.seabed.stiffness * d * l0_;
  bed_c_ = env.seabed.damping * d * l0_;
  // A negative BA is a damping ratio zeta of the segment's axial mode: BA = zeta l0 sqrt(EA w)
  // makes the line's highest axial mode (nodes moving in antiphase) exactly zeta-damped.
  damping_ba_ = type.BA >= 0.0
                    ? type.BA
                    : -type.BA * l0_ * std::sqrt(type.maxAxialStiffness() * type.mass_per_length);
  has_drag_ = rho > 0.0 && (type.Cd > 0.0 || type.CdAx > 0.0);
  has_added_axial_ = mass_axial_ != 0.0;
  has_seabed_ = env.seabed.stiffness > 0.0 || env.seabed.damping > 0.0;
  has_current_ = env.current.active() && has_drag_;
  has_bending_ = type.EI > 0.0;
  bend_x_.setZero(segments + 1);  // zeros for the node kernel when there is no bending
  bend_y_.setZero(segments + 1);
  bend_z_.setZero(segments + 1);
}

double Line::axialTension(double strain) const {
  if (strain <= 0.0) return 0.0;  // a line carries no compression
  return type_.EA_table.empty() ? type_.EA * strain : std::max(0.0, type_.EA_table(strain));
}

double Line::wetWeightPerLength() const { return -weight_z_ / l0_; }

double Line::surfaceAt(int i) {
  const Vec3 r(px_[i], py_[i], pz_[i]);
  return env_->waves.elevation(r, time_, waves_, i);
}

void Line::updateWetFractions() {
  // Only a line that can reach the surface pays for this: with every node below the lowest
  // trough (or the still surface) every node is wholly wet.
  surfaced_ = false;
  min_wet_ = 1.0;
  if (!(env_->water_density > 0.0)) return;
  const bool waves = waves_on_ && env_->waves.active();
  const double radius = 0.5 * type_.diameter;
  const double lowest_surface = (waves ? -env_->waves.maxCrest() : 0.0) - radius;
  if (!(pz_.maxCoeff() > lowest_surface)) return;
  surfaced_ = true;
  // Each node is wet over its share of the two half segments beside it: the wet volume of
  // each half segment, a cylinder cut by the surface at the node (the still water level, or
  // the wave elevation there), in closed form (model/Cylinder.hpp).
  const int n = n_;
  for (int i = 0; i <= n; ++i) {
    // Below the lowest surface with both half segments (which end half way to the neighbours)
    // deeper than the radius: wholly wet, as the cut below would find.
    const bool deep = pz_[i] <= lowest_surface && pz_[std::max(i - 1, 0)] < -radius && pz_[std::min(i + 1, n)] < -radius;
    if (deep) {
      wet_[i] = 1.0;
      continue;
    }
    const double eta =
        waves && pz_[i] > lowest_surface ? surfaceAt(i) : 0.0;
    const double z = pz_[i] - eta;
    // Segment directions (sx_ points from node i to i + 1) and the half lengths.
    const double before = i > 0 ? model::wetFraction(0.5 * (len_[i - 1] + 1.0) * l0_, z, -sz_[i - 1], radius) : 0.0;
    const double after = i < n ? model::wetFraction(0.5 * (len_[i] + 1.0) * l0_, z, sz_[i], radius) : 0.0;
    wet_[i] = i == 0 ? after : i == n ? before : 0.5 * (before + after);
  }
  min_wet_ = wet_.minCoeff();
  surfaced_ = min_wet_ < 1.0;  // every node wholly wet: the kernel without wet fractions
}

void Line::addBendingForces() {
  // Discrete bending energy E_i = (EI / l0) (1 - q_a . q_b) at every internal node i, with q_a,
  // q_b the unit directions of the segments before and after it: for small angles this is
  // EI kappa^2 / 2 over the node's length l0 with kappa = angle / l0. The forces are -dE/dr,
  // using dq/dr_end = (I - q q^T) / l. An end is pinned (no end moment) unless clamped
  // (setClamps): then the end's half node holds the energy (2 EI / l0)(1 - d . q) of the angle
  // between the end segment q and the clamp direction d (twice the stiffness: the same angle
  // over half the length), whose moment on the attachment is (2 EI / l0) d x q.
  const double k = type_.EI * inv_l0_;
  bend_x_.setZero();
  bend_y_.setZero();
  bend_z_.setZero();
  for (int i = 1; i < n_; ++i) {
    const Vec3 da = nodePosition(i) - nodePosition(i - 1), db = nodePosition(i + 1) - nodePosition(i);
    const double la = da.norm(), lb = db.norm();
    const Vec3 qa = da / la, qb = db / lb;
    const Vec3 f_prev = -k * (qb - qa * qa.dot(qb)) / la;  // -dE/dr_{i-1}
    const Vec3 f_next = k * (qa - qb * qb.dot(qa)) / lb;   // -dE/dr_{i+1}
    const Vec3 f_mid = -(f_prev + f_next);
    bend_x_[i - 1] += f_prev.x(), bend_y_[i - 1] += f_prev.y(), bend_z_[i - 1] += f_prev.z();
    bend_x_[i + 1] += f_next.x(), bend_y_[i + 1] += f_next.y(), bend_z_[i + 1] += f_next.z();
    bend_x_[i] += f_mid.x(), bend_y_[i] += f_mid.y(), bend_z_[i] += f_mid.z();
  }
  end_a_.moment.setZero();
  end_b_.moment.setZero();
  auto clamp = [&](int end, int inner, const Vec3& d, Vec3& moment) {
    // q from node `end` to `inner` at end A, from `inner` to `end` at end B.
    const Vec3 da = end == 0 ? Vec3(nodePosition(inner) - nodePosition(end)) : Vec3(nodePosition(end) - nodePosition(inner));
    const double l = da.norm();
    const Vec3 q = da / l;
    const Vec3 f = 2.0 * k * (d - q * q.dot(d)) / l;  // -dE/dr on the segment's far node
    const Vec3 f_far = end == 0 ? f : Vec3(-f), f_end = -f_far;  // on `inner` and on `end`
    bend_x_[inner] += f_far.x(), bend_y_[inner] += f_far.y(), bend_z_[inner] += f_far.z();
    bend_x_[end] += f_end.x(), bend_y_[end] += f_end.y(), bend_z_[end] += f_end.z();
    moment = 2.0 * k * d.cross(q);
  };
  if (clamp_a_) clamp(0, 1, clamp_dir_a_, end_a_.moment);
  if (clamp_b_) clamp(n_, n_ - 1, clamp_dir_b_, end_b_.moment);
}

MOORFARM_HOT void Line::evaluateSegments(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                            const double* pos, const double* vel) {
  // Structure of arrays: every quantity is an Eigen array over segments or nodes, so the
  // per-node arithmetic (square roots included) runs in SIMD lanes.
  using Strided = Eigen::Map<const Eigen::ArrayXd, 0, Eigen::InnerStride<3>>;
  const int n = n_, m = n_ - 1;  // segments, internal nodes
  px_[0] = rA.x(), py_[0] = rA.y(), pz_[0] = rA.z();
  vx_[0] = vA.x(), vy_[0] = vA.y(), vz_[0] = vA.z();
  px_[n] = rB.x(), py_[n] = rB.y(), pz_[n] = rB.z();
  vx_[n] = vB.x(), vy_[n] = vB.y(), vz_[n] = vB.z();
  if (m > 0) {
    px_.segment(1, m) = Strided(pos, m);
    py_.segment(1, m) = Strided(pos + 1, m);
    pz_.segment(1, m) = Strided(pos + 2, m);
    vx_.segment(1, m) = Strided(vel, m);
    vy_.segment(1, m) = Strided(vel + 1, m);
    vz_.segment(1, m) = Strided(vel + 2, m);
  }

  // Segments (paper eq. 1): unit direction s, tension-only elasticity plus internal damping on
  // the strain rate s . (v_{i+1} - v_i) / l0. Plain loops over arrays, which the compiler
  // vectorises (square roots and divisions included); loop-invariant switches are hoisted.
  const double* __restrict px = px_.data();
  const double* __restrict py = py_.data();
  const double* __restrict pz = pz_.data();
  const double* __restrict vx = vx_.data();
  const double* __restrict vy = vy_.data();
  const double* __restrict vz = vz_.data();
  double* __restrict sx = sx_.data();
  double* __restrict sy = sy_.data();
  double* __restrict sz = sz_.data();
  double* __restrict strain = len_.data();
  double* __restrict rate = rate_.data();
  double* __restrict ten = ten_.data();
  const bool linear_ea = type_.EA_table.empty(), linear_ba = type_.BA_table.empty();
  const double ea = linear_ea ? type_.EA : 0.0, ba = linear_ba ? damping_ba_ : 0.0;
  const double inv_l0 = inv_l0_;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double dx = px[i + 1] - px[i], dy = py[i + 1] - py[i], dz = pz[i + 1] - pz[i];
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double il = 1.0 / l;
    const double qx = dx * il, qy = dy * il, qz = dz * il;
    sx[i] = qx;
    sy[i] = qy;
    sz[i] = qz;
    const double e = l * inv_l0 - 1.0;
    const double de = (qx * (vx[i + 1] - vx[i]) + qy * (vy[i + 1] - vy[i]) + qz * (vz[i + 1] - vz[i])) * inv_l0;
    strain[i] = e;
    rate[i] = de;
    ten[i] = ea * std::max(e, 0.0) + ba * de;
  }
  if (!linear_ea)
    for (int i = 0; i < n; ++i) ten[i] += axialTension(strain[i]);
  if (!linear_ba)
    for (int i = 0; i < n; ++i) ten[i] += type_.BA_table(rate[i]);
}

void Line::evaluate(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                    const double* pos, const double* vel, double* acc) {
  using StridedOut = Eigen::Map<Eigen::ArrayXd, 0, Eigen::InnerStride<3>>;
  evaluateSegments(rA, vA, rB, vB, pos, vel);
  updateWetFractions();
  if (has_bending_) addBendingForces();
  const int n = n_, m = n_ - 1;  // segments, internal nodes
  const double* __restrict pz = pz_.data();
  const double* __restrict vx = vx_.data();
  const double* __restrict vy = vy_.data();
  const double* __restrict vz = vz_.data();
  const double* __restrict sx = sx_.data();
  const double* __restrict sy = sy_.data();
  const double* __restrict sz = sz_.data();
  const double* __restrict ten = ten_.data();

  // The water's motion at every node, ends included (one batch through the wave cache: nodes
  // below the quiet depth get zero without summing); its velocity counts only for drag.
  const bool waves = waves_on_ && env_->waves.active() && env_->water_density > 0.0;
  const bool drag = has_drag_, added_axial = has_added_axial_;
  const bool current = has_current_ || (waves && drag);  // the water moves: fill its velocity
  if (current) {
    for (int i = 0; i <= n; ++i) {
      const Vec3 u = has_current_ ? env_->currentAt(pz[i], time_) : Vec3::Zero();
      ux_[i] = u.x(), uy_[i] = u.y(), uz_[i] = u.z();
    }
  }
  if (waves)
    env_->waves.kinematics(waves_, n + 1, px_.data(), py_.data(), pz, time_, drag ? ux_.data() : nullptr, uy_.data(),
                           uz_.data(), wx_.data(), wy_.data(), wz_.data());

  NodeCoefficients load;
  load.weight_z = weight_z_, load.buoyancy_z = buoyancy_z_, load.dry_weight_z = dry_mass_ * env_->gravity;
  load.drag_n = drag ? drag_n_ : 0.0, load.drag_t = drag ? drag_t_ : 0.0;
  load.inertia_n = inertia_n_, load.inertia_t = inertia_t_;
  load.z_bed = -env_->depth, load.bed_k = bed_k_, load.bed_c = bed_c_;
  load.mu = env_->seabed.friction, load.v_slip = env_->seabed.friction_velocity;
  const bool surface = surfaced_;
  if (m > 0) {
    bool grounded = false;
    if (has_seabed_)
      for (int i = 1; i < n; ++i) grounded |= pz[i] < load.z_bed;  // contact only where it happens
    grounded_ = grounded;
    const bool friction = grounded && load.mu > 0.0;
    NodeKernel k;
    k.m = m;
    k.load = load;
    k.load.mu = friction ? load.mu : 0.0;
    k.wet = surface ? wet_.data() : nullptr;
    k.dry_mass = dry_mass_, k.added_iso = mass_iso_ - dry_mass_, k.added_axial = mass_axial_;
    k.sx = sx, k.sy = sy, k.sz = sz, k.ten = ten;
    k.vx = vx, k.vy = vy, k.vz = vz, k.pz = pz;
    k.bx = bend_x_.data(), k.by = bend_y_.data(), k.bz = bend_z_.data();
    k.cx = ux_.data() + 1, k.cy = uy_.data() + 1, k.cz = uz_.data() + 1;  // the internal nodes'
    k.wx = wx_.data() + 1, k.wy = wy_.data() + 1, k.wz = wz_.data() + 1;
    k.ax = fx_.data(), k.ay = fy_.data(), k.az = fz_.data();
    k.axial_fraction = added_axial ? mass_axial_ / (mass_iso_ + mass_axial_) : 0.0;
    k.inv_mass = 1.0 / mass_iso_;
    // Only the terms the scene needs: each switch picks a kernel compiled without the others.
    withFlag(drag, [&](auto D) {
      withFlag(grounded, [&](auto G) {
        withFlag(surface, [&](auto S) {
          withFlag(current, [&](auto C) {
            withFlag(waves, [&](auto I) { runNodeKernel<D(), G(), S(), C(), I()>(k); });
          });
        });
      });
    });
    StridedOut(acc, m) = fx_;
    StridedOut(acc + 1, m) = fy_;
    StridedOut(acc + 2, m) = fz_;
  }

  evaluated_ = true;
  // End nodes: their loads go to the attachments.
  const Vec3 q0(sx_[0], sy_[0], sz_[0]), qn(sx_[n - 1], sy_[n - 1], sz_[n - 1]);
  end_a_.tangent = q0;
  const double wet_a = surfaced_ ? wet_[0] : 1.0, wet_b = surfaced_ ? wet_[n] : 1.0;
  // An end node's load is the internal nodes' (addNodeLoad) over half a segment, with its one
  // segment's direction as the tangent; every term is on (those the scene lacks add zero: no
  // drag coefficient, no contact above the seabed, still water) but the free surface's.
  auto endForce = [&](int i, const Vec3& r, const Vec3& v, const Vec3& q, const Vec3& axial) {
    const Vec3 u = current ? Vec3(ux_[i], uy_[i], uz_[i]) : Vec3::Zero();
    const Vec3 a = waves ? Vec3(wx_[i], wy_[i], wz_[i]) : Vec3::Zero();
    Vec3 f = axial;
    withFlag(surface, [&](auto S) {
      addNodeLoad<true, true, S(), true, true>(load, 0.5, surface ? wet_[i] : 1.0, q.x(), q.y(), q.z(), r.z(), v.x(),
                                               v.y(), v.z(), u.x(), u.y(), u.z(), a.x(), a.y(), a.z(), f.x(),
                                               f.y(), f.z());
    });
    return f;
  };
  end_a_.force = endForce(0, rA, vA, q0, ten_[0] * q0);
  if (has_bending_) end_a_.force += Vec3(bend_x_[0], bend_y_[0], bend_z_[0]);
  end_a_.mass_iso = 0.5 * (wet_a == 1.0 ? mass_iso_ : dry_mass_ + wet_a * (mass_iso_ - dry_mass_));
  end_a_.mass_axial = 0.5 * wet_a * mass_axial_;
  end_b_.tangent = qn;
  end_b_.force = endForce(n, rB, vB, qn, -ten_[n - 1] * qn);
  if (has_bending_) end_b_.force += Vec3(bend_x_[n], bend_y_[n], bend_z_[n]);
  end_b_.mass_iso = 0.5 * (wet_b == 1.0 ? mass_iso_ : dry_mass_ + wet_b * (mass_iso_ - dry_mass_));
  end_b_.mass_axial = 0.5 * wet_b * mass_axial_;
}

Line::StepLimit Line::stableTimeStep() const {
  // Highest axial mode of the lumped chain: omega = 2 c / l0 with c = sqrt(EA / m'), where m'
  // is the mass per length including axial added mass. With damping ratio zeta > 1 the fast
  // real eigenvalue is omega (zeta + sqrt(zeta^2 - 1)). An explicit step resolves it when
  // dt <= 2 / |lambda|.
  const double ea = type_.maxAxialStiffness();
  const double m_axial = (mass_iso_ + mass_axial_) / l0_;
  const double c_f = frictionDamping();
  StepLimit best{1e300, "none"};
  if (ea > 0.0) {
    const double omega = 2.0 * std::sqrt(ea / m_axial) * inv_l0_;
    // zeta = c / sqrt(k m) for the antiphase mode, with c = BA / l0, k = EA / l0, m = w l0.
    const double ba = type_.BA_table.empty() ? damping_ba_ : std::abs(type_.BA_table.maxSlope());
    double zeta = ba * inv_l0_ / std::sqrt(ea * type_.mass_per_length);
    // On the seabed, friction below friction_velocity is a damper on every node, c_f = mu N /
    // v_slip, and it adds to the same mode's damping: zeta_f = c_f / (2 m omega). Left out, a
    // critically damped chain on a rough seabed is unstable at 60 % of the estimate.
    const double zeta_f = c_f / (2.0 * m_axial * l0_ * omega);
    zeta += zeta_f;
    const double lambda = zeta > 1.0 ? omega * (zeta + std::sqrt(zeta * zeta - 1.0)) : omega;
    best = {2.0 / lambda, zeta_f > 0.0 && zeta > 1.0 ? "axial stiffness with seabed friction" : "axial stiffness"};
  }
  if (has_bending_) {
    // Zig-zag mode of the bending springs: each node turns by 4u / l0, and three node angles
    // act on every node; 16 sqrt(EI / m') / l0^2 bounds the fastest bending frequency.
    const double omega = 16.0 * std::sqrt(type_.EI / (mass_iso_ * inv_l0_)) * inv_l0_ * inv_l0_;
    if (2.0 / omega < best.dt) best = {2.0 / omega, "bending stiffness"};
  }
  if (has_seabed_ && env_->seabed.stiffness > 0.0) {
    // A node resting on the seabed: vertical spring kbot d l0 on the node's transverse mass.
    const double omega = std::sqrt(bed_k_ / mass_iso_);
    if (2.0 / omega < best.dt) best = {2.0 / omega, "seabed stiffness"};
  }
  if (has_seabed_ && env_->seabed.damping > 0.0) {
    const double rate = bed_c_ / mass_iso_;
    if (2.0 / rate < best.dt) best = {2.0 / rate, "seabed damping"};
  }
  if (c_f > 0.0 && 2.0 * mass_iso_ / c_f < best.dt)
    best = {2.0 * mass_iso_ / c_f, "seabed friction"};  // sliding across the line
  return best;
}

void Line::appendModes(std::vector<Mode>& out, bool seabed, bool provisional, double release_tension) const {
  const double recoil_speed = std::max(recoil_speed_, release_tension > 0.0 ? recoilSpeed(release_tension) : 0.0);
  const double rho = env_->water_density;
  const double c_f = seabed ? frictionDamping() : 0.0;
  // The lightest node: a node above the water carries no added mass (lines at the surface).
  const double m_iso = dry_mass_ + min_wet_ * (mass_iso_ - dry_mass_), m_ax = min_wet_ * mass_axial_;
  // Axial: the lumped chain of node masses m (with axial added mass), springs k = EA / l0 and
  // dashpots c = BA / l0 has the modes m lambda^2 + 4 c s^2 lambda + 4 k s^2 = 0, s = sin(j pi /
  // 2N): omega_j = 2 sqrt(k / m) s, zeta_j = c s / sqrt(k m). The damping ratio falls with the
  // frequency, so the low modes hug the imaginary axis and the whole branch is sampled (24
  // modes spread to the top, s = 1). Seabed friction's regularised damper c_f on a resting
  // node adds to every mode's damping.
  // A slack segment keeps its dashpot but loses its spring: where segments can go slack (one
  // carries less than a tenth of the line's largest tension, as the lying part of a slack chain
  // does; a line released by a failure; no evaluation yet) the branch lambda = -(4 c s^2 +
  // c_f) / m counts too, twice as fast as the taut branch's for a critically damped line
  // (measured on a chain half on the seabed, BA = -1: unstable above 0.51 x the taut branch's
  // rk2 limit).
  // A tabulated EA is sampled at its steepest slope and at the slope of every piece of the
  // table the segments' strains are on now: with a damping set for the steepest slope, a
  // softer piece leaves the highest mode overdamped, and its fast real root, -omega (zeta +
  // sqrt(zeta^2 - 1)), is the faster the softer the spring (a taut polyester table at 5 %
  // strain, slope 0.74 of the steepest: unstable at 0.83 of the steepest slope's rk2 limit).
  const double ea = type_.maxAxialStiffness();
  std::vector<double> slopes{ea};
  if (!type_.EA_table.empty() && evaluated_ && n_ >= 2)
    for (const double slope : type_.EA_table.slopesOver(std::max(0.0, len_.minCoeff()), std::max(0.0, len_.maxCoeff())))
      if (slope > 0.0 && slope < ea) slopes.push_back(slope);
  if (ea > 0.0 && n_ >= 2) {
    const double m = m_iso + m_ax, c = segmentDamping();
    bool slack = recoil_speed > 0.0 || !evaluated_;
    if (!slack) {
      const double most = ten_.maxCoeff();
      for (int i = 0; i < n_ && !slack; ++i)
        slack = (!provisional && len_[i] <= 0.0) || (most > 0.0 && ten_[i] < 0.1 * most);
    }
    const int samples = std::min(n_, 24);
    for (const double slope : slopes) {
      const double k = slope * inv_l0_;
      for (int j = 1; j <= samples; ++j) {
        const double s = j == samples ? 1.0 : std::sin(0.5 * kPi * j / samples);
        const double omega = 2.0 * std::sqrt(k / m) * s;
        const double zeta = c * s / std::sqrt(k * m) + c_f / (2.0 * m * omega);
        out.push_back({oscillatorEigenvalue(omega, zeta), c_f > 0.0 ? "axial stiffness with seabed friction" : "axial stiffness"});
      }
    }
    if (slack && c + c_f > 0.0) out.push_back({{-(4.0 * c + c_f) / m, 0.0}, "axial damping of slack segments"});
  }
  // Across the line: with the nodes' transverse mass (added mass included), tension T and
  // spacing l0, the zig-zag string mode omega = 2 sqrt(T / (m l0)) and, with EI, the bending
  // zig-zag 4 sqrt(EI / m') / l0^2 (the bending energy EI (D2 w)^2 / 2 l0^3 per node has
  // stiffness at most 16 EI / l0^3 by Gershgorin, a clamped end's 2 EI / l0 included).
  // Neither has linear damping; quadratic drag bounds what
  // numerical growth can do to them: at an amplitude of 1 % of the diameter its equivalent
  // linear damping rate is (8 / 3 pi) c_q u / (2 m) with u = amplitude x omega.
  if (n_ >= 2) {
    double t_max = 0.0;
    if (evaluated_)
      for (int i = 0; i < n_; ++i) t_max = std::max(t_max, ten_[i]);
    const double bound_amplitude = 0.01 * type_.diameter;
    auto bounded = [&](double omega) {
      return rho > 0.0 ? (8.0 / (3.0 * kPi)) * min_wet_ * drag_n_ * bound_amplitude * omega / (2.0 * m_iso) : 0.0;
    };
    if (t_max > 0.0) {
      const double omega = 2.0 * std::sqrt(t_max * inv_l0_ / m_iso);
      out.push_back({{0.0, omega}, "transverse (string) stiffness", bounded(omega)});
    }
    if (has_bending_) {
      const double omega = 4.0 * std::sqrt(type_.EI / (m_iso * inv_l0_)) * inv_l0_ * inv_l0_;
      out.push_back({{0.0, omega}, "bending stiffness", bounded(omega)});
    }
  }
  if (has_drag_ && rho > 0.0) {
    // Quadratic drag c |u| u damps a node moving at u with the linear rate 2 c |u| / m: at the
    // fastest node's speed relative to the water (and the recoil speed of a released line),
    // for a light line in water a fast, real mode.
    double speed = 0.0;
    if (evaluated_)
      for (int i = 0; i <= n_; ++i) speed = std::max(speed, std::sqrt(vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]));
    if (has_current_ && evaluated_) {
      double current = 0.0;  // the current at the line's nodes, bounding the relative speed
      for (int i = 0; i <= n_; ++i) current = std::max(current, env_->currentAt(pz_[i], time_).norm());
      speed += current;
    }
    const bool recoil = recoil_speed > speed;
    speed = std::max(speed, recoil_speed);
    const double rate = 2.0 * speed * std::max(drag_n_ / mass_iso_, drag_t_ / (mass_iso_ + mass_axial_));
    if (rate > 0.0) out.push_back({{-rate, 0.0}, recoil ? "quadratic drag at the recoil speed" : "quadratic drag at the nodes' speed"});
  }
  if (seabed && has_seabed_) {
    // A node resting on the seabed: the vertical spring kbot d l0 and damper cbot d l0 on its
    // transverse mass; sliding along the seabed, friction's regularised damping c_f.
    const double k = bed_k_, c = bed_c_, m = mass_iso_;
    if (k > 0.0)
      out.push_back({oscillatorEigenvalue(std::sqrt(k / m), c / (2.0 * std::sqrt(k * m))), "seabed contact"});
    else if (c > 0.0)
      out.push_back({{-c / m, 0.0}, "seabed damping"});
    if (c_f > 0.0) out.push_back({{-c_f / m, 0.0}, "seabed friction"});
  }
}

double Line::energy() const {
  double e = kineticEnergy();
  const double z_bed = -env_->depth;
  for (int i = 0; i <= n_; ++i) {
    const double share = (i == 0 || i == n_) ? 0.5 : 1.0;
    e -= share * weight_z_ * pz_[i];
    if (has_seabed_ && pz_[i] < z_bed) e += 0.5 * share * bed_k_ * (z_bed - pz_[i]) * (z_bed - pz_[i]);
  }
  for (int i = 0; i < n_; ++i) {
    // The axial added mass's share of the kinetic energy: along each segment, half to each node.
    if (has_added_axial_) {
      const double dv = sx_[i] * (vx_[i] + vx_[i + 1]) + sy_[i] * (vy_[i] + vy_[i + 1]) + sz_[i] * (vz_[i] + vz_[i + 1]);
      e += 0.25 * mass_axial_ * 0.5 * dv * dv;
    }
    const double strain = len_[i];
    if (strain > 0.0) {
      if (type_.EA_table.empty()) {
        e += 0.5 * type_.EA * strain * strain * l0_;
      } else {
        // The tension table's integral to the strain, by Simpson's rule on 16 intervals.
        double sum = 0.0;
        for (int k = 0; k <= 16; ++k) sum += (k == 0 || k == 16 ? 1.0 : (k % 2 ? 4.0 : 2.0)) * axialTension(strain * k / 16.0);
        e += sum * strain / 48.0 * l0_;
      }
    }
  }
  if (has_bending_)
    for (int i = 1; i < n_; ++i)
      e += type_.EI * inv_l0_ * (1.0 - (sx_[i - 1] * sx_[i] + sy_[i - 1] * sy_[i] + sz_[i - 1] * sz_[i]));
  if (clamp_a_) e += 2.0 * type_.EI * inv_l0_ * (1.0 - clamp_dir_a_.dot(Vec3(sx_[0], sy_[0], sz_[0])));
  if (clamp_b_) e += 2.0 * type_.EI * inv_l0_ * (1.0 - clamp_dir_b_.dot(Vec3(sx_[n_ - 1], sy_[n_ - 1], sz_[n_ - 1])));
  return e;
}

double Line::kineticEnergy() const {
  double e = 0.0;
  for (int i = 0; i <= n_; ++i)
    e += ((i == 0 || i == n_) ? 0.25 : 0.5) * mass_iso_ * (vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
  return e;
}

double Line::recoilSpeed(double tension) const {
  const double ea = type_.maxAxialStiffness(), m = (mass_iso_ + mass_axial_) * inv_l0_;
  return ea > 0.0 && m > 0.0 ? tension / std::sqrt(ea * m) : 0.0;
}

void Line::noteRelease(double tension) { recoil_speed_ = std::max(recoil_speed_, recoilSpeed(tension)); }

bool Line::canReachSeabed() const {
  if (!has_seabed_) return false;
  if (!evaluated_) return true;
  const double z_bed = -env_->depth;
  double strain = 0.0;
  for (int i = 1; i < n_; ++i)  // the ends move with their attachments, never on their own
    if (pz_[i] <= z_bed) return true;
  // A line lighter than the water it displaces floats up from its ends: it reaches the
  // seabed only where a node is there already (and the run re-checks if one gets there).
  if (wetWeightPerLength() <= 0.0) return false;
  // A line anchored on the seabed that leaves it upwards, with an upward pull at the anchor
  // larger than the whole line's wet weight (a taut or semi-taut line): its nodes come down to
  // the seabed only if the pull at the other end drops by more than that weight, a slack
  // event the run sees and re-checks (System::contactOutsideGuard). The ellipsoid below
  // always reaches the seabed from a focus on it, so it cannot tell such a line apart.
  const double bed_tol = 1e-3 * l0_, weight = wetWeightPerLength() * length_;
  bool anchored = false, pulled_up = true;
  for (const int end : {0, n_}) {
    if (pz_[end] > z_bed + bed_tol) continue;
    anchored = true;
    const int seg = end == 0 ? 0 : n_ - 1;
    const double up = end == 0 ? sz_[seg] : -sz_[seg];  // the end segment's rise, away from the end
    pulled_up = pulled_up && ten_[seg] * up > weight;
  }
  if (anchored && pulled_up) return false;
  for (int i = 0; i < n_; ++i) strain = std::max(strain, len_[i]);
  // Every point P of a line of length L' between its ends A and B has |PA| + |PB| <= L': the
  // line lies in the ellipsoid of revolution with foci A, B and semi-major axis L' / 2. Its
  // lowest point is the centre's depth less sqrt(a^2 u_z^2 + b^2 (1 - u_z^2)), u = (B - A) / |B - A|.
  const Vec3 a_end = nodePosition(0), b_end = nodePosition(n_);
  const double l_max = length_ * (1.0 + std::max(0.01, 2.0 * strain));
  const double d = (b_end - a_end).norm();
  const double a = 0.5 * l_max;
  if (d >= l_max) return std::min(a_end.z(), b_end.z()) <= z_bed;
  const double b2 = a * a - 0.25 * d * d;
  const double uz = d > 0.0 ? (b_end.z() - a_end.z()) / d : 0.0;
  const double lowest = 0.5 * (a_end.z() + b_end.z()) - std::sqrt(a * a * uz * uz + b2 * (1.0 - uz * uz));
  return lowest <= z_bed;
}

double Line::frictionDamping() const {
  // The regularised Coulomb friction of a node resting on the seabed with its wet weight:
  // mu N / friction_velocity for sliding slower than friction_velocity.
  if (!has_seabed_ || env_->seabed.friction <= 0.0) return 0.0;
  const double wet = -weight_z_;  // of a node's length l0
  return wet > 0.0 ? env_->seabed.friction * wet / env_->seabed.friction_velocity : 0.0;
}

}  // namespace moorfarm::model
