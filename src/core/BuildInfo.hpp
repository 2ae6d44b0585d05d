#pragma once
// What this binary is: version, the commit it was configured from, the compiler and options,
// the instruction set its kernels were compiled for, and the CPU it runs on. `moorfarm
// --version` prints it; result and batch files carry the one-line form, so a timing or a
// result says where and with what it was made.
#include <string>

namespace moorfarm::core {

/// The version as MAJOR * 10000 + MINOR * 100 + PATCH, and as "0.1.0 (commit abc1234)".
int versionNumber();
std::string versionText();
/// The SIMD instruction set the kernels were compiled for, e.g. "avx2+fma (256-bit)".
std::string simdPath();
/// The CPU this process runs on ("model name" of /proc/cpuinfo; "unknown CPU" elsewhere).
std::string cpuModel();
/// The most memory this process has held resident so far (VmHWM of /proc/self/status) [bytes];
/// 0 where that is not known.
double peakResidentBytes();
/// One line: "moorfarm 0.1.0 (commit abc1234, GCC 12.2.0, -march=native -mno-avx512f, avx2+fma)".
std::string buildLine();
/// Several lines: buildLine(), the options and the CPU.
std::string buildDescription();

}  // namespace moorfarm::core
