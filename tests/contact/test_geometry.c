/* test_geometry.c - contact search, rigid-wheelset geometry functions and equivalent
 * conicity of S1002 on 60E1 (UIC60) 1:40, gauge 1435 mm, flange-back spacing 1360 mm,
 * r0 = 460 mm (wheel_rail.md "Expected contact geometry"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtest.h"
#include "wr_geometry.h"
#include "wr_profile.h"

static wrProfile *gWheel, *gRail;
static wrTrack *gTrack; /* ideal straight standard-gauge track, 1:40 */

/* The rail height at railY; 1 when it lies on the sampled rail (then *z is set). */
static int railHeight(const wrWheelRail *wr, double railY, double *z) {
    wrRailHeight h = wrWheelRailRailHeight(wr, railY);
    if (h.inside) *z = h.railZ;
    return h.inside;
}

/* Tests fail on a warning they do not expect (CONTRIBUTING.md): none of these scenarios
 * drops a contact zone or leaves the second-order yaw range. */
static void checkNoWarnings(const wrWheelRail *wr, const wrWheelset *ws) {
    for (int w = 0; w < WR_WARN_COUNT; w++) {
        long n = wr ? wrWheelRailWarningCount(wr, (wrWarning)w)
                    : wrWheelsetWarningCount(ws, (wrWarning)w);
        if (n != 0) fprintf(stderr, "unexpected warning %s x %ld\n", wrWarningName(w), n);
        RT_CHECK(n == 0);
    }
}

static wrWheelset *standardWheelset(double band) {
    wrGeometryDef d = wrDefaultGeometryDef();
    d.contactBand = band;
    wrWheelset *ws = NULL;
    char err[WR_ERR_MAX] = "";
    wrStatus st = wrWheelsetCreate(&d, gTrack, gWheel, gWheel, gRail, gRail, &ws, err, sizeof err);
    if (st != WR_OK) fprintf(stderr, "wheelset: %s\n", err);
    RT_CHECK(st == WR_OK && ws);
    return ws;
}

/* Geometry table over [-ymax, ymax] with step h (both m); rows[i] at y = -ymax + i h. */
static wrGeometryRow *table(wrWheelset *ws, double ymax, double h, size_t *n) {
    size_t half = (size_t)floor(ymax / h + 0.5);
    *n = 2 * half + 1;
    double *y = malloc(*n * sizeof *y);
    wrGeometryRow *r = malloc(*n * sizeof *r);
    for (size_t i = 0; i < *n; i++)
        y[i] = ((double)i - (double)half) * h;
    char err[WR_ERR_MAX] = "";
    /* from the centre outward on each side (continuation) */
    wrStatus a = wrWheelsetGeometryFunctions(ws, y + half, half + 1, r + half, err, sizeof err);
    for (size_t k = 1; k <= half && a == WR_OK; k++) {
        double yy = y[half - k];
        a = wrWheelsetGeometryFunctions(ws, &yy, 1, &r[half - k], err, sizeof err);
    }
    if (a != WR_OK) fprintf(stderr, "table: %s\n", err);
    RT_CHECK(a == WR_OK);
    free(y);
    return r;
}

/* Symmetry: at zero shift the two wheels are mirror images, so dr = 0 and roll = 0 up to
 * rounding (1e-12 m, 1e-12 rad: the right rail's spline is the mirrored data, its solve
 * differs in the last bits); and dr(-y) = -dr(y), roll(-y) = -roll(y) to 1e-9. */
static void test_symmetry(void) {
    wrWheelset *ws = standardWheelset(2e-5);
    if (!ws) return;
    double ys[] = {0.0, 0.002, -0.002, 0.0045, -0.0045};
    wrGeometryRow r[5];
    char err[WR_ERR_MAX];
    for (int i = 0; i < 5; i++)
        RT_CHECK(wrWheelsetGeometryFunctions(ws, &ys[i], 1, &r[i], err, sizeof err) == WR_OK);
    printf("  y = 0: dr = %.3g m, roll = %.3g rad, contact at s = %.3f mm (wheel), u = %.3f mm "
           "(rail), "
           "gamma = %.4f rad\n",
           r[0].dr, r[0].roll, r[0].wheelSL * 1e3, r[0].railUL * 1e3, r[0].contactAngleL);
    RT_NEAR(r[0].dr, 0.0, 1e-12);
    RT_NEAR(r[0].roll, 0.0, 1e-12);
    RT_NEAR(r[0].wheelSL, r[0].wheelSR, 1e-9);
    RT_NEAR(r[0].trackYL, -r[0].trackYR, 1e-9);
    for (int i = 1; i < 5; i += 2) {
        RT_NEAR(r[i].dr, -r[i + 1].dr, 1e-9);
        RT_NEAR(r[i].roll, -r[i + 1].roll, 1e-9);
        RT_NEAR(r[i].wheelSL, r[i + 1].wheelSR, 1e-7);
        RT_CHECK(r[i].dr > 0);
    }
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

/* dr grows with the shift (the wheelset centres itself), and flange contact begins between
 * 5 and 8 mm (the brief's window; wheel_rail.md expects about 7 mm).  Flange contact =
 * a contact angle >= pi/4 (wrGeometryDef.flangeAngle).  Table step 0.05 mm. */
static void test_dr_and_flange(void) {
    wrWheelset *ws = standardWheelset(2e-5);
    if (!ws) return;
    size_t n;
    wrGeometryRow *r = table(ws, 0.010, 5e-5, &n);
    size_t c = n / 2;
    double yFlange = NAN, worstDrop = 0;
    for (size_t i = c; i + 1 < n; i++) {
        if (isnan(yFlange) && r[i].flangeL) yFlange = r[i].y;
        if (isnan(yFlange) && r[i].dr - r[i + 1].dr > worstDrop) worstDrop = r[i].dr - r[i + 1].dr;
    }
    /* check before indexing: without flange contact yFlange is NaN (lround(NaN) is no index) */
    RT_CHECK(yFlange >= 0.005 && yFlange <= 0.008);
    if (yFlange >= 0.0 && yFlange <= 0.010) {
        const wrGeometryRow *f = &r[c + (size_t)lround(yFlange / 5e-5)];
        printf("  flange contact from y = %.2f mm (dr there %.3f mm, contact angle %.3f rad); "
               "largest decrease of dr before it %.2g m\n",
               yFlange * 1e3, f->dr * 1e3, f->contactAngleL, worstDrop);
    } else {
        printf("  no flange contact within 10 mm; largest decrease of dr %.2g m\n", worstDrop);
    }
    /* non-decreasing up to rounding of the solve (1e-11 m gaps -> 1e-10 m in dr) */
    RT_NEAR(worstDrop, 0.0, 1e-10);
    for (size_t i = c + 1; i < n; i++)
        RT_CHECK(r[i].dr > 0);
    /* the curvatures handed to Hertz are those of a gap minimum: their sum (the relative
       lateral curvature, twice Hertz's B) is never negative; printed: its smallest value */
    wrWheelsetPose p = {0, 0, 0, 0};
    double minB = HUGE_VAL;
    char err[WR_ERR_MAX];
    for (size_t i = c; i < n; i += 4) {
        wrContactSet L, R;
        p.y = r[i].y;
        RT_CHECK(wrWheelsetEquilibrium(ws, &p, &L, &R, err, sizeof err) == WR_OK);
        for (int k = 0; k < L.n; k++)
            minB = fmin(minB, L.pt[k].wheelProfileCurvature + L.pt[k].railProfileCurvature);
        for (int k = 0; k < R.n; k++)
            minB = fmin(minB, R.pt[k].wheelProfileCurvature + R.pt[k].railProfileCurvature);
    }
    printf("  smallest wheel + rail curvature over 0 .. 10 mm: %.4g 1/m\n", minB);
    RT_CHECK(minB >= 0.0);
    /* printed for the report: a few points of the table */
    for (double y = 0.001; y <= 0.0095; y += 0.001) {
        const wrGeometryRow *q = &r[c + (size_t)lround(y / 5e-5)];
        printf("    y %4.1f mm: dr %.4f mm, gammaL %.4f, gammaR %.4f rad, roll %.3f mrad, sL %.2f "
               "mm, nL %d\n",
               q->y * 1e3, q->dr * 1e3, q->contactAngleL, q->contactAngleR, q->roll * 1e3,
               q->wheelSL * 1e3, q->nL);
    }
    free(r);
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

/* Equivalent conicity at 3 mm amplitude between 0.10 and 0.30 (the brief's window) and,
 * tighter, between 0.15 and 0.25 (wheel_rail.md's expectation).  The table is refined until the
 * value changes by less than 1e-3 (shows convergence in the table step). */
static void test_equivalent_conicity_s1002_uic60(void) {
    wrWheelset *ws = standardWheelset(2e-5);
    if (!ws) return;
    double prev = NAN, lam = NAN, L = NAN;
    const double steps[] = {2e-4, 1e-4, 5e-5};
    for (int k = 0; k < 3; k++) {
        size_t n;
        wrGeometryRow *r = table(ws, 0.005, steps[k], &n);
        double *y = malloc(n * sizeof *y), *dr = malloc(n * sizeof *dr);
        for (size_t i = 0; i < n; i++) {
            y[i] = r[i].y;
            dr[i] = r[i].dr;
        }
        char err[WR_ERR_MAX] = "";
        wrStatus st = wrEquivalentConicity(y, dr, n, 0.003, 0.46, wrWheelsetHalfTapingDistance(ws),
                                           &lam, &L, err, sizeof err);
        if (st != WR_OK) fprintf(stderr, "%s\n", err);
        RT_CHECK(st == WR_OK);
        printf("  table step %.2f mm: equivalent conicity at 3 mm = %.4f, wavelength %.3f m\n",
               steps[k] * 1e3, lam, L);
        if (k == 2) RT_NEAR(lam, prev, 1e-3);
        prev = lam;
        free(y);
        free(dr);
        free(r);
    }
    RT_CHECK(lam >= 0.10 && lam <= 0.30);
    /* tighter: the reference note's expectation for new S1002 on 60E1 1:40 (wheel_rail.md,
       "Expected contact geometry": about 0.15 .. 0.25) */
    RT_CHECK(lam >= 0.15 && lam <= 0.25);
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

/* The conicity method on tables with known answers.
 *  - cone: dr = 2 lambda y gives lambda back (1e-6 relative: midpoint quadrature of a
 *    smooth integrand with 20000 points) and Klingel's wavelength 2 pi sqrt(r0 e0/lambda):
 *    r0 = 0.46, e0 = 0.75, lambda = 0.18 gives 8.70 m (wheel_rail.md, printed to 0.01 m).
 *  - two cones (lambda1 for y > 0, lambda2 for y < 0): each half wave is a cone's half
 *    wave, L = pi sqrt(r0 e0/lambda1) + pi sqrt(r0 e0/lambda2) exactly; tests the turning
 *    point found on the negative side from V(y-) = V(A). */
static void test_conicity_method(void) {
    enum { N = 401 };
    double y[N], dr[N], lam, L;
    char err[WR_ERR_MAX];
    for (int i = 0; i < N; i++) {
        y[i] = -0.010 + 5e-5 * i;
        dr[i] = 2 * 0.18 * y[i];
    }
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.003, 0.46, 0.75, &lam, &L, err, sizeof err) == WR_OK);
    RT_REL(lam, 0.18, 1e-6);
    RT_NEAR(L, 8.70, 0.005);
    for (int i = 0; i < N; i++)
        dr[i] = 2 * (y[i] > 0 ? 0.25 : 0.10) * y[i];
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.003, 0.46, 0.75, &lam, &L, err, sizeof err) == WR_OK);
    double Lx = M_PI * sqrt(0.46 * 0.75 / 0.25) + M_PI * sqrt(0.46 * 0.75 / 0.10);
    RT_REL(L, Lx, 1e-6);
    /* bad tables */
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.02, 0.46, 0.75, &lam, &L, err, sizeof err) ==
             WR_EINVAL);
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.003, -1, 0.75, &lam, &L, err, sizeof err) ==
             WR_EINVAL);
    for (int i = 0; i < N; i++)
        dr[i] = -y[i];
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.003, 0.46, 0.75, &lam, &L, err, sizeof err) ==
             WR_EINVAL);
    RT_CHECK(strstr(err, "restoring") != NULL);
    y[10] = y[9];
    RT_CHECK(wrEquivalentConicity(y, dr, N, 0.003, 0.46, 0.75, &lam, &L, err, sizeof err) ==
             WR_EINVAL);
}

/* Continuity of the contact search where the gap is flat (wheel_rail.md's warning): the
 * shift goes from -1 mm to +1 mm in 1 um steps, solving the rigid wheelset each time, and
 * the left wheel's main contact point (wheel coordinate) is followed.  Required:
 *  (a) it never turns back by more than 1 um (no back-and-forth: 0 reversals);
 *  (b) no jump: the largest change per 1 um step is below 0.05 mm (the point moves
 *      ~15 mm over the 2 mm sweep, a geometric amplification of ~8; a jump across the flat
 *      part would be mm), and around the largest change 100 times finer steps give a
 *      largest change at least 20 times smaller (a continuous function; a jump would not
 *      shrink).
 * For contrast the sweep with a 0.1 um band (close to a plain minimum search) is printed:
 * its point jumps by about 10 mm in one step. */
static void sweep(double band, double y0, double h, int n, double *maxStep, double *atY,
                  int *reversals, double *range) {
    wrWheelset *ws = standardWheelset(band);
    wrWheelsetPose p = {y0, 0, 0, 0};
    char err[WR_ERR_MAX];
    double prev = NAN, dprev = 0, lo = 1, hi = -1;
    *maxStep = 0;
    *reversals = 0;
    *atY = y0;
    for (int i = 0; i <= n; i++) {
        p.y = y0 + h * i;
        wrContactSet L, R;
        wrStatus st = wrWheelsetEquilibrium(ws, &p, &L, &R, err, sizeof err);
        if (st != WR_OK) {
            fprintf(stderr, "%s\n", err);
            RT_CHECK(st == WR_OK);
            break;
        }
        double s = L.pt[L.main].wheelS;
        if (s < lo) lo = s;
        if (s > hi) hi = s;
        if (!isnan(prev)) {
            double d = s - prev;
            if (fabs(d) > *maxStep) {
                *maxStep = fabs(d);
                *atY = p.y;
            }
            if (fabs(d) > 1e-6) {
                if (dprev != 0 && (d > 0) != (dprev > 0)) (*reversals)++;
                dprev = d;
            }
        }
        prev = s;
    }
    *range = hi - lo;
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

static void test_continuity_flat_gap(void) {
    double maxStep, range, at, fine, fineAt, r2;
    int rev, rev2;
    sweep(2e-5, -0.001, 1e-6, 2000, &maxStep, &at, &rev, &range);
    printf("  band 20 um: left contact point moves over %.3f mm, largest change per 1 um step "
           "%.4f mm (at y = %.4f mm), %d reversals\n",
           range * 1e3, maxStep * 1e3, at * 1e3, rev);
    RT_CHECK(rev == 0);
    RT_CHECK(maxStep <= 5e-5);
    sweep(2e-5, at - 1e-6, 1e-8, 100, &fine, &fineAt, &rev2, &r2);
    printf("  there with 0.01 um steps: largest change %.6f mm\n", fine * 1e3);
    RT_CHECK(fine <= maxStep / 20.0);
    sweep(1e-7, -0.001, 1e-6, 2000, &maxStep, &at, &rev, &range);
    printf("  band 0.1 um: left contact point moves over %.3f mm, largest change per 1 um step "
           "%.4f mm at y = %.4f mm, %d reversals (a plain minimum jumps)\n",
           range * 1e3, maxStep * 1e3, at * 1e3, rev);
}

/* The single-wheel path: lowering a wheel by d below its touching height makes the
 * smallest vertical gap exactly -d (every wheel point moves down by d; 1e-12 m), the
 * normal approach d cos(gamma), and the point itself does not move (1e-9 m).  Its result
 * equals the wheelset search for the same pose. */
static void test_single_wheel(void) {
    wrGeometryDef d = wrDefaultGeometryDef();
    wrWheelRail *wr = NULL;
    char err[WR_ERR_MAX];
    RT_CHECK(wrWheelRailCreate(&d, gTrack, gWheel, gRail, WR_SIDE_LEFT, &wr, err, sizeof err) ==
             WR_OK);
    if (!wr) return;
    /* the placement maps profile points onto the sampled inclined rail: the cubic spline
       at 50 um agrees with the exact profile to 1e-8 m wherever contact can occur (|rail
       slope| up to 3.4, i.e. 74 deg, beyond the 70 deg S1002 flank; ~1e-12 m on the arcs,
       a few nm at the curvature jumps of the tangent points); only at the R13 / 1:20 side
       tangent (|u| = 36 mm, slope 20) the jump makes it err by ~20 um */
    double y0, z0, ang;
    wrWheelRailRailPlacement(wr, &y0, &z0, &ang);
    RT_NEAR(ang, atan(1.0 / 40.0), 1e-15);
    for (double u = -0.0355; u <= 0.0355; u += 0.0005) {
        double w = wrProfileZ(gRail, u), zr = NAN;
        double yy = y0 + u * cos(ang) + w * sin(ang), zz = z0 + u * sin(ang) - w * cos(ang);
        RT_CHECK(railHeight(wr, yy, &zr) == 1);
        RT_NEAR(zr, zz, 1e-8);
    }
    /* gauge point (exact profile): at y = 0 where the gauge face is gaugeDepth below the top */
    double ua = -0.037, ub = -0.026;
    for (int i = 0; i < 80; i++) {
        double um = 0.5 * (ua + ub), w = wrProfileZ(gRail, um);
        if (z0 + um * sin(ang) - w * cos(ang) < -wrTrackGaugeDepth(gTrack))
            ua = um;
        else
            ub = um;
    }
    double wg = wrProfileZ(gRail, ua);
    RT_NEAR(y0 + ua * cos(ang) + wg * sin(ang), 0.0, 1e-12);
    double ztop = -1;
    for (double yy = 0.0; yy < 0.07; yy += 1e-6) {
        double zz;
        if (railHeight(wr, yy, &zz) && zz > ztop) ztop = zz;
    }
    RT_NEAR(ztop, 0.0, 1e-10); /* the crown R300 near its top: 1 um sampling errs by 2e-12 m */
    wrWheelsetPose wp = {0.002, 0, 0, 0};
    wrWheelset *ws = standardWheelset(2e-5);
    wrContactSet L, R, S0, S1;
    RT_CHECK(wrWheelsetEquilibrium(ws, &wp, &L, &R, err, sizeof err) == WR_OK);
    double e0 = wrWheelsetHalfTapingDistance(ws);
    wrWheelPose pose = {wp.y + cos(wp.roll) * e0 - 0.5 * wrTrackGauge(gTrack),
                        0.46 + wp.z + sin(wp.roll) * e0, wp.roll, 0};
    RT_CHECK(wrWheelRailContact(wr, &pose, &S0, err, sizeof err) == WR_OK);
    RT_NEAR(S0.minGap, 0.0, 1e-10);
    RT_NEAR(S0.pt[S0.main].wheelS, L.pt[L.main].wheelS, 1e-12);
    RT_NEAR(S0.pt[S0.main].railY + 0.5 * wrTrackGauge(gTrack), L.pt[L.main].trackY, 1e-12);
    /* both frames are filled by both calls: trackY = railY + side gauge/2, trackZ = railZ */
    RT_CHECK(S0.pt[S0.main].trackY == S0.pt[S0.main].railY + 0.5 * wrTrackGauge(gTrack));
    RT_CHECK(S0.pt[S0.main].trackZ == S0.pt[S0.main].railZ);
    RT_CHECK(L.pt[L.main].trackY == L.pt[L.main].railY + 0.5 * wrTrackGauge(gTrack));
    RT_CHECK(R.pt[R.main].trackY == R.pt[R.main].railY - 0.5 * wrTrackGauge(gTrack));
    pose.z -= 1e-4;
    RT_CHECK(wrWheelRailContact(wr, &pose, &S1, err, sizeof err) == WR_OK);
    const wrContactPoint *p = &S1.pt[S1.main];
    RT_NEAR(S1.minGap, S0.minGap - 1e-4, 1e-12);
    RT_NEAR(p->penetration, -p->gap * cos(p->contactAngle), 1e-15);
    RT_CHECK(p->penetration > 0);
    printf("  lowered 0.1 mm: penetration %.4f mm, contact angle %.4f rad, r = %.3f mm, "
           "wheel curvature %.3f 1/m, rail curvature %.3f 1/m, railU %.2f mm\n",
           p->penetration * 1e3, p->contactAngle, p->rollingRadius * 1e3, p->wheelProfileCurvature,
           p->railProfileCurvature, p->railU * 1e3);
    /* the rail curvature is that of one of the analytic 60E1 arcs (R300, R80, R13) at the
       zone's deepest point, and the relative curvature is not negative there */
    double kr = p->railProfileCurvature;
    RT_CHECK(fabs(kr - 1 / 0.3) < 1e-9 || fabs(kr - 1 / 0.08) < 1e-9 ||
             fabs(kr - 1 / 0.013) < 1e-9);
    RT_CHECK(p->wheelProfileCurvature + kr >= 0);
    /* normal: unit and tilted by the contact angle */
    RT_NEAR(p->ny * p->ny + p->nz * p->nz, 1.0, 1e-12);
    RT_NEAR(atan2(-p->ny, p->nz), p->contactAngle, 1e-12);
    /* yaw: gaps are even in the yaw, the contact lead odd */
    wrContactSet Yp, Ym;
    pose.yaw = 0.01;
    RT_CHECK(wrWheelRailContact(wr, &pose, &Yp, err, sizeof err) == WR_OK);
    pose.yaw = -0.01;
    RT_CHECK(wrWheelRailContact(wr, &pose, &Ym, err, sizeof err) == WR_OK);
    RT_NEAR(Yp.minGap, Ym.minGap, 1e-15);
    RT_NEAR(Yp.pt[Yp.main].railX, -Ym.pt[Ym.main].railX, 1e-15);
    /* bad poses */
    pose.yaw = NAN;
    RT_CHECK(wrWheelRailContact(wr, &pose, &Yp, err, sizeof err) == WR_EINVAL);
    pose.yaw = 0.5;
    RT_CHECK(wrWheelRailContact(wr, &pose, &Yp, err, sizeof err) == WR_EINVAL);
    RT_CHECK(strstr(err, "yaw") != NULL);
    checkNoWarnings(wr, NULL);
    wrWheelRailDestroy(wr);
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

/* Brute force for the yaw test: the actual 3-D surface of revolution of the wheel at pose p,
 * point (theta, s): wheel frame (R sin(theta), sigma s, -R cos(theta)), R = r0 + z(s), turned
 * by the yaw about z (X = c x - s y, Y = s x + c y), then by the roll about x, then shifted
 * by (p.y, p.z).  Its vertical gap to the rail (a prism along X, the code's rail spline) at
 * (theta, s); HUGE_VAL off the rail or where the wheel is steeper than maxWheelSlope. */
static double surfaceGap(const wrWheelRail *wr, const wrWheelPose *p, double r0, double slope,
                         double theta, double s, double *Yout) {
    wrProfilePoint wp;
    wrProfileEval(gWheel, s, &wp);
    if (!wp.inside || fabs(wp.dz) > slope) return HUGE_VAL;
    double R = r0 + wp.z, xw = R * sin(theta), yw = s, zw = -R * cos(theta); /* left: sigma 1 */
    double Y = sin(p->yaw) * xw + cos(p->yaw) * yw;
    double Yr = p->y + cos(p->roll) * Y - sin(p->roll) * zw;
    double Zr = p->z + sin(p->roll) * Y + cos(p->roll) * zw, zr;
    if (!railHeight(wr, Yr, &zr)) return HUGE_VAL;
    if (Yout) *Yout = Yr;
    return Zr - zr;
}

/* Lowest gap of the circle s over theta (golden section on [-0.3, 0.3] rad: the circle's
 * lowest point in a cut is at |theta| ~ |z' psi| < 0.1, and the gap is unimodal there). */
static double circleMin(const wrWheelRail *wr, const wrWheelPose *p, double r0, double slope,
                        double s, double *thAt) {
    double a = -0.3, b = 0.3, g = 0.6180339887498949;
    for (int it = 0; it < 70; it++) {
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (surfaceGap(wr, p, r0, slope, x1, s, NULL) <= surfaceGap(wr, p, r0, slope, x2, s, NULL))
            b = x2;
        else
            a = x1;
    }
    *thAt = 0.5 * (a + b);
    return surfaceGap(wr, p, r0, slope, *thAt, s, NULL);
}

/* The global minimum of the gap over the surface: s scanned at 20 um over the profile, then
 * golden section over s around the best sample; returns the gap, its s, theta and Y. */
static double surfaceMin(const wrWheelRail *wr, const wrWheelPose *p, double r0, double slope,
                         double *sAt, double *thAt, double *YAt) {
    double lo, hi, th, best = HUGE_VAL, sb = 0;
    wrProfileGetRange(gWheel, &lo, &hi);
    for (double s = lo; s <= hi; s += 2e-5) {
        double g = circleMin(wr, p, r0, slope, s, &th);
        if (g < best) {
            best = g;
            sb = s;
        }
    }
    double a = sb - 2e-5, b = sb + 2e-5, gr = 0.6180339887498949;
    for (int it = 0; it < 50; it++) {
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
        if (circleMin(wr, p, r0, slope, x1, &th) <= circleMin(wr, p, r0, slope, x2, &th))
            b = x2;
        else
            a = x1;
    }
    *sAt = 0.5 * (a + b);
    double g = circleMin(wr, p, r0, slope, *sAt, thAt);
    surfaceGap(wr, p, r0, slope, *thAt, *sAt, YAt);
    return g;
}

/* Yaw against the 3-D surface (wr_geometry.h's second-order model).  A left wheel in flange
 * contact (pose y 9 mm beyond centred, z' ~ 2 at the touching point) is yawed by psi = 0.02
 * rad and set to touch; the brute-force minimum over the wheel's surface of revolution
 * (surfaceMin) must give the code's smallest gap.  Tolerance: the model drops O(psi^4)
 * terms, R (z'^4 / 6 + z'^4 / 24) psi^4 in the gap (the lateral error R theta*^3 psi / 6
 * times the slope z', plus the depth error R theta*^4 / 24, theta* = z' psi), computed from
 * the touching point's z' and doubled; without the yaw terms the error would be R z'^2
 * psi^2 / 2 (~0.4 mm), with the lateral term counted twice ~ R z'^2 psi^2 (~0.7 mm).  The
 * minimum's wheel coordinate must be the true touching circle: wheelS of the point minus
 * that of the brute-force minimum must equal the same difference at psi = 0 (the zone's
 * centroid offset, a property of the gap's shape) to 5 um, against the R z' psi^2 ~ 0.4 mm
 * the first-order model misplaces it by.  The lead x (first order) is checked too. */
static void test_yaw_brute_force(void) {
    wrGeometryDef d = wrDefaultGeometryDef();
    wrWheelRail *wr = NULL;
    char err[WR_ERR_MAX];
    RT_CHECK(wrWheelRailCreate(&d, gTrack, gWheel, gRail, WR_SIDE_LEFT, &wr, err, sizeof err) ==
             WR_OK);
    if (!wr) return;
    const double psis[2] = {0.0, 0.02};
    double offs[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        wrWheelPose pose = {0.0325 + 0.009, 0.46, 0.0, psis[k]};
        wrContactSet S;
        RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK);
        pose.z -= S.minGap; /* gaps are linear in z: touch */
        RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK);
        const wrContactPoint *p = &S.pt[S.main];
        double sb, th, Yb = NAN;
        double gb = surfaceMin(wr, &pose, d.wheelRadius, d.maxWheelSlope, &sb, &th, &Yb);
        wrProfilePoint wp;
        wrProfileEval(gWheel, sb, &wp);
        double R = d.wheelRadius + wp.z, zp = fabs(wp.dz), psi = psis[k];
        double tol = 2.0 * R * pow(zp * psi, 4) * (1.0 / 6.0 + 1.0 / 24.0) + 1e-9;
        offs[k] = p->wheelS - sb;
        printf("  yaw %.3f rad: code gap %.3e m, brute force %.3e m (tol %.1e m) at s = %.4f mm, "
               "theta %.5f rad (-z' psi = %.5f), Y = %.4f mm; point wheelS %.4f mm, y %.4f mm, "
               "contact angle %.3f rad, r %.4f mm (brute force R %.4f mm), x %.4f mm\n",
               psi, S.minGap, gb, tol, sb * 1e3, th, -wp.dz * psi, Yb * 1e3, p->wheelS * 1e3,
               p->railY * 1e3, p->contactAngle, p->rollingRadius * 1e3, R * 1e3, p->railX * 1e3);
        RT_CHECK(p->contactAngle > d.flangeAngle); /* the case meant: flange contact */
        RT_NEAR(S.minGap, gb, tol);
        /* the lead x is first order in psi: the brute-force point's X = R sin(theta) cos(psi)
           - s sin(psi), to the neglected O(R (z' psi)^3) (doubled) plus R 1e-7: a minimum in
           theta is located only to ~sqrt(machine eps) ~ 1e-8 rad by golden section */
        double Xb = R * sin(th) * cos(psi) - sb * sin(psi), tolx = 2.0 * R * pow(zp * psi, 3);
        printf("  yaw %.3f rad: lead x %.4f mm, brute force X %.4f mm (tol %.3f mm)\n", psi,
               p->railX * 1e3, Xb * 1e3, tolx * 1e3);
        RT_NEAR(p->railX, Xb, tolx + R * 1e-7);
    }
    printf("  centroid - minimum along the wheel: %.4f mm at yaw 0, %.4f mm at yaw 0.02\n",
           offs[0] * 1e3, offs[1] * 1e3);
    RT_NEAR(offs[1], offs[0], 5e-6);
    checkNoWarnings(wr, NULL);
    wrWheelRailDestroy(wr);
}

/* The coarse-to-fine grid gives exactly the full grid's result: over shifts of -12 .. +12
 * mm, rolls of +-5 mrad, yaws of +-10 mrad and overlaps of 0 .. 0.5 mm, on both sides, all
 * contact points agree bit for bit (tolerance 0).  Also prints the cost of both. */
static void test_coarse_equals_full(void) {
    char err[WR_ERR_MAX];
    wrGeometryDef fine = wrDefaultGeometryDef(), coarse = wrDefaultGeometryDef();
    fine.coarseFactor = 1;
    int cases = 0, mismatch = 0;
    for (int side = -1; side <= 1; side += 2) {
        wrWheelRail *a = NULL, *b = NULL;
        RT_CHECK(wrWheelRailCreate(&fine, gTrack, gWheel, gRail, (wrSide)side, &a, err,
                                   sizeof err) == WR_OK);
        RT_CHECK(wrWheelRailCreate(&coarse, gTrack, gWheel, gRail, (wrSide)side, &b, err,
                                   sizeof err) == WR_OK);
        if (!a || !b) return;
        for (double dy = -0.012; dy <= 0.012; dy += 0.00037) {
            for (int r = -1; r <= 1; r++) {
                for (int q = -1; q <= 1; q++) {
                    wrWheelPose p = {side * 0.0325 + side * dy, 0.46, 0.005 * r, 0.01 * q};
                    wrContactSet A, B;
                    RT_CHECK(wrWheelRailContact(a, &p, &A, err, sizeof err) == WR_OK);
                    /* lower the wheel to an overlap 0 .. 0.5 mm, cycling with the case */
                    p.z -= A.minGap + 1e-4 * (cases % 6);
                    RT_CHECK(wrWheelRailContact(a, &p, &A, err, sizeof err) == WR_OK);
                    RT_CHECK(wrWheelRailContact(b, &p, &B, err, sizeof err) == WR_OK);
                    cases++;
                    int same = A.n == B.n && A.main == B.main && A.minGap == B.minGap;
                    for (int k = 0; same && k < A.n; k++)
                        same = A.pt[k].wheelS == B.pt[k].wheelS && A.pt[k].gap == B.pt[k].gap &&
                               A.pt[k].railY == B.pt[k].railY &&
                               A.pt[k].contactAngle == B.pt[k].contactAngle;
                    if (!same) mismatch++;
                }
            }
        }
        checkNoWarnings(a, NULL);
        wrWheelRailDestroy(a);
        checkNoWarnings(b, NULL);
        wrWheelRailDestroy(b);
    }
    printf("  %d poses, %d differ between the coarse-to-fine and the full grid\n", cases, mismatch);
    RT_CHECK(mismatch == 0);
}

/* Two-point contact: just before the contact jumps to the flange root both zones are
 * within the band; the search returns both points, sorted by wheel coordinate (the
 * flange-side point first, with the larger contact angle), one of them touching. */
static void test_two_points(void) {
    wrWheelset *ws = standardWheelset(2e-5);
    if (!ws) return;
    int found = 0;
    char err[WR_ERR_MAX];
    wrWheelsetPose p = {0.004, 0, 0, 0};
    for (double y = 0.004; y <= 0.0075 && !found; y += 1e-5) {
        wrContactSet L, R;
        p.y = y;
        RT_CHECK(wrWheelsetEquilibrium(ws, &p, &L, &R, err, sizeof err) == WR_OK);
        if (L.n >= 2) {
            found = 1;
            printf("  two-point contact at y = %.2f mm: s = %.2f mm (gamma %.3f, gap %.2g m) and "
                   "s = %.2f mm (gamma %.3f, gap %.2g m)\n",
                   y * 1e3, L.pt[0].wheelS * 1e3, L.pt[0].contactAngle, L.pt[0].gap,
                   L.pt[1].wheelS * 1e3, L.pt[1].contactAngle, L.pt[1].gap);
            RT_CHECK(L.pt[0].wheelS < L.pt[1].wheelS);
            RT_CHECK(L.pt[0].contactAngle > L.pt[1].contactAngle);
            /* both zones lie within the band (20 um) of the zero minimum gap, by definition */
            RT_CHECK(fabs(L.pt[0].gap) <= 2e-5 && fabs(L.pt[1].gap) <= 2e-5);
            RT_CHECK(fmin(fabs(L.pt[0].gap), fabs(L.pt[1].gap)) <= 1e-10);
        }
    }
    RT_CHECK(found);
    checkNoWarnings(NULL, ws);
    wrWheelsetDestroy(ws);
}

/* More zones than the search holds (16): a flat wheel with 20 bumps (cos^2, height 0.2 mm,
 * period 0.5 mm, over s = -5 .. +5 mm) on the 60E1 crown; the bump of largest s is 60 um
 * higher, so it holds the global minimum and comes last in s order; s = 0 sits over the
 * crown's top.  contactBand 0.12 mm
 * takes every bump (the crown's R300 drops 42 um over 5 mm: 60 + 42 < 120 um) but no trough
 * (> 200 um up): 20 zones.  The kept points must include that global minimum (main points
 * to it, its gap is minGap); before the fix, zones past the 16th were dropped.  Full grid
 * (coarseFactor 1): the bumps' curvature exceeds what coarseMargin covers. */
static void test_many_zones(void) {
    enum { NP = 12001 };
    static double ys[NP], zs[NP];
    const double lam = 5e-4, a = 2e-4, s0 = -9.5 * lam, s19 = 9.5 * lam;
    for (int i = 0; i < NP; i++) {
        double s = -0.06 + 1e-5 * i, z = 0.0;
        if (s >= s0 - 0.5 * lam && s <= s19 + 0.5 * lam) {
            double c = cos(M_PI * (s - s0) / lam);
            z = a * c * c * (s > s19 - 0.5 * lam ? 1.3 : 1.0);
        }
        ys[i] = s;
        zs[i] = z;
    }
    char err[WR_ERR_MAX] = "";
    wrProfile *wheel = NULL;
    wrProfileSplineDef sd = wrDefaultProfileSplineDef();
    RT_CHECK(wrProfileCreateFromPoints(&sd, WR_PROFILE_WHEEL, ys, zs, NP, &wheel, err,
                                       sizeof err) == WR_OK);
    if (!wheel) {
        fprintf(stderr, "%s\n", err);
        return;
    }
    wrGeometryDef d = wrDefaultGeometryDef();
    d.contactBand = 1.2e-4;
    d.searchStep = 2e-5;
    d.coarseFactor = 1;
    wrWheelRail *wr = NULL;
    RT_CHECK(wrWheelRailCreate(&d, gTrack, wheel, gRail, WR_SIDE_LEFT, &wr, err, sizeof err) ==
             WR_OK);
    if (!wr) {
        fprintf(stderr, "%s\n", err);
        wrProfileDestroy(wheel);
        return;
    }
    /* s = 0 over the inclined rail's highest point (1:40 moves it ~7.5 mm off the centre) */
    double ytop = 0, ztop = -1;
    for (double yy = 0.0; yy < 0.07; yy += 1e-5) {
        double zz;
        if (railHeight(wr, yy, &zz) && zz > ztop) {
            ztop = zz;
            ytop = yy;
        }
    }
    wrWheelPose pose = {ytop, 0.46, 0.0, 0.0};
    wrContactSet S;
    RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK);
    pose.z -= S.minGap;
    long dropped = wrWheelRailWarningCount(wr, WR_WARN_ZONES_DROPPED);
    RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK);
    /* 20 zones, WR_MAX_CONTACTS kept: the warning is raised, counted once more, and named */
    RT_CHECK(S.warnings == 1u << WR_WARN_ZONES_DROPPED);
    RT_CHECK(wrWheelRailWarningCount(wr, WR_WARN_ZONES_DROPPED) == dropped + 1);
    RT_CHECK(wrWheelRailWarningCount(wr, WR_WARN_YAW_BEYOND_SECOND_ORDER) == 0);
    RT_CHECK(strcmp(wrWarningName(WR_WARN_ZONES_DROPPED), "WR_WARN_ZONES_DROPPED") == 0);
    printf("  %s: %ld times in %ld searches\n", wrWarningName(WR_WARN_ZONES_DROPPED),
           wrWheelRailWarningCount(wr, WR_WARN_ZONES_DROPPED), dropped + 2);
    const wrContactPoint *m = &S.pt[S.main];
    printf("  20 zones: %d kept, main at s = %.3f mm (gap %.2e m, minGap %.2e m); kept s:", S.n,
           m->wheelS * 1e3, m->gap, S.minGap);
    for (int k = 0; k < S.n; k++)
        printf(" %.3f", S.pt[k].wheelS * 1e3);
    printf(" mm\n");
    RT_CHECK(S.n == WR_MAX_CONTACTS);
    RT_NEAR(m->gap, S.minGap, 1e-15);
    RT_NEAR(m->wheelS, s19, 0.25 * lam); /* inside the last bump */
    for (int k = 1; k < S.n; k++)
        RT_CHECK(S.pt[k].wheelS > S.pt[k - 1].wheelS); /* sorted by s */
    wrWheelRailDestroy(wr);
    wrProfileDestroy(wheel);
}

/* A wheelset of the standard profiles on the standard track made with def d is refused:
 * WR_EINVAL, no object, word in the message. */
static void expectBadDef(const wrGeometryDef *d, const char *word) {
    char err[WR_ERR_MAX] = "";
    wrWheelset *ws = NULL;
    RT_CHECK(wrWheelsetCreate(d, gTrack, gWheel, gWheel, gRail, gRail, &ws, err, sizeof err) ==
                 WR_EINVAL &&
             !ws);
    RT_CHECK(strstr(err, word) != NULL);
    if (!strstr(err, word)) fprintf(stderr, "  '%s', expected '%s'\n", err, word);
    wrWheelsetDestroy(ws);
}

/* Out-of-range parameters and wrong arguments give WR_EINVAL with a message. */
static void test_bad_parameters(void) {
    char err[WR_ERR_MAX] = "";
    wrWheelset *ws = NULL;
    wrGeometryDef d = wrDefaultGeometryDef();
    /* the track's section is the wrTrack's: a narrow gauge does not fit the wheelset */
    wrTrackDef td = wrDefaultTrackDef();
    td.gauge = 1.0;
    wrTrack *narrow = NULL;
    RT_CHECK(wrTrackCreate(&td, &narrow, err, sizeof err) == WR_OK);
    RT_CHECK(wrWheelsetCreate(&d, narrow, gWheel, gWheel, gRail, gRail, &ws, err, sizeof err) ==
                 WR_EINVAL &&
             !ws);
    RT_CHECK(strstr(err, "wrGeometryDef.flangeBackSpacing") != NULL && strstr(err, "gauge"));
    wrTrackDestroy(narrow);
    RT_CHECK(wrWheelsetCreate(&d, NULL, gWheel, gWheel, gRail, gRail, &ws, err, sizeof err) ==
                 WR_EINVAL &&
             !ws && strstr(err, "track") != NULL);
    RT_CHECK(wrGeometryDefValidate(NULL, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrGeometryDef") != NULL);
    d.wheelRadius = NAN;
    expectBadDef(&d, "wrGeometryDef.wheelRadius = nan is not a finite number");
    d = wrDefaultGeometryDef();
    d.flangeBackSpacing = 1.5;
    expectBadDef(&d, "wrGeometryDef.flangeBackSpacing");
    wrGeometryDef raw = {1.36, 0.07, 0.46, 1e-4, 1e-5, 5e-5, 5, 0.78, 8, 2e-4, 0};
    expectBadDef(&raw, "wrGeometryDef was not made by wrDefaultGeometryDef()");
    d = wrDefaultGeometryDef();
    d.coarseFactor = 0;
    expectBadDef(&d, "wrGeometryDef.coarseFactor = 0 is out of range, expected [1, 64]");
    d = wrDefaultGeometryDef();
    RT_CHECK(wrWheelsetCreate(&d, gTrack, gRail, gWheel, gRail, gRail, &ws, err, sizeof err) ==
             WR_EINVAL);
    RT_CHECK(strstr(err, "wheel profile") != NULL);
    wrWheelRail *wr = NULL;
    RT_CHECK(wrWheelRailCreate(&d, gTrack, gWheel, gRail, (wrSide)0, &wr, err, sizeof err) ==
                 WR_EINVAL &&
             !wr);
    RT_CHECK(strstr(err, "side") != NULL);
    RT_CHECK(wrWheelsetCreate(&d, gTrack, gWheel, gWheel, gRail, gRail, &ws, err, sizeof err) ==
             WR_OK);
    wrWheelsetPose p = {0.06, 0, 0, 0};
    RT_CHECK(wrWheelsetEquilibrium(ws, &p, NULL, NULL, err, sizeof err) == WR_EINVAL);
    double y = NAN;
    wrGeometryRow row;
    RT_CHECK(wrWheelsetGeometryFunctions(ws, &y, 1, &row, err, sizeof err) == WR_EINVAL);
    wrWheelsetDestroy(ws);
}

/* The yaw warning: the search's second-order yaw form is accurate to
 * WR_YAW_SECOND_ORDER_MAX = 0.02 rad (geometry.c); a yaw beyond raises
 * WR_WARN_YAW_BEYOND_SECOND_ORDER in the result and the pair's count, a yaw at the bound does
 * not.  The wheelset counts its wheels' warnings.  Names: every warning has one, an unknown
 * value "WR_WARN_UNKNOWN". */
static void test_warnings(void) {
    char err[WR_ERR_MAX] = "";
    wrGeometryDef d = wrDefaultGeometryDef();
    wrWheelRail *wr = NULL;
    RT_CHECK(wrWheelRailCreate(&d, gTrack, gWheel, gRail, WR_SIDE_LEFT, &wr, err, sizeof err) ==
             WR_OK);
    if (!wr) return;
    wrWheelPose pose = {0.0325, 0.46, 0.0, WR_YAW_SECOND_ORDER_MAX};
    wrContactSet S;
    RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK && S.warnings == 0);
    pose.yaw = -0.03;
    RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK);
    RT_CHECK(S.warnings == 1u << WR_WARN_YAW_BEYOND_SECOND_ORDER);
    pose.yaw = 0.0;
    RT_CHECK(wrWheelRailContact(wr, &pose, &S, err, sizeof err) == WR_OK && S.warnings == 0);
    RT_CHECK(wrWheelRailWarningCount(wr, WR_WARN_YAW_BEYOND_SECOND_ORDER) == 1);
    RT_CHECK(wrWheelRailWarningCount(wr, WR_WARN_ZONES_DROPPED) == 0);
    /* accessor by index (CONTRIBUTING.md): -1 out of range or for NULL */
    RT_CHECK(wrWheelRailWarningCount(wr, WR_WARN_COUNT) == -1);
    RT_CHECK(wrWheelRailWarningCount(wr, (wrWarning)-1) == -1);
    RT_CHECK(wrWheelRailWarningCount(NULL, WR_WARN_ZONES_DROPPED) == -1);
    RT_CHECK(strcmp(wrWarningName(WR_WARN_YAW_BEYOND_SECOND_ORDER),
                    "WR_WARN_YAW_BEYOND_SECOND_ORDER") == 0);
    RT_CHECK(strcmp(wrWarningName(WR_WARN_COUNT), "WR_WARN_UNKNOWN") == 0);
    wrWheelRailDestroy(wr);
    wrWheelset *ws = standardWheelset(2e-5);
    if (!ws) return;
    wrWheelsetPose wp = {0.0, 0.0, 0.0, 0.05};
    wrContactSet L, R;
    RT_CHECK(wrWheelsetContact(ws, &wp, &L, &R, err, sizeof err) == WR_OK);
    RT_CHECK(L.warnings & R.warnings & (1u << WR_WARN_YAW_BEYOND_SECOND_ORDER));
    RT_CHECK(wrWheelsetWarningCount(ws, WR_WARN_YAW_BEYOND_SECOND_ORDER) == 2);
    RT_CHECK(wrWheelsetWarningCount(ws, WR_WARN_COUNT) == -1);
    RT_CHECK(wrWheelsetWarningCount(ws, (wrWarning)-1) == -1);
    RT_CHECK(wrWheelsetWarningCount(NULL, WR_WARN_ZONES_DROPPED) == -1);
    wrWheelsetDestroy(ws);
}

int main(int argc, char **argv) {
    char err[WR_ERR_MAX];
    wrTrackDef td = wrDefaultTrackDef();
    if (wrProfileCreateS1002(&gWheel, err, sizeof err) != WR_OK ||
        wrProfileCreate60E1(&gRail, err, sizeof err) != WR_OK ||
        wrTrackCreate(&td, &gTrack, err, sizeof err) != WR_OK) {
        fprintf(stderr, "profiles: %s\n", err);
        return 1;
    }
    RT_RUN(test_symmetry);
    RT_RUN(test_dr_and_flange);
    RT_RUN(test_equivalent_conicity_s1002_uic60);
    RT_RUN(test_conicity_method);
    RT_RUN(test_continuity_flat_gap);
    RT_RUN(test_single_wheel);
    RT_RUN(test_yaw_brute_force);
    RT_RUN(test_coarse_equals_full);
    RT_RUN(test_two_points);
    RT_RUN(test_many_zones);
    RT_RUN(test_bad_parameters);
    RT_RUN(test_warnings);
    wrProfileDestroy(gWheel);
    wrProfileDestroy(gRail);
    wrTrackDestroy(gTrack);
    return rtFinish();
}
