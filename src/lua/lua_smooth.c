/*
** lua_smooth.c -- core.smooth(points, opts): the smoothing spline of the
** points (spl_smooth_solve) as a spline object, and s:smoothing(), what
** the smoothing chose. The Lua layer (lua/spline/smooth.lua) checks the
** option keys and resolves scripted parameterisations first; here the
** fit options are read as core.fit reads them, plus opts.weights,
** opts.lambda and opts.residual.
**
** The report lives with the block's caches (LSPL_CACHE_SMOOTHING), so
** that an edit, which makes the spline an interpolating spline of edited
** points rather than a smoothing spline of data, drops it.
*/
#include "lua_binding.h"


static void read_smooth_opts (lua_State *L, const lspl_who *who, size_t n,
                              spl_smooth_opts *so) {
  int lam, res;
  *so = spl_smooth_opts_default();
  if (lua_isnoneornil(L, who->opts)) return;
  /* opts.weights: n numbers (the core checks their values), kept on the
  ** stack */
  so->weights = lspl_opt_numbers(L, who, who->opts, "weights", n, "weights",
                                 " (one per point)");
  lam = lspl_opt_number(L, who, who->opts, "lambda", &so->lambda);
  res = lspl_opt_number(L, who, who->opts, "residual", &so->residual);
  if (lam && res)
    lspl_argfail(L, who->opts, who->fname, "opts.lambda and opts.residual "
                 "exclude each other (give one, or neither for GCV)");
  so->mode = lam ? SPL_SMOOTH_LAMBDA
           : res ? SPL_SMOOTH_RESIDUAL : SPL_SMOOTH_GCV;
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
  bytes = spl_smooth_scratch_size(n, d, &fo);
  scratch = bytes ? lspl_scratch(L, bytes / sizeof(double)) : NULL;
  if (spl_smooth_solve(s, &fo, &so, scratch, bytes, &info, &st) != SPL_OK)
    return lspl_fit_error(L, &who, &st);
  spl_recipe(s, &recipe);  /* what it is now: a spline through its points */
  lspl_set_label(L, obj, &recipe);
  lua_getiuservalue(L, obj, LSPL_UV_BLOCK);  /* the report, with the block */
  lua_createtable(L, 0, 4);
  set_number(L, "lambda", info.lambda);
  set_number(L, "gcv", info.gcv);
  set_number(L, "dof", info.dof);
  set_number(L, "residual", info.residual);
  lua_setiuservalue(L, -2, LSPL_CACHE_SMOOTHING);
  lua_settop(L, obj);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


/* s:smoothing() -> {lambda =, gcv =, dof =, residual =} for a spline made
** by spline.smooth and not edited since, else nil. A copy each time. */
static int m_smoothing (lua_State *L) {
  static const char *const keys[] = {"lambda", "gcv", "dof", "residual"};
  int i;
  tolspline(L, 1);
  lua_getiuservalue(L, 1, LSPL_UV_BLOCK);
  if (lua_getiuservalue(L, -1, LSPL_CACHE_SMOOTHING) != LUA_TTABLE) {
    lua_pushnil(L);
    return 1;
  }
  lua_createtable(L, 0, 4);
  for (i = 0; i < 4; i++) {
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
