#include "env/Environment.hpp"

#include <algorithm>
#include <cmath>

#include <cassert>

namespace moorfarm::env {

CurrentProfile::CurrentProfile(std::vector<double> z, std::vector<Vec3> velocity)
    : z_(std::move(z)), u_(std::move(velocity)) {
  assert(z_.size() == u_.size() && !z_.empty());
}

Vec3 CurrentProfile::at(double z) const {
  if (z >= z_.front()) return u_.front();
  if (z <= z_.back()) return u_.back();
  std::size_t k = 0;
  while (z < z_[k + 1]) ++k;  // profiles have a handful of entries: a linear scan is fastest
  const double s = (z - z_[k]) / (z_[k + 1] - z_[k]);
  return u_[k] + s * (u_[k + 1] - u_[k]);
}

Vec3 Environment::currentAt(double x, double y, double z, double t) const {
  if (current_field.active()) return current_field.at(x, y, z, t);
  if (!current.active()) return Vec3::Zero();
  const Vec3 u = current.at(z);
  if (current_times.empty()) return u;
  if (t <= current_times.front()) return current_factors.front() * u;
  if (t >= current_times.back()) return current_factors.back() * u;
  const auto k = static_cast<std::size_t>(std::upper_bound(current_times.begin(), current_times.end(), t) -
                                          current_times.begin() - 1);
  const double s = (t - current_times[k]) / (current_times[k + 1] - current_times[k]);
  return (current_factors[k] + s * (current_factors[k + 1] - current_factors[k])) * u;
}

double Environment::maxCurrentSpeedAt(double x, double y, double z) const {
  if (current_field.active()) return current_field.maxSpeedAt(x, y, z);
  if (!current.active()) return 0.0;
  double factor = 1.0;  // the scale's largest magnitude; it is linear between its rows
  if (!current_times.empty()) {
    factor = 0.0;
    for (double f : current_factors) factor = std::max(factor, std::abs(f));
  }
  return factor * current.at(z).norm();
}

}  // namespace moorfarm::env

