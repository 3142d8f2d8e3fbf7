/*
** spl_attach.c -- a spline block from elsewhere (an asset baked by
** spl_copy), checked field by field so that bytes which are not such a
** spline are refused rather than evaluated, then given a fresh index.
*/
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "spl_index.h"
#include "spl_kinds.h"
#include "spl_knots.h"
#include "spl_segment.h"


static spl_code refuse (spl_status *st, spl_code code, const char *why) {
  return spl__fail(st, code, spl__at(SPL_FIELD_MEMORY, SPL_ITEM_NONE, 0),
                   NULL, "not a spline block: %s", why);
}


/* The header's own fields: shape, size, and every option in range. */
static spl_code check_header (const spl_spline *s, size_t memsize,
                              spl_status *st) {
  if (s->magic != SPL__MAGIC)
    return refuse(st, SPL_EARG, "no spline header (another layout version?)");
  if (s->n < 2 || s->d < 1 || spl_size(s->n, s->d) == 0)
    return refuse(st, SPL_EARG, "bad shape");
  if (s->bytes != spl_size(s->n, s->d))
    return refuse(st, SPL_EARG, "its size does not match its shape");
  if (memsize < s->bytes)
    return refuse(st, SPL_ESIZE, "the memory is shorter than the block");
  if (s->solved != 1 || s->alloc != NULL || s->ud != NULL)
    return refuse(st, SPL_EARG, "not a solved copy (made by spl_copy)");
  /* the rule is checked where it is used (an edit, a refit): evaluation
  ** never reads it, and checking it here would link the rules in */
  if (spl_param_name(s->param) == NULL || spl_extrap_name(s->extrap) == NULL
      || spl_end_info_of(s->end_kind[0]) == NULL
      || spl_end_info_of(s->end_kind[1]) == NULL)
    return refuse(st, SPL_EARG, "an option out of range");
  if (s->wrap != (s->end_kind[0] == SPL_END_PERIODIC ? 1
                  : s->end_kind[0] == SPL_END_ANTICYCLIC ? -1 : 0))
    return refuse(st, SPL_EARG, "its ends disagree with its wrap");
  /* the recipe an edit refits with: as spl_solve accepts it */
  if (!(isfinite(s->alpha) && s->alpha >= 0.0) || !isfinite(s->t0)
      || !isfinite(s->tension) || !isfinite(s->continuity)
      || !isfinite(s->bias) || !isfinite(s->end_a[0])
      || !isfinite(s->end_a[1]) || !isfinite(s->end_b[0])
      || !isfinite(s->end_b[1]))
    return refuse(st, SPL_EARG, "a number of its recipe is not finite");
  return SPL_OK;
}


/* What evaluation relies on: finite increasing knots, finite points and
** tangents, every segment bounded. */
static spl_code check_arrays (const spl_spline *s, spl_status *st) {
  const double *T = SPL__KNOTS(s), *P = SPL__POINTS(s);
  const double *to = SPL__TOUT(s), *ti = SPL__TIN(s);
  size_t i;
  for (i = 0; i < s->n; i++)
    if (!isfinite(T[i]) || (i > 0 && !(T[i] > T[i - 1])))
      return refuse(st, SPL_EARG, "its knots are not finite and increasing");
  if (!isfinite(T[s->n - 1] - T[0]))
    return refuse(st, SPL_EARG, "its domain overflows");
  for (i = 0; i < s->n * s->d; i++)
    if (!(fabs(P[i]) <= SPL__MAX_COORD) || !isfinite(to[i])
        || !isfinite(ti[i]))
      return refuse(st, SPL_EARG, "a point or tangent is not finite");
  for (i = 0; i < 2 * s->d; i++)
    if (!isfinite(SPL__ENDVAL(s)[i]))
      return refuse(st, SPL_EARG, "an end value is not finite");
  if (!spl__knots_agree(s))
    return refuse(st, SPL_EARG, "its knots are not those its points give");
  if (s->wrap > 0
      && memcmp(P, P + (s->n - 1) * s->d, s->d * sizeof(double)) != 0)
    return refuse(st, SPL_EARG, "a closed curve whose ends differ");
  for (i = 0; i + 1 < s->n; i++)
    if (!spl__segment_bounded(s, i))
      return refuse(st, SPL_EARG, "a segment overflows");
  return SPL_OK;
}


spl_code spl_attach (void *mem, size_t memsize, spl_spline **out,
                     spl_status *st) {
  spl_spline *s = (spl_spline *)mem;
  spl_code rc;
  if ((rc = spl__check_mem(mem, out, st)) != SPL_OK) return rc;
  if ((uintptr_t)mem % SPL__ALIGN != 0)
    return refuse(st, SPL_ESIZE, "misaligned");
  if (memsize < SPL__HEADER)
    return refuse(st, SPL_ESIZE, "shorter than a header");
  if ((rc = check_header(s, memsize, st)) != SPL_OK) return rc;
  if ((rc = check_arrays(s, st)) != SPL_OK) return rc;
  spl__build_index(s);
  *out = s;
  return SPL_OK;
}
