/*
** spl_status.c -- status codes and their messages.
** A status is caller-owned (no errno, no global), so two threads fitting at
** once never see each other's errors.
*/
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "spl_status.h"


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


spl__where spl__at (spl_field field, spl_item item, size_t index) {
  return spl__at_value(field, item, index, SPL_NO_COORD, 0.0);
}


spl__where spl__at_value (spl_field field, spl_item item, size_t index,
                          size_t coord, double value) {
  spl__where w;
  w.field = field;
  w.item = item;
  w.index = index;
  w.coord = coord;
  w.value = value;
  return w;
}


spl_code spl__need (const void *p, spl_field field, const char *what,
                    spl_status *st) {
  if (p != NULL) return SPL_OK;
  return spl__fail(st, SPL_EARG, spl__at(field, SPL_ITEM_NONE, 0), NULL,
                   "%s must not be NULL", what);
}


spl_code spl__need_positive (double x, spl_field field, const char *what,
                             spl_status *st) {
  if (x > 0.0 && x < INFINITY) return SPL_OK;
  return spl__fail(st, SPL_EARG,
                   spl__at_value(field, SPL_ITEM_NONE, 0, SPL_NO_COORD, x),
                   NULL, "%s must be a positive number, got %g", what,
                   spl__shown(x));
}


const char *spl__end_subject (int e) {
  return e ? "last end" : "first end";
}


spl_code spl__fail (spl_status *st, spl_code code, spl__where at,
                    const char *subject, const char *fmt, ...) {
  if (st != NULL) {
    const size_t len = subject ? strlen(subject) : 0;
    va_list ap;
    st->code = code;
    st->field = at.field;
    st->item = at.item;
    st->index = at.index;
    st->coord = at.coord;
    st->value = at.value;
    st->subject = len < sizeof st->message ? len : 0;
    memcpy(st->message, subject ? subject : "", st->subject);
    va_start(ap, fmt);
    vsnprintf(st->message + st->subject, sizeof st->message - st->subject,
              fmt, ap);
    va_end(ap);
  }
  return code;
}
