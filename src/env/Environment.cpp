#include "env/Environment.hpp"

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

}  // namespace moorfarm::env
