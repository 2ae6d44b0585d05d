#pragma once
// Seeds derived from seeds: SplitMix64's finaliser (Steele, Lea and Flood 2014) turns a seed
// and an index (a case, a turbine) into a well-mixed 64-bit value, so neighbouring seeds and
// indices start unrelated generators, the same on every platform and library.
#include <cstdint>

namespace moorfarm::core {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace moorfarm::core
