/*
** spl_energy.c -- the bending energy, the integral of |P''(t)|^2 dt, exact
** for the piecewise cubic.
**
** In a segment's u-form (spl_segment.h) P''(t) = W(u) / h^2 with
** W(u) = 2 C_3 + 6 C_4 u, linear in u, and dt = h du, so the piece from
** u = a to u = b is the integral of |W|^2 (a quadratic) over [a, b],
** divided by h^3. Simpson's rule is exact for it:
**     (b - a) / 6 (|W(a)|^2 + |W(a) + W(b)|^2 + |W(b)|^2),
** a sum of squares, so nothing cancels; a whole segment gives
** (4 |C_3|^2 + 12 C_3.C_4 + 12 |C_4|^2) / h^3. The squares are taken of
** W / max|W| and scaled back once, so coordinates near 1e300 or 1e-300
** neither overflow nor underflow in the sum.
*/
#include <math.h>

#include "spl_geometry.h"
#include "spl_segment.h"


/* W(a) and W(b) of coordinate j of segment k. */
static void second_at (const spl_spline *s, size_t k, size_t j, double a,
                       double b, double *wa, double *wb) {
  const size_t d = s->d;
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  double C[4];
  spl__ucoeffs1(SPL__POINTS(s)[k * d + j], SPL__POINTS(s)[(k + 1) * d + j],
                SPL__TOUT(s)[k * d + j], SPL__TIN(s)[(k + 1) * d + j], h, C,
                1);
  *wa = spl__ucubic(C, 1, 2, a);
  *wb = spl__ucubic(C, 1, 2, b);
}


/* The energy of segment k between u = a and u = b (0 <= a <= b <= 1). */
static double piece (const spl_spline *s, size_t k, double a, double b) {
  const double h = SPL__KNOTS(s)[k + 1] - SPL__KNOTS(s)[k];
  double m = 0.0, q = 0.0, wa, wb, r;
  size_t j;
  if (!(b > a)) return 0.0;
  for (j = 0; j < s->d; j++) {
    second_at(s, k, j, a, b, &wa, &wb);
    if (fabs(wa) > m) m = fabs(wa);
    if (fabs(wb) > m) m = fabs(wb);
  }
  if (m == 0.0) return 0.0;  /* straight: no bending */
  for (j = 0; j < s->d; j++) {
    second_at(s, k, j, a, b, &wa, &wb);
    wa /= m;
    wb /= m;
    q += wa * wa + (wa + wb) * (wa + wb) + wb * wb;
  }
  r = m / h;
  return r * (r * (q * (b - a) / 6.0)) / h;
}


spl_code spl_energy (const spl_spline *s, double t0, double t1, double *E,
                     spl_status *st) {
  double ua, ub, total;
  size_t ka, kb, k;
  spl_code rc;
  if ((rc = spl__check_solved(s, st)) != SPL_OK) return rc;
  if ((rc = spl__check_range(s, t0, t1, st)) != SPL_OK) return rc;
  if (E == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "E must not be NULL");
  if (t1 < t0) { const double x = t0; t0 = t1; t1 = x; }
  spl__range_of(s, t0, t1, &ka, &ua, &kb, &ub);
  if (ka == kb) total = piece(s, ka, ua, ub);
  else {
    total = piece(s, ka, ua, 1.0);
    for (k = ka + 1; k < kb; k++) total += piece(s, k, 0.0, 1.0);
    total += piece(s, kb, 0.0, ub);
  }
  if (!isfinite(total))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0), NULL,
                     "the bending energy over [%g, %g] overflows", t0, t1);
  *E = total;
  return SPL_OK;
}
