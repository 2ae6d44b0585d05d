#include "system/Exchange.hpp"

#include <algorithm>
#include <numeric>

namespace moorfarm::system {

double Exchange::orderedSum(const std::vector<long long>& keys, const std::vector<double>& values) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  double sum = 0.0;
  for (std::size_t i : order) sum += values[i];
  return sum;
}

}  // namespace moorfarm::system
