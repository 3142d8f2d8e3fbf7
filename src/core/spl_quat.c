/*
** spl_quat.c -- quaternions {x, y, z, w} (scalar last): products, rotation
** vectors and their rate coefficients, matrices, axis-angle and Euler
** angles as SciPy's Rotation makes them (docs/math.md, "Rotation
** splines"). Every function reads its arguments and writes its outputs;
** none keeps state.
*/
#include <math.h>
#include <string.h>

#include "spl_quat.h"
#include "spl_status.h"


void spl__qmul (const double *a, const double *b, double *out) {
  out[0] = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
  out[1] = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
  out[2] = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
  out[3] = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
}


void spl__qmul_conj (const double *a, const double *b, double *out) {
  const double c[4] = { -a[0], -a[1], -a[2], a[3] };
  spl__qmul(c, b, out);
}


void spl__cross (const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}


/* sin(h) / h and cos(h) as series in h^2 = x, for h^2 <= 2.5 (|h| <=
** pi/2): the terms past the twelfth are below 1e-18 there. One rotation
** costs no sqrt and no libm call this way, and h = 0 needs no branch. */
static const double SIN_C[12] = {
  1.0, -0.16666666666666666, 0.008333333333333333, -0.0001984126984126984,
  2.7557319223985893e-06, -2.505210838544172e-08, 1.6059043836821613e-10,
  -7.647163731819816e-13, 2.8114572543455206e-15, -8.22063524662433e-18,
  1.9572941063391263e-20, -3.868170170630684e-23
};
static const double COS_C[12] = {
  1.0, -0.5, 0.041666666666666664, -0.001388888888888889,
  2.48015873015873e-05, -2.755731922398589e-07, 2.08767569878681e-09,
  -1.1470745597729725e-11, 4.779477332387385e-14, -1.5619206968586225e-16,
  4.110317623312165e-19, -8.896791392450574e-22
};

static double horner (const double *c, double x) {
  double y = c[11];
  int k;
  for (k = 10; k >= 0; k--) y = y * x + c[k];
  return y;
}


void spl__q_from_rotvec (const double *v, double *q) {
  const double x = 0.25 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double s, c;  /* sin(h) / (2h) and cos(h), h = |v| / 2 */
  if (x <= 2.5) {
    s = 0.5 * horner(SIN_C, x);
    c = horner(COS_C, x);
  } else {
    const double h = sqrt(x);
    s = sin(h) / (2 * h);
    c = cos(h);
  }
  q[0] = s * v[0];
  q[1] = s * v[1];
  q[2] = s * v[2];
  q[3] = c;
}


void spl__q_to_rotvec (const double *q, double *v) {
  const double sg = q[3] < 0 ? -1.0 : 1.0;
  const double w = sg * q[3];
  const double s = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  double f;
  /* angle / sin(angle / 2), angle = 2 atan2(s, w); by atan's series
  ** while s / w is tiny (w is then about 1) */
  if (s < 1e-4 * w) {
    const double x2 = (s / w) * (s / w);
    f = 2.0 / w * (1.0 - x2 / 3.0 + x2 * x2 / 5.0);
  } else {
    f = 2.0 * atan2(s, w) / s;
  }
  v[0] = sg * f * q[0];
  v[1] = sg * f * q[1];
  v[2] = sg * f * q[2];
}


/* sum_k c_k x^k, k = 0..m-1, given c_0 and the ratio c_{k+1}/c_k as a
** function of k: the series of the coefficients below. */
static double series (double x, double c, double (*ratio) (int), int m) {
  double sum = 0, p = 1;
  int k;
  for (k = 0; k < m; k++) {
    sum += c * p;
    c *= ratio(k);
    p *= x;
  }
  return sum;
}

/* (1 - cos th)/th^2 = sum (-1)^k th^2k / (2k+2)! */
static double r_k1 (int k) { return -1.0 / ((2.0 * k + 3) * (2.0 * k + 4)); }
/* (th - sin th)/th^3 = sum (-1)^k th^2k / (2k+3)! */
static double r_k2 (int k) { return -1.0 / ((2.0 * k + 4) * (2.0 * k + 5)); }

/* n1 = sum_{j>=0} (-1)^j (2j+2) th^2j / (2j+4)!  and
** n2 = sum_{j>=0} (-1)^(j+1) (2j+2) th^2j / (2j+5)!  (docs/math.md). */
static double n_series (double t2, int odd) {
  double sum = 0, p = 1, f = odd ? 120.0 : 24.0;  /* (4 + odd)! */
  int j;
  for (j = 0; j < 16; j++) {
    const double term = (2.0 * j + 2) * p / f;
    sum += ((j & 1) ? -term : term);
    p *= t2;
    f *= (2.0 * j + 5 + odd) * (2.0 * j + 6 + odd);
  }
  return odd ? -sum : sum;
}


void spl__rotvec_coeffs (double th, spl__rvk *c) {
  const double t2 = th * th;
  if (th < 1.0) {
    c->k1 = series(t2, 0.5, r_k1, 16);
    c->k2 = series(t2, 1.0 / 6.0, r_k2, 16);
    c->n1 = n_series(t2, 0);
    c->n2 = n_series(t2, 1);
  } else {
    const double s = sin(th), co = cos(th), h = sin(0.5 * th);
    c->k1 = 2.0 * h * h / t2;
    c->k2 = (th - s) / (t2 * th);
    c->n1 = (4.0 * h * h - th * s) / (t2 * t2);
    c->n2 = (3.0 * s - th * co - 2.0 * th) / (t2 * t2 * th);
  }
}


double spl__rotvec_back (double th) {
  const double t2 = th * th;
  if (th < 0.3)  /* |B_2k| th^(2k-2) / (2k)!, k = 1..6 */
    return 1.0 / 12 + t2 * (1.0 / 720 + t2 * (1.0 / 30240 + t2 * (
           1.0 / 1209600 + t2 * (1.0 / 47900160 + t2 / 1892437580.3))));
  return (1.0 - 0.5 * th / tan(0.5 * th)) / t2;
}


/* out = v - k1 (r x v) + k2 r x (r x v) */
static void rate_of (const double *r, const spl__rvk *c, const double *v,
                     double *out) {
  double cp[3], ccp[3];
  int i;
  spl__cross(r, v, cp);
  spl__cross(r, cp, ccp);
  for (i = 0; i < 3; i++) out[i] = v[i] - c->k1 * cp[i] + c->k2 * ccp[i];
}


void spl__rotvec_rate (const double *r, const double *rd, const double *rdd,
                       double *w, double *a) {
  spl__rvk c;
  spl__rotvec_coeffs(sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), &c);
  if (w != NULL) rate_of(r, &c, rd, w);
  if (a != NULL) {
    const double dp = r[0] * rd[0] + r[1] * rd[1] + r[2] * rd[2];
    double cp[3], ccp[3], dccp[3];
    int i;
    rate_of(r, &c, rdd, a);
    spl__cross(r, rd, cp);
    spl__cross(r, cp, ccp);
    spl__cross(rd, cp, dccp);
    for (i = 0; i < 3; i++)
      a[i] += dp * (c.n1 * cp[i] + c.n2 * ccp[i]) + c.k2 * dccp[i];
  }
}


/* ------------------------------------------------------------------------
** The public helpers
** ---------------------------------------------------------------------- */

static spl_code check_finite (const double *v, size_t m, const char *what,
                              spl_status *st) {
  size_t i;
  for (i = 0; i < m; i++)
    if (!isfinite(v[i]))
      return spl__fail(st, SPL_ENONFINITE,
                       spl__at_value(SPL_FIELD_ROTATIONS, SPL_ITEM_NONE, 0,
                                     i, v[i]),
                       NULL, "%s component %zu is not finite (%g)", what,
                       i + 1, v[i]);
  return SPL_OK;
}


spl_code spl_quat_normalize (const double *q, double *out, spl_status *st) {
  double big = 0, s = 0, u[4];
  int i;
  spl_code rc = spl__need(q, SPL_FIELD_ROTATIONS, "the quaternion", st);
  if (rc == SPL_OK)
    rc = spl__need(out, SPL_FIELD_OUTPUT, "the output", st);
  if (rc == SPL_OK) rc = check_finite(q, 4, "quaternion", st);
  if (rc != SPL_OK) return rc;
  for (i = 0; i < 4; i++) big = fmax(big, fabs(q[i]));
  if (big == 0)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_ROTATIONS, SPL_ITEM_NONE, 0), NULL,
                     "the quaternion is zero");
  for (i = 0; i < 4; i++) { u[i] = q[i] / big; s += u[i] * u[i]; }
  s = sqrt(s);
  for (i = 0; i < 4; i++) out[i] = u[i] / s;
  return SPL_OK;
}


void spl_quat_mul (const double *a, const double *b, double *out) {
  double r[4];
  spl__qmul(a, b, r);
  memcpy(out, r, sizeof r);
}


void spl_quat_inverse (const double *q, double *out) {
  out[0] = -q[0];
  out[1] = -q[1];
  out[2] = -q[2];
  out[3] = q[3];
}


void spl_quat_rotate (const double *q, const double *v, double *out) {
  double t[3], u[3];
  int i;
  spl__cross(q, v, t);               /* t = 2 (u x v) */
  for (i = 0; i < 3; i++) t[i] *= 2.0;
  spl__cross(q, t, u);
  for (i = 0; i < 3; i++) out[i] = v[i] + q[3] * t[i] + u[i];
}


void spl_quat_to_matrix (const double *q, double *m) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y - z * w);
  m[2] = 2 * (x * z + y * w);
  m[3] = 2 * (x * y + z * w);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z - x * w);
  m[6] = 2 * (x * z - y * w);
  m[7] = 2 * (y * z + x * w);
  m[8] = 1 - 2 * (x * x + y * y);
}


/* Shepperd's choice of the largest of trace and diagonal, as SciPy 1.10's
** from_matrix makes it (the matrix is not orthogonalised first). */
spl_code spl_quat_from_matrix (const double *m, double *q, spl_status *st) {
  double u[4], dec[4];
  int c, i;
  spl_code rc = spl__need(m, SPL_FIELD_ROTATIONS, "the matrix", st);
  if (rc == SPL_OK) rc = spl__need(q, SPL_FIELD_OUTPUT, "the output", st);
  if (rc == SPL_OK) rc = check_finite(m, 9, "matrix", st);
  if (rc != SPL_OK) return rc;
  for (i = 0; i < 3; i++) dec[i] = m[4 * i];
  dec[3] = m[0] + m[4] + m[8];
  for (c = 0, i = 1; i < 4; i++)
    if (dec[i] > dec[c]) c = i;
  if (c == 3) {
    u[0] = m[7] - m[5];
    u[1] = m[2] - m[6];
    u[2] = m[3] - m[1];
    u[3] = 1 + dec[3];
  } else {
    const int j = (c + 1) % 3, k = (j + 1) % 3;
    u[c] = 1 - dec[3] + 2 * m[4 * c];
    u[j] = m[3 * j + c] + m[3 * c + j];
    u[k] = m[3 * k + c] + m[3 * c + k];
    u[3] = m[3 * k + j] - m[3 * j + k];
  }
  return spl_quat_normalize(u, q, st);
}


spl_code spl_quat_from_axis_angle (const double *axis, double angle,
                                   double *q, spl_status *st) {
  double a[4] = { 0, 0, 0, 0 }, s;
  spl_code rc = spl__need(axis, SPL_FIELD_ROTATIONS, "the axis", st);
  if (rc == SPL_OK) rc = spl__need(q, SPL_FIELD_OUTPUT, "the output", st);
  if (rc == SPL_OK) rc = check_finite(axis, 3, "axis", st);
  if (rc == SPL_OK && !isfinite(angle))
    rc = spl__fail(st, SPL_ENONFINITE,
                   spl__at_value(SPL_FIELD_ROTATIONS, SPL_ITEM_NONE, 0,
                                 SPL_NO_COORD, angle),
                   NULL, "the angle is not finite (%g)", angle);
  if (rc != SPL_OK) return rc;
  memcpy(a, axis, 3 * sizeof *a);
  if (spl_quat_normalize(a, a, NULL) != SPL_OK)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_ROTATIONS, SPL_ITEM_NONE, 0), NULL,
                     "the axis is zero");
  s = sin(0.5 * angle);
  q[0] = s * a[0];
  q[1] = s * a[1];
  q[2] = s * a[2];
  q[3] = cos(0.5 * angle);
  return SPL_OK;
}


/* 0, 1, 2 for x, y, z (either case), -1 otherwise. */
static int axis_of (char c) {
  if (c == 'x' || c == 'X') return 0;
  if (c == 'y' || c == 'Y') return 1;
  if (c == 'z' || c == 'Z') return 2;
  return -1;
}


spl_code spl_quat_from_euler (const char *seq, const double *angles,
                              double *q, spl_status *st) {
  double r[4] = { 0, 0, 0, 1 };
  size_t len, i;
  int intrinsic;
  spl_code rc = spl__need(seq, SPL_FIELD_SEQUENCE, "the sequence", st);
  if (rc == SPL_OK) rc = spl__need(angles, SPL_FIELD_ROTATIONS,
                                   "the angles", st);
  if (rc == SPL_OK) rc = spl__need(q, SPL_FIELD_OUTPUT, "the output", st);
  if (rc != SPL_OK) return rc;
  len = strlen(seq);
  intrinsic = len > 0 && seq[0] >= 'X' && seq[0] <= 'Z';
  for (i = 0; i < len && i < 4; i++)
    if (axis_of(seq[i]) < 0 || (seq[i] >= 'X' && seq[i] <= 'Z') != intrinsic
        || (i > 0 && axis_of(seq[i]) == axis_of(seq[i - 1])))
      break;
  if (len < 1 || len > 3 || i < len)
    return spl__fail(st, SPL_EARG,
                     spl__at(SPL_FIELD_SEQUENCE, SPL_ITEM_NONE, 0), NULL,
                     "unknown Euler sequence \"%.8s%s\" (1 to 3 axes of "
                     "\"xyz\" (extrinsic) or of \"XYZ\" (intrinsic), no "
                     "axis twice in a row)", seq, len > 8 ? "..." : "");
  rc = check_finite(angles, len, "angle", st);
  if (rc != SPL_OK) return rc;
  for (i = 0; i < len; i++) {
    double e[4] = { 0, 0, 0, 0 }, t[4];
    e[axis_of(seq[i])] = sin(0.5 * angles[i]);
    e[3] = cos(0.5 * angles[i]);
    /* intrinsic: each turn about the turned axes, r e; extrinsic: about
    ** the fixed ones, e r */
    if (intrinsic) spl__qmul(r, e, t);
    else spl__qmul(e, r, t);
    memcpy(r, t, sizeof r);
  }
  memcpy(q, r, sizeof r);
  return SPL_OK;
}


void spl_quat_slerp (const double *a, const double *b, double h,
                     double *out) {
  double d[4], v[3], e[4];
  int i;
  spl__qmul_conj(a, b, d);
  spl__q_to_rotvec(d, v);
  for (i = 0; i < 3; i++) v[i] *= h;
  spl__q_from_rotvec(v, e);
  spl__qmul(a, e, out);
}


void spl_quat_from_rotvec (const double *v, double *q) {
  spl__q_from_rotvec(v, q);
}


void spl_quat_to_rotvec (const double *q, double *v) {
  spl__q_to_rotvec(q, v);
}
