/*
** spl_kinds.c -- one row per end kind, parameterisation and extrapolation:
** its name (as the Lua module and the recipe format spell it) and its
** properties. Each row sits at its enum value of spline.h (designated
** initialisers), and names its columns.
*/
#include "spl_kinds.h"

/* One row per end kind, at its value of spl_end_kind. */
static const spl_end_info end_table[] = {
  [SPL_END_NATURAL] = {.name = "natural", .key = NULL, .both = 0},
  [SPL_END_CLAMPED] = {.name = "tangent", .key = "tangent", .both = 0},
  [SPL_END_SECOND] = {.name = "second", .key = "second", .both = 0},
  [SPL_END_NOTAKNOT] = {.name = "notaknot", .key = NULL, .both = 0},
  [SPL_END_ROW] = {.name = "row", .key = "r", .both = 0},
  [SPL_END_PERIODIC] = {.name = "periodic", .key = NULL, .both = 1},
  [SPL_END_ANTICYCLIC] = {.name = "anticyclic", .key = NULL, .both = 1}
};

static const char *const param_table[] = {
  [SPL_PARAM_CHORD] = "chord",
  [SPL_PARAM_UNIFORM] = "uniform",
  [SPL_PARAM_CENTRIPETAL] = "centripetal",
  [SPL_PARAM_POWER] = "alpha",
  [SPL_PARAM_LENGTHS] = "lengths",
  [SPL_PARAM_KNOTS] = "knots"
};

static const char *const extrap_table[] = {
  [SPL_EXTRAP_CUBIC] = "cubic",
  [SPL_EXTRAP_LINEAR] = "linear",
  [SPL_EXTRAP_CLAMP] = "clamp",
  [SPL_EXTRAP_NAN] = "nan",
  [SPL_EXTRAP_ERROR] = "error"
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))


const spl_end_info *spl_end_info_of (spl_end_kind kind) {
  return (unsigned)kind < COUNT(end_table) ? &end_table[kind] : NULL;
}


const char *spl_param_name (spl_param param) {
  return (unsigned)param < COUNT(param_table) ? param_table[param] : NULL;
}


const char *spl_extrap_name (spl_extrap extrap) {
  return (unsigned)extrap < COUNT(extrap_table) ? extrap_table[extrap]
                                                 : NULL;
}


int spl__end_has_value (spl_end_kind k) {
  const spl_end_info *e = spl_end_info_of(k);
  return e != NULL && e->key != NULL;
}


int spl__end_closes (spl_end_kind k) {
  const spl_end_info *e = spl_end_info_of(k);
  return e != NULL && e->both;
}
