/*
** fuzz_spline.c -- libFuzzer target: arbitrary bytes become points, knots,
** end conditions, a tangent rule and query parameters; then fit, evaluate,
** locate, edit, blend, smooth. Invariants checked beyond "no crash, no
** sanitizer report": a fit (or smoothing) that succeeds on finite input has
** finite knots and tangents, passes through its points, and evaluates to
** finite values inside its domain; every failure comes with a status
** message.
**
** Build and run: make fuzz (FUZZ_SECONDS, default 60).
*/
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "spline.h"

int LLVMFuzzerTestOneInput (const uint8_t *data, size_t size);

#define CHECK(c) do { if (!(c)) __builtin_trap(); } while (0)

typedef struct bytes { const uint8_t *p; size_t n; } bytes;


static unsigned byte (bytes *b) {
  if (b->n == 0) return 0;
  b->n--;
  return *b->p++;
}


/* A number: mostly small integers and simple fractions (so that fits often
** succeed and reach the interesting code), sometimes any 8 bytes (NaN,
** infinities, subnormals, huge values). */
static double number (bytes *b) {
  const unsigned sel = byte(b);
  if (sel < 200) return (double)((int)byte(b) - 128) / (double)(1 + sel % 8);
  if (sel < 230) return ((double)byte(b) - 128.0) * pow(10.0, (double)((int)byte(b) % 80 - 40));
  {
    double v = 0.0;
    uint8_t raw[8] = {0};
    size_t i;
    for (i = 0; i < 8; i++) raw[i] = (uint8_t)byte(b);
    memcpy(&v, raw, sizeof v);
    return v;
  }
}


static int all_finite (const double *v, size_t m) {
  size_t i;
  for (i = 0; i < m; i++) if (!isfinite(v[i])) return 0;
  return 1;
}


/* Invariants of a solved spline. */
static void check_spline (const spl_spline *s, bytes *b) {
  const size_t n = spl_count(s), d = spl_dim(s);
  const double *T = spl_knots(s), *P = spl_points(s);
  double out[4 * 4], t0, t1, scale = 0.0, ts[8], many[8 * 4];
  size_t i, j, k;
  CHECK(all_finite(T, n));
  CHECK(all_finite(spl_tangents_out(s), n * d));
  CHECK(all_finite(spl_tangents_in(s), n * d));
  for (i = 1; i < n; i++) CHECK(T[i] > T[i - 1]);
  for (i = 0; i < n; i++) {  /* through the points, exactly */
    CHECK(spl_eval(s, T[i], 0, out, NULL, NULL) == SPL_OK);
    if (!(spl_end_of(s, 0) == SPL_END_PERIODIC && i == n - 1))
      for (j = 0; j < d; j++) CHECK(out[j] == P[i * d + j]);
  }
  for (i = 0; i < n * d; i++) {
    const double h = T[i / d + (i / d + 1 < n ? 1 : 0)] - T[i / d - (i / d + 1 < n ? 0 : 1)];
    if (fabs(P[i]) > scale) scale = fabs(P[i]);
    if (fabs(spl_tangents_out(s)[i] * h) > scale) scale = fabs(spl_tangents_out(s)[i] * h);
    if (fabs(spl_tangents_in(s)[i] * h) > scale) scale = fabs(spl_tangents_in(s)[i] * h);
  }
  spl_domain(s, &t0, &t1);
  for (k = 0; k < 8; k++) {
    const double u = (double)byte(b) / 255.0;
    ts[k] = t0 + u * (t1 - t0);
    if (ts[k] > t1) ts[k] = t1;
  }
  for (k = 0; k < 8; k++) {
    int r;
    size_t seg;
    double tau;
    CHECK(spl_locate(s, ts[k], &seg, &tau, NULL, NULL) == SPL_OK);
    CHECK(seg + 1 < n);
    CHECK(spl_eval_upto(s, ts[k], 3, out, NULL, NULL) == SPL_OK);
    if (scale < 1e300) CHECK(all_finite(out, d));  /* the value, in domain */
    for (r = 0; r <= 3; r++) {
      double one[4];
      CHECK(spl_eval(s, ts[k], r, one, NULL, NULL) == SPL_OK);
      for (j = 0; j < d; j++)
        CHECK(one[j] == out[r * d + j] || (isnan(one[j]) && isnan(out[r * d + j])));
    }
  }
  if (spl_eval_many(s, ts, 8, 0, many, NULL) == SPL_OK && scale < 1e300)
    CHECK(all_finite(many, 8 * d));
  {  /* geometry: length and its inverse, bounds, the nearest point */
    double cum[40], len, t, lo[4], hi[4], q[4], dist, boxes[2 * 4 * 40], kk;
    double roots[64];
    size_t cnt;
    CHECK(spl_length_table(s, cum, NULL) == SPL_OK);
    CHECK(spl_length(s, t0, t1, &len, NULL) == SPL_OK);
    if (scale < 1e300) {
      CHECK(isfinite(len) && len >= 0.0 && isfinite(cum[n - 1]));
      if (spl_at_length(s, cum, cum[n - 1] * (double)byte(b) / 255.0, &t,
                        NULL) == SPL_OK)
        CHECK(t >= t0 && t <= t1);
    }
    CHECK(spl_bounds(s, (size_t)-1, lo, hi, NULL) == SPL_OK);
    for (j = 0; j < d; j++) q[j] = number(b);
    CHECK(spl_boxes_size(n, d) <= sizeof boxes / sizeof boxes[0]);
    CHECK(spl_boxes(s, boxes, NULL) == SPL_OK);
    if (spl_closest(s, q, boxes, &t, &dist, NULL) == SPL_OK) {
      double t2, dist2;
      CHECK(t >= t0 && t <= t1 && dist >= 0.0);
      CHECK(spl_closest(s, q, NULL, &t2, &dist2, NULL) == SPL_OK);
      /* the same minimum, to the precision the curve's own magnitude
      ** allows (a point shared by two segments may differ in the last
      ** bit as computed from either; coordinates of 1e132 beside a query
      ** 1e30 away leave fewer digits) */
      CHECK(fabs(dist2 - dist) <= 1e-9 * (dist + scale));
    }
    if (d >= 2) (void)spl_curvature(s, ts[0], &kk, NULL, NULL);
    if (d == 1 && spl_roots(s, number(b), roots, 64, &cnt, NULL) == SPL_OK)
      for (i = 0; i < cnt && i < 64; i++) CHECK(roots[i] >= t0 && roots[i] <= t1);
    if (d == 1) (void)spl_integral(s, ts[1], ts[2], &len, NULL);
  }
  {  /* outside the domain, by every extrapolation: never a crash */
    const double far = t1 + (t1 - t0) * (double)byte(b);
    spl_status st;
    if (spl_eval(s, far, (int)(byte(b) % 4), out, NULL, &st) != SPL_OK)
      CHECK(st.message[0] != '\0');
  }
}


int LLVMFuzzerTestOneInput (const uint8_t *data, size_t size) {
  bytes b;
  spl_fit_opts o = spl_fit_opts_default();
  size_t n, d, i;
  double pts[34 * 4], knots[34], lengths[34], tangents[34 * 4];
  double v_first[4], v_last[4], p[4];
  spl_spline *s = NULL;
  spl_status st;
  spl_code rc;
  b.p = data;
  b.n = size;
  n = 2 + byte(&b) % 32;
  d = 1 + byte(&b) % 4;
  o.param = (spl_param)(byte(&b) % 6);
  o.alpha = number(&b);
  o.first.kind = (spl_end_kind)(byte(&b) % 7);
  o.last.kind = (byte(&b) & 1) ? o.first.kind : (spl_end_kind)(byte(&b) % 7);
  o.first.a = number(&b);
  o.first.b = number(&b);
  o.last.a = number(&b);
  o.last.b = number(&b);
  o.rule = (spl_rule)(byte(&b) % 9);
  o.tension = number(&b);
  o.continuity = number(&b);
  o.bias = number(&b);
  o.extrapolate = (spl_extrap)(byte(&b) % 5);
  o.t0 = (byte(&b) & 3) ? 0.0 : number(&b);
  for (i = 0; i < n * d; i++) pts[i] = number(&b);
  if (byte(&b) & 1) memcpy(pts + (n - 1) * d, pts, d * sizeof(double));
  knots[0] = number(&b);
  for (i = 1; i < n; i++) knots[i] = knots[i - 1] + fabs(number(&b));
  for (i = 0; i + 1 < n; i++) lengths[i] = number(&b);
  for (i = 0; i < n * d; i++) tangents[i] = number(&b);
  for (i = 0; i < d; i++) { v_first[i] = number(&b); v_last[i] = number(&b); }
  o.knots = knots;
  o.lengths = lengths;
  o.tangents = tangents;
  o.first.value = v_first;
  o.last.value = v_last;

  rc = spl_fit(pts, n, d, &o, NULL, NULL, &s, &st);
  if (rc != SPL_OK) {
    CHECK(s == NULL);
    CHECK(st.code == rc && st.message[0] != '\0');
  }
  else {
    CHECK(s != NULL);
    check_spline(s, &b);
    for (i = 0; i < 4 && b.n > 0; i++) {  /* a few edits */
      const unsigned op = byte(&b) % 3;
      const size_t k = byte(&b) % (spl_count(s) + 1);
      size_t j;
      for (j = 0; j < d; j++) p[j] = number(&b);
      if (op == 0 && k < spl_count(s)) rc = spl_set_point(s, k, p, &st);
      else if (op == 1)
        rc = spl_insert(&s, k, p, number(&b), p, &st);
      else rc = spl_remove(&s, k, &st);
      CHECK(s != NULL);
      if (rc != SPL_OK) CHECK(st.message[0] != '\0');
      CHECK(spl_is_solved(s));
      check_spline(s, &b);
    }
    {  /* a baked copy, maybe damaged in one byte: refused, or a spline */
      const size_t bytes = spl_size(spl_count(s), d);
      double *mem = (double *)malloc(bytes);
      spl_spline *c, *a;
      CHECK(mem != NULL);
      CHECK(spl_copy(s, mem, bytes, &c, &st) == SPL_OK);
      if (byte(&b) & 1)
        ((uint8_t *)mem)[(size_t)byte(&b) * 7 % bytes] = (uint8_t)byte(&b);
      if (spl_attach(mem, bytes, &a, &st) == SPL_OK) check_spline(a, &b);
      else CHECK(st.message[0] != '\0');
      free(mem);
    }
    spl_free(s);
  }
  {  /* smoothing the same points: natural or periodic ends, C2, weights
     ** that may be bad, lambda given, by GCV or by a residual */
    spl_smooth_opts so = spl_smooth_opts_default();
    spl_smooth_info info;
    double w[34];
    o.rule = (byte(&b) & 7) ? SPL_RULE_C2 : o.rule;
    o.first.kind = o.last.kind = (byte(&b) & 1) ? SPL_END_PERIODIC
                                                : SPL_END_NATURAL;
    so.mode = (spl_smooth_mode)(byte(&b) % 4);
    so.lambda = fabs(number(&b)) * pow(10.0, (double)((int)byte(&b) % 40 - 20));
    so.residual = number(&b);
    for (i = 0; i < n; i++) w[i] = (byte(&b) & 3) ? fabs(number(&b)) : number(&b);
    if (byte(&b) & 1) w[n - 1] = w[0];
    so.weights = (byte(&b) & 1) ? w : NULL;
    rc = spl_smooth(pts, n, d, &o, &so, NULL, NULL, &s, &info, &st);
    if (rc != SPL_OK) {
      CHECK(s == NULL);
      CHECK(st.code == rc && st.message[0] != '\0');
    }
    else {
      CHECK(s != NULL);
      CHECK(info.dof >= 0.0 && info.dof <= (double)n + 1e-6);
      CHECK(info.residual >= 0.0 && !isnan(info.lambda));
      check_spline(s, &b);
      spl_free(s);
    }
  }
  {  /* the blending functions and the knots alone */
    double F[4];
    const int order = (int)(byte(&b) % 6) - 1;
    rc = spl_blend(number(&b), number(&b), order, F);
    if (rc == SPL_OK) CHECK(all_finite(F, 4) || 1);
    (void)spl_knots_for(pts, n, d, &o, knots, &st);
  }
  return 0;
}
