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
**   struct spl_spline | knots[n] | points[n*d] | tan_out[n*d] | tan_in[n*d]
**                     | coeffs[(n-1)*4*d]
**
** Segment k's coefficients are B_1[d] B_2[d] B_3[d] B_4[d], contiguous, so an
** evaluation touches one cache-friendly run. Everything is found from n and d
** by offset (no stored pointers), so a block can be copied or moved.
**
** While solving, tan_in and coeffs are not yet meaningful: that region (at
** least 5n-4 doubles) is the scratch for the tridiagonal factorisation, so a
** fit needs no memory beyond the block.
*/
struct spl_spline {
  size_t n, d;
  size_t bytes;            /* the block's size, for the allocator */
  spl_alloc_fn alloc;      /* NULL for a placed spline */
  void *ud;
  int solved;
  int wrap;                /* 0; +1 periodic; -1 anticyclic */
  spl_param param;
  spl_end_kind end_kind[2];
  spl_extrap extrap;
  double data[];           /* the arrays above, from here on */
};

#define SPL__HEADER offsetof(struct spl_spline, data)

/* Offsets, in doubles from s->data. */
#define SPL__KNOTS(s)    ((s)->data)
#define SPL__POINTS(s)   ((s)->data + (s)->n)
#define SPL__TOUT(s)     ((s)->data + (s)->n * (1 + (s)->d))
#define SPL__TIN(s)      ((s)->data + (s)->n * (1 + 2 * (s)->d))
#define SPL__COEFFS(s)   ((s)->data + (s)->n * (1 + 3 * (s)->d))
#define SPL__SCRATCH(s)  SPL__TIN(s)
/* doubles available as scratch: tan_in plus coeffs */
#define SPL__SCRATCH_LEN(s) ((s)->n * (s)->d + 4 * (s)->d * ((s)->n - 1))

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

/* |v| for v of dimension d, without overflow or underflow in the squares. */
double spl__norm (const double *v, const double *w, size_t d);

/* Knots for points under opts (spl_knots.c). */
spl_code spl__make_knots (const double *points, size_t n, size_t d,
                          const spl_fit_opts *o, double *knots,
                          spl_status *st);

/* The tangents P'_1..P'_n of the C2 spline into tan (n*d), with scratch of
** SPL__SCRATCH_LEN doubles (spl_c2.c). */
spl_code spl__c2_tangents (const double *knots, const double *points,
                           size_t n, size_t d, const spl_fit_opts *o,
                           double *tan, double *scratch, spl_status *st);

/* Segment coefficients from points, tangents and knots (spl_fit.c). */
void spl__make_coeffs (spl_spline *s);

#endif
