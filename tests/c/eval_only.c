/*
** eval_only.c -- the second half of the evaluate-only test (bake.c): a
** program linked from just the layers evaluation needs (src/LAYERS: status,
** kinds, block, segment, index, knots, eval, attach; no solver, no rules),
** which takes the baked block with spl_attach (which checks it, knots
** included) and must evaluate it bit for bit as the full library did.
*/
#include <stdio.h>
#include <stdlib.h>

#include "spline.h"

int main (int argc, char **argv) {
  spl_spline *s;
  spl_status st;
  double *mem, t, want[4], got[4];
  long bytes;
  size_t i, checked = 0, wrong = 0;
  FILE *f;
  if (argc != 3) { fprintf(stderr, "usage: eval_only BLOCK VALUES\n"); return 2; }
  f = fopen(argv[1], "rb");
  if (f == NULL || fseek(f, 0, SEEK_END) != 0 || (bytes = ftell(f)) <= 0)
    return 1;
  rewind(f);
  mem = (double *)malloc((size_t)bytes);
  if (mem == NULL || fread(mem, 1, (size_t)bytes, f) != (size_t)bytes)
    return 1;
  fclose(f);
  if (spl_attach(mem, (size_t)bytes, &s, &st) != SPL_OK) {
    fprintf(stderr, "eval_only: %s\n", st.message);
    return 1;
  }
  f = fopen(argv[2], "r");
  if (f == NULL) return 1;
  while (fscanf(f, "%la %la %la %la %la", &t, &want[0], &want[1], &want[2],
                &want[3]) == 5) {
    if (spl_eval_upto(s, t, 1, got, NULL, &st) != SPL_OK) return 1;
    for (i = 0; i < 4; i++) wrong += got[i] != want[i];
    checked++;
  }
  fclose(f);
  free(mem);
  printf("eval-only: %zu parameters, %zu values differ\n", checked, wrong);
  printf("eval-only: %d passed, %d failed\n", checked == 101 && !wrong,
         !(checked == 101 && !wrong));
  return checked == 101 && !wrong ? 0 : 1;
}
