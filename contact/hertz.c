/* hertz.c - Hertz normal contact: curvatures, eccentricity solve, force-penetration law,
 * Hunt-Crossley damping.
 *
 * Theory (Johnson, Contact Mechanics, 1985, sec. 4.2; wheel_rail.md "Hertz normal contact"):
 * with A the relative curvature along x and B along y (both > 0), the ellipse of
 * eccentricity e (modulus of the complete elliptic integrals K(e), E(e)) satisfies
 *     B/A = [E/(1 - e^2) - K] / (K - E)          (when B >= A, so that a >= b)
 *     a^3 = 3 N (K - E) / (2 pi E* e^2 A),  b = a sqrt(1 - e^2),
 *     penetration = 3 N K / (2 pi a E*),  E* = [(1 - nu1^2)/E1 + (1 - nu2^2)/E2]^-1
 * (Hertz's "approach" is the penetration of this library).  When A > B the roles of x and y
 * swap (b >= a).  Because a ~ N^(1/3) and penetration ~ N^(2/3), the whole solution is fixed
 * by A, B, E* once: a = a1 N^(1/3), b = b1 N^(1/3), N = C penetration^1.5.
 * wrHertzShapeComputeExact does the transcendental solve: it solves for k' = b/a (or a/b) on
 * a log scale by safeguarded (Illinois) regula falsi to a relative accuracy of 1e-13 in B/A,
 * using D(e) = (K - E)/e^2 so that no cancellation occurs near the circle (two GSL elliptic
 * integrals per iteration).  wrHertzShapeCompute, called per contact and sub-step by the
 * vehicle, interpolates a table of that solve instead (cubic Hermite over ln(B/A), made once;
 * see "The shape table" below), within 1e-9 of it.  wrHertzAtForce and wrHertzAtPenetration
 * are then closed-form and cheap. */
#include "wr_hertz.h"
#include "wr_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define HERTZ_RATIO_MIN 1e-8
#define HERTZ_RATIO_MAX 1e8

static wrStatus nullArgument(const char *fn, const char *what, char *err, size_t errSize) {
    wr_set_error(err, errSize, "%s: %s is NULL", fn, what);
    return WR_EINVAL;
}

wrContactCurvatures wrDefaultContactCurvatures(void) {
    wrContactCurvatures g = {0.0, 0.0, 0.0, 0.0, 0.0};
    return g;
}

wrStatus wrHertzCurvatures(const wrContactCurvatures *geo, double *A, double *B, char *err,
                           size_t errSize) {
    if (!geo || !A || !B) return nullArgument("wrHertzCurvatures", "geo, A or B", err, errSize);
    if (!wr_check_range("wrContactCurvatures.rollingRadius", geo->rollingRadius, 0.0, WR_OPEN,
                        INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrContactCurvatures.contactAngle", geo->contactAngle, -0.5 * M_PI, WR_OPEN,
                        0.5 * M_PI, WR_OPEN, err, errSize) ||
        !wr_check_range("wrContactCurvatures.wheelProfileCurvature", geo->wheelProfileCurvature,
                        -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrContactCurvatures.railProfileCurvature", geo->railProfileCurvature,
                        -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrContactCurvatures.railLongCurvature", geo->railLongCurvature, -INFINITY,
                        WR_OPEN, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    /* Meusnier: the wheel circle of radius r seen in the tangent plane tilted by gamma */
    double a = 0.5 * (cos(geo->contactAngle) / geo->rollingRadius + geo->railLongCurvature);
    double b = 0.5 * (geo->wheelProfileCurvature + geo->railProfileCurvature);
    if (!wr_check_range("wrHertzCurvatures: the longitudinal relative curvature A = "
                        "(cos(contactAngle)/rollingRadius + railLongCurvature)/2 (conformal "
                        "contact is not Hertzian)",
                        a, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzCurvatures: the lateral relative curvature B = "
                        "(wheelProfileCurvature + railProfileCurvature)/2 (conformal contact is "
                        "not Hertzian)",
                        b, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    *A = a;
    *B = b;
    return WR_OK;
}

wrStatus wrHertzModulus(double E1, double nu1, double E2, double nu2, double *Estar, char *err,
                        size_t errSize) {
    if (!Estar) return nullArgument("wrHertzModulus", "Estar", err, errSize);
    if (!wr_check_range("wrHertzModulus: E1", E1, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzModulus: E2", E2, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzModulus: nu1", nu1, 0.0, WR_CLOSED, 0.5, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzModulus: nu2", nu2, 0.0, WR_CLOSED, 0.5, WR_OPEN, err, errSize))
        return WR_EINVAL;
    *Estar = 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
    return WR_OK;
}

/* K and D = (K - E)/k^2 for the complementary modulus kp = sqrt(1 - k^2) in (0, 1], by
 * Carlson's integrals K = RF(0, kp^2, 1), D = RD(0, kp^2, 1)/3 (DLMF 19.25.1, from
 * E = RF - k^2 RD/3): taking kp itself, not k, keeps the full relative accuracy of K and D
 * for a slender ellipse (kp = 1e-5 at B/A = 1e8 puts k within 5e-11 of 1, where a rounded k
 * would leave kp with only 6 correct digits).  0 on a GSL failure. */
static int ellipticKD(double kp, double *K, double *D) {
    gsl_sf_result rk, rd;
    /* GSL's default error handler aborts: never hand it an argument outside its domain */
    if (!(kp > 0.0 && kp <= 1.0)) return 0;
    double y = kp * kp;
    if (gsl_sf_ellint_RF_e(0.0, y, 1.0, GSL_PREC_DOUBLE, &rk) != GSL_SUCCESS) return 0;
    if (gsl_sf_ellint_RD_e(0.0, y, 1.0, GSL_PREC_DOUBLE, &rd) != GSL_SUCCESS) return 0;
    *K = rk.val;
    *D = rd.val / 3.0;
    return isfinite(*K) && isfinite(*D) && *D > 0.0;
}

/* ln of the curvature ratio (large/small) that belongs to the axis ratio kp = minor/major,
 * t = ln(kp): ratio = [E/(1 - e^2) - K]/(K - E) = (K/D - 1)/kp^2, since
 * E - kp^2 K = e^2 (K - D). */
static int logRatioOf(double t, double *out) {
    double K, D;
    if (!ellipticKD(exp(t), &K, &D)) return 0;
    *out = log(K / D - 1.0) - 2.0 * t;
    return isfinite(*out);
}

/* The exact eccentricity solve for ln(r) = target >= 0 (r the large over the small
 * curvature): kp = k' = minor/major, K(e) and D(e) = (K - E)/e^2.  WR_ENAN (a non-finite
 * value) or WR_ENOCONV (no bracketed root) on failure. */
static wrStatus solveExact(double target, double *kpOut, double *KOut, double *DOut) {
    double kp = 1.0, K = 0.5 * M_PI, D = 0.25 * M_PI;
    if (target > 1e-15) {
        /* bracket t = ln(kp) in [lo, 0]: g(t) = logRatio(t) - target decreases with t */
        double hi = 0.0, ghi = -target;
        double lo = -(2.0 / 3.0) * target - 1.0, glo;
        if (!logRatioOf(lo, &glo)) return WR_ENAN;
        while (glo - target <= 0.0) {
            hi = lo;
            ghi = glo - target;
            lo -= 2.0;
            if (lo < -40.0) return WR_ENOCONV;
            if (!logRatioOf(lo, &glo)) return WR_ENAN;
        }
        glo -= target;
        /* Illinois regula falsi: near-linear in t, converges superlinearly */
        int side = 0;
        double t = hi;
        for (int it = 0; it < 200; it++) {
            t = (lo * ghi - hi * glo) / (ghi - glo);
            double gt;
            if (!logRatioOf(t, &gt)) return WR_ENAN;
            gt -= target;
            if (fabs(gt) < 1e-13 || hi - lo < 1e-15) break;
            if (gt > 0.0) {
                lo = t;
                glo = gt;
                if (side == -1) ghi *= 0.5;
                side = -1;
            } else {
                hi = t;
                ghi = gt;
                if (side == 1) glo *= 0.5;
                side = 1;
            }
        }
        kp = exp(t);
        if (!ellipticKD(kp, &K, &D)) return WR_ENAN;
    }
    *kpOut = kp;
    *KOut = K;
    *DOut = D;
    return WR_OK;
}

/* The inputs of both solvers and their ranges, the error naming fn. */
static wrStatus checkShapeInput(const char *fn, double A, double B, double Estar,
                                const wrHertzShape *s, char *err, size_t errSize) {
    if (!s) return nullArgument(fn, "shape", err, errSize);
    if (A > 0.0 && A < INFINITY && B > 0.0 && B < INFINITY && Estar >= WR_HERTZ_ESTAR_MIN &&
        Estar <= WR_HERTZ_ESTAR_MAX && B / A >= HERTZ_RATIO_MIN && B / A <= HERTZ_RATIO_MAX)
        return WR_OK; /* the common case without formatting a field name */
    char what[64];
    snprintf(what, sizeof what, "%s: A", fn);
    if (!wr_check_range(what, A, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize)) return WR_EINVAL;
    snprintf(what, sizeof what, "%s: B", fn);
    if (!wr_check_range(what, B, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize)) return WR_EINVAL;
    snprintf(what, sizeof what, "%s: Estar", fn);
    if (!wr_check_range(what, Estar, WR_HERTZ_ESTAR_MIN, WR_CLOSED, WR_HERTZ_ESTAR_MAX, WR_CLOSED,
                        err, errSize))
        return WR_EINVAL;
    snprintf(what, sizeof what, "%s: B/A", fn);
    if (!wr_check_range(what, B / A, HERTZ_RATIO_MIN, WR_CLOSED, HERTZ_RATIO_MAX, WR_CLOSED, err,
                        errSize))
        return WR_EINVAL;
    return WR_OK;
}

/* The shape from the axis ratio kp = minor/major, K(e), the major semi-axis at N = 1 and
 * ref = cbrt(3/(4 E* (A + B))) (both solvers); WR_ENAN when a result is not finite. */
static wrStatus fillShape(double A, double B, double Estar, double kp, double K, double major,
                          double ref, wrHertzShape *s) {
    s->A = A;
    s->B = B;
    s->Estar = Estar;
    s->e = sqrt((1.0 - kp) * (1.0 + kp));
    if (B >= A) {
        s->a1 = major;
        s->b1 = kp * major;
    } else {
        s->b1 = major;
        s->a1 = kp * major;
    }
    s->ratio = s->a1 / s->b1;
    s->penetration1 = 3.0 * K / (2.0 * M_PI * major * Estar);
    s->C = 1.0 / (s->penetration1 * sqrt(s->penetration1)); /* penetration1^-1.5 */
    s->m = s->a1 / ref;
    s->n = s->b1 / ref;
    if (!(isfinite(s->a1) && isfinite(s->b1) && isfinite(s->penetration1) && isfinite(s->C) &&
          isfinite(s->m) && isfinite(s->n) && s->C > 0.0))
        return WR_ENAN;
    return WR_OK;
}

static wrStatus shapeFailed(const char *fn, wrStatus st, double A, double B, char *err,
                            size_t errSize) {
    if (st == WR_ENOCONV)
        wr_set_error(err, errSize,
                     "%s: the eccentricity equation has no bracketed root for B/A = %g "
                     "(ln(b/a) below -40)",
                     fn, B / A);
    else
        wr_set_error(err, errSize,
                     "%s: the eccentricity solve gave a non-finite value for B/A = %g", fn, B / A);
    return st;
}

wrStatus wrHertzShapeComputeExact(double A, double B, double Estar, wrHertzShape *s, char *err,
                                  size_t errSize) {
    const char *fn = "wrHertzShapeComputeExact";
    wrStatus st = checkShapeInput(fn, A, B, Estar, s, err, errSize);
    if (st != WR_OK) return st;
    double r = B >= A ? B / A : A / B; /* large over small curvature, >= 1 */
    double kp, K, D;
    st = solveExact(log(r), &kp, &K, &D);
    if (st != WR_OK) return shapeFailed(fn, st, A, B, err, errSize);
    /* major semi-axis at N = 1: a^3 = 3 (K - E)/(2 pi E* e^2 A_small) = 3 D/(2 pi E* A_small) */
    double major = cbrt(3.0 * D / (2.0 * M_PI * Estar * (B >= A ? A : B)));
    double ref = cbrt(3.0 / (4.0 * Estar * (A + B)));
    st = fillShape(A, B, Estar, kp, K, major, ref, s);
    return st == WR_OK ? WR_OK : shapeFailed(fn, st, A, B, err, errSize);
}

/* The shape table.  The solved quantities as functions of t = ln r (r = large over small
 * curvature, >= 1):
 *     kp(t) = minor/major axis, K(t) = K(e), mc(t) = major/ref = cbrt(2 D (1 + r)/pi)
 * with ref = cbrt(3/(4 E* (A + B))): major = cbrt(3 D/(2 pi E* A_small)) and
 * A + B = A_small (1 + r).  All three are analytic in t on [0, ln 1e8] (near the circle
 * k^2 = 4t/3 + O(t^2)).  They are tabulated at t_j = j H, H = 1/64, with their exact
 * derivatives and interpolated by cubic Hermite polynomials, whose error is
 * H^4 max|f''''|/384 (the worst relative deviation from the exact solve is printed by
 * test_hertz, which requires 1e-9 over 20 000 ratios).  The table is made once, at first
 * use, under pthread_once: every value by the exact solve, every derivative in closed form
 * in the modulus k,
 *     dK/dk = k (K - D)/kp^2,  dD/dk = (K - D (1 + kp^2))/(k kp^2),  dkp/dk = -k/kp,
 *     dt/dk = (dK/dk - dD/dk)/(K - D) - (dD/dk)/D + 2 k/kp^2
 * (from dK/dk = (E - kp^2 K)/(k kp^2), dE/dk = (E - K)/k = -k D, E = K - k^2 D and
 * t = ln((K - D)/D) - 2 ln kp; Abramowitz & Stegun 17.3.43-44), then d/dt = (d/dk)/(dt/dk);
 * at t = 0 (k = 0) their limits from the series K = pi/2 (1 + k^2/4), D = pi/4 (1 + 3k^2/8),
 * t = 3k^2/4 + O(k^4): dkp/dt = -2/3, dK/dt = pi/6, dmc/dt = 1/3.  The cost of a shape is
 * then one log, two cbrt-free Hermite sums and one cbrt instead of ~10 iterations of two
 * elliptic integrals each. */
#define HT_H (1.0 / 64.0)
#define HT_N 1180 /* intervals: HT_N HT_H = 18.4375 >= ln(HERTZ_RATIO_MAX) = 18.42 */

typedef struct {
    double f[3], d[3]; /* kp, K, mc and their derivatives d/dt times HT_H */
} htNode;

static htNode htTable[HT_N + 1];
static int htOk; /* 1 once the table is made; else the exact solve answers */
static pthread_once_t htOnce = PTHREAD_ONCE_INIT;

static void htBuild(void) {
    for (int j = 0; j <= HT_N; j++) {
        double t = j * HT_H, r = exp(t), kp, K, D;
        if (solveExact(t, &kp, &K, &D) != WR_OK) return;
        htNode *q = &htTable[j];
        double mc = cbrt(2.0 * D * (1.0 + r) / M_PI);
        q->f[0] = kp;
        q->f[1] = K;
        q->f[2] = mc;
        if (j == 0) { /* the circle's limits (above) */
            q->d[0] = -2.0 / 3.0 * HT_H;
            q->d[1] = M_PI / 6.0 * HT_H;
            q->d[2] = 1.0 / 3.0 * HT_H;
            continue;
        }
        double k = sqrt((1.0 - kp) * (1.0 + kp)), kp2 = kp * kp;
        double dK = k * (K - D) / kp2, dD = (K - D * (1.0 + kp2)) / (k * kp2);
        double dt = (dK - dD) / (K - D) - dD / D + 2.0 * k / kp2;
        q->d[0] = -k / kp / dt * HT_H;
        q->d[1] = dK / dt * HT_H;
        q->d[2] = mc * (dD / D / dt + r / (1.0 + r)) / 3.0 * HT_H;
        for (int i = 0; i < 3; i++)
            if (!isfinite(q->f[i]) || !isfinite(q->d[i])) return;
    }
    htOk = 1;
}

wrStatus wrHertzShapeCompute(double A, double B, double Estar, wrHertzShape *s, char *err,
                             size_t errSize) {
    const char *fn = "wrHertzShapeCompute";
    wrStatus st = checkShapeInput(fn, A, B, Estar, s, err, errSize);
    if (st != WR_OK) return st;
    pthread_once(&htOnce, htBuild);
    if (!htOk) return wrHertzShapeComputeExact(A, B, Estar, s, err, errSize);
    double r = B >= A ? B / A : A / B; /* large over small curvature, >= 1 */
    double u = log(r) * (1.0 / HT_H);
    int j = (int)u;
    if (j >= HT_N) j = HT_N - 1;
    double x = u - j, y = 1.0 - x; /* the cubic Hermite basis on [t_j, t_j+1] */
    double h00 = (1.0 + 2.0 * x) * y * y, h10 = x * y * y, h01 = x * x * (3.0 - 2.0 * x),
           h11 = -x * x * y;
    const htNode *a = &htTable[j], *b = &htTable[j + 1];
    double v[3];
    for (int i = 0; i < 3; i++)
        v[i] = h00 * a->f[i] + h10 * a->d[i] + h01 * b->f[i] + h11 * b->d[i];
    double ref = cbrt(3.0 / (4.0 * Estar * (A + B)));
    st = fillShape(A, B, Estar, v[0], v[1], v[2] * ref, ref, s);
    return st == WR_OK ? WR_OK : shapeFailed(fn, st, A, B, err, errSize);
}

/* WR_ENAN unless every output of a loaded contact is a finite number. */
static wrStatus checkContact(const char *fn, const wrHertzContact *c, char *err, size_t errSize) {
    if (isfinite(c->N) && isfinite(c->Nelastic) && isfinite(c->a) && isfinite(c->b) &&
        isfinite(c->penetration) && isfinite(c->p0) && isfinite(c->dNdPenetration) &&
        isfinite(c->dNdPenetrationRate))
        return WR_OK;
    wr_set_error(err, errSize,
                 "%s: a result is not finite (N = %g N, penetration = %g m, p0 = %g Pa, "
                 "dN/dpenetration = %g N/m): load or penetration out of range",
                 fn, c->N, c->penetration, c->p0, c->dNdPenetration);
    return WR_ENAN;
}

static wrStatus checkShape(const char *fn, const wrHertzShape *s, char *err, size_t errSize) {
    if (!s) return nullArgument(fn, "shape", err, errSize);
    if (!(isfinite(s->C) && s->C > 0.0 && s->a1 > 0.0 && s->b1 > 0.0 && s->penetration1 > 0.0)) {
        wr_set_error(err, errSize,
                     "%s: wrHertzShape.C = %g: the shape was not computed by wrHertzShapeCompute",
                     fn, s->C);
        return WR_EINVAL;
    }
    return WR_OK;
}

/* The elastic contact at N, unchecked (the callers check shape, c and N). */
static void atForce(const wrHertzShape *s, double N, wrHertzContact *c) {
    double n13 = cbrt(N);
    c->N = N;
    c->Nelastic = N;
    c->a = s->a1 * n13;
    c->b = s->b1 * n13;
    c->penetration = s->penetration1 * n13 * n13;
    c->p0 = N > 0.0 ? 3.0 * N / (2.0 * M_PI * c->a * c->b) : 0.0;
    c->dNdPenetration = 1.5 * s->C * sqrt(c->penetration); /* d(C pen^1.5)/d pen */
    c->dNdPenetrationRate = 0.0;
}

wrStatus wrHertzAtForce(const wrHertzShape *s, double N, wrHertzContact *c, char *err,
                        size_t errSize) {
    wrStatus st = checkShape("wrHertzAtForce", s, err, errSize);
    if (st != WR_OK) return st;
    if (!c) return nullArgument("wrHertzAtForce", "contact", err, errSize);
    if (!wr_check_range("wrHertzAtForce: N", N, 0.0, WR_CLOSED, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    atForce(s, N, c);
    return checkContact("wrHertzAtForce", c, err, errSize);
}

#define WR_HERTZ_DAMPING_DEF_MAGIC 0x48444d50 /* "HDMP" */

wrHertzDampingDef wrDefaultHertzDampingDef(void) {
    wrHertzDampingDef d;
    d.alpha = 0.0;
    d.cookie = WR_HERTZ_DAMPING_DEF_MAGIC;
    return d;
}

wrStatus wrHuntCrossleyAlpha(double restitution, double impactSpeed, double *alpha, char *err,
                             size_t errSize) {
    if (!alpha) return nullArgument("wrHuntCrossleyAlpha", "alpha", err, errSize);
    if (!wr_check_range("wrHuntCrossleyAlpha: restitution", restitution, 0.0, WR_CLOSED, 1.0,
                        WR_CLOSED, err, errSize) ||
        !wr_check_range("wrHuntCrossleyAlpha: impactSpeed", impactSpeed, 0.0, WR_OPEN, INFINITY,
                        WR_OPEN, err, errSize))
        return WR_EINVAL;
    *alpha = 1.5 * (1.0 - restitution) / impactSpeed; /* Hunt & Crossley 1975 */
    return WR_OK;
}

wrStatus wrHertzAtPenetration(const wrHertzShape *s, double penetration, double penetrationRate,
                              const wrHertzDampingDef *def, wrHertzContact *c, char *err,
                              size_t errSize) {
    const char *fn = "wrHertzAtPenetration";
    wrStatus st = checkShape(fn, s, err, errSize);
    if (st != WR_OK) return st;
    if (!c) return nullArgument(fn, "contact", err, errSize);
    if (!wr_check_cookie(def ? &def->cookie : NULL, WR_HERTZ_DAMPING_DEF_MAGIC, "wrHertzDampingDef",
                         "wrDefaultHertzDampingDef", err, errSize))
        return WR_EINVAL;
    if (!wr_check_range("wrHertzAtPenetration: penetration", penetration, -INFINITY, WR_OPEN,
                        INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzAtPenetration: penetrationRate", penetrationRate, -INFINITY,
                        WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrHertzDampingDef.alpha", def->alpha, 0.0, WR_CLOSED, 10.0, WR_CLOSED, err,
                        errSize))
        return WR_EINVAL;
    double alpha = def->alpha;
    if (penetration <= 0.0) {
        wrHertzContact z = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        *c = z;
        return WR_OK;
    }
    double sq = sqrt(penetration);
    double nel = s->C * penetration * sq;
    if (!isfinite(nel)) {
        wr_set_error(err, errSize,
                     "%s: the elastic force C penetration^1.5 overflows at penetration = %g m", fn,
                     penetration);
        return WR_ENAN;
    }
    atForce(s, nel, c);
    st = checkContact(fn, c, err, errSize);
    if (st != WR_OK) return st;
    c->penetration = penetration; /* exact input rather than the round trip through N */
    double factor = 1.0 + alpha * penetrationRate;
    if (factor > 0.0) {
        c->N = nel * factor;
        c->dNdPenetration = 1.5 * s->C * sq * factor;
        c->dNdPenetrationRate = nel * alpha;
    } else { /* separating faster than the damper allows: no tensile force */
        c->N = 0.0;
        c->dNdPenetration = 0.0;
        c->dNdPenetrationRate = 0.0;
    }
    return checkContact(fn, c, err, errSize);
}

wrStatus wrHertzShapeAtContact(const wrContactPoint *p, double railLongCurvature, double Estar,
                               wrHertzShape *shape, char *err, size_t errSize) {
    if (!p) return nullArgument("wrHertzShapeAtContact", "the contact point", err, errSize);
    wrContactCurvatures cv = wrDefaultContactCurvatures();
    cv.rollingRadius = p->rollingRadius;
    cv.contactAngle = p->contactAngle;
    cv.wheelProfileCurvature = p->wheelProfileCurvature;
    cv.railProfileCurvature = p->railProfileCurvature;
    cv.railLongCurvature = railLongCurvature;
    double A, B;
    wrStatus st = wrHertzCurvatures(&cv, &A, &B, err, errSize);
    return st != WR_OK ? st : wrHertzShapeCompute(A, B, Estar, shape, err, errSize);
}

#define WR_HERTZ_CONTACT_DEF_MAGIC 0x48434e54 /* "HCNT" */

wrHertzContactDef wrDefaultHertzContactDef(void) {
    wrHertzContactDef d;
    d.wheelE = 210e9;
    d.wheelNu = 0.28;
    d.railE = 210e9;
    d.railNu = 0.28;
    d.railLongCurvature = 0.0;
    d.load = WR_HERTZ_LOAD_PENETRATION;
    d.N = 0.0;
    d.dampingAlpha = 0.0;
    d.cookie = WR_HERTZ_CONTACT_DEF_MAGIC;
    return d;
}

/* The glue every caller of the contact search and Hertz used to write: the same calls in the
 * same order as wrHertzModulus, wrHertzShapeAtContact and wrHertzAtPenetration/AtForce, so
 * that the result is bit-identical to that chain (bench_contact and test_hertz rely on it). */
wrStatus wrHertzAtContact(const wrHertzContactDef *def, const wrContactPoint *p,
                          double penetrationRate, wrHertzShape *shape, wrHertzContact *c, char *err,
                          size_t errSize) {
    const char *fn = "wrHertzAtContact";
    if (!wr_check_cookie(def ? &def->cookie : NULL, WR_HERTZ_CONTACT_DEF_MAGIC, "wrHertzContactDef",
                         "wrDefaultHertzContactDef", err, errSize))
        return WR_EINVAL;
    if (!p) return nullArgument(fn, "the contact point", err, errSize);
    if (!c) return nullArgument(fn, "contact", err, errSize);
    if (!wr_check_range("wrHertzContactDef.wheelE", def->wheelE, 0.0, WR_OPEN, INFINITY, WR_OPEN,
                        err, errSize) ||
        !wr_check_range("wrHertzContactDef.wheelNu", def->wheelNu, 0.0, WR_CLOSED, 0.5, WR_OPEN,
                        err, errSize) ||
        !wr_check_range("wrHertzContactDef.railE", def->railE, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrHertzContactDef.railNu", def->railNu, 0.0, WR_CLOSED, 0.5, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrHertzContactDef.railLongCurvature", def->railLongCurvature, -INFINITY,
                        WR_OPEN, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    if (def->load != WR_HERTZ_LOAD_PENETRATION && def->load != WR_HERTZ_LOAD_FORCE) {
        wr_set_error(err, errSize,
                     "wrHertzContactDef.load = %d is out of range, expected "
                     "WR_HERTZ_LOAD_PENETRATION (0) or WR_HERTZ_LOAD_FORCE (1)",
                     (int)def->load);
        return WR_EINVAL;
    }
    int byForce = def->load == WR_HERTZ_LOAD_FORCE;
    if (byForce ? !wr_check_range("wrHertzContactDef.N", def->N, 0.0, WR_CLOSED, INFINITY, WR_OPEN,
                                  err, errSize)
                : (!wr_check_range("wrHertzContactDef.dampingAlpha", def->dampingAlpha, 0.0,
                                   WR_CLOSED, 10.0, WR_CLOSED, err, errSize) ||
                   !wr_check_range("wrHertzAtContact: penetrationRate", penetrationRate, -INFINITY,
                                   WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
                   !wr_check_range("wrContactPoint.penetration", p->penetration, -INFINITY, WR_OPEN,
                                   INFINITY, WR_OPEN, err, errSize)))
        return WR_EINVAL;
    if (!byForce && p->penetration <= 0.0) { /* no overlap: no force, whatever the geometry */
        wrHertzContact z = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        *c = z;
        if (shape) memset(shape, 0, sizeof *shape);
        return WR_OK;
    }
    double Estar;
    wrStatus st =
        wrHertzModulus(def->wheelE, def->wheelNu, def->railE, def->railNu, &Estar, err, errSize);
    if (st != WR_OK) return st;
    wrHertzShape s;
    st = wrHertzShapeAtContact(p, def->railLongCurvature, Estar, &s, err, errSize);
    if (st != WR_OK) return st;
    if (shape) *shape = s;
    if (byForce) return wrHertzAtForce(&s, def->N, c, err, errSize);
    wrHertzDampingDef damping = wrDefaultHertzDampingDef();
    damping.alpha = def->dampingAlpha;
    return wrHertzAtPenetration(&s, p->penetration, penetrationRate, &damping, c, err, errSize);
}
