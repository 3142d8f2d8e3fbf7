/*
** lua_compat.h -- what the binding needs of Lua 5.4 on Lua 5.3, 5.2, 5.1
** and LuaJIT 2.1. Included by lua_binding.h only; nothing here changes
** anything when built against 5.4.
**
** - User values: 5.4 has several per userdata; below it one table (the
**   5.2/5.3 user value, the 5.1 environment) holds them by index.
** - lua_rawgeti and lua_getfield return the value's type from 5.3 on.
** - 5.1 lacks lua_rawlen, lua_absindex, luaL_tolstring and (but for
**   LuaJIT) luaL_setfuncs, luaL_newlib, luaL_setmetatable, luaL_testudata.
*/
#ifndef LUA_COMPAT_H
#define LUA_COMPAT_H

#include <math.h>

#include "lua.h"
#include "lauxlib.h"

#ifndef LUAMOD_API
#define LUAMOD_API LUALIB_API
#endif

#if LUA_VERSION_NUM < 502  /* ------------------------------- 5.1, LuaJIT */

#define lua_rawlen(L, i) lua_objlen(L, (i))

static inline int lspl_absindex (lua_State *L, int i) {
  return (i > 0 || i <= LUA_REGISTRYINDEX) ? i : lua_gettop(L) + i + 1;
}
#define lua_absindex lspl_absindex

static inline const char *lspl_tolstring (lua_State *L, int i, size_t *len) {
  if (!luaL_callmeta(L, i, "__tostring")) {
    switch (lua_type(L, i)) {
      case LUA_TNUMBER: case LUA_TSTRING: lua_pushvalue(L, i); break;
      case LUA_TBOOLEAN:
        lua_pushstring(L, lua_toboolean(L, i) ? "true" : "false"); break;
      case LUA_TNIL: lua_pushliteral(L, "nil"); break;
      default: lua_pushfstring(L, "%s: %p", luaL_typename(L, i),
                               lua_topointer(L, i)); break;
    }
  }
  return lua_tolstring(L, -1, len);
}
#define luaL_tolstring lspl_tolstring

#define lua_setuservalue(L, i) lua_setfenv(L, (i))
#define lua_getuservalue(L, i) lua_getfenv(L, (i))

#ifndef luaL_newlibtable  /* plain 5.1 (LuaJIT 2.1 has these) */
/* as 5.2's: the nup values on top are each function's upvalues, popped */
static inline void lspl_setfuncs (lua_State *L, const luaL_Reg *l, int nup) {
  luaL_checkstack(L, nup, "too many upvalues");
  for (; l->name != NULL; l++) {
    if (l->func == NULL) lua_pushboolean(L, 0);  /* a placeholder */
    else {
      int i;
      for (i = 0; i < nup; i++) lua_pushvalue(L, -nup);
      lua_pushcclosure(L, l->func, nup);
    }
    lua_setfield(L, -(nup + 2), l->name);
  }
  lua_pop(L, nup);
}
#define luaL_setfuncs lspl_setfuncs
#define luaL_newlibtable(L, l) lua_createtable(L, 0, sizeof(l) / sizeof((l)[0]) - 1)
#define luaL_newlib(L, l) (luaL_newlibtable(L, l), luaL_setfuncs(L, l, 0))

static inline void lspl_setmetatable (lua_State *L, const char *tname) {
  luaL_getmetatable(L, tname);
  lua_setmetatable(L, -2);
}
#define luaL_setmetatable lspl_setmetatable

static inline void *lspl_testudata (lua_State *L, int i, const char *tname) {
  void *p = lua_touserdata(L, i);
  int same = 0;
  if (p != NULL && lua_getmetatable(L, i)) {
    luaL_getmetatable(L, tname);
    same = lua_rawequal(L, -1, -2);
    lua_pop(L, 2);
  }
  return same ? p : NULL;
}
#define luaL_testudata lspl_testudata
#endif

/* the registry's slots keyed by a C address */
static inline void lspl_rawgetp (lua_State *L, int t, const void *p) {
  t = lua_absindex(L, t);
  lua_pushlightuserdata(L, (void *)p);
  lua_rawget(L, t);
}
#define lua_rawgetp lspl_rawgetp

static inline void lspl_rawsetp (lua_State *L, int t, const void *p) {
  t = lua_absindex(L, t);
  lua_pushlightuserdata(L, (void *)p);
  lua_insert(L, -2);
  lua_rawset(L, t);
}
#define lua_rawsetp lspl_rawsetp

#endif

#if LUA_VERSION_NUM < 503  /* --------------------------- 5.2 and below */

static inline int lspl_rawgeti (lua_State *L, int t, lua_Integer n) {
  lua_rawgeti(L, t, (int)n);
  return lua_type(L, -1);
}
#define lua_rawgeti lspl_rawgeti

static inline int lspl_getfield (lua_State *L, int t, const char *k) {
  lua_getfield(L, t, k);
  return lua_type(L, -1);
}
#define lua_getfield lspl_getfield

static inline int lspl_isinteger (lua_State *L, int i) {
  double x;
  if (lua_type(L, i) != LUA_TNUMBER) return 0;
  x = (double)lua_tonumber(L, i);
  return x == floor(x) && fabs(x) < 9007199254740992.0;
}
#define lua_isinteger lspl_isinteger

#endif

#if LUA_VERSION_NUM < 504  /* --------------------------- 5.3 and below */

/* the user values of a userdata live in one table, made with it */
static inline void *lspl_newuserdatauv (lua_State *L, size_t size, int nuv) {
  void *p = lua_newuserdata(L, size);
  if (nuv > 0) {
    lua_createtable(L, nuv, 0);
    lua_setuservalue(L, -2);
  }
  return p;
}
#define lua_newuserdatauv lspl_newuserdatauv

static inline int lspl_getiuservalue (lua_State *L, int i, int n) {
  lua_getuservalue(L, i);
  if (!lua_istable(L, -1)) {
    lua_pop(L, 1);
    lua_pushnil(L);
    return LUA_TNONE;
  }
  lua_rawgeti(L, -1, n);
  lua_remove(L, -2);
  return lua_type(L, -1);
}
#define lua_getiuservalue lspl_getiuservalue

static inline int lspl_setiuservalue (lua_State *L, int i, int n) {
  i = lua_absindex(L, i);
  lua_getuservalue(L, i);
  if (!lua_istable(L, -1)) {
    lua_pop(L, 2);
    return 0;
  }
  lua_insert(L, -2);
  lua_rawseti(L, -2, n);
  lua_pop(L, 1);
  return 1;
}
#define lua_setiuservalue lspl_setiuservalue

#endif

#endif
