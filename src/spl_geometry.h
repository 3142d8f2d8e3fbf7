/*
** spl_geometry.h -- layer 7: what the geometric queries (spl_length.c,
** spl_bounds.c) share: their stack buffers hold 4 coefficients of up to
** SPL__GEOM_MAX_D coordinates. Not installed.
*/
#ifndef SPL_GEOMETRY_H
#define SPL_GEOMETRY_H

#include "spl_block.h"

#define SPL__GEOM_MAX_D 64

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

#endif
