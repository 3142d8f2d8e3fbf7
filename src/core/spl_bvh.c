/*
** spl_bvh.c -- a bounding-volume hierarchy over a spline's segments (its
** layout in spl_bvh.h), the nearest point through it (with a range and a
** hint), many nearest points; and the box list (spl_boxes) that
** spl_closest, the short form of the same query, prunes with. The
** crossings of a plane, which read the hierarchy too, are spl_cross.c.
**
** The hierarchy is a tree over index ranges: level 0 has a node per
** segment (its exact box), level L + 1 one per ARITY nodes of level L
** (the union of their boxes), up to one root. A curve's consecutive
** segments are neighbours in space, so boxes of index ranges are tight,
** and the tree is built in O(n) with no sorting; node i of level L covers
** segments i A^L .. (i + 1) A^L - 1, so no child pointer is stored.
**
** Laid out for a query far along a long curve, whose cost is trips to
** memory: the boxes of ARITY siblings are stored together, coordinate by
** coordinate (lo_1 of each, then lo_2, ..., hi_d), so that a node's
** children are tested in one pass over a few cache lines; and each
** segment has a record with what solving it needs (its u-form
** coefficients, its knots, how far it strays from its chord, its
** clearances, its convexity bound) side by side, so a query reads no
** array of the spline but the knots, to find a hint's segment.
**
** A nearest-point query searches the children of a node nearest box
** first, skipping every one whose box is farther than the best distance
** so far; a leaf is solved exactly (nearest_on). With a hint, the
** hinted segment is solved first and the tree is then walked up from it,
** each sibling's subtree searched only when its box is nearer than that
** first answer: the same global minimum, found with less work when the
** query moved little. docs/math.md, "The nearest point through a
** hierarchy".
*/
#include <float.h>
#include <math.h>
#include <string.h>

#include "spl_bvh.h"
#include "spl_index.h"
#include "spl_poly.h"
#include "spl_segment.h"
#include "spl_vec.h"

#define GROUP 32          /* segments per group box (spl_boxes) */
#if defined(__GNUC__)
#define INLINE __attribute__((always_inline)) inline
#else
#define INLINE inline
#endif
/* Before a loop over the coordinates that a query runs: unrolled, so that
** in the copies for d = 2 and 3 (visit_leaf) it is straight-line code. At
** -O2 GCC unrolls none of them by itself, and they are most of a query's
** instructions. */
#if defined(__clang__)
#define UNROLL _Pragma("unroll 4")
#elif defined(__GNUC__) && __GNUC__ >= 8
#define UNROLL _Pragma("GCC unroll 4")
#else
#define UNROLL
#endif
#define WINDOW 2          /* a hint's neighbours: segments k-2 .. k+2 */
#define NEAR_WINDOW 1     /* tried first: k-1 .. k+1 */


/* spl__need with its test inline (checked per query). */
INLINE static spl_code need (const void *p, spl_field field,
                             const char *what, spl_status *st) {
  return p != NULL ? SPL_OK : spl__need(p, field, what, st);
}


/*
** {======================================================
** Building
** =======================================================
*/

/* The segments first..last that node i of level L covers (last may lie
** past the curve's last segment). */
static void node_span (int L, size_t i, size_t *first, size_t *last) {
  int l;
  *first = *last = i;
  for (l = 0; l < L; l++) {
    *first *= ARITY;
    *last = *last * ARITY + ARITY - 1;
  }
}


/* Where segment k's box and record are, in doubles from bvh (no layout
** needed). */
static size_t leaf_box (size_t d, size_t k) {
  return BVH_HEAD + BLOCK_DOUBLES(d) * (k / ARITY) + k % ARITY;
}

static size_t leaf_record (size_t d, size_t k) {
  return BVH_HEAD + BLOCK_DOUBLES(d) * (k / ARITY) + GROUP_DOUBLES(d)
         + REC_DOUBLES(d) * (k % ARITY);
}


size_t spl_bvh_size (size_t n, size_t d) {
  size_t cnt[MAX_LEVELS], g = 0, m;
  int L, levels;
  if (n < 2 || d < 1 || d > SPL__GEOM_MAX_D) return 0;
  m = n - 1;
  levels = level_counts(m, cnt);
  for (L = 1; L < levels; L++) g += groups(cnt[L]);  /* < m/56 + levels */
  if (groups(m) > ((size_t)-1 - BVH_HEAD) / (2 * BLOCK_DOUBLES(d))
      || g > ((size_t)-1 - BVH_HEAD) / (2 * GROUP_DOUBLES(d)))
    return 0;
  return BVH_HEAD + BLOCK_DOUBLES(d) * groups(m) + GROUP_DOUBLES(d) * g;
}


/* Where a segment's chord ends: C_1 + C_2 + C_3 + C_4 (P_{k+1} up to
** rounding), computed alike when building and when querying. */
INLINE static void chord_end (const double *C, size_t d, double *b) {
  size_t j;
  UNROLL
  for (j = 0; j < d; j++)
    b[j] = ((C[j] + C[d + j]) + C[2 * d + j]) + C[3 * d + j];
}


/* How far a segment (u-form coefficients C) strays from its chord, C_1 to
** chord_end: the larger distance of its inner Bezier control points C_1 +
** C_2/3 and P(1) - (C_2 + 2 C_3 + 3 C_4)/3 from the chord. The segment
** lies in the convex hull of its four control points, so within that
** distance of the chord. */
static double chord_stray (const double *C, size_t d) {
  double c[2][SPL__GEOM_MAX_D], b[SPL__GEOM_MAX_D], e = 0.0, mag;
  size_t j;
  int i;
  chord_end(C, d, b);
  for (j = 0; j < d; j++) {
    c[0][j] = C[j] + C[d + j] / 3.0;
    c[1][j] = b[j] - (C[d + j] + 2.0 * C[2 * d + j] + 3.0 * C[3 * d + j])
                     / 3.0;
  }
  for (i = 0; i < 2; i++) {
    const double r = spl__to_chord(c[i], C, b, d, NULL);
    if (r > e) e = r;
  }
  /* rounding in the control points, in the chord's end (a few units of
  ** the coefficients' last place) and in the query's chord distance */
  mag = sqrt(spl__dot(b, b, d));
  for (i = 0; i < 4; i++) mag += sqrt(spl__dot(C + i * d, C + i * d, d));
  return e * (1.0 + 1e-12) + 1e-15 * mag;
}


/* The squared distance between two boxes (0 if they meet). */
static double boxes_d2 (const double *a, const double *b, size_t d) {
  double s2 = 0.0;
  size_t j;
  for (j = 0; j < d; j++) {
    const double g1 = a[j * ARITY] - b[(d + j) * ARITY];
    const double g2 = b[j * ARITY] - a[(d + j) * ARITY];
    const double g = 0.5 * ((g1 + fabs(g1)) + (g2 + fabs(g2)));
    s2 += g * g;
  }
  return s2;
}


/* The segment o before (side 0) or after (side 1) segment k into *j,
** across the closing point when closed; 0 if there is none. */
static int neighbour (size_t k, size_t o, int side, size_t m, int closed,
                      size_t *j) {
  if (side == 0) {
    if (k >= o) *j = k - o; else if (closed) *j = k + m - o; else return 0;
  }
  else {
    if (k + o < m) *j = k + o; else if (closed) *j = k + o - m; else return 0;
  }
  return *j < m;  /* not on a closed curve shorter than o */
}


/* 1 if segments first..last all lie in the window of segment k: within
** w of it (around the closing point too when closed). */
static int in_window (size_t first, size_t last, size_t k, size_t m,
                      int closed, size_t w) {
  size_t j;
  if (last - first > 2 * w) return 0;
  for (j = first; j <= last; j++) {
    size_t gap = j > k ? j - k : k - j;
    if (closed && m - gap < gap) gap = m - gap;
    if (gap > w) return 0;
  }
  return 1;
}


/* Segment k's clearance, squared: how near its box comes to the box of
** any segment outside its window (the w segments on each side), found
** through the boxes built so far (a lower bound of the distance between
** the segments). A hint's query that finds a point nearer than half of
** it, with the window solved, needs to look no further. */
static double clearance2 (const double *bvh, int closed, size_t m, size_t d,
                          const layout *Y, size_t k, size_t w) {
  struct { int L; size_t i; double d2; } stack[ARITY * MAX_LEVELS], c[ARITY];
  const double *box = bvh + box_at(Y, 0, k);
  double c2 = INFINITY;
  int sp = 0;
  {  /* a first candidate: the next outside (if a short closed curve
     ** does not bring it back inside) */
    const size_t j = k + w + 1 < m ? k + w + 1 : k > w ? k - w - 1 : k;
    if (!in_window(j, j, k, m, closed, w))
      c2 = boxes_d2(box, bvh + box_at(Y, 0, j), d);
  }
  stack[sp].L = Y->levels - 1;
  stack[sp].i = 0;
  stack[sp++].d2 = 0.0;
  while (sp > 0) {  /* nearest first, so that c2 shrinks early */
    const int L = stack[--sp].L;
    const size_t i = stack[sp].i;
    size_t ci;
    int nc = 0, x, y;
    if (stack[sp].d2 >= c2) continue;
    if (L == 0) { c2 = stack[sp].d2; continue; }
    for (ci = ARITY * i; ci < ARITY * i + ARITY && ci < Y->cnt[L - 1]; ci++) {
      size_t first, last;
      double d2;
      node_span(L - 1, ci, &first, &last);
      if (last >= m) last = m - 1;
      if (in_window(first, last, k, m, closed, w)) continue;
      d2 = boxes_d2(box, bvh + box_at(Y, L - 1, ci), d);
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
  return c2;
}


/* Segment k's two clearances into its record, from one search: outside
** the near window they are also those of the segments exactly WINDOW
** away (which is all the two windows differ by); shrunk by a rounding's
** worth. */
static void set_clearances (double *bvh, int closed, size_t m, size_t d,
                            const layout *Y, size_t k) {
  double *r = bvh + leaf_record(d, k);
  const double *box = bvh + box_at(Y, 0, k);
  const double wide = clearance2(bvh, closed, m, d, Y, k, WINDOW);
  double near = wide;
  size_t o;
  int side;
  for (o = NEAR_WINDOW + 1; o <= WINDOW; o++)
    for (side = 0; side < 2; side++) {
      size_t j;
      /* unless a short closed curve brings it back into the near window */
      if (neighbour(k, o, side, m, closed, &j)
          && !in_window(j, j, k, m, closed, NEAR_WINDOW))
        near = fmin(near, boxes_d2(box, bvh + box_at(Y, 0, j), d));
    }
  r[REC_CLEAR(d)] = sqrt(wide) * (1.0 - 1e-12);
  r[REC_NEAR(d)] = sqrt(near) * (1.0 - 1e-12);
}


/* The convexity bound of a segment (u-form coefficients C): for a query
** q with sum_j |C_1j - q_j| below it, the squared distance |P(u) - q|^2
** is convex on [0, 1]. Its second derivative is 2 (|a'|^2 + a . a'') with
** a(u) = P(u) - q, at least 2 (S^2 - R M_2) for S = |a'(1/2)| - M_2 / 2 a
** lower bound of |a'| on [0, 1], M_2 the larger |a''| at the ends (a'' is
** linear) and R = sum_j (|C_1j - q_j| + |C_2j| + |C_3j| + |C_4j|) a bound
** of |a|; of these only R depends on q, and S^2 > (1 + 2e-8) R M_2 (a
** margin for rounding) is that sum below S^2 / ((1 + 2e-8) M_2) - R_1.
** -1 (never) when S <= 0, or when the largest of C_2..C_4 lies outside
** 1e-64 .. 1e64: without scaling, Halley's products (g'^2 is of the
** fourth power of a) could then leave the doubles' range. At most 1e64,
** which keeps C_1 - q within that range too. */
static double convex_bound (const double *C, size_t d) {
  double m0 = 0.0, m1 = 0.0, s2 = 0.0, r1 = 0.0, big = 0.0, M2, S, kappa;
  size_t j;
  for (j = 0; j < d; j++) {
    const double c2 = C[d + j], c3 = C[2 * d + j], c4 = C[3 * d + j];
    const double w0 = 2.0 * c3, w1 = 2.0 * c3 + 6.0 * c4;  /* a''(0), a''(1) */
    const double v = c2 + c3 + 0.75 * c4;                  /* a'(1/2) */
    m0 += w0 * w0;
    m1 += w1 * w1;
    s2 += v * v;
    r1 += fabs(c2) + fabs(c3) + fabs(c4);
    big = fmax(big, fmax(fabs(c2), fmax(fabs(c3), fabs(c4))));
  }
  if (!(big >= 1e-64 && big <= 1e64)) return -1.0;
  M2 = sqrt(fmax(m0, m1));
  S = sqrt(s2) - 0.5 * M2;
  if (!(S > 0.0)) return -1.0;
  if (M2 == 0.0) return 1e64;  /* a'' = 0: the distance's square is convex */
  kappa = S * S / ((1.0 + 2e-8) * M2) - r1;
  return kappa < 1e64 ? kappa : 1e64;
}


/* What solving segment k needs of its record, its coefficients, knots
** and convexity bound (all that a query without a hierarchy fills in),
** into r. */
static void solve_part (const spl_spline *s, size_t k, double *r) {
  const size_t d = s->d;
  spl__ucoeffs(s, k, r, NULL);
  r[REC_T(d)] = SPL__KNOTS(s)[k];
  r[REC_T(d) + 1] = SPL__KNOTS(s)[k + 1];
  {
    double b[SPL__GEOM_MAX_D], den = 0.0;
    size_t j;
    chord_end(r, d, b);
    for (j = 0; j < d; j++) den += (b[j] - r[j]) * (b[j] - r[j]);
    r[REC_INV(d)] = den > 0.0 ? 1.0 / den : 0.0;
  }
  r[REC_CONVEX(d)] = convex_bound(r, d);
}


spl_code spl_bvh_build (const spl_spline *s, double *bvh, spl_status *st) {
  layout Y;
  size_t d, m, k, i, j, c;
  int L;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = need(bvh, SPL_FIELD_BVH, "bvh", st)) != SPL_OK)
    return rc;
  d = s->d;
  m = s->n - 1;
  layout_of(m, d, &Y);
  bvh[0] = BVH_MAGIC;
  bvh[1] = (double)s->n;
  bvh[2] = (double)d;
  bvh[3] = (double)Y.levels;
  for (L = 0; L < Y.levels; L++)  /* every box empty, the padding too */
    for (i = 0; i < groups(Y.cnt[L]) * ARITY; i++) {
      double *box = bvh + box_at(&Y, L, i);
      for (j = 0; j < d; j++) {
        box[j * ARITY] = INFINITY;
        box[(d + j) * ARITY] = -INFINITY;
      }
    }
  for (k = m; k % ARITY != 0; k++)  /* the last block's unused records */
    memset(bvh + leaf_record(d, k), 0, REC_DOUBLES(d) * sizeof(double));
  for (k = 0; k < m; k++) {
    double *r = bvh + leaf_record(d, k);
    double *box = bvh + box_at(&Y, 0, k);
    double lo[SPL__GEOM_MAX_D], hi[SPL__GEOM_MAX_D];
    solve_part(s, k, r);
    r[REC_STRAY(d)] = chord_stray(r, d);
    for (j = 0; j < d; j++) lo[j] = INFINITY, hi[j] = -INFINITY;
    spl__segment_box(s, k, lo, hi);
    for (j = 0; j < d; j++) {
      box[j * ARITY] = lo[j];
      box[(d + j) * ARITY] = hi[j];
    }
  }
  for (L = 1; L < Y.levels; L++)
    for (i = 0; i < Y.cnt[L]; i++) {
      double *box = bvh + box_at(&Y, L, i);
      for (c = ARITY * i; c < ARITY * (i + 1) && c < Y.cnt[L - 1]; c++) {
        const double *a = bvh + box_at(&Y, L - 1, c);
        for (j = 0; j < d; j++) {
          box[j * ARITY] = fmin(box[j * ARITY], a[j * ARITY]);
          box[(d + j) * ARITY] = fmax(box[(d + j) * ARITY],
                                      a[(d + j) * ARITY]);
        }
      }
    }
  for (k = 0; k < m; k++) set_clearances(bvh, s->wrap > 0, m, d, &Y, k);
  return SPL_OK;
}



/* }====================================================== */


/*
** {======================================================
** One segment
** =======================================================
*/

/* The squared distance from q to a box (0 inside), its lo[] and hi[]
** stride apart: a lower bound of the squared distance to anything in it.
** Overflow gives infinity, underflow 0: both only weaken the pruning. */
static double box_d2 (const double *lo, const double *hi, size_t stride,
                      const double *q, size_t d) {
  double s2 = 0.0;
  size_t j;
  UNROLL
  for (j = 0; j < d; j++) {  /* max(x, 0) = (x + |x|)/2: no branch */
    const double a = lo[j * stride] - q[j], b = q[j] - hi[j * stride];
    const double g = 0.5 * ((a + fabs(a)) + (b + fabs(b)));
    s2 += g * g;
  }
  return s2;
}


/* The same for every box of a group at once, into d2[ARITY] (an empty
** box, lo > hi by infinities, is infinitely far). */
static void group_d2 (const double *group, const double *q, size_t d,
                      double *d2) {
  size_t j, c;
  for (c = 0; c < ARITY; c++) d2[c] = 0.0;
  UNROLL
  for (j = 0; j < d; j++) {
    const double *lo = group + j * ARITY, *hi = group + (d + j) * ARITY;
    const double x = q[j];
    for (c = 0; c < ARITY; c++) {  /* one pass over ARITY: vectorised */
      const double a = lo[c] - x, b = x - hi[c];
      const double g = 0.5 * ((a + fabs(a)) + (b + fabs(b)));
      d2[c] += g * g;
    }
  }
}


/* The squared distance from q to the chord of a segment (its record C),
** and where along it (0..1). */
INLINE static double chord_d2 (const double *C, size_t d, const double *q,
                               double *u) {
  const double inv = C[REC_INV(d)];
  double b[SPL__GEOM_MAX_D], num = 0.0, den = 0.0, r = 0.0, w = 0.0;
  size_t j;
  chord_end(C, d, b);
  UNROLL
  for (j = 0; j < d; j++) {  /* as spl__to_chord, but squared */
    const double c = b[j] - C[j];
    num += c * (q[j] - C[j]);
    den += c * c;
  }
  if (den > 0.0 && num > 0.0)  /* 1/den overflows for a chord of 1e-154 */
    w = num >= den ? 1.0 : inv < INFINITY ? num * inv : num / den;
  UNROLL
  for (j = 0; j < d; j++) {
    const double g = C[j] + w * (b[j] - C[j]) - q[j];
    r += g * g;
  }
  *u = w;
  return r;
}


/* |p - q|: spl__norm, with its common case inline. */
INLINE static double distance (const double *p, const double *q, size_t d) {
  double ss = 0.0;
  size_t j;
  UNROLL
  for (j = 0; j < d; j++) ss += (p[j] - q[j]) * (p[j] - q[j]);
  return ss > 1e-280 && ss < 1e280 ? sqrt(ss) : spl__norm(p, q, d);
}


/* P(u) of a segment (u-form coefficients C) into p. */
INLINE static void point_at (const double *C, size_t d, double u, double *p) {
  size_t j;
  UNROLL
  for (j = 0; j < d; j++) p[j] = spl__ucubic(C + j, d, 0, u);
}


/* |P(u) - q|. */
INLINE static double distance_at (const double *C, size_t d, const double *q,
                                  double u) {
  double p[SPL__GEOM_MAX_D];
  point_at(C, d, u, p);
  return distance(p, q, d);
}


/* a(u), a'(u), a''(u) of one coordinate's cubic c1 + a[d] u + a[2d] u^2 +
** a[3d] u^3 (its constant term apart: the segment's, less q's). */
#define CUBIC3(c1, a, d, u, x, x1, x2) do { \
    const double c2_ = (a)[d], c3_ = (a)[2 * (d)], c4_ = (a)[3 * (d)]; \
    x = (c1) + (u) * (c2_ + (u) * (c3_ + (u) * c4_)); \
    x1 = c2_ + (u) * (2.0 * c3_ + (u) * 3.0 * c4_); \
    x2 = 2.0 * c3_ + 6.0 * (u) * c4_; \
  } while (0)


/* g(u) = a(u) . a'(u) and, if dg is not NULL, g'(u) and g''(u) into
** dg[0..1]; a's constant terms in a0[], the others in A as above. */
INLINE static double g_at (const double *a0, const double *A, size_t d,
                           double u, double *dg) {
  double g = 0.0, h = 0.0, h2 = 0.0;
  size_t j;
  UNROLL
  for (j = 0; j < d; j++) {
    double x, x1, x2;
    CUBIC3(a0[j], A + j, d, u, x, x1, x2);
    g += x * x1;
    h += x1 * x1 + x * x2;
    h2 += 3.0 * x1 * x2 + 6.0 * x * A[3 * d + j];
  }
  if (dg) { dg[0] = h; dg[1] = h2; }
  return g;
}


/* The root of g in [ua, ub], g increasing there (the squared distance
** convex), or the end where g does not change sign: the minimum of the
** squared distance over [ua, ub]. Halley's method (Newton's far from the
** root) safeguarded by bisection, from u0. */
INLINE static double halley_on (const double *a0, const double *A, size_t d,
                                double ua, double ub, double u0) {
  double lo = ua, hi = ub, u, dg[2], g0 = 0.0, g1 = 0.0;
  size_t j;
  int it;
  if (ua == 0.0 && ub == 1.0)  /* g at the ends without Horner */
    UNROLL
    for (j = 0; j < d; j++) {
      const double a1 = A[d + j], a2 = A[2 * d + j], a3 = A[3 * d + j];
      g0 += a0[j] * a1;
      g1 += (a0[j] + a1 + a2 + a3) * (a1 + 2.0 * a2 + 3.0 * a3);
    }
  else {
    g0 = g_at(a0, A, d, ua, NULL);
    g1 = g_at(a0, A, d, ub, NULL);
  }
  if (g0 >= 0.0) return ua;
  if (g1 <= 0.0) return ub;
  u = u0 > lo && u0 < hi ? u0 : 0.5 * (lo + hi);
  for (it = 0; it < 100; it++) {
    const double g = g_at(a0, A, d, u, dg);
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
        || hi - lo <= 4.0 * DBL_EPSILON)
      return nu;
    u = nu;
  }
  return u;
}


/* The point of a segment (coefficients C) nearest to q for u in [ua, ub]
** when its squared distance may not be convex: every root of the quintic
** g(u) = a(u) . a'(u) in [ua, ub] and both ends compared (spl__poly_roots
** misses none), with a(u) = (P(u) - q) / scale scaled by its largest
** coefficient (which moves no root). *u and its distance. */
static double roots_on (const double *C, size_t d, const double *q,
                        double ua, double ub, double *u_best) {
  double a[4 * SPL__GEOM_MAX_D], c[6] = {0, 0, 0, 0, 0, 0};
  double u[7], scale = 0.0, best = INFINITY;
  size_t j;
  int r, nr;
  for (j = 0; j < d; j++) {  /* P(u) - q = a0 + a1 u + a2 u^2 + a3 u^3 */
    a[j] = C[j] - q[j];
    a[d + j] = C[d + j];
    a[2 * d + j] = C[2 * d + j];
    a[3 * d + j] = C[3 * d + j];
  }
  for (j = 0; j < 4 * d; j++) if (fabs(a[j]) > scale) scale = fabs(a[j]);
  if (!(scale > 0.0) || !(scale < INFINITY)) {  /* q on a still segment */
    *u_best = ua;
    return distance_at(C, d, q, ua);
  }
  {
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
  u[0] = *u_best = ua;
  u[1] = ub;
  nr = spl__poly_roots(c, 5, ua, ub, u + 2);
  for (r = 0; r < 2 + nr; r++) {
    const double dist = distance_at(C, d, q, u[r]);
    if (dist < best) { best = dist; *u_best = u[r]; }
  }
  return best;
}


/* The point of a segment (its record C) nearest to q for u in [ua, ub]:
** *u and its distance, the segment's global minimum over [ua, ub]. In
** the segment's u-form a(u) = P(u) - q, the squared distance's derivative
** is the quintic g(u) = a(u) . a'(u). When sum_j |C_1j - q_j| is below the
** record's convexity bound (convex_bound: q near a gently curved
** segment, the usual case) the squared distance is convex on [0, 1], and
** its one minimum is found by halley_on from u0 (where q projects on the
** chord); otherwise by roots_on. */
INLINE static double nearest_on (const double *C, size_t d, const double *q,
                                  double ua, double ub, double u0,
                                  double *u_best) {
  double a0[SPL__GEOM_MAX_D], sum = 0.0;
  size_t j;
  UNROLL
  for (j = 0; j < d; j++) {
    a0[j] = C[j] - q[j];
    sum += fabs(a0[j]);
  }
  if (!(sum < C[REC_CONVEX(d)])) return roots_on(C, d, q, ua, ub, u_best);
  *u_best = halley_on(a0, C, d, ua, ub, u0);
  return distance_at(C, d, q, *u_best);
}


/* u in [0, 1] of t in a segment's span T[0], T[1]. */
static double u_in (const double *T, double t) {
  const double u = (t - T[0]) / (T[1] - T[0]);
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
  const double *boxes;         /* spl_boxes' list, without a hierarchy */
  size_t d, ka, kb;            /* the segments the range touches */
  int ranged;                  /* a range narrower than the domain */
  double ta, tb;               /* the range */
  double best, best2, bt, bu;  /* the best so far: distance, t, u */
  size_t bk;
  layout Y;                    /* the levels, when the tree is walked */
} query;


/* Segment k's record in the hierarchy. */
static const double *record (const query *Q, size_t k) {
  return Q->bvh + leaf_record(Q->d, k);
}


/* Solve segment k (inside the range) and keep it if it is better; a tie
** goes to the smaller t, so the answer does not depend on the order.
** prune: skip it if its chord's bound is no better than the best. */
INLINE static void visit_leaf_in (query *Q, size_t k, int prune,
                                  size_t d) {
  double own[REC_DOUBLES(SPL__GEOM_MAX_D)], ua, ub, u, u0, t, dist;
  const double *C = own, *T;
  if (Q->bvh != NULL) C = record(Q, k);
  else solve_part(Q->s, k, own);  /* the query without a hierarchy */
  T = C + REC_T(d);
  {  /* first the chord's bound (the segment strays little from its
     ** chord), and where Newton's method starts: q's place along it */
    const double cd2 = chord_d2(C, d, Q->q, &u0);
    if (prune && Q->bvh != NULL) {  /* |chord| - stray > best, squared */
      const double b = Q->best + C[REC_STRAY(d)];
      if (cd2 > b * b * (1.0 + 4.0 * DBL_EPSILON)) return;
    }
  }
  ua = k == Q->ka ? u_in(T, Q->ta) : 0.0;
  ub = k == Q->kb ? u_in(T, Q->tb) : 1.0;
  dist = nearest_on(C, d, Q->q, ua, ub, u0, &u);
  if (k == Q->ka && u == ua) t = Q->ta;       /* the range's ends exactly */
  else if (k == Q->kb && u == ub) t = Q->tb;
  else if (u == 1.0) t = T[1];
  else t = T[0] + u * (T[1] - T[0]);
  if (dist < Q->best || (dist == Q->best && t < Q->bt)) {
    Q->best = dist;
    Q->best2 = dist * dist;
    Q->bt = t;
    Q->bk = k;
    Q->bu = u;
  }
}


/* visit_leaf_in with d a constant for the common dimensions, so that
** the loops over the coordinates unroll: a query's time is mostly here. */
static void visit_leaf (query *Q, size_t k, int prune) {
  switch (Q->d) {
    case 2: visit_leaf_in(Q, k, prune, 2); break;
    case 3: visit_leaf_in(Q, k, prune, 3); break;
    default: visit_leaf_in(Q, k, prune, Q->d); break;
  }
}


/* 1 if node i of level L covers a segment of the range. */
static int in_range (const query *Q, int L, size_t i) {
  size_t first, last;
  node_span(L, i, &first, &last);
  return first <= Q->kb && last >= Q->ka;
}


/* Ask for bytes of memory from p on, to be read soon: a query far along
** a long curve waits mostly on memory, and asking early lets the trips
** overlap instead of following one another. */
static void ask (const void *p, size_t bytes) {
#if defined(__GNUC__) && !defined(SPL_NO_PREFETCH)
  const char *c = (const char *)p, *e = c + bytes;
  for (; c < e; c += 64) __builtin_prefetch(c);
  __builtin_prefetch(e - 1);
#else
  (void)p; (void)bytes;
#endif
}


/* Ask for the blocks (boxes and records) of the two nearest nodes of
** todo, level 1 nodes whose segments are solved next if their boxes are
** near enough. */
static void ask_nearest_blocks (const query *Q, size_t c0,
                                const double *d2, unsigned todo) {
  double past = -1.0;
  int r;
  for (r = 0; r < 2; r++) {
    double near = INFINITY;
    size_t c, at = ARITY;
    for (c = 0; c < ARITY; c++)
      if ((todo >> c & 1u) && d2[c] > past && d2[c] < near) {
        near = d2[c];
        at = c;
      }
    if (at == ARITY || near > Q->best2) return;
    past = near;
    ask(Q->bvh + BVH_HEAD + BLOCK_DOUBLES(Q->d) * (c0 + at),
        BLOCK_DOUBLES(Q->d) * sizeof(double));
  }
}


static void search (query *Q, int L, size_t i);

/* The nodes of group g of level L (nodes ARITY g ..) but skip, nearest
** box first, each searched unless its box is farther than the best so far
** (which the nearer ones may have lowered). */
static void search_group (query *Q, int L, size_t g, size_t skip) {
  const size_t c0 = ARITY * g, left = Q->Y.cnt[L] - c0;
  double d2[ARITY];
  unsigned todo = 0;
  size_t c;
  if (L == 0)  /* the records, read right after the boxes */
    ask(record(Q, c0), REC_DOUBLES(Q->d) * sizeof(double)
                       * (left < ARITY ? left : ARITY));
  else if (L == 1) {  /* the children's boxes, while these are tested */
    const double *p = Q->bvh + Q->Y.start[0] + Q->Y.step[0] * c0;
    for (c = 0; c < ARITY && c < left; c++, p += Q->Y.step[0])
      ask(p, GROUP_DOUBLES(Q->d) * sizeof(double));
  }
  group_d2(Q->bvh + Q->Y.start[L] + Q->Y.step[L] * g, Q->q, Q->d, d2);
  for (c = 0; c < ARITY && c < left; c++)
    if (c0 + c != skip && (!Q->ranged || in_range(Q, L, c0 + c)))
      todo |= 1u << c;
  if (L == 1) ask_nearest_blocks(Q, c0, d2, todo);
  while (todo != 0) {
    double near = INFINITY;
    size_t at = ARITY;
    for (c = 0; c < ARITY; c++)
      if ((todo >> c & 1u) && d2[c] < near) { near = d2[c]; at = c; }
    if (at == ARITY) {  /* only boxes too far to tell (overflow) left */
      if (Q->best2 < INFINITY) return;
      for (at = 0; !(todo >> at & 1u); at++) continue;
    }
    else if (near > Q->best2) return;
    todo &= ~(1u << at);
    search(Q, L, c0 + at);
  }
}


/* Node i of level L searched: a segment solved, or its children. */
static void search (query *Q, int L, size_t i) {
  if (L == 0) visit_leaf(Q, i, 1);
  else search_group(Q, L - 1, i, (size_t)-1);
}


/* Every segment of the range, solved: the query without a hierarchy. */
static void scan (query *Q) {
  size_t k;
  for (k = Q->ka; k <= Q->kb; k++) visit_leaf(Q, k, 1);
}


/* Every segment, solved unless the box list rules it out: the nearest
** group first, then the others in turn, a group or a segment skipped when
** its box is farther than the best so far. */
static void scan_boxes (query *Q) {
  const size_t d = Q->d, m = Q->s->n - 1, groups = (m + GROUP - 1) / GROUP;
  const double *boxes = Q->boxes, *group = boxes + 2 * d * m;
  size_t near = 0, g, k;
  double nd = INFINITY;
  for (g = 0; g < groups; g++) {  /* start in the nearest group */
    const double dg = box_d2(group + 2 * d * g, group + 2 * d * g + d, 1,
                             Q->q, d);
    if (dg < nd) { nd = dg; near = g; }
  }
  for (g = 0; g < groups; g++) {
    const size_t gg = (near + g) % groups;
    const double *glo = group + 2 * d * gg;
    if (box_d2(glo, glo + d, 1, Q->q, d) > Q->best2) continue;
    for (k = gg * GROUP; k < m && k < (gg + 1) * GROUP; k++) {
      const double *lo = boxes + 2 * d * k;
      if (box_d2(lo, lo + d, 1, Q->q, d) > Q->best2) continue;
      visit_leaf(Q, k, 1);
    }
  }
}


/* The query's range and hint checked and set up in Q. */
static spl_code start_query (query *Q, const spl_spline *s, const double *bvh,
                             const double *q, const spl_near_opts *o,
                             spl_status *st) {
  const double *T = SPL__KNOTS(s);
  size_t j;
  Q->s = s;
  Q->bvh = bvh;
  Q->boxes = NULL;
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
  Q->Y.levels = 0;  /* the levels' offsets when first needed */
  return SPL_OK;
}


/* The segments o away from k on either side (across the closing point
** of a closed curve), inside the range, solved unless their boxes or
** chords rule them out. */
static void visit_neighbours (query *Q, size_t k, size_t o) {
  const size_t m = Q->s->n - 1, d = Q->d;
  int side;
  for (side = 0; side < 2; side++) {
    const double *b;
    size_t j;
    if (!neighbour(k, o, side, m, Q->s->wrap > 0, &j)) continue;
    b = Q->bvh + leaf_box(d, j);
    if (j < Q->ka || j > Q->kb
        || box_d2(b, b + d * ARITY, ARITY, Q->q, d) > Q->best2)
      continue;
    visit_leaf(Q, j, 1);
  }
}


/* 1 if clearance c (outside a window already solved) less q's distance
** to k's box (squared: dq2) is at least the best: nothing outside that
** window can be nearer. Compared squared, without a square root. */
static int clear_of (const query *Q, double c, double dq2) {
  const double room = c - Q->best;
  return room >= 0.0 && room * room >= dq2;
}


/* After the hinted segment k: 1 if its answer is the answer. Every
** segment outside k's window is at least k's clearance from k's box, so
** at least the clearance less q's distance to the box from q; the window
** is solved first (what the boxes and chords do not rule out). The near
** window (k-1 .. k+1) is tried first: for a query close to the curve
** against its segments' length its clearance suffices, and two
** neighbours are not looked at. */
static int certified (query *Q, size_t k) {
  const size_t d = Q->d;
  const double *box = Q->bvh + leaf_box(d, k), *r = record(Q, k);
  const double dq2 = box_d2(box, box + d * ARITY, ARITY, Q->q, d);
  size_t o;
  for (o = 1; o <= NEAR_WINDOW; o++) visit_neighbours(Q, k, o);
  if (clear_of(Q, r[REC_NEAR(d)], dq2)) return 1;
  for (; o <= WINDOW; o++) visit_neighbours(Q, k, o);
  return clear_of(Q, r[REC_CLEAR(d)], dq2);
}


/* The query, set up: from the hint's segment up, or from the root. */
static void run_query (query *Q, const double *hint) {
  if (Q->bvh == NULL) {
    if (Q->boxes != NULL) scan_boxes(Q);
    else scan(Q);
    return;
  }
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
    k = spl__lookup(s, h);
    if (k < Q->ka) k = Q->ka;
    if (k > Q->kb) k = Q->kb;
    visit_leaf(Q, k, 0);  /* solved first, whatever its bounds */
    if (certified(Q, k)) return;
    layout_of(s->n - 1, s->d, &Q->Y);
    for (L = 0, i = k; L + 1 < Q->Y.levels; L++, i /= ARITY)
      search_group(Q, L, i / ARITY, i);
    return;
  }
  layout_of(Q->s->n - 1, Q->s->d, &Q->Y);
  search(Q, Q->Y.levels, 0);
}


/* The answer of a finished query into the outputs. */
static void finish_query (const query *Q, double *t, double *dist,
                          double *point) {
  *t = Q->bt;
  *dist = Q->best;
  if (point != NULL) {  /* the record's coefficients, when there is one */
    double own[4 * SPL__GEOM_MAX_D];
    const double *C = own;
    if (Q->bvh != NULL) C = record(Q, Q->bk);
    else spl__ucoeffs(Q->s, Q->bk, own, NULL);
    point_at(C, Q->d, Q->bu, point);
  }
}


/* The one nearest-point query: through the hierarchy bvh, or the box list
** boxes (spl_closest), or neither (every segment solved). */
static spl_code closest (const spl_spline *s, const double *bvh,
                         const double *boxes, const double *q,
                         const spl_near_opts *o, double *t, double *dist,
                         double *point, spl_status *st) {
  query Q;
  spl_code rc;
  if ((rc = spl__check_geometry(s, st)) != SPL_OK
      || (rc = need(q, SPL_FIELD_QUERY, "q", st)) != SPL_OK
      || (rc = need(t, SPL_FIELD_OUTPUT, "t", st)) != SPL_OK
      || (rc = need(dist, SPL_FIELD_OUTPUT, "dist", st)) != SPL_OK)
    return rc;
  if (bvh != NULL && (rc = check_bvh(s, bvh, st)) != SPL_OK) return rc;
  if ((rc = start_query(&Q, s, bvh, q, o, st)) != SPL_OK) return rc;
  Q.boxes = boxes;
  run_query(&Q, o ? o->hint : NULL);
  finish_query(&Q, t, dist, point);
  return SPL_OK;
}


spl_code spl_closest_opts (const spl_spline *s, const double *bvh,
                           const double *q, const spl_near_opts *o,
                           double *t, double *dist, double *point,
                           spl_status *st) {
  return closest(s, bvh, NULL, q, o, t, dist, point, st);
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
          && ((rc = need(qs, SPL_FIELD_QUERY, "qs", st)) != SPL_OK
              || (rc = need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK
              || (rc = need(dists, SPL_FIELD_OUTPUT, "dists", st))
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
** The box list, and the query's short form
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
      || (rc = need(boxes, SPL_FIELD_OUTPUT, "boxes", st)) != SPL_OK)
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


/* spl_closest_opts without a hierarchy, a range or a hint (the same
** query: the box list only prunes). */
spl_code spl_closest (const spl_spline *s, const double *q,
                      const double *boxes, double *t, double *dist,
                      spl_status *st) {
  return closest(s, NULL, boxes, q, NULL, t, dist, NULL, st);
}

/* }====================================================== */


