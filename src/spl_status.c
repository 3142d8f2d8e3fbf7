/*
** spl_status.c -- status codes and their messages.
** A status is caller-owned (no errno, no global), so two threads fitting at
** once never see each other's errors.
*/
#include <stdarg.h>
#include <stdio.h>

#include "spl_internal.h"


const char *spl_strerror (spl_code code) {
  switch (code) {
    case SPL_OK: return "no error";
    case SPL_ENOMEM: return "out of memory";
    case SPL_EARG: return "bad argument";
    case SPL_ENONFINITE: return "number not finite or too large";
    case SPL_EZEROLEN: return "zero-length segment";
    case SPL_EKNOTS: return "knots not strictly increasing";
    case SPL_EPERIODIC: return "curve cannot be closed";
    case SPL_ESINGULAR: return "singular system";
    case SPL_EDOMAIN: return "parameter outside the domain";
    case SPL_ESIZE: return "bad size or alignment";
    case SPL_ESTATE: return "spline not solved";
  }
  return "unknown error";
}


spl_code spl__fail (spl_status *st, spl_code code, size_t index,
                    const char *fmt, ...) {
  if (st != NULL) {
    va_list ap;
    st->code = code;
    st->index = index;
    va_start(ap, fmt);
    vsnprintf(st->message, sizeof st->message, fmt, ap);
    va_end(ap);
  }
  return code;
}
