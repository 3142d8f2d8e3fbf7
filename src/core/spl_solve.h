/*
** spl_solve.h -- layer 6: the one path every fit and every edit takes to
** make a spline valid again. Not installed.
*/
#ifndef SPL_SOLVE_H
#define SPL_SOLVE_H

#include "spl_block.h"

/* What happened to the block before a refresh. */
typedef enum spl__change {
  SPL__FITTED,   /* a fresh fit: points and knots are final */
  SPL__MOVED,    /* points lo..hi moved (spl_set_point) */
  SPL__RESIZED   /* a point was inserted or removed near lo..hi */
} spl__change;

/* After a change near points lo..hi (0-based, inclusive): the knots again
** when they come from the points, the tangents by the rule that depend on
** the change, the check that every changed tangent and segment is finite,
** and the segment index whenever the knots changed. The only caller of
** spl__build_index but spl_attach. */
spl_code spl__refresh (spl_spline *s, size_t lo, size_t hi,
                       spl__change change, spl_status *st);

/* Periodic ends of a fresh fit: the last point must equal the first
** (within 64 ulps of the largest coordinate; then it is made exactly
** equal), and the knots are made again from the snapped points unless
** they were given. */
spl_code spl__close_curve (spl_spline *s, spl_status *st);

/* A new block from alloc(ud, ...) (a NULL hook: realloc and free) for n
** points of dimension d, placed, owning itself, the points copied in; not
** solved. The checks and the allocation of spl_fit: *out NULL on
** failure. */
spl_code spl__new_block (const double *points, size_t n, size_t d,
                         spl_alloc_fn alloc, void *ud, spl_spline **out,
                         spl_status *st);

#endif
