/*
** test_detmath.c -- the core's own sine, cosine and arc tangents
** (spl_detmath.h) against libm's long double functions (some 11 bits more
** precise than a double: the truth here), over a million arguments
** each: sin and cos within 1 ulp, atan2 within 2, acos within 3 (it is
** two roots and an atan2); C99's values at zeros, infinities and NaN.
*/
#include <stdint.h>

#include "helpers.h"
#include "spl_detmath.h"

#define CASES 1000000


/* |got - want| in units of the last place of want rounded to double. */
static double ulps (double got, long double want) {
  const double w = fabs((double)want);
  const double ulp = w == 0.0 ? nextafter(0.0, 1.0)
                               : nextafter(w, INFINITY) - w;
  return (double)(fabsl((long double)got - want) / ulp);
}

/* A uniform double in [-w/2, w/2) from a 64-bit LCG. */
static double uniform (uint64_t *x, double w) {
  *x = *x * 6364136223846793005u + 1442695040888963407u;
  return ((double)(*x >> 11) / 9007199254740992.0 - 0.5) * w;
}


static void sine_and_cosine_within_an_ulp (void **state) {
  static const double widths[] = {2.0, 20.0, 2000.0, 2e6};
  double worst_s = 0.0, worst_c = 0.0;
  uint64_t x = 1;
  int i;
  (void)state;
  for (i = 0; i < CASES; i++) {
    const double a = uniform(&x, widths[i % 4]);
    const double es = ulps(spl__sin(a), sinl(a));
    const double ec = ulps(spl__cos(a), cosl(a));
    if (es > worst_s) worst_s = es;
    if (ec > worst_c) worst_c = ec;
  }
  /* near multiples of pi/2, where the reduction cancels most bits */
  for (i = 1; i < 20000; i++) {
    const double a = nextafter((double)i * 1.5707963267948966, 0.0);
    const double es = ulps(spl__sin(a), sinl(a));
    const double ec = ulps(spl__cos(a), cosl(a));
    if (es > worst_s) worst_s = es;
    if (ec > worst_c) worst_c = ec;
  }
  assert_true(worst_s < 1.0);
  assert_true(worst_c < 1.0);
  assert_true(spl__sin(0.0) == 0.0 && !signbit(spl__sin(0.0)));
  assert_true(spl__sin(-0.0) == 0.0 && signbit(spl__sin(-0.0)));
  assert_true(spl__cos(0.0) == 1.0);
  assert_true(isnan(spl__sin(INFINITY)) && isnan(spl__cos(-INFINITY)));
  assert_true(isnan(spl__sin(NAN)) && isnan(spl__cos(NAN)));
  /* beyond 2^20 pi/2: reduced over 2 pi first, still about right */
  assert_near(spl__sin(1e7), sin(1e7), 1e-9);
  assert_near(spl__cos(-3e9), cos(-3e9), 1e-6);
}


static void arc_tangents_within_two_ulps (void **state) {
  static const double widths[] = {10.0, 1e-3, 1e6, 1e-200};
  double worst = 0.0, worst_acos = 0.0;
  uint64_t x = 7;
  int i;
  (void)state;
  for (i = 0; i < CASES; i++) {
    const double y = uniform(&x, 10.0), xx = uniform(&x, widths[i % 4]);
    const double c = 2.0 * uniform(&x, 1.0);
    const double e = ulps(spl__atan2(y, xx), atan2l(y, xx));
    const double ea = ulps(spl__acos(c), acosl(c));
    if (e > worst) worst = e;
    if (ea > worst_acos) worst_acos = ea;
  }
  assert_true(worst < 2.0);
  assert_true(worst_acos < 3.0);
}


static void arc_tangents_at_the_edges (void **state) {
  const double pi = 3.14159265358979311600;
  (void)state;
  assert_true(spl__atan2(0.0, 1.0) == 0.0 && !signbit(spl__atan2(0.0, 1.0)));
  assert_true(spl__atan2(-0.0, 1.0) == 0.0 && signbit(spl__atan2(-0.0, 1.0)));
  assert_true(spl__atan2(0.0, -0.0) == pi && spl__atan2(-0.0, -1.0) == -pi);
  assert_true(spl__atan2(1.0, 0.0) == pi / 2);
  assert_true(spl__atan2(-1.0, -0.0) == -pi / 2);
  assert_true(spl__atan2(1.0, -INFINITY) == pi);
  assert_true(spl__atan2(-1.0, INFINITY) == 0.0);
  assert_true(spl__atan2(INFINITY, 1.0) == pi / 2);
  assert_near(spl__atan2(INFINITY, INFINITY), pi / 4, 1e-16);
  assert_near(spl__atan2(-INFINITY, -INFINITY), -3 * pi / 4, 1e-15);
  assert_near(spl__atan2(1e300, 1e-300), pi / 2, 1e-16);
  assert_true(spl__atan2(1e-300, -1e300) == pi);
  assert_true(isnan(spl__atan2(NAN, 1.0)) && isnan(spl__atan2(1.0, NAN)));
  assert_true(spl__acos(1.0) == 0.0 && spl__acos(-1.0) == pi);
  assert_near(spl__acos(0.0), pi / 2, 1e-16);
  assert_true(isnan(spl__acos(1.0000000000000002)) && isnan(spl__acos(NAN)));
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(sine_and_cosine_within_an_ulp),
    cmocka_unit_test(arc_tangents_within_two_ulps),
    cmocka_unit_test(arc_tangents_at_the_edges),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
