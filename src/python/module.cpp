// moorfarm._core: the engine for Python (pybind11). The package's moorfarm/__init__.py wraps
// it; what each function does is documented there. Errors become moorfarm.InputError (a
// ValueError: bad input, with file, line and key) and moorfarm.NumericalError (a
// RuntimeError: a solve that failed); the GIL is released while the engine runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mpi.h>

#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/Commands.hpp"
#include "app/Coupling.hpp"
#include "app/FarmRun.hpp"
#include "core/BuildInfo.hpp"
#include "core/Error.hpp"
#include "io/FarmReader.hpp"

namespace py = pybind11;
using namespace moorfarm;

namespace {

/// MPI for the engine: initialised here unless the host (mpi4py, a coupled code) did; then
/// finalised at exit by the package (finalize()), and only if it was ours.
bool g_mpi_ours = false;

void ensureMpi() {
  int up = 0;
  MPI_Initialized(&up);
  if (up) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  g_mpi_ours = true;
}

void finalize() {
  int up = 0, down = 0;
  MPI_Initialized(&up);
  MPI_Finalized(&down);
  if (g_mpi_ours && up && !down) MPI_Finalize();
}

using Poses = py::array_t<double, py::array::c_style | py::array::forcecast>;

const double* posesOf(const Poses& poses, int platforms) {
  if (poses.size() != 6 * platforms)
    throw py::value_error("moorfarm: " + std::to_string(poses.size()) + " pose values for " + std::to_string(platforms) +
                          " platforms; give an array of shape (" + std::to_string(platforms) + ", 6)");
  return poses.data();
}

/// End tensions of every line of a system just evaluated: names and an (L, 2) array [N].
py::dict lineTensions(const system::System& sys) {
  const int n = sys.reportedLines();
  py::array_t<double> tension({n, 2});
  auto t = tension.mutable_unchecked<2>();
  std::vector<std::string> names;
  for (int r = 0; r < n; ++r) {
    names.push_back(sys.reportedName(r));
    t(r, 0) = sys.reportedTension(r, false);
    t(r, 1) = sys.reportedTension(r, true);
  }
  py::dict d;
  d["lines"] = names;
  d["tension"] = tension;
  return d;
}

py::dict run(const std::string& farm, const std::string& output, const std::vector<std::string>& overrides,
             bool statics_only, bool force) {
  ensureMpi();
  app::RunOptions o;
  o.farm = farm;
  o.output = output;
  o.overrides = overrides;
  o.statics_only = statics_only;
  o.force = force;
  std::ostringstream log;
  app::RunSummary s;
  {
    py::gil_scoped_release free;
    s = app::runFarm(o, MPI_COMM_SELF, log);
  }
  py::dict d;
  d["output"] = output;
  d["log"] = log.str();
  d["statics_iterations"] = s.statics.iterations;
  d["statics_residual"] = s.statics.residual;
  d["dt"] = s.dt;
  d["dt_estimate"] = s.dt_estimate;
  d["steps"] = s.steps;
  d["wall_statics"] = s.wall_statics;
  d["wall_dynamics"] = s.wall_dynamics;
  return d;
}

py::dict statics(const std::string& farm, const std::vector<std::string>& overrides, bool force) {
  ensureMpi();
  system::FarmSpec spec = io::readFarm(farm, overrides);
  std::unique_ptr<app::FarmRun> fr;
  solve::StaticsResult r;
  {
    py::gil_scoped_release free;  // the engine's work; Python's objects are built after it
    fr = std::make_unique<app::FarmRun>(spec, MPI_COMM_SELF, force);
    VecX x = fr->system().initialState();
    r = fr->statics(x, nullptr);
    VecX dx(x.size());
    fr->system().rhs(0.0, x, dx);  // the scratch (tensions, poses) at the equilibrium
  }
  const system::System& sys = fr->system();
  py::dict d = lineTensions(sys);
  const auto& bodies = sys.bodies();
  py::array_t<double> pose({static_cast<int>(bodies.size()), 6});
  auto p = pose.mutable_unchecked<2>();
  std::vector<std::string> names;
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    names.push_back(bodies[b].name);
    const model::Pose& q = sys.bodyPose(b);
    const Vec3 rpy = q.rollPitchYaw();
    for (int i = 0; i < 3; ++i) p(b, i) = q.position[i], p(b, 3 + i) = rpy[i];
  }
  d["bodies"] = names;
  d["body_pose"] = pose;
  d["iterations"] = r.iterations;
  d["residual"] = r.residual;
  d["converged"] = r.converged;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "moorfarm's engine (the package moorfarm wraps it)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const NumericalError& e) {
      numerical_error(e.what());
    }
  });
  m.def("version", &core::versionText);
  m.def("build", &core::buildLine);
  m.def("finalize", &finalize);
  m.def("run", &run, py::arg("farm"), py::arg("output"), py::arg("overrides"), py::arg("statics_only"),
        py::arg("force"));
  m.def("statics", &statics, py::arg("farm"), py::arg("overrides"), py::arg("force"));

  py::class_<app::Coupling>(m, "Coupling")
      .def(py::init([](const std::string& farm, const std::vector<std::string>& overrides, const py::object& comm) {
             ensureMpi();
             if (comm.is_none()) return new app::Coupling(farm, overrides);
             // An mpi4py communicator (its Fortran handle, py2f()) or the handle itself.
             const int handle = py::hasattr(comm, "py2f") ? comm.attr("py2f")().cast<int>() : comm.cast<int>();
             const MPI_Comm c = MPI_Comm_f2c(handle);
             py::gil_scoped_release free;
             return new app::Coupling(farm, overrides, c);
           }),
           py::arg("farm"), py::arg("overrides"), py::arg("comm") = py::none())
      .def_property_readonly("platforms",
                             [](const app::Coupling& c) {
                               std::vector<std::string> names;
                               for (int k = 0; k < c.platforms(); ++k) names.push_back(c.platformName(k));
                               return names;
                             })
      .def("init", [](app::Coupling& c, const Poses& poses) { c.init(posesOf(poses, c.platforms())); })
      .def("step",
           [](app::Coupling& c, const Poses& poses, double dt) {
             const double* q = posesOf(poses, c.platforms());
             py::gil_scoped_release free;
             c.step(q, dt);
           })
      .def("loads",
           [](const app::Coupling& c) {
             py::array_t<double> out({c.platforms(), 6});
             c.loads(out.mutable_data());
             return out;
           })
      .def("save", &app::Coupling::save)
      .def("restore", &app::Coupling::restore)
      .def("line_tensions", [](const app::Coupling& c) { return lineTensions(c.system()); })
      .def_property_readonly("time", &app::Coupling::time);
}
