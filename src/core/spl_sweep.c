/*
** spl_sweep.c -- a 2-D profile swept along a path into a triangle mesh
** (roads, rails, pipes, cables): rings of vertices at points of the path,
** each the profile placed in the frame there (spl_frames' stream, so roll,
** up and closing apply), with normals, texture coordinates and indices.
** docs/math.md, "Sweeps".
**
** Rings. The path is subdivided as spl_flatten subdivides it (each
** segment halved in u until the inner Bezier control points of every
** piece lie within tol of its chord), and further until, over each piece,
**   - the profile's reach r (its largest |p| times the largest scale),
**     turned with the tangent and the frame by an angle a, stays within
**     tol: path departure + 2 r sin^2(a / 4) <= tol (the sagitta of an
**     arc of radius r over a, on top of the path's own);
**   - a profile edge e (the longest, scaled) turned about the tangent by
**     dphi stays within tol: e dphi / 4 <= tol (a twisted flat quad's
**     triangles leave the exact ruled surface by about that);
**   - a varying scale (scale_by) is linear within tol / r over the piece.
** dphi counts the twist, the roll spline's change, the up mode's turn
** relative to the rotation-minimising frame, and closing at its bound of
** pi over the loop. With a profile of reach 0 and none of these, the rings
** are exactly spl_flatten's points.
**
** Vertices. Ring i's vertex j is P + s (x B + y N) (in 2-D, B is the
** right normal -N and y is dropped). Its normal is D_l x D_v: D_v the
** profile's unit tangent there (from its two edges, or from one edge
** where the profile repeats a point, or hard), D_l the surface's
** derivative along the path from the neighbouring rings (a three-point
** difference in arc length, second order on uneven rings), so that a
** taper, a twist or a bend tilts it as it tilts the surface.
*/
#include <math.h>
#include <string.h>

#include "spl_frames.h"
#include "spl_geometry.h"
#include "spl_knots.h"
#include "spl_segment.h"
#include "spl_vec.h"

#define DEPTH 40    /* the deepest subdivision of a segment, as flatten's */
#define CACHE 256   /* profile vertices whose data is kept on the stack */
#define PI 3.14159265358979323846
#define MAX_INDEX 4294967295.0  /* indices are 32-bit */


/*
** {======================================================
** Vectors
** =======================================================
*/

/* The angle between a and b, 0 when either is zero. */
static double angle3 (const double *a, const double *b) {
  double c[3];
  spl__cross3(a, b, c);
  return atan2(sqrt(spl__dot3(c, c)), spl__dot3(a, b));
}

/* a / |a| into r; 0 (r untouched) for a zero a. */
static int unit3 (const double *a, double *r) {
  const double n = sqrt(spl__dot3(a, a)), k = 1.0 / n;
  if (!(n > 0.0) || !(k > 0.0)) return 0;
  r[0] = a[0] * k; r[1] = a[1] * k; r[2] = a[2] * k;
  return 1;
}

/* }====================================================== */


/*
** {======================================================
** The profile
** =======================================================
*/

/* The profile as swept: q points (a closed profile whose last point is
** not its first gets the first again as point q-1, the seam), nv vertices
** per ring (q, or two per edge when hard). */
typedef struct prof {
  const double *p;
  size_t np, q, nv, d;
  int closed, hard;
  double reach, edge, length;  /* largest |p|, longest edge, total length */
  double area;                 /* signed (closed profiles) */
} prof;

static double px (const prof *P, size_t j) {
  return P->p[2 * (j < P->np ? j : 0)];
}

static double py (const prof *P, size_t j) {
  return P->d == 2 ? 0.0 : P->p[2 * (j < P->np ? j : 0) + 1];
}

static int same (const prof *P, size_t a, size_t b) {
  return px(P, a) == px(P, b) && py(P, a) == py(P, b);
}

static double edge_length (const prof *P, size_t j) {
  return hypot(px(P, j + 1) - px(P, j), py(P, j + 1) - py(P, j));
}

/* The point after (dir > 0) or before j along the profile, across the
** seam of a closed one; 0 at an open end. */
static int neighbour (const prof *P, size_t j, int dir, size_t *out) {
  if (dir > 0) {
    if (j + 1 < P->q) { *out = j + 1; return 1; }
    if (P->closed && P->q > 2) { *out = 1; return 1; }
  }
  else {
    if (j > 0) { *out = j - 1; return 1; }
    if (P->closed && P->q > 2) { *out = P->q - 2; return 1; }
  }
  return 0;
}

/* The nearest point in direction dir that is not where j is. */
static int distinct (const prof *P, size_t j, int dir, size_t *out) {
  size_t n = j, i;
  for (i = 0; i < P->q; i++) {
    if (!neighbour(P, n, dir, &n)) return 0;
    if (!same(P, n, j)) { *out = n; return 1; }
  }
  return 0;
}

/* The unit direction from a to b into t; 0 if they coincide. */
static int towards (const prof *P, size_t a, size_t b, double *t) {
  const double dx = px(P, b) - px(P, a), dy = py(P, b) - py(P, a);
  const double n = hypot(dx, dy);
  if (!(n > 0.0)) return 0;
  t[0] = dx / n;
  t[1] = dy / n;
  return 1;
}

/* The profile's unit tangent at point j: the bisector of its two edges;
** one edge where the profile repeats the point (a corner: the point
** before or after is the same); (1, 0) where the profile has none. */
static void point_tangent (const prof *P, size_t j, double *t) {
  size_t b = 0, f = 0;
  const int hb = neighbour(P, j, -1, &b), hf = neighbour(P, j, 1, &f);
  const int cb = hb && same(P, b, j), cf = hf && same(P, f, j);
  double t1[2], t2[2], n;
  int h1, h2;
  if (cb && !cf && towards(P, j, f, t)) return;
  if (cf && !cb && towards(P, b, j, t)) return;
  h1 = distinct(P, j, -1, &b) && towards(P, b, j, t1);
  h2 = distinct(P, j, 1, &f) && towards(P, j, f, t2);
  t[0] = 1.0;
  t[1] = 0.0;
  if (h1 && h2) {
    t1[0] += t2[0];
    t1[1] += t2[1];
    n = hypot(t1[0], t1[1]);
    if (n > 0.0) { t[0] = t1[0] / n; t[1] = t1[1] / n; }
    else memcpy(t, t2, sizeof t2);  /* a cusp: the edge leaving it */
  }
  else if (h1) memcpy(t, t1, sizeof t1);
  else if (h2) memcpy(t, t2, sizeof t2);
}

/* Vertex j's profile point. */
static size_t point_of (const prof *P, size_t j) {
  return P->hard ? (j + 1) / 2 : j;
}

/* Vertex j's unit tangent: its point's, or (hard) its edge's. */
static void vertex_tangent (const prof *P, size_t j, double *t) {
  if (P->hard && towards(P, j / 2, j / 2 + 1, t)) return;
  point_tangent(P, point_of(P, j), t);
}

/* Edge e's two vertices. */
static size_t edge_start (const prof *P, size_t e) {
  return P->hard ? 2 * e : e;
}

static spl_code read_profile (prof *P, const double *p, size_t np, size_t d,
                              const spl_sweep_opts *o, spl_status *st) {
  size_t j;
  spl_code rc;
  memset(P, 0, sizeof *P);
  if ((rc = spl__need(p, SPL_FIELD_PROFILE, "profile", st)) != SPL_OK)
    return rc;
  if (np < 2)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_PROFILE, SPL_ITEM_NONE,
                                           0), NULL,
                     "a profile needs at least 2 points, got %zu", np);
  for (j = 0; j < 2 * np; j++)
    if (!isfinite(p[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_PROFILE, SPL_ITEM_POINT, j / 2,
                                     j % 2, p[j]), NULL,
                       "profile point %zu: coordinate %zu is not a finite "
                       "number (%g)", j / 2 + 1, j % 2 + 1, spl__shown(p[j]));
  if (o->closed_profile != SPL_PROFILE_AUTO
      && o->closed_profile != SPL_PROFILE_OPEN
      && o->closed_profile != SPL_PROFILE_CLOSED)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_PROFILE, SPL_ITEM_NONE,
                                           0), NULL,
                     "unknown profile closing %d", (int)o->closed_profile);
  P->p = p;
  P->np = np;
  P->d = d;
  P->hard = o->hard != 0;
  {
    const int ends_meet = p[0] == p[2 * np - 2] && p[1] == p[2 * np - 1];
    P->closed = o->closed_profile == SPL_PROFILE_CLOSED
                || (o->closed_profile == SPL_PROFILE_AUTO && ends_meet);
    P->q = P->closed && !ends_meet ? np + 1 : np;
  }
  P->nv = P->hard ? 2 * (P->q - 1) : P->q;
  for (j = 0; j < P->q; j++) {
    const double r = hypot(px(P, j), py(P, j));
    if (r > P->reach) P->reach = r;
    if (j + 1 < P->q) {
      const double e = edge_length(P, j);
      if (e > P->edge) P->edge = e;
      P->length += e;
      P->area += px(P, j) * py(P, j + 1) - px(P, j + 1) * py(P, j);
    }
  }
  P->area *= 0.5;
  return SPL_OK;
}

/* The cap's polygon: the closed profile's points 0..q-2 without repeats
** (of the point before, or of the first at the end), into list (may be
** NULL); returns how many. */
static size_t cap_polygon (const prof *P, unsigned int *list) {
  size_t j, k = 0, last = 0;
  for (j = 0; j + 1 < P->q; j++) {
    if (k > 0 && (same(P, j, last) || same(P, j, 0))) continue;
    if (list) list[k] = (unsigned int)j;
    last = j;
    k++;
  }
  return k;
}

/* }====================================================== */


/*
** {======================================================
** Options
** =======================================================
*/

/* What the options make of the path: the arc-length range, whether the
** rings close (the last is the first), whether there are caps. */
typedef struct plan {
  double l0, l1, L;
  double scale, smax;   /* the constant factor; the largest factor */
  double rate;          /* the frame's turn about T per unit length, bound */
  int seam, caps;
  size_t cap_k;         /* the cap polygon's points */
} plan;

static int periodic (const spl_spline *s) {
  return spl_end_of(s, 0) == SPL_END_PERIODIC;
}

static spl_code check_scale_by (const spl_spline *s, const plan *W,
                                spl_status *st) {
  double a, b, lo, hi;
  spl_code rc;
  if ((rc = spl__check_solved(s, st)) != SPL_OK) {
    if (st) st->field = SPL_FIELD_SCALE;
    return rc;
  }
  spl_domain(s, &a, &b);
  if (spl_dim(s) != 1 || a > W->l0 || b < W->l1)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SCALE, SPL_ITEM_NONE, 0),
                     "scale", ": a 1-D spline of the arc length over [%g, "
                     "%g] expected (got d = %zu over [%g, %g])", W->l0, W->l1,
                     spl_dim(s), a, b);
  spl_bounds(s, (size_t)-1, &lo, &hi, NULL);
  if (!(fmax(fabs(lo), fabs(hi)) < INFINITY))
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_SCALE, SPL_ITEM_NONE, 0),
                     "scale", ": the spline is not bounded");
  return SPL_OK;
}

static spl_code check_range (const spl_sweep_opts *o, plan *W,
                             spl_status *st) {
  const double slack = 4.0 * DBL_EPSILON * W->L;
  W->l0 = 0.0;
  W->l1 = W->L;
  if (o->range == NULL) return SPL_OK;
  W->l0 = o->range[0];
  W->l1 = o->range[1];
  if (!(W->l0 >= -slack) || !(W->l1 <= W->L + slack) || !(W->l0 < W->l1))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_RANGE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD,
                                   !(W->l0 >= -slack) || !(W->l0 < W->l1)
                                   ? W->l0 : W->l1), "range",
                     " {%.17g, %.17g} must satisfy 0 <= l0 < l1 <= %.17g "
                     "(the path's length)", W->l0, W->l1, W->L);
  if (W->l0 < 0.0) W->l0 = 0.0;
  if (W->l1 > W->L) W->l1 = W->L;
  return SPL_OK;
}

/* The diagonal of the box of every segment's Bezier control points: at
** least the curve's size, so that a tolerance of 1e-10 of it passes
** spl_flatten's floor without the exact box being made. */
static double control_size (const spl_spline *s) {
  const size_t n = s->n, d = s->d;
  const double *T = SPL__KNOTS(s), *P = SPL__POINTS(s);
  const double *Vo = SPL__TOUT(s), *Vi = SPL__TIN(s);
  double lo[3] = {INFINITY, INFINITY, INFINITY};
  double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  size_t k, j;
  for (k = 0; k < n; k++)
    for (j = 0; j < d; j++) {
      const double x = P[k * d + j];
      const double a = k + 1 < n ? x + (T[k + 1] - T[k]) / 3.0 * Vo[k * d + j]
                                 : x;
      const double b = k > 0 ? x - (T[k] - T[k - 1]) / 3.0 * Vi[k * d + j]
                             : x;
      const double l = a < b ? a : b, h = a < b ? b : a;  /* no libm call */
      if (x < lo[j]) lo[j] = x;
      if (l < lo[j]) lo[j] = l;
      if (x > hi[j]) hi[j] = x;
      if (h > hi[j]) hi[j] = h;
    }
  return spl__norm(lo, hi, d);
}

static spl_code check_opts (const spl_spline *s, const double *cum,
                            const prof *P, double tol,
                            const spl_sweep_opts *o, plan *W,
                            spl_status *st) {
  const int d = (int)spl_dim(s);
  size_t m;
  spl_code rc;
  memset(W, 0, sizeof *W);
  W->L = cum[spl_count(s) - 1];
  if ((!(tol >= 1e-10 * control_size(s)) || !(tol < INFINITY))
      && (rc = spl_flatten(s, tol, NULL, NULL, 0, &m, st)) != SPL_OK)
    return rc;  /* the tolerance as spl_flatten takes it */
  if ((rc = check_range(o, W, st)) != SPL_OK) return rc;
  W->scale = o->scale == 0.0 ? 1.0 : o->scale;
  if (!(W->scale > 0.0) || !(W->scale < INFINITY))
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_SCALE, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, o->scale), "scale",
                     " must be a positive number, got %g",
                     spl__shown(o->scale));
  W->smax = W->scale;
  if (o->scale_by) {
    double lo, hi;
    if ((rc = check_scale_by(o->scale_by, W, st)) != SPL_OK) return rc;
    spl_bounds(o->scale_by, (size_t)-1, &lo, &hi, NULL);
    W->smax *= fmax(fabs(lo), fabs(hi));
  }
  if (!isfinite(o->twist) || (d == 2 && o->twist != 0.0))
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_TWIST, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, o->twist), "twist",
                     d == 2 ? " needs a 3-D path (a 2-D sweep stays in "
                     "its plane)" : " must be a finite number, got %g",
                     spl__shown(o->twist));
  W->rate = fabs(o->twist);
  if (d == 3 && periodic(s) && o->frames.up == NULL
      && o->frames.closed != SPL_CLOSE_NO && W->L > 0.0)
    W->rate += PI / W->L;  /* closing spreads at most pi over the loop */
  W->seam = periodic(s) && o->range == NULL && o->twist == 0.0
            && o->scales == NULL && o->scale_by == NULL
            && (d == 2 || (o->frames.closed != SPL_CLOSE_NO
                           && o->frames.angles == NULL));
  W->cap_k = P->closed ? cap_polygon(P, NULL) : 0;
  switch (o->caps) {
    case SPL_CAPS_AUTO:
      W->caps = d == 3 && P->closed && W->cap_k >= 3
                && (!periodic(s) || o->range != NULL);
      break;
    case SPL_CAPS_NO: break;
    case SPL_CAPS_YES:
      if (d != 3 || !P->closed || W->cap_k < 3 || W->seam
          || (periodic(s) && o->range == NULL))
        return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_CAPS, SPL_ITEM_NONE,
                                               0), "caps",
                         " need a closed profile of 3 or more points "
                         "swept along an open 3-D path (or a range of a "
                         "closed one)");
      W->caps = 1;
      break;
    default:
      return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_CAPS, SPL_ITEM_NONE, 0),
                       NULL, "unknown caps %d", (int)o->caps);
  }
  return SPL_OK;
}

/* s, the frame options, cum, the profile and the options (*o; NULL: the
** defaults, in *none) checked into P and W. */
static spl_code check_all (const spl_spline *s, const double *cum,
                           const double *profile, size_t np, double tol,
                           const spl_sweep_opts **op, spl_sweep_opts *none,
                           prof *P, plan *W, spl_status *st) {
  const spl_sweep_opts *o = *op;
  spl_code rc;
  if (o == NULL) {
    *none = spl_sweep_opts_default();
    *op = o = none;
  }
  if ((rc = spl__check_frame_opts(s, &o->frames, cum, 1, st)) != SPL_OK
      || (rc = spl__need(cum, SPL_FIELD_DISTANCE, "cum", st)) != SPL_OK
      || (rc = read_profile(P, profile, np, spl_dim(s), o, st)) != SPL_OK)
    return rc;
  return check_opts(s, cum, P, tol, o, W, st);
}

spl_sweep_opts spl_sweep_opts_default (void) {
  spl_sweep_opts o;
  memset(&o, 0, sizeof o);
  o.scale = 1.0;
  return o;
}

/* }====================================================== */


/*
** {======================================================
** Rings
** =======================================================
*/

typedef struct placer {
  const spl_spline *s;
  const spl_sweep_opts *o;
  const plan *W;
  double C[4 * 3];  /* the segment's u-form coefficients */
  size_t k, d;
  double tol, reach, edge;
  double *ts, *ls;
  size_t cap, count;
} placer;

/* A point of the subdivision: u in the segment, its t and arc length,
** the point and dP/du. */
typedef struct node {
  double u, t, l, p[3], v[3];
} node;

static void node_at (const placer *R, double u, double t, double l,
                     node *n) {
  size_t j;
  n->u = u;
  n->t = t;
  n->l = l;
  for (j = 0; j < 3; j++) n->p[j] = n->v[j] = 0.0;
  for (j = 0; j < R->d; j++) {  /* u = 1: the segment's last point, exactly */
    n->p[j] = u == 1.0 ? SPL__POINTS(R->s)[(R->k + 1) * R->d + j]
                       : spl__ucubic(R->C + j, R->d, 0, u);
    n->v[j] = spl__ucubic(R->C + j, R->d, 1, u);
  }
}

/* |dP/du| at u. */
static double speed (const placer *R, double u) {
  double ss = 0.0;
  size_t j;
  for (j = 0; j < R->d; j++) {
    const double q = spl__ucubic(R->C + j, R->d, 1, u);
    ss += q * q;
  }
  return sqrt(ss);
}

/* The arc length over [a, b] of the segment: 4-point Gauss-Legendre
** (Abramowitz & Stegun 25.4.30), enough between neighbouring rings. */
static double piece_length (const placer *R, double a, double b) {
  static const double x[2] = {0.3399810435848563, 0.8611363115940526};
  static const double w[2] = {0.6521451548625461, 0.3478548451374538};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double sum = 0.0;
  int i;
  for (i = 0; i < 2; i++)
    sum += w[i] * (speed(R, c - h * x[i]) + speed(R, c + h * x[i]));
  return h * sum;
}

/* The up mode's normal at unit tangent T into n; 0 where T is along up. */
static int up_at (const double *up, const double *T, double *n) {
  double p[3];
  const double c = spl__dot3(up, T);
  p[0] = up[0] - c * T[0];
  p[1] = up[1] - c * T[1];
  p[2] = up[2] - c * T[2];
  return sqrt(spl__dot3(p, p)) >= 1e-6 * sqrt(spl__dot3(up, up)) && unit3(p, n);
}

/* How far the up mode's frame turns about the tangent from a to b,
** beyond the rotation-minimising frame's: the normal at a carried by the
** smallest rotation taking a's tangent to b's, against b's normal. */
static double up_turn (const double *up, const double *va, const double *vb) {
  double Ta[3], Tb[3], Na[3], Nb[3], m[3], c[3], k;
  if (!unit3(va, Ta) || !unit3(vb, Tb) || !up_at(up, Ta, Na)
      || !up_at(up, Tb, Nb))
    return 0.0;
  k = 1.0 + spl__dot3(Ta, Tb);
  memcpy(m, Na, sizeof m);
  if (k > 1e-12) {
    const double f = spl__dot3(Na, Tb) / k;
    m[0] -= f * (Ta[0] + Tb[0]);
    m[1] -= f * (Ta[1] + Tb[1]);
    m[2] -= f * (Ta[2] + Tb[2]);
  }
  spl__cross3(m, Nb, c);
  return fabs(atan2(spl__dot3(Tb, c), spl__dot3(m, Nb)));
}

/* The frame's turn about the tangent over the piece a..b (a bound). */
static double frame_turn (const placer *R, const node *a, const node *b) {
  const spl_frame_opts *f = &R->o->frames;
  double turn = R->W->rate * (b->l - a->l);
  if (f->roll) {
    double ra, rb;
    spl_eval(f->roll, a->t, 0, &ra, NULL, NULL);
    spl_eval(f->roll, b->t, 0, &rb, NULL, NULL);
    turn += fabs(rb - ra);
  }
  if (f->up) turn += up_turn(f->up, a->v, b->v);
  return turn;
}

/* The scale's departure from linear over a..b, times the reach. */
static double scale_departure (const placer *R, const node *a,
                               const node *b) {
  double fa, fb, fm;
  if (R->o->scale_by == NULL) return 0.0;
  spl_eval(R->o->scale_by, a->l, 0, &fa, NULL, NULL);
  spl_eval(R->o->scale_by, b->l, 0, &fb, NULL, NULL);
  spl_eval(R->o->scale_by, 0.5 * (a->l + b->l), 0, &fm, NULL, NULL);
  return R->reach * R->W->scale * fabs(fm - 0.5 * (fa + fb));
}

/* 1 if the piece a..b needs no ring between its ends. */
static int fine (const placer *R, const node *a, const node *b) {
  double c1[3], c2[3], path, turn, bend, r;
  size_t j;
  for (j = 0; j < R->d; j++) {  /* spl_flatten's test, to the digit */
    c1[j] = a->p[j] + (b->u - a->u) / 3.0 * a->v[j];
    c2[j] = b->p[j] - (b->u - a->u) / 3.0 * b->v[j];
  }
  {
    const double d1 = spl__to_chord(c1, a->p, b->p, R->d, NULL);
    const double d2 = spl__to_chord(c2, a->p, b->p, R->d, NULL);
    path = d1 > d2 ? d1 : d2;
  }
  if (R->reach == 0.0 && R->W->rate == 0.0 && R->o->frames.roll == NULL
      && R->o->frames.up == NULL)
    return path <= R->tol;
  r = R->reach * R->W->smax;
  turn = frame_turn(R, a, b);
  if (turn == 0.0) {  /* sin^2(a / 4) from cos a, without the angle */
    const double vv = spl__dot3(a->v, a->v) * spl__dot3(b->v, b->v);
    const double c = vv > 0.0 ? spl__dot3(a->v, b->v) / sqrt(vv) : 1.0;
    const double cc = c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c;
    bend = r * (1.0 - sqrt(0.5 * (1.0 + cc)));
  }
  else {
    const double a2 = fmin(hypot(angle3(a->v, b->v), turn), PI);
    const double sn = sin(0.25 * a2);
    bend = 2.0 * r * sn * sn;
  }
  return path + bend <= R->tol
         && R->edge * R->W->smax * turn <= 4.0 * R->tol
         && scale_departure(R, a, b) <= R->tol;
}

static void emit (placer *R, const node *n) {
  if (R->count < R->cap) {
    if (R->ts) R->ts[R->count] = n->t;
    if (R->ls) R->ls[R->count] = n->l;
  }
  R->count++;
}

static void piece (placer *R, const node *a, const node *b, int depth) {
  const double T0 = SPL__KNOTS(R->s)[R->k], T1 = SPL__KNOTS(R->s)[R->k + 1];
  double um;
  node m;
  if (depth == 0 || fine(R, a, b)) {
    emit(R, b);
    return;
  }
  um = 0.5 * (a->u + b->u);
  node_at(R, um, T0 + um * (T1 - T0), a->l + piece_length(R, a->u, um), &m);
  piece(R, a, &m, depth - 1);
  piece(R, &m, b, depth - 1);
}

/* The rings over W's range into ts/ls (cap), counted into *count. */
static spl_code place_rings (const spl_spline *s, const double *cum,
                             const prof *P, double tol,
                             const spl_sweep_opts *o, const plan *W,
                             double *ts, double *ls, size_t cap,
                             size_t *count, spl_status *st) {
  const double *T = SPL__KNOTS(s);
  double t0 = T[0], t1 = T[s->n - 1], ua, ub;
  size_t ka, kb;
  placer R;
  node a, b;
  spl_code rc;
  if (o->range != NULL
      && ((W->l0 > 0.0
           && (rc = spl_at_length(s, cum, W->l0, &t0, st)) != SPL_OK)
          || (W->l1 < W->L
              && (rc = spl_at_length(s, cum, W->l1, &t1, st)) != SPL_OK)))
    return rc;
  spl__range_of(s, t0, t1, &ka, &ua, &kb, &ub);
  if (kb > ka && ub == 0.0) { kb--; ub = 1.0; }  /* t1 is knot kb */
  if (ka < kb && ua == 1.0) { ka++; ua = 0.0; }
  memset(&R, 0, sizeof R);
  R.s = s;
  R.o = o;
  R.W = W;
  R.d = s->d;
  R.tol = tol;
  R.reach = P->reach;
  R.edge = P->edge;
  R.ts = ts;
  R.ls = ls;
  R.cap = cap;
  for (R.k = ka; R.k <= kb; R.k++) {
    const size_t k = R.k;
    spl__ucoeffs(s, k, R.C, NULL);
    node_at(&R, k == ka ? ua : 0.0, k == ka ? t0 : T[k],
            k == ka ? W->l0 : cum[k], &a);
    node_at(&R, k == kb ? ub : 1.0, k == kb ? t1 : T[k + 1],
            k == kb ? W->l1 : cum[k + 1], &b);
    if (k == ka) emit(&R, &a);
    piece(&R, &a, &b, DEPTH);
  }
  *count = R.count;
  return SPL_OK;
}

/* The sizes of a sweep with P and W of rings rings. */
static spl_code sizes_of (const prof *P, const plan *W, size_t rings,
                          spl_sweep_sizes *z, spl_status *st) {
  size_t e, edges = 0;
  double v, t;
  for (e = 0; e + 1 < P->q; e++) edges += !same(P, e, e + 1);
  z->rings = rings;
  z->ring_vertices = P->nv;
  v = (double)rings * (double)P->nv
      + (W->caps ? 2.0 * (double)(P->q - 1) : 0.0);
  t = (double)(rings - 1) * 2.0 * (double)edges
      + (W->caps ? 2.0 * (double)(W->cap_k - 2) : 0.0);
  if (v > MAX_INDEX || 3.0 * t > (double)(size_t)-1)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "the sweep has %.0f vertices: more than 32-bit "
                     "indices reach", v);
  z->vertices = (size_t)v;
  z->triangles = (size_t)t;
  return SPL_OK;
}

/* }====================================================== */


spl_code spl_sweep_rings (const spl_spline *s, const double *cum,
                          const double *profile, size_t np, double tol,
                          const spl_sweep_opts *o, double *ts, double *ls,
                          size_t cap, size_t *count, spl_status *st) {
  spl_sweep_opts none;
  prof P;
  plan W;
  spl_code rc;
  if ((rc = check_all(s, cum, profile, np, tol, &o, &none, &P, &W, st))
      != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK)
    return rc;
  return place_rings(s, cum, &P, tol, o, &W, ts, ls, cap, count, st);
}


spl_code spl_sweep_size (const spl_spline *s, const double *cum,
                         const double *profile, size_t np, double tol,
                         const spl_sweep_opts *o, spl_sweep_sizes *sizes,
                         spl_status *st) {
  spl_sweep_opts none;
  prof P;
  plan W;
  size_t rings;
  spl_code rc;
  if ((rc = check_all(s, cum, profile, np, tol, &o, &none, &P, &W, st))
      != SPL_OK
      || (rc = spl__need(sizes, SPL_FIELD_OUTPUT, "sizes", st)) != SPL_OK
      || (rc = place_rings(s, cum, &P, tol, o, &W, NULL, NULL, 0, &rings,
                           st)) != SPL_OK)
    return rc;
  return sizes_of(&P, &W, rings, sizes, st);
}


/*
** {======================================================
** Vertices
** =======================================================
*/

/* A ring's frame as the profile is placed in it. */
typedef struct ring {
  double P[3], T[3], N[3], B[3];
  double s, l;
} ring;

/* A ring vertex's profile data: its point, unit tangent, v (normalised
** if asked). */
typedef struct vtx {
  double x, y, tx, ty, v;
  double xtx, xty, ytx, yty;  /* the products the normal takes */
} vtx;

typedef struct builder {
  const prof *P;
  const plan *W;
  const spl_sweep_opts *o;
  const spl_mesh *out;
  size_t d, rings;
  vtx cache[CACHE];        /* the first vertices' */
  ring first, second, prev, cur;
  double spin;             /* radians per unit length about T: the twist,
                              and a range's share of its loop's closing */
  size_t bad;              /* the ring of a bad scale, or (size_t)-1 */
  double bad_value;
} builder;

/* A vertex's floats at f (its stride's start). */
static inline void put_floats (const spl_mesh *o, float *f, size_t d,
                               const double *pos, const double *nrm,
                               double u, double v) {
  size_t j;
  if (o->position_at != SPL_NO_COORD)
    for (j = 0; j < d; j++) f[o->position_at + j] = (float)pos[j];
  if (o->normal_at != SPL_NO_COORD)
    for (j = 0; j < 3; j++) f[o->normal_at + j] = (float)nrm[j];
  if (o->uv_at != SPL_NO_COORD) {
    f[o->uv_at] = (float)u;
    f[o->uv_at + 1] = (float)v;
  }
}

/* Vertex vi's doubles. */
static void put_doubles (const builder *B, size_t vi, const double *pos,
                         const double *nrm, double u, double v) {
  const spl_mesh *o = B->out;
  const size_t d = B->d;
  size_t j;
  if (o->positions) for (j = 0; j < d; j++) o->positions[vi * d + j] = pos[j];
  if (o->normals) for (j = 0; j < 3; j++) o->normals[vi * 3 + j] = nrm[j];
  if (o->uvs) { o->uvs[vi * 2] = u; o->uvs[vi * 2 + 1] = v; }
}

/* Vertex vi's attributes into every output. */
static void put (const builder *B, size_t vi, const double *pos,
                 const double *nrm, double u, double v) {
  put_doubles(B, vi, pos, nrm, u, v);
  if (B->out->floats)
    put_floats(B->out, B->out->floats + vi * B->out->stride, B->d, pos, nrm,
               u, v);
}

/* The profile point (x, y) placed in ring r. */
static void place (const ring *r, double x, double y, double *p) {
  const double sx = r->s * x, sy = r->s * y;
  p[0] = r->P[0] + sx * r->B[0] + sy * r->N[0];
  p[1] = r->P[1] + sx * r->B[1] + sy * r->N[1];
  p[2] = r->P[2] + sx * r->B[2] + sy * r->N[2];
}

/* u of a ring at arc length l. */
static double u_of (const builder *B, double l) {
  const double u = l - B->W->l0;
  return B->o->uv_normalised ? u / (B->W->l1 - B->W->l0) : u;
}

static double v_norm (const builder *B, double v) {
  return B->o->uv_normalised && B->P->length > 0.0 ? v / B->P->length : v;
}

/* Vertex j's profile data into w; run is the length along the profile
** at the vertex before (0 before the first), carried by the caller's loop
** over j. */
static void vertex_at (const builder *B, size_t j, double *run, vtx *w) {
  const prof *P = B->P;
  const size_t k = point_of(P, j);
  double t[2];
  if (j > 0 && k != point_of(P, j - 1)) *run += edge_length(P, k - 1);
  vertex_tangent(P, j, t);
  w->x = px(P, k);
  w->y = py(P, k);
  w->tx = t[0];
  w->ty = t[1];
  w->v = v_norm(B, *run);
  w->xtx = w->x * t[0];
  w->xty = w->x * t[1];
  w->ytx = w->y * t[0];
  w->yty = w->y * t[1];
}

static void fill_cache (builder *B) {
  size_t j;
  double run = 0.0;
  for (j = 0; j < B->P->nv && j < CACHE; j++)
    vertex_at(B, j, &run, B->cache + j);
}

/* The surface's derivative along the path at a profile point (x, y) of
** ring c is G[0] + x G[1] + y G[2] (up to a positive factor): from its
** neighbours p (h1 before it in arc length) and n (h2 after it), either
** NULL, by the three-point difference of uneven steps,
** h1^2 (S_n - S_c) + h2^2 (S_c - S_p), second order; one-sided at an end. */
static void along (const ring *p, const ring *c, const ring *n, double h1,
                   double h2, double G[3][3]) {
  const int back = p != NULL && h1 > 0.0, fwd = n != NULL && h2 > 0.0;
  const double w1 = fwd ? (back ? h1 * h1 : 1.0) : 0.0;
  const double w2 = back ? (fwd ? h2 * h2 : 1.0) : 0.0;
  int q;
  for (q = 0; q < 3; q++) {
    if (!back && !fwd) {
      G[0][q] = c->T[q];
      G[1][q] = G[2][q] = 0.0;
      continue;
    }
    G[0][q] = (fwd ? w1 * (n->P[q] - c->P[q]) : 0.0)
              + (back ? w2 * (c->P[q] - p->P[q]) : 0.0);
    G[1][q] = (fwd ? w1 * (n->s * n->B[q] - c->s * c->B[q]) : 0.0)
              + (back ? w2 * (c->s * c->B[q] - p->s * p->B[q]) : 0.0);
    G[2][q] = (fwd ? w1 * (n->s * n->N[q] - c->s * c->N[q]) : 0.0)
              + (back ? w2 * (c->s * c->N[q] - p->s * p->N[q]) : 0.0);
  }
}

/* Ring i's vertices from its ring c and its neighbours (along). u: its u. */
static void put_ring (const builder *B, size_t i, const ring *p,
                      const ring *c, const ring *n, double h1, double h2,
                      double u) {
  const size_t nv = B->P->nv, d = B->d;
  const spl_mesh *o = B->out;
  const int doubles = o->positions || o->normals || o->uvs;
  float *f = o->floats ? o->floats + i * nv * o->stride : NULL;
  double G[3][3], C[6][3], sB[3], sN[3], run = 0.0;
  size_t j;
  int k;
  along(p, c, n, h1, h2, G);
  /* D_l x D_v = (G0 + x G1 + y G2) x (tx B + ty N), expanded: six cross
  ** products per ring, six multiply-adds per coordinate per vertex */
  for (k = 0; k < 3; k++) {
    spl__cross3(G[k], c->B, C[2 * k]);
    spl__cross3(G[k], c->N, C[2 * k + 1]);
    sB[k] = c->s * c->B[k];
    sN[k] = c->s * c->N[k];
  }
  if (nv > CACHE) {  /* the run up to the first vertex past the cache */
    vtx w;
    for (j = 0; j < CACHE; j++) vertex_at(B, j, &run, &w);
  }
  for (j = 0; j < nv; j++) {
    vtx w;
    const vtx *q = j < CACHE ? B->cache + j : (vertex_at(B, j, &run, &w), &w);
    double pos[3], nrm[3], ss;
    for (k = 0; k < 3; k++) {
      pos[k] = c->P[k] + q->x * sB[k] + q->y * sN[k];
      nrm[k] = q->tx * C[0][k] + q->ty * C[1][k] + q->xtx * C[2][k]
               + q->xty * C[3][k] + q->ytx * C[4][k] + q->yty * C[5][k];
    }
    ss = spl__dot3(nrm, nrm);
    if (ss > 0.0 && ss < INFINITY) {  /* inline: a division per vertex */
      const double inv = 1.0 / sqrt(ss);
      nrm[0] *= inv; nrm[1] *= inv; nrm[2] *= inv;
    }
    else  /* the surface stands still: the profile's side */
      for (k = 0; k < 3; k++) nrm[k] = q->ty * c->B[k] - q->tx * c->N[k];
    if (f != NULL) {
      put_floats(o, f, d, pos, nrm, u, q->v);
      f += o->stride;
    }
    if (doubles) put_doubles(B, i * nv + j, pos, nrm, u, q->v);
  }
}

/* frames' sink: ring i's frame, with the twist and the scale. */
static void to_ring (void *ud, size_t i, const spl_pose *f) {
  builder *B = (builder *)ud;
  const spl_sweep_opts *o = B->o;
  ring r;
  double s = B->W->scale;
  memcpy(r.P, f->point, sizeof r.P);
  memcpy(r.T, f->tangent, sizeof r.T);
  r.l = B->out->ring_l[i];
  if (B->d == 2) {  /* x to the right: -N; y (dropped) along z */
    r.B[0] = -f->normal[0];
    r.B[1] = -f->normal[1];
    r.B[2] = 0.0;
    r.N[0] = r.N[1] = 0.0;
    r.N[2] = 1.0;
  }
  else if (B->spin != 0.0) {  /* right-handed about T, as roll turns */
    const double a = B->spin * r.l, c = cos(a), sn = sin(a);
    int q;
    for (q = 0; q < 3; q++) {
      r.N[q] = c * f->normal[q] + sn * f->binormal[q];
      r.B[q] = c * f->binormal[q] - sn * f->normal[q];
    }
  }
  else {
    memcpy(r.N, f->normal, sizeof r.N);
    memcpy(r.B, f->binormal, sizeof r.B);
  }
  if (o->scale_by) {
    double k;
    spl_eval(o->scale_by, r.l, 0, &k, NULL, NULL);
    s *= k;
  }
  if (o->scales) s *= o->scales[i];
  if (!(s >= 0.0 && s < INFINITY) && B->bad == (size_t)-1) {
    B->bad = i;
    B->bad_value = s;
  }
  r.s = s;
  if (i == 0) B->first = r;
  if (i == 1) B->second = r;
  if (i >= 1)  /* ring i-1, now that its neighbours are known */
    put_ring(B, i - 1, i >= 2 ? &B->prev : NULL, &B->cur, &r,
             i >= 2 ? B->cur.l - B->prev.l : 0.0, r.l - B->cur.l,
             u_of(B, B->cur.l));
  B->prev = B->cur;
  B->cur = r;
}

/* The last ring; on a closed path the first again, its neighbours across
** the seam, and its copy as the last (its own u). */
static void finish_rings (builder *B) {
  const size_t R = B->rings;
  if (!B->W->seam || R < 3) {
    put_ring(B, R - 1, &B->prev, &B->cur, NULL, B->cur.l - B->prev.l, 0.0,
             u_of(B, B->cur.l));
    return;
  }
  put_ring(B, 0, &B->prev, &B->first, &B->second, B->cur.l - B->prev.l,
           B->second.l - B->first.l, u_of(B, B->first.l));
  put_ring(B, R - 1, &B->prev, &B->first, &B->second, B->cur.l - B->prev.l,
           B->second.l - B->first.l, u_of(B, B->cur.l));
}

/* A cap's vertices (the closed profile's points 0..q-2) at ring r, from
** vertex base, facing -T (first) or +T (last) for a counter-clockwise
** profile. */
static void put_cap (const builder *B, const ring *r, size_t base, int last) {
  const prof *P = B->P;
  const double side = (last ? 1.0 : -1.0) * (P->area < 0.0 ? -1.0 : 1.0);
  double nrm[3], pos[3], v = 0.0;
  size_t j;
  int q;
  for (q = 0; q < 3; q++) nrm[q] = side * r->T[q];
  for (j = 0; j + 1 < P->q; j++) {
    if (j > 0) v += edge_length(P, j - 1);
    place(r, px(P, j), py(P, j), pos);
    put(B, base + j, pos, nrm, u_of(B, r->l), v_norm(B, v));
  }
}

/* }====================================================== */


/*
** {======================================================
** Indices
** =======================================================
*/

static double cross2 (const prof *P, size_t a, size_t b, size_t c) {
  return (px(P, b) - px(P, a)) * (py(P, c) - py(P, a))
         - (py(P, b) - py(P, a)) * (px(P, c) - px(P, a));
}

static int convex (const prof *P, const unsigned int *L, size_t k,
                   double sg) {
  size_t i;
  for (i = 0; i < k; i++)
    if (sg * cross2(P, L[i], L[(i + 1) % k], L[(i + 2) % k]) < 0.0) return 0;
  return 1;
}

/* 1 if the corner b of a, b, c (in the list L of k) is an ear: convex,
** no other point of the list inside or on the triangle. */
static int ear (const prof *P, const unsigned int *L, size_t k, size_t i,
                double sg) {
  const size_t a = L[(i + k - 1) % k], b = L[i], c = L[(i + 1) % k];
  size_t m;
  if (!(sg * cross2(P, a, b, c) > 0.0)) return 0;
  for (m = 0; m < k; m++) {
    const size_t x = L[m];
    if (same(P, x, a) || same(P, x, b) || same(P, x, c)) continue;
    if (sg * cross2(P, a, b, x) >= 0.0 && sg * cross2(P, b, c, x) >= 0.0
        && sg * cross2(P, c, a, x) >= 0.0)
      return 0;
  }
  return 1;
}

/* The first cap's triangles into I (3 (k - 2) indices from base): a fan
** on a convex polygon, ear clipping else. The polygon's list is kept in
** I's tail while the triangles fill its head (each triangle's corners are
** read before it is written), so no memory beyond I's. */
static void cap_triangles (const prof *P, size_t k, unsigned int base,
                           unsigned int *I) {
  const size_t end = 3 * (k - 2);
  const double sg = P->area < 0.0 ? -1.0 : 1.0;
  unsigned int *L = I + end - k;
  size_t c = 0, rem = k;
  cap_polygon(P, L);
  if (convex(P, L, k, sg)) {
    const unsigned int a = L[0];
    for (c = 0; c + 2 < k; c++) {
      const unsigned int b = L[c + 1], d = L[c + 2];
      I[3 * c] = base + a;
      I[3 * c + 1] = base + b;
      I[3 * c + 2] = base + d;
    }
    return;
  }
  while (rem > 3) {
    size_t i = 0, j;
    unsigned int a, b, d;
    while (i < rem && !ear(P, L, rem, i, sg)) i++;
    if (i == rem) i = 0;  /* none (a self-crossing profile): clip any */
    a = L[(i + rem - 1) % rem];
    b = L[i];
    d = L[(i + 1) % rem];
    for (j = i; j > 0; j--) L[j] = L[j - 1];  /* drop corner i */
    L++;
    rem--;
    I[3 * c] = base + a;
    I[3 * c + 1] = base + b;
    I[3 * c + 2] = base + d;
    c++;
  }
  {
    const unsigned int a = L[0], b = L[1], d = L[2];
    I[3 * c] = base + a;
    I[3 * c + 1] = base + b;
    I[3 * c + 2] = base + d;
  }
}

static void put_indices (const prof *P, const plan *W, size_t rings,
                         unsigned int *I) {
  const size_t nv = P->nv;
  size_t i, e, c = 0;
  for (i = 0; i + 1 < rings; i++)
    for (e = 0; e + 1 < P->q; e++) {
      unsigned int a, b;
      if (same(P, e, e + 1)) continue;  /* a corner: no quad */
      a = (unsigned int)(i * nv + edge_start(P, e));
      b = a + 1;
      I[c++] = a;
      I[c++] = a + (unsigned int)nv;
      I[c++] = b + (unsigned int)nv;
      I[c++] = a;
      I[c++] = b + (unsigned int)nv;
      I[c++] = b;
    }
  if (W->caps) {  /* the last cap: the first's triangles, turned over */
    const unsigned int base = (unsigned int)(rings * nv);
    const unsigned int off = (unsigned int)(P->q - 1);
    const size_t n = 3 * (W->cap_k - 2);
    cap_triangles(P, W->cap_k, base, I + c);
    for (i = 0; i < n; i += 3) {
      I[c + n + i] = I[c + i] + off;
      I[c + n + i + 1] = I[c + i + 2] + off;
      I[c + n + i + 2] = I[c + i + 1] + off;
    }
  }
}

/* }====================================================== */


/* The rotation-minimising normal of the whole path's frames at t0 into
** r: carried from T_1 (the given or the default first normal) over 8
** steps per segment; with loop, on round to T_n, and the loop's closing
** angle phi there (the angle about the tangent that takes the carried
** normal back to the first, as spl_frames closes). */
static spl_code whole_path_normal (const spl_spline *s,
                                   const spl_frame_opts *f, double t0,
                                   int loop, double *r, double *phi,
                                   spl_status *st) {
  const double *T = SPL__KNOTS(s);
  spl_frame_opts o;
  spl_pose P[9];
  double n1[3] = {0.0, 0.0, 0.0}, carried[3], c[3];
  size_t k;
  spl_code rc;
  memset(&o, 0, sizeof o);
  o.normal = f->normal;
  o.closed = SPL_CLOSE_NO;
  for (k = 0; k + 1 < s->n; k++) {
    double a = T[k], b = T[k + 1], ts[9];
    int part;
    for (part = 0; part < 2; part++) {  /* split at t0 */
      const double e = t0 > a && t0 < b && part == 0 ? t0 : b;
      int j;
      if (part == 1 && e == a) break;
      for (j = 0; j <= 8; j++)
        ts[j] = j == 8 ? e : a + (e - a) * (double)j / 8.0;
      if ((rc = spl_frames(s, NULL, ts, 9, &o, P, st)) != SPL_OK) return rc;
      if (k == 0 && part == 0) memcpy(n1, P[0].normal, sizeof n1);
      memcpy(carried, P[8].normal, sizeof carried);
      o.normal = carried;
      if (e == t0 || (k == 0 && part == 0 && t0 <= T[0]))
        memcpy(r, t0 <= T[0] ? P[0].normal : carried, 3 * sizeof(double));
      if (e == t0 && !loop) return SPL_OK;
      if (e == b) break;
      a = e;
    }
  }
  if (!loop) {  /* t0 is T_n */
    memcpy(r, carried, 3 * sizeof(double));
    return SPL_OK;
  }
  spl__cross3(carried, n1, c);  /* the tangent at T_n is the one at T_1 */
  *phi = atan2(spl__dot3(P[8].tangent, c), spl__dot3(carried, n1));
  return SPL_OK;
}

static spl_code check_room (const spl_sweep_sizes *need,
                            const spl_sweep_sizes *room, const spl_mesh *out,
                            size_t d, spl_status *st) {
  spl_code rc;
  if ((rc = spl__need(out->ring_t, SPL_FIELD_OUTPUT, "ring_t", st))
      != SPL_OK
      || (rc = spl__need(out->ring_l, SPL_FIELD_OUTPUT, "ring_l", st))
      != SPL_OK)
    return rc;
  if (room->rings < need->rings || room->vertices < need->vertices
      || room->triangles < need->triangles)
    return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE, 0),
                     NULL, "the sweep needs %zu rings, %zu vertices and %zu "
                     "triangles (room for %zu, %zu, %zu)", need->rings,
                     need->vertices, need->triangles, room->rings,
                     room->vertices, room->triangles);
  if (out->floats) {
    const size_t at[3] = {out->position_at, out->normal_at, out->uv_at};
    const size_t width[3] = {d, 3, 2};
    int a;
    for (a = 0; a < 3; a++)
      if (at[a] != SPL_NO_COORD
          && (at[a] > out->stride || width[a] > out->stride - at[a]))
        return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_OUTPUT,
                                                SPL_ITEM_NONE, 0), NULL,
                         "stride %zu floats cannot hold an attribute of %zu "
                         "at offset %zu", out->stride, width[a], at[a]);
    if (out->stride > 0 && need->vertices > (size_t)-1 / out->stride)
      return spl__fail(st, SPL_ESIZE, spl__at(SPL_FIELD_OUTPUT, SPL_ITEM_NONE,
                                              0), NULL,
                       "%zu vertices of stride %zu overflow", need->vertices,
                       out->stride);
  }
  return SPL_OK;
}


spl_code spl_sweep (const spl_spline *s, const double *cum,
                    const double *profile, size_t np, double tol,
                    const spl_sweep_opts *o, const spl_sweep_sizes *room,
                    const spl_mesh *out, spl_status *st) {
  spl_sweep_opts none;
  prof P;
  plan W;
  spl_sweep_sizes need;
  builder B;
  size_t rings;
  spl_code rc;
  if ((rc = check_all(s, cum, profile, np, tol, &o, &none, &P, &W, st))
      != SPL_OK
      || (rc = spl__need(room, SPL_FIELD_OUTPUT, "room", st)) != SPL_OK
      || (rc = spl__need(out, SPL_FIELD_OUTPUT, "out", st)) != SPL_OK
      || (rc = place_rings(s, cum, &P, tol, o, &W, out->ring_t, out->ring_l,
                           room->rings, &rings, st)) != SPL_OK
      || (rc = sizes_of(&P, &W, rings, &need, st)) != SPL_OK
      || (rc = check_room(&need, room, out, s->d, st)) != SPL_OK)
    return rc;
  memset(&B, 0, sizeof B);
  B.P = &P;
  B.W = &W;
  B.o = o;
  B.out = out;
  B.d = s->d;
  B.rings = rings;
  B.bad = (size_t)-1;
  B.spin = o->twist;
  fill_cache(&B);
  if (o->range != NULL && s->d == 3 && o->frames.up == NULL) {
    /* a clip: the whole path's frames over the range */
    spl_frame_opts f = o->frames;
    double r[3], phi = 0.0;
    const int loop = periodic(s) && f.closed != SPL_CLOSE_NO;
    if ((rc = whole_path_normal(s, &f, out->ring_t[0], loop, r, &phi, st))
        != SPL_OK)
      return rc;
    f.normal = r;
    f.closed = SPL_CLOSE_NO;
    if (loop && W.L > 0.0) B.spin += phi / W.L;
    rc = spl__frames_run(s, cum, out->ring_t, rings, &f, to_ring, &B, st);
  }
  else
    rc = spl__frames_run(s, cum, out->ring_t, rings, &o->frames, to_ring, &B,
                         st);
  if (rc != SPL_OK) return rc;
  if (B.bad != (size_t)-1)
    return spl__fail(st, SPL_EARG,
                     spl__at_value(SPL_FIELD_SCALE, SPL_ITEM_ELEMENT, B.bad,
                                   SPL_NO_COORD, B.bad_value), NULL,
                     "the scale at ring %zu is %g: a finite number >= 0 "
                     "expected", B.bad + 1, spl__shown(B.bad_value));
  finish_rings(&B);
  if (W.caps) {
    put_cap(&B, &B.first, rings * P.nv, 0);
    put_cap(&B, &B.cur, rings * P.nv + P.q - 1, 1);
  }
  if (out->indices) put_indices(&P, &W, rings, out->indices);
  return SPL_OK;
}
