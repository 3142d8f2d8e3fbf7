/*
** spl_bezier.c -- a spline's segments as cubic Bezier control points, and
** control points into the spline that traces them. A Hermite segment and
** a cubic Bezier are one curve in two bases (docs/math.md, "Bezier
** control points"):
**
**     B0 = P_k,  B1 = P_k + h m_k / 3,  B2 = P_{k+1} - h m_{k+1} / 3,
**     B3 = P_{k+1},
**
** m_k the tangent leaving P_k, m_{k+1} the one arriving at P_{k+1}, h the
** segment's parameter length. Going back, the spline keeps the two
** tangents of a knot apart (the given rule's tangents and tangents_in),
** so a corner between two segments stays a corner.
*/
#include <math.h>
#include <string.h>

#include "spl_knots.h"
#include "spl_solve.h"


spl_code spl_bezier (const spl_spline *s, double *ctrl, spl_status *st) {
  const double *T, *P, *to, *ti;
  size_t k, j, d;
  spl_code rc;
  if ((rc = spl__check_solved(s, st)) != SPL_OK
      || (rc = spl__need(ctrl, SPL_FIELD_OUTPUT, "ctrl", st)) != SPL_OK)
    return rc;
  T = SPL__KNOTS(s);
  P = SPL__POINTS(s);
  to = SPL__TOUT(s);
  ti = SPL__TIN(s);
  d = s->d;
  for (k = 0; k + 1 < s->n; k++) {
    const double h = T[k + 1] - T[k];
    double *B = ctrl + 4 * k * d;
    for (j = 0; j < d; j++) {
      const double p0 = P[k * d + j], p1 = P[(k + 1) * d + j];
      B[j] = p0;
      B[d + j] = p0 + h * to[k * d + j] / 3.0;
      B[2 * d + j] = p1 - h * ti[(k + 1) * d + j] / 3.0;
      B[3 * d + j] = p1;
    }
  }
  return SPL_OK;
}


spl_bezier_opts spl_bezier_opts_default (void) {
  spl_bezier_opts o;
  memset(&o, 0, sizeof o);
  o.extrapolate = SPL_EXTRAP_CUBIC;
  return o;
}


/* Where segment a ends and segment b starts: within tol in every
** coordinate, or an error naming the gap. */
static spl_code check_join (const double *ctrl, size_t a, size_t b,
                            size_t d, double tol, spl_status *st) {
  const double *end = ctrl + (4 * a + 3) * d, *start = ctrl + 4 * b * d;
  size_t j;
  for (j = 0; j < d; j++) {
    const double gap = start[j] - end[j];
    if (!(fabs(gap) <= tol))
      return spl__fail(st, SPL_EARG,
                       spl__at_value(SPL_FIELD_POINTS, SPL_ITEM_SEGMENT, a,
                                     j, gap), NULL,
                       "segments %zu and %zu do not join: a gap of %.17g "
                       "in coordinate %zu (%.17g to %.17g)", a + 1, b + 1,
                       gap, j + 1, end[j], start[j]);
  }
  return SPL_OK;
}


static spl_code check_input (const spl_spline *s, const double *ctrl,
                             size_t m, const spl_bezier_opts *o,
                             spl_status *st) {
  const size_t d = s->d;
  size_t i, k;
  spl_code rc;
  if (s->n != m + 1)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "%zu segments need a spline of %zu points, not "
                     "%zu", m, m + 1, s->n);
  if (!(o->tol >= 0.0 && o->tol <= DBL_MAX))
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_TOLERANCE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, o->tol), NULL,
                     "the join tolerance must be finite and >= 0 (got %g)",
                     o->tol);
  if (spl_extrap_name(o->extrapolate) == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_EXTRAPOLATE, SPL_ITEM_NONE, 0), NULL,
                     "unknown extrapolation %d", (int)o->extrapolate);
  for (i = 0; i < 4 * m * d; i++)
    if (!(fabs(ctrl[i]) <= SPL__MAX_COORD))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_POINTS, SPL_ITEM_SEGMENT,
                                     i / (4 * d), i % d, ctrl[i]), NULL,
                       "segment %zu, control point %zu, coordinate %zu is "
                       "not finite or too large (%g)", i / (4 * d) + 1,
                       i / d % 4, i % d + 1, ctrl[i]);
  for (k = 0; k + 1 < m; k++)
    if ((rc = check_join(ctrl, k, k + 1, d, o->tol, st)) != SPL_OK)
      return rc;
  return o->periodic ? check_join(ctrl, m - 1, 0, d, o->tol, st) : SPL_OK;
}


/* The tangents of the segments' handles, at the knots just made: leaving
** P_k 3 (B1 - B0) / h, arriving at P_{k+1} 3 (B3 - B2) / h. The ends
** have one segment each: their other tangent is the same one, or on a
** closed curve the one across the wrap. */
static void handle_tangents (spl_spline *s, const double *ctrl, size_t m,
                             int periodic) {
  const size_t d = s->d;
  const double *T = SPL__KNOTS(s);
  double *to = SPL__TOUT(s), *ti = SPL__TIN(s);
  size_t k, j;
  for (k = 0; k < m; k++) {
    const double h = T[k + 1] - T[k];
    const double *B = ctrl + 4 * k * d;
    for (j = 0; j < d; j++) {
      to[k * d + j] = 3.0 * (B[d + j] - B[j]) / h;
      ti[(k + 1) * d + j] = 3.0 * (B[3 * d + j] - B[2 * d + j]) / h;
    }
  }
  memcpy(ti, periodic ? ti + m * d : to, d * sizeof(double));
  memcpy(to + m * d, periodic ? to : ti + m * d, d * sizeof(double));
}


spl_code spl_bezier_solve (spl_spline *s, const double *ctrl, size_t m,
                           const spl_bezier_opts *opts, spl_status *st) {
  spl_bezier_opts def = spl_bezier_opts_default();
  spl_fit_opts fo = spl_fit_opts_default();
  double *P;
  size_t k, d;
  spl_code rc;
  if (s == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "spline is NULL");
  s->solved = 0;
  if ((rc = spl__need(ctrl, SPL_FIELD_POINTS, "ctrl", st)) != SPL_OK)
    return rc;
  if (opts == NULL) opts = &def;
  if ((rc = check_input(s, ctrl, m, opts, st)) != SPL_OK) return rc;
  d = s->d;
  P = SPL__POINTS(s);
  for (k = 0; k < m; k++) memcpy(P + k * d, ctrl + 4 * k * d, d * sizeof *P);
  memcpy(P + m * d, opts->periodic ? ctrl : ctrl + (4 * m - 1) * d,
         d * sizeof *P);
  fo.param = opts->knots ? SPL_PARAM_KNOTS : SPL_PARAM_UNIFORM;
  fo.knots = opts->knots;
  fo.rule = SPL_RULE_GIVEN;
  fo.extrapolate = opts->extrapolate;
  if (opts->periodic) fo.first.kind = fo.last.kind = SPL_END_PERIODIC;
  if ((rc = spl__make_knots(P, m + 1, d, &fo, SPL__KNOTS(s), st)) != SPL_OK)
    return rc;
  spl__store_recipe(s, &fo);
  handle_tangents(s, ctrl, m, opts->periodic);
  if ((rc = spl__refresh(s, 0, m, SPL__FITTED, st)) != SPL_OK) return rc;
  s->solved = 1;
  return SPL_OK;
}


spl_code spl_from_bezier (const double *ctrl, size_t m, size_t d,
                          const spl_bezier_opts *opts, spl_alloc_fn alloc,
                          void *ud, spl_spline **out, spl_status *st) {
  spl_code rc;
  if (out != NULL) *out = NULL;
  if (ctrl == NULL || m == 0 || m + 1 == 0)
    return spl__fail(st, SPL_EARG,
                     spl__at(ctrl ? SPL_FIELD_SHAPE : SPL_FIELD_POINTS,
                             SPL_ITEM_NONE, 0), NULL,
                     ctrl ? "at least one segment is needed"
                          : "ctrl must not be NULL");
  /* the block's points start as a copy of the first m + 1 points of ctrl
  ** (4 m >= m + 1 of them are there); the solve writes the right ones */
  if ((rc = spl__new_block(ctrl, m + 1, d, alloc, ud, out, st)) != SPL_OK)
    return rc;
  if ((rc = spl_bezier_solve(*out, ctrl, m, opts, st)) != SPL_OK) {
    spl_free(*out);
    *out = NULL;
  }
  return rc;
}
