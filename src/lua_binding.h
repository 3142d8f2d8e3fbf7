/*
** lua_binding.h -- what the binding's files share (module spline.core).
** Nothing here is installed or API.
**
**   lua_module.c   luaopen_spline_core: the tables, the descriptors
**   lua_object.c   fit, the spline object, evaluation, read access
**   lua_edit.c     set, insert, remove, append, and adopt for the Lua layer
**   lua_opts.c     option tables into spl_fit_opts; statuses into messages
**   lua_geom.c     the geometry methods
**   lua_recipe.c   s:recipe()
**   lua_array.c    spline.array
**   lua_smooth.c   spline.smooth's C half, s:smoothing()
**   lua_util.c     argument errors, reading and pushing points
*/
#ifndef LUA_BINDING_H
#define LUA_BINDING_H

#include <stddef.h>

#include "lua.h"
#include "lauxlib.h"

#include "lua_compat.h"
#include "spline.h"

#define SPLINE_T "spline"  /* the metatable's name, seen in messages */

/* A spline object: a small userdata whose user value 2 is the block, a
** userdata of spl_size bytes placed with spl_place. User values: 1 the
** description __tostring shows, 2 the block, 3 the cache: what is true of
** the curve as it is (the geometry tables; a smoothed spline's report),
** dropped by every edit. */
typedef struct lspline {
  spl_spline *s;
} lspline;

enum { LSPL_UV_LABEL = 1, LSPL_UV_BLOCK, LSPL_UV_CACHE, LSPL_NUV = 3 };

#define tolspline(L, i) ((lspline *)luaL_checkudata(L, i, SPLINE_T))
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
int lspl_argfail (lua_State *L, int arg, const char *fname, const char *fmt,
                  ...);
double lspl_number_at (lua_State *L, int t, lua_Integer i, int arg,
                       const char *fname, const char *what);
void lspl_read_point (lua_State *L, int v, size_t d, double *out, int arg,
                      const char *fname, const char *what, int idx);
size_t lspl_points_dim (lua_State *L, const lspl_who *who, size_t *n);
void lspl_push_point (lua_State *L, const double *p, size_t d);
void lspl_push_points (lua_State *L, const double *p, size_t m, size_t d);
void lspl_read_points (lua_State *L, const lspl_who *who, size_t n, size_t d,
                       double *p);
double *lspl_scratch (lua_State *L, size_t count);
spl_spline *lspl_new_spline (lua_State *L, const lspl_who *who, size_t n,
                             size_t d);
int lspl_find_name (const char *name, const char *const list[]);

/* lua_opts.c */
void lspl_read_opts (lua_State *L, const lspl_who *who, size_t n, size_t d,
                     spl_fit_opts *fo);
void lspl_set_label (lua_State *L, int obj, const spl_fit_opts *fo);
int lspl_fit_error (lua_State *L, const lspl_who *who,
                    const spl_status *st);
const char *lspl_status_text (lua_State *L, const spl_status *st,
                              const char *name);
spl_rule lspl_rule_named (const char *name);  /* SPL_RULE_GIVEN: none */

/* lua_object.c: the methods of a spline object that read it */
extern const luaL_Reg lspl_object_methods[];
extern const luaL_Reg lspl_object_meta[];
extern const luaL_Reg lspl_object_functions[];

/* lua_edit.c */
extern const luaL_Reg lspl_edit_methods[];
extern const luaL_Reg lspl_edit_functions[];

/* lua_geom.c: the geometry methods; the cached length table and boxes of
** the object at index obj dropped after an edit */
extern const luaL_Reg lspl_geometry_methods[];
void lspl_forget_geometry (lua_State *L, int obj);

/* lua_recipe.c */
extern const luaL_Reg lspl_recipe_methods[];

/* lua_smooth.c */
extern const luaL_Reg lspl_smooth_methods[];
extern const luaL_Reg lspl_smooth_functions[];

/* lua_array.c */
lspl_array *lspl_new_array (lua_State *L, size_t m, size_t d,
                            const char *fname);
lspl_array *lspl_test_array (lua_State *L, int i);
void lspl_open_array (lua_State *L);  /* into the module table on top */

#endif
