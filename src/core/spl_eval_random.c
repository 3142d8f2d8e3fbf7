/*
** spl_eval_random.c -- the batch kernel for t in no particular order
** (spl_eval_random.h): two stages of prefetch ahead of a scalar loop.
*/
#include "spl_eval_random.h"

/* t between the stages, and between the second stage and the t evaluated:
** enough to cover a miss to the last-level cache at a few ns a t, few
** enough that what is fetched stays in the first-level cache until used */
#define AHEAD 8

/* The bytes of knots, points and tangents up to which a spline stays in
** the first caches, so that the stages would only cost (measured: the
** same from about 5,000 points of d = 1, a fifth slower at 10) */
#define STAGED_BYTES (64 * 1024)

/* Segment c's order-th derivative at t into point i of the sink: the run
** kernels' operations (spl__segment_deriv: the same bits). */
static ON_PATH void eval_at (const spl_spline *s, size_t c, double t,
                             int order, double *od, float *of, size_t at) {
  const double tau = t - SPL__KNOTS(s)[c];
  double v[8];
  size_t j;
  if (od != NULL) {
    spl__segment_deriv(s, c, tau, order, 0, s->d, od + at);
    return;
  }
  spl__segment_deriv(s, c, tau, order, 0, s->d, v);
  for (j = 0; j < s->d; j++) of[at + j] = (float)v[j];
}


/* 1 when t, in segment c, ends the call: a knot, or segment *prev or the
** next (one unsigned comparison: no branch on where t lies against a
** knot, which random t would mispredict half the time). *prev becomes c. */
static ON_PATH int ends (const double *T, size_t c, size_t *prev, double t) {
  const int end = c - *prev <= 1 || t == T[c];
  *prev = c;
  return end;
}


/* A spline that stays in the caches: each t looked up, no stages (out of
** line: inlined, it costs the staged loop its registers). */
OFF_PATH static size_t cached (const spl_spline *s, const double *ts,
                               size_t m, int order, double *od, float *of,
                               size_t stride, size_t *k) {
  const double *T = SPL__KNOTS(s);
  const double t0 = T[0], t1 = T[s->n - 1];
  size_t i;
  for (i = 0; i < m && ts[i] > t0 && ts[i] < t1; i++) {
    const size_t c = spl__lookup(s, ts[i]);
    if (ends(T, c, k, ts[i])) break;
    eval_at(s, c, ts[i], order, od, of, i * stride);
  }
  return i;
}


/* The buckets of the t from i to i + 2 AHEAD are kept in a ring, each
** computed once for the three uses. */
#define RING 32
#define AT(i) ((i) & (RING - 1))


size_t spl__eval_random (const spl_spline *s, const double *ts, size_t m,
                         int order, double *od, float *of, size_t stride,
                         size_t *k) {
  const double *T = SPL__KNOTS(s);
  const spl__u32 *idx = SPL__INDEX(s);
  const size_t nb = s->nbuckets;
  const double t0 = T[0], t1 = T[s->n - 1], scale = s->bucket_scale;
  spl__u32 ring[RING];
  size_t i;
  /* the stages where the spline outgrows the caches (and has an index) */
  if (nb == 0 || s->n * (3 * s->d + 1) * sizeof(double) <= STAGED_BYTES)
    return cached(s, ts, m, order, od, of, stride, k);
  for (i = 0; i < 2 * AHEAD && i < m; i++) {  /* the stages' first t */
    ring[i] = (spl__u32)spl__bucket_at(ts[i], t0, scale, nb);
    SPL__PREFETCH(idx + ring[i]);
  }
  for (i = 0; i < AHEAD && i < m; i++) spl__prefetch_segment(s, idx[ring[i]]);
  for (i = 0; i < m; i++) {
    const double t = ts[i];
    size_t c;
    if (i + 2 * AHEAD < m) {
      const size_t b = spl__bucket_at(ts[i + 2 * AHEAD], t0, scale, nb);
      ring[AT(i + 2 * AHEAD)] = (spl__u32)b;
      SPL__PREFETCH(idx + b);
    }
    if (i + AHEAD < m) spl__prefetch_segment(s, idx[ring[AT(i + AHEAD)]]);
    if (!(t > t0 && t < t1)) break;
    c = spl__lookup_in(s, t, ring[AT(i)]);
    if (ends(T, c, k, t)) break;  /* (*k, not a copy: GCC keeps the loop in
                                  ** registers so, measured) */
    eval_at(s, c, t, order, od, of, i * stride);
  }
  return i;
}
