/*
** lua_recipe.c -- s:recipe(): the options that rebuild a spline (spl_recipe)
** as the plain table spline.fit takes, named from the core's descriptors.
** lua/spline/recipe.lua writes it as text and reads it back.
*/
#include "lua_binding.h"


static void set_point_field (lua_State *L, const char *key, const double *p,
                             size_t d) {
  lspl_push_point(L, p, d);
  lua_setfield(L, -2, key);
}


/* One end of a recipe as spline.fit takes it: its name, or a table with
** its value under the kind's key (and a, b for a row). */
static void push_end (lua_State *L, const spl_end *e, size_t d) {
  const spl_end_info *info = spl_end_info_of(e->kind);
  if (info->key == NULL) {
    lua_pushstring(L, info->name);
    return;
  }
  lua_createtable(L, 0, 3);
  set_point_field(L, info->key, e->value, d);
  if (e->kind == SPL_END_ROW) {
    lua_pushnumber(L, e->a);
    lua_setfield(L, -2, "a");
    lua_pushnumber(L, e->b);
    lua_setfield(L, -2, "b");
  }
}


/* s:recipe() -> the plain table spline.fit takes back for the same curve:
** points, param or knots, ends, tangents and their numbers, extrapolate.
** Scripted pieces appear as the data they made (knots, rows, tangents). */
static int m_recipe (lua_State *L) {
  const spl_spline *s = lspl_hold(L);
  const size_t n = spl_count(s), d = spl_dim(s);
  spl_fit_opts o;
  spl_recipe(s, &o);
  lua_createtable(L, 0, 10);
  lspl_push_points(L, spl_points(s), n, d);
  lua_setfield(L, -2, "points");
  if (o.param == SPL_PARAM_KNOTS) {  /* the user's knots or lengths */
    lspl_push_points(L, o.knots, n, 1);
    lua_setfield(L, -2, "knots");
  }
  else {
    if (o.param == SPL_PARAM_POWER) lua_pushnumber(L, o.alpha);
    else lua_pushstring(L, spl_param_name(o.param));
    lua_setfield(L, -2, "param");
  }
  if (spl_end_info_of(o.first.kind)->both)
    lua_pushstring(L, spl_end_info_of(o.first.kind)->name);
  else if (spl_rule_info_of(o.rule)->own_ends)
    lua_pushnil(L);  /* the rule makes its own end tangents */
  else {
    lua_createtable(L, 2, 0);
    push_end(L, &o.first, d);
    lua_rawseti(L, -2, 1);
    push_end(L, &o.last, d);
    lua_rawseti(L, -2, 2);
  }
  lua_setfield(L, -2, "ends");
  if (o.rule == SPL_RULE_GIVEN) {
    lspl_push_points(L, o.tangents, n, d);
    lua_setfield(L, -2, "tangents");
    lspl_push_points(L, o.tangents_in, n, d);
    lua_setfield(L, -2, "tangents_in");
  }
  else {
    lua_pushstring(L, spl_rule_info_of(o.rule)->name);
    lua_setfield(L, -2, "tangents");
  }
  lua_pushnumber(L, o.tension);
  lua_setfield(L, -2, "tension");
  lua_pushnumber(L, o.continuity);
  lua_setfield(L, -2, "continuity");
  lua_pushnumber(L, o.bias);
  lua_setfield(L, -2, "bias");
  lua_pushstring(L, spl_extrap_name(o.extrapolate));
  lua_setfield(L, -2, "extrapolate");
  return 1;
}


const luaL_Reg lspl_recipe_methods[] = {
  {"recipe", m_recipe},
  {NULL, NULL}
};
