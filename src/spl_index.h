/*
** spl_index.h -- layer 3: the segment index, from t to the segment that
** holds it. Not installed.
**
** The index maps t to a segment in O(1) on ordinary knots: the domain is cut
** into nbuckets equal buckets and index[b] is the segment where bucket b
** starts, so a lookup searches only the segments of one bucket (binary
** search: never worse than searching them all).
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

#endif
