/*
** spl_bounds.c -- exact bounds and curvature.
**
** A box works per segment in the normalised parameter u in [0, 1]
** (spl_segment.h): a coordinate's extremes are at the ends or where its
** derivative (a quadratic) vanishes, roots that spl__poly_roots finds, so
** none is missed. The nearest point, which prunes with these boxes, is in
** spl_bvh.c.
*/
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_poly.h"
#include "spl_segment.h"
#include "spl_vec.h"


/* Segment k's box, merged into lo/hi (which the caller initialised). */
void spl__segment_box (const spl_spline *s, size_t k, double *lo,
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
  for (i = a; i <= b; i++) spl__segment_box(s, i, lo, hi);
  return SPL_OK;
}


spl_code spl_curvature (const spl_spline *s, double t, double *k,
                        double *signed_k, spl_status *st) {
  double D[3 * SPL__GEOM_MAX_D], sp, vv, cross;
  const double *v = D + (s ? s->d : 0), *a = v + (s ? s->d : 0);
  size_t d;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(k, SPL_FIELD_OUTPUT, "k", st)) != SPL_OK)
    return rc;
  d = s->d;
  if (d < 2)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "curvature needs d >= 2 (got 1)");
  if ((rc = spl_eval_upto(s, t, 2, D, NULL, st)) != SPL_OK) return rc;
  vv = spl__dot(v, v, d);
  sp = sqrt(vv);
  if (!(sp > 0.0))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, t), NULL,
                     "the tangent vanishes at t = %g: no curvature there", t);
  if (d == 2) cross = spl__cross2(v, a);
  else if (d == 3) {
    double c[3];
    spl__cross3(v, a, c);
    cross = sqrt(spl__dot3(c, c));
  }
  else {  /* Lagrange's identity */
    const double aa = spl__dot(a, a, d), va = spl__dot(v, a, d);
    cross = sqrt(fmax(0.0, vv * aa - va * va));
  }
  *k = fabs(cross) / (sp * sp * sp);
  if (signed_k) *signed_k = d == 2 ? cross / (sp * sp * sp) : *k;
  return SPL_OK;
}
