/*
** smooth_helpers.h -- what the smoothing suites share: smooth or fail the
** test, a smoothing that must fail, and a counting allocator hook.
*/
#ifndef SMOOTH_HELPERS_H
#define SMOOTH_HELPERS_H

#include <stdlib.h>

#include "helpers.h"

/* Smooth or fail the test. */
static inline spl_spline *smooth_ok (const double *p, size_t n, size_t d,
                                     const spl_fit_opts *o,
                                     const spl_smooth_opts *so,
                                     spl_smooth_info *info) {
  spl_spline *s = NULL;
  spl_status st;
  if (spl_smooth(p, n, d, o, so, NULL, NULL, &s, info, &st) != SPL_OK) {
    print_error("smooth failed: %s\n", st.message);
    fail();
  }
  return s;
}

/* spl_smooth of n values that must fail with want, in field, with part in
** the message. */
static inline void smooth_fails (const double *p, size_t n,
                                 const spl_fit_opts *o,
                                 const spl_smooth_opts *so, spl_code want,
                                 spl_field field, const char *part) {
  spl_spline *s = (spl_spline *)&s;
  spl_status st;
  memset(&st, 0, sizeof st);
  assert_fails(spl_smooth(p, n, 1, o, so, NULL, NULL, &s, NULL, &st), st,
               want, part);
  assert_int_equal(st.field, field);
  assert_null(s);
}

/* An allocator hook that counts its calls, the blocks and bytes alive
** (freed by the size they were allocated with) and fails the fail_at-th
** call. */
typedef struct counter {
  int calls, live, fail_at;
  size_t bytes;
} counter;

static inline void *count_alloc (void *ud, void *ptr, size_t osize,
                                 size_t nsize) {
  counter *c = (counter *)ud;
  if (nsize == 0) {
    if (ptr != NULL) {
      c->live--;
      c->bytes -= osize;
    }
    free(ptr);
    return NULL;
  }
  if (++c->calls == c->fail_at) return NULL;
  c->live++;
  c->bytes += nsize;
  return realloc(ptr, nsize);
}

#endif
