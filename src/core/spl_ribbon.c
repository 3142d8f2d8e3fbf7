/*
** spl_ribbon.c -- a ribbon along a curve, for road and rail meshes: the
** curve flattened to a tolerance (spl_flatten), a frame at each of its
** points (spl_frames' stream, so closing, roll and up apply), and the two
** edges half the width to either side, ready for a triangle strip.
**
** The side is the one the normal makes left: N x T in 3-D (with N up and
** T forward, to the left), the left normal itself in 2-D. A ribbon of a
** closed curve whose frames close repeats its first edge points at the
** end, exactly.
*/
#include <math.h>
#include <string.h>

#include "spl_frames.h"
#include "spl_geometry.h"

typedef struct edges {
  size_t d;
  double half;
  double *left, *right;
} edges;


static void to_edges (void *ud, size_t i, const spl_pose *f) {
  const edges *E = (const edges *)ud;
  double side[3];
  size_t j;
  if (E->d == 2) memcpy(side, f->normal, sizeof side);
  else {  /* N x T = -B */
    side[0] = -f->binormal[0];
    side[1] = -f->binormal[1];
    side[2] = -f->binormal[2];
  }
  for (j = 0; j < E->d; j++) {
    E->left[i * E->d + j] = f->point[j] + E->half * side[j];
    E->right[i * E->d + j] = f->point[j] - E->half * side[j];
  }
}


spl_code spl_ribbon (const spl_spline *s, const double *cum, double width,
                     double tol, const spl_frame_opts *o, double *ts,
                     double *left, double *right, size_t cap, size_t *count,
                     spl_status *st) {
  spl_frame_opts none;
  edges E;
  size_t m;
  spl_code rc;
  if (o == NULL) { memset(&none, 0, sizeof none); o = &none; }
  if ((rc = spl__check_frame_opts(s, o, cum, 1, st)) != SPL_OK
      || (rc = spl__need(count, SPL_FIELD_OUTPUT, "count", st)) != SPL_OK
      || (rc = spl__need_positive(width, SPL_FIELD_WIDTH, "width", st))
         != SPL_OK
      || (rc = spl_flatten(s, tol, NULL, NULL, 0, &m, st)) != SPL_OK)
    return rc;
  *count = m;
  if (m > cap) return SPL_OK;  /* the size, for the caller to make room */
  if ((rc = spl__need(ts, SPL_FIELD_OUTPUT, "ts", st)) != SPL_OK
      || (rc = spl__need(left, SPL_FIELD_OUTPUT, "left", st)) != SPL_OK
      || (rc = spl__need(right, SPL_FIELD_OUTPUT, "right", st)) != SPL_OK
      || (rc = spl_flatten(s, tol, ts, NULL, cap, &m, st)) != SPL_OK)
    return rc;
  E.d = spl_dim(s);
  E.half = 0.5 * width;
  E.left = left;
  E.right = right;
  if ((rc = spl__frames_run(s, cum, ts, m, o, to_edges, &E, st)) != SPL_OK)
    return rc;
  if (spl_end_of(s, 0) == SPL_END_PERIODIC && m > 1
      && (E.d == 2 || (o->closed != SPL_CLOSE_NO && o->angles == NULL))) {
    memcpy(left + (m - 1) * E.d, left, E.d * sizeof(double));
    memcpy(right + (m - 1) * E.d, right, E.d * sizeof(double));
  }
  return SPL_OK;
}
