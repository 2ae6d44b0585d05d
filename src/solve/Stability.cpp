#include "solve/Stability.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace moorfarm::solve {

double stableStep(const Integrator& scheme, std::complex<double> lambda, double growth_rate) {
  const double r = std::abs(lambda);
  if (r == 0.0) return std::numeric_limits<double>::infinity();
  // Round-off in |R(z)| is ~1e-16: a step whose growth is within that of the allowance holds.
  const double slack = 4e-16;
  auto holds = [&](double h) { return std::log(scheme.amplification(lambda * h)) <= growth_rate * h + slack; };
  // No explicit scheme here reaches beyond |z| = 2.83 (rk4 on the imaginary axis), so the
  // region along the ray is searched up to |z| = 3.5: outward in 5 % steps to the first step
  // that does not hold, then bisected to 1e-12 of it.
  double ok = 0.0, bad = 3.5 / r;
  for (double h = 1e-4 / r; h < 3.5 / r; h *= 1.05) {
    if (!holds(h)) {
      bad = h;
      break;
    }
    ok = h;
  }
  for (int i = 0; i < 60 && bad - ok > 1e-12 * bad; ++i) {
    const double mid = 0.5 * (ok + bad);
    (holds(mid) ? ok : bad) = mid;
  }
  return ok;
}

StepLimit stepLimit(const std::vector<SceneMode>& modes, const Integrator& scheme, double duration) {
  // Over the run a mode may grow by kAllowedGrowth: an allowance of ln(G) / duration per
  // second, or more where quadratic drag bounds the mode's amplitude.
  const double run_growth = std::log(kAllowedGrowth) / std::max(duration, 1.0);
  StepLimit best;
  // Identical objects (a farm repeats its lines) have bit-identical eigenvalues: each distinct
  // one is searched once.
  std::map<std::tuple<double, double, double>, double> seen;
  const SceneMode* limiting = nullptr;
  for (const SceneMode& sm : modes) {
    const double g = std::max(run_growth, sm.mode.bounded_growth);
    const auto key = std::make_tuple(sm.mode.lambda.real(), sm.mode.lambda.imag(), g);
    auto it = seen.find(key);
    if (it == seen.end()) it = seen.emplace(key, stableStep(scheme, sm.mode.lambda, g)).first;
    if (it->second < best.dt) {
      best.dt = it->second;
      limiting = &sm;
    }
  }
  if (limiting) {
    best.object = limiting->object;
    best.mechanism = limiting->mode.mechanism;
    best.lambda = limiting->mode.lambda;
    // Undamped for this scheme: without the growth allowance the step would be (nearly) zero.
    best.undamped = stableStep(scheme, best.lambda, 0.0) < 0.5 * best.dt;
    std::ostringstream m;
    m << best.object << ", " << best.mechanism;
    if (best.undamped) m << ", undamped";
    best.what = m.str();
  }
  return best;
}

StepLimit guardLimit(system::System& sys, const Integrator& scheme, double duration) {
  StepLimit mine = stepLimit(sys.guardModes(), scheme, duration);
  if (mine.undamped) mine.advice = undampedAdvice(mine, duration);
  const double dt = -sys.exchange().maxOf(-mine.dt);
  // The description travels as one message: what sets it, a newline, the advice.
  const std::string text = sys.agreeMessage(mine.dt == dt ? mine.what + "\n" + mine.advice : "");
  if (mine.dt == dt) return mine;
  StepLimit all;
  all.dt = dt;
  const auto cut = text.find('\n');
  all.what = text.substr(0, cut);
  all.advice = cut == std::string::npos ? "" : text.substr(cut + 1);
  all.undamped = !all.advice.empty();
  return all;
}

std::string undampedAdvice(const StepLimit& limit, double duration) {
  const double run_growth = std::log(kAllowedGrowth) / std::max(duration, 1.0);
  std::ostringstream m;
  const std::string mech = limit.mechanism;
  if (mech.find("axial") != std::string::npos)
    m << "give its line type internal damping (BA, e.g. BA: -0.5 for half the critical damping of the "
         "highest axial mode), or ";
  m << "use a scheme stable on the imaginary axis (";
  const char* names[] = {"rk4", "ab3"};
  for (int i = 0; i < 2; ++i) {
    const auto s = makeIntegrator(names[i]);
    m << (i ? ", " : "") << names[i] << ": dt <= " << stableStep(*s, limit.lambda, run_growth) << " s";
  }
  m << " for this mode)";
  return m.str();
}

}  // namespace moorfarm::solve
