/*
** spl_cross.c -- where a curve crosses a plane (spl_crossings): the roots
** of one cubic n . P(u) - c per segment, left to right, each subtree of
** the hierarchy (spl_bvh.h) whose box the plane misses skipped.
** docs/math.md, "Crossings of a plane".
*/
#include <float.h>
#include <math.h>

#include "spl_bvh.h"
#include "spl_poly.h"
#include "spl_segment.h"


typedef struct cross {
  const spl_spline *s;
  const double *bvh, *nv;
  double c, tol;
  double *ts;
  size_t cap, count;
  double first, last; /* the first and last t reported */
  int flat;           /* the segment before lay in the plane */
  layout Y;
} cross;


static void report (cross *X, double t) {
  if (X->count > 0 && t == X->last) return;  /* a knot, once */
  if (X->count == 0) X->first = t;
  if (X->count < X->cap) X->ts[X->count] = t;
  X->count++;  /* counted beyond cap too: the caller learns the size */
  X->last = t;
}


/* The roots of n . P(u) - c on segment k, in order. */
static void cross_segment (cross *X, size_t k) {
  const spl_spline *s = X->s;
  const size_t d = s->d;
  const double *T = SPL__KNOTS(s);
  double C[4 * SPL__GEOM_MAX_D], h[4], mag[4], u[3];
  size_t j;
  int i, r, nr, flat = 1, after_flat = X->flat;
  spl__ucoeffs(s, k, C, NULL);
  for (i = 0; i < 4; i++) {
    h[i] = i == 0 ? -X->c : 0.0;
    mag[i] = i == 0 ? fabs(X->c) : 0.0;
    for (j = 0; j < d; j++) {
      h[i] += X->nv[j] * C[i * d + j];
      mag[i] += fabs(X->nv[j] * C[i * d + j]);
    }
    if (fabs(h[i]) > 16.0 * DBL_EPSILON * mag[i]) flat = 0;
  }
  if (flat) {  /* the segment lies in the plane: its start stands for it */
    if (!X->flat) report(X, T[k]);
    X->flat = 1;
    return;
  }
  X->flat = 0;
  nr = spl__poly_roots(h, 3, 0.0, 1.0, u);
  for (r = 0; r < nr; r++) {
    if (after_flat && u[r] == 0.0) continue;  /* the stretch's end */
    report(X, u[r] == 1.0 ? T[k + 1] : T[k] + u[r] * (T[k + 1] - T[k]));
  }
}


/* 1 if the plane may meet node i of level L: c within the range of n . x
** over its box (widened by the rounding of the dot products). */
static int may_cross (const cross *X, int L, size_t i) {
  const size_t d = X->s->d;
  const double *box = X->bvh + box_at(&X->Y, L, i);
  double mn = 0.0, mx = 0.0, mag = fabs(X->c);
  size_t j;
  for (j = 0; j < d; j++) {
    double a, b;
    if (X->nv[j] == 0.0) continue;  /* not 0 times an infinite float */
    a = X->nv[j] * box[j * ARITY];
    b = X->nv[j] * box[(d + j) * ARITY];
    mn += fmin(a, b);
    mx += fmax(a, b);
    mag += fmax(fabs(a), fabs(b));
  }
  mag *= 8.0 * DBL_EPSILON;
  return !(X->c < mn - mag || X->c > mx + mag);
}


/* Left to right from node i of level L, skipping what cannot cross. */
static void cross_node (cross *X, int L, size_t i) {
  size_t c;
  if (!may_cross(X, L, i)) { X->flat = 0; return; }
  if (L == 0) { cross_segment(X, i); return; }
  for (c = ARITY * i; c < ARITY * (i + 1) && c < X->Y.cnt[L - 1]; c++)
    cross_node(X, L - 1, c);
}


spl_code spl_crossings (const spl_spline *s, const double *bvh,
                        const double *normal, double c, double *ts,
                        size_t cap, size_t *count, spl_status *st) {
  cross X;
  double nn = 0.0;
  size_t j, k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(normal, SPL_FIELD_NORMAL, "normal", st)) != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK
      || (cap > 0
          && (rc = spl__need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK))
    return rc;
  if (bvh != NULL && (rc = check_bvh(s, bvh, st)) != SPL_OK) return rc;
  for (j = 0; j < s->d; j++) {
    if (!isfinite(normal[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_NORMAL, SPL_ITEM_NONE, 0, j,
                                     normal[j]), NULL,
                       "normal: coordinate %zu is not finite (%g)", j + 1,
                       spl__shown(normal[j]));
    nn += fabs(normal[j]);
  }
  if (nn == 0.0)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_NORMAL, SPL_ITEM_NONE, 0),
                     NULL, "normal: the zero vector has no direction");
  if (!isfinite(c))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_QUERY, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, c), NULL,
                     "c is not finite (%g)", spl__shown(c));
  X.s = s;
  X.bvh = bvh;
  X.nv = normal;
  X.c = c;
  X.ts = ts;
  X.cap = cap;
  X.count = 0;
  X.first = X.last = NAN;
  X.flat = 0;
  if (bvh != NULL) {
    layout_of(s->n - 1, s->d, &X.Y);
    cross_node(&X, X.Y.levels - 1, 0);
  }
  else
    for (k = 0; k + 1 < s->n; k++) cross_segment(&X, k);
  if (s->wrap > 0 && X.count > 1 && X.last == SPL__KNOTS(s)[s->n - 1]
      && X.first == SPL__KNOTS(s)[0])
    X.count--;  /* the closing point is the first: once */
  *count = X.count;
  return SPL_OK;
}
