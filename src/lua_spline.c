/*
** lua_spline.c -- the Lua 5.4 binding: module "spline.core".
**
** Thin by design: it turns Lua tables into arrays, calls the core, and
** turns results back into numbers and tables. Scripted parameterisations
** and end conditions are resolved into plain data by lua/spline/init.lua
** before they get here, so no user code ever runs inside a core call.
**
** Memory: a spline object is a small userdata (lspline) whose user value 2
** is the spline block itself, another userdata of spl_size bytes placed
** with spl_place. Both are created before any fallible step and points are
** read straight into the block; every temporary is a userdata too. An edit
** that changes n builds a new block and swaps it in only on success. There
** is no malloc in this file, so an error raised anywhere leaks nothing, and
** there is no __gc.
**
** User values of an lspline: 1 the description (param, ends, rule), 2 the
** block, 3 a Lua function that redoes edits when the fit was scripted (the
** Lua layer's; nil otherwise).
*/
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "lua.h"
#include "lauxlib.h"

#include "spline.h"

#define SPLINE_T "spline"  /* the metatable's name, seen in messages */

typedef struct lspline {
  spl_spline *s;  /* inside the block kept as user value 2 */
} lspline;

#define tolspline(L, i) ((lspline *)luaL_checkudata(L, i, SPLINE_T))
#define tospline(L, i) (tolspline(L, i)->s)


/*
** {======================================================
** Errors
** =======================================================
*/

/* "bad argument #arg to 'fname' (message)", with the same shape for every
** table element and option, so that a message names argument and index. */
static int argfail (lua_State *L, int arg, const char *fname,
                    const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  lua_pushfstring(L, "bad argument #%d to '%s' (", arg, fname);
  lua_pushvfstring(L, fmt, ap);
  lua_pushliteral(L, ")");
  lua_concat(L, 3);
  va_end(ap);
  return lua_error(L);
}

/* }====================================================== */


/*
** {======================================================
** Reading numbers and points from tables
** =======================================================
*/

/* t[i] as a number, or an error naming what[i]. Leaves the stack as is. */
static double number_at (lua_State *L, int t, lua_Integer i, int arg,
                         const char *fname, const char *what) {
  double v;
  lua_rawgeti(L, t, i);
  v = (double)lua_tonumber(L, -1);
  if (lua_type(L, -1) != LUA_TNUMBER)  /* no string coercion in data */
    argfail(L, arg, fname, "%s[%d]: number expected, got %s", what, (int)i,
            luaL_typename(L, -1));
  lua_pop(L, 1);
  return v;
}


/* The value at index v (a number when d = 1, else a table of d numbers)
** into out[0..d-1]. */
static void read_point (lua_State *L, int v, size_t d, double *out, int arg,
                        const char *fname, const char *what) {
  size_t j;
  v = lua_absindex(L, v);
  if (lua_type(L, v) == LUA_TNUMBER && d == 1) {
    out[0] = (double)lua_tonumber(L, v);
    return;
  }
  if (!lua_istable(L, v))
    argfail(L, arg, fname, "%s: %s expected, got %s", what,
            d == 1 ? "number" : "table of numbers", luaL_typename(L, v));
  if (lua_rawlen(L, v) != d)
    argfail(L, arg, fname, "%s has %d coordinates, expected %d", what,
            (int)lua_rawlen(L, v), (int)d);
  for (j = 0; j < d; j++) {
    lua_rawgeti(L, v, (lua_Integer)j + 1);
    out[j] = (double)lua_tonumber(L, -1);
    if (lua_type(L, -1) != LUA_TNUMBER)
      argfail(L, arg, fname, "%s, coordinate %d: number expected, got %s",
              what, (int)j + 1, luaL_typename(L, -1));
    lua_pop(L, 1);
  }
}


/* The dimension of the points in the table at index 1: 1 for numbers. */
static size_t points_dim (lua_State *L, size_t *n) {
  size_t d;
  luaL_checktype(L, 1, LUA_TTABLE);
  *n = lua_rawlen(L, 1);
  if (*n < 2)
    argfail(L, 1, "fit", "need at least 2 points, got %d", (int)*n);
  lua_rawgeti(L, 1, 1);
  if (lua_type(L, -1) == LUA_TNUMBER) d = 1;
  else if (lua_istable(L, -1)) d = lua_rawlen(L, -1);
  else
    return (size_t)argfail(L, 1, "fit", "point 1: number or table of "
                           "numbers expected, got %s", luaL_typename(L, -1));
  if (d < 1)
    argfail(L, 1, "fit", "point 1 has no coordinates");
  lua_pop(L, 1);
  return d;
}


static void push_point (lua_State *L, const double *p, size_t d) {
  size_t j;
  if (d == 1) { lua_pushnumber(L, p[0]); return; }
  lua_createtable(L, (int)d, 0);
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, p[j]);
    lua_rawseti(L, -2, (lua_Integer)j + 1);
  }
}


/* An array of m points of dimension d as a table. */
static void push_points (lua_State *L, const double *p, size_t m, size_t d) {
  size_t i;
  lua_createtable(L, (int)m, 0);
  for (i = 0; i < m; i++) {
    push_point(L, p + i * d, d);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}

/* The n points of the table at index 1 into p[0..n*d-1]. */
static void read_points (lua_State *L, size_t n, size_t d, double *p) {
  size_t i;
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, 1, (lua_Integer)i + 1);
    lua_pushfstring(L, "point %d", (int)i + 1);
    read_point(L, -2, d, p + i * d, 1, "fit", lua_tostring(L, -1));
    lua_pop(L, 2);
  }
}

/* }====================================================== */


/*
** {======================================================
** Options
** =======================================================
*/

static const char *const param_names[] = {"chord", "uniform", "centripetal",
                                          NULL};
static const spl_param param_kinds[] = {SPL_PARAM_CHORD, SPL_PARAM_UNIFORM,
                                        SPL_PARAM_CENTRIPETAL};
static const char *const extrap_names[] = {"cubic", "linear", "clamp",
                                           "nan", "error", NULL};
static const char *const end_names[] = {"natural", "notaknot", "periodic",
                                        "anticyclic", NULL};
static const char *const rule_names[] = {"c2", "catmullrom", "cardinal",
                                         "kb", "akima", "makima", "pchip",
                                         NULL};
static const spl_end_kind end_kinds[] = {SPL_END_NATURAL, SPL_END_NOTAKNOT,
                                         SPL_END_PERIODIC,
                                         SPL_END_ANTICYCLIC};


static int find_name (const char *name, const char *const list[]) {
  int i;
  for (i = 0; list[i]; i++)
    if (strcmp(list[i], name) == 0) return i;
  return -1;
}


/* A temporary array of doubles in a userdata left on the stack. */
static double *scratch (lua_State *L, size_t count) {
  return (double *)lua_newuserdatauv(L, (count ? count : 1) * sizeof(double),
                                     0);
}


/* opts.param: a name, an exponent alpha, or n-1 lengths. */
static void read_param (lua_State *L, int o, size_t n, spl_fit_opts *fo) {
  lua_getfield(L, o, "param");
  if (lua_isnil(L, -1)) fo->param = SPL_PARAM_CHORD;
  else if (lua_type(L, -1) == LUA_TSTRING) {
    const int i = find_name(lua_tostring(L, -1), param_names);
    if (i < 0)
      argfail(L, 2, "fit", "opts.param: unknown parameterisation '%s'",
              lua_tostring(L, -1));
    fo->param = param_kinds[i];
  }
  else if (lua_type(L, -1) == LUA_TNUMBER) {
    fo->param = SPL_PARAM_POWER;
    fo->alpha = (double)lua_tonumber(L, -1);
  }
  else if (lua_istable(L, -1)) {
    const int t = lua_gettop(L);
    double *len;
    size_t k;
    if (lua_rawlen(L, t) != n - 1)
      argfail(L, 2, "fit", "opts.param has %d lengths, expected %d",
              (int)lua_rawlen(L, t), (int)n - 1);
    len = scratch(L, n - 1);
    for (k = 0; k + 1 < n; k++)
      len[k] = number_at(L, t, (lua_Integer)k + 1, 2, "fit", "opts.param");
    fo->param = SPL_PARAM_LENGTHS;
    fo->lengths = len;
    lua_insert(L, -2);  /* keep the lengths alive below the table */
  }
  else
    argfail(L, 2, "fit", "opts.param: name, number or array of lengths "
            "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


/* opts.knots: n strictly increasing numbers (the core checks the order). */
static void read_knots (lua_State *L, int o, size_t n, spl_fit_opts *fo) {
  double *k;
  size_t i;
  if (lua_getfield(L, o, "knots") == LUA_TNIL) { lua_pop(L, 1); return; }
  if (!lua_istable(L, -1))
    argfail(L, 2, "fit", "opts.knots: array of numbers expected, got %s",
            luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != n)
    argfail(L, 2, "fit", "opts.knots has %d knots, expected %d",
            (int)lua_rawlen(L, -1), (int)n);
  k = scratch(L, n);
  for (i = 0; i < n; i++)
    k[i] = number_at(L, -2, (lua_Integer)i + 1, 2, "fit", "opts.knots");
  fo->param = SPL_PARAM_KNOTS;
  fo->knots = k;
  lua_insert(L, -2);
  lua_pop(L, 1);
}


/* One end: "natural", "notaknot", {tangent = v}, {second = v}, or
** {a = , b = , r = } for the row a P'_end + b P'_neighbour = r. The value
** goes to val (d doubles). */
static void read_end (lua_State *L, int e, size_t d, spl_end *end,
                      double *val, const char *what) {
  static const char *const fields[] = {"tangent", "second", "r"};
  static const spl_end_kind kinds[] = {SPL_END_CLAMPED, SPL_END_SECOND,
                                       SPL_END_ROW};
  int i;
  e = lua_absindex(L, e);
  if (lua_type(L, e) == LUA_TSTRING) {
    i = find_name(lua_tostring(L, e), end_names);
    if (i < 0 || i >= 2)
      argfail(L, 2, "fit", "%s: %s '%s'", what, i < 0 ? "unknown end "
              "condition" : "this closes the curve, use opts.ends =",
              lua_tostring(L, e));
    end->kind = end_kinds[i];
    return;
  }
  if (!lua_istable(L, e))
    argfail(L, 2, "fit", "%s: name or table expected, got %s", what,
            luaL_typename(L, e));
  for (i = 0; i < 3; i++) {
    if (lua_getfield(L, e, fields[i]) != LUA_TNIL) {
      const char *vname = lua_pushfstring(L, "%s.%s", what, fields[i]);
      read_point(L, -2, d, val, 2, "fit", vname);
      lua_pop(L, 2);
      end->kind = kinds[i];
      end->value = val;
      if (end->kind == SPL_END_ROW) {
        lua_getfield(L, e, "a");
        lua_getfield(L, e, "b");
        end->a = (double)lua_tonumber(L, -2);
        end->b = (double)lua_tonumber(L, -1);
        if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TNUMBER)
          argfail(L, 2, "fit", "%s: the row needs numbers a and b (got %s "
                  "and %s)", what, luaL_typename(L, -2),
                  luaL_typename(L, -1));
        lua_pop(L, 2);
      }
      return;
    }
    lua_pop(L, 1);
  }
  argfail(L, 2, "fit", "%s: expected a field tangent, second or r", what);
}


/* opts.ends: a name for both ends, or {first, last}. */
static void read_ends (lua_State *L, int o, size_t d, spl_fit_opts *fo) {
  double *val;
  int t = lua_getfield(L, o, "ends");
  if (t == LUA_TNIL) { lua_pop(L, 1); return; }
  if (t == LUA_TSTRING) {
    const int i = find_name(lua_tostring(L, -1), end_names);
    if (i < 0)
      argfail(L, 2, "fit", "opts.ends: unknown end condition '%s'",
              lua_tostring(L, -1));
    fo->first.kind = fo->last.kind = end_kinds[i];
    lua_pop(L, 1);
    return;
  }
  if (t != LUA_TTABLE)
    argfail(L, 2, "fit", "opts.ends: name or {first, last} expected, got %s",
            luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != 2)
    argfail(L, 2, "fit", "opts.ends has %d elements, expected 2 (first, "
            "last)", (int)lua_rawlen(L, -1));
  val = scratch(L, 2 * d);
  lua_insert(L, -2);  /* the values live below the ends table */
  lua_rawgeti(L, -1, 1);
  read_end(L, -1, d, &fo->first, val, "opts.ends[1]");
  lua_pop(L, 1);
  lua_rawgeti(L, -1, 2);
  read_end(L, -1, d, &fo->last, val + d, "opts.ends[2]");
  lua_pop(L, 2);
}


/* n tangents (an array of points) at t into a temporary array. */
static const double *read_tangents (lua_State *L, int t, size_t n, size_t d,
                                    const char *what) {
  double *v;
  size_t i;
  t = lua_absindex(L, t);
  if (lua_rawlen(L, t) != n)
    argfail(L, 2, "fit", "%s has %d tangents, expected %d", what,
            (int)lua_rawlen(L, t), (int)n);
  v = scratch(L, n * d);
  lua_insert(L, t);  /* below the table: it stays alive */
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, t + 1, (lua_Integer)i + 1);
    lua_pushfstring(L, "%s[%d]", what, (int)i + 1);
    read_point(L, -2, d, v + i * d, 2, "fit", lua_tostring(L, -1));
    lua_pop(L, 2);
  }
  return v;
}


/* opts.tangents: a rule's name, or n tangents (opts.tangents_in: the
** arriving ones, if they differ); opts.tension, continuity, bias. */
static void read_rule (lua_State *L, int o, size_t n, size_t d,
                       spl_fit_opts *fo) {
  static const char *const tcb[] = {"tension", "continuity", "bias"};
  double *dst[3];
  int t, i;
  dst[0] = &fo->tension;
  dst[1] = &fo->continuity;
  dst[2] = &fo->bias;
  for (i = 0; i < 3; i++) {
    if (lua_getfield(L, o, tcb[i]) != LUA_TNIL) {
      if (lua_type(L, -1) != LUA_TNUMBER)
        argfail(L, 2, "fit", "opts.%s: number expected, got %s", tcb[i],
                luaL_typename(L, -1));
      *dst[i] = (double)lua_tonumber(L, -1);
    }
    lua_pop(L, 1);
  }
  t = lua_getfield(L, o, "tangents");
  if (t == LUA_TSTRING) {
    const int r = find_name(lua_tostring(L, -1), rule_names);
    if (r < 0)
      argfail(L, 2, "fit", "opts.tangents: unknown tangent rule '%s'",
              lua_tostring(L, -1));
    fo->rule = (spl_rule)r;
  }
  else if (t == LUA_TTABLE) {  /* the temporaries stay, the tables go */
    fo->rule = SPL_RULE_GIVEN;
    fo->tangents = read_tangents(L, -1, n, d, "opts.tangents");
    lua_pop(L, 1);
    if (lua_getfield(L, o, "tangents_in") == LUA_TTABLE)
      fo->tangents_in = read_tangents(L, -1, n, d, "opts.tangents_in");
    lua_pop(L, 1);
    return;
  }
  else if (t != LUA_TNIL)
    argfail(L, 2, "fit", "opts.tangents: rule name or array of tangents "
            "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


static void read_opts (lua_State *L, size_t n, size_t d, spl_fit_opts *fo) {
  *fo = spl_fit_opts_default();
  if (lua_isnoneornil(L, 2)) return;
  luaL_checktype(L, 2, LUA_TTABLE);
  read_param(L, 2, n, fo);
  read_knots(L, 2, n, fo);
  read_ends(L, 2, d, fo);
  read_rule(L, 2, n, d, fo);
  lua_getfield(L, 2, "extrapolate");
  if (!lua_isnil(L, -1)) {
    const char *name = lua_tostring(L, -1);
    const int i = name ? find_name(name, extrap_names) : -1;
    if (i < 0)
      argfail(L, 2, "fit", "opts.extrapolate: unknown mode '%s' (cubic, "
              "linear, clamp, nan or error)", luaL_tolstring(L, -1, NULL));
    fo->extrapolate = (spl_extrap)i;
  }
  lua_pop(L, 1);
}

/* }====================================================== */


/*
** {======================================================
** Module functions
** =======================================================
*/

/* Which argument a core error is about, and the message as Lua users
** should read it (the core's "first end: ..." is opts.ends[1] here). */
static int blame (const spl_status *st, const spl_fit_opts *fo,
                  const char **prefix, const char **msg) {
  static const char *const sides[2][2] = {{"first end: ", "opts.ends[1]: "},
                                          {"last end: ", "opts.ends[2]: "}};
  int i;
  *prefix = "";
  *msg = st->message;
  for (i = 0; i < 2; i++)
    if (strncmp(st->message, sides[i][0], strlen(sides[i][0])) == 0) {
      *prefix = sides[i][1];
      *msg = st->message + strlen(sides[i][0]);
      return 2;
    }
  if (st->code == SPL_EKNOTS
      || (fo->param == SPL_PARAM_KNOTS && strncmp(st->message, "knot", 4) == 0))
    *prefix = "opts.knots: ";
  else if (fo->param == SPL_PARAM_LENGTHS && st->code == SPL_EZEROLEN)
    *prefix = "opts.param: ";
  else if (strncmp(st->message, "alpha", 5) == 0)
    *prefix = "opts.param: ";
  else if (strncmp(st->message, "tension", 7) == 0
           || strncmp(st->message, "continuity", 10) == 0
           || strncmp(st->message, "bias", 4) == 0)
    *prefix = "opts.";
  else if (strncmp(st->message, "given tangent", 13) == 0
           || strncmp(st->message, "arriving tangent", 16) == 0)
    *prefix = "opts.tangents: ";
  else if (st->code == SPL_ESINGULAR || st->code == SPL_EPERIODIC
           || strstr(st->message, " ends ") != NULL)
    *prefix = "opts.ends: ";
  else
    return 1;
  return 2;
}


static const char *end_label (spl_end_kind k) {
  switch (k) {
    case SPL_END_CLAMPED: return "tangent";
    case SPL_END_SECOND: return "second";
    case SPL_END_NOTAKNOT: return "notaknot";
    case SPL_END_ROW: return "row";
    case SPL_END_PERIODIC: return "periodic";
    case SPL_END_ANTICYCLIC: return "anticyclic";
    default: return "natural";
  }
}


static const char *param_label (lua_State *L, const spl_fit_opts *fo) {
  switch (fo->param) {
    case SPL_PARAM_UNIFORM: return "uniform";
    case SPL_PARAM_CENTRIPETAL: return "centripetal";
    case SPL_PARAM_POWER: return lua_pushfstring(L, "%f", fo->alpha);
    case SPL_PARAM_LENGTHS: return "lengths";
    case SPL_PARAM_KNOTS: return "knots";
    default: return "chord";
  }
}


/* The description __tostring shows after n and d, kept as user value 1.
** The Lua layer may name scripted pieces (opts._names = {param, first,
** last, tangents}), which the core only sees as data. */
static void set_label (lua_State *L, int obj, const spl_fit_opts *fo) {
  const char *names[4] = {NULL, NULL, NULL, NULL};
  luaL_Buffer b;
  int i;
  if (!lua_isnoneornil(L, 2) && lua_getfield(L, 2, "_names") == LUA_TTABLE) {
    for (i = 0; i < 4; i++) {
      lua_rawgeti(L, -1 - i, i + 1);
      names[i] = lua_tostring(L, -1);
    }
  }
  if (names[0] == NULL) names[0] = param_label(L, fo);
  if (names[1] == NULL) names[1] = end_label(fo->first.kind);
  if (names[2] == NULL) names[2] = end_label(fo->last.kind);
  if (names[3] == NULL)
    names[3] = fo->rule == SPL_RULE_GIVEN ? "given" : rule_names[fo->rule];
  luaL_buffinit(L, &b);
  lua_pushfstring(L, "param=%s, ends=%s", names[0], names[1]);
  luaL_addvalue(&b);
  if (fo->first.kind != SPL_END_PERIODIC
      && fo->first.kind != SPL_END_ANTICYCLIC) {
    lua_pushfstring(L, "/%s", names[2]);
    luaL_addvalue(&b);
  }
  if (fo->rule != SPL_RULE_C2) {
    lua_pushfstring(L, ", tangents=%s", names[3]);
    luaL_addvalue(&b);
  }
  if (fo->extrapolate != SPL_EXTRAP_CUBIC) {
    lua_pushfstring(L, ", extrapolate=%s", extrap_names[fo->extrapolate]);
    luaL_addvalue(&b);
  }
  luaL_pushresult(&b);
  lua_setiuservalue(L, obj, 1);
}


/* A new spline object with an empty block for n points of dimension d,
** left on the stack; returns the block's spline. */
static spl_spline *new_spline (lua_State *L, size_t n, size_t d) {
  const size_t bytes = spl_size(n, d);
  lspline *ls;
  spl_spline *s;
  void *mem;
  if (bytes == 0) argfail(L, 1, "fit", "too many points");
  ls = (lspline *)lua_newuserdatauv(L, sizeof *ls, 3);  /* the object first */
  ls->s = NULL;
  mem = lua_newuserdatauv(L, bytes, 0);
  spl_place(mem, bytes, n, d, &s, NULL);  /* cannot fail: size and alignment */
  lua_setiuservalue(L, -2, 2);
  ls->s = s;
  return s;
}


/* core.fit(points [, opts]) -> spline */
static int l_fit (lua_State *L) {
  spl_fit_opts fo;
  spl_status st;
  spl_spline *s;
  size_t n, d;
  int obj;
  d = points_dim(L, &n);
  s = new_spline(L, n, d);
  obj = lua_gettop(L);
  read_points(L, n, d, spl_points_buffer(s));
  read_opts(L, n, d, &fo);  /* its temporaries stay on the stack */
  if (spl_solve(s, &fo, &st) != SPL_OK) {
    const char *prefix, *msg;
    const int arg = blame(&st, &fo, &prefix, &msg);
    return argfail(L, arg, "fit", "%s%s", prefix, msg);
  }
  set_label(L, obj, &fo);
  lua_settop(L, obj);
  luaL_setmetatable(L, SPLINE_T);
  return 1;
}


/* core.knots(points [, opts]) -> the knots a fit would use. For scripted
** end conditions, which are given the segment lengths. */
static int l_knots_for (lua_State *L) {
  spl_fit_opts fo;
  spl_status st;
  size_t n, d, i;
  double *p, *k;
  d = points_dim(L, &n);
  p = scratch(L, n * d);
  k = scratch(L, n);
  read_points(L, n, d, p);
  read_opts(L, n, d, &fo);
  if (spl_knots_for(p, n, d, &fo, k, &st) != SPL_OK) {
    const char *prefix, *msg;
    const int arg = blame(&st, &fo, &prefix, &msg);
    return argfail(L, arg, "fit", "%s%s", prefix, msg);
  }
  lua_createtable(L, (int)n, 0);
  for (i = 0; i < n; i++) {
    lua_pushnumber(L, k[i]);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  return 1;
}


/* spline.blend(u [, h [, order]]) -> F1, F2, F3, F4 */
static int l_blend (lua_State *L) {
  const double u = (double)luaL_checknumber(L, 1);
  const double h = (double)luaL_optnumber(L, 2, 1.0);
  const lua_Integer order = luaL_optinteger(L, 3, 0);
  double F[4];
  int i;
  luaL_argcheck(L, isfinite(u), 1, "u is not finite");
  if (!(h > 0.0) || !isfinite(h))
    return argfail(L, 2, "blend", "h must be a positive finite number, got "
                   "%f", h);
  if (order < 0 || order > 3)
    return argfail(L, 3, "blend", "order must be 0..3, got %d", (int)order);
  spl_blend(u, h, (int)order, F);
  for (i = 0; i < 4; i++) lua_pushnumber(L, F[i]);
  return 4;
}

/* }====================================================== */


/*
** {======================================================
** Spline methods
** =======================================================
*/

/* The values of s at t (number) or at every t of an array, for order 0..3.
** Shared by eval (order 0) and deriv. */
static int eval_at (lua_State *L, const spl_spline *s, int order,
                    const char *fname) {
  const size_t d = spl_dim(s);
  spl_status st;
  if (lua_type(L, 2) == LUA_TTABLE) {
    const size_t m = lua_rawlen(L, 2);
    double *out = scratch(L, d);
    spl_cursor cur = SPL_CURSOR_INIT;
    size_t i;
    lua_createtable(L, (int)m, 0);
    for (i = 0; i < m; i++) {
      const double t = number_at(L, 2, (lua_Integer)i + 1, 1, fname, "ts");
      if (spl_eval(s, t, order, out, &cur, &st) != SPL_OK)
        return argfail(L, 1, fname, "ts[%d]: %s", (int)i + 1, st.message);
      push_point(L, out, d);
      lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
  }
  else {
    const double t = (double)luaL_checknumber(L, 2);
    size_t j;
    luaL_checkstack(L, (int)d + 2, "too many coordinates");
    if (d <= 16) {  /* the common case: no temporary at all */
      double out[16];
      if (spl_eval(s, t, order, out, NULL, &st) != SPL_OK)
        return argfail(L, 1, fname, "%s", st.message);
      for (j = 0; j < d; j++) lua_pushnumber(L, out[j]);
    }
    else {
      double *out = scratch(L, d);
      if (spl_eval(s, t, order, out, NULL, &st) != SPL_OK)
        return argfail(L, 1, fname, "%s", st.message);
      for (j = 0; j < d; j++) lua_pushnumber(L, out[j]);
    }
    return (int)d;
  }
}


/* s:eval(t) -> d numbers; s:eval(ts) -> array of points */
static int m_eval (lua_State *L) {
  return eval_at(L, tospline(L, 1), 0, "eval");
}


/* s:deriv(t [, order]) -> d numbers (order 1..3, default 1) */
static int m_deriv (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const lua_Integer order = luaL_optinteger(L, 3, 1);
  if (order < 1 || order > 3)
    return argfail(L, 2, "deriv", "order must be 1, 2 or 3, got %d",
                   (int)order);
  lua_settop(L, 2);
  return eval_at(L, s, (int)order, "deriv");
}


static int m_domain (lua_State *L) {
  double t0, t1;
  spl_domain(tospline(L, 1), &t0, &t1);
  lua_pushnumber(L, t0);
  lua_pushnumber(L, t1);
  return 2;
}


static int m_knots (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  push_points(L, spl_knots(s), spl_count(s), 1);
  return 1;
}


static int m_points (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  push_points(L, spl_points(s), spl_count(s), spl_dim(s));
  return 1;
}


/* s:tangents() -> leaving tangents [, arriving ones where they differ] */
static int m_tangents (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const size_t n = spl_count(s), d = spl_dim(s);
  push_points(L, spl_tangents_out(s), n, d);
  if (memcmp(spl_tangents_out(s), spl_tangents_in(s),
             n * d * sizeof(double)) == 0)
    return 1;
  push_points(L, spl_tangents_in(s), n, d);
  return 2;
}


/* s:coefficients(k) -> B1, B2, B3, B4 of segment k, in tau = t - T_k */
static int m_coefficients (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const lua_Integer k = luaL_checkinteger(L, 2);
  const size_t d = spl_dim(s);
  const double *B;
  int i;
  if (k < 1 || (size_t)k >= spl_count(s))
    return argfail(L, 1, "coefficients", "segment %d out of range 1..%d",
                   (int)k, (int)spl_count(s) - 1);
  B = spl_coeffs(s, (size_t)k - 1);
  for (i = 0; i < 4; i++) push_point(L, B + (size_t)i * d, d);
  return 4;
}


/* s:segment(t) -> k, tau: the segment evaluation at t uses (1-based). */
static int m_segment (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  const double t = (double)luaL_checknumber(L, 2);
  spl_status st;
  size_t k;
  double tau;
  if (spl_locate(s, t, &k, &tau, NULL, &st) != SPL_OK)
    return argfail(L, 1, "segment", "%s", st.message);
  lua_pushinteger(L, (lua_Integer)k + 1);
  lua_pushnumber(L, tau);
  return 2;
}


/*
** {======================================================
** Edits: s:set(k, p), s:insert(k, p [, extra]), s:remove(k),
** s:append(p [, extra]), each returning s. extra = {knot = t,
** tangent = v} where the spline uses the user's knots or tangents.
** =======================================================
*/

/* The 1-based range of k for an edit: open curves insert at 1..n+1 and
** remove 1..n; a closed one keeps its closing point. */
static void edit_range (const spl_spline *s, const char *op, lua_Integer *lo,
                        lua_Integer *hi) {
  const lua_Integer n = (lua_Integer)spl_count(s);
  const int closed = spl_end_of(s, 0) == SPL_END_PERIODIC;
  if (op[0] == 's') { *lo = 1; *hi = n; }
  else if (op[0] == 'i') { *lo = closed ? 2 : 1; *hi = closed ? n : n + 1; }
  else { *lo = closed ? 2 : 1; *hi = closed ? n - 1 : n; }
}


static lua_Integer check_position (lua_State *L, int arg, const char *op,
                                   const spl_spline *s) {
  lua_Integer k, lo, hi;
  if (!lua_isinteger(L, arg))
    argfail(L, arg - 1, op, "integer expected, got %s",
            lua_type(L, arg) == LUA_TNUMBER ? "non-integer number"
                                            : luaL_typename(L, arg));
  k = lua_tointeger(L, arg);
  edit_range(s, op, &lo, &hi);
  if (k < lo || k > hi)
    argfail(L, arg - 1, op, "position %d out of range %d..%d", (int)k,
            (int)lo, (int)hi);
  return k;
}


/* If the fit was scripted, the Lua layer redoes the edit as a fresh fit:
** reedit(s, op, k, p, extra). Returns 1 when it did. */
static int scripted_edit (lua_State *L, const char *op, lua_Integer k,
                          int p, int extra) {
  if (lua_getiuservalue(L, 1, 3) != LUA_TFUNCTION) {
    lua_pop(L, 1);
    return 0;
  }
  lua_pushvalue(L, 1);
  lua_pushstring(L, op);
  lua_pushinteger(L, k);
  if (p) lua_pushvalue(L, p); else lua_pushnil(L);
  if (extra) lua_pushvalue(L, extra); else lua_pushnil(L);
  lua_call(L, 5, 0);
  lua_settop(L, 1);
  return 1;
}


/* extra.knot and extra.tangent of an insert (NaN and NULL when absent). */
static void read_extra (lua_State *L, int extra, const char *op, size_t d,
                        double *knot, const double **tangent) {
  *knot = NAN;
  *tangent = NULL;
  if (lua_isnoneornil(L, extra)) return;
  if (!lua_istable(L, extra))
    argfail(L, extra - 1, op, "table {knot = t, tangent = v} expected, got "
            "%s", luaL_typename(L, extra));
  if (lua_getfield(L, extra, "knot") != LUA_TNIL) {
    if (lua_type(L, -1) != LUA_TNUMBER)
      argfail(L, extra - 1, op, "knot: number expected, got %s",
              luaL_typename(L, -1));
    *knot = (double)lua_tonumber(L, -1);
  }
  lua_pop(L, 1);
  if (lua_getfield(L, extra, "tangent") != LUA_TNIL) {
    double *v = scratch(L, d);
    lua_insert(L, -2);
    read_point(L, -1, d, v, extra - 1, op, "tangent");
    *tangent = v;
  }
  lua_pop(L, 1);
}


/* Swap a new block (at index blk) into the object at index 1. */
static void adopt_block (lua_State *L, int blk, spl_spline *s) {
  lua_pushvalue(L, blk);
  lua_setiuservalue(L, 1, 2);
  tolspline(L, 1)->s = s;
}


static int m_set (lua_State *L) {
  spl_spline *s = tospline(L, 1);
  const lua_Integer k = check_position(L, 2, "set", s);
  double *p;
  spl_status st;
  lua_settop(L, 3);  /* temporaries go above the arguments */
  p = scratch(L, spl_dim(s));
  read_point(L, 3, spl_dim(s), p, 2, "set", "point");
  if (scripted_edit(L, "set", k, 3, 0)) return 1;
  if (spl_set_point(s, (size_t)k - 1, p, &st) != SPL_OK)
    return argfail(L, 2, "set", "%s", st.message);
  lua_settop(L, 1);
  return 1;
}


static int insert_at (lua_State *L, lua_Integer k, int parg,
                      const char *op) {
  spl_spline *s = tospline(L, 1), *out;
  const size_t n = spl_count(s), d = spl_dim(s);
  double *p, knot;
  const double *tangent;
  const size_t bytes = spl_size(n + 1, d);
  spl_status st;
  void *mem;
  int blk;
  lua_settop(L, parg + 1);  /* temporaries go above the arguments */
  p = scratch(L, d);
  read_point(L, parg, d, p, parg - 1, op, "point");
  read_extra(L, parg + 1, op, d, &knot, &tangent);
  if (scripted_edit(L, "insert", k, parg, parg + 1)) return 1;
  if (bytes == 0) return argfail(L, parg - 1, op, "too many points");
  mem = lua_newuserdatauv(L, bytes, 0);
  blk = lua_gettop(L);
  if (spl_insert_into(s, (size_t)k - 1, p, knot, tangent, mem, bytes, &out,
                      &st) != SPL_OK)
    return argfail(L, st.code == SPL_EKNOTS ? parg : parg - 1, op, "%s",
                   st.message);
  adopt_block(L, blk, out);
  lua_settop(L, 1);
  return 1;
}


static int m_insert (lua_State *L) {
  return insert_at(L, check_position(L, 2, "insert", tospline(L, 1)), 3,
                   "insert");
}


static int m_append (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  lua_Integer lo, hi;
  edit_range(s, "insert", &lo, &hi);
  return insert_at(L, hi, 2, "append");
}


static int m_remove (lua_State *L) {
  spl_spline *s = tospline(L, 1), *out;
  const lua_Integer k = check_position(L, 2, "remove", s);
  const size_t bytes = spl_size(spl_count(s) - 1, spl_dim(s));
  spl_status st;
  void *mem;
  int blk;
  lua_settop(L, 2);
  if (scripted_edit(L, "remove", k, 0, 0)) return 1;
  if (bytes == 0)
    return argfail(L, 1, "remove", "a spline needs at least 2 points");
  mem = lua_newuserdatauv(L, bytes, 0);
  blk = lua_gettop(L);
  if (spl_remove_into(s, (size_t)k - 1, mem, bytes, &out, &st) != SPL_OK)
    return argfail(L, 1, "remove", "%s", st.message);
  adopt_block(L, blk, out);
  lua_settop(L, 1);
  return 1;
}


/* core.adopt(s, other): s takes other's block and description (a scripted
** edit's fresh fit), keeping its identity and its reedit function. */
static int l_adopt (lua_State *L) {
  lspline *dst = tolspline(L, 1), *src = tolspline(L, 2);
  lua_getiuservalue(L, 2, 1);
  lua_setiuservalue(L, 1, 1);
  lua_getiuservalue(L, 2, 2);
  lua_setiuservalue(L, 1, 2);
  dst->s = src->s;
  return 0;
}


/* core.set_reedit(s, f): edits of s go to f(s, op, k, p, extra). */
static int l_set_reedit (lua_State *L) {
  tolspline(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_settop(L, 2);
  lua_setiuservalue(L, 1, 3);
  return 0;
}

/* }====================================================== */


static int m_dim (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_dim(tospline(L, 1)));
  return 1;
}


static int m_len (lua_State *L) {
  lua_pushinteger(L, (lua_Integer)spl_count(tospline(L, 1)));
  return 1;
}


static int m_tostring (lua_State *L) {
  const spl_spline *s = tospline(L, 1);
  lua_getiuservalue(L, 1, 1);
  lua_pushfstring(L, "spline: n=%d, d=%d, %s", (int)spl_count(s),
                  (int)spl_dim(s), lua_tostring(L, -1));
  return 1;
}


/* s(t) is s:eval(t) */
static int m_call (lua_State *L) {
  return eval_at(L, tospline(L, 1), 0, "eval");
}

/* }====================================================== */


static const luaL_Reg methods[] = {
  {"eval", m_eval},
  {"deriv", m_deriv},
  {"domain", m_domain},
  {"knots", m_knots},
  {"points", m_points},
  {"tangents", m_tangents},
  {"coefficients", m_coefficients},
  {"segment", m_segment},
  {"dim", m_dim},
  {"set", m_set},
  {"insert", m_insert},
  {"remove", m_remove},
  {"append", m_append},
  {NULL, NULL}
};

static const luaL_Reg metamethods[] = {
  {"__index", NULL},  /* placeholder: the method table */
  {"__len", m_len},
  {"__tostring", m_tostring},
  {"__call", m_call},
  {NULL, NULL}
};

static const luaL_Reg functions[] = {
  {"fit", l_fit},
  {"knots", l_knots_for},
  {"blend", l_blend},
  {"adopt", l_adopt},
  {"set_reedit", l_set_reedit},
  {"methods", NULL},  /* placeholders */
  {"_VERSION", NULL},
  {NULL, NULL}
};


LUAMOD_API int luaopen_spline_core (lua_State *L);

LUAMOD_API int luaopen_spline_core (lua_State *L) {
  luaL_newlib(L, functions);
  luaL_newmetatable(L, SPLINE_T);
  luaL_setfuncs(L, metamethods, 0);
  luaL_newlibtable(L, methods);
  luaL_setfuncs(L, methods, 0);
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, "__index");  /* metatable.__index = methods */
  lua_setfield(L, -3, "methods");  /* core.methods, for the Lua layer */
  lua_pop(L, 1);
  lua_pushliteral(L, "spline " SPL_VERSION);
  lua_setfield(L, -2, "_VERSION");
  return 1;
}
