/*
** spl_eval_random.h -- layer 3: the batch kernel for t in no particular
** order, one t at a time with the memory of the t ahead asked for early.
** Not installed.
**
** A random t on a large spline waits on memory: its bucket of the index,
** then its knots, then its segment's points and tangents, three cache
** misses one after another in arrays of megabytes. Where the spline
** outgrows the first caches the kernel keeps two stages ahead of the t it
** evaluates: the bucket of the t 16 ahead is fetched, and the knots,
** points and tangents of the segment where the bucket of the t 8 ahead
** starts (that bucket in cache by then), so that the misses of some 16 t
** are in flight at once. Each t is then found (spl__lookup_in: the
** unique k with T_k <= t < T_k+1, whatever the search) and evaluated by
** spl__segment_deriv, the operations of the scalar code and of the run
** kernels in their order, so its bits are theirs (docs/c.md,
** "Determinism"). The spline gains nothing: the index is the one every
** lookup reads.
*/
#ifndef SPL_EVAL_RANDOM_H
#define SPL_EVAL_RANDOM_H

#include <stddef.h>

#include "spl_block.h"
#include "spl_index.h"

#if defined(__GNUC__)
#define SPL__PREFETCH(p) __builtin_prefetch(p)
#else
#define SPL__PREFETCH(p) ((void)(p))
#endif

/* Asks for the knots, points and tangents of segment q (the first of the
** bucket of a t ahead: mostly its own), each range at its first and last
** double. Always inline: GCC finds a function of prefetches alone free of
** side effects, and drops its calls. */
static ON_PATH void spl__prefetch_segment (const spl_spline *s, size_t q) {
  const size_t d = s->d;
  const double *P = SPL__POINTS(s) + q * d;
  const double *v0 = SPL__TOUT(s) + q * d, *v1 = SPL__TIN(s) + (q + 1) * d;
  SPL__PREFETCH(SPL__KNOTS(s) + q);
  SPL__PREFETCH(P);
  SPL__PREFETCH(P + 2 * d - 1);
  SPL__PREFETCH(v0);
  SPL__PREFETCH(v0 + d - 1);
  SPL__PREFETCH(v1);
  SPL__PREFETCH(v1 + d - 1);
}

/* Evaluates the order-th derivative (0..3) of s (solved, d <= 8) at ts[0],
** ts[1], ... while each t lies strictly inside the domain, is not a knot,
** and lies in neither segment *k nor the one after it (there a sorted
** sweep goes on through the run kernels), point i into od + i * stride
** (doubles), or else of + i * stride (floats). Returns how many; *k is the
** segment of the last t evaluated, or of the t that stopped the call when
** that one was found (a knot, or segment *k or the next). */
size_t spl__eval_random (const spl_spline *s, const double *ts, size_t m,
                         int order, double *od, float *of, size_t stride,
                         size_t *k);

#endif
