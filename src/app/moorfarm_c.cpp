// The C interface: thin wrappers that turn exceptions into return codes and a message.
#include <moorfarm/moorfarm_c.h>

#include <mpi.h>

#include <exception>
#include <string>

#include "app/Coupling.hpp"
#include "core/BuildInfo.hpp"

struct moorfarm_coupling {
  moorfarm::app::Coupling impl;
};

namespace {
thread_local std::string last_error;

template <class F>
int guarded(F&& f) {
  try {
    f();
    return 0;
  } catch (const std::exception& e) {
    last_error = e.what();
    return 1;
  }
}
}  // namespace

extern "C" {

int moorfarm_version(void) { return moorfarm::core::versionNumber(); }

const char* moorfarm_version_string(void) {
  static const std::string text = moorfarm::core::versionText();
  return text.c_str();
}

moorfarm_coupling* moorfarm_create(const char* farm_file) {
  moorfarm_coupling* c = nullptr;
  if (guarded([&] { c = new moorfarm_coupling{moorfarm::app::Coupling(farm_file)}; }) != 0) return nullptr;
  return c;
}

moorfarm_coupling* moorfarm_create_on(const char* farm_file, int fortran_comm) {
  moorfarm_coupling* c = nullptr;
  int up = 0;
  MPI_Initialized(&up);
  if (!up) {
    last_error = "moorfarm_create_on: MPI is not initialised; call MPI_Init first (or use moorfarm_create on one process)";
    return nullptr;
  }
  const MPI_Comm comm = MPI_Comm_f2c(fortran_comm);
  if (guarded([&] { c = new moorfarm_coupling{moorfarm::app::Coupling(farm_file, {}, comm)}; }) != 0) return nullptr;
  return c;
}

void moorfarm_destroy(moorfarm_coupling* c) { delete c; }

int moorfarm_platform_count(const moorfarm_coupling* c) { return c->impl.platforms(); }

const char* moorfarm_platform_name(const moorfarm_coupling* c, int k) {
  return c->impl.platformName(k).c_str();
}

int moorfarm_init(moorfarm_coupling* c, const double* poses) {
  return guarded([&] { c->impl.init(poses); });
}

int moorfarm_step(moorfarm_coupling* c, const double* poses, double dt) {
  return guarded([&] { c->impl.step(poses, dt); });
}

int moorfarm_loads(const moorfarm_coupling* c, double* loads) {
  return guarded([&] { c->impl.loads(loads); });
}

int moorfarm_save(moorfarm_coupling* c) {
  return guarded([&] { c->impl.save(); });
}

int moorfarm_restore(moorfarm_coupling* c) {
  return guarded([&] { c->impl.restore(); });
}

double moorfarm_time(const moorfarm_coupling* c) { return c->impl.time(); }

const char* moorfarm_last_error(void) { return last_error.c_str(); }
}
