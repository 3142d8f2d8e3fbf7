/*
** spl_keys.h -- the block a keyframe curve is, shared by its builder
** (spl_keys.c) and its evaluation (spl_keys_eval.c). Not installed.
**
**   struct spl_keys | t[n] | v[n*d] | in_slope[n*d] | out_slope[n*d]
**                   | in_weight[n] | out_weight[n] | in_mode[n] (int)
**                   | out_mode[n] (int) | kind[n] (int)
**
** The arrays are an spl_keys_def's, so spl_keys_def_of points into them
** and a placed block is filled by writing them. Slopes are the resolved
** ones (NaN on constant sides); kind[k] says how segment k is evaluated
** (SPL__SEG_*: one load on the straight path). No pointer into the block
** is stored, so a block may be copied or moved.
*/
#ifndef SPL_KEYS_H
#define SPL_KEYS_H

#include "spl_fp.h"  /* no contracted multiply-adds (see there) */

#include <stddef.h>

#include "spline.h"
#include "spl_status.h"

#define SPL__KEYS_MAGIC 0x4b455901u  /* "KEY", layout 1 */

struct spl_keys {
  unsigned int magic;
  int solved;
  int owned;              /* made by spl_keys_new: spl_keys_free frees it */
  size_t n, d;
  size_t bytes;
  spl_alloc_fn alloc;     /* NULL for a block in caller memory */
  void *ud;
  spl_key_extrap pre, post;
  double data[];
};

/* The default weight, 1/3: a Hermite segment. */
#define SPL__KEYS_THIRD (1.0 / 3.0)

#define SPL__KT(c)    ((c)->data)
#define SPL__KV(c)    ((c)->data + (c)->n)
#define SPL__KSIN(c)  (SPL__KV(c) + (c)->n * (c)->d)
#define SPL__KSOUT(c) (SPL__KV(c) + 2 * (c)->n * (c)->d)
#define SPL__KWIN(c)  (SPL__KV(c) + 3 * (c)->n * (c)->d)
#define SPL__KWOUT(c) (SPL__KWIN(c) + (c)->n)
#define SPL__KMIN(c)  ((int *)(SPL__KWOUT(c) + (c)->n))
#define SPL__KMOUT(c) (SPL__KMIN(c) + (c)->n)
#define SPL__KKIND(c) (SPL__KMIN(c) + 2 * (c)->n)

/* How segment k is evaluated: both weights 1/3 (the Hermite segment),
** weighted (a solve of x(u) = t), constant (the value held). */
enum { SPL__SEG_HERMITE = 0, SPL__SEG_WEIGHTED, SPL__SEG_CONSTANT };

/* An empty block for n keys of dimension d in mem (spl_keys_size bytes,
** aligned for double), to be filled and solved. */
spl_code spl__keys_place (void *mem, size_t memsize, size_t n, size_t d,
                          spl_keys **out, spl_status *st);

/* Check a filled block's keys and resolve every side's slope from its
** mode. On failure the block stays unsolved. */
spl_code spl__keys_solve (spl_keys *c, spl_status *st);

/* SPL_EARG for NULL or an unsolved curve. */
spl_code spl__keys_check (const spl_keys *c, spl_status *st);

/* The Bezier parameter u in [0, 1] at which x(u) = s in [0, 1] for handle
** weights a (leaving) and b (arriving): x(u) = 3a u (1-u)^2 + 3 (1-b) u^2
** (1-u) + u^3, monotone for a, b in (0, 1]. Chebyshev's method (cubic, one
** division a step) from the cubic that matches the inverse's ends and end
** slopes, inside a bracket that each step narrows; bisection where a step
** would leave it, and after 8 steps (x' near 0); to rounding: until
** |x(u) - s| <= 4 eps s, or a step is below 1e-6 (its error cubes).
** guess, when inside (0, 1), is the first guess (where evaluation's steps
** from a better one left off). */
double spl__keys_u_of (double a, double b, double s, double guess);

/* The segment k with t_k <= t < t_{k+1} for t in [t_1, t_n) (n-2 for t =
** t_n), from the cursor's segment or its next when they hold t, else by
** binary search; the cursor (may be NULL) is updated (the first guess it
** keeps names its segment by weights and times: it needs no forgetting). */
size_t spl__keys_find (const spl_keys *c, double t, spl_keys_cursor *cur);

#endif
