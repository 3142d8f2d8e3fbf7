/*
** spl_rules.h -- layer 5: the tangent rules, one row of one table each
** (spl_rules.c), and the tangents they make for a window of points. Not
** installed.
*/
#ifndef SPL_RULES_H
#define SPL_RULES_H

#include "spl_block.h"

/* One rule: its public description, the tangent(s) at an interior (or, on
** a closed curve, any) point i, and the tangent at an open end. A rule
** whose `end` is NULL makes its end tangents with `at`; `at` NULL: the
** rule is the C2 solve, or the tangents were given. */
typedef struct spl__rule {
  spl_rule_info info;
  void (*at) (spl_spline *s, size_t i);
  spl_code (*end) (spl_spline *s, int last, spl_status *st);
} spl__rule;

/* The row of rule r, or NULL for a value outside spl_rule. */
const spl__rule *spl__rule_of (spl_rule r);

/* After points lo..hi (0-based, inclusive) or their knots changed: the
** tangents by s's rule, for the points whose tangents depend on them, and
** *wlo..*whi, the points whose tangents were written. lo = 0, hi = n-1 is
** a whole fit. The knots must be ready. */
spl_code spl__rule_tangents (spl_spline *s, size_t lo, size_t hi,
                             size_t *wlo, size_t *whi, spl_status *st);

#endif
