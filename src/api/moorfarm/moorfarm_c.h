/* moorfarm's C interface for coupled codes (the meaning of each call: src/app/Coupling.hpp in
 * moorfarm's sources; the C++ wrapper over it: moorfarm/moorfarm.hpp). Installed with the
 * shared library libmoorfarm: find_package(moorfarm) and target moorfarm::moorfarm, or
 * pkg-config moorfarm.
 * Every function returns 0 on success and non-zero on error; moorfarm_last_error() then says why.
 * Poses and loads are 6 doubles per platform, in the order moorfarm_platform_name gives. */
#ifndef MOORFARM_C_H
#define MOORFARM_C_H
#if defined(__GNUC__)
#define MOORFARM_API __attribute__((visibility("default")))
#else
#define MOORFARM_API
#endif
#ifdef __cplusplus
extern "C" {
#endif

/* The library's version, MAJOR * 10000 + MINOR * 100 + PATCH, and as text with the commit it
 * was built from ("0.1.0 (commit 0123456789ab)"). */
MOORFARM_API int moorfarm_version(void);
MOORFARM_API const char* moorfarm_version_string(void);

typedef struct moorfarm_coupling moorfarm_coupling;

/* Read a farm file; NULL on error. One process, no MPI (nothing needs MPI_Init). */
MOORFARM_API moorfarm_coupling* moorfarm_create(const char* farm_file);
/* The same across the ranks of a communicator, given as its Fortran handle (MPI_Comm_c2f(comm)
 * in C; a Fortran communicator as it is), so that this header needs no mpi.h: collective, MPI
 * initialised by the host. The farm is split by mooring cluster over the ranks as `mpirun
 * moorfarm run` splits it; every rank then makes every call below with the same arguments, and
 * every rank gets every platform's loads, identical to the bit to a one-process coupling. */
MOORFARM_API moorfarm_coupling* moorfarm_create_on(const char* farm_file, int fortran_comm);
MOORFARM_API void moorfarm_destroy(moorfarm_coupling* c);
MOORFARM_API int moorfarm_platform_count(const moorfarm_coupling* c);
MOORFARM_API const char* moorfarm_platform_name(const moorfarm_coupling* c, int k);
/* poses: surge, sway, heave [m], roll, pitch, yaw [rad] per platform, from its placement; the
 * platform turned by R = Rz(yaw) Ry(pitch) Rx(roll): roll about the fixed x (the bow), then
 * pitch about the fixed y, then yaw about z (MoorDyn composes its angles as Rx Ry Rz, which is
 * the same for one angle at a time). */
MOORFARM_API int moorfarm_init(moorfarm_coupling* c, const double* poses);
MOORFARM_API int moorfarm_step(moorfarm_coupling* c, const double* poses, double dt);
/* loads: force [N] and moment about the platform's reference point [N m] per platform. */
MOORFARM_API int moorfarm_loads(const moorfarm_coupling* c, double* loads);
MOORFARM_API double moorfarm_time(const moorfarm_coupling* c);
/* Keep the state (lines, bodies, time, poses, a multistep scheme's history) and return to it,
 * for hosts that step an interval again (predictor-corrector, implicit coupling): after
 * moorfarm_restore the steps are those of a run that never left the saved state, to the bit.
 * One saved state per handle; moorfarm_restore fails without one or when a line failed since. */
MOORFARM_API int moorfarm_save(moorfarm_coupling* c);
MOORFARM_API int moorfarm_restore(moorfarm_coupling* c);
MOORFARM_API const char* moorfarm_last_error(void);

#ifdef __cplusplus
}
#endif
#endif
