/* A coupled code in miniature: it moves the OC4 platform in surge and reads the mooring loads.
 *   build/src/moorfarm_coupling_example farm/oc4_semi.yaml
 * Prints time, surge and the mooring's surge force every 10 s of a 120 s run. */
#include <math.h>
#include <stdio.h>

#include <moorfarm/moorfarm_c.h>

int main(int argc, char** argv) {
  const char* farm = argc > 1 ? argv[1] : "farm/oc4_semi.yaml";
  moorfarm_coupling* c = moorfarm_create(farm);
  if (!c) {
    fprintf(stderr, "moorfarm_create: %s\n", moorfarm_last_error());
    return 2;
  }
  const int n = moorfarm_platform_count(c);
  double pose[6 * 16] = {0}, loads[6 * 16];
  if (n > 16 || moorfarm_init(c, pose) != 0) {
    fprintf(stderr, "moorfarm_init: %s\n", n > 16 ? "more than 16 platforms" : moorfarm_last_error());
    return 2;
  }
  const double dt = 0.1, pi = 3.14159265358979323846;
  printf("# platform %s\n# t [s]  surge [m]  Fx [N]\n", moorfarm_platform_name(c, 0));
  for (int i = 1; i <= 1200; ++i) {
    for (int k = 0; k < n; ++k) pose[6 * k] = 4.0 * sin(2.0 * pi * i * dt / 60.0);
    if (moorfarm_step(c, pose, dt) != 0 || moorfarm_loads(c, loads) != 0) {
      fprintf(stderr, "moorfarm: %s\n", moorfarm_last_error());
      return 3;
    }
    if (i % 100 == 0) printf("%6.1f %9.4f %12.1f\n", moorfarm_time(c), pose[0], loads[0]);
  }
  moorfarm_destroy(c);
  return 0;
}
