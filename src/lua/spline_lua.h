/*
** spline_lua.h -- the Lua binding of libspline as a library for C hosts
** (pkg-config spline-lua5.4): a host that runs Lua scripts shares splines
** with them. A level script fits a path in Lua; the engine takes the core
** spline behind it and evaluates it in C, per object per frame, with no
** copy and no Lua call (spline.h's spl_eval, spl_eval_many_float, ...).
** The other way, the engine hands Lua a spline it built or baked.
**
**   luaL_requiref(L, "spline.core", luaopen_spline_core, 0);  (preload)
**   lua_pop(L, 1);
**   ... run the script, which keeps its path in a global or a table ...
**   const spl_spline *path = spline_lua_tospline(L, -1);
**
** Lifetime. The pointer spline_lua_tospline returns is the object's own
** block: valid while the object is alive (keep a reference, e.g. with
** luaL_ref) and until Lua code edits it. s:insert, s:remove, s:append and
** the edits of splines with scripted pieces give the object a new block,
** so a host that runs Lua code which may edit the spline takes the
** pointer again after it; in its update loop, with no Lua code running,
** the pointer stays as it is. Evaluation never writes to a spline, so the
** host may evaluate from several threads while Lua is not running.
*/
#ifndef SPLINE_LUA_H
#define SPLINE_LUA_H

#include "spline.h"

#ifdef __cplusplus
extern "C" {  /* lua.h too, as lua.hpp has it */
#endif

#include "lua.h"

/* The module spline.core: luaL_requiref it, or let require find it. The
** Lua half (require "spline") needs the lua/spline files on package.path. */
int luaopen_spline_core (lua_State *L);

/* The core spline behind the Lua spline object at index idx, or NULL if
** the value there is not one. Never raises an error. */
SPL_API const spl_spline *spline_lua_tospline (lua_State *L, int idx);

/* Push a new Lua spline object holding a copy of s (the object owns its
** copy; s stays the caller's). It is a spline like any other, with every
** method once the Lua half is loaded. Loads spline.core into L first if
** it is not there. Raises a Lua error (never returns a half-made object)
** when s is NULL, not solved, or not a valid spline (an unknown rule, say,
** in bytes spl_attach took), or when memory runs out. */
SPL_API void spline_lua_pushspline (lua_State *L, const spl_spline *s);

#ifdef __cplusplus
}
#endif

#endif
