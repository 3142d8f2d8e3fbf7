/*
** spl_bvh.c -- a bounding-volume hierarchy over a spline's segments, the
** nearest point through it (with a range and a hint), many nearest points,
** plane crossings; and the older box-list API (spl_boxes, spl_closest)
** on the same segment solver.
**
** The hierarchy is a tree over index ranges: level 0 holds every
** segment's exact box (spl__segment_box), level L + 1 the union of pairs
** of level L, up to one root. A curve's consecutive segments are
** neighbours in space, so boxes of index ranges are tight, and the tree
** is built in O(n) with no sorting; node i of level L covers segments
** i 2^L .. (i + 1) 2^L - 1, so no child pointer is stored.
**
** A nearest-point query descends nearest box first and skips every node
** whose box is farther than the best distance so far; a leaf is solved
** exactly (segment_nearest). With a hint, the hinted segment is solved
** first and the tree is then walked up from it, each sibling's subtree
** searched only when its box is nearer than that first answer: the same
** global minimum, found with less work when the query moved little.
** docs/math.md, "The nearest point through a hierarchy".
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_geometry.h"
#include "spl_index.h"
#include "spl_knots.h"
#include "spl_poly.h"
#include "spl_segment.h"

#define GROUP 32          /* segments per group box (spl_boxes) */
#ifndef ARITY
#define ARITY 4           /* children per node */
#endif
#define BVH_MAGIC 1651928674.0  /* the first double of a hierarchy */
#define BVH_HEAD 4        /* magic, n, d, levels */
#define MAX_LEVELS 66     /* more than any size_t count of segments needs */
#define WINDOW 2          /* a hint's neighbours: segments k-2 .. k+2 */
#define STRAY(bvh, k) ((bvh)[BVH_HEAD + (k)])
#define CLEAR(bvh, m, k) ((bvh)[BVH_HEAD + (m) + (k)])


/*
** {======================================================
** Building
** =======================================================
*/

/* |v| for d coordinates. */
static double vnorm (const double *v, size_t stride, size_t d) {
  double ss = 0.0;
  size_t j;
  for (j = 0; j < d; j++) ss += v[j * stride] * v[j * stride];
  return sqrt(ss);
}


/* The node counts of each level for m segments, into cnt[]; the levels. */
static int level_counts (size_t m, size_t *cnt) {
  int L = 0;
  cnt[0] = m;
  while (cnt[L] > 1) {
    cnt[L + 1] = cnt[L] / ARITY + (cnt[L] % ARITY != 0);
    L++;
  }
  return L + 1;
}


/* The offsets (in doubles, from bvh) of each level's first box, after the
** header and the chord bounds. */
static int level_offsets (size_t m, size_t d, size_t *cnt, size_t *off) {
  const int levels = level_counts(m, cnt);
  int L;
  off[0] = BVH_HEAD + 2 * m;
  for (L = 1; L < levels; L++) off[L] = off[L - 1] + 2 * d * cnt[L - 1];
  return levels;
}


size_t spl_bvh_size (size_t n, size_t d) {
  size_t cnt[MAX_LEVELS], nodes = 0, m;
  int L, levels;
  if (n < 2 || d < 1 || d > SPL__GEOM_MAX_D) return 0;
  m = n - 1;
  levels = level_counts(m, cnt);
  for (L = 0; L < levels; L++) nodes += cnt[L];  /* < m A / (A - 1) + levels */
  if (m > (size_t)-1 / 4 || nodes > ((size_t)-1 - BVH_HEAD - 2 * m) / (2 * d))
    return 0;
  return BVH_HEAD + 2 * m + 2 * d * nodes;
}


/* How far segment k strays from its chord: the larger distance of its
** inner Bezier control points P_k + C_2/3 and P_{k+1} - (C_2 + 2 C_3 +
** 3 C_4)/3 from the chord. The segment lies in the convex hull of its four
** control points, so within that distance of the chord. */
static double chord_stray (const spl_spline *s, size_t k) {
  const size_t d = s->d;
  double C[4 * SPL__GEOM_MAX_D], c[2][SPL__GEOM_MAX_D], e = 0.0;
  const double *P = SPL__POINTS(s) + k * d;
  size_t j;
  int i;
  spl__ucoeffs(s, k, C, NULL);
  for (j = 0; j < d; j++) {
    c[0][j] = P[j] + C[d + j] / 3.0;
    c[1][j] = P[d + j] - (C[d + j] + 2.0 * C[2 * d + j] + 3.0 * C[3 * d + j])
                         / 3.0;
  }
  for (i = 0; i < 2; i++) {
    const double r = spl__to_chord(c[i], P, P + d, d, NULL);
    if (r > e) e = r;
  }
  /* rounding in the control points and in the query's chord distance */
  return e * (1.0 + 1e-12) + 1e-15 * (vnorm(P, 1, d) + vnorm(P + d, 1, d));
}


/* The squared distance between two boxes (0 if they meet). */
static double boxes_d2 (const double *a, const double *b, size_t d) {
  double s2 = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    const double g1 = a[j] - b[d + j], g2 = b[j] - a[d + j];
    const double g = 0.5 * ((g1 + fabs(g1)) + (g2 + fabs(g2)));
    s2 += g * g;
  }
  return s2;
}


/* 1 if segments first..last all lie in the window of segment k: within
** WINDOW of it (around the closing point too when closed). */
static int in_window (size_t first, size_t last, size_t k, size_t m,
                      int closed) {
  size_t j;
  if (last - first > 2 * WINDOW) return 0;
  for (j = first; j <= last; j++) {
    size_t gap = j > k ? j - k : k - j;
    if (closed && m - gap < gap) gap = m - gap;
    if (gap > WINDOW) return 0;
  }
  return 1;
}


/* Segment k's clearance: how far its box is from the box of every segment
** outside its window, found through the boxes built so far (a lower bound
** of the distance between the segments, shrunk by a rounding's worth). A
** hint's query that finds a point nearer than half of it, with the window
** solved, needs to look no further. */
static double clearance (const double *bvh, int closed, size_t m, size_t d,
                         int levels, const size_t *cnt, const size_t *off,
                         size_t k) {
  struct { int L; size_t i; double d2; } stack[ARITY * MAX_LEVELS], c[ARITY];
  const double *box = bvh + off[0] + 2 * d * k;
  double c2 = INFINITY;
  int sp = 0;
  if (k + WINDOW + 1 < m)  /* a first candidate: the next outside */
    c2 = boxes_d2(box, bvh + off[0] + 2 * d * (k + WINDOW + 1), d);
  else if (k > WINDOW)
    c2 = boxes_d2(box, bvh + off[0] + 2 * d * (k - WINDOW - 1), d);
  stack[sp].L = levels - 1;
  stack[sp].i = 0;
  stack[sp++].d2 = 0.0;
  while (sp > 0) {  /* nearest first, so that c2 shrinks early */
    const int L = stack[--sp].L;
    const size_t i = stack[sp].i;
    size_t ci;
    int nc = 0, x, y;
    if (stack[sp].d2 >= c2) continue;
    if (L == 0) { c2 = stack[sp].d2; continue; }
    for (ci = ARITY * i; ci < ARITY * i + ARITY && ci < cnt[L - 1]; ci++) {
      size_t first = ci, last = ci;
      double d2;
      int l;
      for (l = 0; l < L - 1; l++) {
        first *= ARITY;
        last = last * ARITY + ARITY - 1;
      }
      if (last >= m) last = m - 1;
      if (in_window(first, last, k, m, closed)) continue;
      d2 = boxes_d2(box, bvh + off[L - 1] + 2 * d * ci, d);
      if (d2 >= c2) continue;
      c[nc].L = L - 1;
      c[nc].i = ci;
      c[nc++].d2 = d2;
    }
    for (y = 0; y < nc; y++) {  /* farthest pushed first */
      int far = y;
      for (x = y + 1; x < nc; x++) if (c[x].d2 > c[far].d2) far = x;
      stack[sp++] = c[far];
      c[far] = c[y];
    }
  }
  return sqrt(c2) * (1.0 - 1e-12);
}


spl_code spl_bvh_build (const spl_spline *s, double *bvh, spl_status *st) {
  size_t cnt[MAX_LEVELS], off[MAX_LEVELS], d, m, k, i, j, c;
  int L, levels;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(bvh, SPL_FIELD_BVH, "bvh", st)) != SPL_OK)
    return rc;
  d = s->d;
  m = s->n - 1;
  levels = level_offsets(m, d, cnt, off);
  bvh[0] = BVH_MAGIC;
  bvh[1] = (double)s->n;
  bvh[2] = (double)d;
  bvh[3] = (double)levels;
  for (k = 0; k < m; k++) {
    double *lo = bvh + off[0] + 2 * d * k, *hi = lo + d;
    for (j = 0; j < d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
    spl__segment_box(s, k, lo, hi);
    STRAY(bvh, k) = chord_stray(s, k);
  }
  for (L = 1; L < levels; L++)
    for (i = 0; i < cnt[L]; i++) {
      double *lo = bvh + off[L] + 2 * d * i, *hi = lo + d;
      for (j = 0; j < d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
      for (c = ARITY * i; c < ARITY * (i + 1) && c < cnt[L - 1]; c++) {
        const double *a = bvh + off[L - 1] + 2 * d * c;
        for (j = 0; j < d; j++) {
          lo[j] = fmin(lo[j], a[j]);
          hi[j] = fmax(hi[j], a[d + j]);
        }
      }
    }
  for (k = 0; k < m; k++)
    CLEAR(bvh, m, k) = clearance(bvh, s->wrap > 0, m, d, levels, cnt, off, k);
  return SPL_OK;
}


/* SPL_OK if bvh was built for a spline of s's shape. */
static spl_code check_bvh (const spl_spline *s, const double *bvh,
                           spl_status *st) {
  spl_code rc;
  if ((rc = spl__need(bvh, SPL_FIELD_BVH, "bvh", st)) != SPL_OK) return rc;
  if (bvh[0] != BVH_MAGIC || bvh[1] != (double)s->n || bvh[2] != (double)s->d)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_BVH, SPL_ITEM_NONE, 0),
                     NULL, "the bvh was not built for this spline (%zu "
                     "points of dimension %zu): build it with spl_bvh_build",
                     s->n, s->d);
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** One segment
** =======================================================
*/

/* The squared distance from q to a box (0 inside): a lower bound of the
** squared distance to anything in it. Overflow gives infinity, underflow
** 0: both only weaken the pruning. */
static double box_d2 (const double *lo, const double *hi, const double *q,
                      size_t d) {
  double s2 = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {  /* max(x, 0) = (x + |x|)/2: no branch */
    const double a = lo[j] - q[j], b = q[j] - hi[j];
    const double g = 0.5 * ((a + fabs(a)) + (b + fabs(b)));
    s2 += g * g;
  }
  return s2;
}


/* The distance from q to segment k's chord, and where along it (0..1). */
static double chord_distance (const spl_spline *s, size_t k, const double *q,
                              double *u) {
  const double *P = SPL__POINTS(s) + k * s->d;
  return spl__to_chord(q, P, P + s->d, s->d, u);
}


/* a(u), a'(u), a''(u) of one coordinate's cubic a[0] + a[d] u + ... */
#define CUBIC3(a, d, u, x, x1, x2) do { \
    const double c1_ = (a)[0], c2_ = (a)[d], c3_ = (a)[2 * (d)]; \
    const double c4_ = (a)[3 * (d)]; \
    x = c1_ + (u) * (c2_ + (u) * (c3_ + (u) * c4_)); \
    x1 = c2_ + (u) * (2.0 * c3_ + (u) * 3.0 * c4_); \
    x2 = 2.0 * c3_ + 6.0 * (u) * c4_; \
  } while (0)


/* g(u) = a(u) . a'(u) and, if dg is not NULL, g'(u) and g''(u) into
** dg[0..1]. */
static double g_at (const double *a, size_t d, double u, double *dg) {
  double g = 0.0, h = 0.0, h2 = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    double x, x1, x2;
    CUBIC3(a + j, d, u, x, x1, x2);
    g += x * x1;
    h += x1 * x1 + x * x2;
    h2 += 3.0 * x1 * x2 + 6.0 * x * a[3 * d + j];
  }
  if (dg) { dg[0] = h; dg[1] = h2; }
  return g;
}


/* The point of segment k nearest to q for u in [ua, ub]: *u and its
** distance. In the segment's u-form, scaled by its largest coefficient
** (which moves no root), a(u) = (P(u) - q) / scale and the squared
** distance's derivative is the quintic g(u) = a(u) . a'(u). When the
** squared distance is provably convex on [0, 1] (its second derivative
** |a'|^2 + a . a'' bounded below by S^2 - R M2 > 0, with S a lower bound of
** |a'|, M2 the largest |a''| and R the largest |a|), g is increasing and
** its one root (or an end) is the minimum: Halley's method (Newton's far
** from the root) safeguarded by bisection, from u0, finds it in a few
** steps. Otherwise every root of g in [ua, ub] and both
** ends are compared (spl__poly_roots misses none). Either way the result
** is the segment's global minimum over [ua, ub]. */
static double segment_nearest (const spl_spline *s, size_t k,
                               const double *q, double ua, double ub,
                               double u0, double *u_best) {
  const size_t d = s->d;
  double C[4 * SPL__GEOM_MAX_D], a[4 * SPL__GEOM_MAX_D], p[SPL__GEOM_MAX_D];
  double scale = 0.0, best = INFINITY, m0 = 0.0, m1 = 0.0, s2 = 0.0, R = 0.0;
  double M2, S;
  size_t j;
  spl__ucoeffs(s, k, C, NULL);
  for (j = 0; j < d; j++) {  /* P(u) - q = a0 + a1 u + a2 u^2 + a3 u^3 */
    a[j] = C[j] - q[j];
    a[d + j] = C[d + j];
    a[2 * d + j] = C[2 * d + j];
    a[3 * d + j] = C[3 * d + j];
  }
  for (j = 0; j < 4 * d; j++) if (fabs(a[j]) > scale) scale = fabs(a[j]);
  if (!(scale > 0.0) || !(scale < INFINITY)) {  /* q on a still segment */
    *u_best = ua;
    for (j = 0; j < d; j++) p[j] = spl__ucubic(C + j, d, 0, ua);
    return spl__norm(p, q, d);
  }
  if (scale < 1e-100 || scale > 1e100) {  /* keep the products finite */
    const double is = 1.0 / scale;
    for (j = 0; j < 4 * d; j++) a[j] *= is;
  }
  for (j = 0; j < d; j++) {
    const double w0 = 2.0 * a[2 * d + j];                       /* a''(0) */
    const double w1 = 2.0 * a[2 * d + j] + 6.0 * a[3 * d + j];  /* a''(1) */
    const double v = a[d + j] + a[2 * d + j] + 0.75 * a[3 * d + j];
    m0 += w0 * w0;
    m1 += w1 * w1;
    s2 += v * v;  /* |a'(1/2)|^2 */
    R += fabs(a[j]) + fabs(a[d + j]) + fabs(a[2 * d + j]) + fabs(a[3 * d + j]);
  }
  M2 = sqrt(fmax(m0, m1));
  S = sqrt(s2) - 0.5 * M2;
  if (S > 0.0 && S * S > (1.0 + 1e-8) * R * M2) {  /* convex: Newton */
    double lo = ua, hi = ub, u, dg[2], g0 = 0.0, g1 = 0.0;
    int it;
    if (ua == 0.0 && ub == 1.0)  /* g at the ends without Horner */
      for (j = 0; j < d; j++) {
        const double a0 = a[j], a1 = a[d + j], a2 = a[2 * d + j];
        const double a3 = a[3 * d + j];
        g0 += a0 * a1;
        g1 += (a0 + a1 + a2 + a3) * (a1 + 2.0 * a2 + 3.0 * a3);
      }
    else {
      g0 = g_at(a, d, ua, NULL);
      g1 = g_at(a, d, ub, NULL);
    }
    if (g0 >= 0.0) u = ua;
    else if (g1 <= 0.0) u = ub;
    else {
      u = u0 > lo && u0 < hi ? u0 : 0.5 * (lo + hi);
      for (it = 0; it < 100; it++) {
        const double g = g_at(a, d, u, dg);
        double nu, den = 2.0 * dg[0] * dg[0] - g * dg[1];
        int halley = den >= dg[0] * dg[0];  /* near the root */
        if (g == 0.0) break;
        if (g < 0.0) lo = u; else hi = u;
        /* Halley's step (cubic convergence), or Newton's far from the root */
        nu = halley ? u - 2.0 * g * dg[0] / den
           : dg[0] > 0.0 ? u - g / dg[0] : 0.5 * (lo + hi);
        if (!(nu > lo && nu < hi)) {  /* left the bracket */
          nu = 0.5 * (lo + hi);
          halley = 0;
        }
        /* a step of 1e-6 (Halley) or 1e-9 (Newton) leaves an error of the
        ** order of its cube or square, below rounding */
        if (fabs(nu - u) <= (halley ? 1e-6 : 1e-9)
            || hi - lo <= 4.0 * DBL_EPSILON) {
          u = nu;
          break;
        }
        u = nu;
      }
    }
    *u_best = u;
    for (j = 0; j < d; j++) p[j] = spl__ucubic(C + j, d, 0, u);
    return spl__norm(p, q, d);
  }
  {
    double c[6] = {0, 0, 0, 0, 0, 0}, u[7];
    int r, nr;
    if (!(scale < 1e-100 || scale > 1e100)) {  /* scaled for the quintic */
      const double is = 1.0 / scale;
      for (j = 0; j < 4 * d; j++) a[j] *= is;
    }
    for (j = 0; j < d; j++) {  /* a . a', a quintic */
      const double a0 = a[j], a1 = a[d + j], a2 = a[2 * d + j];
      const double a3 = a[3 * d + j];
      c[0] += a0 * a1;
      c[1] += a1 * a1 + 2.0 * a0 * a2;
      c[2] += 3.0 * a1 * a2 + 3.0 * a0 * a3;
      c[3] += 2.0 * a2 * a2 + 4.0 * a1 * a3;
      c[4] += 5.0 * a2 * a3;
      c[5] += 3.0 * a3 * a3;
    }
    u[0] = ua;
    u[1] = ub;
    nr = spl__poly_roots(c, 5, ua, ub, u + 2);
    for (r = 0; r < 2 + nr; r++) {
      double dist;
      for (j = 0; j < d; j++) p[j] = spl__ucubic(C + j, d, 0, u[r]);
      dist = spl__norm(p, q, d);
      if (dist < best) { best = dist; *u_best = u[r]; }
    }
  }
  return best;
}


/* u in [0, 1] of t in segment k (t in the segment's span). */
static double u_in (const spl_spline *s, size_t k, double t) {
  const double *T = SPL__KNOTS(s);
  const double u = (t - T[k]) / (T[k + 1] - T[k]);
  return u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u;
}

/* }====================================================== */


/*
** {======================================================
** The nearest point
** =======================================================
*/

typedef struct query {
  const spl_spline *s;
  const double *bvh, *q;
  size_t d, ka, kb;            /* the segments the range touches */
  int ranged;                  /* a range narrower than the domain */
  double ta, tb;               /* the range */
  double best, best2, bt, bu;  /* the best so far: distance, t, u */
  size_t bk;
  size_t cnt[MAX_LEVELS], off[MAX_LEVELS];
  int levels;
} query;


/* Solve segment k (inside the range) and keep it if it is better; a tie
** goes to the smaller t, so the answer does not depend on the order.
** prune: skip it if its chord's bound is no better than the best. */
static void visit_leaf (query *Q, size_t k, int prune) {
  const spl_spline *s = Q->s;
  const double *T = SPL__KNOTS(s);
  const double ua = k == Q->ka ? u_in(s, k, Q->ta) : 0.0;
  const double ub = k == Q->kb ? u_in(s, k, Q->tb) : 1.0;
  double u, u0, t, dist;
  {  /* first the chord's bound (the segment strays little from its
     ** chord), and where Newton's method starts: q's place along it */
    const double cd = chord_distance(s, k, Q->q, &u0);
    if (prune && Q->bvh != NULL && cd - STRAY(Q->bvh, k) > Q->best) return;
  }
  dist = segment_nearest(s, k, Q->q, ua, ub, u0, &u);
  if (k == Q->ka && u == ua) t = Q->ta;       /* the range's ends exactly */
  else if (k == Q->kb && u == ub) t = Q->tb;
  else if (u == 1.0) t = T[k + 1];
  else t = T[k] + u * (T[k + 1] - T[k]);
  if (dist < Q->best || (dist == Q->best && t < Q->bt)) {
    Q->best = dist;
    Q->best2 = dist * dist;
    Q->bt = t;
    Q->bk = k;
    Q->bu = u;
  }
}


/* 1 if node i of level L covers a segment of the range. */
static int in_range (const query *Q, int L, size_t i) {
  size_t first = i, last = i;
  int l;
  for (l = 0; l < L; l++) {
    first *= ARITY;
    last = last * ARITY + ARITY - 1;
  }
  return first <= Q->kb && last >= Q->ka;
}


static double node_d2 (const query *Q, int L, size_t i) {
  const double *lo = Q->bvh + Q->off[L] + 2 * Q->d * i;
  return box_d2(lo, lo + Q->d, Q->q, Q->d);
}


/* Ask for what a node pushed will need when popped: its children's boxes,
** or a segment's points and tangents, so that the misses of a long curve
** overlap instead of following one another. */
static void prefetch_node (const query *Q, int L, size_t i) {
#if defined(__GNUC__) && !defined(SPL_NO_PREFETCH)
  if (L > 0) {
    const double *c = Q->bvh + Q->off[L - 1] + 2 * Q->d * ARITY * i;
    __builtin_prefetch(c);
    __builtin_prefetch(c + 8);
    __builtin_prefetch(c + 16);
  }
  else {
    const spl_spline *s = Q->s;
    __builtin_prefetch(SPL__POINTS(s) + i * s->d);
    __builtin_prefetch(SPL__TOUT(s) + i * s->d);
    __builtin_prefetch(SPL__TIN(s) + (i + 1) * s->d);
    __builtin_prefetch(Q->bvh + BVH_HEAD + i);
  }
#else
  (void)Q; (void)L; (void)i;
#endif
}


typedef struct node {
  int L;
  size_t i;
  double d2;
} node;


/* The children c0..c1 - 1 of level L (all but skip) that may hold a
** better point, pushed farthest first so that the nearest is popped
** first. */
static int push_children (const query *Q, int L, size_t c0, size_t c1,
                          size_t skip, node *stack, int sp) {
  double d2[ARITY];
  size_t idx[ARITY], ci;
  int nc = 0, x, y;
  if (c1 > Q->cnt[L]) c1 = Q->cnt[L];
  for (ci = c0; ci < c1; ci++) {
    double v;
    if (ci == skip || (Q->ranged && !in_range(Q, L, ci))) continue;
    v = node_d2(Q, L, ci);
    if (v > Q->best2) continue;
    d2[nc] = v;
    idx[nc++] = ci;
  }
  for (y = 0; y < nc; y++) {  /* farthest first (selection: a few at most) */
    int far = y;
    for (x = y + 1; x < nc; x++) if (d2[x] > d2[far]) far = x;
    prefetch_node(Q, L, idx[far]);
    stack[sp].L = L;
    stack[sp].i = idx[far];
    stack[sp++].d2 = d2[far];
    d2[far] = d2[y];
    idx[far] = idx[y];
  }
  return sp;
}


/* Depth first from the nodes on the stack, nearer child first, skipping
** every node farther than the best so far. */
static void descend (query *Q, node *stack, int sp) {
  while (sp > 0) {
    const node nd = stack[--sp];
    if (nd.d2 > Q->best2) continue;
    if (nd.L == 0) { visit_leaf(Q, nd.i, 1); continue; }
    sp = push_children(Q, nd.L - 1, ARITY * nd.i, ARITY * nd.i + ARITY,
                       (size_t)-1, stack, sp);
  }
}


/* Every segment of the range, solved: the query without a hierarchy. */
static void scan (query *Q) {
  size_t k;
  for (k = Q->ka; k <= Q->kb; k++) visit_leaf(Q, k, 1);
}


/* The query's range and hint checked and set up in Q. */
static spl_code start_query (query *Q, const spl_spline *s, const double *bvh,
                             const double *q, const spl_near_opts *o,
                             spl_status *st) {
  const double *T = SPL__KNOTS(s);
  size_t j;
  Q->s = s;
  Q->bvh = bvh;
  Q->q = q;
  Q->d = s->d;
  Q->ta = T[0];
  Q->tb = T[s->n - 1];
  for (j = 0; j < s->d; j++)
    if (!isfinite(q[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_QUERY, SPL_ITEM_NONE, 0, j,
                                     q[j]), NULL,
                       "coordinate %zu of the query point is not finite (%g)",
                       j + 1, spl__shown(q[j]));
  if (o != NULL && o->range != NULL) {
    const double a = o->range[0], b = o->range[1];
    if (!isfinite(a) || !isfinite(b))
      return spl__fail(st, SPL_EDOMAIN,
                       spl__at_value(SPL_FIELD_RANGE, SPL_ITEM_NONE, 0,
                                     SPL_NO_COORD, isfinite(a) ? b : a), NULL,
                       "range {%g, %g} is not finite", spl__shown(a),
                       spl__shown(b));
    if (a > b)
      return spl__fail(st, SPL_EDOMAIN,
                       spl__at_value(SPL_FIELD_RANGE, SPL_ITEM_NONE, 0,
                                     SPL_NO_COORD, a), NULL,
                       "range {%g, %g}: t0 > t1", a, b);
    if (a < T[0] || b > T[s->n - 1])
      return spl__fail(st, SPL_EDOMAIN,
                       spl__at_value(SPL_FIELD_RANGE, SPL_ITEM_NONE, 0,
                                     SPL_NO_COORD, a < T[0] ? a : b), NULL,
                       "range {%g, %g} is not inside the domain [%g, %g]",
                       a, b, T[0], T[s->n - 1]);
    Q->ta = a;
    Q->tb = b;
  }
  if (o != NULL && o->hint != NULL && !isfinite(*o->hint))
    return spl__fail(st, SPL_EDOMAIN,
                     spl__at_value(SPL_FIELD_HINT, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, *o->hint), NULL,
                     "hint is not finite (%g)", spl__shown(*o->hint));
  Q->ka = 0;
  Q->kb = s->n - 2;
  if (o != NULL && o->range != NULL) {
    Q->ka = spl__find_segment(s, Q->ta, NULL);
    Q->kb = spl__find_segment(s, Q->tb, NULL);
    if (Q->kb > Q->ka && Q->tb == T[Q->kb]) Q->kb--;  /* ends at a knot */
  }
  Q->ranged = Q->ka > 0 || Q->kb + 2 < s->n;
  Q->best = Q->best2 = INFINITY;
  Q->bt = INFINITY;
  Q->bu = 0.0;
  Q->bk = Q->ka;
  Q->levels = 0;  /* the levels' offsets when first needed */
  Q->off[0] = BVH_HEAD + 2 * (s->n - 1);
  return SPL_OK;
}


/* After the hinted segment k: its window solved (what the box and the
** chord's bound do not rule out), 1 if that is the answer: every segment
** outside the window is at least k's clearance from k's box, so at least
** the clearance less q's distance to the box from q. */
static int certified (query *Q, size_t k) {
  const size_t m = Q->s->n - 1;
  const int closed = Q->s->wrap > 0;  /* the window of the clearance */
  const double *box = Q->bvh + Q->off[0] + 2 * Q->d * k;
  size_t o;
  for (o = 1; o <= WINDOW; o++) {
    int side;
    for (side = 0; side < 2; side++) {
      size_t j;
      if (side == 0) {
        if (k >= o) j = k - o; else if (closed) j = k + m - o; else continue;
      }
      else {
        if (k + o < m) j = k + o; else if (closed) j = k + o - m; else continue;
      }
      if (j < Q->ka || j > Q->kb || node_d2(Q, 0, j) > Q->best2) continue;
      visit_leaf(Q, j, 1);
    }
  }
  return CLEAR(Q->bvh, m, k) - sqrt(box_d2(box, box + Q->d, Q->q, Q->d))
         >= Q->best;
}


/* The query, set up: from the hint's segment up, or from the root. */
static void run_query (query *Q, const double *hint) {
  node stack[ARITY * MAX_LEVELS];
  if (Q->bvh == NULL) { scan(Q); return; }
  if (hint != NULL) {
    const spl_spline *s = Q->s;
    const double *T = SPL__KNOTS(s);
    double h = *hint;
    size_t k, i;
    int L;
    if (s->wrap > 0 && (h < T[0] || h > T[s->n - 1])) {  /* wrapped */
      const double per = T[s->n - 1] - T[0];
      h = T[0] + fmod(h - T[0], per);
      if (h < T[0]) h += per;
    }
    h = h < Q->ta ? Q->ta : h > Q->tb ? Q->tb : h;
    k = spl__find_segment(s, h, NULL);
    if (k < Q->ka) k = Q->ka;
    if (k > Q->kb) k = Q->kb;
    visit_leaf(Q, k, 0);  /* solved first, whatever its bounds */
    if (certified(Q, k)) return;
    Q->levels = level_offsets(s->n - 1, s->d, Q->cnt, Q->off);
    for (L = 0, i = k; L + 1 < Q->levels; L++, i /= ARITY) {
      const size_t c0 = i / ARITY * ARITY;
      descend(Q, stack, push_children(Q, L, c0, c0 + ARITY, i, stack, 0));
    }
    return;
  }
  Q->levels = level_offsets(Q->s->n - 1, Q->s->d, Q->cnt, Q->off);
  stack[0].L = Q->levels - 1;
  stack[0].i = 0;
  stack[0].d2 = 0.0;
  descend(Q, stack, 1);
}


/* The answer of a finished query into the outputs. */
static void finish_query (const query *Q, double *t, double *dist,
                          double *point) {
  *t = Q->bt;
  *dist = Q->best;
  if (point != NULL) {
    double C[4 * SPL__GEOM_MAX_D];
    size_t j;
    spl__ucoeffs(Q->s, Q->bk, C, NULL);
    for (j = 0; j < Q->d; j++) point[j] = spl__ucubic(C + j, Q->d, 0, Q->bu);
  }
}


spl_code spl_closest_opts (const spl_spline *s, const double *bvh,
                           const double *q, const spl_near_opts *o,
                           double *t, double *dist, double *point,
                           spl_status *st) {
  query Q;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(q, SPL_FIELD_QUERY, "q", st)) != SPL_OK
      || (rc = spl__need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK
      || (rc = spl__need(dist, SPL_FIELD_OUTPUT, "dist", st)) != SPL_OK)
    return rc;
  if (bvh != NULL && (rc = check_bvh(s, bvh, st)) != SPL_OK) return rc;
  if ((rc = start_query(&Q, s, bvh, q, o, st)) != SPL_OK) return rc;
  run_query(&Q, o ? o->hint : NULL);
  finish_query(&Q, t, dist, point);
  return SPL_OK;
}


spl_code spl_closest_many (const spl_spline *s, const double *bvh,
                           const double *qs, size_t m,
                           const spl_near_opts *o, double *ts, double *dists,
                           double *points, spl_status *st) {
  spl_near_opts one;
  double prev;
  size_t i;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (m > 0
          && ((rc = spl__need(qs, SPL_FIELD_QUERY, "qs", st)) != SPL_OK
              || (rc = spl__need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK
              || (rc = spl__need(dists, SPL_FIELD_OUTPUT, "dists", st))
                 != SPL_OK)))
    return rc;
  if (bvh != NULL && (rc = check_bvh(s, bvh, st)) != SPL_OK) return rc;
  if (o != NULL) one = *o;
  else memset(&one, 0, sizeof one);
  for (i = 0; i < m; i++) {
    query Q;
    if ((rc = start_query(&Q, s, bvh, qs + i * s->d, &one, st)) != SPL_OK) {
      if (st != NULL && st->field == SPL_FIELD_QUERY) {
        st->item = SPL_ITEM_ELEMENT;
        st->index = i;
      }
      return rc;
    }
    run_query(&Q, one.hint);
    finish_query(&Q, ts + i, dists + i, points ? points + i * s->d : NULL);
    if (one.chain) { prev = ts[i]; one.hint = &prev; }
  }
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** The box list and the nearest point through it (the older API)
** =======================================================
*/

size_t spl_boxes_size (size_t n, size_t d) {
  const size_t m = n - 1;
  return 2 * d * (m + (m + GROUP - 1) / GROUP);
}


spl_code spl_boxes (const spl_spline *s, double *boxes, spl_status *st) {
  const size_t d = s ? s->d : 0, m = s ? s->n - 1 : 0;
  double *group;
  size_t k, j;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(boxes, SPL_FIELD_OUTPUT, "boxes", st)) != SPL_OK)
    return rc;
  group = boxes + 2 * d * m;
  for (k = 0; k < m; k++) {
    double *lo = boxes + 2 * d * k, *hi = lo + d;
    double *glo = group + 2 * d * (k / GROUP), *ghi = glo + d;
    for (j = 0; j < d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
    spl__segment_box(s, k, lo, hi);
    if (k % GROUP == 0)
      for (j = 0; j < d; j++) glo[j] = lo[j], ghi[j] = hi[j];
    for (j = 0; j < d; j++) {
      if (lo[j] < glo[j]) glo[j] = lo[j];
      if (hi[j] > ghi[j]) ghi[j] = hi[j];
    }
  }
  return SPL_OK;
}


spl_code spl_closest (const spl_spline *s, const double *q,
                      const double *boxes, double *t, double *dist,
                      spl_status *st) {
  const size_t d = s ? s->d : 0, m = s ? s->n - 1 : 0;
  const size_t groups = (m + GROUP - 1) / GROUP;
  query Q;
  size_t k, g;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(q, SPL_FIELD_QUERY, "q", st)) != SPL_OK
      || (rc = spl__need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK
      || (rc = spl__need(dist, SPL_FIELD_OUTPUT, "dist", st)) != SPL_OK
      || (rc = start_query(&Q, s, NULL, q, NULL, st)) != SPL_OK)
    return rc;
  if (boxes == NULL) scan(&Q);
  else {
    const double *group = boxes + 2 * d * m;
    size_t near = 0;
    double nd = INFINITY;
    for (g = 0; g < groups; g++) {  /* start in the nearest group */
      const double dg = box_d2(group + 2 * d * g, group + 2 * d * g + d, q, d);
      if (dg < nd) { nd = dg; near = g; }
    }
    for (g = 0; g < groups; g++) {
      const size_t gg = (near + g) % groups;
      const double *glo = group + 2 * d * gg;
      if (box_d2(glo, glo + d, q, d) > Q.best2) continue;
      for (k = gg * GROUP; k < m && k < (gg + 1) * GROUP; k++) {
        const double *lo = boxes + 2 * d * k;
        if (box_d2(lo, lo + d, q, d) > Q.best2) continue;
        visit_leaf(&Q, k, 1);
      }
    }
  }
  finish_query(&Q, t, dist, NULL);
  return SPL_OK;
}

/* }====================================================== */


/*
** {======================================================
** Crossings of a plane
** =======================================================
*/

typedef struct cross {
  const spl_spline *s;
  const double *bvh, *nv;
  double c, tol;
  double *ts;
  size_t cap, count;
  double first, last; /* the first and last t reported */
  int flat;           /* the segment before lay in the plane */
  size_t cnt[MAX_LEVELS], off[MAX_LEVELS];
} cross;


static void report (cross *X, double t) {
  if (X->count > 0 && t == X->last) return;  /* a knot, once */
  if (X->count == 0) X->first = t;
  if (X->count < X->cap) X->ts[X->count] = t;
  X->count++;  /* counted beyond cap too: the caller learns the size */
  X->last = t;
}


/* The roots of n . P(u) - c on segment k, in order. */
static void cross_segment (cross *X, size_t k) {
  const spl_spline *s = X->s;
  const size_t d = s->d;
  const double *T = SPL__KNOTS(s);
  double C[4 * SPL__GEOM_MAX_D], h[4], mag[4], u[3];
  size_t j;
  int i, r, nr, flat = 1, after_flat = X->flat;
  spl__ucoeffs(s, k, C, NULL);
  for (i = 0; i < 4; i++) {
    h[i] = i == 0 ? -X->c : 0.0;
    mag[i] = i == 0 ? fabs(X->c) : 0.0;
    for (j = 0; j < d; j++) {
      h[i] += X->nv[j] * C[i * d + j];
      mag[i] += fabs(X->nv[j] * C[i * d + j]);
    }
    if (fabs(h[i]) > 16.0 * DBL_EPSILON * mag[i]) flat = 0;
  }
  if (flat) {  /* the segment lies in the plane: its start stands for it */
    if (!X->flat) report(X, T[k]);
    X->flat = 1;
    return;
  }
  X->flat = 0;
  nr = spl__poly_roots(h, 3, 0.0, 1.0, u);
  for (r = 0; r < nr; r++) {
    if (after_flat && u[r] == 0.0) continue;  /* the stretch's end */
    report(X, u[r] == 1.0 ? T[k + 1] : T[k] + u[r] * (T[k + 1] - T[k]));
  }
}


/* 1 if the plane may meet node i of level L: c within the range of n . x
** over its box (widened by the rounding of the dot products). */
static int may_cross (const cross *X, int L, size_t i) {
  const size_t d = X->s->d;
  const double *lo = X->bvh + X->off[L] + 2 * d * i, *hi = lo + d;
  double mn = 0.0, mx = 0.0, mag = fabs(X->c);
  size_t j;
  for (j = 0; j < d; j++) {
    const double a = X->nv[j] * lo[j], b = X->nv[j] * hi[j];
    mn += fmin(a, b);
    mx += fmax(a, b);
    mag += fmax(fabs(a), fabs(b));
  }
  mag *= 8.0 * DBL_EPSILON;
  return !(X->c < mn - mag || X->c > mx + mag);
}


/* Left to right from node i of level L, skipping what cannot cross. */
static void cross_node (cross *X, int L, size_t i) {
  size_t c;
  if (!may_cross(X, L, i)) { X->flat = 0; return; }
  if (L == 0) { cross_segment(X, i); return; }
  for (c = ARITY * i; c < ARITY * (i + 1) && c < X->cnt[L - 1]; c++)
    cross_node(X, L - 1, c);
}


spl_code spl_crossings (const spl_spline *s, const double *bvh,
                        const double *normal, double c, double *ts,
                        size_t cap, size_t *count, spl_status *st) {
  cross X;
  double nn = 0.0;
  size_t j, k;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = spl__need(normal, SPL_FIELD_NORMAL, "normal", st)) != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK
      || (cap > 0
          && (rc = spl__need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK))
    return rc;
  if (bvh != NULL && (rc = check_bvh(s, bvh, st)) != SPL_OK) return rc;
  for (j = 0; j < s->d; j++) {
    if (!isfinite(normal[j]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_NORMAL, SPL_ITEM_NONE, 0, j,
                                     normal[j]), NULL,
                       "normal: coordinate %zu is not finite (%g)", j + 1,
                       spl__shown(normal[j]));
    nn += fabs(normal[j]);
  }
  if (nn == 0.0)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_NORMAL, SPL_ITEM_NONE, 0),
                     NULL, "normal: the zero vector has no direction");
  if (!isfinite(c))
    return spl__fail(st, SPL_ENONFINITE,
                     spl__at_value(SPL_FIELD_QUERY, SPL_ITEM_NONE, 0,
                                   SPL_NO_COORD, c), NULL,
                     "c is not finite (%g)", spl__shown(c));
  X.s = s;
  X.bvh = bvh;
  X.nv = normal;
  X.c = c;
  X.ts = ts;
  X.cap = cap;
  X.count = 0;
  X.first = X.last = NAN;
  X.flat = 0;
  if (bvh != NULL) {
    const int levels = level_offsets(s->n - 1, s->d, X.cnt, X.off);
    cross_node(&X, levels - 1, 0);
  }
  else
    for (k = 0; k + 1 < s->n; k++) cross_segment(&X, k);
  if (s->wrap > 0 && X.count > 1 && X.last == SPL__KNOTS(s)[s->n - 1]
      && X.first == SPL__KNOTS(s)[0])
    X.count--;  /* the closing point is the first: once */
  *count = X.count;
  return SPL_OK;
}

/* }====================================================== */
