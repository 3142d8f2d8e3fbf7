/*
** spl_yx.c -- for 1-D splines y(x): every x where y(x) = y, and the
** integral over a range. Both work per segment in the normalised parameter
** (spl_segment.h): P(u) - y is a cubic whose roots in [0, 1] spl__poly_roots
** finds, and the integral of P over the segment is h times that of the
** cubic in u.
*/
#include <math.h>

#include "spl_poly.h"
#include "spl_segment.h"


static spl_code check_1d (const spl_spline *s, const char *what,
                          spl_status *st) {
  const spl_code rc = spl__check_solved(s, st);
  if (rc != SPL_OK) return rc;
  if (s->d != 1)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "%s needs a 1-D spline (got d = %zu)", what, s->d);
  return SPL_OK;
}


spl_code spl_roots (const spl_spline *s, double y, double *ts, size_t cap,
                    size_t *count, spl_status *st) {
  size_t k, m = 0;
  spl_code rc;
  if ((rc = check_1d(s, "roots", st)) != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK
      || (cap > 0
          && (rc = spl__need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK))
    return rc;
  if (!isfinite(y))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_QUERY, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, y), NULL,
                     "y is not finite (%g)", y);
  for (k = 0; k + 1 < s->n; k++) {
    const double *T = SPL__KNOTS(s), h = T[k + 1] - T[k];
    double C[4], u[5];
    int r, nr;
    spl__ucoeffs(s, k, C, NULL);
    C[0] -= y;
    if (C[0] == 0.0 && C[1] == 0.0 && C[2] == 0.0 && C[3] == 0.0) {
      u[0] = 0.0;  /* y on the whole segment: its start stands for it */
      nr = 1;
    }
    else nr = spl__poly_roots(C, 3, 0.0, 1.0, u);
    for (r = 0; r < nr; r++) {
      const double t = u[r] == 1.0 ? T[k + 1] : T[k] + u[r] * h;
      if (m > 0 && ts != NULL && m <= cap && ts[m - 1] == t) continue;
      if (m < cap && ts != NULL) ts[m] = t;
      m++;  /* counted beyond cap too, so the caller learns the size */
    }
  }
  *count = m;
  return SPL_OK;
}


/* The integral over segment k from u = a to u = b. */
static double piece (const spl_spline *s, size_t k, double a, double b) {
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  double C[4];
  spl__ucoeffs(s, k, C, NULL);
#define F(u) ((u) * (C[0] + (u) * (C[1] / 2 + (u) * (C[2] / 3 + (u) * C[3] / 4))))
  return h * (F(b) - F(a));
#undef F
}


spl_code spl_integral (const spl_spline *s, double t0, double t1, double *I,
                       spl_status *st) {
  double lo, hi, sign = 1.0, ua, ub, total;
  size_t ka, kb, k;
  spl_code rc;
  if ((rc = check_1d(s, "the integral", st)) != SPL_OK
      || (rc = spl__need(I, SPL_FIELD_OUTPUT, "I", st)) != SPL_OK)
    return rc;
  if ((rc = spl__check_range(s, t0, t1, st)) != SPL_OK) return rc;
  spl_domain(s, &lo, &hi);
  t0 = t0 < lo ? lo : t0 > hi ? hi : t0;  /* within rounding of an end */
  t1 = t1 < lo ? lo : t1 > hi ? hi : t1;
  if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; sign = -1.0; }
  spl_locate(s, t0, &ka, &ua, NULL, NULL);
  spl_locate(s, t1, &kb, &ub, NULL, NULL);
  ua /= SPL__KNOTS(s)[ka + 1] - SPL__KNOTS(s)[ka];
  ub /= SPL__KNOTS(s)[kb + 1] - SPL__KNOTS(s)[kb];
  if (s->wrap > 0 && t1 == hi) { kb = s->n - 2; ub = 1.0; }
  if (ka == kb) total = piece(s, ka, ua, ub);
  else {
    total = piece(s, ka, ua, 1.0);
    for (k = ka + 1; k < kb; k++) total += piece(s, k, 0.0, 1.0);
    total += piece(s, kb, 0.0, ub);
  }
  *I = sign * total;
  return SPL_OK;
}
