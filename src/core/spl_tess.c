/*
** spl_tess.c -- tessellation: samples evenly spaced in arc length, a
** polyline within a tolerance of the curve, and a spline split in two.
**
** Flattening subdivides each segment in its normalised parameter u until
** the inner Bezier control points of every piece, P(a) + (b - a)/3 P'(a)
** and P(b) - (b - a)/3 P'(b), lie within the tolerance of the piece's
** chord: the piece lies in the convex hull of its four control points, so
** it is then within the tolerance of the chord. A split writes two blocks
** whose points, knots and tangents (given, as the user's) are those of
** the curve on either side: a cubic is fixed by its ends' points and
** tangents, so each piece is exactly the curve.
*/
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_index.h"
#include "spl_segment.h"
#include "spl_solve.h"
#include "spl_vec.h"

#define FLOOR 1e-10   /* the smallest tolerance, relative to the box's diagonal */
#define DEPTH 40      /* the deepest subdivision of a segment */


spl_code spl_sample_length (const spl_spline *s, const double *cum, size_t m,
                            double *ts, double *points, spl_status *st) {
  spl_cursor cur = SPL_CURSOR_INIT;
  double t0, t1;
  size_t i, n, d;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_DISTANCE, "cum", st)) != SPL_OK)
    return rc;
  if (m < 2)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_COUNT, SPL_ITEM_NONE, 0),
                     NULL, "m must be >= 2, got %zu", m);
  n = s->n;
  d = s->d;
  spl_domain(s, &t0, &t1);
  for (i = 0; i < m; i++) {
    double t = t0 + (t1 - t0) * ((double)i / (double)(m - 1));
    if (i > 0 && i + 1 < m
        && (rc = spl_at_length(s, cum, cum[n - 1] * ((double)i / (double)(m - 1)),
                               &t, st)) != SPL_OK)
      return rc;
    if (i + 1 == m) t = t1;
    if (ts != NULL) ts[i] = t;
    if (points == NULL) continue;
    if (i + 1 == m)  /* exactly the last point (closing, if periodic) */
      memcpy(points + i * d, SPL__POINTS(s) + (n - 1) * d, d * sizeof(double));
    else
      spl_eval(s, t, 0, points + i * d, &cur, NULL);  /* t is in range */
  }
  return SPL_OK;
}


/*
** {======================================================
** Flattening
** =======================================================
*/

typedef struct flat {
  const spl_spline *s;
  const double *C;   /* the segment's u-form coefficients */
  size_t k, d, cap, count;
  double tol;
  double *ts, *points;
} flat;


/* The point and dP/du at u of the current segment (u = 1: its last point,
** exactly). */
static void flat_at (const flat *F, double u, double *p, double *v) {
  size_t j;
  for (j = 0; j < F->d; j++) {
    p[j] = u == 1.0 ? SPL__POINTS(F->s)[(F->k + 1) * F->d + j]
                    : spl__ucubic(F->C + j, F->d, 0, u);
    v[j] = spl__ucubic(F->C + j, F->d, 1, u);
  }
}


static void emit (flat *F, double t, const double *p) {
  if (F->count < F->cap) {
    if (F->ts) F->ts[F->count] = t;
    if (F->points) memcpy(F->points + F->count * F->d, p, F->d * sizeof(double));
  }
  F->count++;
}


static void piece (flat *F, double a, double b, const double *pa,
                   const double *va, const double *pb, const double *vb,
                   int depth) {
  double c1[SPL__GEOM_MAX_D], c2[SPL__GEOM_MAX_D];
  double pm[SPL__GEOM_MAX_D], vm[SPL__GEOM_MAX_D];
  size_t j;
  for (j = 0; j < F->d; j++) {
    c1[j] = pa[j] + (b - a) / 3.0 * va[j];
    c2[j] = pb[j] - (b - a) / 3.0 * vb[j];
  }
  if (depth == 0 || fmax(spl__to_chord(c1, pa, pb, F->d, NULL),
                         spl__to_chord(c2, pa, pb, F->d, NULL)) <= F->tol) {
    const double *T = SPL__KNOTS(F->s);
    emit(F, b == 1.0 ? T[F->k + 1] : T[F->k] + b * (T[F->k + 1] - T[F->k]),
         pb);
    return;
  }
  flat_at(F, 0.5 * (a + b), pm, vm);
  piece(F, a, 0.5 * (a + b), pa, va, pm, vm, depth - 1);
  piece(F, 0.5 * (a + b), b, pm, vm, pb, vb, depth - 1);
}


/* The tolerance: positive, finite, and at least FLOOR of the curve's
** size, below which rounding in the control points is of the order of
** the tolerance and the subdivision would not end in useful time. */
static spl_code check_tolerance (const spl_spline *s, double tol,
                                 spl_status *st) {
  double lo[SPL__GEOM_MAX_D], hi[SPL__GEOM_MAX_D], size;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need_positive(tol, SPL_FIELD_TOLERANCE, "tolerance", st))
         != SPL_OK)
    return rc;
  spl_bounds(s, (size_t)-1, lo, hi, NULL);
  size = spl__norm(lo, hi, s->d);
  if (tol < FLOOR * size)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_TOLERANCE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, tol), NULL,
                     "tolerance %.3g is below the smallest this curve "
                     "allows, %.3g: 1e-10 of its size", tol, FLOOR * size);
  return SPL_OK;
}


spl_code spl_flatten (const spl_spline *s, double tol, double *ts,
                      double *points, size_t cap, size_t *count,
                      spl_status *st) {
  double C[4 * SPL__GEOM_MAX_D], p0[SPL__GEOM_MAX_D], v0[SPL__GEOM_MAX_D];
  double p1[SPL__GEOM_MAX_D], v1[SPL__GEOM_MAX_D];
  flat F;
  spl_code rc;
  if ((rc = check_tolerance(s, tol, st)) != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK)
    return rc;
  F.s = s;
  F.C = C;
  F.d = s->d;
  F.cap = cap;
  F.count = 0;
  F.tol = tol;
  F.ts = ts;
  F.points = points;
  emit(&F, SPL__KNOTS(s)[0], SPL__POINTS(s));
  for (F.k = 0; F.k + 1 < s->n; F.k++) {
    spl__ucoeffs(s, F.k, C, NULL);
    flat_at(&F, 0.0, p0, v0);
    flat_at(&F, 1.0, p1, v1);
    piece(&F, 0.0, 1.0, p0, v0, p1, v1, DEPTH);
  }
  *count = F.count;
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** Splitting
** =======================================================
*/

/* The split's shape: the segment k of t, whether t is knot k, and the
** point counts of the two sides. */
static spl_code split_shape (const spl_spline *s, double t, size_t *k,
                             int *at_knot, size_t *nl, size_t *nr,
                             spl_status *st) {
  const double *T;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK) return rc;
  T = SPL__KNOTS(s);
  if (!(t > T[0] && t < T[s->n - 1]))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_T, SPL_ITEM_NONE, 0, SPL_NO_COORD,
                                   t), NULL,
                     "t must lie inside the domain (%g, %g), got %g", T[0],
                     T[s->n - 1], spl__shown(t));
  *k = spl__find_segment(s, t, NULL);
  *at_knot = t == T[*k];
  *nl = *k + (*at_knot ? 1 : 2);
  *nr = s->n - *k;
  return SPL_OK;
}


spl_code spl_split_size (const spl_spline *s, double t, size_t *left,
                         size_t *right, spl_status *st) {
  size_t k, nl, nr;
  int at_knot;
  spl_code rc;
  if ((rc = split_shape(s, t, &k, &at_knot, &nl, &nr, st)) != SPL_OK
      || (rc = spl__need(left, SPL_FIELD_OUTPUT, "left", st)) != SPL_OK
      || (rc = spl__need(right, SPL_FIELD_OUTPUT, "right", st)) != SPL_OK)
    return rc;
  *left = spl_size(nl, s->d);
  *right = spl_size(nr, s->d);
  return SPL_OK;
}


/* Copy points, knots and both tangents of s's points a..b into o at j. */
static void copy_points (const spl_spline *s, size_t a, size_t b,
                         spl_spline *o, size_t j) {
  const size_t d = s->d, c = b - a + 1;
  memcpy(SPL__KNOTS(o) + j, SPL__KNOTS(s) + a, c * sizeof(double));
  memcpy(SPL__POINTS(o) + j * d, SPL__POINTS(s) + a * d, c * d * sizeof(double));
  memcpy(SPL__TOUT(o) + j * d, SPL__TOUT(s) + a * d, c * d * sizeof(double));
  memcpy(SPL__TIN(o) + j * d, SPL__TIN(s) + a * d, c * d * sizeof(double));
}


/* The point j of o at knot t with point p and both tangents v. */
static void set_point (spl_spline *o, size_t j, double t, const double *p,
                       const double *v, const double *vin) {
  const size_t d = o->d;
  SPL__KNOTS(o)[j] = t;
  memcpy(SPL__POINTS(o) + j * d, p, d * sizeof(double));
  memcpy(SPL__TOUT(o) + j * d, v, d * sizeof(double));
  memcpy(SPL__TIN(o) + j * d, vin, d * sizeof(double));
}


/* o, laid out and filled, made valid: the recipe of user knots and given
** tangents, then the one refresh every block goes through. */
static spl_code seal (spl_spline *o, spl_status *st) {
  spl_fit_opts fo = spl_fit_opts_default();
  spl_code rc;
  fo.param = SPL_PARAM_KNOTS;
  fo.rule = SPL_RULE_GIVEN;
  spl__store_recipe(o, &fo);
  memset(SPL__TIN(o) + o->n * o->d, 0, spl__slack(o->n, o->d) * sizeof(double));
  if ((rc = spl__refresh(o, 0, o->n - 1, SPL__FITTED, st)) != SPL_OK)
    return rc;
  o->solved = 1;
  return SPL_OK;
}


spl_code spl_split (const spl_spline *s, double t, void *mem_left,
                    size_t size_left, void *mem_right, size_t size_right,
                    spl_spline **left, spl_spline **right, spl_status *st) {
  double p[SPL__GEOM_MAX_D], v[SPL__GEOM_MAX_D];
  spl_spline *L, *R;
  size_t k, nl, nr, d;
  int at_knot;
  spl_code rc;
  if (left) *left = NULL;
  if (right) *right = NULL;
  if ((rc = split_shape(s, t, &k, &at_knot, &nl, &nr, st)) != SPL_OK
      || (rc = spl__need(left, SPL_FIELD_OUTPUT, "left", st)) != SPL_OK
      || (rc = spl__need(right, SPL_FIELD_OUTPUT, "right", st)) != SPL_OK
      || (rc = spl_place(mem_left, size_left, nl, s->d, &L, st)) != SPL_OK
      || (rc = spl_place(mem_right, size_right, nr, s->d, &R, st)) != SPL_OK)
    return rc;
  d = s->d;
  spl_eval(s, t, 0, p, NULL, NULL);  /* inside the domain: cannot fail */
  spl_eval(s, t, 1, v, NULL, NULL);
  copy_points(s, 0, k, L, 0);
  if (at_knot) {  /* t is knot k: no new point; its tangents part */
    memcpy(SPL__TOUT(L) + k * d, SPL__TIN(s) + k * d, d * sizeof(double));
    copy_points(s, k, s->n - 1, R, 0);
    memcpy(SPL__TIN(R), SPL__TOUT(s) + k * d, d * sizeof(double));
  }
  else {
    set_point(L, k + 1, t, p, v, v);
    set_point(R, 0, t, p, v, v);
    copy_points(s, k + 1, s->n - 1, R, 1);
  }
  if ((rc = seal(L, st)) != SPL_OK || (rc = seal(R, st)) != SPL_OK) return rc;
  *left = L;
  *right = R;
  return SPL_OK;
}

/* }====================================================== */
