/*
** spl_edit.c -- moving, inserting and removing points of a solved spline.
** Each edit changes the points (and, with the user's knots, the knots),
** then lets spl__refresh recompute what depends on them: a window of
** tangents under a local rule, everything under C2. An edit that fails
** leaves the spline as it was.
*/
#include <math.h>
#include <string.h>

#include "spl_internal.h"


static spl_code check_solved (const spl_spline *s, spl_status *st) {
  if (s == NULL) return spl__fail(st, SPL_EARG, 0, "spline is NULL");
  if (!s->solved)
    return spl__fail(st, SPL_ESTATE, 0, "the spline has not been solved");
  return SPL_OK;
}


static spl_code check_point (const double *p, size_t d, size_t k,
                             spl_status *st) {
  size_t j;
  if (p == NULL) return spl__fail(st, SPL_EARG, k, "the point is NULL");
  for (j = 0; j < d; j++)
    if (!isfinite(p[j]))
      return spl__fail(st, SPL_ENONFINITE, k,
                       "point %zu, coordinate %zu is not finite (%g)", k + 1,
                       j + 1, p[j]);
  return SPL_OK;
}


static spl_code out_of_range (spl_status *st, const char *what, size_t k,
                              size_t lo, size_t hi) {
  return spl__fail(st, SPL_EARG, k, "%s %zu is out of range %zu..%zu", what,
                   k + 1, lo + 1, hi + 1);
}


spl_code spl_set_point (spl_spline *s, size_t k, const double *p,
                        spl_status *st) {
  const size_t d = s ? s->d : 0;
  double *P;
  size_t twin;
  spl_code rc;
  if ((rc = check_solved(s, st)) != SPL_OK) return rc;
  if (k >= s->n) return out_of_range(st, "point", k, 0, s->n - 1);
  if ((rc = check_point(p, d, k, st)) != SPL_OK) return rc;
  P = SPL__POINTS(s);
  /* on a periodic curve the first and the last point are one point */
  twin = (s->wrap > 0 && (k == 0 || k == s->n - 1)) ? s->n - 1 - k : k;
  memcpy(SPL__UNDO(s), P + k * d, d * sizeof(double));
  memcpy(P + k * d, p, d * sizeof(double));
  memcpy(P + twin * d, p, d * sizeof(double));
  rc = spl__refresh(s, k, k, 0, st);
  if (rc != SPL_OK) {  /* put the old point back: that fit succeeded */
    memcpy(P + k * d, SPL__UNDO(s), d * sizeof(double));
    memcpy(P + twin * d, SPL__UNDO(s), d * sizeof(double));
    spl__refresh(s, k, k, 0, NULL);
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


/* A new unsolved block in mem with src's recipe and n points. */
static spl_code clone_header (const spl_spline *src, size_t n, void *mem,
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
  memcpy(SPL__ENDVAL(s), SPL__ENDVAL(src), 3 * src->d * sizeof(double));
  *out = s;
  return SPL_OK;
}


static spl_code check_insert (const spl_spline *src, size_t k,
                              const double *p, double knot,
                              const double *tangent, spl_status *st) {
  size_t n, d, lo, hi, j;
  spl_code rc;
  if ((rc = check_solved(src, st)) != SPL_OK) return rc;
  n = src->n;
  d = src->d;
  lo = src->wrap > 0 ? 1 : 0;  /* a closed curve keeps its closing point */
  hi = src->wrap > 0 ? n - 1 : n;
  if (k < lo || k > hi)
    return spl__fail(st, SPL_EARG, k, "insert position %zu is out of range "
                     "%zu..%zu", k + 1, lo + 1, hi + 1);
  if ((rc = check_point(p, d, k, st)) != SPL_OK) return rc;
  if (src->rule == SPL_RULE_GIVEN) {
    if (tangent == NULL)
      return spl__fail(st, SPL_EARG, k, "the given tangent rule needs a "
                       "tangent for the inserted point");
    for (j = 0; j < d; j++)
      if (!isfinite(tangent[j]))
        return spl__fail(st, SPL_ENONFINITE, k, "coordinate %zu of the "
                         "tangent is not finite (%g)", j + 1, tangent[j]);
  }
  if (SPL__FIXED_KNOTS(src)) {
    const double *T = SPL__KNOTS(src);
    if (!isfinite(knot) || (k > 0 && !(knot > T[k - 1]))
        || (k < n && !(knot < T[k])))
      return spl__fail(st, SPL_EKNOTS, k, "the inserted knot (%g) must lie "
                       "strictly between its neighbours' knots", knot);
  }
  return SPL_OK;
}


static spl_code check_remove (const spl_spline *src, size_t k,
                              spl_status *st) {
  size_t need, lo, hi;
  spl_code rc;
  if ((rc = check_solved(src, st)) != SPL_OK) return rc;
  need = (src->rule == SPL_RULE_AKIMA || src->rule == SPL_RULE_MAKIMA
          || src->wrap > 0) ? 3 : 2;
  if (src->n <= need)
    return spl__fail(st, SPL_EARG, k, "cannot remove a point: %zu points "
                     "left, and this spline needs at least %zu", src->n,
                     need);
  lo = src->wrap > 0 ? 1 : 0;  /* never the closing point */
  hi = src->wrap > 0 ? src->n - 2 : src->n - 1;
  if (k < lo || k > hi) return out_of_range(st, "point", k, lo, hi);
  return SPL_OK;
}


spl_code spl_insert_into (const spl_spline *src, size_t k, const double *p,
                          double knot, const double *tangent, void *mem,
                          size_t memsize, spl_spline **out, spl_status *st) {
  size_t n, d, j;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if ((rc = check_insert(src, k, p, knot, tangent, st)) != SPL_OK) return rc;
  n = src->n;
  d = src->d;
  if (out == NULL) return spl__fail(st, SPL_EARG, 0, "out is NULL");
  if ((rc = clone_header(src, n + 1, mem, memsize, &s, st)) != SPL_OK)
    return rc;
  splice(SPL__KNOTS(s), SPL__KNOTS(src), n, 1, k, (size_t)-1);
  splice(SPL__POINTS(s), SPL__POINTS(src), n, d, k, (size_t)-1);
  splice(SPL__TOUT(s), SPL__TOUT(src), n, d, k, (size_t)-1);
  splice(SPL__TIN(s), SPL__TIN(src), n, d, k, (size_t)-1);
  SPL__KNOTS(s)[k] = knot;
  memcpy(SPL__POINTS(s) + k * d, p, d * sizeof(double));
  for (j = 0; j < d; j++)
    SPL__TOUT(s)[k * d + j] = SPL__TIN(s)[k * d + j] =
      tangent != NULL ? tangent[j] : 0.0;
  if ((rc = spl__refresh(s, k, k, 0, st)) != SPL_OK) return rc;
  if (SPL__FIXED_KNOTS(s)) spl__build_index(s);  /* else refresh rebuilt it */
  s->solved = 1;
  *out = s;
  return SPL_OK;
}


spl_code spl_remove_into (const spl_spline *src, size_t k, void *mem,
                          size_t memsize, spl_spline **out, spl_status *st) {
  size_t n, d;
  spl_spline *s;
  spl_code rc;
  if (out != NULL) *out = NULL;
  if ((rc = check_remove(src, k, st)) != SPL_OK) return rc;
  n = src->n;
  d = src->d;
  if (out == NULL) return spl__fail(st, SPL_EARG, 0, "out is NULL");
  if ((rc = clone_header(src, n - 1, mem, memsize, &s, st)) != SPL_OK)
    return rc;
  splice(SPL__KNOTS(s), SPL__KNOTS(src), n, 1, (size_t)-1, k);
  splice(SPL__POINTS(s), SPL__POINTS(src), n, d, (size_t)-1, k);
  splice(SPL__TOUT(s), SPL__TOUT(src), n, d, (size_t)-1, k);
  splice(SPL__TIN(s), SPL__TIN(src), n, d, (size_t)-1, k);
  rc = spl__refresh(s, k > 0 ? k - 1 : 0, k < n - 1 ? k : n - 2, 0, st);
  if (rc != SPL_OK) return rc;
  if (SPL__FIXED_KNOTS(s)) spl__build_index(s);  /* else refresh rebuilt it */
  s->solved = 1;
  *out = s;
  return SPL_OK;
}


/* Run an _into edit in a new block from the spline's own allocator. */
static spl_code regrow (spl_spline **sp, size_t n_new, int insert, size_t k,
                        const double *p, double knot, const double *tangent,
                        spl_status *st) {
  spl_spline *old, *s;
  size_t bytes;
  void *mem;
  spl_code rc;
  if (sp == NULL || *sp == NULL)
    return spl__fail(st, SPL_EARG, 0, "spline is NULL");
  old = *sp;
  rc = insert ? check_insert(old, k, p, knot, tangent, st)
              : check_remove(old, k, st);
  if (rc != SPL_OK) return rc;  /* bad input allocates nothing */
  if (old->alloc == NULL)
    return spl__fail(st, SPL_ESIZE, 0, "a placed spline cannot be resized: "
                     "use spl_insert_into or spl_remove_into");
  if ((bytes = spl_size(n_new, old->d)) == 0)
    return spl__fail(st, SPL_ESIZE, 0, "%zu points overflow size_t", n_new);
  if ((mem = old->alloc(old->ud, NULL, 0, bytes)) == NULL)
    return spl__fail(st, SPL_ENOMEM, 0, "out of memory: %zu bytes", bytes);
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
  return regrow(sp, sp && *sp ? (*sp)->n + 1 : 0, 1, k, p, knot, tangent,
                st);
}


spl_code spl_remove (spl_spline **sp, size_t k, spl_status *st) {
  return regrow(sp, sp && *sp ? (*sp)->n - 1 : 0, 0, k, NULL, 0.0, NULL, st);
}
