#include "system/Exchange.hpp"

#include <algorithm>
#include <numeric>

#include "system/System.hpp"

namespace moorfarm::system {

double Exchange::orderedSum(const std::vector<long long>& keys, const std::vector<double>& values) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  double sum = 0.0;
  for (std::size_t i : order) sum += values[i];
  return sum;
}

void Exchange::setGhostKinematics(System& s, int p, const Vec3& r, const Vec3& v) { s.setGhostKinematics(p, r, v); }
void Exchange::setGhostAxis(System& s, int p, const Vec3& axis) { s.setGhostAxis(p, axis); }
void Exchange::setGhostAcceleration(System& s, int p, const Vec3& a) { s.setGhostAcceleration(p, a); }
void Exchange::setGhostEndLoad(System& s, int line, bool end_b, const model::EndLoad& e) { s.setGhostEndLoad(line, end_b, e); }

}  // namespace moorfarm::system
