/*
** lua_bezier.c -- Bezier control points in Lua: s:bezier() and
** core.from_bezier(segments [, opts]), over spl_bezier and
** spl_bezier_solve (src/core/spl_bezier.c). A segment is a table of four
** points {B0, B1, B2, B3}, each a number (1-D) or a table of d numbers.
*/
#include <string.h>

#include "lua_binding.h"

static const char *const bezier_keys[] = {"knots", "tol", "periodic",
                                          "extrapolate", NULL};


/* s:bezier() -> { {B0, B1, B2, B3}, ... }, one per segment */
static int m_bezier (lua_State *L) {
  const spl_spline *s = lspl_hold(L);
  const size_t n = spl_count(s), d = spl_dim(s);
  double *ctrl = lspl_scratch(L, 4 * (n - 1) * d);
  size_t k;
  spl_bezier(s, ctrl, NULL);  /* a solved spline and an array: no failure */
  lua_createtable(L, (int)(n - 1), 0);
  for (k = 0; k + 1 < n; k++) {
    lspl_push_points(L, ctrl + 4 * k * d, 4, d);
    lua_rawseti(L, -2, (lua_Integer)k + 1);
  }
  return 1;
}


/* The m segments of the table at index 1 into ctrl[4*m*d]. */
static void read_segments (lua_State *L, const lspl_who *who, size_t m,
                           size_t d, double *ctrl) {
  size_t k, i;
  for (k = 0; k < m; k++) {
    const char *what;
    if (lua_rawgeti(L, 1, (lua_Integer)k + 1) != LUA_TTABLE)
      lspl_argfail(L, who->points, who->fname, "segment %d: table of 4 "
                   "points expected, got %s", (int)k + 1,
                   luaL_typename(L, -1));
    if (lua_rawlen(L, -1) != 4)
      lspl_argfail(L, who->points, who->fname, "segment %d has %d control "
                   "points, expected 4", (int)k + 1, (int)lua_rawlen(L, -1));
    what = lua_pushfstring(L, "segment %d, control point %%d", (int)k + 1);
    for (i = 0; i < 4; i++) {
      lua_rawgeti(L, -2, (lua_Integer)i + 1);
      lspl_read_point(L, -1, d, ctrl + (4 * k + i) * d, who->points,
                      who->fname, what, (int)i + 1);
      lua_pop(L, 1);
    }
    lua_pop(L, 2);
  }
}


/* The dimension of the segments at index 1: that of their first point. */
static size_t segments_dim (lua_State *L, const lspl_who *who, size_t *m) {
  size_t d = 0;
  if (!lua_istable(L, 1))
    lspl_argfail(L, who->points, who->fname, "table of segments expected, "
                 "got %s", luaL_typename(L, 1));
  *m = lua_rawlen(L, 1);
  if (*m < 1)
    lspl_argfail(L, who->points, who->fname, "need at least 1 segment, got 0");
  if (lua_rawgeti(L, 1, 1) == LUA_TTABLE) {
    lua_rawgeti(L, -1, 1);
    if (lua_type(L, -1) == LUA_TNUMBER) d = 1;
    else if (lua_istable(L, -1)) d = lua_rawlen(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  if (d < 1)  /* read_segments names what is wrong */
    read_segments(L, who, 1, 1, lspl_scratch(L, 4));
  return d;
}


/* opts (index 2) into o; its arrays stay on the stack. */
static void read_bezier_opts (lua_State *L, const lspl_who *who, size_t m,
                              spl_bezier_opts *o) {
  *o = spl_bezier_opts_default();
  if (lua_isnoneornil(L, 2)) return;
  if (!lua_istable(L, 2))
    lspl_argfail(L, who->opts, who->fname, "table of options expected, got "
                 "%s", luaL_typename(L, 2));
  lspl_check_keys(L, 2, bezier_keys, who->opts, who->fname,
                  "unknown option");
  o->knots = lspl_opt_numbers(L, who, 2, "knots", m + 1, "knots",
                              " (one per segment end)");
  lspl_opt_number(L, who, 2, "tol", &o->tol);
  lspl_rawfield(L, 2, "periodic");
  if (!lua_isnil(L, -1) && !lua_isboolean(L, -1))
    lspl_argfail(L, who->opts, who->fname, "opts.periodic: boolean "
                 "expected, got %s", luaL_typename(L, -1));
  o->periodic = lua_toboolean(L, -1);
  lua_pop(L, 1);
  if (lspl_rawfield(L, 2, "extrapolate") != LUA_TNIL) {
    const char *name = lua_tostring(L, -1), *v;
    int i;
    for (i = 0; (v = spl_extrap_name((spl_extrap)i)) != NULL; i++)
      if (name != NULL && strcmp(name, v) == 0) break;
    if (v == NULL)
      lspl_argfail(L, who->opts, who->fname, "opts.extrapolate: unknown "
                   "mode '%s' (cubic, linear, clamp, nan or error)",
                   luaL_tolstring(L, -1, NULL));
    o->extrapolate = (spl_extrap)i;
  }
  lua_pop(L, 1);
}


/* core.from_bezier(segments [, opts]) -> the spline tracing them */
static int l_from_bezier (lua_State *L) {
  static const lspl_who who = {"from_bezier", 1, 2};
  spl_bezier_opts o;
  spl_fit_opts fo;
  spl_status st;
  spl_spline *s;
  size_t m, d;
  double *ctrl;
  int obj;
  d = segments_dim(L, &who, &m);
  s = lspl_new_spline(L, &who, m + 1, d);
  obj = lua_gettop(L);
  ctrl = lspl_scratch(L, 4 * m * d);
  read_segments(L, &who, m, d, ctrl);
  read_bezier_opts(L, &who, m, &o);
  if (spl_bezier_solve(s, ctrl, m, &o, &st) != SPL_OK) {
    if (st.field == SPL_FIELD_TOLERANCE)
      return lspl_argfail(L, who.opts, who.fname, "%s",
                          lspl_status_text(L, &st, "opts.tol"));
    return lspl_fit_error(L, &who, &st);
  }
  spl_recipe(s, &fo);
  lspl_set_label(L, obj, &fo);
  lua_settop(L, obj);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


const luaL_Reg lspl_bezier_methods[] = {
  {"bezier", m_bezier},
  {NULL, NULL}
};

const luaL_Reg lspl_bezier_functions[] = {
  {"from_bezier", l_from_bezier},
  {NULL, NULL}
};
