/*
** spline.h -- piecewise cubic splines in Hermite (Ferguson) form.
**
** n points P_1..P_n of dimension d, n-1 cubic segments. Segment k runs from
** P_k to P_{k+1} over the global parameter interval [T_k, T_{k+1}] and is
**
**     P(t) = B_1 + B_2 tau + B_3 tau^2 + B_4 tau^3,   tau = t - T_k,
**
** with B_1..B_4 fixed by P_k, P_{k+1}, the tangent leaving P_k and the tangent
** arriving at P_{k+1} (docs/math.md, "One segment"). The global C2 spline finds the
** tangents from one tridiagonal (or cyclic tridiagonal) system.
**
** Conventions
** - Arrays of points are row-major doubles: [x_1, y_1, x_2, y_2, ...] for
**   d = 2. n counts points, not doubles.
** - C indices are 0-based. Messages number points and segments from 1, as
**   docs/math.md does, so that they read the same in C and in Lua; spl_status.index
**   holds the 0-based index.
** - Every function that can fail returns an spl_code (SPL_OK = 0) and, when
**   given a non-NULL spl_status, writes a message naming what and where.
**   Nothing aborts; no global state; no errno.
** - A fitted spline is immutable: evaluation reads it and never writes or
**   allocates, so one spline may be evaluated from many threads at once. A
**   cursor (spl_cursor) belongs to one caller/thread.
**
** Memory: a spline is one contiguous, relocatable block (it stores no
** pointers into itself). Either let spl_fit allocate it through an allocator
** hook shaped like lua_Alloc, or ask spl_size for the byte count and place it
** in memory you own with spl_place + spl_solve (no allocation at all).
*/
#ifndef SPLINE_H
#define SPLINE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifndef SPL_API
#define SPL_API extern
#endif

/* The version, MAJOR.MINOR.PATCH (semantic versioning: MINOR and PATCH
** releases keep every name of this header and its meaning), and
** SPL_VERSION the same as a string literal, "1.0.0", made from the three
** numbers so that it cannot disagree with them. CHANGELOG.md lists what
** each version changed. */
#define SPL_VERSION_MAJOR 1
#define SPL_VERSION_MINOR 0
#define SPL_VERSION_PATCH 0
#define SPL__STRING(x) #x
#define SPL__VERSION_OF(a, b, c) SPL__STRING(a) "." SPL__STRING(b) "." \
                                 SPL__STRING(c)
#define SPL_VERSION SPL__VERSION_OF(SPL_VERSION_MAJOR, SPL_VERSION_MINOR, \
                                    SPL_VERSION_PATCH)

/* ------------------------------------------------------------------------
** Status
** ---------------------------------------------------------------------- */

typedef enum spl_code {
  SPL_OK = 0,
  SPL_ENOMEM,      /* the allocator returned NULL */
  SPL_EARG,        /* a bad argument: NULL, n < 2, d < 1, order, option... */
  SPL_ENONFINITE,  /* a NaN or infinite number in the input, a coordinate
                      beyond +-DBL_MAX/16, or a result that would overflow */
  SPL_EZEROLEN,    /* a segment of zero (or non-positive) parameter length */
  SPL_EKNOTS,      /* knots not strictly increasing */
  SPL_EPERIODIC,   /* periodic/anticyclic requirements not met */
  SPL_ESINGULAR,   /* the end conditions make the system singular */
  SPL_EDOMAIN,     /* t outside the domain with SPL_EXTRAP_ERROR, or t not finite */
  SPL_ESIZE,       /* buffer too small, misaligned, or size overflow */
  SPL_ESTATE       /* a placed spline that was never solved */
} spl_code;

/* Which input of a call a status is about. */
typedef enum spl_field {
  SPL_FIELD_NONE = 0,     /* the call as a whole (memory, state)             */
  SPL_FIELD_SPLINE,       /* the spline argument: NULL or not solved          */
  SPL_FIELD_SHAPE,        /* n or d                                           */
  SPL_FIELD_POINTS,       /* the points (item: a point, or a segment whose
                             two points coincide)                             */
  SPL_FIELD_PARAM,        /* opts.param, opts.alpha                           */
  SPL_FIELD_LENGTHS,      /* opts.lengths (item: a segment)                   */
  SPL_FIELD_KNOTS,        /* opts.knots (item: a knot, or a segment)          */
  SPL_FIELD_T0,           /* opts.t0                                          */
  SPL_FIELD_ENDS,         /* opts.first / opts.last (item: the end), or both  */
  SPL_FIELD_EXTRAPOLATE,  /* opts.extrapolate                                 */
  SPL_FIELD_RULE,         /* opts.rule                                        */
  SPL_FIELD_TENSION,      /* opts.tension                                     */
  SPL_FIELD_CONTINUITY,   /* opts.continuity                                  */
  SPL_FIELD_BIAS,         /* opts.bias                                        */
  SPL_FIELD_TANGENTS,     /* opts.tangents, or tangents the rule made         */
  SPL_FIELD_TANGENTS_IN,  /* opts.tangents_in                                 */
  SPL_FIELD_T,            /* a parameter value (item: the t of a batch)       */
  SPL_FIELD_ORDER,        /* a derivative order                               */
  SPL_FIELD_POSITION,     /* an edit's point index k                          */
  SPL_FIELD_POINT,        /* an edit's point p                                */
  SPL_FIELD_KNOT,         /* an inserted point's knot                         */
  SPL_FIELD_TANGENT,      /* an inserted point's tangent                      */
  SPL_FIELD_SEGMENT,      /* a segment number asked for (bounds)              */
  SPL_FIELD_DISTANCE,     /* an arc length asked for                          */
  SPL_FIELD_QUERY,        /* a query point or value (closest, roots)          */
  SPL_FIELD_OUTPUT,       /* an output pointer                                */
  SPL_FIELD_MEMORY,       /* a caller's block: NULL, too small, misaligned,
                             or not a spline                                  */
  SPL_FIELD_RANGE,        /* a parameter range {t0, t1} (closest)             */
  SPL_FIELD_HINT,         /* a hint t (closest)                               */
  SPL_FIELD_BVH,          /* a bounding-volume hierarchy: NULL or not built
                             for this spline                                  */
  SPL_FIELD_NORMAL,       /* a normal vector (frames, crossings)              */
  SPL_FIELD_UP,           /* an up vector (frames)                            */
  SPL_FIELD_ROLL,         /* roll angles or their spline (frames)             */
  SPL_FIELD_FRAMES,       /* a frame table, or frame options                  */
  SPL_FIELD_WIDTH,        /* a ribbon's width                                 */
  SPL_FIELD_TOLERANCE,    /* a distance tolerance (flatten, ribbon)           */
  SPL_FIELD_COUNT,        /* a number of samples m                            */
  SPL_FIELD_WEIGHTS,      /* smoothing: the weights (item: a point)           */
  SPL_FIELD_LAMBDA,       /* smoothing: lambda, or the mode choosing it       */
  SPL_FIELD_RESIDUAL,     /* smoothing: the residual target                   */
  SPL_FIELD_TIMES,        /* rotation splines: the key times (item: a knot)   */
  SPL_FIELD_ROTATIONS,    /* rotation keys, a quaternion or a matrix (item:
                             a point, the key)                                */
  SPL_FIELD_SEQUENCE,     /* an Euler axis sequence ("XYZ", "zxz", ...)       */
  SPL_FIELD_METHOD,       /* a rotation spline's method                       */
  SPL_FIELD_DOF,          /* smoothing: the degrees of freedom target         */
  SPL_FIELD_TIE_TOLERANCE,/* smoothing: the distance under which knots pool   */
  SPL_FIELD_PROFILE,      /* a sweep's profile (item: a point)                */
  SPL_FIELD_SCALE,        /* a sweep's scale (item: a ring)                   */
  SPL_FIELD_TWIST,        /* a sweep's twist                                  */
  SPL_FIELD_CAPS,         /* a sweep's caps                                   */
  SPL_FIELD_KEY_T,        /* keyframe curves (spl_keys_*): a key's time, ...  */
  SPL_FIELD_KEY_V,        /* ... its value, ...                               */
  SPL_FIELD_KEY_IN_MODE, SPL_FIELD_KEY_OUT_MODE,     /* ... its modes, ...    */
  SPL_FIELD_KEY_IN_SLOPE, SPL_FIELD_KEY_OUT_SLOPE,   /* ... its slopes, ...   */
  SPL_FIELD_KEY_IN_WEIGHT, SPL_FIELD_KEY_OUT_WEIGHT  /* ... its weights       */
} spl_field;

/* What spl_status.index counts. */
typedef enum spl_item {
  SPL_ITEM_NONE = 0,
  SPL_ITEM_POINT,         /* a point (0-based)                                */
  SPL_ITEM_SEGMENT,       /* a segment: from point index to point index + 1   */
  SPL_ITEM_KNOT,          /* a knot                                           */
  SPL_ITEM_END,           /* an end: 0 the first, 1 the last                  */
  SPL_ITEM_ELEMENT,       /* an element of an input array (a batch's t)       */
  SPL_ITEM_KEY            /* a key of a keyframe curve (0-based)              */
} spl_item;

#define SPL_NO_COORD ((size_t)-1)
#define SPL_MSG_SIZE 160

/* A failure as data: the fields say what is wrong and where, so that a
** caller (the Lua binding, a host's editor) builds its own words from them;
** message says it in English for C callers. */
typedef struct spl_status {
  spl_code code;
  spl_field field;           /* which input is wrong                        */
  spl_item item;             /* what index counts                           */
  size_t index;              /* 0-based point, segment, knot, end, element  */
  size_t coord;              /* 0-based coordinate, or SPL_NO_COORD         */
  double value;              /* the offending number, when there is one     */
  size_t subject;            /* message[0 .. subject-1] is the input's name
                                ("first end", "tension"); 0: none           */
  char message[SPL_MSG_SIZE];/* e.g. "segment 4 has zero length: points 4
                                and 5 coincide"                             */
} spl_status;

/* A static string naming the code ("zero-length segment"). Never NULL. */
SPL_API const char *spl_strerror (spl_code code);

/* ------------------------------------------------------------------------
** Options
** ---------------------------------------------------------------------- */

/* How the segment parameter lengths t_{k+1} are made (docs/math.md,
** "Parameterisations"). */
typedef enum spl_param {
  SPL_PARAM_CHORD = 0,     /* |P_{k+1} - P_k|                 (default) */
  SPL_PARAM_UNIFORM,       /* 1                                         */
  SPL_PARAM_CENTRIPETAL,   /* |P_{k+1} - P_k|^(1/2)                      */
  SPL_PARAM_POWER,         /* |P_{k+1} - P_k|^alpha, alpha >= 0          */
  SPL_PARAM_LENGTHS,       /* opts.lengths: n-1 positive lengths         */
  SPL_PARAM_KNOTS          /* opts.knots: n strictly increasing knots,
                              T_n - T_1 finite (every param's knots) */
} spl_param;

/* End conditions (docs/math.md, "End rows"). Each non-cyclic one is a row
**     a P'_end + b P'_neighbour = r
** with end = 1, neighbour = 2 at the first end and end = n, neighbour = n-1
** at the last. SPL_END_PERIODIC and SPL_END_ANTICYCLIC close the curve and
** must be given at both ends. */
typedef enum spl_end_kind {
  SPL_END_NATURAL = 0,  /* P'' = 0                                (default) */
  SPL_END_CLAMPED,      /* P'_end = value                                    */
  SPL_END_SECOND,       /* P''_end = value                                   */
  SPL_END_NOTAKNOT,     /* P''' continuous at P_2 (P_{n-1})                  */
  SPL_END_ROW,          /* a P'_end + b P'_neighbour = value                 */
  SPL_END_PERIODIC,     /* P_n = P_1; P', P'' continuous across the wrap     */
  SPL_END_ANTICYCLIC    /* P'_n = -P'_1, P''_n = -P''_1                      */
} spl_end_kind;

typedef struct spl_end {
  spl_end_kind kind;
  const double *value;  /* d doubles for CLAMPED, SECOND and ROW (borrowed
                           during the fit only); ignored otherwise */
  double a, b;          /* the row's coefficients, for SPL_END_ROW */
} spl_end;

/* What evaluation does outside [T_1, T_n] on a non-periodic spline. A
** periodic spline always wraps. */
typedef enum spl_extrap {
  SPL_EXTRAP_CUBIC = 0, /* the end segment's cubic continues      (default) */
  SPL_EXTRAP_LINEAR,    /* the end tangent line                              */
  SPL_EXTRAP_CLAMP,     /* the end point, derivatives 0                      */
  SPL_EXTRAP_NAN,       /* NaN in every output                               */
  SPL_EXTRAP_ERROR      /* SPL_EDOMAIN, outputs untouched                    */
} spl_extrap;

/* How the tangents are made (docs/math.md, "The C2 tangents" and "Local
** rules"). Every rule gives the same kind of spline, evaluated by the same
** code; only the tangents differ.
**   C2          the global C2 spline: one tridiagonal solve, all ends
**   CATMULLROM  non-uniform Catmull-Rom, P'_k = (h_k D_{k-1} + h_{k-1} D_k)
**               / (h_{k-1} + h_k); ends from the end conditions, each
**               meaning what it says on the end's segments (not-a-knot:
**               P''' continuous at the second knot)
**   CARDINAL    (1 - tension) times Catmull-Rom
**   KB          Kochanek-Bartels (tension, continuity, bias): continuity
**               != 0 makes a point's arriving and leaving tangents differ
**   AKIMA       Akima (1970), per coordinate, as SciPy's Akima1DInterpolator
**   MAKIMA      modified Akima, per coordinate
**   PCHIP       monotone Fritsch-Butland, per coordinate, as SciPy's
**               PchipInterpolator (its own one-sided end formula)
**   GIVEN       the tangents in opts.tangents (plain Hermite interpolation)
**   FINITEDIFF  the mean of the two neighbouring slopes, (D_{k-1} + D_k) / 2
**               (the "finite difference" tangent); ends from the end rows
** spl_rule_info_of describes each. AKIMA, MAKIMA and PCHIP use their own
** end formulas and GIVEN has its tangents: for these rules the ends must
** be SPL_END_NATURAL (the default: none asked for) or SPL_END_PERIODIC;
** any other is SPL_EARG. Every rule but C2 rejects SPL_END_ANTICYCLIC. */
typedef enum spl_rule {
  SPL_RULE_C2 = 0,
  SPL_RULE_CATMULLROM,
  SPL_RULE_CARDINAL,
  SPL_RULE_KB,
  SPL_RULE_AKIMA,
  SPL_RULE_MAKIMA,
  SPL_RULE_PCHIP,
  SPL_RULE_GIVEN,
  SPL_RULE_FINITEDIFF
} spl_rule;

typedef struct spl_fit_opts {
  spl_param param;
  double alpha;            /* SPL_PARAM_POWER */
  const double *lengths;   /* SPL_PARAM_LENGTHS: n-1 doubles (borrowed) */
  const double *knots;     /* SPL_PARAM_KNOTS: n doubles (borrowed) */
  double t0;               /* the first knot for every param but KNOTS */
  spl_end first, last;
  spl_extrap extrapolate;
  spl_rule rule;
  double tension, continuity, bias;  /* CARDINAL (tension) and KB */
  const double *tangents;     /* GIVEN: n*d leaving tangents (borrowed) */
  const double *tangents_in;  /* GIVEN: n*d arriving ones, or NULL: same */
} spl_fit_opts;

/* Chord lengths, natural ends, cubic extrapolation, t0 = 0, the C2 rule. */
SPL_API spl_fit_opts spl_fit_opts_default (void);

/* ------------------------------------------------------------------------
** What each option value is: one descriptor per tangent rule and per end
** kind, read by the core, the Lua binding and the Lua layer alike (so a
** new rule is one rule function and one row of the core's table). Each
** call returns NULL for a value outside its enum, so a caller can list
** them all by counting up from 0.
** ---------------------------------------------------------------------- */

typedef struct spl_rule_info {
  const char *name;     /* "c2", "catmullrom", ... as the Lua module spells it */
  int local;            /* 1: a tangent reads only nearby points; 0: the C2
                           solve couples them all */
  size_t reach;         /* local rules: how many segments on each side of a
                           point its tangent reads */
  size_t min_points;    /* the fewest points it fits */
  int own_ends;         /* makes its own end tangents: of the end conditions
                           only SPL_END_PERIODIC applies */
  int anticyclic;       /* accepts SPL_END_ANTICYCLIC */
  int split;            /* a point's arriving and leaving tangents may differ */
} spl_rule_info;

typedef struct spl_end_info {
  const char *name;     /* "natural", "tangent" (clamped), "second",
                           "notaknot", "row", "periodic", "anticyclic" */
  const char *key;      /* the name of its value ("tangent", "second", "r"),
                           NULL when it carries none */
  int both;             /* closes the curve: must be given at both ends */
} spl_end_info;

SPL_API const spl_rule_info *spl_rule_info_of (spl_rule rule);
SPL_API const spl_end_info *spl_end_info_of (spl_end_kind kind);
/* "chord", "uniform", "centripetal", "alpha", "lengths", "knots"; NULL
** for an unknown value. */
SPL_API const char *spl_param_name (spl_param param);
/* "cubic", "linear", "clamp", "nan", "error"; NULL for an unknown value. */
SPL_API const char *spl_extrap_name (spl_extrap extrap);

/* ------------------------------------------------------------------------
** Building
** ---------------------------------------------------------------------- */

typedef struct spl_spline spl_spline;

/* The allocator hook, with lua_Alloc's shape: nsize == 0 frees ptr and
** returns NULL; otherwise it (re)allocates ptr from osize to nsize bytes.
** The returned block must be aligned for double. A NULL hook means
** realloc/free. */
typedef void *(*spl_alloc_fn) (void *ud, void *ptr, size_t osize,
                               size_t nsize);

/* Bytes needed for a spline of n points of dimension d (this includes the
** scratch the fit needs, so a placed fit allocates nothing). 0 when n < 2,
** d < 1, or the size overflows size_t. */
SPL_API size_t spl_size (size_t n, size_t d);

/* Fit n points of dimension d (row-major, copied) and return a new spline
** in *out, allocated with alloc(ud, ...). On failure *out is NULL, nothing
** stays allocated and st (if not NULL) says why.
** @return SPL_OK, SPL_ENOMEM, SPL_EARG, SPL_ENONFINITE, SPL_EZEROLEN,
**         SPL_EKNOTS, SPL_EPERIODIC, SPL_ESINGULAR, SPL_ESIZE */
SPL_API spl_code spl_fit (const double *points, size_t n, size_t d,
                          const spl_fit_opts *opts, spl_alloc_fn alloc,
                          void *ud, spl_spline **out, spl_status *st);

/* Free a spline made by spl_fit (through the hook it was made with). NULL
** and placed splines are ignored. */
SPL_API void spl_free (spl_spline *s);

/* Lay out an empty spline for n points of dimension d in caller memory:
** mem must hold spl_size(n, d) bytes and be aligned for double. The spline
** owns nothing; the caller frees mem when done. Write the points through
** spl_points_buffer, then call spl_solve.
** @return SPL_OK, SPL_EARG, SPL_ESIZE */
SPL_API spl_code spl_place (void *mem, size_t memsize, size_t n, size_t d,
                            spl_spline **out, spl_status *st);

/* The n*d doubles of a placed spline's points, to be written before
** spl_solve (or changed before a new spl_solve). */
SPL_API double *spl_points_buffer (spl_spline *s);

/* Fit the spline to its own points with opts: knots, tangents and segment
** coefficients. Uses only the spline's block. On failure the spline is left
** unsolved (evaluation answers SPL_ESTATE), never half-built.
** @return as spl_fit, without SPL_ENOMEM */
SPL_API spl_code spl_solve (spl_spline *s, const spl_fit_opts *opts,
                            spl_status *st);

/* Copy the solved spline s into mem (spl_size(n, d) bytes, aligned for
** double) as a placed spline that owns nothing: the way to move a spline
** into memory of your own (a plain memcpy would also copy the allocator
** of a spline made by spl_fit), or to bake it into an asset that
** spl_attach reads back. @return SPL_OK, SPL_EARG, SPL_ESTATE, SPL_ESIZE */
SPL_API spl_code spl_copy (const spl_spline *s, void *mem, size_t memsize,
                           spl_spline **out, spl_status *st);

/* The spline that spl_copy wrote into mem (memsize bytes, aligned for
** double), in this process or in another one running the same build of the
** library (a block records its version and layout, not a portable format):
** for engines that bake splines offline and only evaluate at run time.
** Every field is checked (shape, size, option values, finite and strictly
** increasing knots, finite points and tangents, bounded segments) and the
** segment index is rebuilt in place, so bytes that are not such a spline
** give SPL_EARG or SPL_ESIZE, never a crash. The spline owns nothing.
** @return SPL_OK, SPL_EARG, SPL_ESIZE */
SPL_API spl_code spl_attach (void *mem, size_t memsize, spl_spline **out,
                             spl_status *st);

/* The n knots a fit with these options would use, without fitting: the
** segment lengths are then knots[k+1] - knots[k]. Useful to script end
** conditions that depend on the lengths. */
SPL_API spl_code spl_knots_for (const double *points, size_t n, size_t d,
                                const spl_fit_opts *opts, double *knots,
                                spl_status *st);

/* ------------------------------------------------------------------------
** Editing a solved spline
**
** An edit gives the same spline as a fresh fit of the edited points with
** the same options. Under a local rule (every rule but C2) it recomputes
** only the tangents and coefficients near the edit: O(1) rule evaluations,
** plus O(n) additions when chord-like knots must be summed again. Under C2
** it solves the whole system again: O(n). An edit that fails leaves the
** spline as it was.
**
** k is 0-based. Under SPL_PARAM_KNOTS and SPL_PARAM_LENGTHS the knots are
** the user's: an inserted point needs its knot, strictly between its
** neighbours' (elsewhere knot is ignored). Under SPL_RULE_GIVEN an inserted
** point needs its tangent (d doubles; elsewhere ignored, may be NULL). On a
** periodic spline points 0 and n-1 are one point: setting either moves
** both, points are inserted at 1..n-1 and removed at 1..n-2.
** ---------------------------------------------------------------------- */

typedef enum spl_edit_op {
  SPL_EDIT_SET = 0,
  SPL_EDIT_INSERT,
  SPL_EDIT_REMOVE
} spl_edit_op;

/* The 0-based positions k that an edit of s takes, *lo..*hi: set 0..n-1;
** insert 0..n (1..n-1 periodic); remove 0..n-1 (1..n-2 periodic).
** @return SPL_OK, SPL_EARG (s NULL, op unknown, or a remove that would
**         leave fewer points than the rule needs), SPL_ESTATE */
SPL_API spl_code spl_edit_range (const spl_spline *s, spl_edit_op op,
                                 size_t *lo, size_t *hi, spl_status *st);

/* Move point k to p (d doubles). */
SPL_API spl_code spl_set_point (spl_spline *s, size_t k, const double *p,
                                spl_status *st);

/* A copy of src with p inserted before point k (k = n appends) or with
** point k removed, placed in mem (spl_size(n+1, d) or spl_size(n-1, d)
** bytes). src is not changed. */
SPL_API spl_code spl_insert_into (const spl_spline *src, size_t k,
                                  const double *p, double knot,
                                  const double *tangent, void *mem,
                                  size_t memsize, spl_spline **out,
                                  spl_status *st);
SPL_API spl_code spl_remove_into (const spl_spline *src, size_t k,
                                  void *mem, size_t memsize,
                                  spl_spline **out, spl_status *st);

/* The same for a spline made by spl_fit, through its own allocator: on
** success *sp is the edited spline (the old one is freed); on failure *sp
** is unchanged. SPL_ESIZE for a placed spline (use the _into calls). */
SPL_API spl_code spl_insert (spl_spline **sp, size_t k, const double *p,
                             double knot, const double *tangent,
                             spl_status *st);
SPL_API spl_code spl_remove (spl_spline **sp, size_t k, spl_status *st);

/* ------------------------------------------------------------------------
** Evaluating (never allocates, never writes to the spline)
** ---------------------------------------------------------------------- */

/* A caller-owned hint: the segment of the last lookup. It makes ordered
** sweeps O(1) per point; a stale or zeroed cursor is always safe. One
** cursor per thread. */
typedef struct spl_cursor {
  size_t seg;
} spl_cursor;

#define SPL_CURSOR_INIT {0}

/* The order-th derivative (0 = the point, 1..3) at global parameter t into
** out[0..d-1]. cur may be NULL (binary search).
** @return SPL_OK, SPL_EARG (order outside 0..3), SPL_EDOMAIN (t not
**         finite, or outside the domain with SPL_EXTRAP_ERROR), SPL_ESTATE */
SPL_API spl_code spl_eval (const spl_spline *s, double t, int order,
                           double *out, spl_cursor *cur, spl_status *st);

/* The point and its derivatives of orders 1..maxorder at t, into
** out[0..(maxorder+1)*d-1] (value first). */
SPL_API spl_code spl_eval_upto (const spl_spline *s, double t, int maxorder,
                                double *out, spl_cursor *cur,
                                spl_status *st);

/* spl_eval at m parameters ts[0..m-1] into out[0..m*d-1], with the
** caller's cursor (may be NULL): a sweep that goes on where the last one
** stopped, say the next frame's, starts at the right segment. Fastest
** when ts is sorted. On error st->index names the parameter. */
SPL_API spl_code spl_eval_many_cur (const spl_spline *s, const double *ts,
                                    size_t m, int order, double *out,
                                    spl_cursor *cur, spl_status *st);

/* spl_eval_many_cur without a cursor (cur = NULL): the same values. */
SPL_API spl_code spl_eval_many (const spl_spline *s, const double *ts,
                                size_t m, int order, double *out,
                                spl_status *st);

/* spl_eval_many into floats, for the buffers engines upload: point i's d
** values, each computed in double and rounded to float, go to
** out[i*stride .. i*stride + d-1]; the other floats of each stride (an
** interleaved vertex's colour, texture coordinates) are not touched.
** stride counts floats, not bytes, and is at least d. cur may be NULL.
** @return as spl_eval_many; SPL_EARG also for stride < d, SPL_ESIZE when
**         m strides overflow size_t */
SPL_API spl_code spl_eval_many_float (const spl_spline *s, const double *ts,
                                      size_t m, int order, float *out,
                                      size_t stride, spl_cursor *cur,
                                      spl_status *st);

/* The segment (0-based) that evaluation at t uses, and tau = t - T_k after
** wrapping or clamping into the domain. */
SPL_API spl_code spl_locate (const spl_spline *s, double t, size_t *seg,
                             double *tau, spl_cursor *cur, spl_status *st);

/* ------------------------------------------------------------------------
** Geometry (never allocates; splines of d <= 64)
** ---------------------------------------------------------------------- */

/* The arc length between t0 and t1 (either order, both in the domain).
** Each segment is split where its speed has extrema (docs/math.md, "Arc
** length"): in 1-D the length is then the exact total variation, in d >= 2
** adaptive 8-point Gauss-Legendre over the pieces. Error below 1e-12 of
** the length of the segments the range touches (so relative 1e-12 for
** the whole curve); measured at most 3e-15. From T_1 it never decreases
** in t and at a knot equals the table's entry.
** @return SPL_OK, SPL_EDOMAIN, SPL_ESTATE, SPL_EARG */
SPL_API spl_code spl_length (const spl_spline *s, double t0, double t1,
                             double *len, spl_status *st);

/* Cumulative arc length at each knot into cum[0..n-1] (cum[0] = 0,
** cum[n-1] the whole length, summed with compensation; never decreasing):
** the table spl_at_length searches. Same bound as spl_length. */
SPL_API spl_code spl_length_table (const spl_spline *s, double *cum,
                                   spl_status *st);

/* The t at which the arc length from T_1 is L, with cum from
** spl_length_table and W = cum[n-1] the curve's length: binary search in
** the table, then Newton's method safeguarded by bisection inside one cell
** of the quadrature, so that spl_length(T_1, t) is L within 8 DBL_EPSILON
** W. The ends: L within 4 DBL_EPSILON W of 0 gives T_1 exactly, within
** that of W gives T_n exactly, whatever zero-length segments (a hold) lie
** next to them; elsewhere a distance held over a stretch of zero length
** gives the stretch's first t. L outside [-4 DBL_EPSILON W, W + 4
** DBL_EPSILON W] is SPL_EDOMAIN (field SPL_FIELD_DISTANCE, value L; the
** message prints both numbers to 17 digits).
** @return SPL_OK, SPL_EDOMAIN, SPL_ESTATE, SPL_EARG */
SPL_API spl_code spl_at_length (const spl_spline *s, const double *cum,
                                double L, double *t, spl_status *st);

/* The exact axis-aligned box of segment k (k < n-1), or of the whole curve
** (k = (size_t)-1): lo[d], hi[d], from the roots of the derivative. */
SPL_API spl_code spl_bounds (const spl_spline *s, size_t k, double *lo,
                             double *hi, spl_status *st);

/* The nearest point without a hierarchy: spl_closest_opts(s, NULL, q,
** NULL, t, dist, NULL, st), the same query and the same answer, kept as
** the short form. boxes is NULL (every segment is solved) or what
** spl_boxes filled: then groups and segments whose box is farther than the
** best so far are skipped, which changes the work, not the answer. For
** long curves, a range or a hint: spl_closest_opts with a hierarchy.
** @return as spl_closest_opts */
SPL_API spl_code spl_closest (const spl_spline *s, const double *q,
                              const double *boxes, double *t, double *dist,
                              spl_status *st);

/* Every segment's box (lo[d] then hi[d]), then one box per group of 32
** segments, into boxes[spl_boxes_size(n, d)]: the box list spl_closest
** prunes with (a flat list, O(n) per query; spl_bvh_build's hierarchy is
** the O(log n) one). */
SPL_API size_t spl_boxes_size (size_t n, size_t d);
SPL_API spl_code spl_boxes (const spl_spline *s, double *boxes,
                            spl_status *st);

/* The curvature at t (d >= 2), and for d = 2 the signed curvature (positive
** turning left) into *signed_k (may be NULL). @return SPL_OK, SPL_EARG
** (d = 1), SPL_EDOMAIN */
SPL_API spl_code spl_curvature (const spl_spline *s, double t, double *k,
                                double *signed_k, spl_status *st);

/* For a 1-D spline y(x): every t in the domain where the spline equals y,
** ascending, into ts[0..cap-1]; *count is how many there are (it may
** exceed cap: call again with more room). A segment equal to y all along
** gives its start. @return SPL_OK, SPL_EARG (d != 1), SPL_ENONFINITE */
SPL_API spl_code spl_roots (const spl_spline *s, double y, double *ts,
                            size_t cap, size_t *count, spl_status *st);

/* For a 1-D spline: the integral from t0 to t1 (both in the domain; t1 < t0
** gives the negative), exact for the piecewise cubic. */
SPL_API spl_code spl_integral (const spl_spline *s, double t0, double t1,
                               double *I, spl_status *st);

/* The bending energy between t0 and t1 (either order, both in the domain):
** the integral of |P''(t)|^2 dt, exact for the piecewise cubic (a closed
** form per segment). It measures a curve's fairness under its own
** parameterisation; for y(x), the integral of y''(x)^2 dx.
** @return SPL_OK, SPL_EDOMAIN, SPL_ESTATE, SPL_EARG, SPL_ENONFINITE (the
**         energy exceeds DBL_MAX) */
SPL_API spl_code spl_energy (const spl_spline *s, double t0, double t1,
                             double *E, spl_status *st);

/* The largest curvature between t0 and t1 (either order, both in the
** domain) into *k, and the t where it is into *t: per segment, the best of
** a grid and of the speed's minima, refined by golden-section search to
** 1e-9 in t (or to the resolution of t near it). A 1-D spline y(t) gives
** the curvature of its graph (t, y(t)). Where the tangent vanishes (a
** cusp) the curvature is unbounded: *k = inf.
** @return SPL_OK, SPL_EDOMAIN, SPL_ESTATE, SPL_EARG (d > 64) */
SPL_API spl_code spl_max_curvature (const spl_spline *s, double t0,
                                    double t1, double *t, double *k,
                                    spl_status *st);

/* ------------------------------------------------------------------------
** Reading a spline (pointers stay valid while the spline lives)
** ---------------------------------------------------------------------- */

SPL_API size_t spl_count (const spl_spline *s);       /* n */
SPL_API size_t spl_dim (const spl_spline *s);         /* d */
SPL_API int spl_is_solved (const spl_spline *s);
SPL_API void spl_domain (const spl_spline *s, double *t_first,
                         double *t_last);
SPL_API const double *spl_knots (const spl_spline *s);    /* n doubles */
SPL_API const double *spl_points (const spl_spline *s);   /* n*d doubles */
/* The tangent leaving each point (start tangent of segment k) and the one
** arriving (end tangent of segment k-1). They are equal for the C2 rule;
** tangent rules such as Kochanek-Bartels make them differ. n*d doubles. */
SPL_API const double *spl_tangents_out (const spl_spline *s);
SPL_API const double *spl_tangents_in (const spl_spline *s);
/* Segment k's coefficients B_1..B_4 (each d doubles, 4*d in all) into B,
** in tau = t - T_k: the polynomial evaluation uses.
** @return SPL_OK, SPL_EARG (k >= n-1, NULL, or not solved) */
SPL_API spl_code spl_coeffs (const spl_spline *s, size_t k, double *B);
SPL_API spl_param spl_param_of (const spl_spline *s);
SPL_API spl_rule spl_rule_of (const spl_spline *s);
SPL_API spl_end_kind spl_end_of (const spl_spline *s, int last);
SPL_API spl_extrap spl_extrap_of (const spl_spline *s);

/* The options that rebuild s from spl_points(s): spl_fit(spl_points(s), n,
** d, &opts, ...) gives the same spline. Pointers in opts (knots, end
** values, given tangents) point into s. Scripted pieces appear as the data
** they produced: explicit knots, end rows, given tangents. */
SPL_API void spl_recipe (const spl_spline *s, spl_fit_opts *opts);

/* ------------------------------------------------------------------------
** Smoothing (docs/math.md, "Smoothing splines")
**
** For measured points (a mouse or touch trail, a sensor log): the cubic
** smoothing spline S with knots T_i (from opts.param or opts.knots, as a
** fit makes them) minimising
**
**     sum_i w_i |P_i - S(T_i)|^2 + lambda * integral |S''(t)|^2 dt
**
** over the cubic splines with those knots, natural on an open curve and
** periodic on a closed one, for all d coordinates at once with one lambda.
** lambda means what it means to SciPy's make_smoothing_spline.
**
** The result is an ordinary spline: its points are S(T_i), its tangents
** S'(T_i), and it is exactly the natural (periodic) C2 spline through those
** points at those knots. Its recipe is that fit (the knots fixed, the C2
** rule), so every method, spl_copy, spl_recipe and every edit work on it:
** an edit afterwards edits the interpolating spline of the smoothed
** points, it does not smooth again.
**
** Of spl_fit_opts, smoothing reads param, alpha, lengths, knots, t0 and
** extrapolate; the ends must be natural at both ends (the default) or
** periodic at both (the last point equal to the first, as a fit needs;
** weights then has n entries too, the last equal to the first), and the
** rule C2 (the default): anything else is SPL_EARG.
**
** Repeated knots (opts.knots nondecreasing, or knots within
** sopts.tie_tolerance of the first of their run) are observations at one
** knot: the sum above runs over every observation, which is the smoothing
** of the distinct knots with the summed weight W_j and the weighted mean
** point (plus a constant). The spline then has the distinct knots (the
** first of each run), fewer points than given (spl_count); GCV and CV
** count every observation of nonzero weight.
** ---------------------------------------------------------------------- */

typedef enum spl_smooth_mode {
  SPL_SMOOTH_GCV = 0,   /* lambda minimising generalised cross-validation,
                           n RSS / (n - tr A)^2 with the unweighted RSS, as
                           SciPy (default) */
  SPL_SMOOTH_LAMBDA,    /* opts.lambda: a finite number >= 0 */
  SPL_SMOOTH_RESIDUAL,  /* the lambda whose weighted residual sum of squares
                           is opts.residual (Reinsch's form): between 0 and
                           that of the weighted least-squares straight line
                           (periodic: the weighted mean) */
  SPL_SMOOTH_CV,        /* lambda minimising ordinary leave-one-out
                           cross-validation, sum_i w_i ((P_i - S(T_i)) /
                           (1 - A_ii))^2 over the observations (at a
                           repeated knot A_ii is w_i / W_j of the knot's) */
  SPL_SMOOTH_DOF        /* the lambda with tr A = opts.dof: 2 < dof <= the
                           distinct knots of nonzero weight (periodic:
                           1 < dof) */
} spl_smooth_mode;

typedef struct spl_smooth_opts {
  spl_smooth_mode mode;
  double lambda;           /* SPL_SMOOTH_LAMBDA */
  double residual;         /* SPL_SMOOTH_RESIDUAL */
  const double *weights;   /* n finite weights >= 0, at least 3 of them not
                              0 and none of those below 1e-16 times the
                              largest (borrowed), or NULL: all 1. A point
                              of weight 0 is only a knot. */
  double dof;              /* SPL_SMOOTH_DOF */
  double tie_tolerance;    /* knots within this of the first of their run
                              are one knot: a finite number >= 0 (0: equal
                              knots only) */
} spl_smooth_opts;

/* What a smoothing chose and what it gives. n below counts the
** observations of nonzero weight (on a closed curve the closing point is
** point 1). */
typedef struct spl_smooth_info {
  double lambda;    /* the lambda used; HUGE_VAL for the straight-line
                       (periodic: weighted-mean) limit; 0 also where it
                       is below the doubles (it scales as w T^3: knots
                       spanning 1e-110, say), dof then says how smooth */
  double gcv;       /* n RSS / (n - dof)^2, RSS = sum_i |P_i - S(T_i)|^2
                       unweighted; NaN (0 / 0) where the spline
                       interpolates to working precision: lambda = 0, or
                       below about 1e-12 w h^3 (the smallest weight and
                       segment), unless knots repeat */
  double dof;       /* the effective degrees of freedom, tr A: the
                       distinct knots of nonzero weight at lambda = 0, 2
                       (periodic 1) in the limit */
  double residual;  /* sum_i w_i |P_i - S(T_i)|^2 (HUGE_VAL beyond the
                       largest double) */
  double cv;        /* sum_i w_i ((P_i - S(T_i)) / (1 - A_ii))^2; NaN
                       where gcv is */
} spl_smooth_info;

/* GCV, lambda 0, residual 0, weights NULL, dof 0, tie_tolerance 0. */
SPL_API spl_smooth_opts spl_smooth_opts_default (void);

/* Bytes of caller memory spl_smooth_solve needs beside a block of
** spl_size(n, d) bytes for smoothing n points of dimension d with these
** fit options (NULL: the defaults); 0 when the block suffices (open curves
** of dimension 6 or more). 0 also when the size overflows: then
** spl_size(n, d) is 0 too. */
SPL_API size_t spl_smooth_scratch_size (size_t n, size_t d,
                                        const spl_fit_opts *opts);

/* The same for these options, knots that may repeat included: more than
** spl_smooth_scratch_size (when the dimension is small) if they may:
** opts->knots not increasing, a length of 0, sopts->tie_tolerance > 0, or
** a parameterisation by the points' distances (chord, the default;
** centripetal; a power above 0), whose knots repeat where two consecutive
** points coincide (the points are not known here; spl_smooth, which has
** them, asks for the room only when they do). */
SPL_API size_t spl_smooth_scratch_size_for (size_t n, size_t d,
                                            const spl_fit_opts *opts,
                                            const spl_smooth_opts *sopts);

/* Smooth n points of dimension d (row-major, copied) into a new spline in
** *out, allocated with alloc(ud, ...) (the block, and the scratch when
** spl_smooth_scratch_size asks for some, freed before returning). info
** may be NULL. On failure *out is NULL, nothing stays allocated and st
** says why.
** @return SPL_OK, SPL_ENOMEM, SPL_EARG, SPL_ENONFINITE, SPL_EZEROLEN,
**         SPL_EKNOTS, SPL_EPERIODIC, SPL_ESINGULAR, SPL_ESIZE */
SPL_API spl_code spl_smooth (const double *points, size_t n, size_t d,
                             const spl_fit_opts *opts,
                             const spl_smooth_opts *sopts,
                             spl_alloc_fn alloc, void *ud, spl_spline **out,
                             spl_smooth_info *info, spl_status *st);

/* spl_solve's counterpart: smooth the points written into a placed
** spline's spl_points_buffer, replacing them with the smoothed ones.
** scratch: spl_smooth_scratch_size(n, d, opts) bytes aligned for double
** (may be NULL when that is 0), spl_smooth_scratch_size_for(n, d, opts,
** sopts) for knots that may repeat. No allocation. On success with repeated knots the spline
** has the distinct knots, fewer points than placed (its block keeps its
** size). On failure the spline is left unsolved.
** @return as spl_smooth, without SPL_ENOMEM */
SPL_API spl_code spl_smooth_solve (spl_spline *s, const spl_fit_opts *opts,
                                   const spl_smooth_opts *sopts,
                                   void *scratch, size_t scratch_size,
                                   spl_smooth_info *info, spl_status *st);

/* ------------------------------------------------------------------------
** Blending functions (docs/math.md, "Blending functions")
** ---------------------------------------------------------------------- */

/* F[0..3] = F_1..F_4 at local u for a segment of length h, or their
** order-th derivatives with respect to u (order 0..3).
** @return SPL_OK, SPL_EARG (order), SPL_ENONFINITE (u or h not finite) */
SPL_API spl_code spl_blend (double u, double h, int order, double F[4]);

/* ------------------------------------------------------------------------
** Engine geometry: nearest points in O(log n), crossings, frames with roll,
** up and closing, tessellation and ribbons. As everywhere: sizes are
** asked for first, memory is the caller's, nothing allocates, and a
** spline is only read (so threads may query one spline at once). d <= 64.
** ---------------------------------------------------------------------- */

/* A bounding-volume hierarchy over a spline's n-1 segments: every
** segment's exact box (spl_bounds), then the union of each eight, up to
** one root (a tree over index ranges: a curve's neighbouring segments are
** neighbours in space), with a record per segment of what solving it
** needs. spl_bvh_size(n, d) doubles (about (6.3 d + 7) n); 0 when
** n < 2, d < 1, d > 64 or on overflow. spl_bvh_build fills it in O(n).
** A hierarchy records the n and d it was built for and is refused by a
** spline of another shape; after any edit of the spline (a moved point
** too) build it again. */
SPL_API size_t spl_bvh_size (size_t n, size_t d);
SPL_API spl_code spl_bvh_build (const spl_spline *s, double *bvh,
                                spl_status *st);

/* What a nearest-point query may add. Zeroed: none. */
typedef struct spl_near_opts {
  const double *range;  /* NULL, or {t0, t1} with T_1 <= t0 <= t1 <= T_n:
                           the answer is the minimum over that interval
                           (its ends are candidates); no wrapping */
  const double *hint;   /* NULL, or a finite t, typically the previous
                           answer: its segment is solved first. The answer
                           is the same; the work is less when the query
                           moved little. Wrapped on a closed curve, clamped
                           into the domain and the range */
  int chain;            /* spl_closest_many: each query after the first is
                           hinted with the answer before it */
} spl_near_opts;

/* The nearest-point query (spl_closest is its short form, without a
** hierarchy or options). The point of the curve nearest to q[d], over the
** domain or o->range:
** its t, its distance and (point not NULL) the point itself, d doubles.
** The global minimum, exact up to rounding: bvh (from spl_bvh_build, or
** NULL to solve every segment) prunes every node whose box is farther
** than the best so far, and each remaining segment is solved exactly
** (Halley's method where its squared distance is provably convex, every
** root of the quintic otherwise). O(log n) on ordinary curves. Of
** equidistant points, the one of smallest t. o may be NULL.
** @return SPL_OK, SPL_EARG (bvh of another shape), SPL_ENONFINITE (q),
**         SPL_EDOMAIN (range not finite, t0 > t1 or outside the domain;
**         hint not finite) */
SPL_API spl_code spl_closest_opts (const spl_spline *s, const double *bvh,
                                   const double *q, const spl_near_opts *o,
                                   double *t, double *dist, double *point,
                                   spl_status *st);

/* spl_closest_opts for m points qs[m*d] into ts[m], dists[m] and (if not
** NULL) points[m*d]. On a failure st->index is the query's. */
SPL_API spl_code spl_closest_many (const spl_spline *s, const double *bvh,
                                   const double *qs, size_t m,
                                   const spl_near_opts *o, double *ts,
                                   double *dists, double *points,
                                   spl_status *st);

/* Every t in the domain where normal . P(t) = c (normal: d doubles, not
** all zero): a plane in 3-D, a line in 2-D, a value in 1-D. Ascending
** into ts[0..cap-1]; *count is how many there are (it may exceed cap:
** call again with more room). Roots of one cubic per segment, exact up to
** rounding; bvh (or NULL) skips every subtree whose box the plane misses.
** A crossing at a knot is reported once, so is the closing point of a
** closed curve; a stretch of segments lying in the plane is reported once,
** by its start. @return SPL_OK, SPL_EARG, SPL_ENONFINITE */
SPL_API spl_code spl_crossings (const spl_spline *s, const double *bvh,
                                const double *normal, double c, double *ts,
                                size_t cap, size_t *count, spl_status *st);

/* A frame (a pose on the curve): the unit tangent T, the normal N and the
** binormal B = T x N.
** For d = 2 the third coordinates are 0, N is the left normal and B is
** (0, 0, 1). */
typedef struct spl_pose {
  double t;
  double point[3], tangent[3], normal[3], binormal[3];
} spl_pose;

typedef enum spl_closing {
  SPL_CLOSE_AUTO = 0,  /* closed frames on a periodic curve    (default) */
  SPL_CLOSE_NO,        /* the plain RMF, also on a periodic curve         */
  SPL_CLOSE_YES        /* closed frames; SPL_EARG on an open curve        */
} spl_closing;

/* How frames are made (d = 3; a 2-D curve's frames take none but closed).
** Zeroed: rotation-minimising frames from the Frenet normal, closed on a
** periodic curve. docs/math.md, "Frames: roll, up and closing". */
typedef struct spl_frame_opts {
  const double *normal;    /* the first frame's normal (3 doubles), made
                              perpendicular to the first tangent; NULL: the
                              Frenet normal there, or on a straight stretch
                              the x (or y) axis made perpendicular */
  const double *up;        /* NULL, or 3 doubles: every normal is up made
                              perpendicular to the tangent; where less than
                              1e-6 of |up| is left (the tangent parallel to
                              up) the frame is carried from the last good
                              one by double reflection. Excludes normal;
                              frames made this way are not closed */
  const spl_spline *roll;  /* NULL, or a 1-D spline of roll angles (radians)
                              over the curve's domain (spl_roll_opts makes
                              the options of one through the curve's
                              points): an angle a turns N into
                              cos(a) N + sin(a) B */
  const double *angles;    /* NULL, or one more roll angle per frame: m for
                              spl_frames, 1 for spl_frame, count for
                              spl_ribbon */
  spl_closing closed;      /* closing (RMF on a periodic curve): the loop's
                              twist phi is spread as a roll of phi s / L, s
                              the arc length, so the last frame is the
                              first */
} spl_frame_opts;

/* The fit options of a roll spline for s: fit n angles (one per point of
** s; on a closed curve the last equal to the first) as a 1-D spline with
** these (s's knots, the C2 rule, natural ends, or periodic ones when s is
** periodic), and pass it as spl_frame_opts.roll. o->knots points into s. */
SPL_API void spl_roll_opts (const spl_spline *s, spl_fit_opts *o);

/* m frames at ts[0..m-1] (ascending; finite) into out[m]. The
** rotation-minimising frame is carried from each sample to the next by
** double reflection (Wang et al. 2008), so it depends on the samples: ask
** for enough of them. cum (spl_length_table) is needed for closed frames,
** may be NULL otherwise. Closing makes the last frame the first when ts
** run from T_1 to T_n. @return SPL_OK, SPL_EARG (d not 2 or 3, options),
** SPL_ENONFINITE (a vector), SPL_EDOMAIN (a t not finite) */
SPL_API spl_code spl_frames (const spl_spline *s, const double *cum,
                             const double *ts, size_t m,
                             const spl_frame_opts *o, spl_pose *out,
                             spl_status *st);

/* The frame at any t, for an object on the rail, through a table of the
** rotation-minimising frame at the knots (spl_frame_table_size(n)
** doubles, built once per spline and first normal: o's normal is read,
** its other fields are not), carried 8 steps per segment: agrees with
** spl_frames of many samples to the accuracy of the double reflection,
** and closes exactly. t wraps on a closed curve. In up mode table may be
** NULL. cum as for spl_frames. @return as spl_frames, and SPL_EDOMAIN for
** t outside an open curve's domain */
SPL_API size_t spl_frame_table_size (size_t n);
SPL_API spl_code spl_frame_table (const spl_spline *s,
                                  const spl_frame_opts *o, double *table,
                                  spl_status *st);
SPL_API spl_code spl_frame (const spl_spline *s, const double *cum,
                            const double *table, double t,
                            const spl_frame_opts *o, spl_pose *out,
                            spl_status *st);

/* m >= 2 samples evenly spaced in arc length, the first and the last at
** the domain's ends: their t into ts[m] and their points into points[m*d]
** (either may be NULL; the last point is P_n exactly). cum from
** spl_length_table. @return SPL_OK, SPL_EARG (m < 2) */
SPL_API spl_code spl_sample_length (const spl_spline *s, const double *cum,
                                    size_t m, double *ts, double *points,
                                    spl_status *st);

/* A polyline within distance tol of the curve: its points into
** points[cap*d] and their t into ts[cap] (either may be NULL); *count is
** how many there are (call with cap = 0 to learn it). Each segment is
** halved until the inner Bezier control points of every piece lie within
** tol of its chord (at most 40 levels). tol must be at least 1e-10 of the
** curve's size (its box's diagonal): below that rounding in the control
** points is of the order of tol. @return SPL_OK, SPL_EARG (tol) */
SPL_API spl_code spl_flatten (const spl_spline *s, double tol, double *ts,
                              double *points, size_t cap, size_t *count,
                              spl_status *st);

/* The curve cut at t (strictly inside the domain) into two splines that
** trace it exactly: the user's knots and given tangents, the pieces of s
** on either side (a new point at t, unless t is a knot). spl_split_size
** gives the two blocks' byte counts; spl_split places them in mem_left
** and mem_right (aligned for double) as placed splines that own nothing.
** @return SPL_OK, SPL_EDOMAIN (t), SPL_ESIZE (a block too small) */
SPL_API spl_code spl_split_size (const spl_spline *s, double t, size_t *left,
                                 size_t *right, spl_status *st);
SPL_API spl_code spl_split (const spl_spline *s, double t, void *mem_left,
                            size_t size_left, void *mem_right,
                            size_t size_right, spl_spline **left,
                            spl_spline **right, spl_status *st);

/* A ribbon for road and rail meshes (d = 2 or 3): the curve flattened to
** tol (spl_flatten), a frame at each point (spl_frames' options; closed
** frames on a closed curve), and the edges width/2 to either side: left =
** P + width/2 (N x T) in 3-D (left of forward T with N up), P + width/2 N
** in 2-D (N the left normal); right the other side. Into ts[cap],
** left[cap*d], right[cap*d]; *count is how many (cap = 0 first to learn
** it). A closed ribbon repeats its first edge points at the end.
** @return SPL_OK, SPL_EARG (width <= 0, tol, options) */
SPL_API spl_code spl_ribbon (const spl_spline *s, const double *cum,
                             double width, double tol,
                             const spl_frame_opts *o, double *ts,
                             double *left, double *right, size_t cap,
                             size_t *count, spl_status *st);

/* ------------------------------------------------------------------------
** Rotations and rotation splines (docs/math.md, "Rotation splines")
**
** A rotation is a unit quaternion q[4] = {x, y, z, w}, scalar last; q and
** -q are the same rotation. A rotation vector v[3] is the axis times the
** angle (radians). Matrices are 3x3 row-major, R v rotating column
** vectors. The angular rate is the body-frame angular velocity w with
** R^T dR/dt = [w]x, in radians per unit of time, the angular
** acceleration its derivative.
** ---------------------------------------------------------------------- */

/* q / |q| into out (may alias q). @return SPL_OK, SPL_ENONFINITE (a
** component; st->coord), SPL_EARG (q = 0 or NULL) */
SPL_API spl_code spl_quat_normalize (const double *q, double *out,
                                     spl_status *st);
/* out = a b: b first, then a (out may alias either). */
SPL_API void spl_quat_mul (const double *a, const double *b, double *out);
/* The inverse of a unit quaternion: its conjugate. */
SPL_API void spl_quat_inverse (const double *q, double *out);
/* out = R(q) v for a unit q (out may not alias v). */
SPL_API void spl_quat_rotate (const double *q, const double *v, double *out);
/* The matrix m[9] of a unit q. */
SPL_API void spl_quat_to_matrix (const double *q, double *m);
/* The rotation nearest a matrix by Shepperd's method, as SciPy's
** Rotation.from_matrix. @return SPL_OK, SPL_ENONFINITE */
SPL_API spl_code spl_quat_from_matrix (const double *m, double *q,
                                       spl_status *st);
/* The turn by angle about axis (normalised). @return SPL_OK,
** SPL_ENONFINITE, SPL_EARG (a zero axis) */
SPL_API spl_code spl_quat_from_axis_angle (const double *axis, double angle,
                                           double *q, spl_status *st);
/* Euler angles[len] in a sequence of len = 1..3 axes, as SciPy's
** from_euler: "XYZ" (capitals) intrinsic, turning about the turned axes,
** q = q_X q_Y q_Z; "xyz" extrinsic, about the fixed ones, q = q_z q_y q_x;
** no axis twice in a row. @return SPL_OK, SPL_EARG (an unknown sequence:
** SPL_FIELD_SEQUENCE), SPL_ENONFINITE */
SPL_API spl_code spl_quat_from_euler (const char *seq, const double *angles,
                                      double *q, spl_status *st);
/* The geodesic from a (h = 0) to b (h = 1) the short way round. */
SPL_API void spl_quat_slerp (const double *a, const double *b, double h,
                             double *out);
SPL_API void spl_quat_from_rotvec (const double *v, double *q);
/* The short way: the angle in [0, pi]. */
SPL_API void spl_quat_to_rotvec (const double *q, double *v);

typedef enum spl_rot_method {
  SPL_ROT_C2 = 0,   /* SciPy's RotationSpline: rotation vectors cubic in t,
                       rate and acceleration continuous       (default) */
  SPL_ROT_SQUAD,    /* Shoemake's spherical quadrangle interpolation      */
  SPL_ROT_SLERP     /* the geodesic between consecutive keys (C0)         */
} spl_rot_method;

typedef struct spl_rot_opts {
  spl_rot_method method;
  int periodic;             /* a closed loop: the last key the first */
  spl_extrap extrapolate;   /* SPL_EXTRAP_CLAMP (default) or _ERROR */
} spl_rot_opts;

typedef struct spl_rot spl_rot;

/* c2, open, clamped. */
SPL_API spl_rot_opts spl_rot_opts_default (void);
/* "c2", "squad", "slerp"; NULL for an unknown value. */
SPL_API const char *spl_rot_method_name (spl_rot_method m);

/* Bytes of the block of a spline of n keys (0 when n < 2 or on overflow),
** and of the scratch its fit needs beside it (0: none). */
SPL_API size_t spl_rot_size (size_t n);
SPL_API size_t spl_rot_scratch_size (size_t n, const spl_rot_opts *o);

/* Fit n keys: strictly increasing times[n] and quaternions quats[4n]
** (normalised, each taken the short way from the one before; both
** copied) into mem (spl_rot_size(n) bytes aligned for double), with
** scratch (spl_rot_scratch_size bytes aligned for double; NULL when 0).
** No allocation. o NULL: the defaults. A periodic spline's last key must
** be its first as a rotation (within 1e-9 radians).
** @return SPL_OK, SPL_EARG (n < 2, a zero quaternion, options),
** SPL_ENONFINITE, SPL_EKNOTS (times), SPL_EPERIODIC, SPL_ESINGULAR (the
** c2 rates do not converge), SPL_ESIZE (mem or scratch) */
SPL_API spl_code spl_rot_fit (const double *times, const double *quats,
                              size_t n, const spl_rot_opts *o, void *mem,
                              size_t memsize, void *scratch,
                              size_t scratch_size, spl_rot **out,
                              spl_status *st);

/* The rotation q[4], the angular rate w[3] and the angular acceleration
** a[3] at t (any output may be NULL). Outside the keys: the end rotation
** with rate and acceleration 0 (clamp) or SPL_EDOMAIN (error); a periodic
** spline wraps. Reads only: thread-safe, no allocation.
** @return SPL_OK, SPL_EARG (r NULL), SPL_EDOMAIN */
SPL_API spl_code spl_rot_eval (const spl_rot *r, double t, double *q,
                               double *w, double *a, spl_status *st);
/* The same at ts[m] into q[4m], w[3m], a[3m]; a failure names the
** element. */
SPL_API spl_code spl_rot_eval_many (const spl_rot *r, const double *ts,
                                    size_t m, double *q, double *w,
                                    double *a, spl_status *st);

SPL_API size_t spl_rot_count (const spl_rot *r);
SPL_API void spl_rot_domain (const spl_rot *r, double *t_first,
                             double *t_last);
SPL_API const double *spl_rot_times (const spl_rot *r);   /* n doubles */
/* The quaternions as given (4n doubles), and as interpolated:
** normalised, each the short way from the one before. */
SPL_API const double *spl_rot_quats (const spl_rot *r);
SPL_API const double *spl_rot_keys (const spl_rot *r);
SPL_API spl_rot_opts spl_rot_opts_of (const spl_rot *r);
/* How many iterations the c2 rates took (0 for the other methods). */
SPL_API size_t spl_rot_iterations (const spl_rot *r);

/* ------------------------------------------------------------------------
** Bezier control points (docs/math.md, "Bezier control points"). A
** segment of parameter length h from P_k to P_{k+1}, leaving P_k with
** tangent m_k and arriving at P_{k+1} with m_{k+1}, is the cubic Bezier
**     B0 = P_k,  B1 = P_k + h m_k / 3,  B2 = P_{k+1} - h m_{k+1} / 3,
**     B3 = P_{k+1},
** so both directions are exact up to rounding. ctrl holds m segments of
** four control points each, 4*m*d doubles: segment k's B0..B3 at
** ctrl[4*k*d ...], each d doubles.
** ---------------------------------------------------------------------- */

/* The control points of s's n-1 segments into ctrl[4*(n-1)*d]. Where the
** tangents leaving and arriving at a knot differ (a corner), the two
** segments' handles there are not collinear.
** @return SPL_OK, SPL_EARG (ctrl NULL), SPL_ESTATE */
SPL_API spl_code spl_bezier (const spl_spline *s, double *ctrl,
                             spl_status *st);

typedef struct spl_bezier_opts {
  const double *knots;    /* m+1 strictly increasing knots (borrowed), or
                             NULL: 0, 1, ..., m */
  double tol;             /* the largest gap accepted between a segment's
                             B3 and the next one's B0, per coordinate
                             (default 0: they must be equal); the knot's
                             point is the next segment's B0 */
  int periodic;           /* nonzero: the last segment ends at the first
                             one's start (within tol); the spline is
                             periodic (its recipe's ends) */
  spl_extrap extrapolate;
} spl_bezier_opts;

/* Uniform knots, tol 0, open, cubic extrapolation. */
SPL_API spl_bezier_opts spl_bezier_opts_default (void);

/* The spline tracing m >= 1 Bezier segments ctrl[4*m*d], laid out in
** placed memory for m+1 points (spl_place(mem, spl_size(m+1, d), m+1, d,
** ...)): points the segments' ends, tangents from their handles (the
** given rule, arriving and leaving tangents apart), knots uniform or
** opts->knots. Its recipe is a fit with the user's knots (or uniform
** ones) and the given rule. opts may be NULL (the defaults). On failure
** the spline is left unsolved.
** @return SPL_OK, SPL_EARG (shape, tol, a gap between segments: field
**         SPL_FIELD_POINTS, item the segment that ends, value the gap),
**         SPL_ENONFINITE (a control point, or a tangent that overflows),
**         SPL_EKNOTS, SPL_EPERIODIC */
SPL_API spl_code spl_bezier_solve (spl_spline *s, const double *ctrl,
                                   size_t m, const spl_bezier_opts *opts,
                                   spl_status *st);

/* spl_bezier_solve into a new spline from alloc(ud, ...) (NULL: realloc
** and free), as spl_fit: *out NULL on failure.
** @return as spl_bezier_solve, and SPL_ENOMEM, SPL_ESIZE */
SPL_API spl_code spl_from_bezier (const double *ctrl, size_t m, size_t d,
                                  const spl_bezier_opts *opts,
                                  spl_alloc_fn alloc, void *ud,
                                  spl_spline **out, spl_status *st);

/* ------------------------------------------------------------------------
** Sweeps: meshes along a path (d = 2 or 3). A profile is np 2-D points
** {x, y} in the frame at each point of the path: x to the right of travel
** (T x N, the binormal B), y up (N, the frame's normal); a vertex is
** P + scale (x B + y N). A 2-D path sweeps the profile's x into a strip in
** its plane (x = -w/2 is spl_ribbon's left edge); its normals are +-z.
** The rings: the path flattened to tol (spl_flatten's subdivision),
** halved further until the profile's reach r (the largest |p| times the
** largest scale) bent with the path stays within tol (path's departure +
** 2 r sin^2(a/4) <= tol, a the tangent's and the frame's turn over a
** piece), until a twisted profile edge e (the longest) stays within tol
** (e dphi / 4 <= tol, dphi the frame's turn about the tangent: twist,
** roll, up, closing counted at its bound pi over the loop), and until a
** varying scale is linear to tol. docs/math.md, "Sweeps".
** u is the arc length from the range's start, v the length along the
** unscaled profile; normals are smooth per vertex (across the profile from
** its shape, along the path from the neighbouring rings), split where the
** profile repeats a point, or at every profile point with hard. Triangles
** are counter-clockwise seen from outside: the side a closed profile given
** counter-clockwise (seen looking along the path) faces. On a closed path
** whose frames close the last ring is the first, bit for bit, but for u.
** Sizes first (spl_sweep_size), then spl_sweep into caller memory. No
** allocation; the spline is only read.
** ---------------------------------------------------------------------- */

typedef enum spl_profile_closing {
  SPL_PROFILE_AUTO = 0,  /* closed when the last point equals the first */
  SPL_PROFILE_OPEN,
  SPL_PROFILE_CLOSED     /* the first point repeats at the end (a seam)  */
} spl_profile_closing;

typedef enum spl_caps {
  SPL_CAPS_AUTO = 0,     /* caps on a closed profile swept along an open
                            path (or a range of a closed one), d = 3      */
  SPL_CAPS_NO,
  SPL_CAPS_YES           /* SPL_EARG for an open profile or a 2-D path    */
} spl_caps;

typedef struct spl_sweep_opts {
  spl_frame_opts frames;     /* as spl_frames; angles: one per ring         */
  spl_profile_closing closed_profile;
  spl_caps caps;             /* fan on a convex profile, ear clipping else  */
  int hard;                  /* split the normals at every profile point    */
  int uv_normalised;         /* u and v both in [0, 1]                      */
  const double *range;       /* NULL, or {l0, l1}: arc lengths from the
                                path's start, 0 <= l0 < l1 <= L: a clip,
                                its frames the whole path's (the normal
                                carried from T_1 over 8 steps a segment,
                                a loop's closing spread over the loop)     */
  double scale;              /* a constant factor; 0 (zeroed) means 1       */
  const spl_spline *scale_by;/* NULL, or a 1-D spline of the arc length
                                from the path's start (its domain covering
                                the range): a factor >= 0                   */
  const double *scales;      /* NULL, or one factor >= 0 per ring (the
                                rings spl_sweep_rings gives): what a caller
                                computed at the rings. The rings are placed
                                without them                                */
  double twist;              /* radians per unit of arc length from the
                                path's start, right-handed about T (as
                                roll); d = 3                                */
} spl_sweep_opts;

/* Zeroed options with scale 1. */
SPL_API spl_sweep_opts spl_sweep_opts_default (void);

typedef struct spl_sweep_sizes {
  size_t rings;              /* rings along the path                        */
  size_t ring_vertices;      /* vertices per ring                           */
  size_t vertices;           /* rings * ring_vertices + both caps'          */
  size_t triangles;          /* indices = 3 * triangles                     */
} spl_sweep_sizes;

/* Where spl_sweep writes: any pointer may be NULL (not written) but
** ring_t and ring_l. Doubles: positions[vertices * d], normals[vertices
** * 3], uvs[vertices * 2]. Floats (vertex buffers, as spl_eval_many_float):
** vertex i's position (d floats) at floats[i * stride + position_at], its
** normal (3) at + normal_at, its uv (2) at + uv_at; an offset of
** SPL_NO_COORD skips that attribute; the other floats are not touched.
** indices[3 * triangles] (32-bit). ring_t[rings], ring_l[rings]: each
** ring's t and its arc length from the path's start. Vertices: ring i's
** vertex j at i * ring_vertices + j; then the first cap's, the last's. */
typedef struct spl_mesh {
  double *positions, *normals, *uvs;
  float *floats;
  size_t stride, position_at, normal_at, uv_at;
  unsigned int *indices;
  double *ring_t, *ring_l;
} spl_mesh;

/* The sizes of the sweep of profile[np * 2] along s within tol. cum from
** spl_length_table. @return SPL_OK, SPL_EARG (np < 2, tol, d not 2 or 3,
** options), SPL_ENONFINITE (a profile point), SPL_EDOMAIN (range),
** SPL_ESIZE (more than 2^32 - 1 vertices) */
SPL_API spl_code spl_sweep_size (const spl_spline *s, const double *cum,
                                 const double *profile, size_t np,
                                 double tol, const spl_sweep_opts *o,
                                 spl_sweep_sizes *sizes, spl_status *st);

/* The rings alone: their t into ts[cap] and arc lengths into ls[cap]
** (either may be NULL); *count is how many (cap = 0 first to learn it).
** What a caller needs to compute o->scales or frames.angles at them.
** @return as spl_sweep_size */
SPL_API spl_code spl_sweep_rings (const spl_spline *s, const double *cum,
                                  const double *profile, size_t np,
                                  double tol, const spl_sweep_opts *o,
                                  double *ts, double *ls, size_t cap,
                                  size_t *count, spl_status *st);

/* The mesh into out, whose arrays hold room (from spl_sweep_size with the
** same arguments). @return as spl_sweep_size; SPL_ESIZE when room is
** smaller than the sweep, or a stride below the attributes it holds;
** SPL_EARG (SPL_FIELD_SCALE) for a scale below 0 or not finite */
SPL_API spl_code spl_sweep (const spl_spline *s, const double *cum,
                            const double *profile, size_t np, double tol,
                            const spl_sweep_opts *o,
                            const spl_sweep_sizes *room,
                            const spl_mesh *out, spl_status *st);

/* ------------------------------------------------------------------------
** Keyframe curves (docs/math.md, "Keyframe curves")
**
** Values over time from n >= 2 keys (t_k, v_k), times strictly increasing,
** values of dimension d, each key with an arriving and a leaving handle, as
** animation tools author them. Segment k (keys k and k+1, dt = t_{k+1} -
** t_k, leaving slope m_k and weight a, arriving slope m_{k+1} and weight
** b) is the cubic Bezier in the (time, value) plane with control points
**     (t_k, v_k), (t_k + a dt, v_k + a dt m_k),
**     (t_{k+1} - b dt, v_{k+1} - b dt m_{k+1}), (t_{k+1}, v_{k+1});
** its value at t is that of the Bezier parameter u with x(u) = t, solved to
** rounding (x is monotone for weights in (0, 1]). Weights of 1/3 make x
** linear: the segment is then exactly the Hermite segment with those
** slopes, and is evaluated as one. Slopes are per coordinate, weights per
** side of a key.
**
** A curve is one relocatable block, like a spline: spl_keys_size first,
** then spl_keys_place + writing the arrays + spl_keys_solve in memory of
** your own, or spl_keys_new through the allocator hook. Evaluation reads
** the block only: one curve may be evaluated from many threads at once.
** Statuses name the key (SPL_ITEM_KEY, 0-based index; messages count keys
** from 1) and the field (SPL_FIELD_KEY_*), in the Lua module's words.
** ---------------------------------------------------------------------- */

/* How a side's slope is made. */
typedef enum spl_key_mode {
  SPL_KEY_AUTO = 0,  /* the parabola through the key and its neighbours,
                        (dt_k D_{k-1} + dt_{k-1} D_k) / (dt_{k-1} + dt_k),
                        D the secants; at an end key the end secant */
  SPL_KEY_CLAMPED,   /* auto, but 0 at a local extremum (per coordinate,
                        v_k >= or <= both neighbours) and at the end keys,
                        and limited so that |m| w dt <= |v_nb - v_k| on each
                        side: on both sides when both are clamped (one
                        slope), else on its own */
  SPL_KEY_LINEAR,    /* the secant to that side's neighbour (an end key's
                        outer side: the adjacent segment's secant) */
  SPL_KEY_FLAT,      /* 0 */
  SPL_KEY_FREE,      /* the given slope */
  SPL_KEY_CONSTANT   /* leaving side only: v_k holds until t_{k+1} */
} spl_key_mode;

/* What evaluation does before the first key (pre) and after the last
** (post). */
typedef enum spl_key_extrap {
  SPL_KEYS_CONSTANT = 0, /* the end key's value                  (default) */
  SPL_KEYS_LINEAR,       /* the end key's slope: the first key's leaving
                            one, the last key's arriving one */
  SPL_KEYS_CYCLE,        /* repeat with period t_n - t_1 */
  SPL_KEYS_CYCLE_OFFSET, /* repeat, each cycle shifted by v_n - v_1 */
  SPL_KEYS_PINGPONG      /* mirror in time at the ends */
} spl_key_extrap;

/* A curve's description: the arrays are borrowed during the build. */
typedef struct spl_keys_def {
  size_t n, d;
  const double *t;          /* n times, strictly increasing, finite */
  const double *v;          /* n*d values */
  const int *in_mode;       /* n spl_key_mode values, or NULL: all auto */
  const int *out_mode;
  const double *in_slope;   /* n*d, or NULL. Read for free sides only, where
                               a NaN means not given (an error); elsewhere
                               the mode decides, except that a constant
                               side takes no slope (NaN there) */
  const double *out_slope;
  const double *in_weight;  /* n weights in (0, 1], or NULL: all 1/3 */
  const double *out_weight;
  spl_key_extrap pre, post;
} spl_keys_def;

typedef struct spl_keys spl_keys;

/* "auto", "clamped", "linear", "flat", "free", "constant"; and
** "constant", "linear", "cycle", "cycle_offset", "pingpong". NULL for an
** unknown value, so a caller can list them by counting up from 0. */
SPL_API const char *spl_key_mode_name (spl_key_mode mode);
SPL_API const char *spl_key_extrap_name (spl_key_extrap extrap);

/* Bytes of a curve of n keys of dimension d; 0 when n < 2, d < 1 or on
** overflow. */
SPL_API size_t spl_keys_size (size_t n, size_t d);

/* A curve built from def: spl_keys_build into mem (spl_keys_size bytes,
** aligned for double; the curve owns nothing), spl_keys_new through alloc
** (NULL: realloc/free; free it with spl_keys_free). On failure *out is
** NULL and st names the key and field.
** @return SPL_OK, SPL_ENOMEM, SPL_EARG (n, d, a mode, a weight, a slope on
**         a constant side, a free side without one), SPL_ENONFINITE (a
**         number, or a slope that overflows), SPL_EKNOTS (times), SPL_ESIZE */
SPL_API spl_code spl_keys_build (const spl_keys_def *def, void *mem,
                                 size_t memsize, spl_keys **out,
                                 spl_status *st);
SPL_API spl_code spl_keys_new (const spl_keys_def *def, spl_alloc_fn alloc,
                               void *ud, spl_keys **out, spl_status *st);
SPL_API void spl_keys_free (spl_keys *c);

/* The description that rebuilds c: every side's mode, resolved slope
** (NaN on constant sides) and weight; the pointers point into c. */
SPL_API void spl_keys_def_of (const spl_keys *c, spl_keys_def *def);
SPL_API size_t spl_keys_count (const spl_keys *c);
SPL_API size_t spl_keys_dim (const spl_keys *c);
SPL_API void spl_keys_domain (const spl_keys *c, double *t_first,
                              double *t_last);

/* A caller-owned hint, as spl_cursor is a spline's: the segment of the
** last lookup and, in a weighted segment, the part of it (an eighth of
** its Bezier parameter) that held the last solve of x(u) = t, with the
** part's first guess for the next solve there. The guess is a function of
** the segment's weights and times and the part alone, which the cursor
** keeps to recognise it: the answers are the same bits with any cursor or
** none; the work is less when t moved little. A zeroed or stale cursor is
** always safe. One cursor per thread. */
typedef struct spl_keys_cursor {
  size_t seg;
  int part;            /* 0..7 */
  double a, b, t0, dt; /* the weights and times it is a part of; 0: none */
  double lo, hi;       /* its range of s = (t - t0) / dt */
  double tm;           /* its middle's time */
  double guess[7];     /* u near guess[0] + e (guess[1] + e (...)), e =
                       ** t - tm */
} spl_keys_cursor;

#define SPL_KEYS_CURSOR_INIT {0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, \
                              {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}}

/* The order-th derivative with respect to t (0 the value, 1 dv/dt, 2) at
** t into out[d]. At a key the leaving side's, at the last key the
** arriving side's; outside the keys as pre and post say. cur may be NULL.
** @return SPL_OK, SPL_EARG (order, NULL), SPL_EDOMAIN (t not finite) */
SPL_API spl_code spl_keys_eval (const spl_keys *c, double t, int order,
                                double *out, spl_keys_cursor *cur,
                                spl_status *st);
/* At m times into out[m*d]; fastest sorted. On error st->index names the
** time (SPL_ITEM_ELEMENT). cur may be NULL. */
SPL_API spl_code spl_keys_eval_many (const spl_keys *c, const double *ts,
                                     size_t m, int order, double *out,
                                     spl_keys_cursor *cur, spl_status *st);

/* The lowest and highest value of each coordinate over [t0, t1] (t0 <=
** t1, finite; outside the keys as evaluation), into lo[d] and hi[d]:
** exact up to rounding (the ends, the keys, and the roots of each
** Bezier's derivative). @return SPL_OK, SPL_EARG, SPL_EDOMAIN */
SPL_API spl_code spl_keys_range (const spl_keys *c, double t0, double t1,
                                 double *lo, double *hi, spl_status *st);

/* c with a key added at t (strictly between two keys' times) that leaves
** the curve the same function of time up to rounding: the segment is
** split as de Casteljau splits a Bezier, and the new key and its two
** neighbours become free keys with the slopes and weights of the two
** halves (a constant segment splits into two). Into mem of
** spl_keys_size(n + 1, d) bytes; c is not changed.
** @return SPL_OK, SPL_EDOMAIN (t not strictly inside a segment), SPL_EARG
**         (the exact split needs a weight above 1, or of 0: a segment
**         whose x(u) is flat at t), SPL_ESIZE */
SPL_API spl_code spl_keys_insert_at_into (const spl_keys *c, double t,
                                          void *mem, size_t memsize,
                                          spl_keys **out, spl_status *st);

#ifdef __cplusplus
}
#endif

#endif
