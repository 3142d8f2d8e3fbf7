/*
** spl_block.c -- the block: its size, placing it in memory, copying it,
** freeing it, the recipe its header keeps, and read access.
*/
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "spl_block.h"
#include "spl_kinds.h"


size_t spl__index_doubles (size_t n) {
  if (n - 1 > SPL__U32_MAX) return 0;
  return ((n - 1) * sizeof(spl__u32) + sizeof(double) - 1) / sizeof(double);
}


size_t spl_size (size_t n, size_t d) {
  /* doubles: n knots + 2d end values + d undo + 3nd (points, tangents out
  ** and in) + the slack + the index */
  if (n < 2 || d < 1) return 0;
  if (d > (SIZE_MAX / sizeof(double) - 8) / 4) return 0;
  /* (3d + 6)(n + 1) doubles bound everything (slack <= 4.2n, index n/2) */
  if (n + 1 > (SIZE_MAX - SPL__HEADER) / sizeof(double) / (3 * d + 6))
    return 0;
  return SPL__HEADER + (SPL__HEAD_DOUBLES(n, d) + 3 * n * d
                        + spl__slack(n, d) + spl__index_doubles(n))
                       * sizeof(double);
}


spl_code spl__check_shape (size_t n, size_t d, spl_status *st) {
  if (n < 2 || d < 1)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "need n >= 2 points of dimension d >= 1 (got "
                     "n = %zu, d = %zu)", n, d);
  if (spl_size(n, d) == 0)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "%zu points of dimension %zu overflow size_t", n,
                     d);
  return SPL_OK;
}


spl_code spl__check_solved (const spl_spline *s, spl_status *st) {
  if (s == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "spline is NULL");
  if (!s->solved)
    return spl__fail(st, SPL_ESTATE,
                     spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0), NULL,
                     "the spline has not been solved");
  return SPL_OK;
}


spl_code spl__check_mem (const void *mem, spl_spline **out, spl_status *st) {
  if (out != NULL) *out = NULL;
  if (mem == NULL || out == NULL)
    return spl__fail(st, SPL_EARG,
                     spl__at(mem ? SPL_FIELD_OUTPUT : SPL_FIELD_MEMORY,
                             SPL_ITEM_NONE, 0),
                     NULL, "mem and out must not be NULL");
  return SPL_OK;
}


/* 1 if t lies in [lo, hi] or within rounding of it: 4 units in the last
** place of the domain's largest end (t0 + (t1 - t0) * m / m, say). */
static int in_domain (double t, double lo, double hi) {
  const double slack = 4.0 * DBL_EPSILON
                       * (fabs(lo) > fabs(hi) ? fabs(lo) : fabs(hi));
  return t >= lo - slack && t <= hi + slack;
}


spl_code spl__check_range (const spl_spline *s, double t0, double t1,
                           spl_status *st) {
  const double lo = SPL__KNOTS(s)[0], hi = SPL__KNOTS(s)[s->n - 1];
  const int in0 = in_domain(t0, lo, hi);
  if (in0 && in_domain(t1, lo, hi)) return SPL_OK;
  return spl__fail(st, SPL_EDOMAIN,
                   spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                 in0 ? t1 : t0), NULL,
                   "the range [%.17g, %.17g] is not inside the domain "
                   "[%.17g, %.17g]", t0, t1, lo, hi);
}


spl_code spl_place (void *mem, size_t memsize, size_t n, size_t d,
                    spl_spline **out, spl_status *st) {
  const size_t need = spl_size(n, d);
  spl_spline *s;
  spl_code rc;
  if ((rc = spl__check_mem(mem, out, st)) != SPL_OK) return rc;
  if ((rc = spl__check_shape(n, d, st)) != SPL_OK) return rc;
  if (memsize < need)
    return spl__fail(st, SPL_ESIZE,
                     spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0), NULL,
                     "a block of %zu bytes is too small: %zu points of "
                     "dimension %zu need %zu", memsize, n, d, need);
  if ((uintptr_t)mem % SPL__ALIGN != 0)
    return spl__fail(st, SPL_ESIZE,
                     spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0), NULL,
                     "the block is not aligned to %zu bytes", SPL__ALIGN);
  s = (spl_spline *)mem;
  memset(s, 0, SPL__HEADER);
  s->magic = SPL__MAGIC;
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


spl_code spl__clone_header (const spl_spline *src, size_t n, void *mem,
                            size_t memsize, spl_spline **out,
                            spl_status *st) {
  spl_spline *s;
  spl_code rc;
  if ((rc = spl_place(mem, memsize, n, src->d, &s, st)) != SPL_OK) return rc;
  memcpy(s, src, SPL__HEADER);
  s->n = n;
  s->bytes = spl_size(n, src->d);
  s->alloc = NULL;
  s->ud = NULL;
  s->solved = 0;
  memcpy(SPL__ENDVAL(s), SPL__ENDVAL(src), 2 * src->d * sizeof(double));
  memset(SPL__UNDO(s), 0, src->d * sizeof(double));
  *out = s;
  return SPL_OK;
}


spl_code spl_copy (const spl_spline *s, void *mem, size_t memsize,
                   spl_spline **out, spl_status *st) {
  spl_spline *c;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if ((rc = spl__check_solved(s, st)) != SPL_OK
      || (rc = spl__check_mem(mem, out, st)) != SPL_OK)
    return rc;
  if ((rc = spl_place(mem, memsize, s->n, s->d, &c, st)) != SPL_OK)
    return rc;
  memcpy(c->data, s->data, s->bytes - SPL__HEADER);
  memcpy(c, s, SPL__HEADER);
  c->alloc = NULL;
  c->ud = NULL;
  *out = c;
  return SPL_OK;
}


void spl_free (spl_spline *s) {
  if (s != NULL && s->alloc != NULL) s->alloc(s->ud, s, s->bytes, 0);
}


void spl__store_recipe (spl_spline *s, const spl_fit_opts *o) {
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
    if (e[i]->value != NULL && spl__end_has_value(e[i]->kind))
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


/*
** {======================================================
** Read access
** =======================================================
*/

/* NULL asks nothing: counts 0, arrays NULL, options their defaults. */
size_t spl_count (const spl_spline *s) { return s ? s->n : 0; }
size_t spl_dim (const spl_spline *s) { return s ? s->d : 0; }
int spl_is_solved (const spl_spline *s) { return s ? s->solved : 0; }
const double *spl_knots (const spl_spline *s) {
  return s ? SPL__KNOTS(s) : NULL;
}
const double *spl_points (const spl_spline *s) {
  return s ? SPL__POINTS(s) : NULL;
}
const double *spl_tangents_out (const spl_spline *s) {
  return s ? SPL__TOUT(s) : NULL;
}
const double *spl_tangents_in (const spl_spline *s) {
  return s ? SPL__TIN(s) : NULL;
}
spl_param spl_param_of (const spl_spline *s) {
  return s ? s->param : SPL_PARAM_CHORD;
}
spl_rule spl_rule_of (const spl_spline *s) { return s ? s->rule : SPL_RULE_C2; }
spl_extrap spl_extrap_of (const spl_spline *s) {
  return s ? s->extrap : SPL_EXTRAP_CUBIC;
}

spl_end_kind spl_end_of (const spl_spline *s, int last) {
  return s ? s->end_kind[last ? 1 : 0] : SPL_END_NATURAL;
}


void spl_domain (const spl_spline *s, double *t_first, double *t_last) {
  if (t_first) *t_first = s ? SPL__KNOTS(s)[0] : 0.0;
  if (t_last) *t_last = s ? SPL__KNOTS(s)[s->n - 1] : 0.0;
}


void spl_recipe (const spl_spline *s, spl_fit_opts *o) {
  spl_end ends[2];
  if (o == NULL) return;
  memset(o, 0, sizeof *o);
  if (s == NULL) {  /* the defaults, as spl_fit_opts_default gives them */
    o->alpha = 1.0;
    return;
  }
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

/* }====================================================== */
