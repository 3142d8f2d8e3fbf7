/*
** spl_status.h -- layer 0: failing with a status. Every other file of the
** core is above this one. Not installed.
*/
#ifndef SPL_STATUS_H
#define SPL_STATUS_H

#include "spl_fp.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include "spline.h"

/* Where a failure is: the input, what its index counts, the index, the
** coordinate and the offending value (spl_status's fields). */
typedef struct spl__where {
  spl_field field;
  spl_item item;
  size_t index;
  size_t coord;
  double value;
} spl__where;

spl__where spl__at (spl_field field, spl_item item, size_t index);
spl__where spl__at_value (spl_field field, spl_item item, size_t index,
                          size_t coord, double value);

/* Write the failure into st (if not NULL) and return code. The message is
** subject (a name for the input, such as "first end", or NULL) followed
** by the printf-style rest; st->subject records the subject's length, so
** that a binding can put its own name for the input in its place. */
spl_code spl__fail (spl_status *st, spl_code code, spl__where at,
                    const char *subject, const char *fmt, ...)
#if defined(__GNUC__)
  __attribute__((format(printf, 5, 6)))
#endif
  ;

/* SPL_OK if p is not NULL, else SPL_EARG: "<what> must not be NULL", about
** field (an array or output the call needs). */
spl_code spl__need (const void *p, spl_field field, const char *what,
                    spl_status *st);

/* SPL_OK if x is a positive finite number, else SPL_EARG about field
** (value x): "<what> must be a positive number, got <x>". */
spl_code spl__need_positive (double x, spl_field field, const char *what,
                             spl_status *st);

/* x as a message shows it: a NaN of either sign as "nan" (printf writes
** "-nan" for the NaN that 0/0 makes). */
static inline double spl__shown (double x) {
  return x != x ? fabs(x) : x;
}

/* "first end" or "last end": the subject of a failure about end e. */
const char *spl__end_subject (int e);

#endif
