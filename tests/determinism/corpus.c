/*
** corpus.c -- the determinism corpus (docs/c.md, "Determinism"): fixed
** inputs through every function the contract names, one line per function
** with a hash of the exact bits of its results, "name hash". Built for
** every target (tools/test-determinism.sh) and compared with
** tests/golden/corpus.txt: the contract holds where every line is equal.
**
** The inputs come from a Park-Miller generator (x <- 16807 x mod 2^31 - 1,
** value x / 2^31), exact in doubles, so that the same numbers arise on any
** target and in Lua (tests/spec/determinism_spec.lua makes the eval_lua
** and closest_lua inputs again). A hash is FNV-1a over the 64 bits of each
** double, taken from the integer bits (the same on either byte order).
** Where the contract says two paths give the same bits (scalar, cursor,
** batch, float batch), the corpus checks it here and exits 1 otherwise.
*/
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spline.h"
#include "spl_eval_simd.h"  /* which batch kernel ran, told on stderr */

#define MAXN 64    /* the most points of a data set */
#define MAXM 512   /* the most parameters of a sweep */

typedef struct gen { uint64_t x; } gen;

static double next (gen *g) {
  g->x = g->x * 16807u % 2147483647u;
  return (double)g->x / 2147483648.0;
}

typedef struct hash { uint64_t h; } hash;

static void hash_init (hash *h) { h->h = 14695981039346656037u; }

static void hash_double (hash *h, double v) {
  uint64_t bits;
  int b;
  memcpy(&bits, &v, sizeof bits);
  for (b = 0; b < 64; b += 8) {
    h->h ^= (bits >> b) & 0xffu;
    h->h *= 1099511628211u;
  }
}

static void hash_doubles (hash *h, const double *v, size_t m) {
  size_t i;
  for (i = 0; i < m; i++) hash_double(h, v[i]);
}

static void hash_floats (hash *h, const float *v, size_t m) {
  size_t i;
  for (i = 0; i < m; i++) hash_double(h, (double)v[i]);
}

static int failures = 0;

static void report (const char *name, const hash *h) {
  printf("%s %016" PRIx64 "\n", name, h->h);
}

static void check (spl_code rc, const char *what, const spl_status *st) {
  if (rc == SPL_OK) return;
  fprintf(stderr, "corpus: %s: %s\n", what, st->message);
  exit(1);
}

/* Two paths that must agree bit for bit. */
static void same (const hash *a, const hash *b, const char *what) {
  if (a->h == b->h) return;
  fprintf(stderr, "corpus: %s differ\n", what);
  failures++;
}


/*
** {======================================================
** The data sets
** =======================================================
*/

typedef struct data {
  double p[MAXN * 3];
  size_t n, d;
  int closed;
} data;

/* A wiggly open curve along x: P_i = (i/2 + u, 2u - 1, 2u - 1)[0..d-1]
** (in 1-D a value 4u - 2 per point). */
static void open_curve (data *D, size_t n, size_t d, uint64_t seed) {
  gen g;
  size_t i, j;
  g.x = seed;
  D->n = n, D->d = d, D->closed = 0;
  for (i = 0; i < n; i++)
    for (j = 0; j < d; j++)
      D->p[i * d + j] = d == 1 ? 4.0 * next(&g) - 2.0
                        : j == 0 ? 0.5 * (double)i + next(&g)
                        : 2.0 * next(&g) - 1.0;
}

/* A closed curve round a 4 by 3 rectangle, n - 1 points and the first
** again, each moved by up to 0.15; z (d = 3) wanders within 0.5 of 0; in
** 1-D the x coordinate alone. */
static void closed_curve (data *D, size_t n, size_t d, uint64_t seed) {
  gen g;
  size_t i, j;
  g.x = seed;
  D->n = n, D->d = d, D->closed = 1;
  for (i = 0; i + 1 < n; i++) {
    const double s = 14.0 * (double)i / (double)(n - 1);
    double q[3];
    q[0] = s < 4.0 ? s : s < 7.0 ? 4.0 : s < 11.0 ? 11.0 - s : 0.0;
    q[1] = s < 4.0 ? 0.0 : s < 7.0 ? s - 4.0 : s < 11.0 ? 3.0 : 14.0 - s;
    q[2] = 0.0;
    for (j = 0; j < d; j++)
      D->p[i * d + j] = q[j] + (j == 2 ? next(&g) - 0.5
                                : 0.3 * (next(&g) - 0.5));
  }
  memcpy(D->p + (n - 1) * d, D->p, d * sizeof(double));
}

static spl_spline *fit (const data *D, const spl_fit_opts *o) {
  spl_spline *s = NULL;
  spl_status st;
  check(spl_fit(D->p, D->n, D->d, o, NULL, NULL, &s, &st), "fit", &st);
  return s;
}

static void hash_spline (hash *h, const spl_spline *s) {
  const size_t n = spl_count(s), d = spl_dim(s);
  hash_doubles(h, spl_knots(s), n);
  hash_doubles(h, spl_points(s), n * d);
  hash_doubles(h, spl_tangents_out(s), n * d);
  hash_doubles(h, spl_tangents_in(s), n * d);
}

/* }====================================================== */


/*
** {======================================================
** Fitting: every rule, every end condition, every parameterisation
** but the power one (libm's pow: outside the contract)
** =======================================================
*/

static void fit_rules (const data *open[3], const data *closed[3]) {
  static const spl_end_kind ends[] = {
    SPL_END_NATURAL, SPL_END_CLAMPED, SPL_END_SECOND, SPL_END_NOTAKNOT,
    SPL_END_ROW, SPL_END_PERIODIC, SPL_END_ANTICYCLIC
  };
  static const double value[4] = {0.75, -0.5, 0.25, 1.5};
  double tangents[MAXN * 3], tangents_in[MAXN * 3];
  spl_rule r;
  gen g;
  size_t i;
  g.x = 99;
  for (i = 0; i < MAXN * 3; i++) {
    tangents[i] = 4.0 * next(&g) - 2.0;
    tangents_in[i] = 4.0 * next(&g) - 2.0;
  }
  for (r = SPL_RULE_C2; r <= SPL_RULE_FINITEDIFF; r++) {
    const spl_rule_info *ri = spl_rule_info_of(r);
    size_t e;
    for (e = 0; e < sizeof ends / sizeof ends[0]; e++) {
      const spl_end_kind k = ends[e];
      char name[64];
      hash h;
      size_t di;
      if (ri->own_ends && k != SPL_END_NATURAL && k != SPL_END_PERIODIC)
        continue;
      if (k == SPL_END_ANTICYCLIC && !ri->anticyclic) continue;
      hash_init(&h);
      for (di = 0; di < 3; di++) {
        const data *D = k == SPL_END_PERIODIC ? closed[di] : open[di];
        spl_fit_opts o = spl_fit_opts_default();
        spl_spline *s;
        o.rule = r;
        o.first.kind = o.last.kind = k;
        o.first.value = value;
        o.last.value = value + 1;
        o.first.a = 1.0, o.first.b = 0.5;
        o.last.a = 0.5, o.last.b = 1.0;
        o.tension = 0.3;
        if (r == SPL_RULE_KB) o.continuity = 0.3, o.bias = -0.4;
        o.tangents = tangents;
        o.tangents_in = r == SPL_RULE_GIVEN && di == 2 ? tangents_in : NULL;
        s = fit(D, &o);
        hash_spline(&h, s);
        spl_free(s);
      }
      sprintf(name, "fit_%s_%s", ri->name, spl_end_info_of(k)->name);
      report(name, &h);
    }
  }
}


static void fit_params (const data *D) {
  static const spl_param params[] = {
    SPL_PARAM_CHORD, SPL_PARAM_UNIFORM, SPL_PARAM_CENTRIPETAL,
    SPL_PARAM_LENGTHS, SPL_PARAM_KNOTS
  };
  double lengths[MAXN], knots[MAXN];
  size_t p, i;
  gen g;
  g.x = 7;
  knots[0] = -1.0 + next(&g);
  for (i = 0; i + 1 < D->n; i++) {
    lengths[i] = 0.25 + next(&g);
    knots[i + 1] = knots[i] + lengths[i];
  }
  for (p = 0; p < sizeof params / sizeof params[0]; p++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_spline *s;
    char name[64];
    hash h;
    o.param = params[p];
    o.lengths = lengths;
    o.knots = knots;
    o.t0 = 0.375;
    hash_init(&h);
    s = fit(D, &o);
    hash_spline(&h, s);
    spl_free(s);
    sprintf(name, "fit_param_%s", spl_param_name(params[p]));
    report(name, &h);
  }
}

/* }====================================================== */


/*
** {======================================================
** Evaluation: scalar, with a cursor, batches (sorted and not), floats
** =======================================================
*/

/* m parameters over [a - w/8, b + w/8] (w = b - a), the knots among them,
** sorted or not. */
static size_t params_of (const spl_spline *s, gen *g, double *ts, size_t m,
                         int sorted) {
  const size_t n = spl_count(s);
  const double *T = spl_knots(s);
  const double a = T[0], b = T[n - 1], w = b - a;
  size_t i, k = 0;
  for (i = 0; i < m; i++)
    ts[i] = sorted ? a - w / 8.0 + (double)i / (double)(m - 1) * (w * 1.25)
                   : a - w / 8.0 + next(g) * (w * 1.25);
  for (i = 0; i < n && k < m; i++, k += m / n) ts[k] = T[i];
  if (sorted) {  /* insertion sort: the knots put in their places */
    for (i = 1; i < m; i++) {
      const double v = ts[i];
      size_t j = i;
      while (j > 0 && ts[j - 1] > v) { ts[j] = ts[j - 1]; j--; }
      ts[j] = v;
    }
  }
  return m;
}

static void eval_paths (const char *name, const spl_spline *s,
                        const double *ts, size_t m, hash *all) {
  static double out[MAXM * 3 * 4], ref[MAXM * 3];
  static float fl[MAXM * 4];
  const size_t d = spl_dim(s);
  spl_status st;
  spl_cursor cur = SPL_CURSOR_INIT;
  int order;
  size_t i, j;
  for (order = 0; order <= 3; order++) {
    hash scalar, cursor, batch, batch_cur, upto, fh, fref;
    char what[96];
    hash_init(&scalar), hash_init(&cursor), hash_init(&batch);
    hash_init(&batch_cur), hash_init(&upto), hash_init(&fh), hash_init(&fref);
    for (i = 0; i < m; i++) {
      check(spl_eval(s, ts[i], order, ref + i * d, NULL, &st), "eval", &st);
      hash_doubles(&scalar, ref + i * d, d);
      check(spl_eval(s, ts[i], order, out, &cur, &st), "eval", &st);
      hash_doubles(&cursor, out, d);
      check(spl_eval_upto(s, ts[i], order, out, &cur, &st), "upto", &st);
      hash_doubles(&upto, out + (size_t)order * d, d);
    }
    check(spl_eval_many(s, ts, m, order, out, &st), "many", &st);
    hash_doubles(&batch, out, m * d);
    cur.seg = 0;
    check(spl_eval_many_cur(s, ts, m / 2, order, out, &cur, &st), "cur", &st);
    check(spl_eval_many_cur(s, ts + m / 2, m - m / 2, order, out + m / 2 * d,
                            &cur, &st), "cur", &st);
    hash_doubles(&batch_cur, out, m * d);
    check(spl_eval_many_float(s, ts, m, order, fl, d + 1, NULL, &st),
          "float", &st);
    for (i = 0; i < m; i++) {
      hash_floats(&fh, fl + i * (d + 1), d);
      for (j = 0; j < d; j++) hash_double(&fref, (double)(float)ref[i * d + j]);
    }
    sprintf(what, "%s order %d: scalar and cursor", name, order);
    same(&scalar, &cursor, what);
    sprintf(what, "%s order %d: scalar and eval_upto", name, order);
    same(&scalar, &upto, what);
    sprintf(what, "%s order %d: scalar and batch", name, order);
    same(&scalar, &batch, what);
    sprintf(what, "%s order %d: scalar and batch with a cursor", name, order);
    same(&scalar, &batch_cur, what);
    sprintf(what, "%s order %d: scalar and float batch", name, order);
    same(&fref, &fh, what);
    hash_double(all, (double)scalar.h);
    hash_doubles(all, ref, m * d);
  }
}

static void eval_all (const data *open[3], const data *closed[3]) {
  static const spl_extrap extraps[] = {
    SPL_EXTRAP_CUBIC, SPL_EXTRAP_LINEAR, SPL_EXTRAP_CLAMP
  };
  static double ts[MAXM];
  size_t di, e;
  gen g;
  g.x = 12345;
  for (di = 0; di < 3; di++) {
    hash sorted, random;
    char name[64];
    hash_init(&sorted), hash_init(&random);
    for (e = 0; e < 4; e++) {
      spl_fit_opts o = spl_fit_opts_default();
      const data *D = e < 3 ? open[di] : closed[di];
      spl_spline *s;
      if (e < 3) o.extrapolate = extraps[e];
      else o.first.kind = o.last.kind = SPL_END_PERIODIC;
      o.rule = e == 1 ? SPL_RULE_KB : SPL_RULE_C2;
      o.continuity = 0.5;
      s = fit(D, &o);
      params_of(s, &g, ts, MAXM, 1);
      eval_paths("sorted", s, ts, MAXM, &sorted);
      params_of(s, &g, ts, MAXM, 0);
      eval_paths("random", s, ts, MAXM, &random);
      spl_free(s);
    }
    sprintf(name, "eval_sorted_%dd", (int)di + 1);
    report(name, &sorted);
    sprintf(name, "eval_random_%dd", (int)di + 1);
    report(name, &random);
  }
}

/* Random t on splines that outgrow the caches, for which the batch's
** random-t kernel fetches ahead (spl_eval_random.c): 4,000 points, 1-D
** and 3-D, chord lengths, knots and t outside mixed in. */
static void eval_big (void) {
  enum { BIG = 4000 };
  static double p[BIG * 3], ts[MAXM];
  size_t d, i;
  gen g;
  g.x = 777;
  for (d = 1; d <= 3; d += 2) {
    hash h;
    char name[32];
    spl_spline *s = NULL;
    spl_status st;
    hash_init(&h);
    for (i = 0; i < BIG * d; i++)
      p[i] = 2.0 * next(&g) - 1.0
             + (i % d == 0 ? 0.25 * (double)(i / d) : 0.0);
    check(spl_fit(p, BIG, d, NULL, NULL, NULL, &s, &st), "fit", &st);
    params_of(s, &g, ts, MAXM, 0);
    eval_paths("random, big", s, ts, MAXM, &h);
    spl_free(s);
    sprintf(name, "eval_random_big_%dd", (int)d);
    report(name, &h);
  }
}

/* }====================================================== */


/*
** {======================================================
** What the Lua specs compute again (tests/spec/determinism_spec.lua):
** a hash of the values printed with %.17g (exact, and the same text
** through Lua's string.format), two sums mod primes below 2^24 that
** stay exact in doubles, so that Lua 5.1 computes them too
** =======================================================
*/

typedef struct text_hash { uint64_t a, b; } text_hash;

static void text_add (text_hash *h, double v) {
  char buf[40];
  const char *c;
  sprintf(buf, "%.17g ", v);
  for (c = buf; *c; c++) {
    h->a = (h->a * 257u + (unsigned char)*c) % 16777213u;
    h->b = (h->b * 263u + (unsigned char)*c) % 16777199u;
  }
}

static void text_report (const char *name, const text_hash *h) {
  printf("%s %06" PRIx64 "%06" PRIx64 "\n", name, h->a, h->b);
}

/* The spline the spec fits: 40 points of the 3-D open curve from seed 2,
** chord lengths, C2, natural ends. */
static spl_spline *lua_spline (void) {
  data D;
  spl_fit_opts o = spl_fit_opts_default();
  open_curve(&D, 40, 3, 2);
  return fit(&D, &o);
}

static void lua_paths (void) {
  spl_spline *s = lua_spline();
  const double *T = spl_knots(s);
  const double a = T[0], b = T[spl_count(s) - 1];
  text_hash he = {0, 0}, hc = {0, 0};
  double bvh_t;
  size_t size = spl_bvh_size(spl_count(s), 3), i;
  double *bvh = malloc(size * sizeof(double));
  spl_status st;
  gen g;
  g.x = 31;
  check(spl_bvh_build(s, bvh, &st), "bvh", &st);
  for (i = 0; i < 200; i++) {
    const double t = a + next(&g) * (b - a);
    double v[3], q[3], dist, p[3];
    int order;
    for (order = 0; order <= 2; order++) {
      check(spl_eval(s, t, order, v, NULL, &st), "eval", &st);
      text_add(&he, v[0]), text_add(&he, v[1]), text_add(&he, v[2]);
    }
    q[0] = 21.0 * next(&g) - 0.5;
    q[1] = 3.0 * next(&g) - 1.5;
    q[2] = 3.0 * next(&g) - 1.5;
    check(spl_closest_opts(s, bvh, q, NULL, &bvh_t, &dist, p, &st),
          "closest", &st);
    text_add(&hc, bvh_t), text_add(&hc, dist);
  }
  text_report("eval_lua", &he);
  text_report("closest_lua", &hc);
  free(bvh);
  spl_free(s);
}

/* }====================================================== */


/*
** {======================================================
** Geometry: arc length, nearest points, frames, sampling, flattening
** =======================================================
*/

static void length_all (const data *open[3], const data *closed[3]) {
  hash len, at;
  size_t di, i;
  hash_init(&len), hash_init(&at);
  for (di = 0; di < 6; di++) {
    spl_fit_opts o = spl_fit_opts_default();
    const data *D = di < 3 ? open[di] : closed[di - 3];
    double cum[MAXN], t, l;
    spl_spline *s;
    spl_status st;
    gen g;
    g.x = 5 + di;
    if (D->closed) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    s = fit(D, &o);
    check(spl_length_table(s, cum, &st), "length table", &st);
    hash_doubles(&len, cum, D->n);
    for (i = 0; i < 40; i++) {
      const double *T = spl_knots(s);
      const double w = T[D->n - 1] - T[0];
      const double t0 = T[0] + next(&g) * w, t1 = T[0] + next(&g) * w;
      check(spl_length(s, t0, t1, &l, &st), "length", &st);
      hash_double(&len, l);
      check(spl_at_length(s, cum, next(&g) * cum[D->n - 1], &t, &st),
            "at_length", &st);
      hash_double(&at, t);
    }
    spl_free(s);
  }
  report("length", &len);
  report("at_length", &at);
}


static void closest_all (const data *open[3], const data *closed[3]) {
  hash plain, boxed, bvh_h, hinted, ranged, many;
  size_t di, i, j;
  hash_init(&plain), hash_init(&boxed), hash_init(&bvh_h);
  hash_init(&hinted), hash_init(&ranged), hash_init(&many);
  for (di = 0; di < 6; di++) {
    spl_fit_opts o = spl_fit_opts_default();
    const data *D = di < 3 ? open[di] : closed[di - 3];
    const size_t d = D->d;
    spl_spline *s;
    spl_status st;
    double *boxes, *bvh, qs[60 * 3], ts[60], ds[60];
    double range[2];
    spl_near_opts no;
    gen g;
    g.x = 77 + di;
    if (D->closed) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    s = fit(D, &o);
    boxes = malloc(spl_boxes_size(D->n, d) * sizeof(double));
    bvh = malloc(spl_bvh_size(D->n, d) * sizeof(double));
    check(spl_boxes(s, boxes, &st), "boxes", &st);
    check(spl_bvh_build(s, bvh, &st), "bvh", &st);
    hash_doubles(&bvh_h, bvh, spl_bvh_size(D->n, d));
    range[0] = spl_knots(s)[2] + 0.25;
    range[1] = spl_knots(s)[D->n - 4];
    for (i = 0; i < 60; i++) {
      double t, dist, p[3], hint;
      for (j = 0; j < d; j++) qs[i * d + j] = 24.0 * next(&g) - 4.0;
      check(spl_closest(s, qs + i * d, NULL, &t, &dist, &st), "closest", &st);
      hash_double(&plain, t), hash_double(&plain, dist);
      check(spl_closest(s, qs + i * d, boxes, &t, &dist, &st), "closest",
            &st);
      hash_double(&boxed, t), hash_double(&boxed, dist);
      check(spl_closest_opts(s, bvh, qs + i * d, NULL, &t, &dist, p, &st),
            "closest_opts", &st);
      hash_double(&bvh_h, t), hash_double(&bvh_h, dist);
      hash_doubles(&bvh_h, p, d);
      memset(&no, 0, sizeof no);
      hint = spl_knots(s)[i % D->n];
      no.hint = &hint;
      check(spl_closest_opts(s, bvh, qs + i * d, &no, &t, &dist, p, &st),
            "hint", &st);
      hash_double(&hinted, t), hash_double(&hinted, dist);
      memset(&no, 0, sizeof no);
      no.range = range;
      check(spl_closest_opts(s, NULL, qs + i * d, &no, &t, &dist, p, &st),
            "range", &st);
      hash_double(&ranged, t), hash_double(&ranged, dist);
    }
    memset(&no, 0, sizeof no);
    no.chain = 1;
    check(spl_closest_many(s, bvh, qs, 60, &no, ts, ds, NULL, &st), "many",
          &st);
    hash_doubles(&many, ts, 60), hash_doubles(&many, ds, 60);
    free(boxes);
    free(bvh);
    spl_free(s);
  }
  report("closest", &plain);
  report("closest_boxes", &boxed);
  report("closest_bvh", &bvh_h);
  report("closest_hint", &hinted);
  report("closest_range", &ranged);
  report("closest_many", &many);
}


static void hash_poses (hash *h, const spl_pose *f, size_t m) {
  size_t i;
  for (i = 0; i < m; i++) {
    hash_double(h, f[i].t);
    hash_doubles(h, f[i].point, 3), hash_doubles(h, f[i].tangent, 3);
    hash_doubles(h, f[i].normal, 3), hash_doubles(h, f[i].binormal, 3);
  }
}

/* Frames of one kind on the 3-D curve (and the plain frames of the 2-D
** one, which take no options), open or closed: m frames through
** spl_frames, every 7th again through spl_frame on a table. */
static void frames_of (const char *name, const data *D2, const data *D3,
                       int roll, int up, int angles) {
  static spl_pose f[MAXM];
  static const double upv[3] = {0.0, 0.0, 1.0}, first_n[3] = {0.0, 1.0, 1.0};
  const data *Ds[2];
  hash h;
  size_t di, i, m = 300;
  hash_init(&h);
  Ds[0] = D2, Ds[1] = D3;
  for (di = 0; di < 2; di++) {
    const data *D = Ds[di];
    spl_fit_opts o = spl_fit_opts_default();
    spl_frame_opts fo;
    spl_spline *s, *rs = NULL;
    spl_status st;
    double cum[MAXN], ts[MAXM], rolls[MAXN], ang[MAXM], *table;
    gen g;
    g.x = 4242;
    if (D->closed) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    s = fit(D, &o);
    check(spl_length_table(s, cum, &st), "length table", &st);
    memset(&fo, 0, sizeof fo);
    if (D->d == 3 && roll) {
      spl_fit_opts ro;
      data R;
      for (i = 0; i < D->n; i++) rolls[i] = 6.0 * next(&g) - 3.0;
      if (D->closed) rolls[D->n - 1] = rolls[0];
      spl_roll_opts(s, &ro);
      memcpy(R.p, rolls, D->n * sizeof(double));
      R.n = D->n, R.d = 1, R.closed = D->closed;
      rs = fit(&R, &ro);
      fo.roll = rs;
    }
    if (D->d == 3 && up) fo.up = upv;
    else if (D->d == 3 && !D->closed) fo.normal = first_n;
    for (i = 0; i < m; i++) ang[i] = 40.0 * next(&g) - 20.0;
    if (D->d == 3 && angles) fo.angles = ang;
    params_of(s, &g, ts, m, 1);
    for (i = 0; i < m; i++) {  /* into the domain */
      const double *T = spl_knots(s);
      ts[i] = ts[i] < T[0] ? T[0] : ts[i] > T[D->n - 1] ? T[D->n - 1] : ts[i];
    }
    check(spl_frames(s, cum, ts, m, &fo, f, &st), name, &st);
    hash_poses(&h, f, m);
    table = malloc(spl_frame_table_size(D->n) * sizeof(double));
    check(spl_frame_table(s, &fo, table, &st), "frame table", &st);
    hash_doubles(&h, table, spl_frame_table_size(D->n));
    for (i = 0; i < m; i += 7) {
      fo.angles = fo.angles ? ang + i : NULL;
      check(spl_frame(s, cum, table, ts[i], &fo, f, &st), "frame", &st);
      hash_poses(&h, f, 1);
    }
    free(table);
    spl_free(rs);
    spl_free(s);
  }
  report(name, &h);
}


static void sample_flatten (const data *open[3], const data *closed[3]) {
  static double ts[4096], pts[4096 * 3];
  hash sample, flat;
  size_t di;
  hash_init(&sample), hash_init(&flat);
  for (di = 0; di < 6; di++) {
    spl_fit_opts o = spl_fit_opts_default();
    const data *D = di < 3 ? open[di] : closed[di - 3];
    double cum[MAXN];
    size_t count;
    spl_spline *s;
    spl_status st;
    if (D->closed) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    s = fit(D, &o);
    check(spl_length_table(s, cum, &st), "length table", &st);
    check(spl_sample_length(s, cum, 257, ts, pts, &st), "sample", &st);
    hash_doubles(&sample, ts, 257), hash_doubles(&sample, pts, 257 * D->d);
    check(spl_flatten(s, 1e-3, ts, pts, 4096, &count, &st), "flatten", &st);
    hash_double(&flat, (double)count);
    hash_doubles(&flat, ts, count), hash_doubles(&flat, pts, count * D->d);
    spl_free(s);
  }
  report("sample_length", &sample);
  report("flatten", &flat);
}


static void smooth_all (const data *open[3], const data *closed[3]) {
  hash h;
  size_t di;
  double w[MAXN];
  gen g;
  g.x = 2024;
  hash_init(&h);
  for (di = 0; di < MAXN; di++) w[di] = 0.5 + next(&g);
  for (di = 0; di < 6; di++) {
    spl_fit_opts o = spl_fit_opts_default();
    spl_smooth_opts so = spl_smooth_opts_default();
    const data *D = di < 3 ? open[di] : closed[di - 3];
    spl_smooth_info info;
    spl_spline *s;
    spl_status st;
    int weighted;
    if (D->closed) {
      o.first.kind = o.last.kind = SPL_END_PERIODIC;
      w[D->n - 1] = w[0];
    }
    for (weighted = 0; weighted < 2; weighted++) {
      so.mode = SPL_SMOOTH_LAMBDA;
      so.lambda = di % 2 ? 0.01 : 0.3;
      so.weights = weighted ? w : NULL;
      check(spl_smooth(D->p, D->n, D->d, &o, &so, NULL, NULL, &s, &info, &st),
            "smooth", &st);
      hash_spline(&h, s);
      hash_double(&h, info.lambda), hash_double(&h, info.dof);
      hash_double(&h, info.residual);
      spl_free(s);
    }
  }
  report("smooth_lambda", &h);
}

/* The rest of the geometry and the edits, one line each. */
static void more_geometry (const data *open[3], const data *closed[3]) {
  static double ts[4096], left[4096 * 3], right[4096 * 3];
  hash hb, hk, hr, hq, he, hm, hx, hrib, hs, hed;
  size_t di, i;
  hash_init(&hb), hash_init(&hk), hash_init(&hr), hash_init(&hq);
  hash_init(&he), hash_init(&hm), hash_init(&hx), hash_init(&hrib);
  hash_init(&hs), hash_init(&hed);
  for (di = 0; di < 6; di++) {
    spl_fit_opts o = spl_fit_opts_default();
    const data *D = di < 3 ? open[di] : closed[di - 3];
    const size_t d = D->d, n = D->n;
    double lo[3], hi[3], cum[MAXN], v, k, ks, t, normal[3] = {0.3, -1.0, 0.5};
    size_t count, sl, sr;
    spl_spline *s, *a, *b;
    spl_status st;
    void *ma, *mb;
    const double *T;
    if (D->closed) o.first.kind = o.last.kind = SPL_END_PERIODIC;
    s = fit(D, &o);
    T = spl_knots(s);
    check(spl_bounds(s, (size_t)-1, lo, hi, &st), "bounds", &st);
    hash_doubles(&hb, lo, d), hash_doubles(&hb, hi, d);
    for (i = 0; i + 1 < n; i++) {
      const double tm = 0.5 * (T[i] + T[i + 1]);
      check(spl_bounds(s, i, lo, hi, &st), "bounds", &st);
      hash_doubles(&hb, lo, d), hash_doubles(&hb, hi, d);
      if (d >= 2) {
        check(spl_curvature(s, tm, &k, &ks, &st), "curvature", &st);
        hash_double(&hk, k), hash_double(&hk, d == 2 ? ks : 0.0);
      }
    }
    if (d == 1) {
      check(spl_roots(s, 0.25, ts, 4096, &count, &st), "roots", &st);
      hash_double(&hr, (double)count), hash_doubles(&hr, ts, count);
      check(spl_integral(s, T[1] + 0.1, T[n - 2], &v, &st), "integral", &st);
      hash_double(&hq, v);
    }
    check(spl_energy(s, T[0], T[n - 1], &v, &st), "energy", &st);
    hash_double(&he, v);
    check(spl_max_curvature(s, T[0], T[n - 1], &t, &k, &st), "curvmax", &st);
    hash_double(&hm, t), hash_double(&hm, k);
    check(spl_crossings(s, NULL, normal, 0.125, ts, 4096, &count, &st),
          "crossings", &st);
    hash_double(&hx, (double)count), hash_doubles(&hx, ts, count);
    if (d >= 2) {
      check(spl_length_table(s, cum, &st), "length table", &st);
      check(spl_ribbon(s, cum, 0.5, 1e-3, NULL, ts, left, right, 4096,
                       &count, &st), "ribbon", &st);
      hash_double(&hrib, (double)count), hash_doubles(&hrib, ts, count);
      hash_doubles(&hrib, left, count * d);
      hash_doubles(&hrib, right, count * d);
    }
    t = 0.3 * T[0] + 0.7 * T[n - 1];
    check(spl_split_size(s, t, &sl, &sr, &st), "split", &st);
    ma = malloc(sl), mb = malloc(sr);
    check(spl_split(s, t, ma, sl, mb, sr, &a, &b, &st), "split", &st);
    hash_spline(&hs, a), hash_spline(&hs, b);
    free(ma), free(mb);
    if (!D->closed) {  /* insert, move and remove a point */
      double p[3] = {0.0, 0.0, 0.0};
      p[0] = d == 1 ? 0.5 : 0.5 * (D->p[2 * d] + D->p[3 * d]);
      ma = malloc(spl_size(n + 1, d));
      check(spl_insert_into(s, 3, p, 0.0, NULL, ma, spl_size(n + 1, d), &a,
                            &st), "insert", &st);
      hash_spline(&hed, a);
      p[0] += 0.125;
      check(spl_set_point(a, 3, p, &st), "set_point", &st);
      hash_spline(&hed, a);
      mb = malloc(spl_size(n, d));
      check(spl_remove_into(a, 5, mb, spl_size(n, d), &b, &st), "remove", &st);
      hash_spline(&hed, b);
      free(ma), free(mb);
    }
    spl_free(s);
  }
  report("bounds", &hb);
  report("curvature", &hk);
  report("roots", &hr);
  report("integral", &hq);
  report("energy", &he);
  report("max_curvature", &hm);
  report("crossings", &hx);
  report("ribbon", &hrib);
  report("split", &hs);
  report("edits", &hed);
}

/*
** {======================================================
** Keyframe curves
** =======================================================
*/

/* A curve of n keys (d coordinates) at uneven times, every mode on some
** side, weights 0.05 .. 1 (1/3, a Hermite segment, on every fifth key), a
** few free slopes, pre and post as given. */
static spl_keys *keyed_curve (size_t n, size_t d, uint64_t seed,
                              spl_key_extrap pre, spl_key_extrap post) {
  static double t[MAXN], v[MAXN * 3], ms[MAXN * 3], mso[MAXN * 3];
  static double wi[MAXN], wo[MAXN];
  static int mi[MAXN], mo[MAXN];
  gen g;
  spl_keys_def def;
  spl_keys *c;
  spl_status st;
  size_t k, j;
  g.x = seed;
  for (k = 0; k < n; k++) {
    t[k] = k == 0 ? 0.0 : t[k - 1] + 0.25 + next(&g);
    wi[k] = k % 5 == 0 ? 1.0 / 3.0 : 0.05 + 0.95 * next(&g);
    wo[k] = k % 5 == 0 ? 1.0 / 3.0 : 0.05 + 0.95 * next(&g);
    mi[k] = (int)(k % 5);  /* auto, clamped, linear, flat, free */
    mo[k] = k % 7 == 6 ? SPL_KEY_CONSTANT : (int)((k + 2) % 5);
    for (j = 0; j < d; j++) {
      v[k * d + j] = 4.0 * next(&g) - 2.0;
      ms[k * d + j] = 2.0 * next(&g) - 1.0;
      mso[k * d + j] = mo[k] == SPL_KEY_CONSTANT ? NAN : ms[k * d + j];
    }
  }
  memset(&def, 0, sizeof def);
  def.n = n, def.d = d, def.t = t, def.v = v;
  def.in_mode = mi, def.out_mode = mo;
  def.in_slope = ms, def.out_slope = mso;  /* none on a constant side */
  def.in_weight = wi, def.out_weight = wo;
  def.pre = pre, def.post = post;
  check(spl_keys_new(&def, NULL, NULL, &c, &st), "keys", &st);
  return c;
}

/* Every path to a keyframe curve's values: the scalar call without a
** cursor (the reference), with one along a sweep and at shuffled times,
** the batch with and without one. The cursor keeps the part of a
** weighted segment a solve starts from, which must not change a bit. */
static void keys_all (void) {
  static const spl_key_extrap ends[3][2] = {
    {SPL_KEYS_CONSTANT, SPL_KEYS_LINEAR}, {SPL_KEYS_PINGPONG,
    SPL_KEYS_CYCLE_OFFSET}, {SPL_KEYS_CYCLE, SPL_KEYS_CYCLE}};
  static double ts[MAXM], ref[MAXM * 3], out[MAXM * 3], got[3];
  hash hb, hv, hr, hins;
  size_t c, i;
  hash_init(&hb), hash_init(&hv), hash_init(&hr), hash_init(&hins);
  for (c = 0; c < 3; c++) {
    const size_t d = c + 1, n = 24 + 4 * c, m = MAXM;
    spl_keys *k = keyed_curve(n, d, 11 + c, ends[c][0], ends[c][1]);
    spl_keys_def def;
    spl_keys_cursor cur = SPL_KEYS_CURSOR_INIT;
    spl_status st;
    hash scalar, cursor, batch, batch_cur;
    double t0, t1, lo[3], hi[3];
    int order;
    void *mem;
    spl_keys *split;
    spl_keys_domain(k, &t0, &t1);
    spl_keys_def_of(k, &def);
    hash_doubles(&hb, def.in_slope, n * d);
    hash_doubles(&hb, def.out_slope, n * d);
    for (i = 0; i < m; i++)  /* a sweep beyond both ends */
      ts[i] = t0 - 0.3 * (t1 - t0) + 1.6 * (t1 - t0) * (double)i / (m - 1);
    for (order = 0; order <= 2; order++) {
      hash_init(&scalar), hash_init(&cursor);
      hash_init(&batch), hash_init(&batch_cur);
      for (i = 0; i < m; i++) {
        check(spl_keys_eval(k, ts[i], order, ref + i * d, NULL, &st),
              "keys eval", &st);
        hash_doubles(&scalar, ref + i * d, d);
        check(spl_keys_eval(k, ts[i], order, got, &cur, &st), "keys eval",
              &st);
        hash_doubles(&cursor, got, d);
      }
      for (i = 0; i < m; i++) {  /* the same times in a shuffled order */
        const size_t at = (i * 193u) % m;
        check(spl_keys_eval(k, ts[at], order, got, &cur, &st), "keys eval",
              &st);
        if (memcmp(got, ref + at * d, d * sizeof(double)) != 0) {
          fprintf(stderr, "corpus: keys eval at shuffled times differ\n");
          failures++;
          break;
        }
      }
      check(spl_keys_eval_many(k, ts, m, order, out, NULL, &st), "keys many",
            &st);
      hash_doubles(&batch, out, m * d);
      check(spl_keys_eval_many(k, ts, m, order, out, &cur, &st), "keys many",
            &st);
      hash_doubles(&batch_cur, out, m * d);
      same(&scalar, &cursor, "keys eval with a cursor and without");
      same(&scalar, &batch, "keys eval_many and keys eval");
      same(&scalar, &batch_cur, "keys eval_many with a cursor and keys eval");
      hash_doubles(&hv, ref, m * d);
    }
    for (i = 0; i < 8; i++) {
      const double a = t0 + (t1 - t0) * (0.15 * (double)i - 0.3);
      check(spl_keys_range(k, a, a + 0.4 * (t1 - t0), lo, hi, &st),
            "keys range", &st);
      hash_doubles(&hr, lo, d), hash_doubles(&hr, hi, d);
    }
    mem = malloc(spl_keys_size(n + 1, d));
    check(spl_keys_insert_at_into(k, t0 + 0.37 * (t1 - t0), mem,
                                  spl_keys_size(n + 1, d), &split, &st),
          "keys insert_at", &st);
    spl_keys_def_of(split, &def);
    hash_doubles(&hins, def.t, n + 1), hash_doubles(&hins, def.v, (n + 1) * d);
    hash_doubles(&hins, def.in_slope, (n + 1) * d);
    hash_doubles(&hins, def.out_slope, (n + 1) * d);
    hash_doubles(&hins, def.in_weight, n + 1);
    hash_doubles(&hins, def.out_weight, n + 1);
    free(mem);
    spl_keys_free(k);
  }
  report("keys_build", &hb);
  report("keys_eval", &hv);
  report("keys_range", &hr);
  report("keys_insert_at", &hins);
}

/* }====================================================== */


int main (void) {
  data o1, o2, o3, c1, c2, c3;
  const data *open[3], *closed[3];
  fprintf(stderr, "batch kernel: %s\n", spl__path_name(spl__path_best()));
  open_curve(&o1, 30, 1, 1);
  open_curve(&o2, 25, 2, 3);
  open_curve(&o3, 40, 3, 2);
  closed_curve(&c1, 21, 1, 4);
  closed_curve(&c2, 20, 2, 5);
  closed_curve(&c3, 24, 3, 6);
  open[0] = &o1, open[1] = &o2, open[2] = &o3;
  closed[0] = &c1, closed[1] = &c2, closed[2] = &c3;
  fit_rules(open, closed);
  fit_params(&o3);
  eval_all(open, closed);
  eval_big();
  lua_paths();
  length_all(open, closed);
  closest_all(open, closed);
  frames_of("frames_rmf", &o2, &o3, 0, 0, 0);
  frames_of("frames_up", &o2, &o3, 0, 1, 0);
  frames_of("frames_closed", &c2, &c3, 0, 0, 0);
  frames_of("frames_roll", &o2, &o3, 1, 0, 1);
  frames_of("frames_closed_roll", &c2, &c3, 1, 0, 1);
  sample_flatten(open, closed);
  smooth_all(open, closed);
  more_geometry(open, closed);
  keys_all();
  return failures ? 1 : 0;
}
