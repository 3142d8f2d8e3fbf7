/*
** spl_eval_simd.h -- layer 1: the batch kernels of evaluation, one
** segment's cubic at a run of t (SSE2, AVX2, NEON, and the scalar loop
** they must equal bit for bit). Not installed.
**
** Each lane does the scalar code's operations in the scalar code's order
** (spl__u_of, then spl__ucubic, then one division by h per order), as
** separate multiplies and adds: no fused multiply-add (spl_fp.h), so every
** path gives the same bits (docs/c.md, "Determinism").
*/
#ifndef SPL_EVAL_SIMD_H
#define SPL_EVAL_SIMD_H

#include "spl_fp.h"

#include <stddef.h>

#include "spl_segment.h"

/* The instruction sets a batch can run on. */
typedef enum spl__path {
  SPL__PATH_SCALAR, SPL__PATH_SSE2, SPL__PATH_AVX2, SPL__PATH_NEON
} spl__path;

/* A run: one segment's u-form coefficients C_1[d] .. C_4[d] (d <= 8), its
** span and end, the derivative order, and where the values go: od[i *
** stride + j] in doubles, or else of[...] in floats. */
typedef struct spl__run {
  const double *C;
  size_t d, stride;
  int order;
  spl__span g;
  double hi;
  double *od;
  float *of;
} spl__run;

/* The fastest path this CPU runs, asked each call (a cpuid bit that the
** compiler's runtime read at start-up; nothing of ours is stored). */
spl__path spl__path_best (void);

/* "scalar", "sse2", "avx2" or "neon". */
const char *spl__path_name (spl__path p);

/* Evaluates the leading t of ts[0..m-1] that lie strictly inside the run's
** segment (g.lo < t < hi) on path p (one this CPU runs), point i into
** od/of + i * stride; returns how many. */
size_t spl__run_eval (spl__path p, const spl__run *r, const double *ts,
                      size_t m);

#endif
