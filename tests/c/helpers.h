/*
** helpers.h -- shared bits of the cmocka suite. cmocka 1.1.5 (Debian) has
** no assert_double_equal, so assert_near is ours: |a - b| <= tol (1 + |b|).
*/
#ifndef TEST_HELPERS_H
#define TEST_HELPERS_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "spline.h"

#define assert_near(a, b, tol) do { \
    const double a_ = (a), b_ = (b); \
    if (!(fabs(a_ - b_) <= (tol) * (1.0 + fabs(b_)))) { \
      print_error("%s = %.17g, expected %.17g (tol %g) at %s:%d\n", #a, \
                  a_, b_, (double)(tol), __FILE__, __LINE__); \
      fail(); \
    } \
  } while (0)

/* Expect a failing call: its code, and a message containing `part`. */
#define assert_fails(call, st, want, part) do { \
    const spl_code rc_ = (call); \
    if (rc_ != (want)) \
      print_error("got code %d (%s), expected %d; message: %s\n", (int)rc_, \
                  spl_strerror(rc_), (int)(want), (st).message); \
    assert_int_equal(rc_, (want)); \
    assert_int_equal((st).code, (want)); \
    if (strstr((st).message, (part)) == NULL) { \
      print_error("message \"%s\" lacks \"%s\"\n", (st).message, (part)); \
      fail(); \
    } \
  } while (0)

/* Fit or fail the test. */
static inline spl_spline *fit_ok (const double *p, size_t n, size_t d,
                                  const spl_fit_opts *o) {
  spl_spline *s = NULL;
  spl_status st;
  const spl_code rc = spl_fit(p, n, d, o, NULL, NULL, &s, &st);
  if (rc != SPL_OK) {
    print_error("fit failed: %s\n", st.message);
    fail();
  }
  return s;
}

/* Evaluate or fail the test; returns out for chaining. */
static inline double *eval_ok (const spl_spline *s, double t, int order,
                               double *out) {
  spl_status st;
  if (spl_eval(s, t, order, out, NULL, &st) != SPL_OK) {
    print_error("eval failed: %s\n", st.message);
    fail();
  }
  return out;
}

/* One segment's order-th derivative at tau straight from B1..B4, for
** checking joints without going through the lookup. */
static inline double seg_at (const spl_spline *s, size_t k, size_t j,
                             double tau, int order) {
  const size_t d = spl_dim(s);
  double B[4 * 8];  /* the tests use d <= 8 */
  double b1, b2, b3, b4;
  if (d > 8 || spl_coeffs(s, k, B) != SPL_OK) fail();
  b1 = B[j]; b2 = B[d + j]; b3 = B[2 * d + j]; b4 = B[3 * d + j];
  switch (order) {
    case 0: return b1 + tau * (b2 + tau * (b3 + tau * b4));
    case 1: return b2 + tau * (2 * b3 + 3 * tau * b4);
    case 2: return 2 * b3 + 6 * tau * b4;
    default: return 6 * b4;
  }
}

/* Deterministic pseudo-random numbers in [0, 1) (a 64-bit LCG). */
static inline double lcg_unit (unsigned long *x) {
  *x = *x * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*x >> 11) / 9007199254740992.0;
}

/* The segment of t by plain binary search over the n knots T (the
** definition: T_k <= t < T_k+1, the last segment from T_n on), for
** checking the fast lookups. */
static inline size_t reference_segment (const double *T, size_t n,
                                        double t) {
  size_t lo = 0, hi = n - 1;
  if (t >= T[n - 1]) return n - 2;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (T[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

#endif
