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

/* x as a message shows it: a NaN of either sign as "nan" (printf writes
** "-nan" for the NaN that 0/0 makes). */
static inline double spl__shown (double x) {
  return x != x ? fabs(x) : x;
}

/* SPL_OK if s can take a geometric query: solved, d <= SPL__GEOM_MAX_D. */
static inline spl_code spl__check_geometry (const spl_spline *s,
                                            spl_status *st) {
  const spl_code rc = spl__check_solved(s, st);
  if (rc != SPL_OK) return rc;
  if (s->d > SPL__GEOM_MAX_D)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "geometry takes d <= %d (got %zu)",
                     SPL__GEOM_MAX_D, s->d);
  return SPL_OK;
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
