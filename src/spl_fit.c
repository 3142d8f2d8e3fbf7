/*
** spl_fit.c -- the spline block: size, placement, allocation, the fit, and
** read access.
*/
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "spl_internal.h"


/* Everything the header stores must be aligned in a placed block. */
typedef union {
  double d;
  size_t z;
  void *p;
  spl_alloc_fn f;
} spl__max_align;

#define SPL__ALIGN offsetof(struct { char c; spl__max_align a; }, a)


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


size_t spl__slack (size_t n, size_t d) {
  const size_t need = SPL__SCRATCH_NEED(n);
  return n * d >= need ? 0 : need - n * d;
}


size_t spl_size (size_t n, size_t d) {
  /* doubles: n knots + 2d end values + d undo + 3nd (points, tangents out
  ** and in) + the slack + the index */
  if (n < 2 || d < 1) return 0;
  if (d > (SIZE_MAX / sizeof(double) - 8) / 4) return 0;
  /* (3d + 6)(n + 1) doubles bound everything (slack <= 4.2n, index n/2) */
  if (n + 1 > (SIZE_MAX - SPL__HEADER) / sizeof(double) / (3 * d + 6))
    return 0;
  return SPL__HEADER + (n + 3 * d + 3 * n * d + spl__slack(n, d)
                        + spl__index_doubles(n)) * sizeof(double);
}


spl_code spl__check_shape (size_t n, size_t d, spl_status *st) {
  if (n < 2 || d < 1)
    return spl__fail(st, SPL_EARG, 0,
                     "need n >= 2 points of dimension d >= 1 (got n = %zu, "
                     "d = %zu)", n, d);
  if (spl_size(n, d) == 0)
    return spl__fail(st, SPL_ESIZE, 0,
                     "%zu points of dimension %zu overflow size_t", n, d);
  return SPL_OK;
}


spl_code spl_place (void *mem, size_t memsize, size_t n, size_t d,
                    spl_spline **out, spl_status *st) {
  const size_t need = spl_size(n, d);
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if (mem == NULL || out == NULL)
    return spl__fail(st, SPL_EARG, 0, "mem and out must not be NULL");
  if ((rc = spl__check_shape(n, d, st)) != SPL_OK) return rc;
  if (memsize < need)
    return spl__fail(st, SPL_ESIZE, 0,
                     "a block of %zu bytes is too small: %zu points of "
                     "dimension %zu need %zu", memsize, n, d, need);
  if ((uintptr_t)mem % SPL__ALIGN != 0)
    return spl__fail(st, SPL_ESIZE, 0,
                     "the block is not aligned to %zu bytes", SPL__ALIGN);
  s = (spl_spline *)mem;
  memset(s, 0, SPL__HEADER);
  s->n = n;
  s->d = d;
  s->bytes = need;
  /* defined bytes everywhere a solve may not write */
  memset(SPL__TIN(s) + n * d, 0, spl__slack(n, d) * sizeof(double));
  *out = s;
  return SPL_OK;
}


double *spl_points_buffer (spl_spline *s) {
  return s ? SPL__POINTS(s) : NULL;
}


static int valid_kind (spl_end_kind k) {
  return k >= SPL_END_NATURAL && k <= SPL_END_ANTICYCLIC;
}


static int cyclic (spl_end_kind k) {
  return k == SPL_END_PERIODIC || k == SPL_END_ANTICYCLIC;
}


static spl_code check_end (const spl_end *e, const char *which, size_t d,
                           spl_status *st) {
  size_t j;
  if (!valid_kind(e->kind))
    return spl__fail(st, SPL_EARG, 0, "%s end: unknown end condition %d",
                     which, (int)e->kind);
  if (e->kind != SPL_END_CLAMPED && e->kind != SPL_END_SECOND
      && e->kind != SPL_END_ROW)
    return SPL_OK;
  if (e->value == NULL)
    return spl__fail(st, SPL_EARG, 0, "%s end: value must not be NULL",
                     which);
  for (j = 0; j < d; j++)
    if (!isfinite(e->value[j]))
      return spl__fail(st, SPL_ENONFINITE, j,
                       "%s end: coordinate %zu of the value is not finite "
                       "(%g)", which, j + 1, e->value[j]);
  if (e->kind == SPL_END_ROW) {
    if (!isfinite(e->a) || !isfinite(e->b))
      return spl__fail(st, SPL_ENONFINITE, 0,
                       "%s end: the row's a = %g and b = %g must be finite",
                       which, e->a, e->b);
    if (e->a == 0.0 && e->b == 0.0)
      return spl__fail(st, SPL_ESINGULAR, 0,
                       "%s end: the row a P'_end + b P'_neighbour = r is "
                       "singular (a = 0 and b = 0)", which);
  }
  return SPL_OK;
}


static const char *const rule_names[] = {"c2", "catmullrom", "cardinal",
                                         "kb", "akima", "makima", "pchip",
                                         "given"};


static spl_code check_rule (const spl_fit_opts *o, size_t n, size_t d,
                            spl_status *st) {
  static const char *const tcb[3] = {"tension", "continuity", "bias"};
  const double v[3] = {o->tension, o->continuity, o->bias};
  size_t i;
  if (o->rule < SPL_RULE_C2 || o->rule > SPL_RULE_GIVEN)
    return spl__fail(st, SPL_EARG, 0, "unknown tangent rule %d",
                     (int)o->rule);
  for (i = 0; i < 3; i++)
    if (!isfinite(v[i]))
      return spl__fail(st, SPL_ENONFINITE, 0,
                       "%s must be a finite number (got %g)", tcb[i], v[i]);
  if ((o->rule == SPL_RULE_AKIMA || o->rule == SPL_RULE_MAKIMA) && n < 3)
    return spl__fail(st, SPL_EARG, 0, "the %s rule needs at least 3 points "
                     "(got %zu)", rule_names[o->rule], n);
  if (o->rule != SPL_RULE_C2 && o->first.kind == SPL_END_ANTICYCLIC)
    return spl__fail(st, SPL_EARG, 0, "anticyclic ends need the c2 rule "
                     "(got %s)", rule_names[o->rule]);
  if (o->rule == SPL_RULE_GIVEN) {
    const double *t[2];
    size_t w;
    t[0] = o->tangents;
    t[1] = o->tangents_in;
    if (t[0] == NULL)
      return spl__fail(st, SPL_EARG, 0, "the given rule needs tangents "
                       "(opts.tangents is NULL)");
    for (w = 0; w < 2; w++)
      for (i = 0; t[w] != NULL && i < n * d; i++)
        if (!isfinite(t[w][i]))
          return spl__fail(st, SPL_ENONFINITE, i / d,
                           "%s tangent %zu, coordinate %zu is not finite "
                           "(%g)", w ? "arriving" : "given", i / d + 1,
                           i % d + 1, t[w][i]);
  }
  return SPL_OK;
}


static spl_code check_opts (const spl_fit_opts *o, size_t n, size_t d,
                            spl_status *st) {
  spl_code rc;
  if ((rc = check_end(&o->first, "first", d, st)) != SPL_OK) return rc;
  if ((rc = check_end(&o->last, "last", d, st)) != SPL_OK) return rc;
  if ((cyclic(o->first.kind) || cyclic(o->last.kind))
      && o->first.kind != o->last.kind)
    return spl__fail(st, SPL_EARG, 0,
                     "periodic and anticyclic ends must be set at both ends");
  if (o->first.kind == SPL_END_PERIODIC && n < 3)
    return spl__fail(st, SPL_EPERIODIC, 0,
                     "periodic ends need at least 3 points (got %zu)", n);
  if (o->extrapolate < SPL_EXTRAP_CUBIC || o->extrapolate > SPL_EXTRAP_ERROR)
    return spl__fail(st, SPL_EARG, 0, "unknown extrapolation %d",
                     (int)o->extrapolate);
  return check_rule(o, n, d, st);
}


/* Periodic: the last point must equal the first. Equal within rounding
** (64 ulps of the largest coordinate, so that points computed as cos 2pi,
** sin 2pi close the curve) is snapped to exactly equal. */
static spl_code close_curve (double *P, size_t n, size_t d, spl_status *st) {
  double scale = 0.0, tol;
  size_t i, j;
  for (i = 0; i < n * d; i++)
    if (fabs(P[i]) > scale) scale = fabs(P[i]);
  tol = 64.0 * 2.220446049250313e-16 * scale;
  for (j = 0; j < d; j++) {
    const double gap = P[(n - 1) * d + j] - P[j];
    if (!(fabs(gap) <= tol))
      return spl__fail(st, SPL_EPERIODIC, n - 1,
                       "periodic ends need the last point equal to the "
                       "first: point %zu differs from point 1 by %g in "
                       "coordinate %zu", n, gap, j + 1);
  }
  memcpy(P + (n - 1) * d, P, d * sizeof(double));
  return SPL_OK;
}


/* Keep what a refit needs: the options minus the borrowed arrays. */
static void store_recipe (spl_spline *s, const spl_fit_opts *o) {
  const spl_end *e[2];
  int i;
  e[0] = &o->first;
  e[1] = &o->last;
  s->param = o->param;
  s->alpha = o->alpha;
  s->t0 = o->t0;
  s->extrap = o->extrapolate;
  s->rule = o->rule;
  s->tension = o->tension;
  s->continuity = o->continuity;
  s->bias = o->bias;
  s->wrap = o->first.kind == SPL_END_PERIODIC ? 1
          : o->first.kind == SPL_END_ANTICYCLIC ? -1 : 0;
  memset(SPL__UNDO(s), 0, s->d * sizeof(double));
  for (i = 0; i < 2; i++) {
    double *v = SPL__ENDVAL(s) + i * s->d;
    s->end_kind[i] = e[i]->kind;
    s->end_a[i] = e[i]->a;
    s->end_b[i] = e[i]->b;
    if (e[i]->value != NULL
        && (e[i]->kind == SPL_END_CLAMPED || e[i]->kind == SPL_END_SECOND
            || e[i]->kind == SPL_END_ROW))
      memcpy(v, e[i]->value, s->d * sizeof(double));
    else
      memset(v, 0, s->d * sizeof(double));
  }
}


void spl__ends_of (const spl_spline *s, spl_end ends[2]) {
  int i;
  for (i = 0; i < 2; i++) {
    ends[i].kind = s->end_kind[i];
    ends[i].a = s->end_a[i];
    ends[i].b = s->end_b[i];
    ends[i].value = SPL__ENDVAL(s) + i * s->d;
  }
}


spl_code spl__knots_again (spl_spline *s, spl_status *st) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_code rc;
  o.param = s->param;
  o.alpha = s->alpha;
  o.t0 = s->t0;
  rc = spl__make_knots(SPL__POINTS(s), s->n, s->d, &o, SPL__KNOTS(s), st);
  if (rc == SPL_OK) spl__build_index(s);
  return rc;
}


spl_code spl_solve (spl_spline *s, const spl_fit_opts *opts,
                    spl_status *st) {
  spl_fit_opts def;
  spl_code rc;
  size_t n, d;
  if (s == NULL) return spl__fail(st, SPL_EARG, 0, "spline is NULL");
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
  store_recipe(s, opts);
  if (opts->first.kind == SPL_END_PERIODIC) {  /* snap, then lengths again */
    if ((rc = close_curve(SPL__POINTS(s), n, d, st)) != SPL_OK) return rc;
    if (!SPL__FIXED_KNOTS(s) && (rc = spl__knots_again(s, st)) != SPL_OK)
      return rc;
  }
  if (opts->rule == SPL_RULE_GIVEN) {
    memcpy(SPL__TOUT(s), opts->tangents, n * d * sizeof(double));
    memcpy(SPL__TIN(s), opts->tangents_in ? opts->tangents_in
                                          : opts->tangents,
           n * d * sizeof(double));
  }
  if ((rc = spl__refresh(s, 0, n - 1, 1, st)) != SPL_OK) return rc;
  spl__build_index(s);
  s->solved = 1;
  return SPL_OK;
}


static void *default_alloc (void *ud, void *ptr, size_t osize, size_t nsize) {
  (void)ud; (void)osize;
  if (nsize == 0) { free(ptr); return NULL; }
  return realloc(ptr, nsize);
}


spl_code spl_fit (const double *points, size_t n, size_t d,
                  const spl_fit_opts *opts, spl_alloc_fn alloc, void *ud,
                  spl_spline **out, spl_status *st) {
  size_t bytes;
  void *mem;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if (points == NULL || out == NULL)
    return spl__fail(st, SPL_EARG, 0, "points and out must not be NULL");
  if ((rc = spl__check_shape(n, d, st)) != SPL_OK) return rc;
  bytes = spl_size(n, d);
  if (alloc == NULL) alloc = default_alloc;
  if ((mem = alloc(ud, NULL, 0, bytes)) == NULL)
    return spl__fail(st, SPL_ENOMEM, 0,
                     "out of memory: %zu bytes for %zu points", bytes, n);
  if ((rc = spl_place(mem, bytes, n, d, &s, st)) != SPL_OK) {
    alloc(ud, mem, bytes, 0);
    return rc;
  }
  s->alloc = alloc;
  s->ud = ud;
  memcpy(SPL__POINTS(s), points, n * d * sizeof(double));
  if ((rc = spl_solve(s, opts, st)) != SPL_OK) {
    alloc(ud, mem, bytes, 0);
    return rc;
  }
  *out = s;
  return SPL_OK;
}


void spl_free (spl_spline *s) {
  if (s != NULL && s->alloc != NULL) s->alloc(s->ud, s, s->bytes, 0);
}


size_t spl_count (const spl_spline *s) { return s->n; }
size_t spl_dim (const spl_spline *s) { return s->d; }
int spl_is_solved (const spl_spline *s) { return s->solved; }
const double *spl_knots (const spl_spline *s) { return SPL__KNOTS(s); }
const double *spl_points (const spl_spline *s) { return SPL__POINTS(s); }
const double *spl_tangents_out (const spl_spline *s) { return SPL__TOUT(s); }
const double *spl_tangents_in (const spl_spline *s) { return SPL__TIN(s); }
spl_param spl_param_of (const spl_spline *s) { return s->param; }
spl_rule spl_rule_of (const spl_spline *s) { return s->rule; }
spl_extrap spl_extrap_of (const spl_spline *s) { return s->extrap; }

spl_end_kind spl_end_of (const spl_spline *s, int last) {
  return s->end_kind[last ? 1 : 0];
}

void spl_recipe (const spl_spline *s, spl_fit_opts *o) {
  spl_end ends[2];
  *o = spl_fit_opts_default();
  o->param = SPL__FIXED_KNOTS(s) ? SPL_PARAM_KNOTS : s->param;
  o->knots = SPL__KNOTS(s);
  o->alpha = s->alpha;
  o->t0 = s->t0;
  spl__ends_of(s, ends);
  o->first = ends[0];
  o->last = ends[1];
  o->extrapolate = s->extrap;
  o->rule = s->rule;
  o->tension = s->tension;
  o->continuity = s->continuity;
  o->bias = s->bias;
  if (s->rule == SPL_RULE_GIVEN) {
    o->tangents = SPL__TOUT(s);
    o->tangents_in = SPL__TIN(s);
  }
}


void spl_domain (const spl_spline *s, double *t_first, double *t_last) {
  if (t_first) *t_first = SPL__KNOTS(s)[0];
  if (t_last) *t_last = SPL__KNOTS(s)[s->n - 1];
}

spl_code spl_coeffs (const spl_spline *s, size_t k, double *B) {
  if (s == NULL || B == NULL || !s->solved || k + 1 >= s->n) return SPL_EARG;
  spl__segment_coeffs(s, k, B);
  return SPL_OK;
}
