/* profile.c - the profile object: analytic S1002 and 60E1, and cubic-spline point profiles.
 * Conventions (y toward the field side, z down, curvature convex positive) in wr_profile.h. */
#include "wr_internal.h"
#include "wr_profile.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

typedef enum { SHAPE_SPLINE = 0, SHAPE_S1002, SHAPE_60E1 } shapeKind;

/* 60E1 geometry derived once from the radii and tangent points (mm, depth positive down). */
typedef struct {
    double r1, r2, r3;         /* R300, R80, R13 */
    double y1, y2, y3;         /* end of R300, of R80, of R13 (tangent with the 1:20 side) */
    double c2y, c2z, c3y, c3z; /* centres of R80 and R13 */
    double z3, sideSlope;      /* depth at y3 and the side's slope dz/d|y| (20) */
    double yEnd;               /* end of the side */
} rail60e1;

struct wrProfile {
    wrProfileKind kind;
    shapeKind shape;
    double yMin, yMax; /* m */
    char name[64];
    unsigned warnings; /* raised when made (wrProfileGetWarnings) */
    /* spline */
    size_t n;
    double *y, *z;
    gsl_interp *interp;
    double *d2k; /* Steffen only: z'' at the points (second divided differences), else NULL */
    /* 60E1 */
    rail60e1 r;
};

static wrProfile *newProfile(wrProfileKind kind, shapeKind shape, const char *name) {
    wrProfile *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->kind = kind;
    p->shape = shape;
    snprintf(p->name, sizeof p->name, "%s", name);
    return p;
}

void wr_profile_add_warning(wrProfile *p, wrWarning w) {
    if (p) p->warnings |= 1u << w;
}

void wr_profile_set_name(wrProfile *p, const char *name) {
    if (p && name) snprintf(p->name, sizeof p->name, "%s", name);
}

/* ---------------------------------------------------------------------------------- */
/* S1002 (EN 13715), wheel_rail.md table: S and F in mm, F added to the nominal radius. */
/* ---------------------------------------------------------------------------------- */

/* Circle piece F = c + sgn sqrt(R^2 - (S - s0)^2) with its derivatives. */
static void circleF(double S, double c, double sgn, double R, double s0, double *F, double *dF,
                    double *d2F) {
    double u = S - s0;
    double q = R * R - u * u;
    if (q < 1e-12) q = 1e-12; /* the vertical end of section H at S = -70 */
    double w = sqrt(q);
    *F = c + sgn * w;
    *dF = -sgn * u / w;
    *d2F = -sgn * R * R / (q * w);
}

/* Polynomial sum a[k] S^k with derivatives (Horner). */
static void polyF(const double *a, int deg, double S, double *F, double *dF, double *d2F) {
    double f = 0, d = 0, dd = 0;
    for (int k = deg; k >= 0; k--) {
        dd = dd * S + 2.0 * d;
        d = d * S + f;
        f = f * S + a[k];
    }
    *F = f;
    *dF = d;
    *d2F = dd;
}

static void s1002(double S, double *F, double *dF, double *d2F) {
    static const double B[9] = {0.0,
                                -3.358537058e-2,
                                1.565681624e-3,
                                -2.810427944e-5,
                                5.844240864e-8,
                                -1.562379023e-8,
                                5.309217349e-15,
                                -5.957839843e-12,
                                2.646656573e-13};
    static const double C[8] = {-4.320221063e3,  -1.038384026e3,  -1.065501873e2,  -6.051367875,
                                -2.054332446e-1, -4.169739389e-3, -4.687195829e-5, -2.252755540e-7};
    if (S >= 32.15796) { /* A: straight 1:15 field-side chamfer */
        *F = 1.364323640 - 0.066666667 * S;
        *dF = -0.066666667;
        *d2F = 0.0;
    } else if (S >= -26.0) { /* B: tread polynomial */
        polyF(B, 8, S, F, dF, d2F);
    } else if (S >= -35.0) { /* C: flange root polynomial (table sign: F = -(...)) */
        polyF(C, 7, S, F, dF, d2F);
    } else if (S >= -38.426669071) { /* D */
        circleF(S, 16.446, -1.0, 13.0, -26.210665, F, dF, d2F);
    } else if (S >= -39.764473993) { /* E: straight flank */
        *F = -93.576667419 - 2.747477419 * S;
        *dF = -2.747477419;
        *d2F = 0.0;
    } else if (S >= -49.662510381) { /* F */
        circleF(S, 8.834924130, 1.0, 20.0, -58.558326413, F, dF, d2F);
    } else if (S >= -62.764705882) { /* G: flange tip */
        circleF(S, 16.0, 1.0, 12.0, -55.0, F, dF, d2F);
    } else { /* H: flange back */
        circleF(S, 9.519259302, 1.0, 20.5, -49.5, F, dF, d2F);
    }
}

/* ---------------------------------------------------------------------------------- */
/* 60E1 head (EN 13674-1 radii, wheel_rail.md): arcs tangent to each other.             */
/* ---------------------------------------------------------------------------------- */

static void init60e1(rail60e1 *r) {
    r->r1 = 300.0;
    r->r2 = 80.0;
    r->r3 = 13.0;
    r->y1 = 10.228;
    r->y2 = 26.0265;
    r->sideSlope = 20.0; /* 1:20 head side: 1 mm lateral per 20 mm down */
    /* R80 centre on the R300 normal at y1 (tangency), R13 centre on the R80 normal at y2 */
    double z1 = r->r1 - sqrt(r->r1 * r->r1 - r->y1 * r->y1);
    double s1 = r->y1 / r->r1, c1 = sqrt(1.0 - s1 * s1);
    r->c2y = r->y1 - r->r2 * s1;
    r->c2z = z1 + r->r2 * c1;
    double s2 = (r->y2 - r->c2y) / r->r2, c2 = sqrt(1.0 - s2 * s2);
    r->c3y = r->c2y + (r->r2 - r->r3) * s2;
    r->c3z = r->c2z - (r->r2 - r->r3) * c2;
    /* R13 ends where its slope equals the side's: sin(alpha) = 20/sqrt(401) */
    double sa = r->sideSlope / sqrt(1.0 + r->sideSlope * r->sideSlope);
    r->y3 = r->c3y + r->r3 * sa;
    r->z3 = r->c3z - r->r3 * sqrt(1.0 - sa * sa);
    r->yEnd = r->y3 + (35.0 - r->z3) / r->sideSlope;
}

/* Depth z (mm) at |y| = a (mm) and its derivatives in a. */
static void rail60e1Eval(const rail60e1 *r, double a, double *z, double *dz, double *d2z) {
    double cy, cz, R;
    if (a >= r->y3) {
        *z = r->z3 + r->sideSlope * (a - r->y3);
        *dz = r->sideSlope;
        *d2z = 0.0;
        return;
    }
    if (a <= r->y1) {
        cy = 0.0;
        cz = r->r1;
        R = r->r1;
    } else if (a <= r->y2) {
        cy = r->c2y;
        cz = r->c2z;
        R = r->r2;
    } else {
        cy = r->c3y;
        cz = r->c3z;
        R = r->r3;
    }
    double u = a - cy;
    double q = R * R - u * u;
    if (q < 1e-12) q = 1e-12;
    double w = sqrt(q);
    *z = cz - w;
    *dz = u / w;
    *d2z = R * R / (q * w);
}

/* ---------------------------------------------------------------------------------- */

wrProfileSplineDef wrDefaultProfileSplineDef(void) {
    wrProfileSplineDef d;
    memset(&d, 0, sizeof d);
    d.minSpacing = 1e-5;
    d.cookie = WR_PROFILE_DEF_MAGIC;
    return d;
}

/* An analytic profile's creation: the output check, the allocation (messages from fn). */
static wrStatus createAnalytic(const char *fn, wrProfileKind kind, shapeKind shape,
                               const char *name, wrProfile **out, char *err, size_t errSize) {
    if (!out) {
        wr_set_error(err, errSize, "%s: out is NULL", fn);
        return WR_EINVAL;
    }
    *out = newProfile(kind, shape, name);
    if (!*out) {
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    return WR_OK;
}

wrStatus wrProfileCreateS1002(wrProfile **out, char *err, size_t errSize) {
    wrStatus st = createAnalytic("wrProfileCreateS1002", WR_PROFILE_WHEEL, SHAPE_S1002, "S1002",
                                 out, err, errSize);
    if (st != WR_OK) return st;
    (*out)->yMin = -0.070;
    (*out)->yMax = 0.060;
    return WR_OK;
}

wrStatus wrProfileCreate60E1(wrProfile **out, char *err, size_t errSize) {
    wrStatus st = createAnalytic("wrProfileCreate60E1", WR_PROFILE_RAIL, SHAPE_60E1, "60E1", out,
                                 err, errSize);
    if (st != WR_OK) return st;
    init60e1(&(*out)->r);
    (*out)->yMin = -(*out)->r.yEnd * 1e-3;
    (*out)->yMax = (*out)->r.yEnd * 1e-3;
    return WR_OK;
}

int wr_profile_spline_def_check(const wrProfileSplineDef *d, const char *typeName, char *err,
                                size_t errSize) {
    char name[64];
    snprintf(name, sizeof name, "%s.minSpacing", typeName);
    return wr_check_cookie(d ? &d->cookie : NULL, WR_PROFILE_DEF_MAGIC, typeName,
                           "wrDefaultProfileSplineDef", err, errSize) &&
           wr_check_range(name, d->minSpacing, 0.0, WR_CLOSED, 1e-3, WR_CLOSED, err, errSize);
}

wrStatus wrProfileCreateFromPoints(const wrProfileSplineDef *def, wrProfileKind kind,
                                   const double *y, const double *z, size_t n, wrProfile **out,
                                   char *err, size_t errSize) {
    if (!out || !y || !z) {
        wr_set_error(err, errSize, "wrProfileCreateFromPoints: y, z or out is NULL");
        return WR_EINVAL;
    }
    *out = NULL;
    if (!wr_profile_spline_def_check(def, "wrProfileSplineDef", err, errSize)) return WR_EINVAL;
    return wr_profile_from_points("wrProfileCreateFromPoints", def, kind, y, z, n, out, err,
                                  errSize);
}

/* The interpolation rule (wr_internal.h, wr_profile.h).  Why: a natural cubic spline z(y)
 * through the points of a near-vertical face (a rail's gauge face, canted, where successive
 * points differ by microns in y and millimetres in z) overshoots between them: 22 mm within
 * 15 um of y on MBench_UIC60_v3.prr canted 1:40 (issue 7), and the wheelset equilibrium
 * converged onto that spike.  Steffen's interpolation (GSL, M. Steffen 1990) is monotone on
 * every interval where the data are and has an extremum only at a data extremum, so no
 * spike is possible; but it is only C1: its z'' is linear on each interval and jumps at the
 * points, so its curvature is less accurate than the spline's where the spline is sound
 * (measured on points sampled from the analytic S1002 and 60E1, in the note below).  Hence
 * the spline is kept wherever it stays within what a curve of radius >= 1 mm can bulge over
 * each chord (h^2/8R: 0.3 um for h = 0.05 mm, 1.25 um for 0.1 mm, far below any spike and far
 * above the crown's legitimate 1e-9 m), and Steffen is used for the whole profile otherwise
 * (not per interval: a mixed interpolant would lose C1 at the seams).  The spline's bulge on
 * an interval is found exactly from its cubic (the roots of its derivative).
 *
 * Accuracy on points sampled every h from the closed forms, interpolant over the whole
 * profile (S1002 y in [-67.5, 60] mm, 60E1 |y| <= 37 mm), errors against the closed form over
 * a window, without +-0.5 mm around the joints of the closed form's sections (where its own
 * curvature jumps and every interpolant errs; there up to 40-60 1/m at 0.1 mm for both).
 * "steffen+k": Steffen with the curvature below (the points' second divided differences,
 * interpolated linearly), which is what a Steffen profile reports:
 *   window                h mm  interp     max dz   max dslope  max dkappa  rms dkappa (1/m)
 *   S1002 tread -25..30   0.1   cspline    1.0e-13  3.1e-9      2.4e-4      3.1e-5
 *                               steffen    3.4e-11  3.6e-6      0.20        0.033
 *                               steffen+k  3.4e-11  3.6e-6      6.0e-4      1.4e-4
 *   S1002 flange -62..-26 0.1   cspline    8.4e-10  1.8e-5      0.12        0.0079
 *                               steffen    1.7e-8   1.7e-3      9.2         1.05
 *                               steffen+k  1.7e-8   1.7e-3      0.38        0.037
 *   60E1 head |y| <= 30   0.1   cspline    3.2e-11  7.0e-7      0.037       0.0013
 *                               steffen    3.6e-10  3.7e-5      1.33        0.19
 *                               steffen+k  3.6e-10  3.7e-5      0.014       0.0023
 *   S1002 tread           0.4   cspline    2.7e-10  1.4e-6      0.023       0.0010
 *                               steffen+k  2.2e-9   5.0e-5      0.0095      0.0022
 *   60E1 head             0.4   cspline    3.8e-8   3.9e-4      2.18        0.18
 *                               steffen+k  6.7e-8   6.3e-4      1.62        0.090
 * So Steffen costs little in z and slope but its own curvature is poor (1.33 1/m against the
 * crown's 3.33 1/m: 40 %), hence both the spline kept where it is sound and, for a Steffen
 * profile, the curvature from the divided differences (no longer exactly Steffen's z'', a
 * smoothing of it; continuous).  The Hertz curvatures of the contact points come from the
 * profiles' own evaluation (geometry.c); the search's resampled inclined rail gives only
 * heights and slopes.  None of the files of tests/data needs the fallback as read (their
 * own splines are sound); their inclined resamplings do where a face turns near vertical
 * (MBench_UIC60_v3.prr canted again to 1:35 or 1:40, the analytic 60E1's 1:20 side at 1:20). */
static double cubicBulge(double h, double z0, double z1, double d0, double d1) {
    /* Hermite cubic on [0, h]: its extrema inside beyond [min, max](z0, z1) */
    double lo = z0 < z1 ? z0 : z1, hi = z0 < z1 ? z1 : z0, worst = 0.0;
    /* z(t) = z0 + d0 t + c2 t^2 + c3 t^3 */
    double del = (z1 - z0) / h;
    double c2 = (3.0 * del - 2.0 * d0 - d1) / h, c3 = (d0 + d1 - 2.0 * del) / (h * h);
    double A = 3.0 * c3, B = 2.0 * c2, C = d0, t[2];
    int nt = 0;
    if (fabs(A) < 1e-300) {
        if (fabs(B) > 0.0) t[nt++] = -C / B;
    } else {
        double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
            double q = -0.5 * (B + (B >= 0 ? 1.0 : -1.0) * sqrt(disc));
            t[nt++] = q / A;
            if (q != 0.0) t[nt++] = C / q;
        }
    }
    for (int k = 0; k < nt; k++) {
        if (!(t[k] > 0.0 && t[k] < h)) continue;
        double v = z0 + t[k] * (d0 + t[k] * (c2 + t[k] * c3));
        double ex = v > hi ? v - hi : (v < lo ? lo - v : 0.0);
        if (ex > worst) worst = ex;
    }
    return worst;
}

int wr_interp_build(const double *y, const double *z, size_t n, gsl_interp **out, int *steffen) {
    *out = NULL;
    if (steffen) *steffen = 0;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_interp *it = gsl_interp_alloc(gsl_interp_cspline, n);
    int rc = it ? gsl_interp_init(it, y, z, n) : GSL_ENOMEM;
    int bad = 0;
    for (size_t i = 0; rc == GSL_SUCCESS && i + 1 < n && !bad; i++) {
        double h = y[i + 1] - y[i], d0, d1;
        gsl_interp_eval_deriv_e(it, y, z, y[i], NULL, &d0);
        gsl_interp_eval_deriv_e(it, y, z, y[i + 1], NULL, &d1);
        bad = !(cubicBulge(h, z[i], z[i + 1], d0, d1) <= h * h / (8.0 * WR_INTERP_RADIUS_MIN));
    }
    if (rc == GSL_SUCCESS && bad) {
        gsl_interp_free(it);
        it = gsl_interp_alloc(gsl_interp_steffen, n);
        rc = it ? gsl_interp_init(it, y, z, n) : GSL_ENOMEM;
        if (steffen) *steffen = 1;
    }
    gsl_set_error_handler(old);
    if (rc != GSL_SUCCESS) {
        if (it) gsl_interp_free(it);
        return rc;
    }
    *out = it;
    return GSL_SUCCESS;
}

wrStatus wr_profile_from_points(const char *who, const wrProfileSplineDef *def, wrProfileKind kind,
                                const double *y, const double *z, size_t n, wrProfile **out,
                                char *err, size_t errSize) {
    *out = NULL;
    wrProfileSplineDef d = *def;
    if (kind != WR_PROFILE_WHEEL && kind != WR_PROFILE_RAIL) {
        wr_set_error(err, errSize, "%s: kind = %d, expected WR_PROFILE_WHEEL or WR_PROFILE_RAIL",
                     who, (int)kind);
        return WR_EINVAL;
    }
    if (n < 4) {
        wr_set_error(err, errSize, "%s: %zu points, expected at least 4", who, n);
        return WR_EINVAL;
    }
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(y[i]) || !isfinite(z[i])) {
            wr_set_error(err, errSize, "%s: point %zu is not finite (y = %g, z = %g)", who, i, y[i],
                         z[i]);
            return WR_EINVAL;
        }
    }
    int dir = y[n - 1] > y[0] ? 1 : -1;
    for (size_t i = 1; i < n; i++) {
        if (!((y[i] - y[i - 1]) * dir > 0.0)) {
            wr_set_error(err, errSize,
                         "%s: y is not strictly monotonic at point %zu (y = %.9g after %.9g)", who,
                         i, y[i], y[i - 1]);
            return WR_EINVAL;
        }
    }
    wrProfile *p = newProfile(kind, SHAPE_SPLINE, "points");
    if (!p) {
        wr_set_error(err, errSize, "%s: out of memory", who);
        return WR_ENOMEM;
    }
    p->y = malloc(n * sizeof *p->y);
    p->z = malloc(n * sizeof *p->z);
    if (!p->y || !p->z) {
        wrProfileDestroy(p);
        wr_set_error(err, errSize, "%s: out of memory", who);
        return WR_ENOMEM;
    }
    /* ascending copy, thinned: a kept point is at least minSpacing from the previous one;
       the last point is always kept (it replaces a too-close predecessor) */
    size_t m = 0;
    for (size_t k = 0; k < n; k++) {
        size_t i = dir > 0 ? k : n - 1 - k;
        if (m > 0 && y[i] - p->y[m - 1] < d.minSpacing) {
            if (k == n - 1 && m > 1) {
                p->y[m - 1] = y[i];
                p->z[m - 1] = z[i];
            }
            continue;
        }
        p->y[m] = y[i];
        p->z[m] = z[i];
        m++;
    }
    if (m < 4) {
        wrProfileDestroy(p);
        wr_set_error(err, errSize,
                     "%s: only %zu points left after removing points closer than minSpacing = "
                     "%g m, expected at least 4",
                     who, m, d.minSpacing);
        return WR_EINVAL;
    }
    p->n = m;
    p->yMin = p->y[0];
    p->yMax = p->y[m - 1];
    int steffen = 0;
    int rc = wr_interp_build(p->y, p->z, m, &p->interp, &steffen);
    if (rc == GSL_SUCCESS && steffen) { /* its curvature: see evalInside */
        p->d2k = malloc(m * sizeof *p->d2k);
        if (!p->d2k) rc = GSL_ENOMEM;
        for (size_t i = 1; p->d2k && i + 1 < m; i++)
            p->d2k[i] = 2.0 *
                        ((p->z[i + 1] - p->z[i]) / (p->y[i + 1] - p->y[i]) -
                         (p->z[i] - p->z[i - 1]) / (p->y[i] - p->y[i - 1])) /
                        (p->y[i + 1] - p->y[i - 1]);
        if (p->d2k) {
            p->d2k[0] = p->d2k[1];
            p->d2k[m - 1] = p->d2k[m - 2];
        }
    }
    if (rc != GSL_SUCCESS) {
        wrProfileDestroy(p);
        wr_set_error(err, errSize, "%s: the spline cannot be built (%s)", who, gsl_strerror(rc));
        return rc == GSL_ENOMEM ? WR_ENOMEM : WR_EINVAL;
    }
    *out = p;
    return WR_OK;
}

void wrProfileDestroy(wrProfile *p) {
    if (!p) return;
    if (p->interp) gsl_interp_free(p->interp);
    free(p->d2k);
    free(p->y);
    free(p->z);
    free(p);
}

wrProfileKind wrProfileGetKind(const wrProfile *p) { return p->kind; }

void wrProfileGetRange(const wrProfile *p, double *yMin, double *yMax) {
    if (yMin) *yMin = p->yMin;
    if (yMax) *yMax = p->yMax;
}

const char *wrProfileGetName(const wrProfile *p) { return p->name; }

/* Raw evaluation inside the range, SI. */
static void evalInside(const wrProfile *p, double y, double *z, double *dz, double *d2z) {
    switch (p->shape) {
    case SHAPE_S1002: {
        double F, dF, d2F;
        s1002(y * 1e3, &F, &dF, &d2F);
        if (dF > 1e6) dF = 1e6;
        if (dF < -1e6) dF = -1e6;
        *z = F * 1e-3;
        *dz = dF;
        *d2z = d2F * 1e3;
        break;
    }
    case SHAPE_60E1: {
        double a = fabs(y * 1e3), zz, d, dd;
        rail60e1Eval(&p->r, a, &zz, &d, &dd);
        *z = zz * 1e-3;
        *dz = y < 0 ? -d : d;
        *d2z = dd * 1e3;
        break;
    }
    default: {
        /* gsl_interp_eval_e* return an error only outside the range, excluded by the caller */
        double yy = y;
        if (yy < p->yMin) yy = p->yMin;
        if (yy > p->yMax) yy = p->yMax;
        gsl_interp_eval_e(p->interp, p->y, p->z, yy, NULL, z);
        gsl_interp_eval_deriv_e(p->interp, p->y, p->z, yy, NULL, dz);
        if (p->d2k) {
            /* Steffen's own z'' is linear on each interval and jumps at the points (0.2 1/m
               on the S1002 tread, 1.3 1/m on the 60E1 head at 0.1 mm spacing); the points'
               second divided differences interpolated linearly are continuous and as
               accurate as the cubic spline's (table above) */
            size_t i = gsl_interp_bsearch(p->y, yy, 0, p->n - 1);
            double u = (yy - p->y[i]) / (p->y[i + 1] - p->y[i]);
            *d2z = (1.0 - u) * p->d2k[i] + u * p->d2k[i + 1];
        } else
            gsl_interp_eval_deriv2_e(p->interp, p->y, p->z, yy, NULL, d2z);
        break;
    }
    }
}

void wrProfileEval(const wrProfile *p, double y, wrProfilePoint *out) {
    int inside = 1;
    double z, dz, d2z;
    if (y < p->yMin || y > p->yMax || !(y == y)) {
        double ye = y < p->yMin ? p->yMin : p->yMax;
        evalInside(p, ye, &z, &dz, &d2z);
        if (y == y) z += dz * (y - ye);
        d2z = 0.0;
        inside = 0;
    } else {
        evalInside(p, y, &z, &dz, &d2z);
    }
    out->z = z;
    out->dz = dz;
    out->d2z = d2z;
    double k = d2z / pow(1.0 + dz * dz, 1.5);
    out->curvature = p->kind == WR_PROFILE_WHEEL ? -k : k;
    out->inside = inside;
}

void wr_profile_eval_z(const wrProfile *p, double y, double *z, double *dz, double *d2z) {
    double dd;
    if (y < p->yMin || y > p->yMax || !(y == y)) { /* wrProfileEval's extension */
        double ye = y < p->yMin ? p->yMin : p->yMax;
        evalInside(p, ye, z, dz, &dd);
        if (y == y) *z += *dz * (y - ye);
        dd = 0.0;
    } else
        evalInside(p, y, z, dz, &dd);
    if (d2z) *d2z = dd;
}

unsigned wrProfileGetWarnings(const wrProfile *p) { return p->warnings; }

/* The crossing of depth zc walking from y0 by steps dy (sign = direction); NaN when none. */
static double depthCrossing(const wrProfile *p, double y0, double dy, double zc) {
    double ya = y0, za = wrProfileZ(p, ya);
    for (;;) {
        double yb = ya + dy;
        if (yb < p->yMin || yb > p->yMax) return NAN;
        double zb = wrProfileZ(p, yb);
        if (zb >= zc) return ya + (yb - ya) * (zc - za) / (zb - za);
        ya = yb;
        za = zb;
    }
}

double wrProfileRailTilt(const wrProfile *p) {
    if (p->kind != WR_PROFILE_RAIL) return NAN;
    /* the highest point (smallest depth) on a 0.05 mm grid */
    double step = 5e-5, yTop = p->yMin, zTop = HUGE_VAL;
    for (double y = p->yMin; y <= p->yMax; y += step) {
        double z = wrProfileZ(p, y);
        if (z < zTop) {
            zTop = z;
            yTop = y;
        }
    }
    double zc = zTop + 0.014;
    double yg = depthCrossing(p, yTop, -step, zc), yf = depthCrossing(p, yTop, step, zc);
    if (!(yg == yg) || !(yf == yf)) return NAN;
    double m = 0.5 * (yg + yf), h = 0.002;
    return -(wrProfileZ(p, m + h) - wrProfileZ(p, m - h)) / (2.0 * h);
}

double wrProfileZ(const wrProfile *p, double y) {
    wrProfilePoint q;
    wrProfileEval(p, y, &q);
    return q.z;
}
