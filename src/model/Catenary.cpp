#include "model/Catenary.hpp"

#include <algorithm>
#include <cmath>

namespace moorfarm::model {

void catenarySpans(const CatenaryProblem& p, double H, double V, double& x, double& z) {
  const double w = p.weight, L = p.length, EA = p.EA;
  const double grounded = L - V / w;
  if (p.seabed && grounded > 0.0) {
    // Touchdown: the grounded length LB lies flat, friction takes up tension along it.
    double friction_term = 0.0;
    if (p.friction > 0.0) {
      const double lambda = grounded - H / (p.friction * w);
      friction_term = p.friction * w / (2.0 * EA) * (-grounded * grounded + lambda * std::max(lambda, 0.0));
    }
    x = grounded + (H / w) * std::asinh(V / H) + H * L / EA + friction_term;
    z = (H / w) * (std::sqrt(1.0 + (V / H) * (V / H)) - 1.0) + V * V / (2.0 * EA * w);
  } else {
    const double va = V - w * L;
    x = (H / w) * (std::asinh(V / H) - std::asinh(va / H)) + H * L / EA;
    z = (H / w) * (std::sqrt(1.0 + (V / H) * (V / H)) - std::sqrt(1.0 + (va / H) * (va / H))) +
        (V * L - 0.5 * w * L * L) / EA;
  }
}

CatenarySolution solveCatenary(const CatenaryProblem& p) {
  CatenarySolution sol;
  const double w = p.weight, L = p.length;
  if (!(w > 0.0) || !(L > 0.0) || !(p.span_x > 1e-9 * L)) return sol;
  // Starting guess of Peyrot & Goulois, as used by MAP++.
  const double l = p.span_x, h = p.span_z;
  double lambda0;
  if (std::sqrt(l * l + h * h) >= L)
    lambda0 = 0.2;
  else
    lambda0 = std::sqrt(3.0 * ((L * L - h * h) / (l * l) - 1.0));
  double H = std::max(std::abs(w * l / (2.0 * lambda0)), 1e-3 * w * L);
  double V = 0.5 * w * (h / std::tanh(lambda0) + L);

  const double tol = 1e-10 * std::max(L, 1.0);
  for (int it = 0; it < 200; ++it) {
    double x, z;
    catenarySpans(p, H, V, x, z);
    const double rx = x - l, rz = z - h;
    sol.iterations = it;
    if (std::abs(rx) < tol && std::abs(rz) < tol) {
      sol.converged = true;
      break;
    }
    // Jacobian by central differences (the touchdown switch makes it piecewise smooth).
    const double dH = 1e-7 * std::max(H, 1.0), dV = 1e-7 * std::max(std::abs(V), 1.0);
    double xp, zp, xm, zm;
    catenarySpans(p, H + dH, V, xp, zp);
    catenarySpans(p, H - dH, V, xm, zm);
    const double a11 = (xp - xm) / (2 * dH), a21 = (zp - zm) / (2 * dH);
    catenarySpans(p, H, V + dV, xp, zp);
    catenarySpans(p, H, V - dV, xm, zm);
    const double a12 = (xp - xm) / (2 * dV), a22 = (zp - zm) / (2 * dV);
    const double det = a11 * a22 - a12 * a21;
    if (det == 0.0 || !std::isfinite(det)) break;
    double stepH = -(a22 * rx - a12 * rz) / det;
    double stepV = -(-a21 * rx + a11 * rz) / det;
    // Keep H positive: halve the step until it is.
    while (H + stepH <= 0.0) {
      stepH *= 0.5;
      stepV *= 0.5;
    }
    H += stepH;
    V += stepV;
  }
  if (!sol.converged) return sol;
  sol.H = H;
  sol.V = V;
  const double grounded = L - V / w;
  if (p.seabed && grounded > 0.0) {
    sol.grounded = grounded;
    sol.H_lower = p.friction > 0.0 ? std::max(H - p.friction * w * grounded, 0.0) : H;
    sol.V_lower = 0.0;
  } else {
    sol.H_lower = H;
    sol.V_lower = V - w * L;
  }
  return sol;
}

void CatenarySolution::shapeAt(const CatenaryProblem& p, double s, double& x, double& z) const {
  const double w = p.weight, EA = p.EA;
  if (grounded > 0.0) {
    if (s <= grounded) {
      x = s * (1.0 + H / EA);
      z = 0.0;
      return;
    }
    const double sr = s - grounded, vs = w * sr / H;
    x = grounded + (H / w) * std::asinh(vs) + H * s / EA;
    z = (H / w) * (std::sqrt(1.0 + vs * vs) - 1.0) + w * sr * sr / (2.0 * EA);
    return;
  }
  const double va = V - w * p.length;
  const double a = va / H, b = (va + w * s) / H;
  x = (H / w) * (std::asinh(b) - std::asinh(a)) + H * s / EA;
  z = (H / w) * (std::sqrt(1.0 + b * b) - std::sqrt(1.0 + a * a)) + (va * s + 0.5 * w * s * s) / EA;
}

}  // namespace moorfarm::model
