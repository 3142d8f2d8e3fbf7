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
#include "spl_segment.h"  /* ON_PATH */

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

/* The bucket of t in an index of nb > 0 buckets from t0 at scale (nb over
** the domain's span): the first below the domain or for NaN, the last
** above it. */
static inline size_t spl__bucket_at (double t, double t0, double scale,
                                     size_t nb) {
  /* compare before converting: a span that overflows gives NaN here; x is
  ** below 2^32 then, which the conversion to 32 bits (one instruction)
  ** holds exactly */
  const double x = (t - t0) * scale;
  return x >= 0.0 && x < (double)nb ? (size_t)(spl__u32)x
         : x >= (double)nb ? nb - 1 : 0;
}

/* The bucket of t, s having an index. */
static inline size_t spl__bucket (const spl_spline *s, double t) {
  return spl__bucket_at(t, SPL__KNOTS(s)[0], s->bucket_scale, s->nbuckets);
}

/* The segment of t among lo..hi (T_lo <= t, and t < T_hi+1 unless hi is
** the last segment): binary search, or for the usual 1 to 4 segments of a
** bucket, k = lo plus the knots T_lo+1..T_hi at or below t, counted
** without a branch to mispredict (the indices stay within the knots, and
** a knot past hi does not count). */
static ON_PATH size_t spl__search (const double *T, size_t last,
                                   size_t lo, size_t hi, double t) {
  if (hi - lo >= 4) {
    size_t k = spl__bisect(T, lo, hi, t);
    while (k < hi && T[k + 1] <= t) k++;
    return k;
  }
  {
    const size_t k2 = lo + 2 <= last + 1 ? lo + 2 : lo;
    const size_t k3 = lo + 3 <= last + 1 ? lo + 3 : lo;
    return lo + ((size_t)(lo + 1 <= hi) & (size_t)(T[lo + 1] <= t))
              + ((size_t)(lo + 2 <= hi) & (size_t)(T[k2] <= t))
              + ((size_t)(lo + 3 <= hi) & (size_t)(T[k3] <= t));
  }
}

/* The segment of t inside the domain from its bucket b (s having an
** index): the segments of the bucket, or all of them when rounding in b
** missed by a bucket. */
static ON_PATH size_t spl__lookup_in (const spl_spline *s, double t,
                                      size_t b) {
  const double *T = SPL__KNOTS(s);
  const spl__u32 *idx = SPL__INDEX(s);
  const size_t last = s->n - 2;  /* index of the last segment */
  size_t lo = idx[b], hi = b + 1 < s->nbuckets ? idx[b + 1] : last;
  if (T[lo] > t || (hi < last && t >= T[hi + 1])) lo = 0, hi = last;
  return spl__search(T, last, lo, hi, t);
}

/* spl__find_segment without the cursor: the bucket, then its segments. */
static inline size_t spl__lookup (const spl_spline *s, double t) {
  if (s->nbuckets) return spl__lookup_in(s, t, spl__bucket(s, t));
  return spl__search(SPL__KNOTS(s), s->n - 2, 0, s->n - 2, t);
}

#endif
