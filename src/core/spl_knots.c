/*
** spl_knots.c -- parameterisations: the knots T_1 < ... < T_n.
** docs/math.md, "Parameterisations". The segment
** lengths used everywhere else are the differences of the stored knots, so
** evaluation and the solve see exactly the same h.
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_knots.h"
#include "spl_vec.h"


/* Why coordinate j of point i (0-based), x, is refused. Out of line: the
** check runs once per coordinate of every fit, and building the status's
** place for each (a call into spl_status.c) cost a fit ~5%. */
static spl_code bad_point (size_t i, size_t j, double x, spl_status *st) {
  const spl__where at = spl__at_value(SPL_FIELD_POINTS, SPL_ITEM_POINT, i, j,
                                      x);
  if (!isfinite(x))
    return spl__fail(st, SPL_ENONFINITE, at, NULL,
                     "point %zu, coordinate %zu is not finite (%g)", i + 1,
                     j + 1, x);
  return spl__fail(st, SPL_ENONFINITE, at, NULL,
                   "point %zu, coordinate %zu (%g) is too large: "
                   "coordinates must lie within +-%g", i + 1, j + 1, x,
                   SPL__MAX_COORD);
}


/* Every coordinate within +-SPL__MAX_COORD (one test: NaN fails it too),
** else the first that is not. In blocks tested without a branch per
** coordinate (a loop the compiler vectorises: a fit reads every point
** here once more), a failing block searched again for its first. */
#define CHECK_BLOCK 64

static spl_code check_points (const double *p, size_t n, size_t d,
                              spl_status *st) {
  const size_t count = n * d;
  size_t at, i;
  for (at = 0; at < count; at += CHECK_BLOCK) {
    const size_t end = count - at < CHECK_BLOCK ? count : at + CHECK_BLOCK;
    int bad = 0;
    for (i = at; i < end; i++) bad |= !(fabs(p[i]) <= SPL__MAX_COORD);
    if (bad)
      for (i = at; i < end; i++)
        if (!(fabs(p[i]) <= SPL__MAX_COORD))
          return bad_point(i / d, i % d, p[i], st);
  }
  return SPL_OK;
}


/* Evaluation, periodic wrapping and the smoother's scaling all use the
** domain T_n - T_1 as a number: knots whose every segment is finite can
** still span more than the largest double. */
static spl_code check_domain (const double *knots, size_t n, spl_field field,
                              spl_status *st) {
  if (isfinite(knots[n - 1] - knots[0])) return SPL_OK;
  return spl__fail(st, SPL_ENONFINITE, spl__at(field, SPL_ITEM_NONE, 0), NULL,
                   "the knots span more than the largest double (%g to %g)",
                   knots[0], knots[n - 1]);
}


/* Where knot i is, for a failure (only then: as bad_point). */
static spl__where knot_at (size_t i, double v) {
  return spl__at_value(SPL_FIELD_KNOTS, SPL_ITEM_KNOT, i, SPL_NO_COORD, v);
}


static spl_code given_knots (const double *k, size_t n, double *knots,
                             spl_status *st) {
  size_t i;
  if (k == NULL)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_KNOTS, SPL_ITEM_NONE, 0),
                     NULL, "knots expected (opts.knots is NULL)");
  for (i = 0; i < n; i++) {
    if (!isfinite(k[i]))
      return spl__fail(st, SPL_ENONFINITE, knot_at(i, k[i]), NULL,
                       "knot %zu is not finite (%g)", i + 1, k[i]);
    if (i > 0 && !(k[i] > k[i - 1]))
      return spl__fail(st, SPL_EKNOTS, knot_at(i, k[i]), NULL,
                       "knots must be strictly increasing: knot %zu (%g) "
                       "<= knot %zu (%g)%s", i + 1, k[i], i, k[i - 1],
                       k[i] == k[i - 1] ? " (spline.smooth takes repeated "
                       "knots)" : "");
    if (i > 0 && !isfinite(k[i] - k[i - 1]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at(SPL_FIELD_KNOTS, SPL_ITEM_SEGMENT, i - 1), NULL,
                       "segment %zu has an infinite length (knots %g to %g)",
                       i, k[i - 1], k[i]);
    knots[i] = k[i];
  }
  return check_domain(knots, n, SPL_FIELD_KNOTS, st);
}


/* Near-duplicate points: two points whose every coordinate differs by at
** most this many units in the last place of that coordinate differ only by
** rounding, so their chord says nothing about the curve: the segment counts
** as zero-length. Per coordinate, so that an axis of order 1e-8 beside one
** of order 1e8 keeps its meaning. */
#define SPL__DUP_ULPS 16.0


static int near_duplicate (const double *p, size_t k, size_t d) {
  size_t j;
  for (j = 0; j < d; j++) {
    const double a = p[k * d + j], b = p[(k + 1) * d + j];
    const double m = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (!(fabs(b - a) <= SPL__DUP_ULPS * DBL_EPSILON * m))
      return 0;
  }
  return 1;
}


/* Whether segment k's two points are one for the parameterisation: no
** chord (len, their distance, is 0) or one lost to rounding. */
static int coincide (const double *p, size_t k, size_t d, double len) {
  return len == 0.0 || near_duplicate(p, k, d);
}

int spl__points_coincide (const double *points, size_t n, size_t d) {
  size_t k;
  for (k = 0; k + 1 < n; k++)
    if (coincide(points, k, d, spl__norm(points + (k + 1) * d,
                                         points + k * d, d)))
      return 1;
  return 0;
}


#if defined(__GNUC__)
#define SPL__ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define SPL__ALWAYS_INLINE inline
#endif

/* The parameter length of segment k (0-based) from its two points. With
** ties (smoothing) a zero length is no error: the two observations share a
** parameter value, as repeated given knots do. Inline in sum_knots' loop,
** where its tests of o->param are hoisted and the common case is a few
** instructions: out of line it cost a 3-D fit of 1e6 points 5%. */
SPL__ALWAYS_INLINE static spl_code segment_length (const spl_fit_opts *o, const double *p,
                                size_t d, size_t k, int ties, double *h,
                                spl_status *st) {
  double len, t;
  /* |dP|^0 is 1 whatever dP is, repeated points included: uniform */
  if (o->param == SPL_PARAM_UNIFORM
      || (o->param == SPL_PARAM_POWER && o->alpha == 0.0)) {
    *h = 1.0;
    return SPL_OK;
  }
  if (o->param == SPL_PARAM_LENGTHS) {
    t = o->lengths[k];
    if (ties && t == 0.0) {
      *h = 0.0;
      return SPL_OK;
    }
    if (!(t > 0.0) || !isfinite(t))
      return spl__fail(st, SPL_EZEROLEN,
                       spl__at_value(SPL_FIELD_LENGTHS, SPL_ITEM_SEGMENT, k,
                                     SPL_NO_COORD, t), NULL,
                       "segment %zu has length %g: lengths must be positive "
                       "and finite", k + 1, t);
    *h = t;
    return SPL_OK;
  }
  len = spl__norm(p + (k + 1) * d, p + k * d, d);
  if (ties && coincide(p, k, d, len)) {
    *h = 0.0;
    return SPL_OK;
  }
  if (coincide(p, k, d, len))
    return spl__fail(st, SPL_EZEROLEN,
                     spl__at(SPL_FIELD_POINTS, SPL_ITEM_SEGMENT, k), NULL,
                     "segment %zu has zero length: points %zu and %zu "
                     "coincide", k + 1, k + 1, k + 2);
  if (!isfinite(len))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at(SPL_FIELD_POINTS, SPL_ITEM_SEGMENT, k), NULL,
                     "segment %zu has a chord too long to represent "
                     "(points %zu and %zu)", k + 1, k + 1, k + 2);
  switch (o->param) {
    case SPL_PARAM_CENTRIPETAL: t = sqrt(len); break;
    case SPL_PARAM_POWER: t = pow(len, o->alpha); break;
    default: t = len; break;
  }
  if (!(t > 0.0) || !isfinite(t))
    return spl__fail(st, SPL_EZEROLEN,
                     spl__at_value(SPL_FIELD_PARAM, SPL_ITEM_SEGMENT, k,
                                   SPL_NO_COORD, t), NULL,
                     "segment %zu has length %g: |P_%zu - P_%zu|^%g is not "
                     "a positive finite number", k + 1, t, k + 2, k + 1,
                     o->param == SPL_PARAM_POWER ? o->alpha : 1.0);
  *h = t;
  return SPL_OK;
}


/* knots[k + 1] = knots[k] + h_k from knots[0] = t0, in place. When
** changed is not NULL, knots holds the knots of before, and changed[0..1]
** receives the first and last segment whose length differs from before in
** any bit (first > last: none), so that an edit recomputes exactly the
** tangents a fresh fit would compute differently. ties: as
** segment_length's (a length that rounding loses stays an error). */
static spl_code sum_knots (const double *points, size_t n, size_t d,
                           const spl_fit_opts *o, int ties, double *knots,
                           size_t *changed, spl_status *st) {
  /* whose fault a length is: the user's lengths, or the points */
  const spl_field from = o->param == SPL_PARAM_LENGTHS ? SPL_FIELD_LENGTHS
                                                       : SPL_FIELD_POINTS;
  double before = knots[0];  /* the old knot k, once knot k is new */
  spl_code rc;
  size_t k;
  if (changed) changed[0] = n, changed[1] = 0;
  knots[0] = o->t0;
  for (k = 0; k + 1 < n; k++) {
    const double old_next = knots[k + 1];
    double h = 0.0;
    if ((rc = segment_length(o, points, d, k, ties, &h, st)) != SPL_OK)
      return rc;
    knots[k + 1] = knots[k] + h;
    if (!isfinite(knots[k + 1]))
      return spl__fail(st, SPL_ENONFINITE, spl__at(from, SPL_ITEM_SEGMENT, k),
                       NULL, "the knots overflow at segment %zu (%g + %g)",
                       k + 1, knots[k], h);
    /* a length lost in rounding against a large knot leaves no segment */
    if (!(knots[k + 1] > knots[k]) && h != 0.0)
      return spl__fail(st, SPL_EZEROLEN, spl__at(from, SPL_ITEM_SEGMENT, k),
                       NULL, "segment %zu (length %g) vanishes against knot "
                       "%g", k + 1, h, knots[k]);
    if (changed && knots[k + 1] - knots[k] != old_next - before) {
      if (k < changed[0]) changed[0] = k;
      changed[1] = k;
    }
    before = old_next;
  }
  return check_domain(knots, n, from, st);
}


/* Smoothing's knots may repeat, but not all be one: then there is
** nothing to smooth along. */
static spl_code check_spread (const double *knots, size_t n,
                              const spl_fit_opts *o, spl_status *st) {
  const int given = o->param == SPL_PARAM_LENGTHS;
  if (n < 2 || knots[n - 1] > knots[0]) return SPL_OK;
  return spl__fail(st, SPL_EZEROLEN,
                   spl__at(given ? SPL_FIELD_LENGTHS : SPL_FIELD_POINTS,
                           SPL_ITEM_NONE, 0), NULL,
                   "every segment has zero length (%s): the %zu points "
                   "share one parameter value",
                   given ? "the lengths are all 0" : "the points all coincide",
                   n);
}


static spl_code make_knots (const double *points, size_t n, size_t d,
                            const spl_fit_opts *o, int ties, double *knots,
                            spl_status *st) {
  spl_code rc;
  if ((rc = check_points(points, n, d, st)) != SPL_OK) return rc;
  switch (o->param) {
    case SPL_PARAM_KNOTS:
      return given_knots(o->knots, n, knots, st);
    case SPL_PARAM_LENGTHS:
      if (o->lengths == NULL)
        return spl__fail(st, SPL_EARG,
                         spl__at(SPL_FIELD_LENGTHS, SPL_ITEM_NONE, 0), NULL,
                         "lengths expected (opts.lengths is NULL)");
      break;
    case SPL_PARAM_POWER:
      if (!isfinite(o->alpha) || o->alpha < 0.0)
        return spl__fail(st, SPL_EARG,
                         spl__at_value(SPL_FIELD_PARAM, SPL_ITEM_NONE, 0,
                                       SPL_NO_COORD, o->alpha), NULL,
                         "alpha must be a finite number >= 0 (got %g)",
                         o->alpha);
      break;
    case SPL_PARAM_CHORD: case SPL_PARAM_UNIFORM: case SPL_PARAM_CENTRIPETAL:
      break;
    default:
      return spl__fail(st, SPL_EARG,
                       spl__at(SPL_FIELD_PARAM, SPL_ITEM_NONE, 0), NULL,
                       "unknown parameterisation %d", (int)o->param);
  }
  if (!isfinite(o->t0))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_T0, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, o->t0), NULL,
                     "t0 is not finite (%g)", o->t0);
  if ((rc = sum_knots(points, n, d, o, ties, knots, NULL, st)) != SPL_OK)
    return rc;
  return ties ? check_spread(knots, n, o, st) : SPL_OK;
}


spl_code spl__make_knots (const double *points, size_t n, size_t d,
                          const spl_fit_opts *o, double *knots,
                          spl_status *st) {
  return make_knots(points, n, d, o, 0, knots, st);
}


spl_code spl__make_tied_knots (const double *points, size_t n, size_t d,
                               const spl_fit_opts *o, double *knots,
                               spl_status *st) {
  return make_knots(points, n, d, o, 1, knots, st);
}


int spl__knots_agree (const spl_spline *s) {
  const double *T = SPL__KNOTS(s);
  spl_fit_opts o;
  double t;
  size_t k;
  if (SPL__FIXED_KNOTS(s)) return 1;
  memset(&o, 0, sizeof o);
  o.param = s->param;
  o.alpha = s->alpha;
  if (T[0] != s->t0) return 0;
  for (k = 0, t = s->t0; k + 1 < s->n; k++) {
    double h = 0.0;  /* (set on SPL_OK; GCC cannot see it once inline) */
    if (segment_length(&o, SPL__POINTS(s), s->d, k, 0, &h, NULL) != SPL_OK)
      return 0;
    t += h;
    if (T[k + 1] != t) return 0;
  }
  return 1;
}


spl_code spl__knots_again (spl_spline *s, size_t changed[2],
                           spl_status *st) {
  spl_fit_opts o;
  spl_code rc;
  memset(&o, 0, sizeof o);
  o.param = s->param;
  o.alpha = s->alpha;
  o.t0 = s->t0;
  if ((rc = check_points(SPL__POINTS(s), s->n, s->d, st)) != SPL_OK)
    return rc;
  return sum_knots(SPL__POINTS(s), s->n, s->d, &o, 0, SPL__KNOTS(s), changed,
                   st);
}
