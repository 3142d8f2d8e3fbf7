/*
** spl_detmath.c -- sine, cosine and arc tangents in the core's own fixed
** order of operations (spl_detmath.h), so that closed and rolled frames
** are the same bits on every target.
**
** The method is the classic one of Sun's fdlibm (1993), whose published
** minimax coefficients these are: Cody-Waite reduction by pi/2 in three
** parts, each a short head times an integer n < 2^20 (exact) and a tail,
** then odd and even polynomials in r^2 on [-pi/4, pi/4] that carry the
** reduced argument's tail; the arc tangent reduced to |x| < 7/16 by
** atan x = atan c + atan((x - c) / (1 + c x)) at c = 1/2, 1, 3/2 or inf,
** then one odd polynomial evaluated in two interleaved halves. Every
** comparison is on doubles, every exponent from frexp (exact), so no
** bit of the result depends on the CPU, the compiler or the libm.
*/
#include <math.h>

#include "spl_detmath.h"

/* 2/pi, and pi/2 = PIO2_1 + PIO2_1T = PIO2_1 + PIO2_2 + PIO2_2T = ...:
** each head has 33 bits, so n * head is exact for |n| < 2^20. */
#define INVPIO2 6.36619772367581382433e-01
#define PIO2_1  1.57079632673412561417e+00
#define PIO2_1T 6.07710050650619224932e-11
#define PIO2_2  6.07710050630396597660e-11
#define PIO2_2T 2.02226624879595063154e-21
#define PIO2_3  2.02226624871116645580e-21
#define PIO2_3T 8.47842766036889956997e-32
#define PIO4    7.85398163397448278999e-01
#define REDUCE_MAX 1647099.3291652855  /* 2^20 pi/2: n fits 20 bits */
#define TWOPI   6.28318530717958623200e+00
#define PI_HI   3.14159265358979311600e+00
#define PI_LO   1.22464679914735317720e-16
#define PIO2_HI 1.57079632679489655800e+00
#define PIO2_LO 6.12323399573676603587e-17
#define ROUNDER 6755399441055744.0     /* 1.5 * 2^52: x + it - it rounds x */


static int exponent_of (double x) {
  int e;
  (void)frexp(x, &e);
  return e;
}


/* sin(x + y) for |x + y| <= pi/4, y the tail of x (or 0). */
static double kernel_sin (double x, double y) {
  static const double S[6] = {
    -1.66666666666666324348e-01, 8.33333333332248946124e-03,
    -1.98412698298579493134e-04, 2.75573137070700676789e-06,
    -2.50507602534068634195e-08, 1.58969099521155010221e-10
  };
  const double z = x * x, v = z * x;
  const double r = S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])));
  if (y == 0.0) return x + v * (S[0] + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * S[0]);
}


/* cos(x + y) for |x + y| <= pi/4. 1 - z/2 is formed apart and its
** rounding error added back, so that the result keeps its last bit. */
static double kernel_cos (double x, double y) {
  static const double C[6] = {
    4.16666666666666019037e-02, -1.38888888888741095749e-03,
    2.48015872894767294178e-05, -2.75573143513906633035e-07,
    2.08757232129817482790e-09, -1.13596475577881948265e-11
  };
  const double z = x * x;
  const double r =
    z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}


/* One step of the reduction: r - n (head + tail) as a new head r and
** tail w, the head's lost bits kept. */
static void reduce_step (double n, double head, double tail, double *r,
                         double *w) {
  const double t = *r, p = n * head;
  *r = t - p;
  *w = n * tail - ((t - *r) - p);
}


/* a = n pi/2 + (y0 + y1), |y0 + y1| <= pi/4 (about); returns n mod 4. A
** second and third step only where the first cancelled many bits (a
** close to a multiple of pi/2). */
static int reduce (double a, double *y0, double *y1) {
  const double n = (a * INVPIO2 + ROUNDER) - ROUNDER;
  const int ea = exponent_of(a);
  double r = a - n * PIO2_1, w = n * PIO2_1T;
  long q;
  *y0 = r - w;
  if (ea - exponent_of(*y0) > 16) {
    reduce_step(n, PIO2_2, PIO2_2T, &r, &w);
    *y0 = r - w;
    if (ea - exponent_of(*y0) > 49) {
      reduce_step(n, PIO2_3, PIO2_3T, &r, &w);
      *y0 = r - w;
    }
  }
  *y1 = (r - *y0) - w;
  q = (long)n % 4;
  return (int)(q < 0 ? q + 4 : q);
}


/* sin a (sine = 1) or cos a (0). */
static double sin_or_cos (double a, int sine) {
  double y0, y1;
  int q;
  if (!isfinite(a)) return a - a;  /* NaN */
  /* below 2^-27 sin a rounds to a (-0 stays -0), cos a to 1 */
  if (fabs(a) < 0x1p-27) return sine ? a : 1.0;
  if (fabs(a) <= PIO4) return sine ? kernel_sin(a, 0.0) : kernel_cos(a, 0.0);
  if (fabs(a) >= REDUCE_MAX) a = fmod(a, TWOPI);  /* exact, if coarse */
  q = reduce(a, &y0, &y1) + (sine ? 0 : 1);  /* cos a = sin(a + pi/2) */
  switch (q & 3) {
    case 0: return kernel_sin(y0, y1);
    case 1: return kernel_cos(y0, y1);
    case 2: return -kernel_sin(y0, y1);
    default: return -kernel_cos(y0, y1);
  }
}


double spl__sin (double a) { return sin_or_cos(a, 1); }
double spl__cos (double a) { return sin_or_cos(a, 0); }


/* atan x for x >= 0 (finite or inf). */
static double atan_pos (double x) {
  static const double hi[4] = {
    4.63647609000806093515e-01, 7.85398163397448278999e-01,
    9.82793723247329054082e-01, 1.57079632679489655800e+00
  };
  static const double lo[4] = {
    2.26987774529616870924e-17, 3.06161699786838301793e-17,
    1.39033110312309984516e-17, 6.12323399573676603587e-17
  };
  static const double A[11] = {
    3.33333333333329318027e-01, -1.99999999998764832476e-01,
    1.42857142725034663711e-01, -1.11111104054623557880e-01,
    9.09088713343650656196e-02, -7.69187620504482999495e-02,
    6.66107313738753120669e-02, -5.83357013379057348645e-02,
    4.97687799461593236017e-02, -3.65315727442169155270e-02,
    1.62858201153657823623e-02
  };
  double z, w, s1, s2;
  int id;
  if (x >= 0x1p66) return hi[3] + lo[3];
  if (x < 0.4375) id = -1;
  else if (x < 0.6875) id = 0, x = (2.0 * x - 1.0) / (2.0 + x);
  else if (x < 1.1875) id = 1, x = (x - 1.0) / (x + 1.0);
  else if (x < 2.4375) id = 2, x = (x - 1.5) / (1.0 + 1.5 * x);
  else id = 3, x = -1.0 / x;
  z = x * x;
  w = z * z;
  s1 = z * (A[0] + w * (A[2] + w * (A[4] + w * (A[6] + w * (A[8]
                                                   + w * A[10])))));
  s2 = w * (A[1] + w * (A[3] + w * (A[5] + w * (A[7] + w * A[9]))));
  if (id < 0) return x - x * (s1 + s2);
  return hi[id] - ((x * (s1 + s2) - lo[id]) - x);
}


double spl__atan2 (double y, double x) {
  const double ay = fabs(y), ax = fabs(x);
  double z;
  if (isnan(x) || isnan(y)) return x + y;
  if (y == 0.0) return signbit(x) ? copysign(PI_HI, y) : y;
  if (x == 0.0 || (isinf(y) && !isinf(x))) return copysign(PIO2_HI, y);
  if (isinf(x))
    z = isinf(y) ? (x > 0.0 ? 0.5 * PIO2_HI : 1.5 * PIO2_HI)
                 : (x > 0.0 ? 0.0 : PI_HI);
  else {
    const int k = exponent_of(ay) - exponent_of(ax);
    if (k > 60) z = PIO2_HI + 0.5 * PIO2_LO;  /* |y / x| > 2^60 */
    else if (x < 0.0 && k < -60) z = 0.0;     /* |y| / |x| < 2^-60 */
    else z = atan_pos(ay / ax);
    if (x < 0.0) z = PI_HI - (z - PI_LO);
  }
  return y < 0.0 ? -z : z;
}


/* acos c = 2 atan(sqrt((1 - c) / (1 + c))), both roots formed apart so
** that nothing cancels near c = 1 or -1 (sqrt is correctly rounded
** everywhere, IEEE 754 requires it). */
double spl__acos (double c) {
  if (!(c >= -1.0 && c <= 1.0)) return NAN;
  return 2.0 * spl__atan2(sqrt(1.0 - c), sqrt(1.0 + c));
}
