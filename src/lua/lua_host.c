/*
** lua_host.c -- spline_lua.h: the core spline behind a Lua object, and a
** Lua object holding a copy of a core spline, for C hosts.
*/
#include "lua_binding.h"
#include "spline_lua.h"


const spl_spline *spline_lua_tospline (lua_State *L, int idx) {
  const lspline *ls = lspl_testspline(L, lua_absindex(L, idx));
  return ls != NULL ? ls->s : NULL;
}


/* push_copy(s as a light userdata) -> a new object holding a copy of s.
** A function of its own, so that it runs on a clean stack (the label
** reads the stack) and its errors are Lua errors like any other. */
static int push_copy (lua_State *L) {
  static const lspl_who who = {"spline_lua_pushspline", 1, 1};
  const spl_spline *src = (const spl_spline *)lua_touserdata(L, 1);
  spl_fit_opts fo;
  spl_spline *s, *c;
  spl_status st;
  lua_settop(L, 0);
  if (src == NULL)
    return luaL_error(L, "spline_lua_pushspline: spline is NULL");
  if (!spl_is_solved(src))
    return luaL_error(L, "spline_lua_pushspline: the spline has not been "
                      "solved");
  /* spl_attach checks a baked block but for its rule, which only an edit
  ** reads: an object must be editable, so the rule must be one we know */
  if (spl_rule_info_of(spl_rule_of(src)) == NULL)
    return luaL_error(L, "spline_lua_pushspline: unknown tangent rule %d",
                      (int)spl_rule_of(src));
  s = lspl_new_spline(L, &who, spl_count(src), spl_dim(src));
  if (spl_copy(src, s, spl_size(spl_count(src), spl_dim(src)), &c, &st)
      != SPL_OK)
    return luaL_error(L, "spline_lua_pushspline: %s", st.message);
  ((lspline *)lua_touserdata(L, 1))->s = c;
  spl_recipe(c, &fo);
  lspl_set_label(L, 1, &fo);
  lua_settop(L, 1);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


void spline_lua_pushspline (lua_State *L, const spl_spline *s) {
  luaL_getmetatable(L, SPLINE_T);
  if (lua_isnil(L, -1)) {  /* the module is not loaded in L yet */
#if LUA_VERSION_NUM >= 502
    luaL_requiref(L, "spline.core", luaopen_spline_core, 0);
#else
    lua_pushcfunction(L, luaopen_spline_core);
    lua_call(L, 0, 1);
#endif
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  lua_pushcfunction(L, push_copy);
  lua_pushlightuserdata(L, (void *)s);
  lua_call(L, 1, 1);
}
