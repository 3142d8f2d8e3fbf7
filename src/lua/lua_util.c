/*
** lua_util.c -- the binding's shared helpers: error values that name the
** argument, the input and the index, and reading and pushing points. No
** malloc: temporaries are userdata.
*/
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lua_binding.h"


/*
** {======================================================
** Errors
** =======================================================
*/

/* The registry keys (their addresses) of the two spline metatables, kept
** there under these as well as under their names: a check of a spline
** then looks up a pointer, where luaL_testudata's lookup by name hashes
** and compares the name (a third of a per-frame call's overhead under
** Lua 5.4). */
const char lspl_spline_mt = 'p', lspl_scripted_mt = 's';


/* The spline object at index i, or NULL: either metatable. The methods
** have both metatables as their upvalues (lua_module.c), which spares
** them even the registry's lookup; a function without upvalues has none
** there, and the registry answers. */
lspline *lspl_testspline (lua_State *L, int i) {
  void *p = lua_touserdata(L, i);
  int same;
  if (p == NULL || !lua_getmetatable(L, i)) return NULL;
  if (lua_rawequal(L, -1, lua_upvalueindex(1))
      || lua_rawequal(L, -1, lua_upvalueindex(2))) {
    lua_pop(L, 1);
    return (lspline *)p;
  }
  lua_rawgetp(L, LUA_REGISTRYINDEX, &lspl_spline_mt);
  same = lua_rawequal(L, -1, -2);
  if (!same) {
    lua_pop(L, 1);
    lua_rawgetp(L, LUA_REGISTRYINDEX, &lspl_scripted_mt);
    same = lua_rawequal(L, -1, -2);
  }
  lua_pop(L, 2);
  return same ? (lspline *)p : NULL;
}


/* The spline object at index i, or lauxlib's error for the wrong type. */
lspline *lspl_checkspline (lua_State *L, int i) {
  lspline *ls = lspl_testspline(L, i);
  if (ls == NULL)
    luaL_argerror(L, i, lua_pushfstring(L, "spline expected, got %s",
                                        luaL_typename(L, i)));
  return ls;
}


/* The spline of the object at index 1, its block pushed on the stack: so
** anchored, the block outlives any edit that Lua code run during this call
** makes (a finalizer in a collection an allocation starts, say), and the
** call reads one consistent spline. */
const spl_spline *lspl_hold (lua_State *L) {
  const lspline *ls = tolspline(L, 1);
  lua_getiuservalue(L, 1, LSPL_UV_BLOCK);
  return ls->s;
}


/* 1 if the running function has a spline object or an array as its first
** argument: a method, whose arguments lauxlib counts after self. */
static int has_self (lua_State *L) {
  return lspl_testspline(L, 1) != NULL
         || luaL_testudata(L, 1, SPLINE_ARRAY_T) != NULL;
}


/* 1 if a method was called as a plain function, s.set(s, k, p): lauxlib
** then counts self among the arguments. A call Lua cannot name (a tail
** call under LuaJIT, a pcall) counts as s:set(k, p), the usual form. */
static int plain_call (lua_State *L) {
  lua_Debug ar;
  if (!has_self(L) || !lua_getstack(L, 0, &ar) || !lua_getinfo(L, "n", &ar))
    return 0;
  return ar.namewhat != NULL && ar.namewhat[0] != '\0'
         && strcmp(ar.namewhat, "method") != 0;
}


/*
** The error value. Every error the binding raises for bad input is a table
** with the metatable SPLINE_ERROR_T: the fields say what is wrong and where
** (code, field, item, index, coordinate, value, subject, message, argument,
** fname, where) and __tostring says it in words, "file:line: bad argument
** #1 to 'fit' (message)": this is the one place those words are made. The
** Lua layer makes its own through core.error (lua/spline/blame.lua).
*/

/* The names of a status's code and item, as the error value gives them. */
static const char *const code_names[] = {
  [SPL_OK] = "ok", [SPL_ENOMEM] = "nomem", [SPL_EARG] = "arg",
  [SPL_ENONFINITE] = "nonfinite", [SPL_EZEROLEN] = "zerolen",
  [SPL_EKNOTS] = "knots", [SPL_EPERIODIC] = "periodic",
  [SPL_ESINGULAR] = "singular", [SPL_EDOMAIN] = "domain",
  [SPL_ESIZE] = "size", [SPL_ESTATE] = "state"
};
static const char *const item_names[] = {
  [SPL_ITEM_NONE] = NULL, [SPL_ITEM_POINT] = "point",
  [SPL_ITEM_SEGMENT] = "segment", [SPL_ITEM_KNOT] = "knot",
  [SPL_ITEM_END] = "end", [SPL_ITEM_ELEMENT] = "element",
  [SPL_ITEM_KEY] = "key"
};
/* The Lua name of the input a status's field is about, where the
** methods' arguments and options have one. */
static const char *const field_names[] = {
  [SPL_FIELD_POINTS] = "points", [SPL_FIELD_PARAM] = "param",
  [SPL_FIELD_LENGTHS] = "param", [SPL_FIELD_KNOTS] = "knots",
  [SPL_FIELD_T0] = "t0", [SPL_FIELD_ENDS] = "ends",
  [SPL_FIELD_EXTRAPOLATE] = "extrapolate", [SPL_FIELD_RULE] = "tangents",
  [SPL_FIELD_TENSION] = "tension", [SPL_FIELD_CONTINUITY] = "continuity",
  [SPL_FIELD_BIAS] = "bias", [SPL_FIELD_TANGENTS] = "tangents",
  [SPL_FIELD_TANGENTS_IN] = "tangents_in", [SPL_FIELD_T] = "t",
  [SPL_FIELD_ORDER] = "order", [SPL_FIELD_POSITION] = "k",
  [SPL_FIELD_POINT] = "p", [SPL_FIELD_KNOT] = "knot",
  [SPL_FIELD_TANGENT] = "tangent", [SPL_FIELD_SEGMENT] = "segment",
  [SPL_FIELD_DISTANCE] = "distance", [SPL_FIELD_QUERY] = "q",
  [SPL_FIELD_RANGE] = "range", [SPL_FIELD_HINT] = "hint",
  [SPL_FIELD_NORMAL] = "normal", [SPL_FIELD_UP] = "up",
  [SPL_FIELD_ROLL] = "roll", [SPL_FIELD_FRAMES] = "closed",
  [SPL_FIELD_WIDTH] = "width", [SPL_FIELD_TOLERANCE] = "tolerance",
  [SPL_FIELD_COUNT] = "m", [SPL_FIELD_WEIGHTS] = "weights",
  [SPL_FIELD_LAMBDA] = "lambda", [SPL_FIELD_RESIDUAL] = "residual",
  [SPL_FIELD_TIMES] = "times", [SPL_FIELD_ROTATIONS] = "quats",
  [SPL_FIELD_SEQUENCE] = "sequence", [SPL_FIELD_METHOD] = "method",
  [SPL_FIELD_DOF] = "dof", [SPL_FIELD_TIE_TOLERANCE] = "tie_tolerance",
  [SPL_FIELD_PROFILE] = "profile", [SPL_FIELD_SCALE] = "scale",
  [SPL_FIELD_TWIST] = "twist", [SPL_FIELD_CAPS] = "caps",
  [SPL_FIELD_KEY_T] = "t", [SPL_FIELD_KEY_V] = "v",
  [SPL_FIELD_KEY_IN_MODE] = "in_mode", [SPL_FIELD_KEY_OUT_MODE] = "out_mode",
  [SPL_FIELD_KEY_IN_SLOPE] = "in_slope",
  [SPL_FIELD_KEY_OUT_SLOPE] = "out_slope",
  [SPL_FIELD_KEY_IN_WEIGHT] = "in_weight",
  [SPL_FIELD_KEY_OUT_WEIGHT] = "out_weight"
};
#define NAME_IN(list, i) \
  ((size_t)(i) < sizeof list / sizeof list[0] ? list[i] : NULL)


/* t.k as a string, read raw; "" when it is not one. */
static const char *raw_string (lua_State *L, int t, const char *k) {
  const char *v;
  lua_pushstring(L, k);
  lua_rawget(L, t);
  v = lua_tostring(L, -1);
  lua_pop(L, 1);  /* the table holds it */
  return v ? v : "";
}


/* __tostring: where, then "bad argument #argument to 'fname' (message)",
** or the message alone when no argument is named. */
static int error_tostring (lua_State *L) {
  lua_Integer arg;
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_pushliteral(L, "argument");
  lua_rawget(L, 1);
  arg = lua_tointeger(L, -1);
  if (arg > 0 && *raw_string(L, 1, "fname"))
    lua_pushfstring(L, "%sbad argument #%d to '%s' (%s)",
                    raw_string(L, 1, "where"), (int)arg,
                    raw_string(L, 1, "fname"), raw_string(L, 1, "message"));
  else
    lua_pushfstring(L, "%s%s", raw_string(L, 1, "where"),
                    raw_string(L, 1, "message"));
  return 1;
}


/* A string method called on the error's text: upvalue 1 the method. */
static int string_method (lua_State *L) {
  luaL_tolstring(L, 1, NULL);
  lua_replace(L, 1);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}


/* __index: err:match(...), err:find(...), as code written for string
** errors calls them, run on tostring(err). Fields are read raw. */
static int error_index (lua_State *L) {
  lua_pushliteral(L, "");
  if (!lua_getmetatable(L, -1)) return 0;
  lua_getfield(L, -1, "__index");
  if (!lua_istable(L, -1)) return 0;
  lua_pushvalue(L, 2);
  lua_gettable(L, -2);
  if (!lua_isfunction(L, -1)) return 0;
  lua_pushcclosure(L, string_method, 1);
  return 1;
}


/* __concat: "spline: " .. err, as with a string error. */
static int error_concat (lua_State *L) {
  luaL_tolstring(L, 1, NULL);
  luaL_tolstring(L, 2, NULL);
  lua_concat(L, 2);
  return 1;
}


/* __eq: two errors are equal when they read the same, as strings were. */
static int error_eq (lua_State *L) {
  luaL_tolstring(L, 1, NULL);
  luaL_tolstring(L, 2, NULL);
  lua_pushboolean(L, lua_rawequal(L, -1, -2));
  return 1;
}


/* The error values' metatable, made on first use, pushed. */
static void push_error_meta (lua_State *L) {
  static const luaL_Reg meta[] = {
    {"__tostring", error_tostring}, {"__index", error_index},
    {"__concat", error_concat}, {"__eq", error_eq}, {NULL, NULL}
  };
  if (luaL_newmetatable(L, SPLINE_ERROR_T)) luaL_setfuncs(L, meta, 0);
}


static void set_string (lua_State *L, int t, const char *k, const char *v) {
  if (v == NULL) return;
  lua_pushstring(L, v);
  lua_setfield(L, t, k);
}


static void set_count (lua_State *L, int t, const char *k, lua_Integer v) {
  if (v <= 0) return;
  lua_pushinteger(L, v);
  lua_setfield(L, t, k);
}


/* Raise the error value: the message on top of the stack, at's fields,
** the argument and function it blames (arg 0, fname NULL: none), placed
** at the caller's line as luaL_argerror's are. */
static int raise_value (lua_State *L, int arg, const char *fname,
                        const lspl_at *at) {
  const int msg = lua_gettop(L);
  int e;
  lua_createtable(L, 0, 12);
  e = lua_gettop(L);
  lua_pushvalue(L, msg);
  lua_setfield(L, e, "message");
  luaL_where(L, 1);
  lua_setfield(L, e, "where");
  set_count(L, e, "argument", arg);
  set_string(L, e, "fname", fname);
  set_string(L, e, "code",
             NAME_IN(code_names, at != NULL ? at->code : SPL_EARG));
  if (at != NULL) {
    set_string(L, e, "field", at->field);
    set_string(L, e, "item", at->item);
    set_string(L, e, "subject", at->subject);
    set_count(L, e, "index", at->index);
    set_count(L, e, "coordinate", at->coordinate);
    if (at->value != 0) {
      lua_pushvalue(L, at->value);
      lua_setfield(L, e, "value");
    }
  }
  push_error_meta(L);
  lua_setmetatable(L, e);
  return lua_error(L);
}


/* The argument arg counts as in s:method(...): the first argument after
** self is #1 (one more when the method was called as s.method(s, ...)). */
static int counted (lua_State *L, int arg) {
  return arg > 0 && plain_call(L) ? arg + 1 : arg;
}


int lspl_fail_at (lua_State *L, int arg, const char *fname,
                  const lspl_at *at, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return raise_value(L, counted(L, arg), fname, at);
}


/* "file:line: bad argument #arg to 'fname' (message)", the shape of every
** error the binding raises, so that a message names argument and index and
** points at the caller's line, as luaL_argerror's do. */
int lspl_argfail (lua_State *L, int arg, const char *fname,
                  const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return raise_value(L, counted(L, arg), fname, NULL);
}


/* The core's message with the Lua name of its input: in place of the
** subject the core names ("first end" -> "opts.ends[1]"), or before the
** message when it names none ("opts.knots: knots must be ..."). */
const char *lspl_status_text (lua_State *L, const spl_status *st,
                              const char *name) {
  if (name == NULL) return lua_pushfstring(L, "%s", st->message);
  if (st->subject > 0)
    return lua_pushfstring(L, "%s%s", name, st->message + st->subject);
  return lua_pushfstring(L, "%s: %s", name, st->message);
}


lspl_at lspl_at_status (const spl_status *st, const char *field,
                        const char *subject) {
  lspl_at at;
  at.code = st->code;
  at.field = field != NULL ? field : NAME_IN(field_names, st->field);
  at.subject = subject;
  at.item = NAME_IN(item_names, st->item);
  at.index = at.item != NULL ? (lua_Integer)st->index + 1 : 0;
  at.coordinate = st->coord != SPL_NO_COORD ? (lua_Integer)st->coord + 1 : 0;
  at.value = 0;
  return at;
}


int lspl_status_fail (lua_State *L, int arg, const char *fname,
                      const spl_status *st, const char *field,
                      const char *name) {
  lspl_at at = lspl_at_status(st, field, name);
  const char *msg = lspl_status_text(L, st, name);
  lua_pushnumber(L, st->value);
  at.value = lua_gettop(L);
  return lspl_fail_at(L, arg, fname, &at, "%s", msg);
}


/* A status whose message begins with the name of option key, by the
** core's convention for the fields of the frame and nearest-point options
** ("normal: parallel to ...", "up and normal exclude ..."), as the error
** about opts.key. */
int lspl_option_fail (lua_State *L, int arg, const char *fname,
                      const spl_status *st, const char *key) {
  spl_status named = *st;
  named.subject = strlen(key);
  return lspl_status_fail(L, arg, fname, &named, key,
                          lua_pushfstring(L, "opts.%s", key));
}


/* core.error(t): t, its fields set by the Lua layer, made an error value. */
static int l_error (lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  push_error_meta(L);
  lua_setmetatable(L, 1);
  return 1;
}


/* core.is_error(v): whether v is an error value. */
static int l_is_error (lua_State *L) {
  int yes = 0;
  if (lua_type(L, 1) == LUA_TTABLE && lua_getmetatable(L, 1)) {
    push_error_meta(L);
    yes = lua_rawequal(L, -1, -2);
  }
  lua_pushboolean(L, yes);
  return 1;
}


/* core.status_error(arg, fname, name, code, field, item, index, coord,
** value, subject, message): raises the value the binding makes of such a
** status (for the FFI path, lua/spline/ffi.lua, whose calls fill a status
** struct). index and coord from 0; coord -1 for none. */
static int l_status_error (lua_State *L) {
  spl_status st;
  const char *msg = luaL_checkstring(L, 11);
  const lua_Number coord = luaL_checknumber(L, 8);
  memset(&st, 0, sizeof st);
  st.code = (spl_code)luaL_checkinteger(L, 4);
  st.field = (spl_field)luaL_checkinteger(L, 5);
  st.item = (spl_item)luaL_checkinteger(L, 6);
  st.index = (size_t)luaL_checkinteger(L, 7);
  st.coord = coord < 0 ? SPL_NO_COORD : (size_t)coord;
  st.value = (double)luaL_checknumber(L, 9);
  st.subject = (size_t)luaL_checkinteger(L, 10);
  snprintf(st.message, sizeof st.message, "%s", msg);
  return lspl_status_fail(L, (int)luaL_checkinteger(L, 1),
                          luaL_checkstring(L, 2), &st, NULL,
                          luaL_optstring(L, 3, NULL));
}


const luaL_Reg lspl_error_functions[] = {
  {"error", l_error},
  {"is_error", l_is_error},
  {"status_error", l_status_error},
  {NULL, NULL}
};


/* The argument at stack index idx as lspl_argfail counts it. */
static int arg_at (lua_State *L, int idx) {
  return has_self(L) ? idx - 1 : idx;
}


/* The number at idx, or what luaL_checknumber accepts (a numeric string),
** or an error naming the argument. */
double lspl_checknumber (lua_State *L, int idx, const char *fname) {
  if (!lua_isnumber(L, idx))
    lspl_argfail(L, arg_at(L, idx), fname, "number expected, got %s",
                 luaL_typename(L, idx));
  return (double)lua_tonumber(L, idx);
}


double lspl_optnumber (lua_State *L, int idx, double def, const char *fname) {
  return lua_isnoneornil(L, idx) ? def : lspl_checknumber(L, idx, fname);
}


/* An integer argument, as luaL_checkinteger takes it: an integral float
** (2.0) or numeric string counts. */
lua_Integer lspl_checkinteger (lua_State *L, int idx, const char *fname) {
  double v;
  if (!lua_isnumber(L, idx))
    lspl_argfail(L, arg_at(L, idx), fname, "integer expected, got %s",
                 luaL_typename(L, idx));
#if LUA_VERSION_NUM >= 503
  if (lua_isinteger(L, idx)) return lua_tointeger(L, idx);
#endif
  v = (double)lua_tonumber(L, idx);
  if (!(v == floor(v)) || !(fabs(v) < 9.2e18))
    lspl_argfail(L, arg_at(L, idx), fname, "integer expected, got "
                 "non-integer number");
  return (lua_Integer)v;
}


lua_Integer lspl_optinteger (lua_State *L, int idx, lua_Integer def,
                             const char *fname) {
  return lua_isnoneornil(L, idx) ? def : lspl_checkinteger(L, idx, fname);
}

/* }====================================================== */


/*
** {======================================================
** Reading numbers and points from tables
** =======================================================
*/

/* The fields of an error about element idx (from 1; 0: none) of input
** field, named subject, at coordinate j (from 1; 0: none), whose value is
** at stack index v. */
static lspl_at element_at (lua_State *L, const char *field,
                           const char *subject, int idx, int j, int v) {
  lspl_at at;
  at.code = SPL_EARG;
  at.field = field;
  at.item = field != NULL && strcmp(field, "points") == 0 ? "point" : NULL;
  at.subject = subject;
  at.index = idx;
  at.coordinate = j;
  at.value = lua_absindex(L, v);
  return at;
}


/* t[i] as a number, or an error naming what[i]. Leaves the stack as is. */
double lspl_number_of (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what,
                       const char *field) {
  double v;
  if (lua_rawgeti(L, t, i) != LUA_TNUMBER) {  /* no string coercion in data */
    const char *name = lua_pushfstring(L, "%s[%d]", what, (int)i);
    lspl_at at = element_at(L, field, name, (int)i, 0, -2);
    lspl_fail_at(L, arg, fname, &at, "%s: number expected, got %s", name,
                 luaL_typename(L, -2));
  }
  v = (double)lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}


double lspl_number_at (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what) {
  return lspl_number_of(L, t, i, arg, fname, what, NULL);
}


/* The value at index v (a number when d = 1, else a table of d numbers)
** into out[0..d-1]; what/idx name it in errors ("point %d", or a plain
** name), which are about input field. */
void lspl_read_point_of (lua_State *L, int v, size_t d, double *out, int arg,
                         const char *fname, const char *what, int idx,
                         const char *field) {
  const char *name;
  lspl_at at;
  size_t j;
  const int type = lua_type(L, v);
  if (type == LUA_TNUMBER && d == 1) {
    out[0] = (double)lua_tonumber(L, v);
    return;
  }
  v = lua_absindex(L, v);
  if (type == LUA_TTABLE && lua_rawlen(L, v) == d) {
    /* (the fewest calls: a point is read per query on the per-frame
    ** path, and each call into Lua costs a few ns there) */
    for (j = 0; j < d; j++) {
      if (lua_rawgeti(L, v, (lua_Integer)j + 1) != LUA_TNUMBER) {
        name = lua_pushfstring(L, what, idx);  /* only when one is raised */
        at = element_at(L, field, name, idx, (int)j + 1, -2);
        lspl_fail_at(L, arg, fname, &at, "%s, coordinate %d: number "
                     "expected, got %s", name, (int)j + 1,
                     luaL_typename(L, -2));
      }
      out[j] = (double)lua_tonumber(L, -1);
    }
    lua_pop(L, (int)d);
    return;
  }
  name = lua_pushfstring(L, what, idx);
  at = element_at(L, field, name, idx, 0, v);
  if (type != LUA_TTABLE)
    lspl_fail_at(L, arg, fname, &at, "%s: %s expected, got %s", name,
                 d == 1 ? "number" : "table of numbers", luaL_typename(L, v));
  lspl_fail_at(L, arg, fname, &at, "%s has %d coordinates, expected %d", name,
               (int)lua_rawlen(L, v), (int)d);
}


void lspl_read_point (lua_State *L, int v, size_t d, double *out, int arg,
                      const char *fname, const char *what, int idx) {
  lspl_read_point_of(L, v, d, out, arg, fname, what, idx, NULL);
}


/* The dimension of the points in the table at index 1: 1 for numbers. */
size_t lspl_points_dim (lua_State *L, const lspl_who *who, size_t *n) {
  size_t d;
  if (!lua_istable(L, 1))
    lspl_argfail(L, who->points, who->fname, "table expected, got %s",
                 luaL_typename(L, 1));
  *n = lua_rawlen(L, 1);
  if (*n < 2)
    lspl_argfail(L, who->points, who->fname, "need at least 2 points, got %d",
                 (int)*n);
  lua_rawgeti(L, 1, 1);
  if (lua_type(L, -1) == LUA_TNUMBER) d = 1;
  else if (lua_istable(L, -1)) d = lua_rawlen(L, -1);
  else {
    const lspl_at at = element_at(L, "points", "point 1", 1, 0, -1);
    return (size_t)lspl_fail_at(L, who->points, who->fname, &at, "point 1: "
                                "number or table of numbers expected, got %s",
                                luaL_typename(L, -1));
  }
  if (d < 1) {
    const lspl_at at = element_at(L, "points", "point 1", 1, 0, -1);
    lspl_fail_at(L, who->points, who->fname, &at, "point 1 has no "
                 "coordinates");
  }
  lua_pop(L, 1);
  return d;
}


void lspl_push_point (lua_State *L, const double *p, size_t d) {
  size_t j;
  if (d == 1) { lua_pushnumber(L, p[0]); return; }
  lua_createtable(L, (int)d, 0);
  for (j = 0; j < d; j++) {
    lua_pushnumber(L, p[j]);
    lua_rawseti(L, -2, (lua_Integer)j + 1);
  }
}


/* An array of m points of dimension d as a table. */
void lspl_push_points (lua_State *L, const double *p, size_t m, size_t d) {
  size_t i;
  lua_createtable(L, (int)m, 0);
  for (i = 0; i < m; i++) {
    lspl_push_point(L, p + i * d, d);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}

/* The n points of the table at index 1 into p[0..n*d-1]. */
void lspl_read_points (lua_State *L, const lspl_who *who, size_t n, size_t d,
                       double *p) {
  size_t i;
  for (i = 0; i < n; i++) {
    lua_rawgeti(L, 1, (lua_Integer)i + 1);
    lspl_read_point_of(L, -1, d, p + i * d, who->points, who->fname,
                       "point %d", (int)i + 1, "points");
    lua_pop(L, 1);
  }
}

/* }====================================================== */



/* The edit distance of a and b (insertions, deletions, substitutions),
** for names of up to 31 characters; 99 beyond. */
static int distance (const char *a, const char *b) {
  int row[32], i, j;
  const int la = (int)strlen(a), lb = (int)strlen(b);
  if (la > 31 || lb > 31) return 99;
  for (j = 0; j <= lb; j++) row[j] = j;
  for (i = 1; i <= la; i++) {
    int diag = row[0];
    row[0] = i;
    for (j = 1; j <= lb; j++) {
      const int up = row[j];
      int best = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}


/* The known name closest to key, if it is close enough to be a typo (or
** key begins it), else NULL. */
static const char *closest_name (const char *key, const char *const known[]) {
  const char *best = NULL;
  int i, bd = 3;
  for (i = 0; known[i]; i++) {
    const int dist = distance(key, known[i]);
    if (dist < bd || (best == NULL && strlen(key) >= 3
                      && strncmp(key, known[i], strlen(key)) == 0)) {
      best = known[i];
      if (dist < bd) bd = dist;
    }
  }
  return best;
}


/* The known names a user may give (not the Lua layer's own, which begin
** with '_'), in alphabetical order and comma-separated, pushed. */
static void push_known (lua_State *L, const char *const known[]) {
  const char *sorted[32];
  luaL_Buffer b;
  int n = 0, i, j;
  for (i = 0; known[i] && n < 32; i++) {
    if (known[i][0] == '_') continue;
    for (j = n; j > 0 && strcmp(sorted[j - 1], known[i]) > 0; j--)
      sorted[j] = sorted[j - 1];  /* insertion: a dozen names at most */
    sorted[j] = known[i];
    n++;
  }
  luaL_buffinit(L, &b);
  for (i = 0; i < n; i++) {
    if (i > 0) luaL_addstring(&b, ", ");
    luaL_addstring(&b, sorted[i]);
  }
  luaL_pushresult(&b);
}


/* Every key of the table at index t (read raw) must be one of known: an
** error names the first that is not, as "<what> 'key'" with the closest
** known name when one is near, else with the list of them, against
** argument arg of fname. */
void lspl_check_keys (lua_State *L, int t, const char *const known[],
                      int arg, const char *fname, const char *what) {
  t = lua_absindex(L, t);
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);  /* the value */
    if (lua_type(L, -1) == LUA_TSTRING) {
      size_t len;
      const char *key = lua_tolstring(L, -1, &len), *near;
      lspl_at at;
      if (lspl_find_name_len(key, len, known) >= 0) continue;
      at = element_at(L, key, NULL, 0, 0, -1);  /* the key is the value */
      near = closest_name(key, known);
      if (near)
        lspl_fail_at(L, arg, fname, &at, "%s '%s' (did you mean '%s'?)", what,
                     key, near);
      push_known(L, known);
      lspl_fail_at(L, arg, fname, &at, "%s '%s' (known: %s)", what, key,
                   lua_tostring(L, -1));
    }
    {  /* a key that is not a name: shown as [1], or as its type */
      const char *shown = luaL_typename(L, -1), *names;
      if (lua_type(L, -1) == LUA_TNUMBER) {
        lua_pushvalue(L, -1);
        shown = lua_tostring(L, -1);  /* the copy, kept on the stack */
      }
      push_known(L, known);
      names = lua_tostring(L, -1);
      lspl_argfail(L, arg, fname, "%s [%s] (keys are names: %s)", what, shown,
                   names);
    }
  }
}


/* The options of table t, read in one pass after the unknown-key check
** (lspl_check_keys' errors): one stack slot per name of known, in order
** from *base, holding its value or nil; returns the bits of the present
** ones (1 << i for known[i]). A table without a metatable has only its
** own fields, so the pass over its keys that checks them also takes
** their values; with a metatable any may come from __index, so each is
** read as Lua reads it (lua_getfield: defaults a metatable gives apply,
** and an error raised there reaches the caller). On the per-frame path
** this is the whole cost of an options table: no lookup by name. */
unsigned lspl_opt_read (lua_State *L, int t, const char *const known[],
                        int arg, const char *fname, int *base) {
  unsigned present = 0;
  int n, i;
  t = lua_absindex(L, t);
  for (n = 0; known[n]; n++) continue;
  luaL_checkstack(L, n + 2, "too many options");
  *base = lua_gettop(L) + 1;  /* (lua_next's key sits at base + n) */
  if (lua_getmetatable(L, t)) {
    lua_pop(L, 1);
    lspl_check_keys(L, t, known, arg, fname, "unknown option");
    for (i = 0; i < n; i++)
      if (lua_getfield(L, t, known[i]) != LUA_TNIL) present |= 1u << i;
    return present;
  }
  lua_settop(L, *base + n);  /* the slots, nil; then the first key */
  while (lua_next(L, t)) {
    size_t len;
    const char *key = lua_type(L, -2) == LUA_TSTRING
                      ? lua_tolstring(L, -2, &len) : NULL;
    i = key != NULL ? lspl_find_name_len(key, len, known) : -1;
    if (i < 0) {  /* the check names it */
      lua_pop(L, 2);
      lspl_check_keys(L, t, known, arg, fname, "unknown option");
    }
    lua_replace(L, *base + i);  /* the value into its slot */
    present |= 1u << i;
  }
  return present;
}


/* t[k] pushed, read raw (data tables: no __index runs), and its type. */
int lspl_rawfield (lua_State *L, int t, const char *k) {
  t = lua_absindex(L, t);
  lua_pushstring(L, k);
  lua_rawget(L, t);
  return lua_type(L, -1);
}


/* Option table t's field k pushed, read as Lua reads it (through
** __index: defaults a metatable gives apply, and an error raised there
** reaches the caller), and its type. */
int lspl_optfield (lua_State *L, int t, const char *k) {
  return lua_getfield(L, lua_absindex(L, t), k);
}


/* The index of name in a NULL-terminated list, or -1. */
int lspl_find_name (const char *name, const char *const list[]) {
  return lspl_find_name_len(name, strlen(name), list);
}


/* 1 if the C string known is the len bytes of name (which may hold a
** zero byte: known's end stops the comparison there). */
static int same_name (const char *known, const char *name, size_t len) {
  size_t j;
  for (j = 0; j < len; j++)
    if (known[j] != name[j] || known[j] == '\0') return 0;
  return known[len] == '\0';
}


/* lspl_find_name for a name of len bytes (a Lua string's), without a call
** to the C library: on the per-frame path strcmp over the option names
** cost more than the query's own checks. */
int lspl_find_name_len (const char *name, size_t len,
                        const char *const list[]) {
  int i;
  for (i = 0; list[i]; i++)
    if (same_name(list[i], name, len)) return i;
  return -1;
}


/* A new spline object (no spline yet, a zeroed cursor, no edits) and its
** block of bytes in its first user value, the object left on the stack
** (no metatable yet); returns the block's memory. */
void *lspl_new_object (lua_State *L, size_t bytes) {
  lspline *ls = (lspline *)lua_newuserdatauv(L, sizeof *ls, LSPL_NUV);
  void *mem;
  ls->s = NULL;
  ls->cur.seg = 0;
  ls->edits = 0;
  mem = lua_newuserdatauv(L, bytes, LSPL_BLOCK_NUV);
  lua_setiuservalue(L, -2, LSPL_UV_BLOCK);
  return mem;
}


/* A new spline object with an empty block for n points of dimension d,
** left on the stack (no metatable yet); returns the block's spline, placed
** at the start of the block. */
spl_spline *lspl_new_spline (lua_State *L, const lspl_who *who, size_t n,
                             size_t d) {
  const size_t bytes = spl_size(n, d);
  spl_spline *s;
  void *mem;
  if (bytes == 0) lspl_argfail(L, who->points, who->fname, "too many points");
  mem = lspl_new_object(L, bytes);
  spl_place(mem, bytes, n, d, &s, NULL);  /* cannot fail: size and alignment */
  ((lspline *)lua_touserdata(L, -1))->s = s;
  return s;
}


/* A temporary array of doubles in a userdata left on the stack. */
double *lspl_scratch (lua_State *L, size_t count) {
  return (double *)lua_newuserdatauv(L, (count ? count : 1) * sizeof(double),
                                     0);
}


