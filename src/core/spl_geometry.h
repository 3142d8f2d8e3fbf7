/*
** spl_geometry.h -- layers 7 and 8: what the geometric queries
** (spl_length.c, spl_bounds.c, spl_bvh.c, spl_frames.c, spl_tess.c) share:
** their stack buffers hold 4 coefficients of up to SPL__GEOM_MAX_D
** coordinates; the exact box of a segment. Not installed.
*/
#ifndef SPL_GEOMETRY_H
#define SPL_GEOMETRY_H

#include <math.h>

#include "spl_block.h"

#define SPL__GEOM_MAX_D 64

/* SPL_OK if s can take a geometric query: solved, d <= SPL__GEOM_MAX_D. */
static inline spl_code spl__check_geometry (const spl_spline *s,
                                            spl_status *st) {
  spl_code rc;
  if (s != NULL && s->solved && s->d <= SPL__GEOM_MAX_D)
    return SPL_OK;  /* inline: a nearest point per object per frame */
  rc = spl__check_solved(s, st);
  if (rc != SPL_OK) return rc;
  if (s->d > SPL__GEOM_MAX_D)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "geometry takes d <= %d (got %zu)",
                     SPL__GEOM_MAX_D, s->d);
  return SPL_OK;
}

/* Where the range [t0, t1] (t0 <= t1, both in the domain or within
** rounding of its ends: checked by spl__check_range) starts and ends:
** segment *ka at u = *ua to segment *kb at u = *ub, u in [0, 1]. The
** domain's end T_n is the last segment's u = 1, also on a periodic spline
** (where spl_locate wraps it to T_1). */
static inline void spl__range_of (const spl_spline *s, double t0, double t1,
                                  size_t *ka, double *ua, size_t *kb,
                                  double *ub) {
  const double *T = SPL__KNOTS(s);
  double tau;
  if (t0 < T[0]) t0 = T[0];  /* within rounding of an end: the end */
  if (t1 > T[s->n - 1]) t1 = T[s->n - 1];
  spl_locate(s, t0, ka, &tau, NULL, NULL);
  *ua = tau / (T[*ka + 1] - T[*ka]);
  spl_locate(s, t1, kb, &tau, NULL, NULL);
  *ub = tau / (T[*kb + 1] - T[*kb]);
  if (t0 == T[s->n - 1]) { *ka = s->n - 2; *ua = 1.0; }
  if (t1 == T[s->n - 1]) { *kb = s->n - 2; *ub = 1.0; }
  if (*ua > 1.0) *ua = 1.0;
  if (*ub > 1.0) *ub = 1.0;
}

/* The distance from p to the line segment from a to b (d coordinates),
** and (u not NULL) where along it the nearest point is, in [0, 1]. */
static inline double spl__to_chord (const double *p, const double *a,
                                    const double *b, size_t d, double *u) {
  double num = 0.0, den = 0.0, r = 0.0, w;
  size_t j;
  for (j = 0; j < d; j++) {
    const double c = b[j] - a[j];
    num += c * (p[j] - a[j]);
    den += c * c;
  }
  w = den > 0.0 && num > 0.0 ? (num < den ? num / den : 1.0) : 0.0;
  for (j = 0; j < d; j++) {
    const double g = a[j] + w * (b[j] - a[j]) - p[j];
    r += g * g;
  }
  if (u != NULL) *u = w;
  return sqrt(r);
}


/* Segment k's exact box merged into lo[d]/hi[d] (which the caller
** initialised, to +-INFINITY for the box alone): spl_bounds.c. */
void spl__segment_box (const spl_spline *s, size_t k, double *lo,
                       double *hi);

#endif
