/*
** lua_smooth.c -- core.smooth(points, opts): the smoothing spline of the
** points (spl_smooth_solve) as a spline object, and s:smoothing(), what
** the smoothing chose. The Lua layer (lua/spline/smooth.lua) checks the
** option keys and resolves scripted parameterisations first; here the
** fit options are read as core.fit reads them, plus opts.weights,
** opts.lambda, opts.residual, opts.dof, opts.criterion and
** opts.tie_tolerance.
**
** The report lives with the block's caches (LSPL_CACHE_SMOOTHING), so
** that an edit, which makes the spline an interpolating spline of edited
** points rather than a smoothing spline of data, drops it.
*/
#include <string.h>

#include "lua_binding.h"


/* opts.criterion: "gcv" (the default) or "cv", which choose lambda, so
** that any of lambda, residual, dof excludes it. */
static spl_smooth_mode read_criterion (lua_State *L, const lspl_who *who,
                                       const char *chosen) {
  static const char *const names[] = {"gcv", "cv", NULL};
  const char *name;
  int i, t = lspl_rawfield(L, who->opts, "criterion");
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return SPL_SMOOTH_GCV;
  }
  name = t == LUA_TSTRING ? lua_tostring(L, -1) : NULL;  /* not a number's */
  for (i = 0; name != NULL && names[i] != NULL; i++)
    if (strcmp(name, names[i]) == 0) break;
  if (name == NULL || names[i] == NULL)
    lspl_argfail(L, who->opts, who->fname, "opts.criterion: unknown "
                 "criterion %s (gcv or cv)", name != NULL
                 ? lua_pushfstring(L, "'%s'", name) : luaL_typename(L, -1));
  if (chosen != NULL)
    lspl_argfail(L, who->opts, who->fname, "opts.criterion and opts.%s "
                 "exclude each other (the criterion chooses lambda)", chosen);
  lua_pop(L, 1);
  return i == 0 ? SPL_SMOOTH_GCV : SPL_SMOOTH_CV;
}


static void read_smooth_opts (lua_State *L, const lspl_who *who, size_t n,
                              spl_smooth_opts *so) {
  static const char *const keys[] = {"lambda", "residual", "dof"};
  static const spl_smooth_mode modes[] = {SPL_SMOOTH_LAMBDA,
                                          SPL_SMOOTH_RESIDUAL, SPL_SMOOTH_DOF};
  double *at[3];
  const char *chosen = NULL;
  int i;
  *so = spl_smooth_opts_default();
  if (lua_isnoneornil(L, who->opts)) return;
  /* opts.weights: n numbers (the core checks their values), kept on the
  ** stack */
  so->weights = lspl_opt_numbers(L, who, who->opts, "weights", n, "weights",
                                 " (one per point)");
  (void)lspl_opt_number(L, who, who->opts, "tie_tolerance",
                        &so->tie_tolerance);
  at[0] = &so->lambda;
  at[1] = &so->residual;
  at[2] = &so->dof;
  for (i = 0; i < 3; i++) {  /* at most one of them chooses lambda */
    if (!lspl_opt_number(L, who, who->opts, keys[i], at[i])) continue;
    if (chosen != NULL)
      lspl_argfail(L, who->opts, who->fname, "opts.%s and opts.%s exclude "
                   "each other (give one, or neither for GCV)", chosen,
                   keys[i]);
    chosen = keys[i];
    so->mode = modes[i];
  }
  i = (int)read_criterion(L, who, chosen);
  if (chosen == NULL) so->mode = (spl_smooth_mode)i;
}


/* The name of what chose lambda, as s:smoothing() reports it. */
static const char *criterion_name (spl_smooth_mode mode) {
  switch (mode) {
    case SPL_SMOOTH_LAMBDA: return "lambda";
    case SPL_SMOOTH_RESIDUAL: return "residual";
    case SPL_SMOOTH_DOF: return "dof";
    case SPL_SMOOTH_CV: return "cv";
    default: return "gcv";
  }
}


static void set_number (lua_State *L, const char *key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}


/* core.smooth(points [, opts]) -> spline */
static int l_smooth (lua_State *L) {
  lspl_who who;
  spl_fit_opts fo, recipe;
  spl_smooth_opts so;
  spl_smooth_info info;
  spl_status st;
  spl_spline *s;
  size_t n, d, bytes;
  void *scratch;
  int obj;
  who.fname = "smooth";
  who.points = 1;
  who.opts = 2;
  lua_settop(L, 2);
  d = lspl_points_dim(L, &who, &n);
  s = lspl_new_spline(L, &who, n, d);
  obj = lua_gettop(L);
  lspl_read_points(L, &who, n, d, spl_points_buffer(s));
  /* temporaries stay on the stack */
  lspl_read_opts(L, &who, n, d, &fo, lspl_smooth_keys);
  read_smooth_opts(L, &who, n, &so);
  bytes = spl_smooth_scratch_size_for(n, d, &fo, &so);
  scratch = bytes ? lspl_scratch(L, bytes / sizeof(double)) : NULL;
  if (spl_smooth_solve(s, &fo, &so, scratch, bytes, &info, &st) != SPL_OK)
    return lspl_fit_error(L, &who, &st);
  spl_recipe(s, &recipe);  /* what it is now: a spline through its points */
  lspl_set_label(L, obj, &recipe);
  lua_getiuservalue(L, obj, LSPL_UV_BLOCK);  /* the report, with the block */
  lua_createtable(L, 0, 6);
  set_number(L, "lambda", info.lambda);
  set_number(L, "gcv", info.gcv);
  set_number(L, "cv", info.cv);
  set_number(L, "dof", info.dof);
  set_number(L, "residual", info.residual);
  lua_pushstring(L, criterion_name(so.mode));
  lua_setfield(L, -2, "criterion");
  lua_setiuservalue(L, -2, LSPL_CACHE_SMOOTHING);
  lua_settop(L, obj);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


/* s:smoothing() -> {lambda =, gcv =, cv =, dof =, residual =, criterion =}
** for a spline made by spline.smooth and not edited since, else nil. A
** copy each time. */
static int m_smoothing (lua_State *L) {
  static const char *const keys[] = {"lambda", "gcv", "cv", "dof",
                                     "residual", "criterion"};
  int i;
  tolspline(L, 1);
  lua_getiuservalue(L, 1, LSPL_UV_BLOCK);
  if (lua_getiuservalue(L, -1, LSPL_CACHE_SMOOTHING) != LUA_TTABLE) {
    lua_pushnil(L);
    return 1;
  }
  lua_createtable(L, 0, 6);
  for (i = 0; i < 6; i++) {
    lua_getfield(L, -2, keys[i]);
    lua_setfield(L, -2, keys[i]);
  }
  return 1;
}


const luaL_Reg lspl_smooth_methods[] = {
  {"smoothing", m_smoothing},
  {NULL, NULL}
};

const luaL_Reg lspl_smooth_functions[] = {
  {"smooth", l_smooth},
  {NULL, NULL}
};
