/*
** spl_edit.c -- moving, inserting and removing points of a solved spline.
** Each edit changes the points (and, with the user's knots, the knots),
** then lets spl__refresh recompute what depends on them: a window of
** tangents under a local rule, everything under C2. An edit that fails
** leaves the spline as it was.
*/
#include <math.h>
#include <string.h>

#include "spl_rules.h"
#include "spl_solve.h"


static spl_code check_point (const double *p, size_t d, size_t k,
                             spl_status *st) {
  size_t j;
  if (p == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_POINT, SPL_ITEM_POINT, k),
                     NULL, "the point is NULL");
  for (j = 0; j < d; j++)
    if (!isfinite(p[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_POINT, SPL_ITEM_POINT, k, j,
                                     p[j]), NULL,
                       "point %zu, coordinate %zu is not finite (%g)", k + 1,
                       j + 1, p[j]);
  return SPL_OK;
}


spl_code spl_edit_range (const spl_spline *s, spl_edit_op op, size_t *lo,
                         size_t *hi, spl_status *st) {
  const spl__where at = spl__at(SPL_FIELD_POSITION, SPL_ITEM_NONE, 0);
  size_t n, need;
  int closed;
  spl_code rc;
  if ((rc = spl__check_solved(s, st)) != SPL_OK) return rc;
  if (lo == NULL || hi == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "lo and hi must not be NULL");
  n = s->n;
  closed = s->wrap > 0;  /* a closed curve keeps its closing point */
  switch (op) {
    case SPL_EDIT_SET: *lo = 0; *hi = n - 1; return SPL_OK;
    case SPL_EDIT_INSERT: *lo = closed; *hi = closed ? n - 1 : n;
                          return SPL_OK;
    case SPL_EDIT_REMOVE:
      if (spl_rule_info_of(s->rule) == NULL)  /* an attached block's */
        return spl__fail(st, SPL_EARG,
                         spl__at(SPL_FIELD_RULE, SPL_ITEM_NONE, 0), NULL,
                         "unknown tangent rule %d", (int)s->rule);
      need = spl_rule_info_of(s->rule)->min_points;
      if (closed && need < 3) need = 3;
      if (n <= need)
        return spl__fail(st, SPL_EARG, at, NULL, "cannot remove a point: %zu "
                         "points left, and this spline needs at least %zu",
                         n, need);
      *lo = closed;
      *hi = closed ? n - 2 : n - 1;
      return SPL_OK;
  }
  return spl__fail(st, SPL_EARG, at, NULL, "unknown edit %d", (int)op);
}


/* k within the range of op, or a failure naming both. */
static spl_code check_position (const spl_spline *s, spl_edit_op op,
                                size_t k, spl_status *st) {
  static const char *const what[] = {"point", "insert position", "point"};
  size_t lo, hi;
  const spl_code rc = spl_edit_range(s, op, &lo, &hi, st);
  if (rc != SPL_OK) return rc;
  if (k < lo || k > hi)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_POSITION, SPL_ITEM_POINT, k,
                                   SPL_NO_COORD, (double)k), NULL,
                     "%s %zu is out of range %zu..%zu", what[op], k + 1,
                     lo + 1, hi + 1);
  return SPL_OK;
}


spl_code spl_set_point (spl_spline *s, size_t k, const double *p,
                        spl_status *st) {
  double *P;
  size_t d, twin;
  spl_code rc;
  if ((rc = check_position(s, SPL_EDIT_SET, k, st)) != SPL_OK) return rc;
  d = s->d;
  if ((rc = check_point(p, d, k, st)) != SPL_OK) return rc;
  P = SPL__POINTS(s);
  /* on a periodic curve the first and the last point are one point */
  twin = (s->wrap > 0 && (k == 0 || k == s->n - 1)) ? s->n - 1 - k : k;
  memcpy(SPL__UNDO(s), P + k * d, d * sizeof(double));
  memcpy(P + k * d, p, d * sizeof(double));
  memcpy(P + twin * d, p, d * sizeof(double));
  rc = spl__refresh(s, k, k, SPL__MOVED, st);
  if (rc != SPL_OK) {  /* put the old point back: that fit succeeded */
    memcpy(P + k * d, SPL__UNDO(s), d * sizeof(double));
    memcpy(P + twin * d, SPL__UNDO(s), d * sizeof(double));
    spl__refresh(s, k, k, SPL__MOVED, NULL);
  }
  memset(SPL__UNDO(s), 0, d * sizeof(double));
  return rc;
}


/* Copy n_src items of size w from src to dst, leaving out item `skip` of
** the source (remove) or a hole at `hole` in the destination (insert);
** SIZE_MAX for neither. */
static void splice (double *dst, const double *src, size_t n_src, size_t w,
                    size_t hole, size_t skip) {
  size_t i, o = 0;
  for (i = 0; i < n_src; i++) {
    if (i == skip) continue;
    if (o == hole) o++;
    memcpy(dst + o * w, src + i * w, w * sizeof(double));
    o++;
  }
}


/* The knots, points and both tangents of src into s, with a hole at
** `hole` or without item `skip`. */
static void splice_arrays (spl_spline *s, const spl_spline *src, size_t hole,
                           size_t skip) {
  const size_t n = src->n, d = src->d;
  splice(SPL__KNOTS(s), SPL__KNOTS(src), n, 1, hole, skip);
  splice(SPL__POINTS(s), SPL__POINTS(src), n, d, hole, skip);
  splice(SPL__TOUT(s), SPL__TOUT(src), n, d, hole, skip);
  splice(SPL__TIN(s), SPL__TIN(src), n, d, hole, skip);
}


static spl_code check_insert (const spl_spline *src, size_t k,
                              const double *p, double knot,
                              const double *tangent, spl_status *st) {
  size_t n, d, j;
  spl_code rc;
  if ((rc = check_position(src, SPL_EDIT_INSERT, k, st)) != SPL_OK)
    return rc;
  n = src->n;
  d = src->d;
  if ((rc = check_point(p, d, k, st)) != SPL_OK) return rc;
  if (src->rule == SPL_RULE_GIVEN) {
    if (tangent == NULL)
      return spl__fail(st, SPL_EARG,
                       spl__at(SPL_FIELD_TANGENT, SPL_ITEM_POINT, k), NULL,
                       "the given tangent rule needs a tangent for the "
                       "inserted point");
    for (j = 0; j < d; j++)
      if (!isfinite(tangent[j]))
        return spl__fail(st, SPL_ENONFINITE,
                         spl__at_value(SPL_FIELD_TANGENT, SPL_ITEM_POINT, k,
                                       j, tangent[j]), NULL,
                         "coordinate %zu of the tangent is not finite (%g)",
                         j + 1, tangent[j]);
  }
  if (SPL__FIXED_KNOTS(src)) {
    const double *T = SPL__KNOTS(src);
    const spl__where at = spl__at_value(SPL_FIELD_KNOT, SPL_ITEM_KNOT, k,
                                        SPL_NO_COORD, knot);
    if (isnan(knot) && k > 0 && k < n)  /* none given */
      return spl__fail(st, SPL_EKNOTS, at, NULL, "this spline's knots are "
                       "the caller's: the inserted point needs its knot, "
                       "between %.17g and %.17g", T[k - 1], T[k]);
    if (isnan(knot))
      return spl__fail(st, SPL_EKNOTS, at, NULL, "this spline's knots are "
                       "the caller's: the inserted point needs its knot, %s "
                       "%.17g", k == 0 ? "below" : "above",
                       k == 0 ? T[0] : T[n - 1]);
    if (!isfinite(knot) || (k > 0 && !(knot > T[k - 1]))
        || (k < n && !(knot < T[k])))
      return spl__fail(st, SPL_EKNOTS, at, NULL,
                       "the inserted knot (%g) must lie strictly between its "
                       "neighbours' knots", knot);
    if (!isfinite(k == 0 ? T[n - 1] - knot : knot - T[0]))
      return spl__fail(st, SPL_EKNOTS, at, NULL,
                       "the inserted knot (%g) would make the knots span more "
                       "than the largest double (%g to %g)", knot,
                       k == 0 ? knot : T[0], k == 0 ? T[n - 1] : knot);
  }
  return SPL_OK;
}


spl_code spl_insert_into (const spl_spline *src, size_t k, const double *p,
                          double knot, const double *tangent, void *mem,
                          size_t memsize, spl_spline **out, spl_status *st) {
  size_t d, j;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if ((rc = check_insert(src, k, p, knot, tangent, st)) != SPL_OK) return rc;
  d = src->d;
  if (out == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "out is NULL");
  if ((rc = spl__clone_header(src, src->n + 1, mem, memsize, &s, st))
      != SPL_OK)
    return rc;
  splice_arrays(s, src, k, (size_t)-1);
  SPL__KNOTS(s)[k] = knot;
  memcpy(SPL__POINTS(s) + k * d, p, d * sizeof(double));
  for (j = 0; j < d; j++)
    SPL__TOUT(s)[k * d + j] = SPL__TIN(s)[k * d + j] =
      tangent != NULL ? tangent[j] : 0.0;
  if ((rc = spl__refresh(s, k, k, SPL__RESIZED, st)) != SPL_OK) return rc;
  s->solved = 1;
  *out = s;
  return SPL_OK;
}


spl_code spl_remove_into (const spl_spline *src, size_t k, void *mem,
                          size_t memsize, spl_spline **out, spl_status *st) {
  size_t n;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if ((rc = check_position(src, SPL_EDIT_REMOVE, k, st)) != SPL_OK) return rc;
  n = src->n;
  if (out == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "out is NULL");
  if ((rc = spl__clone_header(src, n - 1, mem, memsize, &s, st)) != SPL_OK)
    return rc;
  splice_arrays(s, src, (size_t)-1, k);
  rc = spl__refresh(s, k > 0 ? k - 1 : 0, k < n - 1 ? k : n - 2, SPL__RESIZED,
                    st);
  if (rc != SPL_OK) return rc;
  s->solved = 1;
  *out = s;
  return SPL_OK;
}


/* Run an _into edit in a new block from the spline's own allocator. */
static spl_code regrow (spl_spline **sp, int insert, size_t k,
                        const double *p, double knot, const double *tangent,
                        spl_status *st) {
  spl_spline *old, *s;
  size_t n_new, bytes;
  void *mem;
  spl_code rc;
  if (sp == NULL || *sp == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "spline is NULL");
  old = *sp;
  rc = insert ? check_insert(old, k, p, knot, tangent, st)
              : check_position(old, SPL_EDIT_REMOVE, k, st);
  if (rc != SPL_OK) return rc;  /* bad input allocates nothing */
  if (old->alloc == NULL)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_SPLINE, SPL_ITEM_NONE, 0),
                     NULL, "a placed spline cannot be resized: use "
                     "spl_insert_into or spl_remove_into");
  n_new = insert ? old->n + 1 : old->n - 1;
  if ((bytes = spl_size(n_new, old->d)) == 0)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_SHAPE, SPL_ITEM_NONE, 0),
                     NULL, "%zu points overflow size_t", n_new);
  if ((mem = old->alloc(old->ud, NULL, 0, bytes)) == NULL)
    return spl__fail(st, SPL_ENOMEM, spl__at(SPL_FIELD_NONE, SPL_ITEM_NONE, 0),
                     NULL, "out of memory: %zu bytes", bytes);
  rc = insert ? spl_insert_into(old, k, p, knot, tangent, mem, bytes, &s, st)
              : spl_remove_into(old, k, mem, bytes, &s, st);
  if (rc != SPL_OK) {
    old->alloc(old->ud, mem, bytes, 0);
    return rc;
  }
  s->alloc = old->alloc;
  s->ud = old->ud;
  spl_free(old);
  *sp = s;
  return SPL_OK;
}


spl_code spl_insert (spl_spline **sp, size_t k, const double *p, double knot,
                     const double *tangent, spl_status *st) {
  return regrow(sp, 1, k, p, knot, tangent, st);
}


spl_code spl_remove (spl_spline **sp, size_t k, spl_status *st) {
  return regrow(sp, 0, k, NULL, 0.0, NULL, st);
}
