/*
** lua_binding.h -- what the binding's files share (module spline.core).
** Nothing here is installed or API.
**
**   lua_module.c   luaopen_spline_core: the tables, the descriptors
**   lua_object.c   fit, the spline object, evaluation, read access
**   lua_edit.c     set, insert, remove, append, and adopt for the Lua layer
**   lua_opts.c     option tables into spl_fit_opts; a fit's status, named
**   lua_geom.c     the geometry methods
**   lua_rail.c     frames, ribbons and split (objects on a rail)
**   lua_sweep.c    s:sweep: meshes along the curve
**   lua_recipe.c   s:recipe()
**   lua_array.c    spline.array
**   lua_rot.c      rotation splines (core.rotations); lua_quat.c core.quat
**   lua_smooth.c   spline.smooth's C half, s:smoothing()
**   lua_keys.c     keyframe curves (spline.keys' C half)
**   lua_bezier.c   s:bezier(), core.from_bezier
**   lua_util.c     error values, argument errors, reading and pushing points
**   lua_host.c     spline_lua.h: the API of C hosts that share splines
*/
#ifndef LUA_BINDING_H
#define LUA_BINDING_H

#include <stddef.h>

#include "lua.h"
#include "lauxlib.h"

#include "lua_compat.h"
#include "spline.h"

#define SPLINE_T "spline"  /* the metatable's name, seen in messages */
/* The metatable of splines with scripted pieces: the same but for the
** edits, which the Lua layer makes by refitting (lua/spline/edit.lua). */
#define SPLINE_SCRIPTED_T "spline.scripted"

/* A spline object: a small userdata whose user value 2 is the block, a
** userdata of spl_size bytes placed with spl_place. User values: 1 the
** description __tostring shows, 2 the block. The block's own user values
** are its geometry caches (lua_geom.c). */
typedef struct lspline {
  spl_spline *s;
  spl_cursor cur;  /* scalar evaluation's hint: the object's last segment
                      (a stale one is safe, so edits need not reset it) */
  size_t edits;    /* counts the edits that changed s or its block, so that
                      the LuaJIT FFI path (lua/spline/ffi.lua) knows when
                      its caches are stale; core.ffi_layout describes this */
} lspline;

enum { LSPL_UV_LABEL = 1, LSPL_UV_BLOCK, LSPL_NUV = 2 };
#define LSPL_BLOCK_NUV 4  /* the caches: the length table, the hierarchy, the
                            frame table, a smoothing's report */

#define tolspline(L, i) lspl_checkspline(L, i)
#define tospline(L, i) (tolspline(L, i)->s)

#define SPLINE_ARRAY_T "spline.array"

/* spline.array: m points of dimension d, row-major, in the userdata. */
typedef struct lspl_array {
  size_t m, d;
  double v[];
} lspl_array;

/* Whom a fit's errors blame: spline.fit's points (#1) and options (#2),
** or, for the fresh fit of a scripted edit, that edit's argument. */
typedef struct lspl_who {
  const char *fname;
  int points, opts;
} lspl_who;

/* lua_util.c */
extern const char lspl_spline_mt, lspl_scripted_mt;  /* registry keys */
lspline *lspl_testspline (lua_State *L, int i);
lspline *lspl_checkspline (lua_State *L, int i);
const spl_spline *lspl_hold (lua_State *L);

/* Errors are values (docs/lua.md, "Errors"): a table with the metatable
** SPLINE_ERROR_T and these fields, which lspl_fail_at raises; its
** __tostring is "file:line: bad argument #arg to 'fname' (message)".
** lspl_argfail raises one that names no field. */
#define SPLINE_ERROR_T "spline.error"
typedef struct lspl_at {
  spl_code code;            /* SPL_EARG for the binding's own checks        */
  const char *field;        /* the input's name: "points", an option's key  */
  const char *item;         /* what index counts: "point", "segment", ...   */
  const char *subject;      /* the name the message begins with, or NULL    */
  lua_Integer index;        /* from 1, as the message counts; 0: none       */
  lua_Integer coordinate;   /* from 1; 0: none                              */
  int value;                /* absolute stack index of the offending value;
                               0: none                                      */
} lspl_at;
int lspl_fail_at (lua_State *L, int arg, const char *fname,
                  const lspl_at *at, const char *fmt, ...);
int lspl_argfail (lua_State *L, int arg, const char *fname, const char *fmt,
                  ...);
/* A core status's fields (field NULL: the status's own, by its Lua name;
** subject the Lua name the message starts with), and the error of it: the
** message lspl_status_text makes of st and name. */
const char *lspl_status_text (lua_State *L, const spl_status *st,
                              const char *name);
lspl_at lspl_at_status (const spl_status *st, const char *field,
                        const char *subject);
int lspl_status_fail (lua_State *L, int arg, const char *fname,
                      const spl_status *st, const char *field,
                      const char *name);
/* The same for a status whose message begins with option key's name */
int lspl_option_fail (lua_State *L, int arg, const char *fname,
                      const spl_status *st, const char *key);
extern const luaL_Reg lspl_error_functions[];  /* core.error, is_error... */
double lspl_checknumber (lua_State *L, int idx, const char *fname);
double lspl_optnumber (lua_State *L, int idx, double def, const char *fname);
lua_Integer lspl_checkinteger (lua_State *L, int idx, const char *fname);
lua_Integer lspl_optinteger (lua_State *L, int idx, lua_Integer def,
                             const char *fname);
double lspl_number_at (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what);
void lspl_read_point (lua_State *L, int v, size_t d, double *out, int arg,
                      const char *fname, const char *what, int idx);
/* The same, their errors about input field (an option's key, "points") */
double lspl_number_of (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what,
                       const char *field);
void lspl_read_point_of (lua_State *L, int v, size_t d, double *out, int arg,
                         const char *fname, const char *what, int idx,
                         const char *field);
size_t lspl_points_dim (lua_State *L, const lspl_who *who, size_t *n);
void lspl_push_point (lua_State *L, const double *p, size_t d);
void lspl_push_points (lua_State *L, const double *p, size_t m, size_t d);
void lspl_read_points (lua_State *L, const lspl_who *who, size_t n, size_t d,
                       double *p);
double *lspl_scratch (lua_State *L, size_t count);
void *lspl_new_object (lua_State *L, size_t bytes);
spl_spline *lspl_new_spline (lua_State *L, const lspl_who *who, size_t n,
                             size_t d);
int lspl_find_name (const char *name, const char *const list[]);
int lspl_find_name_len (const char *name, size_t len,
                        const char *const list[]);
int lspl_rawfield (lua_State *L, int t, const char *k);  /* data tables */
int lspl_optfield (lua_State *L, int t, const char *k);  /* option tables */
unsigned lspl_opt_read (lua_State *L, int t, const char *const known[],
                        int arg, const char *fname, int *base);
void lspl_check_keys (lua_State *L, int t, const char *const known[],
                      int arg, const char *fname, const char *what);

/* lua_opts.c */
/* The option keys of core.fit and of core.smooth, NULL-terminated: [0]
** is the Lua layer's _names, a user's keys start at [1]. lspl_read_opts
** refuses any key not in keys. */
extern const char *const *const lspl_fit_keys;
extern const char *const *const lspl_smooth_keys;
void lspl_read_opts (lua_State *L, const lspl_who *who, size_t n, size_t d,
                     spl_fit_opts *fo, const char *const keys[]);
/* opts.key (the options table at index o) as n numbers, errors naming
** "opts.key has <count> <items>, expected n<note>"; the array left on the
** stack; NULL when absent. */
const double *lspl_opt_numbers (lua_State *L, const lspl_who *who, int o,
                                const char *key, size_t n, const char *items,
                                const char *note);
/* opts.key as a number into *v; 0 (and *v untouched) when absent. */
int lspl_opt_number (lua_State *L, const lspl_who *who, int o,
                     const char *key, double *v);
void lspl_set_label (lua_State *L, int obj, const spl_fit_opts *fo);
int lspl_fit_error (lua_State *L, const lspl_who *who,
                    const spl_status *st);
spl_rule lspl_rule_named (const char *name);  /* SPL_RULE_GIVEN: none */

/* lua_object.c: the methods of a spline object that read it */
extern const luaL_Reg lspl_object_methods[];
extern const luaL_Reg lspl_object_meta[];
extern const luaL_Reg lspl_object_functions[];

/* lua_edit.c */
extern const luaL_Reg lspl_edit_methods[];
extern const luaL_Reg lspl_edit_functions[];

/* lua_geom.c: the geometry methods; the caches of the object at index
** obj (its block's user values: what is true of the curve as it is)
** dropped after an edit */
extern const luaL_Reg lspl_geometry_methods[];
extern const luaL_Reg lspl_geometry_functions[];  /* core.ffi_cache */
spl_code lspl_fill_frame_table (const spl_spline *s, double *out,
                                spl_status *st);  /* s:frame's table */
void lspl_forget_caches (lua_State *L, int obj);
enum { LSPL_CACHE_CUM = 1, LSPL_CACHE_BVH, LSPL_CACHE_FRAMES,
       LSPL_CACHE_SMOOTHING };
typedef spl_code (*lspl_fill_fn) (const spl_spline *s, double *out,
                                  spl_status *st);
/* The array in the block's user value slot (the block held at stack index
** blk), made by fill on first use; left on the stack. */
const double *lspl_cached (lua_State *L, int blk, const spl_spline *s,
                           int slot, size_t count, lspl_fill_fn fill,
                           const char *fname);
const double *lspl_length_table (lua_State *L, int blk, const spl_spline *s,
                                 const char *fname);

/* lua_rail.c: frames, ribbons, split; the frame options and the roll
** function as lua_sweep.c reads them */
extern const luaL_Reg lspl_rail_methods[];
typedef struct lspl_rail {
  spl_frame_opts o;
  double normal[3], up[3];
  int positional;  /* the normal as argument #3: s:frames(m, mode, normal) */
  int arg;         /* the options' argument, for messages */
  int roll_fn;     /* the stack index of a roll function, or 0 */
  int by_t;        /* frames evenly spaced in t, not in length */
  unsigned has;    /* the options given, as bits: by 1, normal 2, roll 4,
                      up 8, closed 16, rotations 32, rotations_at 64 */
} lspl_rail;
#define LSPL_RAIL_ROTATIONS (32u | 64u)  /* lspl_rail.has: rotations given */
void lspl_read_rail (lua_State *L, int idx, const spl_spline *s,
                     lspl_rail *R, const char *fname);
int lspl_rail_error (lua_State *L, const lspl_rail *R, const char *fname,
                     const spl_status *st);
double lspl_call_roll (lua_State *L, int fn, double t, const char *fname,
                       int arg);
const spl_spline *lspl_snapshot (lua_State *L, const spl_spline *s);

/* lua_sweep.c: s:sweep */
extern const luaL_Reg lspl_sweep_methods[];

/* lua_recipe.c */
extern const luaL_Reg lspl_recipe_methods[];

/* lua_smooth.c */
extern const luaL_Reg lspl_smooth_methods[];
extern const luaL_Reg lspl_smooth_functions[];

/* lua_rot.c, lua_quat.c: core.rotations and its objects, core.quat; into
** the module table on top */
void lspl_open_rotations (lua_State *L);
void lspl_open_quat (lua_State *L);
/* A 3x3 matrix pushed as three rows, or as nine numbers when flat; and
** whether the argument at idx (argument #arg) asks for that ("flat" or
** nothing). */
void lspl_push_matrix (lua_State *L, const double *m, int flat);
int lspl_want_flat (lua_State *L, int idx, int arg, const char *fname);
/* A frame call's opts.rotations (lua_rot.c): the poses turned to the
** rotation spline's orientation, their quaternions returned (NULL: no
** rotations in the options at index o, 0 for none, that R read). */
const double *lspl_rail_rotations (lua_State *L, int o, const spl_spline *s,
                                   spl_pose *p, size_t m, const lspl_rail *R,
                                   const char *fname);
/* lua_bezier.c */
extern const luaL_Reg lspl_bezier_methods[];
extern const luaL_Reg lspl_bezier_functions[];

/* lua_array.c */
lspl_array *lspl_new_array (lua_State *L, size_t m, size_t d,
                            const char *fname);
lspl_array *lspl_test_array (lua_State *L, int i);
void lspl_open_array (lua_State *L);  /* into the module table on top */

/* lua_keys.c: a keyframe curve object, whose user value 1 is its block */
#define SPLINE_KEYS_T "spline.keys"
typedef struct lspl_keys {
  spl_keys *c;
  spl_keys_cursor cur;  /* scalar evaluation's hint */
  size_t edits;    /* counts the edits that replaced the block */
} lspl_keys;
void lspl_open_keys (lua_State *L);  /* into the module table on top */

#endif
