#include "solve/Integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>

#include "core/Dispatch.hpp"

namespace moorfarm::solve {
namespace {

using Complex = std::complex<double>;

/// |1 + z + z^2/2! + ... + z^s/s!|: the stability function of every s-stage explicit
/// Runge-Kutta scheme of order s (s <= 4).
double taylorModulus(Complex z, int s) {
  Complex term = 1.0, sum = 1.0;
  for (int k = 1; k <= s; ++k) {
    term *= z / double(k);
    sum += term;
  }
  return std::abs(sum);
}

// The schemes' vector updates, one loop each over the whole state (the same IEEE operations as
// the Eigen expressions they replace), compiled for the CPU at hand in a portable build.

/// out = x + a y
MOORFARM_HOT void sumScaled(VecX& out, const VecX& x, double a, const VecX& y) {
  const Eigen::Index n = x.size();
  double* __restrict o = out.data();
  const double* __restrict px = x.data();
  const double* __restrict py = y.data();
  for (Eigen::Index i = 0; i < n; ++i) o[i] = px[i] + a * py[i];
}
/// x += a y
MOORFARM_HOT void addScaled(VecX& x, double a, const VecX& y) {
  const Eigen::Index n = x.size();
  double* __restrict px = x.data();
  const double* __restrict py = y.data();
  for (Eigen::Index i = 0; i < n; ++i) px[i] += a * py[i];
}

/// Forward Euler: x += dt f(t, x). First order.
class Euler final : public Integrator {
 public:
  void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start) override {
    if (!start) {
      k1_.resize(x.size());
      f(t, x, k1_);
      start = &k1_;
    }
    addScaled(x, dt, *start);
    t += dt;
  }
  std::unique_ptr<Integrator> clone() const override { return std::make_unique<Euler>(*this); }
  int evaluationsPerStep() const override { return 1; }
  int order() const override { return 1; }
  double stabilityScale() const override { return 1.0; }  // |1 + z| <= 1: z in [-2, 0]
  double amplification(Complex z) const override { return taylorModulus(z, 1); }

 private:
  VecX k1_;
};

/// Explicit midpoint (the RK2 of MoorDyn): half an Euler step, then the full step with the
/// midpoint slope. Second order.
class Midpoint final : public Integrator {
 public:
  void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start) override {
    k_.resize(x.size());
    xm_.resize(x.size());
    if (start)
      sumScaled(xm_, x, 0.5 * dt, *start);
    else {
      f(t, x, k_);
      sumScaled(xm_, x, 0.5 * dt, k_);
    }
    f(t + 0.5 * dt, xm_, k_);
    addScaled(x, dt, k_);
    t += dt;
  }
  std::unique_ptr<Integrator> clone() const override { return std::make_unique<Midpoint>(*this); }
  int evaluationsPerStep() const override { return 2; }
  int order() const override { return 2; }
  double stabilityScale() const override { return 1.0; }  // |1 + z + z^2/2| <= 1: z in [-2, 0]
  double amplification(Complex z) const override { return taylorModulus(z, 2); }

 private:
  VecX k_, xm_;
};

/// Heun: Euler predictor, trapezoidal corrector. Second order.
class Heun final : public Integrator {
 public:
  void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start) override {
    k1_.resize(x.size());
    k2_.resize(x.size());
    xp_.resize(x.size());
    if (start)
      k1_ = *start;
    else
      f(t, x, k1_);
    xp_ = x + dt * k1_;
    f(t + dt, xp_, k2_);
    x += 0.5 * dt * (k1_ + k2_);
    t += dt;
  }
  std::unique_ptr<Integrator> clone() const override { return std::make_unique<Heun>(*this); }
  int evaluationsPerStep() const override { return 2; }
  int order() const override { return 2; }
  double stabilityScale() const override { return 1.0; }  // same polynomial as the midpoint
  double amplification(Complex z) const override { return taylorModulus(z, 2); }

 private:
  VecX k1_, k2_, xp_;
};

/// Classical fourth-order Runge-Kutta.
class RK4 final : public Integrator {
 public:
  void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start) override {
    const auto n = x.size();
    k_.resize(n);
    acc_.resize(n);
    xs_.resize(n);
    if (start)
      k_ = *start;
    else
      f(t, x, k_);
    acc_ = k_;
    sumScaled(xs_, x, 0.5 * dt, k_);
    f(t + 0.5 * dt, xs_, k_);
    addScaled(acc_, 2.0, k_);
    sumScaled(xs_, x, 0.5 * dt, k_);
    f(t + 0.5 * dt, xs_, k_);
    addScaled(acc_, 2.0, k_);
    sumScaled(xs_, x, dt, k_);
    f(t + dt, xs_, k_);
    acc_ += k_;
    addScaled(x, dt / 6.0, acc_);
    t += dt;
  }
  std::unique_ptr<Integrator> clone() const override { return std::make_unique<RK4>(*this); }
  int evaluationsPerStep() const override { return 4; }
  int order() const override { return 4; }
  double stabilityScale() const override { return 2.7853 / 2.0; }  // real-axis limit -2.7853
  double amplification(Complex z) const override { return taylorModulus(z, 4); }

 private:
  VecX k_, acc_, xs_;
};

/// Adams-Bashforth of order 2 or 3 with constant dt. Until enough past derivatives exist it
/// takes RK4 steps (whose error is below the multistep method's), recording f at each step
/// start, so the method has its full order from the first step.
class AdamsBashforth final : public Integrator {
 public:
  explicit AdamsBashforth(int order) : order_(order) {}
  void step(const RhsFn& f, double& t, VecX& x, double dt, const VecX* start) override {
    if (!history_.empty() && dt != dt_) reset();
    dt_ = dt;
    VecX fn = std::move(spare_);  // reuse the oldest derivative's storage: no allocation
    fn.resize(x.size());
    if (start)
      fn = *start;
    else
      f(t, x, fn);
    history_.push_front(std::move(fn));
    if (static_cast<int>(history_.size()) > order_) {
      spare_ = std::move(history_.back());
      history_.pop_back();
    }
    if (static_cast<int>(history_.size()) < order_) {
      starter_.step(f, t, x, dt, &history_.front());
      return;
    }
    if (order_ == 2) {
      x += dt * (1.5 * history_[0] - 0.5 * history_[1]);
    } else {
      x += dt * ((23.0 / 12.0) * history_[0] - (16.0 / 12.0) * history_[1] +
                 (5.0 / 12.0) * history_[2]);
    }
    t += dt;
  }
  void reset() override { history_.clear(); }
  std::unique_ptr<Integrator> clone() const override { return std::make_unique<AdamsBashforth>(*this); }
  int evaluationsPerStep() const override { return 1; }
  int order() const override { return order_; }
  // Real-axis stability intervals of AB2 and AB3: [-1, 0] and [-6/11, 0].
  double stabilityScale() const override { return order_ == 2 ? 0.5 : 3.0 / 11.0; }
  double amplification(Complex z) const override {
    // y_{n+1} = y_n + z sum_j b_j y_{n-j}: the roots of its characteristic polynomial.
    if (order_ == 2) {
      // r^2 - (1 + 3z/2) r + z/2 = 0.
      const Complex b = -(1.0 + 1.5 * z), c = 0.5 * z;
      const Complex d = std::sqrt(b * b - 4.0 * c);
      return std::max(std::abs(0.5 * (-b + d)), std::abs(0.5 * (-b - d)));
    }
    // r^3 - (1 + 23z/12) r^2 + (16z/12) r - 5z/12 = 0: Durand-Kerner from fixed complex seeds,
    // which converges for these well-separated cubics in a few dozen sweeps.
    const std::array<Complex, 4> a = {1.0, -(1.0 + 23.0 / 12.0 * z), 16.0 / 12.0 * z, -5.0 / 12.0 * z};
    auto poly = [&](Complex r) { return ((a[0] * r + a[1]) * r + a[2]) * r + a[3]; };
    std::array<Complex, 3> r = {Complex(0.4, 0.9), Complex(0.4, 0.9) * Complex(0.4, 0.9),
                                Complex(0.4, 0.9) * Complex(0.4, 0.9) * Complex(0.4, 0.9)};
    for (int it = 0; it < 200; ++it) {
      double change = 0.0;
      for (int i = 0; i < 3; ++i) {
        Complex den = 1.0;
        for (int j = 0; j < 3; ++j)
          if (j != i) den *= r[i] - r[j];
        const Complex step = poly(r[i]) / den;
        r[i] -= step;
        change = std::max(change, std::abs(step));
      }
      if (change < 1e-15) break;
    }
    return std::max({std::abs(r[0]), std::abs(r[1]), std::abs(r[2])});
  }

 private:
  int order_;
  double dt_ = 0.0;
  std::deque<VecX> history_;  // f at the current and previous step starts, newest first
  VecX spare_;
  RK4 starter_;
};

using Factory = std::unique_ptr<Integrator> (*)();
const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> r = {
      {"euler", [] { return std::unique_ptr<Integrator>(new Euler); }},
      {"rk2", [] { return std::unique_ptr<Integrator>(new Midpoint); }},
      {"heun", [] { return std::unique_ptr<Integrator>(new Heun); }},
      {"rk4", [] { return std::unique_ptr<Integrator>(new RK4); }},
      {"ab2", [] { return std::unique_ptr<Integrator>(new AdamsBashforth(2)); }},
      {"ab3", [] { return std::unique_ptr<Integrator>(new AdamsBashforth(3)); }},
  };
  return r;
}

}  // namespace

std::unique_ptr<Integrator> makeIntegrator(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) throw std::invalid_argument("unknown integrator '" + name + "'");
  return it->second();
}

std::vector<std::string> integratorNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

}  // namespace moorfarm::solve
