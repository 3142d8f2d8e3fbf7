/*
** spl_kinds.c -- one row per end kind, parameterisation and extrapolation:
** its name (as the Lua module and the recipe format spell it) and its
** properties. Indexed by the enums of spline.h.
*/
#include "spl_kinds.h"

/* SPL_END_NATURAL .. SPL_END_ANTICYCLIC */
static const spl_end_info end_table[] = {
  {"natural", NULL, 0},
  {"tangent", "tangent", 0},
  {"second", "second", 0},
  {"notaknot", NULL, 0},
  {"row", "r", 0},
  {"periodic", NULL, 1},
  {"anticyclic", NULL, 1}
};

/* SPL_PARAM_CHORD .. SPL_PARAM_KNOTS */
static const char *const param_table[] = {"chord", "uniform", "centripetal",
                                          "alpha", "lengths", "knots"};

/* SPL_EXTRAP_CUBIC .. SPL_EXTRAP_ERROR */
static const char *const extrap_table[] = {"cubic", "linear", "clamp", "nan",
                                           "error"};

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
