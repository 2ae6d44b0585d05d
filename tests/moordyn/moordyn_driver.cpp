// Runs a MoorDyn v2 deck through MoorDyn's C API for the side-by-side comparison with moorfarm
// (tests/moordyn/compare_moordyn.py). MoorDyn itself is not part of this repository: build it
// from its public source and configure moorfarm with -DMOORFARM_MOORDYN_ROOT=<its install
// prefix> to build this driver.
//
//   moordyn_driver DECK DURATION OUT.txt [--dt DTC] [--every DT] [--no-ic] [--surge A T P] [--sway A T P]
//                  [--heave A T P]
//
// The deck's coupled bodies, rods and points are held at their deck positions, or all moved
// together by the harmonic translation dof(t) = A sin(2 pi t / T + P), P in degrees (the motion of
// moorfarm's `motion: {type: harmonic}` on the imported deck's `vessel` body; P = -90 starts
// from rest), with MoorDyn stepping between coupling times DTC apart (default 0.01 s), given
// each coupling interval's start kinematics, which it extrapolates with the velocity. OUT.txt gets, every DT (default
// 0.5 s) from t = 0 (after MoorDyn's initial solve), a row in the layout of MoorDyn's own .out
// files: Time, then FAIRTEN<n> and ANCHTEN<n> of every line (its end segments' tension), the
// position of every point (POINT<n>PX ...) and of every body (BODY<n>PX ... and BODY<n>RX ...
// in degrees), and of both ends of every rod (ROD<n>NAPX ... ROD<n>NBPZ), so decks without an
// OUTPUTS section can be compared too. --no-ic starts from the
// deck's positions without MoorDyn's initial solve (moorfarm: --set statics.enabled=false).
#include <MoorDyn2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

struct Harmonic {
  double amplitude[3] = {0, 0, 0}, period[3] = {0, 0, 0}, phase[3] = {0, 0, 0};  // m, s, rad
  void at(double t, double off[3], double vel[3]) const {
    for (int k = 0; k < 3; ++k) {
      const double w = period[k] > 0 ? 2.0 * M_PI / period[k] : 0.0;
      off[k] = w > 0 ? amplitude[k] * std::sin(w * t + phase[k]) : 0.0;
      vel[k] = amplitude[k] * w * std::cos(w * t + phase[k]);
    }
  }
};

int usage() {
  std::fprintf(stderr,
               "usage: moordyn_driver DECK DURATION OUT.txt [--dt DTC] [--every DT] [--no-ic] [--surge A T P] [--sway A T P] "
               "[--heave A T P]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const char* deck = argv[1];
  const double duration = std::atof(argv[2]);
  const char* out_path = argv[3];
  double dtc = 0.01, every = 0.5;
  bool initial_solve = true;
  Harmonic motion;
  for (int i = 4; i < argc; ++i) {
    const int dof = !std::strcmp(argv[i], "--surge") ? 0 : !std::strcmp(argv[i], "--sway") ? 1 : !std::strcmp(argv[i], "--heave") ? 2 : -1;
    if (!std::strcmp(argv[i], "--dt") && i + 1 < argc) {
      dtc = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--no-ic")) {
      initial_solve = false;
    } else if (!std::strcmp(argv[i], "--every") && i + 1 < argc) {
      every = std::atof(argv[++i]);
    } else if (dof >= 0 && i + 3 < argc) {
      motion.amplitude[dof] = std::atof(argv[++i]);
      motion.period[dof] = std::atof(argv[++i]);
      motion.phase[dof] = std::atof(argv[++i]) * M_PI / 180.0;
    } else {
      return usage();
    }
  }

  MoorDyn md = MoorDyn_Create(deck);
  if (!md) return 1;
  unsigned int ndof = 0;
  MoorDyn_NCoupledDOF(md, &ndof);

  // The coupled objects' rest kinematics, in MoorDyn's order: bodies (6), rods (6, or 3 when
  // pinned), points (3). `translated` marks the entries the motion offsets.
  std::vector<double> x0, translated;
  unsigned int n = 0;
  MoorDyn_GetNumberBodies(md, &n);
  for (unsigned int i = 1; i <= n; ++i) {
    MoorDynBody b = MoorDyn_GetBody(md, i);
    int type = 0;
    MoorDyn_GetBodyType(b, &type);
    if (type != -1 && type != 2) continue;  // coupled, coupled-pinned
    double r[6], rd[6];
    MoorDyn_GetBodyState(b, r, rd);
    const int k = type == -1 ? 6 : 3;
    for (int j = 0; j < k; ++j) {
      x0.push_back(r[j]);
      translated.push_back(j < 3);
    }
  }
  MoorDyn_GetNumberRods(md, &n);
  for (unsigned int i = 1; i <= n; ++i) {
    MoorDynRod rod = MoorDyn_GetRod(md, i);
    int type = 0;
    MoorDyn_GetRodType(rod, &type);
    if (type != -2 && type != -1) continue;  // coupled, coupled-pinned
    unsigned int segs = 0;
    MoorDyn_GetRodN(rod, &segs);
    double a[3], b[3];
    MoorDyn_GetRodNodePos(rod, 0, a);
    MoorDyn_GetRodNodePos(rod, segs, b);
    const double len = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    for (int j = 0; j < 3; ++j) {
      x0.push_back(a[j]);
      translated.push_back(1);
    }
    if (type == -2)
      for (int j = 0; j < 3; ++j) {
        x0.push_back((b[j] - a[j]) / len);
        translated.push_back(0);
      }
  }
  MoorDyn_GetNumberPoints(md, &n);
  for (unsigned int i = 1; i <= n; ++i) {
    MoorDynPoint p = MoorDyn_GetPoint(md, i);
    int type = 0;
    MoorDyn_GetPointType(p, &type);
    if (type != -1) continue;
    double r[3];
    MoorDyn_GetPointPos(p, r);
    for (int j = 0; j < 3; ++j) {
      x0.push_back(r[j]);
      translated.push_back(1);
    }
  }
  // MoorDyn v2.7.1 counts 6 DOFs for a coupled-pinned body but reads 3 of them (its
  // position): the arrays are as long as it counts, the rest never read.
  if (x0.size() > ndof) {
    std::fprintf(stderr, "moordyn_driver: found %zu coupled DOFs, MoorDyn reports %u\n", x0.size(), ndof);
    return 1;
  }
  while (x0.size() < ndof) x0.push_back(0.0), translated.push_back(0);

  std::vector<double> x(x0), xd(ndof, 0.0), f(ndof, 0.0);
  auto kinematics = [&](double t) {
    double off[3], vel[3];
    motion.at(t, off, vel);
    for (std::size_t j = 0, k = 0; j < ndof; ++j) {
      // Translated entries come in x, y, z triples.
      if (translated[j]) {
        x[j] = x0[j] + off[k % 3];
        xd[j] = vel[k % 3];
        ++k;
      } else {
        x[j] = x0[j];
        xd[j] = 0.0;
      }
    }
  };
  // The initial solve sees the coupled objects at rest at their t = 0 pose (MoorDyn moves a
  // coupled object by its velocity during that solve, so the velocity must be zero here), as
  // moorfarm's static solve does; the motion starts with the first step.
  kinematics(0.0);
  std::vector<double> at_rest(ndof, 0.0);
  if ((initial_solve ? MoorDyn_Init : MoorDyn_Init_NoIC)(md, x.data(), at_rest.data()) != MOORDYN_SUCCESS) return 1;

  std::FILE* out = std::fopen(out_path, "w");
  if (!out) {
    std::fprintf(stderr, "moordyn_driver: cannot write %s\n", out_path);
    return 1;
  }
  unsigned int n_lines = 0, n_points = 0, n_bodies = 0, n_rods = 0;
  MoorDyn_GetNumberLines(md, &n_lines);
  MoorDyn_GetNumberRods(md, &n_rods);
  MoorDyn_GetNumberPoints(md, &n_points);
  MoorDyn_GetNumberBodies(md, &n_bodies);
  std::fprintf(out, "Time");
  for (unsigned int i = 1; i <= n_lines; ++i) std::fprintf(out, " FAIRTEN%u ANCHTEN%u", i, i);
  for (unsigned int i = 1; i <= n_points; ++i) std::fprintf(out, " POINT%uPX POINT%uPY POINT%uPZ", i, i, i);
  for (unsigned int i = 1; i <= n_bodies; ++i)
    std::fprintf(out, " BODY%uPX BODY%uPY BODY%uPZ BODY%uRX BODY%uRY BODY%uRZ", i, i, i, i, i, i);
  for (unsigned int i = 1; i <= n_rods; ++i)
    for (const char* end : {"A", "B"}) std::fprintf(out, " ROD%uN%sPX ROD%uN%sPY ROD%uN%sPZ", i, end, i, end, i, end);
  std::fprintf(out, "\n");
  auto row = [&](double t) {
    std::fprintf(out, "%.10g", t);
    for (unsigned int i = 1; i <= n_lines; ++i) {
      MoorDynLine l = MoorDyn_GetLine(md, i);
      unsigned int segs = 0;
      MoorDyn_GetLineN(l, &segs);
      double tb[3], ta[3];
      MoorDyn_GetLineNodeTen(l, segs, tb);
      MoorDyn_GetLineNodeTen(l, 0, ta);
      std::fprintf(out, " %.12g %.12g", std::sqrt(tb[0] * tb[0] + tb[1] * tb[1] + tb[2] * tb[2]),
                   std::sqrt(ta[0] * ta[0] + ta[1] * ta[1] + ta[2] * ta[2]));
    }
    for (unsigned int i = 1; i <= n_points; ++i) {
      double r[3];
      MoorDyn_GetPointPos(MoorDyn_GetPoint(md, i), r);
      std::fprintf(out, " %.12g %.12g %.12g", r[0], r[1], r[2]);
    }
    for (unsigned int i = 1; i <= n_bodies; ++i) {
      double r[6], rd[6];
      MoorDyn_GetBodyState(MoorDyn_GetBody(md, i), r, rd);
      std::fprintf(out, " %.12g %.12g %.12g %.12g %.12g %.12g", r[0], r[1], r[2], r[3] * 180.0 / M_PI,
                   r[4] * 180.0 / M_PI, r[5] * 180.0 / M_PI);
    }
    for (unsigned int i = 1; i <= n_rods; ++i) {
      MoorDynRod rod = MoorDyn_GetRod(md, i);
      unsigned int segs = 0;
      MoorDyn_GetRodN(rod, &segs);
      for (unsigned int node : {0u, segs}) {
        double r[3];
        MoorDyn_GetRodNodePos(rod, node, r);
        std::fprintf(out, " %.12g %.12g %.12g", r[0], r[1], r[2]);
      }
    }
    std::fprintf(out, "\n");
  };
  row(0.0);

  double t = 0.0;
  const long steps = std::lround(duration / dtc), rows_every = std::max(1L, std::lround(every / dtc));
  const auto start = std::chrono::steady_clock::now();  // the time stepping only, as moorfarm reports it
  for (long s = 0; s < steps; ++s) {
    const double t_next = (s + 1) * dtc;
    kinematics(s * dtc);
    double dt = t_next - t;
    if (MoorDyn_Step(md, x.data(), xd.data(), f.data(), &t, &dt) != MOORDYN_SUCCESS) return 1;
    if ((s + 1) % rows_every == 0) row(t);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "moordyn_driver: %ld coupling steps of %g s in %.6g s\n", steps, dtc, wall);
  std::fclose(out);
  return MoorDyn_Close(md) == MOORDYN_SUCCESS ? 0 : 1;
}
