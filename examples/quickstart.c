/* quickstart.c: fit a 2-D path in C, evaluate it, and say why a bad input
** fails. Build: make demo (or cc -Isrc/core examples/quickstart.c
** build/libspline.a -lm). */
#include <stdio.h>

#include "spline.h"

int main (void) {
  const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0};  /* 5 points, d = 2 */
  const double dup[] = {0, 0, 1, 1, 1, 1, 2, 0};
  spl_fit_opts opts = spl_fit_opts_default();
  spl_cursor cur = SPL_CURSOR_INIT;
  spl_spline *s, *bad;
  spl_status st;
  double t0, t1, p[2], v[2];
  int i;
  opts.param = SPL_PARAM_CENTRIPETAL;
  opts.last.kind = SPL_END_NOTAKNOT;
  if (spl_fit(path, 5, 2, &opts, NULL, NULL, &s, &st) != SPL_OK) {
    fprintf(stderr, "fit: %s\n", st.message);
    return 1;
  }
  spl_domain(s, &t0, &t1);
  for (i = 0; i <= 4; i++) {  /* an ordered sweep: the cursor makes it O(1) */
    const double t = t0 + (t1 - t0) * i / 4;
    spl_eval(s, t, 0, p, &cur, NULL);
    spl_eval(s, t, 1, v, &cur, NULL);
    printf("t = %6.3f  P = (%6.3f, %6.3f)  P' = (%6.3f, %6.3f)\n", t, p[0],
           p[1], v[0], v[1]);
  }
  spl_free(s);
  if (spl_fit(dup, 4, 2, NULL, NULL, NULL, &bad, &st) != SPL_OK)
    printf("a bad fit says: %s (%s)\n", st.message, spl_strerror(st.code));
  return 0;
}
