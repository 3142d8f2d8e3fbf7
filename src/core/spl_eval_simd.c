/*
** spl_eval_simd.c -- the batch kernels (spl_eval_simd.h): a run of t inside
** one segment, W lanes at a time. SSE2 is the x86-64 baseline (and i686's
** when built with -msse2); AVX2 is compiled with a target attribute and
** chosen at run time where the CPU has it, so the build needs no flags;
** NEON on aarch64. The vector bodies are one text
** (spl_eval_simd_body.h) included per instruction set.
**
** The choice is made per batch call by spl__path_best: a read of the
** compiler runtime's CPU model (filled in once by its own start-up
** constructor, before main or at load), no state of ours, so nothing to
** initialise and nothing for threads to race on.
*/
#include "spl_eval_simd.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SPL_X86 1
#include <immintrin.h>
#endif
#if defined(__aarch64__) && defined(__ARM_NEON)
#define SPL_NEON 1
#include <arm_neon.h>
#endif

#define KCAT_(a, b) a##b
#define KCAT(a, b) KCAT_(a, b)


/* The scalar loop, points i0.. of ts[0..m-1] while inside the segment:
** spl_eval.c's operations exactly (spl__u_of, spl__ucubic, the divisions
** by h). Returns how many from i0. */
static size_t run_scalar (const spl__run *r, const double *ts, size_t i0,
                          size_t m) {
  const double lo = r->g.lo, hi = r->hi;
  size_t i, j;
  for (i = i0; i < m && ts[i] > lo && ts[i] < hi; i++) {
    const double u = spl__u_of(&r->g, ts[i] - lo);
    for (j = 0; j < r->d; j++) {
      const double v = spl__tcubic(r->C + j, r->d, r->order, u, r->g.h);
      if (r->od != NULL) r->od[i * r->stride + j] = v;
      else r->of[i * r->stride + j] = (float)v;
    }
  }
  return i - i0;
}


#if defined(SPL_X86) && defined(__SSE2__)
#define KNAME(x) KCAT(sse2_, x)
#define ATTR
#define VEC __m128d
#define W 2
#define SET1 _mm_set1_pd
#define LOADU _mm_loadu_pd
#define STOREU _mm_storeu_pd
#define ADD _mm_add_pd
#define SUB _mm_sub_pd
#define MUL _mm_mul_pd
#define DIV _mm_div_pd
#define INSIDE(lo, t, hi) \
  ((unsigned)_mm_movemask_pd(_mm_and_pd(_mm_cmplt_pd(lo, t), \
                                        _mm_cmplt_pd(t, hi))))
#include "spl_eval_simd_body.h"
#define SPL_HAVE_SSE2 1
#endif


#if defined(SPL_X86)
/* AVX2 without FMA: the attribute names avx2 alone, so the compiler may
** not fuse (and -ffp-contract=off, spl_fp.h, forbids it anyway). */
#define KNAME(x) KCAT(avx2_, x)
#define ATTR __attribute__((target("avx2")))
#define VEC __m256d
#define W 4
#define SET1 _mm256_set1_pd
#define LOADU _mm256_loadu_pd
#define STOREU _mm256_storeu_pd
#define ADD _mm256_add_pd
#define SUB _mm256_sub_pd
#define MUL _mm256_mul_pd
#define DIV _mm256_div_pd
#define INSIDE(lo, t, hi) \
  ((unsigned)_mm256_movemask_pd(_mm256_and_pd( \
      _mm256_cmp_pd(lo, t, _CMP_LT_OQ), _mm256_cmp_pd(t, hi, _CMP_LT_OQ))))
#include "spl_eval_simd_body.h"
#endif


#if defined(SPL_NEON)
static unsigned neon_inside (float64x2_t lo, float64x2_t t, float64x2_t hi) {
  const uint64x2_t in = vandq_u64(vcltq_f64(lo, t), vcltq_f64(t, hi));
  return (unsigned)(vgetq_lane_u64(in, 0) & 1u)
         | (unsigned)(vgetq_lane_u64(in, 1) & 1u) << 1;
}
#define KNAME(x) KCAT(neon_, x)
#define ATTR
#define VEC float64x2_t
#define W 2
#define SET1 vdupq_n_f64
#define LOADU vld1q_f64
#define STOREU vst1q_f64
#define ADD vaddq_f64
#define SUB vsubq_f64
#define MUL vmulq_f64
#define DIV vdivq_f64
#define INSIDE neon_inside
#include "spl_eval_simd_body.h"
#endif


spl__path spl__path_best (void) {
#if defined(SPL_X86)
  if (__builtin_cpu_supports("avx2")) return SPL__PATH_AVX2;
#endif
#if defined(SPL_HAVE_SSE2)
  return SPL__PATH_SSE2;
#elif defined(SPL_NEON)
  return SPL__PATH_NEON;
#else
  return SPL__PATH_SCALAR;
#endif
}


const char *spl__path_name (spl__path p) {
  static const char *const name[] = {"scalar", "sse2", "avx2", "neon"};
  return (unsigned)p < 4u ? name[p] : "scalar";
}


size_t spl__run_eval (spl__path p, const spl__run *r, const double *ts,
                      size_t m) {
  /* a run shorter than two t (random t: the next one in another segment)
  ** goes the scalar way, which is then the quicker */
  if (m < 2 || !(ts[1] > r->g.lo && ts[1] < r->hi))
    return run_scalar(r, ts, 0, m);
  switch (p) {
#if defined(SPL_X86)
    case SPL__PATH_AVX2: return avx2_run(r, ts, m);
#endif
#if defined(SPL_HAVE_SSE2)
    case SPL__PATH_SSE2: return sse2_run(r, ts, m);
#endif
#if defined(SPL_NEON)
    case SPL__PATH_NEON: return neon_run(r, ts, m);
#endif
    default: return run_scalar(r, ts, 0, m);
  }
}
