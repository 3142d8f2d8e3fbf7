/*
** bake.c -- the first half of the evaluate-only test: fit a curve with the
** whole library, copy it into a block of its own (spl_copy) and write the
** block's bytes to BLOCK, and to VALUES the points and first derivatives
** it has at 101 parameters, as exact hexadecimal floats. eval_only.c,
** linked from the evaluation layers alone, must read back the same.
*/
#include <stdio.h>
#include <stdlib.h>

#include "spline.h"

static const double path[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0, 7, 2, 7.5, 4};

int main (int argc, char **argv) {
  spl_fit_opts o = spl_fit_opts_default();
  spl_spline *s, *c;
  spl_status st;
  double *mem, t0, t1, v[4];
  size_t bytes, i;
  FILE *f;
  if (argc != 3) { fprintf(stderr, "usage: bake BLOCK VALUES\n"); return 2; }
  o.param = SPL_PARAM_CENTRIPETAL;
  o.rule = SPL_RULE_KB;
  o.continuity = 0.3;
  o.extrapolate = SPL_EXTRAP_LINEAR;
  if (spl_fit(path, 7, 2, &o, NULL, NULL, &s, &st) != SPL_OK) {
    fprintf(stderr, "bake: %s\n", st.message);
    return 1;
  }
  bytes = spl_size(7, 2);
  mem = (double *)malloc(bytes);
  if (mem == NULL || spl_copy(s, mem, bytes, &c, &st) != SPL_OK) return 1;
  spl_free(s);
  f = fopen(argv[1], "wb");
  if (f == NULL || fwrite(mem, 1, bytes, f) != bytes || fclose(f) != 0)
    return 1;
  f = fopen(argv[2], "w");
  if (f == NULL) return 1;
  spl_domain(c, &t0, &t1);
  for (i = 0; i <= 100; i++) {  /* past both ends too: the extrapolation */
    const double t = t0 - 1.0 + (t1 - t0 + 2.0) * (double)i / 100.0;
    if (spl_eval_upto(c, t, 1, v, NULL, &st) != SPL_OK) return 1;
    fprintf(f, "%a %a %a %a %a\n", t, v[0], v[1], v[2], v[3]);
  }
  free(mem);
  return fclose(f) != 0;
}
