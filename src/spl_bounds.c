/*
** spl_bounds.c -- exact bounds, the nearest point, curvature.
**
** Each works per segment in the normalised parameter u in [0, 1]
** (spl_segment.h): a coordinate's extremes are at the ends or where its
** derivative (a quadratic) vanishes; the nearest point to q is at an end
** or at a root of the quintic (P(u) - q) . dP/du. Roots come from
** spl__poly_roots, so none is missed.
*/
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_knots.h"
#include "spl_poly.h"
#include "spl_segment.h"

#define GROUP 32  /* segments per group box, for pruning nearest points */


/* Segment k's box, merged into lo/hi (which the caller initialised). */
static void segment_box (const spl_spline *s, size_t k, double *lo,
                         double *hi) {
  const size_t d = s->d;
  double C[4 * SPL__GEOM_MAX_D];
  size_t j;
  spl__ucoeffs(s, k, C, NULL);
  for (j = 0; j < d; j++) {
    const double dq[3] = {C[d + j], 2.0 * C[2 * d + j], 3.0 * C[3 * d + j]};
    double u[4], v;
    int r, nr;
    u[0] = 0.0;
    u[1] = 1.0;
    nr = spl__poly_roots(dq, 2, 0.0, 1.0, u + 2);
    for (r = 0; r < 2 + nr; r++) {
      v = r == 1 ? SPL__POINTS(s)[(k + 1) * d + j] : spl__ucubic(C + j, d, 0, u[r]);
      if (v < lo[j]) lo[j] = v;
      if (v > hi[j]) hi[j] = v;
    }
  }
}


spl_code spl_bounds (const spl_spline *s, size_t k, double *lo, double *hi,
                     spl_status *st) {
  size_t j, a, b, i;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(lo, SPL_FIELD_OUTPUT, "lo", st)) != SPL_OK
      || (rc = spl__need(hi, SPL_FIELD_OUTPUT, "hi", st)) != SPL_OK)
    return rc;
  if (k != (size_t)-1 && k + 1 >= s->n)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_SEGMENT, SPL_ITEM_SEGMENT, k), NULL,
                     "segment %zu is out of range 1..%zu", k + 1, s->n - 1);
  a = k == (size_t)-1 ? 0 : k;
  b = k == (size_t)-1 ? s->n - 2 : k;
  for (j = 0; j < s->d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
  for (i = a; i <= b; i++) segment_box(s, i, lo, hi);
  return SPL_OK;
}


size_t spl_boxes_size (size_t n, size_t d) {
  const size_t m = n - 1;
  return 2 * d * (m + (m + GROUP - 1) / GROUP);
}


spl_code spl_boxes (const spl_spline *s, double *boxes, spl_status *st) {
  const size_t d = s ? s->d : 0, m = s ? s->n - 1 : 0;
  double *group;
  size_t k, j;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(boxes, SPL_FIELD_OUTPUT, "boxes", st)) != SPL_OK)
    return rc;
  group = boxes + 2 * d * m;
  for (k = 0; k < m; k++) {
    double *lo = boxes + 2 * d * k, *hi = lo + d;
    double *glo = group + 2 * d * (k / GROUP), *ghi = glo + d;
    for (j = 0; j < d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
    segment_box(s, k, lo, hi);
    if (k % GROUP == 0)
      for (j = 0; j < d; j++) glo[j] = lo[j], ghi[j] = hi[j];
    for (j = 0; j < d; j++) {
      if (lo[j] < glo[j]) glo[j] = lo[j];
      if (hi[j] > ghi[j]) ghi[j] = hi[j];
    }
  }
  return SPL_OK;
}


/* The distance from q to a box (0 inside), scaled by 1/sc to stay finite. */
static double box_distance (const double *lo, const double *hi,
                            const double *q, size_t d) {
  double v[SPL__GEOM_MAX_D], z[SPL__GEOM_MAX_D];
  size_t j;
  for (j = 0; j < d; j++) {
    v[j] = q[j] < lo[j] ? lo[j] - q[j] : q[j] > hi[j] ? q[j] - hi[j] : 0.0;
    z[j] = 0.0;
  }
  return spl__norm(v, z, d);
}


/* The nearest point of segment k to q: *u and its distance. */
static double segment_closest (const spl_spline *s, size_t k,
                               const double *q, double *u_best) {
  const size_t d = s->d;
  double C[4 * SPL__GEOM_MAX_D], a[4 * SPL__GEOM_MAX_D], p[SPL__GEOM_MAX_D];
  double c[6] = {0, 0, 0, 0, 0, 0}, u[7];
  double scale = 0.0, best = INFINITY;
  size_t j;
  int r, nr;
  spl__ucoeffs(s, k, C, NULL);
  for (j = 0; j < d; j++) {  /* P(u) - q = a0 + a1 u + a2 u^2 + a3 u^3 */
    a[j] = C[j] - q[j];
    a[d + j] = C[d + j];
    a[2 * d + j] = C[2 * d + j];
    a[3 * d + j] = C[3 * d + j];
  }
  for (j = 0; j < 4 * d; j++) if (fabs(a[j]) > scale) scale = fabs(a[j]);
  if (scale > 0.0)
    for (j = 0; j < 4 * d; j++) a[j] /= scale;  /* the roots do not change */
  for (j = 0; j < d; j++) {  /* (P - q) . dP/du, a quintic */
    const double a0 = a[j], a1 = a[d + j], a2 = a[2 * d + j], a3 = a[3 * d + j];
    c[0] += a0 * a1;
    c[1] += a1 * a1 + 2.0 * a0 * a2;
    c[2] += 3.0 * a1 * a2 + 3.0 * a0 * a3;
    c[3] += 2.0 * a2 * a2 + 4.0 * a1 * a3;
    c[4] += 5.0 * a2 * a3;
    c[5] += 3.0 * a3 * a3;
  }
  u[0] = 0.0;
  u[1] = 1.0;
  nr = spl__poly_roots(c, 5, 0.0, 1.0, u + 2);
  for (r = 0; r < 2 + nr; r++) {
    double dist;
    for (j = 0; j < d; j++) p[j] = spl__ucubic(C + j, d, 0, u[r]);
    dist = spl__norm(p, q, d);
    if (dist < best) { best = dist; *u_best = u[r]; }
  }
  return best;
}


spl_code spl_closest (const spl_spline *s, const double *q,
                      const double *boxes, double *t, double *dist,
                      spl_status *st) {
  const size_t d = s ? s->d : 0, m = s ? s->n - 1 : 0;
  const size_t groups = (m + GROUP - 1) / GROUP;
  double best = INFINITY, bu = 0.0;
  size_t bk = 0, k, g, j;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(q, SPL_FIELD_QUERY, "q", st)) != SPL_OK
      || (rc = spl__need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK
      || (rc = spl__need(dist, SPL_FIELD_OUTPUT, "dist", st)) != SPL_OK)
    return rc;
  for (j = 0; j < d; j++)
    if (!isfinite(q[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_QUERY, SPL_ITEM_NONE, 0, j,
                                     q[j]), NULL,
                       "coordinate %zu of the query point is not finite (%g)",
                       j + 1, q[j]);
  if (boxes == NULL) {  /* every segment */
    for (k = 0; k < m; k++) {
      double u;
      const double dk = segment_closest(s, k, q, &u);
      if (dk < best) { best = dk; bk = k; bu = u; }
    }
  }
  else {
    const double *group = boxes + 2 * d * m;
    size_t near = 0;
    double nd = INFINITY;
    for (g = 0; g < groups; g++) {  /* start in the nearest group */
      const double dg = box_distance(group + 2 * d * g, group + 2 * d * g + d,
                                     q, d);
      if (dg < nd) { nd = dg; near = g; }
    }
    for (g = 0; g < groups; g++) {
      const size_t gg = (near + g) % groups;
      const double *glo = group + 2 * d * gg;
      if (!(box_distance(glo, glo + d, q, d) < best)) continue;
      for (k = gg * GROUP; k < m && k < (gg + 1) * GROUP; k++) {
        const double *lo = boxes + 2 * d * k;
        double u, dk;
        if (!(box_distance(lo, lo + d, q, d) < best)) continue;
        dk = segment_closest(s, k, q, &u);
        if (dk < best) { best = dk; bk = k; bu = u; }
      }
    }
  }
  *t = SPL__KNOTS(s)[bk] + bu * (SPL__KNOTS(s)[bk + 1] - SPL__KNOTS(s)[bk]);
  if (bu == 1.0) *t = SPL__KNOTS(s)[bk + 1];
  *dist = best;
  return SPL_OK;
}


spl_code spl_curvature (const spl_spline *s, double t, double *k,
                        double *signed_k, spl_status *st) {
  double D[3 * SPL__GEOM_MAX_D], sp, vv = 0.0, aa = 0.0, va = 0.0, cross;
  const double *v = D + (s ? s->d : 0), *a = v + (s ? s->d : 0);
  size_t j, d;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(k, SPL_FIELD_OUTPUT, "k", st)) != SPL_OK)
    return rc;
  d = s->d;
  if (d < 2)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "curvature needs d >= 2 (got 1)");
  if ((rc = spl_eval_upto(s, t, 2, D, NULL, st)) != SPL_OK) return rc;
  for (j = 0; j < d; j++) {
    vv += v[j] * v[j];
    aa += a[j] * a[j];
    va += v[j] * a[j];
  }
  sp = sqrt(vv);
  if (!(sp > 0.0))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, t), NULL,
                     "the tangent vanishes at t = %g: no curvature there", t);
  if (d == 2) cross = v[0] * a[1] - v[1] * a[0];
  else if (d == 3) {
    const double c0 = v[1] * a[2] - v[2] * a[1], c1 = v[2] * a[0] - v[0] * a[2];
    const double c2 = v[0] * a[1] - v[1] * a[0];
    cross = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
  }
  else cross = sqrt(fmax(0.0, vv * aa - va * va));  /* Lagrange's identity */
  *k = fabs(cross) / (sp * sp * sp);
  if (signed_k) *signed_k = d == 2 ? cross / (sp * sp * sp) : *k;
  return SPL_OK;
}
