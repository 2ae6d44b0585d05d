/* moorfarm's C interface for coupled codes (see app/Coupling.hpp for the meaning of each call).
 * Every function returns 0 on success and non-zero on error; moorfarm_last_error() then says why.
 * Poses and loads are 6 doubles per platform, in the order moorfarm_platform_name gives. */
#ifndef MOORFARM_C_H
#define MOORFARM_C_H
#ifdef __cplusplus
extern "C" {
#endif

typedef struct moorfarm_coupling moorfarm_coupling;

/* Read a farm file; NULL on error. */
moorfarm_coupling* moorfarm_create(const char* farm_file);
void moorfarm_destroy(moorfarm_coupling* c);
int moorfarm_platform_count(const moorfarm_coupling* c);
const char* moorfarm_platform_name(const moorfarm_coupling* c, int k);
/* poses: surge, sway, heave [m], roll, pitch, yaw [rad] per platform, from its placement. */
int moorfarm_init(moorfarm_coupling* c, const double* poses);
int moorfarm_step(moorfarm_coupling* c, const double* poses, double dt);
/* loads: force [N] and moment about the platform's reference point [N m] per platform. */
int moorfarm_loads(const moorfarm_coupling* c, double* loads);
double moorfarm_time(const moorfarm_coupling* c);
const char* moorfarm_last_error(void);

#ifdef __cplusplus
}
#endif
#endif
