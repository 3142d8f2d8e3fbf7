/*
** spl_solve.c -- fitting: the options checked against the descriptors of
** spline.h, the knots, the tangents by the rule, the checks that the curve
** is finite, the segment index; in caller memory (spl_solve) or in a block
** from the allocator hook (spl_fit).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spl_index.h"
#include "spl_kinds.h"
#include "spl_knots.h"
#include "spl_rules.h"
#include "spl_segment.h"
#include "spl_solve.h"


spl_fit_opts spl_fit_opts_default (void) {
  spl_fit_opts o;
  memset(&o, 0, sizeof o);
  o.param = SPL_PARAM_CHORD;
  o.alpha = 1.0;
  o.first.kind = SPL_END_NATURAL;
  o.last.kind = SPL_END_NATURAL;
  o.extrapolate = SPL_EXTRAP_CUBIC;
  o.rule = SPL_RULE_C2;
  return o;
}


/*
** {======================================================
** Checking the options
** =======================================================
*/

static spl_code check_end (const spl_end *e, int last, size_t d,
                           spl_status *st) {
  const spl__where at = spl__at(SPL_FIELD_ENDS, SPL_ITEM_END, (size_t)last);
  const char *which = spl__end_subject(last);
  size_t j;
  if (spl_end_info_of(e->kind) == NULL)
    return spl__fail(st, SPL_EARG, at, which,
                     ": unknown end condition %d", (int)e->kind);
  if (!spl__end_has_value(e->kind)) return SPL_OK;
  if (e->value == NULL)
    return spl__fail(st, SPL_EARG, at, which, ": value must not be NULL");
  for (j = 0; j < d; j++)
    if (!isfinite(e->value[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_ENDS, SPL_ITEM_END,
                                     (size_t)last, j, e->value[j]),
                       which, ": coordinate %zu of the value is not finite "
                       "(%g)", j + 1, e->value[j]);
  if (e->kind == SPL_END_ROW) {
    if (!isfinite(e->a) || !isfinite(e->b))
      return spl__fail(st, SPL_ENONFINITE, at, which,
                       ": the row's a = %g and b = %g must be finite", e->a,
                       e->b);
    if (e->a == 0.0 && e->b == 0.0)
      return spl__fail(st, SPL_ESINGULAR, at, which,
                       ": the row a P'_end + b P'_neighbour = r is singular "
                       "(a = 0 and b = 0)");
  }
  return SPL_OK;
}


static spl_code check_rule (const spl_fit_opts *o, size_t n, size_t d,
                            spl_status *st) {
  static const char *const tcb[3] = {"tension", "continuity", "bias"};
  static const spl_field tcb_field[3] = {SPL_FIELD_TENSION,
                                         SPL_FIELD_CONTINUITY,
                                         SPL_FIELD_BIAS};
  const spl_rule_info *r = spl_rule_info_of(o->rule);
  const double v[3] = {o->tension, o->continuity, o->bias};
  size_t i;
  if (r == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_RULE, SPL_ITEM_NONE, 0),
                     NULL, "unknown tangent rule %d", (int)o->rule);
  for (i = 0; i < 3; i++)
    if (!isfinite(v[i]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(tcb_field[i], SPL_ITEM_NONE, 0,
                                     SPL_NO_COORD, v[i]),
                       tcb[i], " must be a finite number (got %g)", v[i]);
  if (n < r->min_points)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_RULE, SPL_ITEM_NONE, 0),
                     NULL, "the %s rule needs at least %zu points (got %zu)",
                     r->name, r->min_points, n);
  if (!r->anticyclic && o->first.kind == SPL_END_ANTICYCLIC)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_ENDS, SPL_ITEM_NONE, 0),
                     NULL, "anticyclic ends need the c2 rule (got %s)",
                     r->name);
  if (r->own_ends)  /* natural is the default, so it stands for "none" */
    for (i = 0; i < 2; i++) {
      const spl_end_kind k = i ? o->last.kind : o->first.kind;
      if (k != SPL_END_NATURAL && k != SPL_END_PERIODIC
          && spl_end_info_of(k) != NULL)
        return spl__fail(st, SPL_EARG,
                         spl__at(SPL_FIELD_ENDS, SPL_ITEM_NONE, 0), NULL,
                         "the %s rule makes its own end tangents: only "
                         "periodic ends apply (got %s)", r->name,
                         spl_end_info_of(k)->name);
    }
  if (o->rule == SPL_RULE_GIVEN) {
    const double *t[2];
    size_t w;
    t[0] = o->tangents;
    t[1] = o->tangents_in;
    if (t[0] == NULL)
      return spl__fail(st, SPL_EARG,
                       spl__at(SPL_FIELD_TANGENTS, SPL_ITEM_NONE, 0), NULL,
                       "the given rule needs tangents (opts.tangents is "
                       "NULL)");
    for (w = 0; w < 2; w++)
      for (i = 0; t[w] != NULL && i < n * d; i++)
        if (!isfinite(t[w][i]))
          return spl__fail(st, SPL_ENONFINITE,
                           spl__at_value(w ? SPL_FIELD_TANGENTS_IN
                                           : SPL_FIELD_TANGENTS,
                                         SPL_ITEM_POINT, i / d, i % d,
                                         t[w][i]), NULL,
                           "%s tangent %zu, coordinate %zu is not finite "
                           "(%g)", w ? "arriving" : "given", i / d + 1,
                           i % d + 1, t[w][i]);
  }
  return SPL_OK;
}


static spl_code check_opts (const spl_fit_opts *o, size_t n, size_t d,
                            spl_status *st) {
  const spl__where both = spl__at(SPL_FIELD_ENDS, SPL_ITEM_NONE, 0);
  spl_code rc;
  if ((rc = check_end(&o->first, 0, d, st)) != SPL_OK) return rc;
  if ((rc = check_end(&o->last, 1, d, st)) != SPL_OK) return rc;
  if ((spl__end_closes(o->first.kind) || spl__end_closes(o->last.kind))
      && o->first.kind != o->last.kind)
    return spl__fail(st, SPL_EARG, both, NULL,
                     "periodic and anticyclic ends must be set at both ends");
  if (o->first.kind == SPL_END_PERIODIC && n < 3)
    return spl__fail(st, SPL_EPERIODIC, both, NULL,
                     "periodic ends need at least 3 points (got %zu)", n);
  if (spl_extrap_name(o->extrapolate) == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_EXTRAPOLATE, SPL_ITEM_NONE, 0), NULL,
                     "unknown extrapolation %d", (int)o->extrapolate);
  return check_rule(o, n, d, st);
}

/* }====================================================== */


/* Periodic: the last point must equal the first. Equal within rounding
** (64 ulps of the largest coordinate, so that points computed as cos 2pi,
** sin 2pi close the curve) is snapped to exactly equal, and the lengths
** made again from the snapped points (unless the knots are given). */
spl_code spl__close_curve (spl_spline *s, spl_status *st) {
  double *P = SPL__POINTS(s), scale = 0.0, tol;
  const size_t n = s->n, d = s->d;
  size_t i, j, changed[2];  /* a fresh fit: every tangent is made anyway */
  for (i = 0; i < n * d; i++)
    if (fabs(P[i]) > scale) scale = fabs(P[i]);
  tol = 64.0 * DBL_EPSILON * scale;
  for (j = 0; j < d; j++) {
    const double gap = P[(n - 1) * d + j] - P[j];
    if (!(fabs(gap) <= tol))
      return spl__fail(st, SPL_EPERIODIC,
                       spl__at_value(SPL_FIELD_ENDS, SPL_ITEM_POINT, n - 1,
                                     j, gap), NULL,
                       "periodic ends need the last point equal to the "
                       "first: point %zu differs from point 1 by %g in "
                       "coordinate %zu", n, gap, j + 1);
  }
  memcpy(P + (n - 1) * d, P, d * sizeof(double));
  return SPL__FIXED_KNOTS(s) ? SPL_OK : spl__knots_again(s, changed, st);
}


/* Finite data can still give tangents that overflow (coordinates near
** DBL_MAX under uniform lengths, say): that is an error, never a curve of
** infinities. Checks the tangents at points lo..hi and the segments that
** touch them. */
static spl_code check_tangents (const spl_spline *s, size_t lo, size_t hi,
                                spl_status *st) {
  const double *to = SPL__TOUT(s), *ti = SPL__TIN(s);
  size_t i;
  for (i = lo * s->d; i < (hi + 1) * s->d; i++)
    if (!isfinite(to[i]) || !isfinite(ti[i])) {
      const double v = isfinite(to[i]) ? ti[i] : to[i];
      /* NaN where overflowed terms met (inf - inf): nothing to print */
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_POINTS, SPL_ITEM_POINT,
                                     i / s->d, i % s->d, v), NULL,
                       "the tangent at point %zu overflows%s: the "
                       "coordinates are too large for these segment lengths",
                       i / s->d + 1, isnan(v) ? "" : v > 0 ? " (to inf)"
                                                           : " (to -inf)");
    }
  for (i = lo > 0 ? lo - 1 : 0; i <= hi && i + 1 < s->n; i++)
    if (!spl__segment_bounded(s, i))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at(SPL_FIELD_POINTS, SPL_ITEM_SEGMENT, i), NULL,
                       "segment %zu overflows: its tangents times its length "
                       "(%g) exceed %g", i + 1,
                       SPL__KNOTS(s)[i + 1] - SPL__KNOTS(s)[i],
                       SPL__MAX_COORD);
  return SPL_OK;
}


spl_code spl__refresh (spl_spline *s, size_t lo, size_t hi,
                       spl__change change, spl_status *st) {
  const int again = change != SPL__FITTED && !SPL__FIXED_KNOTS(s);
  size_t wlo, whi, changed[2];
  spl_code rc;
  if (again) {
    if ((rc = spl__knots_again(s, changed, st)) != SPL_OK) return rc;
    /* the points at either end of a segment whose length moved by even an
    ** ulp get their tangents again: exactly what a fresh fit gives */
    if (changed[0] <= changed[1]) {
      if (changed[0] < lo) lo = changed[0];
      if (changed[1] + 1 > hi) hi = changed[1] + 1;
    }
  }
  if ((rc = spl__rule_tangents(s, lo, hi, &wlo, &whi, st)) != SPL_OK)
    return rc;
  if ((rc = check_tangents(s, wlo, whi, st)) != SPL_OK) return rc;
  if (again || change != SPL__MOVED) spl__build_index(s);
  return SPL_OK;
}


spl_code spl_solve (spl_spline *s, const spl_fit_opts *opts,
                    spl_status *st) {
  spl_fit_opts def;
  spl_code rc;
  size_t n, d;
  if (s == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "spline is NULL");
  n = s->n;
  d = s->d;
  s->solved = 0;
  if (opts == NULL) { def = spl_fit_opts_default(); opts = &def; }
  if ((rc = check_opts(opts, n, d, st)) != SPL_OK) return rc;
  /* the user's knots or lengths are copied into the block here; refits
  ** after an edit keep them */
  if ((rc = spl__make_knots(SPL__POINTS(s), n, d, opts, SPL__KNOTS(s), st))
      != SPL_OK)
    return rc;
  spl__store_recipe(s, opts);
  if (opts->first.kind == SPL_END_PERIODIC
      && (rc = spl__close_curve(s, st)) != SPL_OK)
    return rc;
  if (opts->rule == SPL_RULE_GIVEN) {
    memcpy(SPL__TOUT(s), opts->tangents, n * d * sizeof(double));
    memcpy(SPL__TIN(s), opts->tangents_in ? opts->tangents_in
                                          : opts->tangents,
           n * d * sizeof(double));
  }
  if ((rc = spl__refresh(s, 0, n - 1, SPL__FITTED, st)) != SPL_OK) return rc;
  s->solved = 1;
  return SPL_OK;
}


static void *default_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  (void)ud; (void)osize;
  if (nsize == 0) { free(ptr); return NULL; }
  return realloc(ptr, nsize);
}


spl_code spl__new_block (const double *points, size_t n, size_t d,
                         spl_alloc_fn alloc, void *ud, spl_spline **out,
                         spl_status *st) {
  size_t bytes;
  void *mem;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if (points == NULL || out == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(points ? SPL_FIELD_OUTPUT : SPL_FIELD_POINTS,
                             SPL_ITEM_NONE, 0),
                     NULL, "points and out must not be NULL");
  if ((rc = spl__check_shape(n, d, st)) != SPL_OK) return rc;
  bytes = spl_size(n, d);
  if (alloc == NULL) alloc = default_alloc;
  if ((mem = alloc(ud, NULL, 0, bytes)) == NULL)
    return spl__fail(st, SPL_ENOMEM, spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0),
                     NULL, "out of memory: %zu bytes for %zu points", bytes,
                     n);
  if ((rc = spl_place(mem, bytes, n, d, &s, st)) != SPL_OK) {
    alloc(ud, mem, bytes, 0);
    return rc;
  }
  s->alloc = alloc;
  s->ud = ud;
  memcpy(SPL__POINTS(s), points, n * d * sizeof(double));
  *out = s;
  return SPL_OK;
}


spl_code spl_fit (const double *points, size_t n, size_t d,
                  const spl_fit_opts *opts, spl_alloc_fn alloc, void *ud,
                  spl_spline **out, spl_status *st) {
  spl_code rc;
  if ((rc = spl__new_block(points, n, d, alloc, ud, out, st)) != SPL_OK)
    return rc;
  if ((rc = spl_solve(*out, opts, st)) != SPL_OK) {
    spl_free(*out);
    *out = NULL;
  }
  return rc;
}


spl_code spl_knots_for (const double *points, size_t n, size_t d,
                        const spl_fit_opts *opts, double *knots,
                        spl_status *st) {
  spl_fit_opts def;
  spl_code rc;
  if (points == NULL || knots == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(points ? SPL_FIELD_OUTPUT : SPL_FIELD_POINTS,
                             SPL_ITEM_NONE, 0),
                     NULL, "points and knots must not be NULL");
  if ((rc = spl__check_shape(n, d, st)) != SPL_OK) return rc;
  if (opts == NULL) { def = spl_fit_opts_default(); opts = &def; }
  return spl__make_knots(points, n, d, opts, knots, st);
}
