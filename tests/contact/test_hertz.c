/* test_hertz.c - Hertz normal contact: the m, n spot values, the circular (Johnson) limit,
 * the eccentricity equation checked with an independent elliptic-integral evaluation, the
 * force-approach law, Hunt-Crossley damping, the wheel-rail order of magnitude, and the
 * shape table of wrHertzShapeCompute against the exact solve over the whole range. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "rtest.h"
#include "wr_hertz.h"

static wrHertzDampingDef noDamping; /* wrDefaultHertzDampingDef(), set in main */

static double estarSteel(void) {
    double es = 0.0;
    char err[WR_ERR_MAX];
    RT_CHECK(wrHertzModulus(210e9, 0.28, 210e9, 0.28, &es, err, sizeof err) == WR_OK);
    return es;
}

/* Complete elliptic integrals K(e), E(e) by the arithmetic-geometric mean (Abramowitz &
 * Stegun 17.6), written here independently of the library's GSL calls. */
static void agmKE(double e, double *K, double *E) {
    double a = 1.0, g = sqrt(1.0 - e * e), c = e, sum = 0.5 * c * c, p = 1.0;
    for (int i = 0; i < 40 && fabs(c) > 1e-17; i++) {
        double an = 0.5 * (a + g);
        c = 0.5 * (a - g);
        g = sqrt(a * g);
        a = an;
        p *= 2.0;
        sum += 0.5 * p * c * c;
    }
    *K = M_PI / (2.0 * a);
    *E = *K * (1.0 - sum);
}

/* Classical m, n table (wheel_rail.md, e.g. Hertz tables in Johnson 1985 / Timoshenko):
 * cos(theta) = |B - A|/(A + B); theta = 90: 1, 1; 60: 1.486, 0.717; 30: 2.731, 0.493.
 * Tolerance 1 % (the brief; the table is printed to 3-4 digits). */
static void test_mn_spot_values(void) {
    char err[WR_ERR_MAX];
    const double theta[3] = {90.0, 60.0, 30.0}, m[3] = {1.0, 1.486, 2.731},
                 n[3] = {1.0, 0.717, 0.493};
    for (int i = 0; i < 3; i++) {
        double c = cos(theta[i] * M_PI / 180.0);
        double A = 0.7, B = A * (1.0 + c) / (1.0 - c);
        wrHertzShape s;
        RT_CHECK(wrHertzShapeCompute(A, B, estarSteel(), &s, err, sizeof err) == WR_OK);
        printf("  theta = %2.0f deg: m = %.4f (table %.3f), n = %.4f (table %.3f)\n", theta[i], s.m,
               m[i], s.n, n[i]);
        RT_REL(s.m, m[i], 0.01);
        RT_REL(s.n, n[i], 0.01);
    }
}

/* A = B: Johnson (Contact Mechanics eq. 4.22-4.23): a = (3NR/4E*)^(1/3), delta = a^2/R,
 * R = 1/(2A).  Tolerance 1e-12 relative: the same closed form up to round-off.  A nearly
 * circular case (B/A = 1 + 1e-7) goes through the solver and must agree to 1e-6 (the
 * ellipse's a/b then differs from 1 by about 4e-8). */
static void test_circular_contact(void) {
    char err[WR_ERR_MAX];
    double es = estarSteel(), R = 0.46, A = 1.0 / (2.0 * R), N = 5e4;
    double aJ = cbrt(3.0 * N * R / (4.0 * es)), dJ = aJ * aJ / R;
    wrHertzShape s;
    wrHertzContact c;
    RT_CHECK(wrHertzShapeCompute(A, A, es, &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, N, &c, err, sizeof err) == WR_OK);
    RT_REL(c.a, aJ, 1e-12);
    RT_REL(c.b, aJ, 1e-12);
    RT_REL(c.penetration, dJ, 1e-12);
    RT_CHECK(wrHertzShapeCompute(A, A * (1.0 + 1e-7), es, &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, N, &c, err, sizeof err) == WR_OK);
    RT_REL(c.a, aJ, 1e-6);
    RT_REL(c.b, aJ, 1e-6);
    RT_REL(c.penetration, dJ, 1e-6);
}

/* The solved ellipse satisfies Hertz's equations, evaluated here with AGM integrals:
 * B/A = [E/(1-e^2) - K]/(K - E), a^3 = 3N(K-E)/(2 pi E* e^2 A), delta = 3NK/(2 pi a E*).
 * Tolerance 1e-9 relative (the solver converges to 1e-13 in ln(B/A); AGM is exact to round-off).
 * Both orientations: swapping A and B swaps a and b. Ratios from 1.5 to 1e4. */
static void test_eccentricity_equation(void) {
    char err[WR_ERR_MAX];
    double es = estarSteel(), N = 1e5;
    const double ratio[5] = {1.5, 3.0, 13.9, 300.0, 1e4};
    for (int i = 0; i < 5; i++) {
        double A = 1.2, B = A * ratio[i];
        wrHertzShape s, t;
        wrHertzContact c, d;
        RT_CHECK(wrHertzShapeCompute(A, B, es, &s, err, sizeof err) == WR_OK);
        RT_CHECK(wrHertzAtForce(&s, N, &c, err, sizeof err) == WR_OK);
        double K, E, e = s.e;
        agmKE(e, &K, &E);
        RT_REL((E / (1.0 - e * e) - K) / (K - E), ratio[i], 1e-9);
        RT_REL(c.a * c.a * c.a, 3.0 * N * (K - E) / (2.0 * M_PI * es * e * e * A), 1e-9);
        RT_REL(c.b, c.a * sqrt(1.0 - e * e), 1e-9);
        RT_REL(c.penetration, 3.0 * N * K / (2.0 * M_PI * c.a * es), 1e-9);
        /* the other orientation */
        RT_CHECK(wrHertzShapeCompute(B, A, es, &t, err, sizeof err) == WR_OK);
        RT_CHECK(wrHertzAtForce(&t, N, &d, err, sizeof err) == WR_OK);
        RT_REL(d.a, c.b, 1e-12);
        RT_REL(d.b, c.a, 1e-12);
        RT_REL(d.penetration, c.penetration, 1e-12);
    }
}

/* Robustness over the whole accepted range B/A = 1e-8 .. 1e8 (17 decades): every solve
 * succeeds with finite results, a/b grows monotonically with B/A, the orientation flips at
 * B/A = 1. */
static void test_extreme_ratios(void) {
    char err[WR_ERR_MAX];
    double prev = 0.0;
    for (int k = -8; k <= 8; k++) {
        wrHertzShape s;
        wrStatus st = wrHertzShapeCompute(1.0, pow(10.0, k), estarSteel(), &s, err, sizeof err);
        RT_CHECK(st == WR_OK);
        if (st != WR_OK) continue;
        RT_CHECK(isfinite(s.a1) && isfinite(s.b1) && isfinite(s.C) && s.C > 0.0);
        RT_CHECK(s.ratio > prev);
        RT_CHECK(k < 0 ? s.ratio < 1.0 : k > 0 ? s.ratio > 1.0 : s.ratio == 1.0);
        prev = s.ratio;
    }
}

/* N = C delta^1.5 and dN/ddelta = 1.5 C delta^0.5: the approach law inverts the force law
 * (1e-12), and the stiffness matches a central difference (1e-6: the difference's
 * truncation error at h = 1e-4 delta is ~1e-9, far below). */
static void test_force_approach_law(void) {
    char err[WR_ERR_MAX];
    wrHertzShape s;
    wrHertzContact c, up, dn;
    RT_CHECK(wrHertzShapeCompute(1.0, 2.5, estarSteel(), &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, 7e4, &c, err, sizeof err) == WR_OK);
    RT_REL(s.C * pow(c.penetration, 1.5), 7e4, 1e-12);
    wrHertzContact back;
    RT_CHECK(wrHertzAtPenetration(&s, c.penetration, 0.0, &noDamping, &back, err, sizeof err) ==
             WR_OK);
    RT_REL(back.N, 7e4, 1e-12);
    RT_REL(back.a, c.a, 1e-12);
    double h = 1e-4 * c.penetration;
    RT_CHECK(wrHertzAtPenetration(&s, c.penetration + h, 0.0, &noDamping, &up, err, sizeof err) ==
             WR_OK);
    RT_CHECK(wrHertzAtPenetration(&s, c.penetration - h, 0.0, &noDamping, &dn, err, sizeof err) ==
             WR_OK);
    RT_REL(c.dNdPenetration, (up.N - dn.N) / (2.0 * h), 1e-6);
    /* no contact */
    RT_CHECK(wrHertzAtPenetration(&s, -1e-6, 0.0, &noDamping, &back, err, sizeof err) == WR_OK);
    RT_CHECK(back.N == 0.0 && back.a == 0.0);
}

/* Hunt-Crossley: N = C delta^1.5 (1 + alpha rate), never tensile.  alpha from e_r = 0.8 at
 * 0.5 m/s is 3(0.2)/(2 0.5) = 0.6 s/m exactly (Hunt & Crossley 1975). */
static void test_hunt_crossley_damping(void) {
    char err[WR_ERR_MAX];
    wrHertzShape s;
    wrHertzContact c;
    wrHertzDampingDef def = wrDefaultHertzDampingDef();
    RT_CHECK(def.alpha == 0.0);
    RT_CHECK(wrHuntCrossleyAlpha(0.8, 0.5, &def.alpha, err, sizeof err) == WR_OK);
    RT_REL(def.alpha, 0.6, 1e-15);
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, estarSteel(), &s, err, sizeof err) == WR_OK);
    double d = 5e-5, nel = s.C * pow(d, 1.5);
    RT_CHECK(wrHertzAtPenetration(&s, d, 0.1, &def, &c, err, sizeof err) == WR_OK);
    RT_REL(c.N, nel * 1.06, 1e-12);
    RT_REL(c.Nelastic, nel, 1e-12);
    RT_REL(c.dNdPenetrationRate, nel * 0.6, 1e-12);
    RT_CHECK(wrHertzAtPenetration(&s, d, -2.0, &def, &c, err, sizeof err) ==
             WR_OK); /* 1 - 1.2 < 0: separating */
    RT_CHECK(c.N == 0.0);
}

/* Reference (wheel_rail.md, "order of magnitude"): N = 10 kN, S1002 on UIC60 -> approach
 * ~0.023 mm, dN/ddelta ~6.6e5 N/mm.  The reference is an order-of-magnitude figure given to
 * two significant digits for a stated geometry: r = 0.46 m, the tread taken as conical at
 * the taping line (wheel profile curvature 0; S1002 slope 1:30, contact angle
 * atan(0.0334)), the rail crown R300.  For that geometry the closed-form Hertz result must
 * round to those two digits, so the tolerance is +-5 % around each reference value (two
 * digits carry up to ~2 % rounding; the rest covers the unstated E* and the recalled
 * source). */
static void test_wheel_rail_magnitude(void) {
    char err[WR_ERR_MAX];
    wrContactCurvatures g = wrDefaultContactCurvatures();
    g.rollingRadius = 0.46;
    g.contactAngle = atan(0.0334);
    g.wheelProfileCurvature = 0.0;
    g.railProfileCurvature = 1.0 / 0.3;
    double A, B;
    wrHertzShape s;
    wrHertzContact c;
    RT_CHECK(wrHertzCurvatures(&g, &A, &B, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzShapeCompute(A, B, estarSteel(), &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, 1e4, &c, err, sizeof err) == WR_OK);
    printf("  S1002/UIC60, N = 10 kN: A = %.4f, B = %.4f 1/m, a = %.3f mm, b = %.3f mm, "
           "approach = %.4f mm (ref ~0.023), dN/ddelta = %.3g N/mm (ref ~6.6e5), p0 = %.0f MPa\n",
           A, B, c.a * 1e3, c.b * 1e3, c.penetration * 1e3, c.dNdPenetration * 1e-3, c.p0 * 1e-6);
    RT_REL(c.penetration, 0.023e-3, 0.05);
    RT_REL(c.dNdPenetration * 1e-3, 6.6e5, 0.05);
}

/* The table of wrHertzShapeCompute against its reference, the exact solve
 * (wrHertzShapeComputeExact, itself checked against AGM integrals above), over 20 000 ratios
 * B/A log-spaced over the whole range 1e-8 .. 1e8 (a spacing incommensurate with the table's,
 * so that every position inside an interval is met) and 2 000 within 1e-3 of the circle.
 * Required within 1e-9 relative (the brief of the table: semi-axes and the force law) in
 * a1, b1, penetration1 and C, and in m, n; e within 1e-9 absolute (e -> 0 at the circle).
 * The worst figures and the cost of both are printed (the cost never checked). */
static double nowSeconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double relDiff(double a, double b) { return fabs(a - b) / fabs(b); }

static void test_table_against_exact_solve(void) {
    char err[WR_ERR_MAX];
    double es = estarSteel(), worst[4] = {0, 0, 0, 0}, worstAt[4] = {0, 0, 0, 0};
    long n = 0, bad = 0;
    enum { NLOG = 20000, NNEAR = 2000 };
    for (int i = 0; i < NLOG + NNEAR; i++) {
        double ratio = i < NLOG ? pow(10.0, -8.0 + 16.0 * (i + 0.5) / NLOG)
                                : 1.0 + 1e-3 * ((i - NLOG) - 0.5 * NNEAR) / (0.5 * NNEAR);
        double A = 1.3, B = A * ratio;
        wrHertzShape t, x;
        if (wrHertzShapeCompute(A, B, es, &t, err, sizeof err) != WR_OK ||
            wrHertzShapeComputeExact(A, B, es, &x, err, sizeof err) != WR_OK) {
            bad++;
            continue;
        }
        n++;
        double d[4] = {fmax(relDiff(t.a1, x.a1), relDiff(t.b1, x.b1)),
                       fmax(relDiff(t.penetration1, x.penetration1), relDiff(t.C, x.C)),
                       fmax(relDiff(t.m, x.m), relDiff(t.n, x.n)), fabs(t.e - x.e)};
        for (int q = 0; q < 4; q++)
            if (d[q] > worst[q]) {
                worst[q] = d[q];
                worstAt[q] = ratio;
            }
    }
    printf(
        "  table vs exact solve, %ld ratios 1e-8 .. 1e8: worst relative a1/b1 %.2e (B/A = %.4g), "
        "penetration1/C %.2e (%.4g), m/n %.2e (%.4g); e absolute %.2e (%.4g)\n",
        n, worst[0], worstAt[0], worst[1], worstAt[1], worst[2], worstAt[2], worst[3], worstAt[3]);
    RT_CHECK(bad == 0);
    RT_CHECK(worst[0] < 1e-9);
    RT_CHECK(worst[1] < 1e-9);
    RT_CHECK(worst[2] < 1e-9);
    RT_CHECK(worst[3] < 1e-9);
    /* cost per call on wheel-rail ratios (B/A 0.5 .. 30), both timed in this run */
    enum { CALLS = 20000 };
    double sink = 0.0, tt[2];
    for (int m = 0; m < 2; m++) {
        double t0 = nowSeconds();
        for (int i = 0; i < CALLS; i++) {
            wrHertzShape s;
            double B = 0.5 + 29.5 * (i % 997) / 997.0;
            wrStatus st = m == 0 ? wrHertzShapeCompute(1.0, B, es, &s, err, sizeof err)
                                 : wrHertzShapeComputeExact(1.0, B, es, &s, err, sizeof err);
            sink += st == WR_OK ? s.C : 0.0;
        }
        tt[m] = 1e9 * (nowSeconds() - t0) / CALLS;
    }
    printf("  cost per shape: table %.0f ns, exact solve %.0f ns, ratio %.1f (sink %g)\n", tt[0],
           tt[1], tt[1] / tt[0], sink > 0 ? 1.0 : 0.0);
    /* the reference names itself in its errors */
    wrHertzShape s;
    RT_CHECK(wrHertzShapeComputeExact(-1.0, 1.0, es, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzShapeComputeExact: A"));
    RT_CHECK(wrHertzShapeCompute(1.0, 1e9, es, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzShapeCompute: B/A"));
}

/* The shape table is made at the first call, under pthread_once: four threads making that
 * first call at once (this test runs first in the program) all get the shapes of the exact
 * solve within the table's 1e-9, and the same bits as one another. */
typedef struct {
    double C[64], a1[64];
    int bad;
} threadOut;

static void *shapesOfThread(void *arg) {
    threadOut *o = arg;
    char err[WR_ERR_MAX];
    for (int i = 0; i < 64; i++) {
        wrHertzShape s;
        o->bad += wrHertzShapeCompute(1.0, 0.3 + 0.7 * i, 1.139e11, &s, err, sizeof err) != WR_OK;
        o->C[i] = s.C;
        o->a1[i] = s.a1;
    }
    return NULL;
}

static void test_first_use_from_threads(void) {
    enum { NT = 4 };
    pthread_t th[NT];
    static threadOut out[NT];
    int started = 0;
    for (int t = 0; t < NT; t++)
        started += pthread_create(&th[t], NULL, shapesOfThread, &out[t]) == 0;
    RT_CHECK(started == NT);
    for (int t = 0; t < started; t++)
        pthread_join(th[t], NULL);
    double worst = 0.0;
    int same = 1;
    char err[WR_ERR_MAX];
    for (int i = 0; i < 64; i++) {
        wrHertzShape x;
        RT_CHECK(wrHertzShapeComputeExact(1.0, 0.3 + 0.7 * i, 1.139e11, &x, err, sizeof err) ==
                 WR_OK);
        for (int t = 0; t < started; t++) {
            worst = fmax(worst, fmax(relDiff(out[t].C[i], x.C), relDiff(out[t].a1[i], x.a1)));
            same = same && out[t].C[i] == out[0].C[i] && out[t].a1[i] == out[0].a1[i];
        }
    }
    printf("  %d threads at first use: worst relative difference to the exact solve %.2e, "
           "bitwise the same in every thread: %s\n",
           started, worst, same ? "yes" : "no");
    for (int t = 0; t < started; t++)
        RT_CHECK(out[t].bad == 0);
    RT_CHECK(worst < 1e-9);
    RT_CHECK(same);
}

/* Bad input: clear WR_EINVAL, no crash, message names the quantity. */
static void test_hertz_bad_input(void) {
    char err[WR_ERR_MAX];
    wrHertzShape s;
    wrHertzContact c;
    double A, B, es;
    RT_CHECK(wrHertzShapeCompute(0.0, 1.0, 1e11, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzShapeCompute: A"));
    RT_CHECK(wrHertzShapeCompute(1.0, NAN, 1e11, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzShapeCompute: B"));
    RT_CHECK(wrHertzShapeCompute(1.0, 1.0, -1.0, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Estar"));
    RT_CHECK(wrHertzShapeCompute(1.0, 1e9, 1e11, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "B/A"));
    RT_CHECK(wrHertzModulus(210e9, 0.6, 210e9, 0.28, &es, err, sizeof err) == WR_EINVAL &&
             strstr(err, "nu1"));
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, 1e11, &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, -1.0, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzAtForce: N"));
    RT_CHECK(wrHertzAtPenetration(&s, NAN, 0.0, &noDamping, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "penetration"));
    /* a damping def not made by its Default function, or none: refused, naming the type */
    wrHertzDampingDef handMade = {0.1, 0};
    RT_CHECK(wrHertzAtPenetration(&s, 1e-5, 0.0, &handMade, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzDampingDef was not made by wrDefaultHertzDampingDef()"));
    RT_CHECK(wrHertzAtPenetration(&s, 1e-5, 0.0, NULL, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzDampingDef"));
    wrContactCurvatures g = wrDefaultContactCurvatures();
    g.rollingRadius = 0.46;
    g.wheelProfileCurvature = -4.0; /* concave wheel more curved than the rail: conformal */
    g.railProfileCurvature = 1.0 / 0.3;
    RT_CHECK(wrHertzCurvatures(&g, &A, &B, err, sizeof err) == WR_EINVAL &&
             strstr(err, "conformal"));
    g.rollingRadius = 0.0;
    RT_CHECK(wrHertzCurvatures(&g, &A, &B, err, sizeof err) == WR_EINVAL &&
             strstr(err, "rollingRadius"));
}

/* Degenerate but finite input: E* outside [1e6, 1e13] Pa (wr_hertz.h) is WR_EINVAL naming
 * Estar; a load that overflows the closed forms (N = 1e308 N: 3N overflows in p0) is
 * WR_ENAN, never WR_OK with NaN or inf. */
static void test_hertz_degenerate_input(void) {
    char err[WR_ERR_MAX] = "";
    wrHertzShape s;
    wrHertzContact c;
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, 1e-300, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Estar"));
    printf("  E* = 1e-300: %s\n", err);
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, 0.99e6, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Estar"));
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, 1.01e13, &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Estar"));
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, WR_HERTZ_ESTAR_MIN, &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, WR_HERTZ_ESTAR_MAX, &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzShapeCompute(1.0, 2.0, estarSteel(), &s, err, sizeof err) == WR_OK);
    RT_CHECK(wrHertzAtForce(&s, 1e308, &c, err, sizeof err) == WR_ENAN &&
             strstr(err, "not finite"));
    printf("  N = 1e308: %s\n", err);
    RT_CHECK(wrHertzAtPenetration(&s, 1e300, 0.0, &noDamping, &c, err, sizeof err) == WR_ENAN);
    RT_CHECK(wrHertzAtForce(&s, 1e4, &c, err, sizeof err) == WR_OK && isfinite(c.p0));
}

/* wrHertzShapeAtContact is the chain contact point -> wrHertzCurvatures ->
 * wrHertzShapeCompute, bit for bit (a tread point of S1002 on 60E1 and a flange point, with
 * and without a vertical curve of the rail), and it passes the chain's errors on: a
 * conformal point (concave wheel more curved than the convex rail) is WR_EINVAL naming the
 * conformal lateral curvature, a NULL point WR_EINVAL. */
static void test_shape_at_contact(void) {
    char err[WR_ERR_MAX] = "";
    wrContactPoint p;
    memset(&p, 0, sizeof p);
    const double cases[2][4] = {{0.4597, 0.0281, -0.9, 3.333}, {0.4860, 1.1, 45.0, 76.9}};
    for (int k = 0; k < 2; k++) {
        for (int curved = 0; curved < 2; curved++) {
            double longK = curved ? 1.0 / 2000.0 : 0.0;
            p.rollingRadius = cases[k][0];
            p.contactAngle = cases[k][1];
            p.wheelProfileCurvature = cases[k][2];
            p.railProfileCurvature = cases[k][3];
            wrContactCurvatures cv = wrDefaultContactCurvatures();
            cv.rollingRadius = p.rollingRadius;
            cv.contactAngle = p.contactAngle;
            cv.wheelProfileCurvature = p.wheelProfileCurvature;
            cv.railProfileCurvature = p.railProfileCurvature;
            cv.railLongCurvature = longK;
            double A, B;
            wrHertzShape manual, glued;
            memset(&manual, 0, sizeof manual);
            memset(&glued, 0xff, sizeof glued);
            RT_CHECK(wrHertzCurvatures(&cv, &A, &B, err, sizeof err) == WR_OK);
            RT_CHECK(wrHertzShapeCompute(A, B, estarSteel(), &manual, err, sizeof err) == WR_OK);
            RT_CHECK(wrHertzShapeAtContact(&p, longK, estarSteel(), &glued, err, sizeof err) ==
                     WR_OK);
            RT_CHECK(memcmp(&manual, &glued, sizeof manual) == 0);
        }
    }
    p.wheelProfileCurvature = -4.0; /* concave wheel more curved than the rail: conformal */
    p.railProfileCurvature = 1.0 / 0.3;
    wrHertzShape s;
    RT_CHECK(wrHertzShapeAtContact(&p, 0.0, estarSteel(), &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "conformal") != NULL);
    printf("  conformal point: %s\n", err);
    RT_CHECK(wrHertzShapeAtContact(NULL, 0.0, estarSteel(), &s, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrHertzShapeAtContact") != NULL);
}

int main(int argc, char **argv) {
    noDamping = wrDefaultHertzDampingDef();
    RT_RUN(test_first_use_from_threads); /* first: it makes the table */
    RT_RUN(test_mn_spot_values);
    RT_RUN(test_circular_contact);
    RT_RUN(test_eccentricity_equation);
    RT_RUN(test_extreme_ratios);
    RT_RUN(test_table_against_exact_solve);
    RT_RUN(test_force_approach_law);
    RT_RUN(test_hunt_crossley_damping);
    RT_RUN(test_wheel_rail_magnitude);
    RT_RUN(test_hertz_bad_input);
    RT_RUN(test_hertz_degenerate_input);
    RT_RUN(test_shape_at_contact);
    return rtFinish();
}
