/*
** host.c -- how a game engine embeds the spline module. Lua and the module
** are linked in statically; luaL_requiref preloads spline.core, so nothing
** is searched for on disk but the module's Lua half and the level script.
** The script builds a path with its own parameterisation and end
** condition; the engine moves an object along it in a fixed-timestep loop
** driven by uneven frame times.
**
**   make embed       (builds build/embed_host and runs it)
*/
#include <stdio.h>
#include <stdlib.h>

#include "lua.h"
#include "lauxlib.h"
#include "lualib.h"

int luaopen_spline_core (lua_State *L);

#define TICK (1.0 / 60.0)  /* the simulation's fixed step, seconds */


static int fail (lua_State *L, const char *what) {
  fprintf(stderr, "embed: %s: %s\n", what, lua_tostring(L, -1));
  lua_close(L);
  return 1;
}


int main (int argc, char **argv) {
  const char *script = argc > 1 ? argv[1] : "examples/embed/level.lua";
  const char *luadir = argc > 2 ? argv[2] : "lua";
  /* uneven frame times, as a real renderer has them */
  static const double frames[] = {1.0 / 30, 1.0 / 144, 1.0 / 60, 1.0 / 90,
                                  1.0 / 45};
  double clock = 0.0, pending = 0.0, distance = 0.0, speed, length;
  long ticks = 0, frame;
  lua_State *L = luaL_newstate();
  if (L == NULL) return 1;
  luaL_openlibs(L);
  luaL_requiref(L, "spline.core", luaopen_spline_core, 0);  /* preloaded */
  lua_pop(L, 1);
  lua_pushfstring(L, "%s/?.lua;%s/?/init.lua", luadir, luadir);
  lua_setglobal(L, "SPLINE_LUA_PATH");
  if (luaL_dostring(L, "package.path = SPLINE_LUA_PATH") != LUA_OK)
    return fail(L, "setup");
  /* the level script returns {position = f(distance), length =, speed =} */
  if (luaL_dofile(L, script) != LUA_OK) return fail(L, script);
  if (!lua_istable(L, -1)) { lua_pushliteral(L, "no table"); return fail(L, script); }
  lua_getfield(L, -1, "speed");
  lua_getfield(L, -2, "length");
  speed = lua_tonumber(L, -2);
  length = lua_tonumber(L, -1);
  lua_pop(L, 2);
  lua_getfield(L, -1, "position");  /* kept on the stack: called each tick */
  printf("embed: path of length %.3f, moving at %.2f units/s\n", length, speed);
  for (frame = 0; distance < length; frame++) {
    const double dt = frames[frame % 5];
    clock += dt;
    pending += dt;
    while (pending >= TICK && distance < length) {  /* fixed steps */
      double x, y, heading;
      pending -= TICK;
      distance += speed * TICK;
      if (distance > length) distance = length;
      lua_pushvalue(L, -1);
      lua_pushnumber(L, distance);
      if (lua_pcall(L, 1, 3, 0) != LUA_OK) return fail(L, "position");
      x = lua_tonumber(L, -3);
      y = lua_tonumber(L, -2);
      heading = lua_tonumber(L, -1);
      lua_pop(L, 3);
      if (++ticks % 120 == 0 || distance >= length)
        printf("embed: tick %4ld  t = %6.3f s  at (%7.3f, %7.3f), heading "
               "%7.2f deg\n", ticks, ticks * TICK, x, y, heading);
    }
  }
  printf("embed: %ld fixed ticks over %ld frames (%.3f s of frame time)\n",
         ticks, frame, clock);
  lua_close(L);
  return 0;
}
