/*
** spl_index.c -- the bucket index over the knots, and the lookup.
*/
#include "spl_index.h"


void spl__build_index (spl_spline *s) {
  const size_t n = s->n, m = spl__index_doubles(n) ? n - 1 : 0;
  const double *T = SPL__KNOTS(s);
  spl__u32 *idx = SPL__INDEX(s);
  const double w = (T[n - 1] - T[0]) / (double)(m ? m : 1);
  size_t b, k = 0;
  s->nbuckets = m;
  s->bucket_scale = m ? (double)m / (T[n - 1] - T[0]) : 0.0;
  for (b = 0; b < m; b++) {  /* one sweep: the segment where bucket b starts */
    const double tb = T[0] + w * (double)b;
    while (k + 2 < n && T[k + 1] <= tb) k++;
    idx[b] = (spl__u32)k;
  }
  if (m && spl__index_doubles(n) * sizeof(double) > m * sizeof(spl__u32))
    idx[m] = 0;  /* the padding, so that every byte of a block is defined */
}


/* Binary search for the k in [lo, hi] with T_k <= t < T_{k+1} (the last
** segment for t = T_n); T_lo <= t holds. */
static size_t bisect (const double *T, size_t lo, size_t hi, double t) {
  hi++;  /* invariant: T[lo] <= t < T[hi], or hi is past the last segment */
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (T[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}


size_t spl__find_segment (const spl_spline *s, double t, spl_cursor *cur) {
  const double *T = SPL__KNOTS(s);
  const size_t last = s->n - 2;  /* index of the last segment */
  size_t k, lo, hi;
  if (cur != NULL) {
    k = cur->seg;
    if (k <= last && T[k] <= t && (t < T[k + 1] || k == last)) return k;
    if (k < last && T[k + 1] <= t && (t < T[k + 2] || k + 1 == last))
      return cur->seg = k + 1;
  }
  lo = 0;
  hi = last;
  if (s->nbuckets) {
    const spl__u32 *idx = SPL__INDEX(s);
    /* compare before converting: a span that overflows gives NaN here */
    const double x = (t - T[0]) * s->bucket_scale;
    const size_t b = x >= 0.0 && x < (double)s->nbuckets ? (size_t)x
                   : x >= (double)s->nbuckets ? s->nbuckets - 1 : 0;
    lo = idx[b];
    hi = b + 1 < s->nbuckets ? idx[b + 1] : last;
    /* rounding in b can miss by a bucket: then search everything */
    if (T[lo] > t || (hi < last && t >= T[hi + 1])) { lo = 0; hi = last; }
  }
  k = (hi - lo < 4) ? lo : bisect(T, lo, hi, t);
  while (k < hi && T[k + 1] <= t) k++;
  if (cur != NULL) cur->seg = k;
  return k;
}
