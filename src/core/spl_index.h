/*
** spl_index.h -- layer 3: the segment index, from t to the segment that
** holds it. Not installed.
**
** The index maps t to a segment in O(1) on ordinary knots: the domain is cut
** into nbuckets equal buckets and index[b] is the segment where bucket b
** starts, so a lookup searches only the segments of one bucket (binary
** search: never worse than searching them all). The lookup is inline, so
** that a scalar evaluation (spl_eval.c) is straight-line code.
*/
#ifndef SPL_INDEX_H
#define SPL_INDEX_H

#include "spl_block.h"

/* The index from the knots. spl_solve.c calls it whenever knots change
** (and spl_attach for a block from elsewhere); nothing else does. */
void spl__build_index (spl_spline *s);

/* The segment k with T_k <= t < T_{k+1} (the last segment for t = T_n),
** for t inside the domain: the cursor and its successor, then the bucket
** index, then binary search within the bucket's segments. cur may be NULL;
** it is updated. */
size_t spl__find_segment (const spl_spline *s, double t, spl_cursor *cur);

/* Binary search for the k in [lo, hi] with T_k <= t < T_{k+1} (the last
** segment for t = T_n); T_lo <= t holds. */
static inline size_t spl__bisect (const double *T, size_t lo, size_t hi,
                                  double t) {
  hi++;  /* invariant: T[lo] <= t < T[hi], or hi is past the last segment */
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (T[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/* spl__find_segment without the cursor: the bucket, then its segments. */
static inline size_t spl__lookup (const spl_spline *s, double t) {
  const double *T = SPL__KNOTS(s);
  const size_t last = s->n - 2;  /* index of the last segment */
  size_t k, lo = 0, hi = last;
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
  if (hi - lo >= 4) {
    k = spl__bisect(T, lo, hi, t);
    while (k < hi && T[k + 1] <= t) k++;
    return k;
  }
  /* the usual bucket of 1 to 4 segments: k = lo plus the knots T_lo+1..
  ** T_hi at or below t, counted without a branch to mispredict (the
  ** indices stay within the knots, and a knot past hi does not count) */
  {
    const size_t k2 = lo + 2 <= last + 1 ? lo + 2 : lo;
    const size_t k3 = lo + 3 <= last + 1 ? lo + 3 : lo;
    return lo + ((size_t)(lo + 1 <= hi) & (size_t)(T[lo + 1] <= t))
              + ((size_t)(lo + 2 <= hi) & (size_t)(T[k2] <= t))
              + ((size_t)(lo + 3 <= hi) & (size_t)(T[k3] <= t));
  }
}

#endif
