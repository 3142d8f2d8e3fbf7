/*
** spl_block.h -- layer 2: the one block a spline is, in one place: its
** layout, its size, the recipe its header keeps, and the check every
** public function makes before it reads a spline. Not installed.
**
**   struct spl_spline | knots[n] | end values[2d] | undo[d] | points[n*d]
**                     | tan_out[n*d] | tan_in[n*d] | slack | index[n-1]
**
** Segment coefficients B_1..B_4 are not stored: they follow from the two
** points, the two tangents and h (docs/math.md, "One segment") in a few
** flops (spl_segment.h). Not storing them halves the block, and first-touch
** memory is what a fit mostly costs. Everything is found from n and d by
** offset (no stored pointers into the block), so a block can be copied
** (spl_copy) or moved. The header keeps the recipe (parameterisation, ends,
** rule), so an edit can refit without the caller's options; undo keeps the
** point an edit replaced until the edit has succeeded.
**
** While solving, tan_in is not yet meaningful: tan_in plus the slack (the
** doubles that make it up to SPL__SCRATCH_NEED(n); none when d >= 5) is
** the scratch of the tridiagonal factorisation, so a fit needs no memory
** beyond the block. The index (spl_index.h) maps t to a segment.
*/
#ifndef SPL_BLOCK_H
#define SPL_BLOCK_H

#include <float.h>
#include <stddef.h>

#include "spline.h"
#include "spl_status.h"

/* A block's first word: the layout's version, checked by spl_attach. */
#define SPL__MAGIC 0x53504c01u  /* "SPL", layout 1 */

struct spl_spline {
  unsigned int magic;
  int solved;
  size_t n, d;
  size_t bytes;            /* the block's size, for the allocator */
  spl_alloc_fn alloc;      /* NULL for a placed spline */
  void *ud;
  int wrap;                /* 0; +1 periodic; -1 anticyclic */
  spl_param param;
  double alpha, t0;
  spl_end_kind end_kind[2];
  double end_a[2], end_b[2];
  spl_extrap extrap;
  spl_rule rule;
  double tension, continuity, bias;
  size_t nbuckets;         /* 0: no index (too many segments for uint32) */
  double bucket_scale;     /* nbuckets / (T_n - T_1) */
  double data[];           /* the arrays above, from here on */
};

#define SPL__HEADER offsetof(struct spl_spline, data)

/* Everything the header stores must be aligned in a placed block. */
typedef union {
  double d;
  size_t z;
  void *p;
  spl_alloc_fn f;
} spl__max_align;

#define SPL__ALIGN offsetof(struct { char c; spl__max_align a; }, a)

/* The index's element: 32 bits keep it small; splines of 2^32 segments or
** more go without. */
typedef unsigned int spl__u32;
#define SPL__U32_MAX 4294967295u

/* Scratch doubles the solve needs (spl_c2.c: 4n-4 doubles and n bytes for
** the open system, 4(n-1) for the cyclic one), the slack that tan_in lacks
** of it, and the doubles the index takes (0 when there is none). */
#define SPL__SCRATCH_NEED(n) (4 * (n) + (n) / 8 + 1)
static inline size_t spl__slack (size_t n, size_t d) {
  const size_t need = SPL__SCRATCH_NEED(n);  /* inline: the index's offset */
  return n * d >= need ? 0 : need - n * d;
}
size_t spl__index_doubles (size_t n);

/* Offsets, in doubles from s->data. */
#define SPL__KNOTS(s)    ((s)->data)
#define SPL__ENDVAL(s)   ((s)->data + (s)->n)
#define SPL__UNDO(s)     ((s)->data + (s)->n + 2 * (s)->d)
#define SPL__POINTS(s)   ((s)->data + (s)->n + 3 * (s)->d)
#define SPL__TOUT(s)     (SPL__POINTS(s) + (s)->n * (s)->d)
#define SPL__TIN(s)      (SPL__POINTS(s) + 2 * (s)->n * (s)->d)
#define SPL__SCRATCH(s)  SPL__TIN(s)
#define SPL__INDEX(s) \
  ((spl__u32 *)(SPL__TIN(s) + (s)->n * (s)->d + spl__slack((s)->n, (s)->d)))

/* Doubles before the points: knots, end values, undo. */
#define SPL__HEAD_DOUBLES(n, d) ((n) + 3 * (d))

/* Knots are the user's (not recomputed from the points on an edit). */
#define SPL__FIXED_KNOTS(s) \
  ((s)->param == SPL_PARAM_KNOTS || (s)->param == SPL_PARAM_LENGTHS)

/* The largest coordinate, and the largest normalised segment coefficient
** (spl_segment.h), accepted: DBL_MAX / 16, so that the sums in a segment's
** coefficients and in Horner's rule stay finite. */
#define SPL__MAX_COORD (DBL_MAX / 16.0)

/* SPL_EARG unless n >= 2 and d >= 1; SPL_ESIZE if spl_size overflows. */
spl_code spl__check_shape (size_t n, size_t d, spl_status *st);

/* The check before reading a spline: SPL_EARG for NULL, SPL_ESTATE for one
** never solved. */
spl_code spl__check_solved (const spl_spline *s, spl_status *st);

/* The check of a call that lays a spline out in caller memory: *out made
** NULL first, then SPL_EARG if mem or out is NULL. */
spl_code spl__check_mem (const void *mem, spl_spline **out, spl_status *st);

/* SPL_EDOMAIN unless t0 and t1 both lie in s's domain, or within rounding
** of its ends (4 ulps of the larger end): the callers clamp such values. */
spl_code spl__check_range (const spl_spline *s, double t0, double t1,
                           spl_status *st);

/* Keep in the header what a refit needs: the options minus the borrowed
** arrays (end values are copied into the block). */
void spl__store_recipe (spl_spline *s, const spl_fit_opts *o);

/* The end conditions stored in s, as spl_end values. */
void spl__ends_of (const spl_spline *s, spl_end ends[2]);

/* A new unsolved block in mem for n points with src's recipe and end
** values (but no points, knots or tangents). */
spl_code spl__clone_header (const spl_spline *src, size_t n, void *mem,
                            size_t memsize, spl_spline **out,
                            spl_status *st);

#endif
