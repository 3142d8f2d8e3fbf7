/*
** test_lua_host.c -- spline_lua.h, the API of C hosts: the core spline
** behind a Lua object (no copy: the object's own block, followed through
** edits), a Lua object holding a copy of a C spline (it evaluates as the
** original, bit for bit, is a spline like any other, and is the host's to
** forget), and every refusal. Linked against the host library
** (libspline-lua5.4.a), as a host would.
*/
#include <stdio.h>
#include <stdlib.h>

#include "helpers.h"

#include "lua.h"
#include "lauxlib.h"
#include "lualib.h"

#include "spline_lua.h"
#include "spl_block.h"  /* to spoil a baked block's rule */


/* A state with the whole module (its Lua half too) as a global. */
static lua_State *with_module (void) {
  lua_State *L = luaL_newstate();
  assert_non_null(L);
  luaL_openlibs(L);
  luaL_requiref(L, "spline.core", luaopen_spline_core, 0);
  lua_pop(L, 1);
  if (luaL_dostring(L, "package.path = './lua/?.lua;./lua/?/init.lua;' .. "
                       "package.path; spline = require 'spline'") != LUA_OK) {
    print_error("setup: %s\n", lua_tostring(L, -1));
    fail();
  }
  return L;
}


static void run (lua_State *L, const char *code, int nres) {
  if (luaL_loadstring(L, code) != LUA_OK
      || lua_pcall(L, 0, nres, 0) != LUA_OK) {
    print_error("%s\n", lua_tostring(L, -1));
    fail();
  }
}


/* The script's spline, read in C: its own block, evaluated in C as Lua
** evaluates it; after an edit that swaps the block, the new one. */
static void tospline_is_the_objects_block (void **state) {
  lua_State *L = with_module();
  const spl_spline *s, *again;
  double out[2], t;
  int i;
  (void)state;
  run(L, "path = spline.fit({{0,0},{3,1},{4,4},{1,5}}, {param = "
         "function(p, q) return 1 + math.abs(q[1] - p[1]) end}) "
         "return path", 1);
  s = spline_lua_tospline(L, -1);
  assert_non_null(s);
  assert_int_equal(spl_count(s), 4);
  assert_int_equal(spl_dim(s), 2);
  assert_ptr_equal(spline_lua_tospline(L, lua_gettop(L)), s);  /* any index */
  lua_pop(L, 1);
  for (i = 0; i <= 20; i++) {
    double lx, ly;
    t = 5.0 * i / 20.0 - 0.25;
    assert_int_equal(spl_eval(s, t, 0, out, NULL, NULL), SPL_OK);
    lua_getglobal(L, "path");
    lua_getfield(L, -1, "eval");
    lua_insert(L, -2);
    lua_pushnumber(L, t);
    lua_call(L, 2, 2);
    lx = lua_tonumber(L, -2);
    ly = lua_tonumber(L, -1);
    lua_pop(L, 2);
    assert_memory_equal(&lx, &out[0], sizeof lx);
    assert_memory_equal(&ly, &out[1], sizeof ly);
  }
  /* an insert gives the object a new block: taken again, it has 5 points */
  run(L, "path:insert(2, {1, 0})", 0);
  lua_getglobal(L, "path");
  again = spline_lua_tospline(L, -1);
  lua_pop(L, 1);
  assert_non_null(again);
  assert_int_equal(spl_count(again), 5);
  lua_close(L);
}


/* Values that are not splines give NULL, never an error. */
static void tospline_of_anything_else (void **state) {
  lua_State *L = with_module();
  (void)state;
  run(L, "return nil, 1, 'spline', {}, spline.array(3), io.stdout, "
         "setmetatable({}, getmetatable(spline.fit({0, 1})))", 7);
  assert_null(spline_lua_tospline(L, -7));
  assert_null(spline_lua_tospline(L, -6));
  assert_null(spline_lua_tospline(L, -5));
  assert_null(spline_lua_tospline(L, -4));
  assert_null(spline_lua_tospline(L, -3));  /* a spline.array */
  assert_null(spline_lua_tospline(L, -2));  /* another userdata */
  assert_null(spline_lua_tospline(L, -1));  /* a table in a spline's clothes */
  assert_null(spline_lua_tospline(L, 20));  /* no value at all */
  lua_close(L);
}


/* A C spline handed to Lua: a copy that evaluates the same bits, shows
** its recipe, edits like any spline, and outlives the original. */
static void pushspline_is_a_copy (void **state) {
  static const double p[] = {0, 0, 1, 2, 3, 3, 4, 1, 6, 0};
  spl_fit_opts o = spl_fit_opts_default();
  lua_State *L = with_module();
  spl_spline *s;
  const spl_spline *copy;
  double out[2];
  int i;
  (void)state;
  o.rule = SPL_RULE_KB;
  o.continuity = 0.4;
  o.param = SPL_PARAM_CENTRIPETAL;
  o.extrapolate = SPL_EXTRAP_LINEAR;
  s = fit_ok(p, 5, 2, &o);
  spline_lua_pushspline(L, s);
  lua_setglobal(L, "rail");
  lua_getglobal(L, "rail");
  copy = spline_lua_tospline(L, -1);
  lua_pop(L, 1);
  assert_non_null(copy);
  assert_true(copy != s);  /* its own block */
  for (i = 0; i <= 30; i++) {
    const double t = -1.0 + 12.0 * i / 30.0;
    double c[2];
    assert_int_equal(spl_eval(s, t, 0, out, NULL, NULL), SPL_OK);
    assert_int_equal(spl_eval(copy, t, 0, c, NULL, NULL), SPL_OK);
    assert_memory_equal(c, out, sizeof out);
  }
  spl_free(s);  /* the object keeps its copy */
  run(L, "assert(tostring(rail) == 'spline: n=5, d=2, param=centripetal, "
         "ends=natural/natural, tangents=kb, extrapolate=linear', "
         "tostring(rail))\n"
         "rail:insert(2, {0.5, 1}) assert(#rail == 6)\n"
         "local x = rail:eval(1.5) assert(x == x)\n"
         "assert(rail:recipe().continuity == 0.4)", 0);
  lua_close(L);
}


/* Before anything loaded the module: pushspline loads spline.core, and
** the object has the C methods. */
static void pushspline_loads_the_module (void **state) {
  static const double p[] = {0, 1, 0, 2};
  lua_State *L = luaL_newstate();
  spl_spline *s = fit_ok(p, 4, 1, NULL);
  double v;
  (void)state;
  luaL_openlibs(L);
  spline_lua_pushspline(L, s);
  lua_getfield(L, -1, "eval");
  lua_insert(L, -2);
  lua_pushnumber(L, 1.5);
  lua_call(L, 2, 1);
  assert_int_equal(spl_eval(s, 1.5, 0, &v, NULL, NULL), SPL_OK);
  assert_true(lua_tonumber(L, -1) == v);
  spl_free(s);
  lua_close(L);
}


/* pushspline(L, s) in a protected call, for the refusals. */
static int push_it (lua_State *L) {
  spline_lua_pushspline(L, (const spl_spline *)lua_touserdata(L, 1));
  return 1;
}

static const char *refusal (lua_State *L, const spl_spline *s) {
  lua_pushcfunction(L, push_it);
  lua_pushlightuserdata(L, (void *)s);
  if (lua_pcall(L, 1, 1, 0) == LUA_OK) return "(no error)";
  return lua_tostring(L, -1);
}


static void pushspline_refuses_what_is_not_a_spline (void **state) {
  static const double p[] = {0, 1, 0, 2};
  lua_State *L = with_module();
  spl_spline *s = fit_ok(p, 4, 1, NULL), *u, *a;
  double mem[64], baked[64];
  const char *msg;
  (void)state;
  msg = refusal(L, NULL);
  assert_non_null(strstr(msg, "spline_lua_pushspline: spline is NULL"));
  assert_int_equal(spl_place(mem, sizeof mem, 4, 1, &u, NULL), SPL_OK);
  msg = refusal(L, u);
  assert_non_null(strstr(msg, "has not been solved"));
  /* a baked block whose rule is unknown: spl_attach takes it (the rule is
  ** read only by edits), the host API does not */
  assert_int_equal(spl_copy(s, baked, sizeof baked, &a, NULL), SPL_OK);
  ((spl_spline *)baked)->rule = (spl_rule)99;  /* spl_block.h's header */
  assert_int_equal(spl_attach(baked, sizeof baked, &a, NULL), SPL_OK);
  msg = refusal(L, a);
  assert_non_null(strstr(msg, "unknown tangent rule 99"));
  spl_free(s);
  lua_close(L);
}


int main (void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(tospline_is_the_objects_block),
    cmocka_unit_test(tospline_of_anything_else),
    cmocka_unit_test(pushspline_is_a_copy),
    cmocka_unit_test(pushspline_loads_the_module),
    cmocka_unit_test(pushspline_refuses_what_is_not_a_spline),
  };
  return cmocka_run_group_tests_name("lua_host", tests, NULL, NULL);
}
