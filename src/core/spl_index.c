/*
** spl_index.c -- the bucket index over the knots, and the lookup with a
** cursor (the lookup itself is inline, in spl_index.h).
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


size_t spl__find_segment (const spl_spline *s, double t, spl_cursor *cur) {
  const double *T = SPL__KNOTS(s);
  const size_t last = s->n - 2;  /* index of the last segment */
  size_t k;
  if (cur != NULL) {
    k = cur->seg;
    if (k <= last && T[k] <= t && (t < T[k + 1] || k == last)) return k;
    if (k < last && T[k + 1] <= t && (t < T[k + 2] || k + 1 == last))
      return cur->seg = k + 1;
  }
  k = spl__lookup(s, t);
  if (cur != NULL) cur->seg = k;
  return k;
}
