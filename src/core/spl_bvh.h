/*
** spl_bvh.h -- layer 8: the layout of a bounding-volume hierarchy
** (spl_bvh_build), which its builder and nearest-point queries
** (spl_bvh.c) and the crossings (spl_cross.c) read: header, blocks of
** ARITY segments (a group of boxes, then the segments' records), then the
** groups of each level above. Included by those two files only: the short
** names are theirs. Not installed.
*/
#ifndef SPL_BVH_H
#define SPL_BVH_H

#include "spl_geometry.h"

#define ARITY 8           /* children per node */
#define BVH_MAGIC 1651928675.0  /* the first double of a hierarchy */
#define BVH_HEAD 4        /* magic, n, d, levels */
#define MAX_LEVELS 66     /* more than any size_t count of segments needs */

/* A segment's record, in doubles: C_1..C_4 (4d), T_k, T_{k+1}, its stray
** from the chord, its clearances outside a hint's two windows, 1 /
** |chord|^2 (a division saved per visit), its convexity bound (the part
** of the convexity test that does not depend on the query). */
#define REC_T(d) (4 * (d))
#define REC_STRAY(d) (4 * (d) + 2)
#define REC_CLEAR(d) (4 * (d) + 3)
#define REC_NEAR(d) (4 * (d) + 4)
#define REC_INV(d) (4 * (d) + 5)
#define REC_CONVEX(d) (4 * (d) + 6)
#define REC_DOUBLES(d) (4 * (d) + 7)

/* A group of ARITY sibling boxes: lo_1 of each, ..., lo_d, hi_1, ...,
** hi_d. A box is a pointer to its lo_1 and coordinate j is at j ARITY. */
#define GROUP_DOUBLES(d) (2 * (d) * ARITY)

/* A block of ARITY segments: their group of boxes, then their records. */
#define BLOCK_DOUBLES(d) (GROUP_DOUBLES(d) + ARITY * REC_DOUBLES(d))


/* How many groups of ARITY cnt nodes make (the last one partly full). */
static inline size_t groups (size_t cnt) {
  return cnt / ARITY + (cnt % ARITY != 0);
}


/* The node counts of each level for m segments, into cnt[]; the levels. */
static inline int level_counts (size_t m, size_t *cnt) {
  int L = 0;
  cnt[0] = m;
  while (cnt[L] > 1) {
    cnt[L + 1] = groups(cnt[L]);
    L++;
  }
  return L + 1;
}


/* Where everything is, in doubles from bvh: the header, the blocks of
** the segments, then each level's groups of boxes (one group per node of
** the level above; the root's alone). */
typedef struct layout {
  size_t cnt[MAX_LEVELS];    /* nodes of each level */
  size_t start[MAX_LEVELS];  /* where each level's groups start */
  size_t step[MAX_LEVELS];   /* from one group to the next */
  int levels;
} layout;

static inline void layout_of (size_t m, size_t d, layout *Y) {
  int L;
  Y->levels = level_counts(m, Y->cnt);
  Y->start[0] = BVH_HEAD;
  Y->step[0] = BLOCK_DOUBLES(d);
  for (L = 1; L < Y->levels; L++) {
    Y->start[L] = Y->start[L - 1] + Y->step[L - 1] * groups(Y->cnt[L - 1]);
    Y->step[L] = GROUP_DOUBLES(d);
  }
}


/* Where the box of node i of level L is, in doubles from bvh. */
static inline size_t box_at (const layout *Y, int L, size_t i) {
  return Y->start[L] + Y->step[L] * (i / ARITY) + i % ARITY;
}


/* SPL_OK if bvh was built for a spline of s's shape. */
static inline spl_code check_bvh (const spl_spline *s, const double *bvh,
                                  spl_status *st) {
  spl_code rc;
  if ((rc = spl__need(bvh, SPL_FIELD_BVH, "bvh", st)) != SPL_OK) return rc;
  if (bvh[0] != BVH_MAGIC || bvh[1] != (double)s->n || bvh[2] != (double)s->d)
    return spl__fail(st, SPL_EARG, spl__at(SPL_FIELD_BVH, SPL_ITEM_NONE, 0),
                     NULL, "the bvh was not built for this spline (%zu "
                     "points of dimension %zu): build it with spl_bvh_build",
                     s->n, s->d);
  return SPL_OK;
}

#endif
