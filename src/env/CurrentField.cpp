#include "env/CurrentField.hpp"

#include <algorithm>
#include <stdexcept>

namespace moorfarm::env {

CurrentField::CurrentField(std::array<std::vector<double>, 4> axes, std::vector<Vec3> velocity)
    : axes_(std::move(axes)), u_(std::move(velocity)) {
  std::size_t n = 1;
  for (const auto& a : axes_) {
    if (a.empty()) throw std::invalid_argument("a current field's axis has no values");
    for (std::size_t k = 1; k < a.size(); ++k)
      if (!(a[k] > a[k - 1])) throw std::invalid_argument("a current field's axis must increase strictly");
    n *= a.size();
  }
  if (u_.size() != n) throw std::invalid_argument("a current field needs one velocity per grid point");
}

void CurrentField::locate(Axis a, double v, std::size_t& i, double& s) const {
  const std::vector<double>& g = axes_[a];
  if (g.size() == 1 || v <= g.front()) {
    i = 0, s = 0.0;
  } else if (v >= g.back()) {
    i = g.size() - 1, s = 0.0;
  } else {
    i = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1;
    s = (v - g[i]) / (g[i + 1] - g[i]);
  }
}

Vec3 CurrentField::atTime(const std::size_t (&i)[3], const double (&s)[3], std::size_t it, double st) const {
  // The 16 corners of the cell around the point (fewer where a weight is 0: held, or a
  // single-valued axis), each weighted by the product of its axes' weights.
  Vec3 u = Vec3::Zero();
  for (int c = 0; c < 16; ++c) {
    const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1, bt = (c >> 3) & 1;
    const double w = (bx ? s[0] : 1.0 - s[0]) * (by ? s[1] : 1.0 - s[1]) * (bz ? s[2] : 1.0 - s[2]) *
                     (bt ? st : 1.0 - st);
    if (w == 0.0) continue;
    u += w * u_[index(i[0] + bx, i[1] + by, i[2] + bz, it + bt)];
  }
  return u;
}

Vec3 CurrentField::at(double x, double y, double z, double t) const {
  if (!active()) return Vec3::Zero();
  std::size_t i[3], it;
  double s[3], st;
  locate(X, x, i[0], s[0]), locate(Y, y, i[1], s[1]), locate(Z, z, i[2], s[2]), locate(T, t, it, st);
  return atTime(i, s, it, st);
}

double CurrentField::maxSpeedAt(double x, double y, double z) const {
  if (!active()) return 0.0;
  std::size_t i[3];
  double s[3];
  locate(X, x, i[0], s[0]), locate(Y, y, i[1], s[1]), locate(Z, z, i[2], s[2]);
  double speed = 0.0;
  for (std::size_t it = 0; it < axes_[T].size(); ++it) speed = std::max(speed, atTime(i, s, it, 0.0).norm());
  return speed;
}

}  // namespace moorfarm::env
