#pragma once
// moorfarm's C++ coupling interface: the C interface (moorfarm/moorfarm_c.h) as a class that
// owns its handle and throws std::runtime_error with moorfarm's message where a call fails.
// Header only, so a host needs nothing of moorfarm's internals or their dependencies:
//
//   moorfarm::Farm farm("farm/oc4_semi.yaml");
//   std::vector<double> pose(6 * farm.platforms(), 0.0);
//   farm.init(pose);                       // the static equilibrium at these poses
//   farm.step(pose, 0.1);                  // lines stepped 0.1 s, poses linear over it
//   std::vector<double> loads = farm.loads();
//
// Poses: surge, sway, heave [m], roll, pitch, yaw [rad] per platform from its placement;
// loads: force [N] and moment about the reference point [N m] per platform, both in the order
// of name(k).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <moorfarm/moorfarm_c.h>

namespace moorfarm {

class Farm {
 public:
  explicit Farm(const std::string& farm_file) : c_(moorfarm_create(farm_file.c_str())) {
    if (!c_) throw std::runtime_error(moorfarm_last_error());
  }
  Farm(const Farm&) = delete;
  Farm& operator=(const Farm&) = delete;
  Farm(Farm&& o) noexcept : c_(std::exchange(o.c_, nullptr)) {}
  Farm& operator=(Farm&& o) noexcept {
    std::swap(c_, o.c_);
    return *this;
  }
  ~Farm() { moorfarm_destroy(c_); }

  int platforms() const { return moorfarm_platform_count(c_); }
  std::string name(int k) const { return moorfarm_platform_name(c_, k); }
  void init(const std::vector<double>& poses) { check(moorfarm_init(c_, sized(poses))); }
  void step(const std::vector<double>& poses, double dt) { check(moorfarm_step(c_, sized(poses), dt)); }
  std::vector<double> loads() const {
    std::vector<double> out(6 * static_cast<std::size_t>(platforms()));
    check(moorfarm_loads(c_, out.data()));
    return out;
  }
  double time() const { return moorfarm_time(c_); }
  /// Keep the state and return to it (predictor-corrector hosts): see moorfarm_save.
  void save() { check(moorfarm_save(c_)); }
  void restore() { check(moorfarm_restore(c_)); }

  static std::string version() { return moorfarm_version_string(); }

 private:
  static void check(int rc) {
    if (rc != 0) throw std::runtime_error(moorfarm_last_error());
  }
  const double* sized(const std::vector<double>& poses) const {
    if (poses.size() != 6 * static_cast<std::size_t>(platforms()))
      throw std::invalid_argument("moorfarm: " + std::to_string(poses.size()) + " pose values for " +
                                  std::to_string(platforms()) + " platforms; give 6 per platform");
    return poses.data();
  }
  moorfarm_coupling* c_;
};

}  // namespace moorfarm
