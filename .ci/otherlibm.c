/* Another libm's last bit, for trying the course on floats that differ from the reference build without
   rebuilding pybullet: sin, cos and sincos return one ulp toward zero (a stand-in for a platform whose libm
   rounds differently, e.g. macOS's). Both pybullet and Python call them. docs/platforms.md:
     cc -O2 -shared -fPIC -o /tmp/otherlibm.so .ci/otherlibm.c -ldl -lm
     LD_PRELOAD=/tmp/otherlibm.so quadlib reproduce --no-gif --out /tmp/out   # DIFFERENT, exit 0 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
static double (*real_sin)(double), (*real_cos)(double);
static void (*real_sincos)(double, double *, double *);
static double nudge(double r) { return r == 0.0 ? r : nextafter(r, 0.0); }
double sin(double x) { if (!real_sin) real_sin = dlsym(RTLD_NEXT, "sin"); return nudge(real_sin(x)); }
double cos(double x) { if (!real_cos) real_cos = dlsym(RTLD_NEXT, "cos"); return nudge(real_cos(x)); }
void sincos(double x, double *s, double *c) {
  if (!real_sincos) real_sincos = dlsym(RTLD_NEXT, "sincos");
  real_sincos(x, s, c); *s = nudge(*s); *c = nudge(*c);
}
