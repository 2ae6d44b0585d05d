#include "batch/Statistics.hpp"

#include <algorithm>
#include <stdexcept>

namespace moorfarm::batch {

BatchStatistics computeStatistics(const std::vector<int>& status, int lines,
                                  const std::vector<double>& tension_max,
                                  const std::vector<int>& line_failed) {
  const std::size_t n = status.size(), L = static_cast<std::size_t>(lines);
  if (tension_max.size() != n * L * 2 || line_failed.size() != n * L)
    throw std::invalid_argument("computeStatistics: summaries do not match the case count");
  BatchStatistics s;
  s.lines = lines;
  std::vector<std::size_t> done;
  for (std::size_t c = 0; c < n; ++c) {
    if (status[c] == 1) done.push_back(c);
    else if (status[c] == 2) ++s.failed;
  }
  const std::size_t m = done.size();
  s.done = static_cast<int>(m);
  for (std::size_t i = 1; i <= m; ++i) s.exceedance.push_back(1.0 - double(i) / double(m + 1));
  s.line_tension_sorted.resize(L * m);
  s.farm_tension_sorted.assign(m, 0.0);
  s.failures_probability.assign(L + 1, 0.0);
  s.cascade_probability.assign(std::max<std::size_t>(L, 1), 0.0);
  s.line_failure_probability.assign(L, 0.0);
  int with_failures = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t c = done[j];
    std::size_t failed = 0;
    for (std::size_t l = 0; l < L; ++l) {
      const double t = std::max(tension_max[(c * L + l) * 2], tension_max[(c * L + l) * 2 + 1]);
      s.line_tension_sorted[l * m + j] = t;
      s.farm_tension_sorted[j] = std::max(s.farm_tension_sorted[j], t);
      if (line_failed[c * L + l]) {
        ++failed;
        s.line_failure_probability[l] += 1.0;
      }
    }
    s.failures_probability[failed] += 1.0;
    if (failed > 0) {
      ++with_failures;
      s.cascade_probability[failed - 1] += 1.0;
    }
  }
  for (std::size_t l = 0; l < L; ++l)
    std::sort(s.line_tension_sorted.begin() + l * m, s.line_tension_sorted.begin() + (l + 1) * m);
  std::sort(s.farm_tension_sorted.begin(), s.farm_tension_sorted.end());
  if (m > 0) {
    for (double& p : s.failures_probability) p /= double(m);
    for (double& p : s.line_failure_probability) p /= double(m);
  }
  if (with_failures > 0)
    for (double& p : s.cascade_probability) p /= double(with_failures);
  return s;
}

}  // namespace moorfarm::batch
