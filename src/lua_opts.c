/*
** lua_opts.c -- Lua option tables into spl_fit_opts, the messages that say
** which option a core error is about, and the description __tostring
** shows. Temporaries (lengths, knots, end values, tangents) are userdata
** left on the stack until the fit is done.
*/
#include <math.h>
#include <string.h>

#include "lua_spline_int.h"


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


/* opts.param: a name, an exponent alpha, or n-1 lengths. */
static void read_param (lua_State *L, int o, size_t n, spl_fit_opts *fo) {
  lua_getfield(L, o, "param");
  if (lua_isnil(L, -1)) fo->param = SPL_PARAM_CHORD;
  else if (lua_type(L, -1) == LUA_TSTRING) {
    const int i = lspl_find_name(lua_tostring(L, -1), param_names);
    if (i < 0)
      lspl_argfail(L, 2, "fit", "opts.param: unknown parameterisation '%s'",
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
      lspl_argfail(L, 2, "fit", "opts.param has %d lengths, expected %d",
              (int)lua_rawlen(L, t), (int)n - 1);
    len = lspl_scratch(L, n - 1);
    for (k = 0; k + 1 < n; k++)
      len[k] = lspl_number_at(L, t, (lua_Integer)k + 1, 2, "fit", "opts.param");
    fo->param = SPL_PARAM_LENGTHS;
    fo->lengths = len;
    lua_insert(L, -2);  /* keep the lengths alive below the table */
  }
  else
    lspl_argfail(L, 2, "fit", "opts.param: name, number or array of lengths "
            "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


/* opts.knots: n strictly increasing numbers (the core checks the order). */
static void read_knots (lua_State *L, int o, size_t n, spl_fit_opts *fo) {
  double *k;
  size_t i;
  if (lua_getfield(L, o, "knots") == LUA_TNIL) { lua_pop(L, 1); return; }
  if (!lua_istable(L, -1))
    lspl_argfail(L, 2, "fit", "opts.knots: array of numbers expected, got %s",
            luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != n)
    lspl_argfail(L, 2, "fit", "opts.knots has %d knots, expected %d",
            (int)lua_rawlen(L, -1), (int)n);
  k = lspl_scratch(L, n);
  for (i = 0; i < n; i++)
    k[i] = lspl_number_at(L, -2, (lua_Integer)i + 1, 2, "fit", "opts.knots");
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
    i = lspl_find_name(lua_tostring(L, e), end_names);
    if (i < 0 || i >= 2)
      lspl_argfail(L, 2, "fit", "%s: %s '%s'", what, i < 0 ? "unknown end "
              "condition" : "this closes the curve, use opts.ends =",
              lua_tostring(L, e));
    end->kind = end_kinds[i];
    return;
  }
  if (!lua_istable(L, e))
    lspl_argfail(L, 2, "fit", "%s: name or table expected, got %s", what,
            luaL_typename(L, e));
  for (i = 0; i < 3; i++) {
    if (lua_getfield(L, e, fields[i]) != LUA_TNIL) {
      const char *vname = lua_pushfstring(L, "%s.%s", what, fields[i]);
      lspl_read_point(L, -2, d, val, 2, "fit", vname, 0);
      lua_pop(L, 2);
      end->kind = kinds[i];
      end->value = val;
      if (end->kind == SPL_END_ROW) {
        lua_getfield(L, e, "a");
        lua_getfield(L, e, "b");
        end->a = (double)lua_tonumber(L, -2);
        end->b = (double)lua_tonumber(L, -1);
        if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TNUMBER)
          lspl_argfail(L, 2, "fit", "%s: the row needs numbers a and b (got %s "
                  "and %s)", what, luaL_typename(L, -2),
                  luaL_typename(L, -1));
        lua_pop(L, 2);
      }
      return;
    }
    lua_pop(L, 1);
  }
  lspl_argfail(L, 2, "fit", "%s: expected a field tangent, second or r", what);
}


/* opts.ends: a name for both ends, or {first, last}. */
static void read_ends (lua_State *L, int o, size_t d, spl_fit_opts *fo) {
  double *val;
  int t = lua_getfield(L, o, "ends");
  if (t == LUA_TNIL) { lua_pop(L, 1); return; }
  if (t == LUA_TSTRING) {
    const int i = lspl_find_name(lua_tostring(L, -1), end_names);
    if (i < 0)
      lspl_argfail(L, 2, "fit", "opts.ends: unknown end condition '%s'",
              lua_tostring(L, -1));
    fo->first.kind = fo->last.kind = end_kinds[i];
    lua_pop(L, 1);
    return;
  }
  if (t != LUA_TTABLE)
    lspl_argfail(L, 2, "fit", "opts.ends: name or {first, last} expected, got %s",
            luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != 2)
    lspl_argfail(L, 2, "fit", "opts.ends has %d elements, expected 2 (first, "
            "last)", (int)lua_rawlen(L, -1));
  val = lspl_scratch(L, 2 * d);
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
    lspl_argfail(L, 2, "fit", "%s has %d tangents, expected %d",
            (lua_pushlstring(L, what, strlen(what) - 4),  /* less "[%d]" */
             lua_tostring(L, -1)),
            (int)lua_rawlen(L, t), (int)n);
  v = lspl_scratch(L, n * d);
  lua_insert(L, t);  /* below the table: it stays alive */
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, t + 1, (lua_Integer)i + 1);
    lspl_read_point(L, -1, d, v + i * d, 2, "fit", what, (int)i + 1);
    lua_pop(L, 1);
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
        lspl_argfail(L, 2, "fit", "opts.%s: number expected, got %s", tcb[i],
                luaL_typename(L, -1));
      *dst[i] = (double)lua_tonumber(L, -1);
    }
    lua_pop(L, 1);
  }
  t = lua_getfield(L, o, "tangents");
  if (t == LUA_TSTRING) {
    const int r = lspl_find_name(lua_tostring(L, -1), rule_names);
    if (r < 0)
      lspl_argfail(L, 2, "fit", "opts.tangents: unknown tangent rule '%s'",
              lua_tostring(L, -1));
    fo->rule = (spl_rule)r;
  }
  else if (t == LUA_TTABLE) {  /* the temporaries stay, the tables go */
    fo->rule = SPL_RULE_GIVEN;
    fo->tangents = read_tangents(L, -1, n, d, "opts.tangents[%d]");
    lua_pop(L, 1);
    if (lua_getfield(L, o, "tangents_in") == LUA_TTABLE)
      fo->tangents_in = read_tangents(L, -1, n, d, "opts.tangents_in[%d]");
    lua_pop(L, 1);
    return;
  }
  else if (t != LUA_TNIL)
    lspl_argfail(L, 2, "fit", "opts.tangents: rule name or array of tangents "
            "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


void lspl_read_opts (lua_State *L, size_t n, size_t d, spl_fit_opts *fo) {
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
    const int i = name ? lspl_find_name(name, extrap_names) : -1;
    if (i < 0)
      lspl_argfail(L, 2, "fit", "opts.extrapolate: unknown mode '%s' (cubic, "
              "linear, clamp, nan or error)", luaL_tolstring(L, -1, NULL));
    fo->extrapolate = (spl_extrap)i;
  }
  lua_pop(L, 1);
}

/* }====================================================== */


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
void lspl_set_label (lua_State *L, int obj, const spl_fit_opts *fo) {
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




int lspl_fit_error (lua_State *L, const spl_status *st,
                    const spl_fit_opts *fo) {
  const char *prefix, *msg;
  const int arg = blame(st, fo, &prefix, &msg);
  return lspl_argfail(L, arg, "fit", "%s%s", prefix, msg);
}
