// The line kernel against its arithmetic limit (Google Benchmark).
//   build/tests/bench/bench_line_kernel [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
// - BM_OC4Rhs/N: one evaluation of the OC4 mooring (farm/oc4_semi.yaml, 3 lines of N segments,
//   fairleads fixed) at its static equilibrium, in still water: everything a step's evaluation
//   does (segments, nodes, ends, points). The counter ns_per_node is per node evaluation,
//   3 (N + 1) nodes.
// - BM_DividerBound: the square roots and divisions a node evaluation needs (4 and 3: the
//   segment length and its inverse, the node's tangent norm and its inverse, the relative-flow
//   speed across the line, the seabed's horizontal speed and the friction's division), as
//   independent vector operations over an array in L1: what the divider alone allows per node,
//   the part of the limit the other arithmetic (about 125 multiplies and adds, 4 vector pipes)
//   cannot hide.
// - BM_MultiplyAddBound: 128 multiplies and adds per element, vectorised: the pipes' limit for
//   the rest of a node's arithmetic.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/FarmReader.hpp"
#include "solve/Simulation.hpp"
#include "system/System.hpp"

using namespace moorfarm;

namespace {

void BM_OC4Rhs(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::string> set;
  for (const char* l : {"L1", "L2", "L3"})
    set.push_back(std::string("templates.oc4.lines.") + l + ".segments=" + std::to_string(n));
  const auto spec = io::readFarm(std::string(MOORFARM_SOURCE_DIR) + "/farm/oc4_semi.yaml", set);
  system::System sys(spec);
  VecX x = sys.initialState();
  solve::solveStatics(sys, x, spec.statics, nullptr);
  VecX dxdt(x.size());
  double t = 0.0;
  for (auto _ : state) {
    sys.rhs(t, x, dxdt);
    benchmark::DoNotOptimize(dxdt.data());
    t += 1e-3;
  }
  const double nodes = 3.0 * (n + 1);
  state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(state.iterations()) * nodes,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OC4Rhs)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

void BM_DividerBound(benchmark::State& state) {
  constexpr int kNodes = 1024;  // 7 arrays of 8 kB in, one out: L1-resident
  std::vector<double> a(kNodes), b(kNodes), c(kNodes), d(kNodes), e(kNodes), f(kNodes), g(kNodes), out(kNodes);
  for (int i = 0; i < kNodes; ++i)
    a[i] = 1.0 + i, b[i] = 2.0 + i, c[i] = 3.0 + i, d[i] = 4.0 + i, e[i] = 0.5 + i, f[i] = 1.5 + i, g[i] = 2.5 + i;
  for (auto _ : state) {
    const double *pa = a.data(), *pb = b.data(), *pc = c.data(), *pd = d.data(), *pe = e.data(), *pf = f.data(),
                 *pg = g.data();
    double* po = out.data();
#pragma omp simd
    for (int i = 0; i < kNodes; ++i)
      po[i] = std::sqrt(pa[i]) + std::sqrt(pb[i]) + std::sqrt(pc[i]) + std::sqrt(pd[i]) + 1.0 / pe[i] + 1.0 / pf[i] +
              pa[i] / pg[i];
    benchmark::DoNotOptimize(po);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(state.iterations()) * kNodes,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DividerBound);

void BM_MultiplyAddBound(benchmark::State& state) {
  // 128 multiplies and adds per element (64 fused pairs, in four independent chains): what the
  // vector pipes allow for the rest of a node's arithmetic, about 125 operations counted from
  // the kernel's source (segment 26, tangent 16, axial forces 10, drag 36, seabed 19, bending 3,
  // added mass 15).
  constexpr int kNodes = 1024;
  std::vector<double> a(kNodes), out(kNodes);
  for (int i = 0; i < kNodes; ++i) a[i] = 1.0 + 1e-3 * i;
  for (auto _ : state) {
    const double* pa = a.data();
    double* po = out.data();
#pragma omp simd
    for (int i = 0; i < kNodes; ++i) {
      const double x = pa[i];
      double y0 = x, y1 = x + 1.0, y2 = x + 2.0, y3 = x + 3.0;
      for (int k = 0; k < 16; ++k) {
        y0 = y0 * 0.999 + 1e-3;
        y1 = y1 * 0.998 + 2e-3;
        y2 = y2 * 0.997 + 3e-3;
        y3 = y3 * 0.996 + 4e-3;
      }
      po[i] = (y0 + y1) + (y2 + y3);
    }
    benchmark::DoNotOptimize(po);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(state.iterations()) * kNodes,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MultiplyAddBound);

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
