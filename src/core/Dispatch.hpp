#pragma once
// Hot loops for the CPU at hand in a portable build. With MOORFARM_DISPATCH (CMake option of the
// same name, for builds without -march=native), each function marked MOORFARM_HOT is compiled
// twice, for x86-64-v3 (AVX2 and FMA, 256-bit vectors) and for the baseline x86-64 (SSE2), and
// the dynamic loader binds the one the CPU supports when the program starts (GCC's
// target_clones, an ifunc resolved once). One binary then runs on any x86-64 and at near the
// speed of a native build where AVX2 is there (tests/README.md, "Builds and CPUs").
// Helpers a marked function calls must be inlined into each clone to run at its width: GCC does
// not inline a function of the default target into an x86-64-v3 clone on its own (the
// architectures differ), so such helpers are marked MOORFARM_INLINE (always_inline).
//
// Marked: the per-segment and per-node loops of a line (model/Line.cpp) and the wave-kinematics
// sums and interpolation (env/Waves.cpp, env/WaveCache.cpp), which are where the stepping
// spends its time.
#if defined(MOORFARM_DISPATCH) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define MOORFARM_HOT __attribute__((target_clones("arch=x86-64-v3", "default")))
#define MOORFARM_HAS_CLONES 1
#define MOORFARM_INLINE __attribute__((always_inline)) inline
#define MOORFARM_INLINE_LAMBDA __attribute__((always_inline))
#else
#define MOORFARM_HOT
#define MOORFARM_HAS_CLONES 0
#define MOORFARM_INLINE inline
#define MOORFARM_INLINE_LAMBDA
#endif
