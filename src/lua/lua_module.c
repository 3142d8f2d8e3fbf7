/*
** lua_module.c -- luaopen_spline_core: the module table, the spline
** metatable and its C methods, and the core's descriptors for the Lua
** layer (core.rules, core.ends, core.params, core.extrapolations), so that
** Lua reads the names and properties of every option from the core.
*/
#include "lua_binding.h"


static void set_bool (lua_State *L, const char *k, int v) {
  lua_pushboolean(L, v);
  lua_setfield(L, -2, k);
}


static void set_int (lua_State *L, const char *k, lua_Integer v) {
  lua_pushinteger(L, v);
  lua_setfield(L, -2, k);
}


/* core.rules[name] = { index, local, reach, min_points, own_ends,
** anticyclic, split }, from spl_rule_info_of. */
static void push_rules (lua_State *L) {
  const spl_rule_info *r;
  int i;
  lua_newtable(L);
  for (i = 0; (r = spl_rule_info_of((spl_rule)i)) != NULL; i++) {
    lua_createtable(L, 0, 8);
    lua_pushstring(L, r->name);
    lua_setfield(L, -2, "name");
    set_int(L, "index", i);
    set_bool(L, "local", r->local);
    set_int(L, "reach", (lua_Integer)r->reach);
    set_int(L, "min_points", (lua_Integer)r->min_points);
    set_bool(L, "own_ends", r->own_ends);
    set_bool(L, "anticyclic", r->anticyclic);
    set_bool(L, "split", r->split);
    lua_setfield(L, -2, r->name);
  }
}


/* core.ends[name] = { index, key, both }, from spl_end_info_of. */
static void push_ends (lua_State *L) {
  const spl_end_info *e;
  int i;
  lua_newtable(L);
  for (i = 0; (e = spl_end_info_of((spl_end_kind)i)) != NULL; i++) {
    lua_createtable(L, 0, 4);
    lua_pushstring(L, e->name);
    lua_setfield(L, -2, "name");
    set_int(L, "index", i);
    if (e->key) {
      lua_pushstring(L, e->key);
      lua_setfield(L, -2, "key");
    }
    set_bool(L, "both", e->both);
    lua_setfield(L, -2, e->name);
  }
}


/* An array of the names named(0), named(1), ... up to the first NULL. */
static void push_names (lua_State *L, const char *(*named) (int)) {
  const char *v;
  int i;
  lua_newtable(L);
  for (i = 0; (v = named(i)) != NULL; i++) {
    lua_pushstring(L, v);
    lua_rawseti(L, -2, i + 1);
  }
}

static const char *param_named (int i) {
  return spl_param_name((spl_param)i);
}

static const char *extrap_named (int i) {
  return spl_extrap_name((spl_extrap)i);
}


/* core.set_methods(t, scripted): t is the table every spline's methods
** come from (the Lua layer's: the C methods of core.methods and its own),
** scripted the one of splines with scripted pieces. */
static int l_set_methods (lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_getmetatable(L, SPLINE_T);
  lua_pushvalue(L, 1);
  lua_setfield(L, -2, "__index");
  luaL_getmetatable(L, SPLINE_SCRIPTED_T);
  lua_pushvalue(L, 2);
  lua_setfield(L, -2, "__index");
  return 0;
}


/* core.set_scripted(s): s has scripted pieces; its edits are the Lua
** layer's from now on. */
static int l_set_scripted (lua_State *L) {
  tolspline(L, 1);
  lua_settop(L, 1);
  luaL_setmetatable(L, SPLINE_SCRIPTED_T);
  return 0;
}


/* A spline metatable named tname (and keyed by the address key: see
** lspl_testspline), left on the stack. */
static void new_metatable (lua_State *L, const char *tname,
                           const void *key) {
  luaL_newmetatable(L, tname);
  lua_pushvalue(L, -1);
  lua_rawsetp(L, LUA_REGISTRYINDEX, key);
  luaL_setfuncs(L, lspl_object_meta, 0);
}


/* The methods of l into the table at index t, each with the two spline
** metatables (at index mt and mt + 1) as its upvalues: a method checks
** its self against them (lspl_testspline) with no lookup at all. */
static void add_methods (lua_State *L, int t, int mt, const luaL_Reg *l) {
  lua_pushvalue(L, t);
  lua_pushvalue(L, mt);
  lua_pushvalue(L, mt + 1);
  luaL_setfuncs(L, l, 2);
  lua_pop(L, 1);
}


LUAMOD_API int luaopen_spline_core (lua_State *L);

LUAMOD_API int luaopen_spline_core (lua_State *L) {
  lua_newtable(L);
  luaL_setfuncs(L, lspl_object_functions, 0);
  luaL_setfuncs(L, lspl_edit_functions, 0);
  luaL_setfuncs(L, lspl_smooth_functions, 0);
  luaL_setfuncs(L, lspl_error_functions, 0);
  luaL_setfuncs(L, lspl_geometry_functions, 0);
  luaL_setfuncs(L, lspl_bezier_functions, 0);
  lua_pushcfunction(L, l_set_methods);
  lua_setfield(L, -2, "set_methods");
  lua_pushcfunction(L, l_set_scripted);
  lua_setfield(L, -2, "set_scripted");
  /* the C methods, core.methods; both metatables index them until the Lua
  ** layer installs its own tables */
  {
    static const luaL_Reg *const lists[] = {
      lspl_object_methods, lspl_edit_methods, lspl_geometry_methods,
      lspl_rail_methods, lspl_sweep_methods, lspl_recipe_methods,
      lspl_smooth_methods, lspl_bezier_methods, NULL};
    const int mt = lua_gettop(L) + 1, methods = mt + 2;
    int i;
    new_metatable(L, SPLINE_T, &lspl_spline_mt);
    new_metatable(L, SPLINE_SCRIPTED_T, &lspl_scripted_mt);
    lua_newtable(L);
    for (i = 0; lists[i] != NULL; i++) add_methods(L, methods, mt, lists[i]);
    for (i = 0; i < 2; i++) {  /* both index them */
      lua_pushvalue(L, methods);
      lua_setfield(L, mt + i, "__index");
    }
    lua_setfield(L, mt - 1, "methods");
    lua_pop(L, 2);
  }
  push_rules(L);
  lua_setfield(L, -2, "rules");
  push_ends(L);
  lua_setfield(L, -2, "ends");
  push_names(L, param_named);
  lua_setfield(L, -2, "params");
  push_names(L, extrap_named);
  lua_setfield(L, -2, "extrapolations");
  lua_pushliteral(L, "spline " SPL_VERSION);
  lua_setfield(L, -2, "_VERSION");
  lspl_open_array(L);
  lspl_open_rotations(L);
  lspl_open_quat(L);
  lspl_open_keys(L);
  return 1;
}
