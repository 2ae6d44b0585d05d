#include "model/Line.hpp"

#include "core/Dispatch.hpp"
#include "model/Cylinder.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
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
  double slip_per_normal = 0.0;                  // with friction_damping: 1 / it [m/(N s)], added to v_slip per N
  double mu_axial = 0.0;                         // the axial coefficient's excess over mu [-]
};

/// The one definition of a node's load (paper eqs. 3-4 and the seabed), added to f, which
/// holds the segments' axial forces: weight and buoyancy, Morison drag on the water's velocity
/// relative to the node split along and across the unit tangent t, seabed contact with
/// regularised Coulomb friction (mu across the line, mu + mu_axial along it), and the Morison inertia of the accelerating water. `share` is
/// the node's part of a segment's length (1 inside, 1/2 at an end), `wet` the wet part of it,
/// which carries buoyancy, drag and the water's inertia (the node's own weight stays whole).
/// The internal nodes' SIMD loop and the end nodes both call it: each term switched off at
/// compile time is one the scene does not have (a run-time condition in the loop keeps GCC
/// from vectorising it). Scalar and branch-free, so it inlines into the loop's lanes; forced
/// to (GCC 12 left the OC4 line's evaluation 4-6 % slower at 20 and 40 segments otherwise:
/// tests/bench/bench_line_kernel, AMD EPYC, the README's build, 2026-12-24).
template <bool Drag, bool Grounded, bool Axial, bool Surface, bool Current, bool Inertia>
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
    // Full friction from the friction velocity on, or (friction_damping c) from N / c on.
    const double v_full = k.v_slip + normal * k.slip_per_normal;
    const double vh = std::sqrt(vx * vx + vy * vy), slip = vh > v_full ? vh : v_full;
    const double c = k.mu * normal / slip;
    fx -= c * vx;
    fy -= c * vy;
    if constexpr (Axial) {
      // Along the line: mu_axial more on the velocity's part along the tangent's horizontal
      // direction h, (v . h) h = (v . t_h) t_h / |t_h|^2 (bounded for a tangent near vertical).
      const double th2 = tx * tx + ty * ty;
      const double ca = k.mu_axial * normal / slip * (vx * tx + vy * ty) / (th2 > 1e-12 ? th2 : 1e-12);
      fx -= ca * tx;
      fy -= ca * ty;
    }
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
template <bool Drag, bool Grounded, bool Axial, bool Surface, bool Current, bool Inertia>
MOORFARM_HOT void runNodeKernel(const NodeKernel& k) {
  const int m = k.m;
  const double *__restrict sx = k.sx, *__restrict sy = k.sy, *__restrict sz = k.sz;
  const double* __restrict ten = k.ten;
  const double *__restrict vx = k.vx, *__restrict vy = k.vy, *__restrict vz = k.vz;
  const double* __restrict pz = k.pz;
  double *__restrict ax = k.ax, *__restrict ay = k.ay, *__restrict az = k.az;
  const NodeCoefficients load = k.load;
  const double frac = k.axial_fraction, inv_mass = k.inv_mass;
  const double *__restrict cx = k.cx, *__restrict cy = k.cy, *__restrict cz = k.cz;
  const double *__restrict bx = k.bx, *__restrict by = k.by, *__restrict bz = k.bz;  // never null: zeros without bending
  const double *__restrict wax = k.wx, *__restrict way = k.wy, *__restrict waz = k.wz;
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
    addNodeLoad<Drag, Grounded, Axial, Surface, Current, Inertia>(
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

/// Seabed contact on a bathymetry's surface for nodes 0..n, into gx, gy, gz: addNodeLoad's
/// seabed term with the local tangent plane of the seabed in place of the plane z = z_bed.
/// With the plane's unit normal n (along (-dz/dx, -dz/dy, 1)), a node's depth below it is its
/// depth below the seabed times n_z; the spring-damper acts along n (bed_k depth n_z -
/// bed_c v.n, never pulling), friction against the velocity's part in the plane, and mu_axial
/// more against its part along the tangent's projection on the plane. On a level seabed all of
/// it is addNodeLoad's; `vertical` takes the seabed as level under each node (its height, not
/// its slope: MoorDyn's contact). Returns whether an internal node touches.
bool bathymetryContact(const env::Bathymetry& bed, bool vertical, const NodeCoefficients& k, int n, const double* px,
                       const double* py, const double* pz, const double* vx, const double* vy, const double* vz,
                       const double* sx, const double* sy, const double* sz, double* gx, double* gy, double* gz) {
  bool grounded = false;
  // The seabed's highest under the line's nodes: a node above it touches nothing (most of a
  // hanging line), found without looking the seabed up under it.
  double x0 = px[0], x1 = px[0], y0 = py[0], y1 = py[0];
  for (int i = 1; i <= n; ++i) x0 = std::min(x0, px[i]), x1 = std::max(x1, px[i]), y0 = std::min(y0, py[i]), y1 = std::max(y1, py[i]);
  const double top = bed.highestIn(x0, x1, y0, y1);
  for (int i = 0; i <= n; ++i) {
    gx[i] = gy[i] = gz[i] = 0.0;
    if (pz[i] >= top) continue;
    double dzdx, dzdy;
    const double depth = bed.height(px[i], py[i], dzdx, dzdy) - pz[i];
    if (!(depth > 0.0)) continue;
    if (vertical) dzdx = dzdy = 0.0;
    const double inv = 1.0 / std::sqrt(1.0 + dzdx * dzdx + dzdy * dzdy);
    const Vec3 nrm(-dzdx * inv, -dzdy * inv, inv), v(vx[i], vy[i], vz[i]);
    const double share = (i == 0 || i == n) ? 0.5 : 1.0;
    const double vn = v.dot(nrm);
    const double spring = k.bed_k * depth * nrm.z() - k.bed_c * vn;
    if (!(spring > 0.0)) continue;
    const double normal = share * spring;
    if (i > 0 && i < n) grounded = true;
    Vec3 f = normal * nrm;
    const Vec3 vt = v - vn * nrm;  // the velocity in the seabed's plane
    const double v_full = k.v_slip + normal * k.slip_per_normal, vs = vt.norm();
    const double slip = vs > v_full ? vs : v_full;
    f -= (k.mu * normal / slip) * vt;
    if (k.mu_axial != 0.0) {
      // The tangent as the node kernel takes it (an end's: its segment's), on the plane.
      const int a = i == 0 ? 0 : i - 1, b = i == n ? n - 1 : i;
      Vec3 t(sx[a] + (a != b ? sx[b] : 0.0), sy[a] + (a != b ? sy[b] : 0.0), sz[a] + (a != b ? sz[b] : 0.0));
      t = t.squaredNorm() > 1e-24 ? t.normalized() : Vec3(sx[b], sy[b], sz[b]);
      const Vec3 h = t - t.dot(nrm) * nrm;
      const double h2 = h.squaredNorm();
      f -= (k.mu_axial * normal / slip * vt.dot(h) / (h2 > 1e-12 ? h2 : 1e-12)) * h;
    }
    gx[i] = f.x(), gy[i] = f.y(), gz[i] = f.z();
  }
  return grounded;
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
  eta_.setConstant(segments + 1, std::numeric_limits<double>::infinity());
  waves_.resize(segments + 1);
  ux_.setZero(), uy_.setZero(), uz_.setZero(), wx_.setZero(), wy_.setZero(), wz_.setZero();
  assert(segments >= 1 && unstretched_length > 0.0);
  const double rho = env.water_density;
  setUnstretchedLength(unstretched_length);
  // A negative BA is a damping ratio zeta of the segment's axial mode: BA = zeta l0 sqrt(EA w)
  // makes the line's highest axial mode (nodes moving in antiphase) exactly zeta-damped.
  damping_ba_ = type.BA >= 0.0
                    ? type.BA
                    : -type.BA * l0_ * std::sqrt(type.maxAxialStiffness() * type.mass_per_length);
  has_drag_ = rho > 0.0 && (type.Cd > 0.0 || type.CdAx > 0.0);
  has_added_axial_ = mass_axial_ != 0.0;
  has_seabed_ = env.seabed.stiffness > 0.0 || env.seabed.damping > 0.0;
  has_current_ = env.hasCurrent() && (has_drag_ || type.hasViv());
  if (type.hasViv()) viv_x_.setZero(segments + 1), viv_y_.setZero(segments + 1), viv_z_.setZero(segments + 1);
  has_bending_ = type.EI > 0.0;
  bend_x_.setZero(segments + 1);  // zeros for the node kernel when there is no bending
  bend_y_.setZero(segments + 1);
  bend_z_.setZero(segments + 1);
  if (type.syrope()) {
    syrope_ = std::make_shared<const SyropeCurves>(type);
    wc_memory_.assign(segments, std::numeric_limits<double>::quiet_NaN());
    wc_.resize(segments);
  }
  on_bathymetry_ = has_seabed_ && env.bathymetry.active();
  if (on_bathymetry_) bed_x_.setZero(segments + 1), bed_y_.setZero(segments + 1), bed_z_.setZero(segments + 1);
}

void Line::setUnstretchedLength(double length) {
  length_ = length, l0_ = length / n_, inv_l0_ = n_ / length;
  const double rho = env_->water_density, g = env_->gravity;
  const double d = type_.diameter, w = type_.mass_per_length;
  const double area = 0.25 * kPi * d * d;
  const double volume = area * l0_;
  weight_z_ = (rho * area - w) * g * l0_;
  buoyancy_z_ = rho * area * g * l0_;
  dry_mass_ = w * l0_;
  drag_n_ = 0.5 * rho * type_.Cd * d * l0_;
  drag_t_ = 0.5 * rho * type_.CdAx * kPi * d * l0_;
  lift_ = 0.5 * rho * type_.viv.Cl * d * l0_;
  mass_iso_ = w * l0_ + rho * volume * type_.Ca;
  mass_axial_ = rho * volume * (type_.CaAx - type_.Ca);
  inertia_n_ = rho * volume * (1.0 + type_.Ca);
  inertia_t_ = rho * volume * (1.0 + type_.CaAx);
  bed_k_ = env_->seabed.stiffness * d * l0_;
  bed_c_ = env_->seabed.damping * d * l0_;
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
      eta_[i] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double eta =
        waves && pz_[i] > lowest_surface ? surfaceAt(i) : 0.0;
    eta_[i] = eta;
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
  const double *__restrict px = px_.data(), *__restrict py = py_.data(), *__restrict pz = pz_.data();
  const double *__restrict vx = vx_.data(), *__restrict vy = vy_.data(), *__restrict vz = vz_.data();
  double *__restrict sx = sx_.data(), *__restrict sy = sy_.data(), *__restrict sz = sz_.data();
  double* __restrict strain = len_.data();
  double* __restrict rate = rate_.data();
  double* __restrict ten = ten_.data();
  const bool linear_ea = type_.EA_table.empty(), linear_ba = type_.BA_table.empty();
  // A viscoelastic line with its states and their rates: the segments' tension below (else at
  // EA, or a Syrope rope at rest on its curves).
  const bool visco = visco_rate_ != nullptr;
  const bool rope_at_rest = syrope_ && visco_ != nullptr && !visco;
  const double ea = linear_ea && !visco ? type_.EA : 0.0, ba = linear_ba && !visco ? damping_ba_ : 0.0;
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
  if (rope_at_rest) {
    // Each segment on the curve of its memory: the working curve below its largest tension.
    for (int i = 0; i < n; ++i) ten[i] += strain[i] > 0.0 ? syrope_->restTension(strain[i], workingOf(i, visco_[n + i])) : 0.0;
  } else if (!linear_ea) {
    for (int i = 0; i < n; ++i) ten[i] += axialTension(strain[i]);
  }
  if (!linear_ba)
    for (int i = 0; i < n; ++i) ten[i] += type_.BA_table(rate[i]);
  if (visco && syrope_) {
    // Syrope: the static branch at strain z carries T_m (its curve by the memory z_max); the
    // dynamic branch, stiffness EA_d(T_m) about it, carries T_m + EA_d (e - z - D(T_m)) + BA_d
    // (e' - z'); the two are one force, T_m + BA z', which sets the flow z'. No tension
    // while the segment is slack, as below.
    const double ba_s = type_.BA, ba_d = type_.BA_dynamic, inv = 1.0 / (ba_s + ba_d);
    for (int i = 0; i < n; ++i) {
      const double z = visco_[i], z_max = visco_[n + i];
      const double tm = syrope_->meanTension(z, z_max, workingOf(i, z_max));
      const double flow =
          (syrope_->dynamicEA(tm) * (strain[i] - z - syrope_->dynamicStrain(tm)) + ba_d * rate[i]) * inv;
      visco_rate_[i] = flow;
      visco_rate_[n + i] = 0.0;  // the memory changes between steps only (updateMemory)
      ten[i] = (strain[i] >= 0.0 ? tm : 0.0) + ba_s * flow;
    }
  } else if (visco) {
    // Viscoelastic: the static branch (EA_1, BA in parallel) at strain e1 in series with the
    // dynamic one (EA_2, BA_dynamic) at e - e1 carry one force, which sets the flow between
    // them, (BA + BA_d) e1' = EA_2 e - (EA_1 + EA_2) e1 + BA_d e'; the tension is the static
    // branch's, EA_1 e1 (none while the segment is slack) + BA e1'.
    const double ba_s = type_.BA, ba_d = type_.BA_dynamic, inv = 1.0 / (ba_s + ba_d);
    for (int i = 0; i < n; ++i) {
      const double e1 = visco_[i], ea2 = dynamicEA(e1), ea1 = staticBranchEA(ea2);
      const double flow = (ea2 * strain[i] - (ea1 + ea2) * e1 + ba_d * rate[i]) * inv;
      visco_rate_[i] = flow;
      ten[i] = (strain[i] >= 0.0 ? ea1 * e1 : 0.0) + ba_s * flow;
    }
  }
}

double Line::dynamicEA(double e1) const {
  // EA_2 = EA_d + slope T_mean with T_mean = EA_1 e1 and EA_1 = EA_2 EA / (EA_2 - EA): the
  // larger root of EA_2^2 - (EA + EA_d + slope EA e1) EA_2 + EA_d EA = 0 (EA_d alone without a
  // slope; a branch in compression has no mean tension).
  const double ea = type_.EA, ead = type_.EA_dynamic;
  if (!(type_.EA_dynamic_slope > 0.0) || e1 <= 0.0) return ead;
  const double b = ea + ead + type_.EA_dynamic_slope * ea * e1;
  return 0.5 * (b + std::sqrt(b * b - 4.0 * ead * ea));
}

const SyropeCurves::Working& Line::workingOf(int i, double z_max) const {
  if (!(wc_memory_[i] == z_max)) wc_memory_[i] = z_max, wc_[i] = syrope_->working(syrope_->originalTension(z_max));
  return wc_[i];
}

void Line::initialMemory(double* line_state) const {
  if (syrope_) {
    double* state = line_state + nodeStateSize();
    const double z_max = syrope_->originalSlowStrain(std::max(rope_tmax0_, 0.0));
    for (int i = 0; i < n_; ++i) state[i] = 0.0, state[n_ + i] = z_max;
  }
  if (type_.hasViv()) {
    const int m = n_ - 1;
    double* phase = line_state + nodeStateSize() + viscoStates();
    for (int j = 0; j < m; ++j) phase[j] = 2.0 * kPi * (j + 1) / n_;
    std::fill(phase + m, phase + m + kVivMemory * m, 0.0);
  }
}

void Line::updateMemory(double* line_state, double dt) const {
  if (syrope_) {
    double* state = line_state + nodeStateSize();
    for (int i = 0; i < n_; ++i) state[n_ + i] = std::max(state[n_ + i], state[i]);
  }
  if (type_.hasViv()) {
    const int m = n_ - 1;
    const double* vel = line_state + 3 * m;
    double* phase = line_state + nodeStateSize() + viscoStates();
    double* memory = phase + m;
    const double w = std::min(1.0, dt / type_.viv.rms_window);
    for (int j = 0; j < m; ++j) {
      phase[j] -= 2.0 * kPi * std::floor(phase[j] / (2.0 * kPi));
      double* k = memory + kVivMemory * j;  // velocity, acceleration, their second moments
      const Vec3 v(vel[3 * j], vel[3 * j + 1], vel[3 * j + 2]);
      const Vec3 a = dt > 0.0 ? Vec3((v - Vec3(k[0], k[1], k[2])) / dt) : Vec3::Zero();
      for (int c = 0; c < 3; ++c) k[c] = v[c], k[3 + c] = a[c];
      auto moments = [&](double* mm, const Vec3& u) {
        const double now[6] = {u.x() * u.x(), u.y() * u.y(), u.z() * u.z(), u.x() * u.y(), u.x() * u.z(), u.y() * u.z()};
        for (int c = 0; c < 6; ++c) mm[c] += w * (now[c] - mm[c]);
      };
      moments(k + 6, v);
      moments(k + 12, a);
    }
  }
}

void Line::addVivLift(const double* gx, const double* gy, const double* gz, bool flow) {
  // Per internal node: the flow relative to the node normal to the line, u_n; across the flow
  // the unit c = t x u_n / |u_n|; the node's velocity and last acceleration across it, each
  // over its RMS in that direction (from the running second moments), give the phase of its
  // motion phi_y = atan2(-a / a_rms, v / v_rms) (unnormalised while a moment is still 0); the
  // shedding phase runs at 2 pi (cF + dF sin(phi_y - phi)) |u_n| / d and lifts the node along
  // c by lift_ |u_n|^2 cos(phi) (its wet share of it at the surface).
  const Viv& viv = type_.viv;
  const int m = n_ - 1;
  const double* phase = viv_;
  const double* memory = viv_ + m;
  double* rate = viv_rate_;
  viv_x_[0] = gx[0], viv_y_[0] = gy[0], viv_z_[0] = gz[0];
  viv_x_[n_] = gx[n_], viv_y_[n_] = gy[n_], viv_z_[n_] = gz[n_];
  auto rms = [](const double* mm, const Vec3& c) {
    const double s = c.x() * c.x() * mm[0] + c.y() * c.y() * mm[1] + c.z() * c.z() * mm[2] +
                     2.0 * (c.x() * c.y() * mm[3] + c.x() * c.z() * mm[4] + c.y() * c.z() * mm[5]);
    return std::sqrt(std::max(s, 0.0));
  };
  for (int j = 0; j < m; ++j) {
    const int i = j + 1;
    Vec3 t(sx_[j] + sx_[i], sy_[j] + sy_[i], sz_[j] + sz_[i]);  // the node kernel's tangent
    t = t.squaredNorm() > 1e-24 ? Vec3(t.normalized()) : Vec3(sx_[i], sy_[i], sz_[i]);
    const Vec3 v(vx_[i], vy_[i], vz_[i]);
    const Vec3 rel = (flow ? Vec3(ux_[i], uy_[i], uz_[i]) : Vec3::Zero()) - v;
    const Vec3 un = rel - t * t.dot(rel);
    const double speed = un.norm();
    Vec3 lift = Vec3::Zero();
    rate[j] = 0.0;
    if (speed > 0.0) {
      const Vec3 across = t.cross(un) / speed;
      const double* k = memory + kVivMemory * j;
      const double vy = v.dot(across), ay = Vec3(k[3], k[4], k[5]).dot(across);
      const double v_rms = rms(k + 6, across), a_rms = rms(k + 12, across);
      const double phi_y = v_rms > 0.0 && a_rms > 0.0 ? std::atan2(-ay / a_rms, vy / v_rms) : std::atan2(-ay, vy);
      rate[j] = 2.0 * kPi * (viv.cF + viv.dF * std::sin(phi_y - phase[j])) * speed / type_.diameter;
      const double wet = surfaced_ ? wet_[i] : 1.0;
      lift = (lift_ * wet * speed * speed * std::cos(phase[j])) * across;
    }
    viv_x_[i] = gx[i] + lift.x(), viv_y_[i] = gy[i] + lift.y(), viv_z_[i] = gz[i] + lift.z();
  }
  std::fill(rate + m, rate + m + kVivMemory * m, 0.0);  // the memory changes between steps only
}

void Line::settleVisco(double* e1) const {
  if (syrope_) {
    // At rest the flow stops where the static branch carries the segment's tension on its
    // curve: z = z(T) (or the history's mean tension, as given), the memory raised to it.
    for (int i = 0; i < n_; ++i) {
      const SyropeCurves::Working& w = workingOf(i, e1[n_ + i]);
      const double t = rope_tmean0_ >= 0.0 ? rope_tmean0_ : syrope_->restTension(len_[i], w);
      e1[i] = syrope_->slowStrain(t, w);
      e1[n_ + i] = std::max(e1[n_ + i], e1[i]);
    }
    return;
  }
  // At rest the flow stops: e1 = EA_2 e / (EA_1 + EA_2) = (EA / EA_1) e, EA_1 and EA_2 at e1
  // (a fixed point: with a slope they grow with the mean tension; it contracts fast, as EA_1
  // changes little with e1).
  for (int i = 0; i < n_; ++i) {
    double x = len_[i];
    for (int it = 0; it < 100; ++it) {
      const double ea2 = dynamicEA(x), ea1 = staticBranchEA(ea2);
      const double next = ea2 * len_[i] / (ea1 + ea2);
      const bool done = std::abs(next - x) <= 1e-15 * std::abs(next);
      x = next;
      if (done) break;
    }
    e1[i] = x;
  }
}

void Line::evaluate(const Vec3& rA, const Vec3& vA, const Vec3& rB, const Vec3& vB,
                    const double* pos, const double* vel, double* acc) {
  using StridedOut = Eigen::Map<Eigen::ArrayXd, 0, Eigen::InnerStride<3>>;
  evaluateSegments(rA, vA, rB, vB, pos, vel);
  updateWetFractions();
  if (has_bending_) addBendingForces();
  const int n = n_, m = n_ - 1;  // segments, internal nodes
  const double* __restrict pz = pz_.data();
  const double *__restrict vx = vx_.data(), *__restrict vy = vy_.data(), *__restrict vz = vz_.data();
  const double *__restrict sx = sx_.data(), *__restrict sy = sy_.data(), *__restrict sz = sz_.data();
  const double* __restrict ten = ten_.data();

  // The water's motion at every node, ends included (one batch through the wave cache: nodes
  // below the quiet depth get zero without summing); its velocity counts only for drag.
  const bool waves = waves_on_ && env_->waves.active() && env_->water_density > 0.0;
  const bool drag = has_drag_, added_axial = has_added_axial_;
  const bool viv = viv_rate_ != nullptr && lift_ > 0.0 && n >= 2;  // the lift: in the dynamics only
  const bool current = has_current_ || (waves && (drag || viv));  // the water moves: fill its velocity
  if (current) {
    for (int i = 0; i <= n; ++i) {
      const Vec3 u = has_current_ ? env_->currentAt(px_[i], py_[i], pz[i], time_) : Vec3::Zero();
      ux_[i] = u.x(), uy_[i] = u.y(), uz_[i] = u.z();
    }
  }
  if (waves) {
    // A node resting on the seabed sits a little below it (the contact spring's give): the
    // water there moves as at the seabed, so the waves are taken at z = -depth at most (the
    // field has no water below it: a node there once felt none, and the lying part of a chain
    // no wave drag; MoorDyn's wavekin_7 anchor tension was 5.4 % apart for it, 0.017 % after).
    // A node above the surface is wet where its half segments dip below it (its wet fraction):
    // that wet part moves with the water at the surface, so such a node takes the waves a
    // nanometre below the surface over it (the cache's single-precision elevation must not
    // find it above), not the still air above it (Waves.ALineNodesWaterLoadIsContinuous*: the
    // node's load jumped by its wet half's drag and inertia as it crossed). MoorDyn's waves
    // there are the surface's too: its wave_surface.txt's lines across the surface were 2.7-21 %
    // apart from moorfarm's for it, 1.3-9.8 % after (the rest: how each code shares a segment's
    // wet part between its nodes, tests/README.md).
    const double* zw = pz;
    const double bottom = -env_->depth;
    const bool below_bed = has_seabed_ && (pz_ < bottom).any(), above = surfaced_ && (pz_ > eta_).any();
    if (below_bed || above) {
      wz_bed_ = below_bed ? pz_.max(bottom) : pz_;
      if (above) wz_bed_ = wz_bed_.min(eta_ - 1e-9);
      zw = wz_bed_.data();
    }
    env_->waves.kinematics(waves_, n + 1, px_.data(), py_.data(), zw, time_, drag || viv ? ux_.data() : nullptr, uy_.data(),
                           uz_.data(), wx_.data(), wy_.data(), wz_.data());
  }

  NodeCoefficients load;
  load.weight_z = weight_z_, load.buoyancy_z = buoyancy_z_, load.dry_weight_z = dry_mass_ * env_->gravity;
  load.drag_n = drag ? drag_n_ : 0.0, load.drag_t = drag ? drag_t_ : 0.0;
  load.inertia_n = inertia_n_, load.inertia_t = inertia_t_;
  load.z_bed = -env_->depth, load.bed_k = bed_k_, load.bed_c = bed_c_;
  load.mu = env_->seabed.friction, load.v_slip = env_->seabed.friction_velocity;
  if (env_->seabed.friction_damping > 0.0)  // a floor of 1e-12 m/s keeps 0 / 0 out where N = 0
    load.v_slip = 1e-12, load.slip_per_normal = 1.0 / env_->seabed.friction_damping;
  load.mu_axial = env_->seabed.axialFriction() - env_->seabed.friction;
  const bool surface = surfaced_;
  // On a bathymetry the contact forces (and bending) go in as the node kernel's given forces,
  // and its level-seabed term is off.
  const double *node_fx = bend_x_.data(), *node_fy = bend_y_.data(), *node_fz = bend_z_.data();
  bool bed_grounded = false;
  if (on_bathymetry_) {
    bed_grounded = bathymetryContact(env_->bathymetry, env_->seabed.vertical_contact, load, n, px_.data(), py_.data(), pz, vx, vy, vz, sx, sy, sz,
                                     bed_x_.data(), bed_y_.data(), bed_z_.data());
    if (has_bending_) bed_x_ += bend_x_, bed_y_ += bend_y_, bed_z_ += bend_z_;
    node_fx = bed_x_.data(), node_fy = bed_y_.data(), node_fz = bed_z_.data();
    load.z_bed = -std::numeric_limits<double>::infinity();
  }
  if (viv) {
    addVivLift(node_fx, node_fy, node_fz, current);
    node_fx = viv_x_.data(), node_fy = viv_y_.data(), node_fz = viv_z_.data();
  }
  if (m > 0) {
    bool grounded = false;
    if (has_seabed_ && !on_bathymetry_)
      for (int i = 1; i < n; ++i) grounded |= pz[i] < load.z_bed;  // contact only where it happens
    grounded_ = grounded || bed_grounded;
    const bool friction = grounded && (load.mu > 0.0 || load.mu_axial != 0.0);
    NodeKernel k;
    k.m = m;
    k.load = load;
    k.load.mu = friction ? load.mu : 0.0;
    k.load.mu_axial = friction ? load.mu_axial : 0.0;
    k.wet = surface ? wet_.data() : nullptr;
    k.dry_mass = dry_mass_, k.added_iso = mass_iso_ - dry_mass_, k.added_axial = mass_axial_;
    k.sx = sx, k.sy = sy, k.sz = sz, k.ten = ten;
    k.vx = vx, k.vy = vy, k.vz = vz, k.pz = pz;
    k.bx = node_fx, k.by = node_fy, k.bz = node_fz;
    k.cx = ux_.data() + 1, k.cy = uy_.data() + 1, k.cz = uz_.data() + 1;  // the internal nodes'
    k.wx = wx_.data() + 1, k.wy = wy_.data() + 1, k.wz = wz_.data() + 1;
    k.ax = fx_.data(), k.ay = fy_.data(), k.az = fz_.data();
    k.axial_fraction = added_axial ? mass_axial_ / (mass_iso_ + mass_axial_) : 0.0;
    k.inv_mass = 1.0 / mass_iso_;
    // Only the terms the scene needs: each switch picks a kernel compiled without the others.
    // Friction along the line unlike across it only where the line touches the seabed.
    const bool axial = friction && load.mu_axial != 0.0;
    withFlag(drag, [&](auto D) {
      auto onBed = [&](auto G, auto A) {
        withFlag(surface, [&](auto S) {
          withFlag(current, [&](auto C) {
            withFlag(waves, [&](auto I) { runNodeKernel<D(), G(), A(), S(), C(), I()>(k); });
          });
        });
      };
      if (grounded) withFlag(axial, [&](auto A) { onBed(std::true_type{}, A); });
      else onBed(std::false_type{}, std::false_type{});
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
  // drag coefficient, no contact above the seabed, still water) but the free surface's and
  // friction along the line unlike across it, each on only where the scene has it.
  auto endForce = [&](int i, const Vec3& r, const Vec3& v, const Vec3& q, const Vec3& axial) {
    const Vec3 u = current ? Vec3(ux_[i], uy_[i], uz_[i]) : Vec3::Zero();
    const Vec3 a = waves ? Vec3(wx_[i], wy_[i], wz_[i]) : Vec3::Zero();
    Vec3 f = axial;
    withFlag(load.mu_axial != 0.0, [&](auto A) {
      withFlag(surface, [&](auto S) {
        addNodeLoad<true, true, A(), S(), true, true>(load, 0.5, surface ? wet_[i] : 1.0, q.x(), q.y(), q.z(), r.z(),
                                                      v.x(), v.y(), v.z(), u.x(), u.y(), u.z(), a.x(), a.y(), a.z(),
                                                      f.x(), f.y(), f.z());
      });
    });
    return f;
  };
  end_a_.force = endForce(0, rA, vA, q0, ten_[0] * q0);
  if (has_bending_ || on_bathymetry_) end_a_.force += Vec3(node_fx[0], node_fy[0], node_fz[0]);
  end_a_.mass_iso = 0.5 * (wet_a == 1.0 ? mass_iso_ : dry_mass_ + wet_a * (mass_iso_ - dry_mass_));
  end_a_.mass_axial = 0.5 * wet_a * mass_axial_;
  end_b_.tangent = qn;
  end_b_.force = endForce(n, rB, vB, qn, -ten_[n - 1] * qn);
  if (has_bending_ || on_bathymetry_) end_b_.force += Vec3(node_fx[n], node_fy[n], node_fz[n]);
  end_b_.mass_iso = 0.5 * (wet_b == 1.0 ? mass_iso_ : dry_mass_ + wet_b * (mass_iso_ - dry_mass_));
  end_b_.mass_axial = 0.5 * wet_b * mass_axial_;
}

}  // namespace moorfarm::model
