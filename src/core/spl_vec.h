/*
** spl_vec.h -- the vector helpers the core shares: dot products, norms,
** cross products, for d coordinates or for 3. Static inline, header only
** (no object, so any layer may include it). Each spells its sums in one
** fixed order, left to right from coordinate 1, and the callers rely on
** that order: results are the same to the bit wherever they are used.
** Not installed.
*/
#ifndef SPL_VEC_H
#define SPL_VEC_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include <math.h>
#include <stddef.h>

/* a . b for d coordinates, summed from 0.0 (so a sum of zeros is +0). */
static inline double spl__dot (const double *a, const double *b, size_t d) {
  double s = 0.0;
  size_t j;
  for (j = 0; j < d; j++) s += a[j] * b[j];
  return s;
}

/* |v - w| for vectors of dimension d, without overflow or underflow in the
** squares: the plain sum where it is safe, else scaled by the largest
** component. */
static inline double spl__norm (const double *v, const double *w, size_t d) {
  double ss = 0.0, m = 0.0, r = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    const double x = v[j] - w[j];
    ss += x * x;
  }
  if (ss > 1e-280 && ss < 1e280)
    return sqrt(ss);  /* the common case: no overflow, no underflow */
  /* scale by the largest component so the squares stay representable */
  for (j = 0; j < d; j++) {
    const double x = fabs(v[j] - w[j]);
    if (x > m) m = x;
  }
  if (m == 0.0 || !isfinite(m)) return m;
  for (j = 0; j < d; j++) {
    const double x = (v[j] - w[j]) / m;
    r += x * x;
  }
  return m * sqrt(r);
}

/* a x b in 2-D, a number: a_1 b_2 - a_2 b_1. */
static inline double spl__cross2 (const double *a, const double *b) {
  return a[0] * b[1] - a[1] * b[0];
}

/* a . b in 3-D, without the leading 0.0 of spl__dot (a sum of -0s stays
** -0, which atan2 tells apart). */
static inline double spl__dot3 (const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* a x b into c (c may be a or b). */
static inline void spl__cross3 (const double *a, const double *b,
                                double *c) {
  const double c0 = a[1] * b[2] - a[2] * b[1];
  const double c1 = a[2] * b[0] - a[0] * b[2];
  const double c2 = a[0] * b[1] - a[1] * b[0];
  c[0] = c0; c[1] = c1; c[2] = c2;
}

/* y + a x into r (r may be y). */
static inline void spl__axpy3 (const double *y, double a, const double *x,
                               double *r) {
  r[0] = y[0] + a * x[0];
  r[1] = y[1] + a * x[1];
  r[2] = y[2] + a * x[2];
}

/* a / |a| into r, scaled first so that no square overflows or
** underflows; returns |a|, 0 (r untouched) when a is zero or not
** finite. */
static inline double spl__unit3 (const double *a, double *r) {
  const double m = fmax(fabs(a[0]), fmax(fabs(a[1]), fabs(a[2])));
  double b[3], n;
  if (!(m > 0.0) || !(m < INFINITY)) return 0.0;
  b[0] = a[0] / m; b[1] = a[1] / m; b[2] = a[2] / m;
  n = sqrt(spl__dot3(b, b));
  r[0] = b[0] / n; r[1] = b[1] / n; r[2] = b[2] / n;
  return n * m;
}

#endif
