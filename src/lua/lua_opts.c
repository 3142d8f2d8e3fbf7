/*
** lua_opts.c -- Lua option tables into spl_fit_opts, a core status into
** the message a Lua user reads (built from the status's fields: which
** input, which end), and the description __tostring shows. Names come
** from the core's descriptors (spl_rule_info_of, spl_end_info_of, ...).
** Temporaries (lengths, knots, end values, tangents) are userdata left on
** the stack until the fit is done.
*/
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lua_binding.h"


/* An error about option key (its element index from 1, 0 for the whole
** option): "opts.key<text>" or "opts.key[index]<text>", fmt giving text,
** the value at stack index v (0: none). */
static int opt_fail (lua_State *L, const lspl_who *who, const char *key,
                     int index, int v, const char *fmt, ...) {
  lspl_at at;
  const char *text;
  va_list ap;
  at.value = v != 0 ? lua_absindex(L, v) : 0;  /* before the stack grows */
  at.code = SPL_EARG;
  at.field = key;
  at.item = index > 0 && strcmp(key, "ends") == 0 ? "end" : NULL;
  at.subject = index > 0 ? lua_pushfstring(L, "opts.%s[%d]", key, index)
                         : lua_pushfstring(L, "opts.%s", key);
  at.index = index;
  at.coordinate = 0;
  va_start(ap, fmt);
  text = lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return lspl_fail_at(L, who->opts, who->fname, &at, "%s%s", at.subject,
                      text);
}


/*
** {======================================================
** Options
** =======================================================
*/

/* The value of an enum whose names name() gives, by name; -1 if none. */
static int find_named (const char *name, const char *(*named) (int)) {
  int i;
  const char *v;
  for (i = 0; (v = named(i)) != NULL; i++)
    if (strcmp(v, name) == 0) return i;
  return -1;
}

static const char *param_named (int i) {
  return spl_param_name((spl_param)i);
}

static const char *extrap_named (int i) {
  return spl_extrap_name((spl_extrap)i);
}

static const char *end_named (int i) {
  const spl_end_info *e = spl_end_info_of((spl_end_kind)i);
  return e ? e->name : NULL;
}

static const char *rule_named (int i) {
  const spl_rule_info *r = spl_rule_info_of((spl_rule)i);
  return r ? r->name : NULL;
}


/* A rule that opts.tangents may name: any but the given tangents (which
** are an array). SPL_RULE_GIVEN when name is none of them. */
spl_rule lspl_rule_named (const char *name) {
  const int r = find_named(name, rule_named);
  return r < 0 ? SPL_RULE_GIVEN : (spl_rule)r;
}


/* An end kind a string may name: those that carry no value. */
static int end_by_name (const char *name) {
  const int k = find_named(name, end_named);
  return k >= 0 && spl_end_info_of((spl_end_kind)k)->key == NULL ? k : -1;
}


/* opts.param: a name, an exponent alpha, or n-1 lengths. */
static void read_param (lua_State *L, const lspl_who *who, int o, size_t n,
                        spl_fit_opts *fo) {
  lspl_optfield(L, o, "param");
  if (lua_isnil(L, -1)) fo->param = SPL_PARAM_CHORD;
  else if (lua_type(L, -1) == LUA_TSTRING) {
    /* the parameterisations a name gives whole: not alpha, lengths, knots */
    const int i = find_named(lua_tostring(L, -1), param_named);
    if (i < 0 || i == SPL_PARAM_POWER || i == SPL_PARAM_LENGTHS
        || i == SPL_PARAM_KNOTS)
      opt_fail(L, who, "param", 0, -1, ": unknown parameterisation '%s'",
               lua_tostring(L, -1));
    fo->param = (spl_param)i;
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
      opt_fail(L, who, "param", 0, t, " has %d lengths, expected %d",
               (int)lua_rawlen(L, t), (int)n - 1);
    len = lspl_scratch(L, n - 1);
    for (k = 0; k + 1 < n; k++)
      len[k] = lspl_number_of(L, t, (lua_Integer)k + 1, who->opts,
                              who->fname, "opts.param", "param");
    fo->param = SPL_PARAM_LENGTHS;
    fo->lengths = len;
    lua_insert(L, -2);  /* keep the lengths alive below the table */
  }
  else
    opt_fail(L, who, "param", 0, -1, ": name, number or array of lengths "
             "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


const double *lspl_opt_numbers (lua_State *L, const lspl_who *who, int o,
                                const char *key, size_t n, const char *items,
                                const char *note) {
  char name[48];
  double *v;
  size_t i;
  if (lspl_optfield(L, o, key) == LUA_TNIL) { lua_pop(L, 1); return NULL; }
  snprintf(name, sizeof name, "opts.%s", key);
  if (!lua_istable(L, -1))
    opt_fail(L, who, key, 0, -1, ": array of numbers expected, got %s",
             luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != n)
    opt_fail(L, who, key, 0, -1, " has %d %s, expected %d%s",
             (int)lua_rawlen(L, -1), items, (int)n, note);
  v = lspl_scratch(L, n);
  for (i = 0; i < n; i++)
    v[i] = lspl_number_of(L, -2, (lua_Integer)i + 1, who->opts, who->fname,
                          name, key);
  lua_insert(L, -2);  /* the array below the table, which goes */
  lua_pop(L, 1);
  return v;
}


int lspl_opt_number (lua_State *L, const lspl_who *who, int o,
                     const char *key, double *v) {
  const int t = lspl_optfield(L, o, key);
  if (t != LUA_TNIL && t != LUA_TNUMBER)
    opt_fail(L, who, key, 0, -1, ": number expected, got %s",
             luaL_typename(L, -1));
  if (t != LUA_TNIL) *v = (double)lua_tonumber(L, -1);
  lua_pop(L, 1);
  return t != LUA_TNIL;
}


/* opts.knots: n strictly increasing numbers (the core checks the order). */
static void read_knots (lua_State *L, const lspl_who *who, int o, size_t n,
                        spl_fit_opts *fo) {
  const double *k = lspl_opt_numbers(L, who, o, "knots", n, "knots", "");
  if (k == NULL) return;
  fo->param = SPL_PARAM_KNOTS;
  fo->knots = k;
}


/* One end (side 1 the first, 2 the last): "natural", "notaknot",
** {tangent = v}, {second = v}, or {a = , b = , r = } for the row
** a P'_end + b P'_neighbour = r. The value goes to val (d doubles). */
static void read_end (lua_State *L, const lspl_who *who, int e, size_t d,
                      spl_end *end, double *val, int side) {
  const spl_end_info *info;
  const char *what;
  int i;
  e = lua_absindex(L, e);
  what = lua_pushfstring(L, "opts.ends[%d]", side);
  if (lua_type(L, e) == LUA_TSTRING) {
    i = end_by_name(lua_tostring(L, e));
    if (i < 0 || spl_end_info_of((spl_end_kind)i)->both)
      opt_fail(L, who, "ends", side, e, ": %s '%s'", i < 0 ? "unknown end "
               "condition" : "this closes the curve, use opts.ends =",
               lua_tostring(L, e));
    end->kind = (spl_end_kind)i;
    lua_pop(L, 1);
    return;
  }
  if (!lua_istable(L, e))
    opt_fail(L, who, "ends", side, e, ": name or table expected, got %s",
             luaL_typename(L, e));
  for (i = 0; (info = spl_end_info_of((spl_end_kind)i)) != NULL; i++) {
    if (info->key == NULL) continue;  /* the kinds with a value, by its key */
    if (lspl_rawfield(L, e, info->key) != LUA_TNIL) {
      const char *vname = lua_pushfstring(L, "%s.%s", what, info->key);
      lspl_read_point_of(L, -2, d, val, who->opts, who->fname, vname, 0,
                         "ends");
      lua_pop(L, 2);
      end->kind = (spl_end_kind)i;
      end->value = val;
      {  /* nothing else in the table: {tangent = v, second = w} is a typo */
        const char *keys[4] = {NULL, NULL, NULL, NULL};
        keys[0] = info->key;
        if (end->kind == SPL_END_ROW) keys[1] = "a", keys[2] = "b";
        lspl_check_keys(L, e, keys, who->opts, who->fname,
                        lua_pushfstring(L, "%s: unknown key", what));
        lua_pop(L, 1);
      }
      if (end->kind == SPL_END_ROW) {
        lspl_rawfield(L, e, "a");
        lspl_rawfield(L, e, "b");
        end->a = (double)lua_tonumber(L, -2);
        end->b = (double)lua_tonumber(L, -1);
        if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TNUMBER)
          opt_fail(L, who, "ends", side, 0, ": the row needs numbers a and b "
                   "(got %s and %s)", luaL_typename(L, -2),
                   luaL_typename(L, -1));
        lua_pop(L, 2);
      }
      lua_pop(L, 1);  /* what */
      return;
    }
    lua_pop(L, 1);
  }
  {  /* none of the keys: a misspelt one, or nothing at all */
    static const char *const any[] = {"tangent", "second", "r", "a", "b",
                                      NULL};
    lspl_check_keys(L, e, any, who->opts, who->fname,
                    lua_pushfstring(L, "%s: unknown key", what));
  }
  opt_fail(L, who, "ends", side, e, ": expected a field tangent, second or r");
}


/* opts.ends: a name for both ends, or {first, last}. */
static void read_ends (lua_State *L, const lspl_who *who, int o, size_t d,
                       spl_fit_opts *fo) {
  double *val;
  int t = lspl_optfield(L, o, "ends");
  if (t == LUA_TNIL) { lua_pop(L, 1); return; }
  if (t == LUA_TSTRING) {
    const int i = end_by_name(lua_tostring(L, -1));
    if (i < 0)
      opt_fail(L, who, "ends", 0, -1, ": unknown end condition '%s'",
               lua_tostring(L, -1));
    fo->first.kind = fo->last.kind = (spl_end_kind)i;
    lua_pop(L, 1);
    return;
  }
  if (t != LUA_TTABLE)
    opt_fail(L, who, "ends", 0, -1, ": name or {first, last} expected, got "
             "%s", luaL_typename(L, -1));
  if (lua_rawlen(L, -1) != 2)
    opt_fail(L, who, "ends", 0, -1, " has %d elements, expected 2 (first, "
             "last)", (int)lua_rawlen(L, -1));
  val = lspl_scratch(L, 2 * d);
  lua_insert(L, -2);  /* the values live below the ends table */
  lua_rawgeti(L, -1, 1);
  read_end(L, who, -1, d, &fo->first, val, 1);
  lua_pop(L, 1);
  lua_rawgeti(L, -1, 2);
  read_end(L, who, -1, d, &fo->last, val + d, 2);
  lua_pop(L, 2);
}


/* n tangents (an array of points, opts.key) at t into a temporary
** array. */
static const double *read_tangents (lua_State *L, const lspl_who *who,
                                    int t, size_t n, size_t d,
                                    const char *key) {
  const char *what;
  double *v;
  size_t i;
  t = lua_absindex(L, t);
  if (lua_rawlen(L, t) != n)
    opt_fail(L, who, key, 0, t, " has %d tangents, expected %d",
             (int)lua_rawlen(L, t), (int)n);
  v = lspl_scratch(L, n * d);
  lua_insert(L, t);  /* below the table: it stays alive */
  what = lua_pushfstring(L, "opts.%s[%%d]", key);
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, t + 1, (lua_Integer)i + 1);
    lspl_read_point_of(L, -1, d, v + i * d, who->opts, who->fname, what,
                       (int)i + 1, key);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return v;
}


/* opts.tangents: a rule's name, or n tangents (opts.tangents_in: the
** arriving ones, if they differ); opts.tension, continuity, bias. */
static void read_rule (lua_State *L, const lspl_who *who, int o, size_t n,
                       size_t d, spl_fit_opts *fo) {
  static const char *const tcb[] = {"tension", "continuity", "bias"};
  double *dst[3];
  int t, i;
  dst[0] = &fo->tension;
  dst[1] = &fo->continuity;
  dst[2] = &fo->bias;
  for (i = 0; i < 3; i++) lspl_opt_number(L, who, o, tcb[i], dst[i]);
  t = lspl_optfield(L, o, "tangents");
  if (t == LUA_TSTRING) {
    const spl_rule r = lspl_rule_named(lua_tostring(L, -1));
    if (r == SPL_RULE_GIVEN)
      opt_fail(L, who, "tangents", 0, -1, ": unknown tangent rule '%s'",
               lua_tostring(L, -1));
    fo->rule = r;
  }
  else if (t == LUA_TTABLE) {  /* the temporaries stay, the tables go */
    fo->rule = SPL_RULE_GIVEN;
    fo->tangents = read_tangents(L, who, -1, n, d, "tangents");
    lua_pop(L, 1);
    if (lspl_optfield(L, o, "tangents_in") == LUA_TTABLE)
      fo->tangents_in = read_tangents(L, who, -1, n, d,
                                       "tangents_in");
    lua_pop(L, 1);
    return;
  }
  else if (t != LUA_TNIL)
    opt_fail(L, who, "tangents", 0, -1, ": rule name or array of tangents "
             "expected, got %s", luaL_typename(L, -1));
  lua_pop(L, 1);
}


/* The keys core.fit and core.smooth read: _names, the Lua layer's
** (lspl_set_label), then a user's options, from [1]. */
static const char *const fit_keys[] = {"_names", "param", "knots", "ends",
                                       "extrapolate", "tangents",
                                       "tangents_in", "tension",
                                       "continuity", "bias", NULL};
static const char *const smooth_keys[] = {"_names", "param", "knots", "ends",
                                          "extrapolate", "weights", "lambda",
                                          "residual", "dof", "criterion",
                                          "tie_tolerance", NULL};
const char *const *const lspl_fit_keys = fit_keys;
const char *const *const lspl_smooth_keys = smooth_keys;


void lspl_read_opts (lua_State *L, const lspl_who *who, size_t n, size_t d,
                     spl_fit_opts *fo, const char *const keys[]) {
  *fo = spl_fit_opts_default();
  if (lua_isnoneornil(L, 2)) return;
  if (!lua_istable(L, 2))
    lspl_argfail(L, who->opts, who->fname, "table of options expected, got "
                 "%s", luaL_typename(L, 2));
  lspl_check_keys(L, 2, keys, who->opts, who->fname, "unknown option");
  read_param(L, who, 2, n, fo);
  read_knots(L, who, 2, n, fo);
  read_ends(L, who, 2, d, fo);
  read_rule(L, who, 2, n, d, fo);
  lspl_optfield(L, 2, "extrapolate");
  if (!lua_isnil(L, -1)) {
    const char *name = lua_tostring(L, -1);
    const int i = name ? find_named(name, extrap_named) : -1;
    if (i < 0)
      opt_fail(L, who, "extrapolate", 0, -1, ": unknown mode '%s' (cubic, "
               "linear, clamp, nan or error)", luaL_tolstring(L, -1, NULL));
    fo->extrapolate = (spl_extrap)i;
  }
  lua_pop(L, 1);
}

/* }====================================================== */


/* The option a fit's status is about (its key into *key, NULL for the
** points) and its Lua name, or NULL for the points; *arg the argument it
** belongs to (who's points or options). */
static const char *input_name (lua_State *L, const lspl_who *who,
                               const spl_status *st, const char **key,
                               int *arg) {
  *arg = who->opts;
  switch (st->field) {
    case SPL_FIELD_PARAM: case SPL_FIELD_LENGTHS: *key = "param"; break;
    case SPL_FIELD_KNOTS: *key = "knots"; break;
    case SPL_FIELD_T0: *key = "t0"; break;
    case SPL_FIELD_ENDS:
      *key = "ends";
      if (st->item == SPL_ITEM_END)
        return lua_pushfstring(L, "opts.ends[%d]", (int)st->index + 1);
      break;
    case SPL_FIELD_EXTRAPOLATE: *key = "extrapolate"; break;
    case SPL_FIELD_RULE: case SPL_FIELD_TANGENTS: case SPL_FIELD_TANGENTS_IN:
      *key = "tangents";
      break;
    case SPL_FIELD_TENSION: *key = "tension"; break;
    case SPL_FIELD_CONTINUITY: *key = "continuity"; break;
    case SPL_FIELD_BIAS: *key = "bias"; break;
    case SPL_FIELD_WEIGHTS:
      *key = "weights";
      if (st->item == SPL_ITEM_POINT)
        return lua_pushfstring(L, "opts.weights[%d]", (int)st->index + 1);
      break;
    case SPL_FIELD_LAMBDA: *key = "lambda"; break;
    case SPL_FIELD_RESIDUAL: *key = "residual"; break;
    case SPL_FIELD_DOF: *key = "dof"; break;
    case SPL_FIELD_TIE_TOLERANCE: *key = "tie_tolerance"; break;
    default: *key = "points"; *arg = who->points; return NULL;
  }
  return lua_pushfstring(L, "opts.%s", *key);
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
  if (!lua_isnoneornil(L, 2) && lspl_rawfield(L, 2, "_names") == LUA_TTABLE) {
    for (i = 0; i < 4; i++) {
      lua_rawgeti(L, -1 - i, i + 1);
      names[i] = lua_tostring(L, -1);
    }
  }
  if (names[0] == NULL) names[0] = param_label(L, fo);
  if (names[1] == NULL) names[1] = spl_end_info_of(fo->first.kind)->name;
  if (names[2] == NULL) names[2] = spl_end_info_of(fo->last.kind)->name;
  if (names[3] == NULL) names[3] = spl_rule_info_of(fo->rule)->name;
  luaL_buffinit(L, &b);
  lua_pushfstring(L, "param=%s", names[0]);
  luaL_addvalue(&b);
  if (spl_end_info_of(fo->first.kind)->both)  /* one name for both ends */
    lua_pushfstring(L, ", ends=%s", names[1]);
  else if (!spl_rule_info_of(fo->rule)->own_ends)
    lua_pushfstring(L, ", ends=%s/%s", names[1], names[2]);
  else
    lua_pushliteral(L, "");  /* the rule's own ends: nothing to show */
  luaL_addvalue(&b);
  if (fo->rule != SPL_RULE_C2) {
    lua_pushfstring(L, ", tangents=%s", names[3]);
    luaL_addvalue(&b);
  }
  if (fo->extrapolate != SPL_EXTRAP_CUBIC) {
    lua_pushfstring(L, ", extrapolate=%s", spl_extrap_name(fo->extrapolate));
    luaL_addvalue(&b);
  }
  luaL_pushresult(&b);
  lua_setiuservalue(L, obj, LSPL_UV_LABEL);
}




int lspl_fit_error (lua_State *L, const lspl_who *who,
                    const spl_status *st) {
  int arg;
  const char *key;
  const char *name = input_name(L, who, st, &key, &arg);
  return lspl_status_fail(L, arg, who->fname, st, key, name);
}
