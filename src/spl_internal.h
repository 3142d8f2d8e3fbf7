/*
** spl_internal.h -- the block layout and helpers shared by the core's files.
** Not installed; nothing here is API.
*/
#ifndef SPL_INTERNAL_H
#define SPL_INTERNAL_H

#include <stddef.h>

#include "spline.h"

/*
** One spline is one block:
**
**   struct spl_spline | knots[n] | end values[2d] | undo[d] | points[n*d]
**                     | tan_out[n*d] | tan_in[n*d] | slack | index[n-1]
**
** Segment coefficients B_1..B_4 are not stored: they follow from the two
** points, the two tangents and h (MATH.md, "One segment") in a few flops,
** and a sorted sweep computes them once per segment. Not storing them
** halves the block (first-touch memory is what a fit mostly costs).
** Everything is found from n and d by offset (no stored pointers), so a
** block can be copied or moved. The
** header keeps the recipe (parameterisation, ends, rule), so an edit can
** refit without the caller's options; undo keeps the point an edit
** replaced until the edit has succeeded.
**
** The index maps t to a segment in O(1) on ordinary knots: the domain is cut
** into nbuckets equal buckets and index[b] is the segment where bucket b
** starts, so a lookup searches only the segments of one bucket (binary
** search: never worse than searching them all).
**
** While solving, tan_in is not yet meaningful: tan_in plus the slack (the
** doubles that make it up to SPL__SCRATCH_NEED(n); none when d >= 5) is
** the scratch for the tridiagonal factorisation, so a fit needs no memory
** beyond the block.
*/
struct spl_spline {
  size_t n, d;
  size_t bytes;            /* the block's size, for the allocator */
  spl_alloc_fn alloc;      /* NULL for a placed spline */
  void *ud;
  int solved;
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

/* Scratch doubles the solve needs (spl_c2.c: 4n-4 doubles and n bytes for
** the open system, 4(n-1) for the cyclic one), and the slack that tan_in
** lacks of it. */
#define SPL__SCRATCH_NEED(n) (4 * (n) + (n) / 8 + 1)
size_t spl__slack (size_t n, size_t d);

/* The index's element: 32 bits keep it small; splines of 2^32 segments or
** more go without. */
typedef unsigned int spl__u32;
#define SPL__U32_MAX 4294967295u

/* Knots are the user's (not recomputed from the points on an edit). */
#define SPL__FIXED_KNOTS(s) \
  ((s)->param == SPL_PARAM_KNOTS || (s)->param == SPL_PARAM_LENGTHS)

/* The largest coordinate, and the largest normalised segment coefficient
** (spl_eval.c), accepted: DBL_MAX / 16, so that the sums in a segment's
** coefficients and in Horner's rule stay finite. */
#define SPL__MAX_COORD 1.1235582092889474e307

/* A relative pivot below this (rows are normalised to a largest coefficient
** of 1) means the system is singular to working precision. */
#define SPL__PIVOT_TOL (64.0 * 2.220446049250313e-16)

/* Write code, index and a printf-style message into st (if not NULL);
** return code. */
spl_code spl__fail (spl_status *st, spl_code code, size_t index,
                    const char *fmt, ...)
#if defined(__GNUC__)
  __attribute__((format(printf, 4, 5)))
#endif
  ;

/* SPL_EARG unless n >= 2 and d >= 1; SPL_ESIZE if spl_size overflows. */
spl_code spl__check_shape (size_t n, size_t d, spl_status *st);

/* |v - w| for vectors of dimension d, without overflow or underflow in the
** squares. */
double spl__norm (const double *v, const double *w, size_t d);

/* Knots for points under opts (spl_knots.c); checks the points first. */
spl_code spl__make_knots (const double *points, size_t n, size_t d,
                          const spl_fit_opts *o, double *knots,
                          spl_status *st);

/* Knots from the points under the stored parameterisation (spl_fit.c). */
spl_code spl__knots_again (spl_spline *s, spl_status *st);

/* The row a P'_end + b P'_nb = r of end e (0 first, 1 last), r into r[d]
** (spl_c2.c). */
void spl__end_row (const spl_end *e, int last, const double *T,
                   const double *P, size_t n, size_t d, double *a, double *b,
                   double *r);

/* The end conditions stored in s, as spl_end values (spl_fit.c). */
void spl__ends_of (const spl_spline *s, spl_end ends[2]);

/* The tangents P'_1..P'_n of the C2 spline into tan (n*d), with scratch of
** 4n doubles (spl_c2.c). */
spl_code spl__c2_tangents (const double *knots, const double *points,
                           size_t n, size_t d, const spl_end ends[2],
                           double *tan, double *scratch, spl_status *st);

/* After points lo..hi (0-based, inclusive) changed: the knots (if they come
** from the points and are not ready yet), then the tangents and
** coefficients that depend on them, by the spline's rule. lo = 0, hi = n-1
** is a whole fit (spl_rules.c). */
spl_code spl__refresh (spl_spline *s, size_t lo, size_t hi, int knots_ready,
                       spl_status *st);

/* SPL_OK if s can take a geometric query: solved, d <= 64 (the stack
** buffers' size) (spl_bounds.c). */
spl_code spl__check_geometry (const spl_spline *s, spl_status *st);

/* 1 if segment k's normalised coefficients (u = tau / h) are all within
** SPL__MAX_COORD: then its values stay finite over the segment. */
int spl__segment_bounded (const spl_spline *s, size_t k);

/* Segment k's coefficients in its normalised parameter u = tau / h in
** [0, 1]: P(u) = C_1 + u (C_2 + u (C_3 + u C_4)), each C_i d doubles, into
** C[4d] (spl_eval.c). dP/du = h P'(t). */
void spl__ucoeffs (const spl_spline *s, size_t k, double *C);

/* The real roots of c[0] + c[1] x + ... + c[deg] x^deg in [lo, hi], deg <=
** 5, ascending, into roots[]; returns how many (spl_poly.c). */
int spl__poly_roots (const double *c, int deg, double lo, double hi,
                     double *roots);

/* Segment k's coefficients B_1[d] B_2[d] B_3[d] B_4[d] into B (spl_eval.c). */
void spl__segment_coeffs (const spl_spline *s, size_t k, double *B);

/* The segment index from the knots: whoever changes knots calls it
** (spl_eval.c). */
void spl__build_index (spl_spline *s);

/* Doubles the index takes (0 when there is none). */
size_t spl__index_doubles (size_t n);

#endif
