/* test_track.c - rail positions and frames: ideal straight track, orthonormality on a
 * random track, frames that follow analytic (sine) irregularities, bad inputs. */
#include <stdlib.h>
#include <string.h>

#include "rtest.h"
#include "wr_geometry.h"
#include "wr_profile.h"
#include "wr_track.h"

/* The default wrIrregularityLoadDef (units from the file). */
static const wrIrregularityLoadDef *loadDef(void) {
    static wrIrregularityLoadDef d;
    d = wrDefaultIrregularityLoadDef();
    return &d;
}

static double dot3(const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Checks that (t1, t2, n) and (t1, t2r, nr) are orthonormal and right-handed to tol. */
static void checkOrthonormal(const wrRailFrame *f, double tol) {
    const double *t[5] = {f->t1, f->t2, f->n, f->t2r, f->nr};
    for (int i = 0; i < 5; i++)
        RT_NEAR(dot3(t[i], t[i]), 1.0, tol);
    RT_NEAR(dot3(f->t1, f->t2), 0.0, tol);
    RT_NEAR(dot3(f->t1, f->n), 0.0, tol);
    RT_NEAR(dot3(f->t2, f->n), 0.0, tol);
    RT_NEAR(dot3(f->t1, f->t2r), 0.0, tol);
    RT_NEAR(dot3(f->t1, f->nr), 0.0, tol);
    RT_NEAR(dot3(f->t2r, f->nr), 0.0, tol);
    /* right-handed: (t1 x t2) . n = +1 */
    double c[3] = {f->t1[1] * f->t2[2] - f->t1[2] * f->t2[1],
                   f->t1[2] * f->t2[0] - f->t1[0] * f->t2[2],
                   f->t1[0] * f->t2[1] - f->t1[1] * f->t2[0]};
    RT_NEAR(dot3(c, f->n), 1.0, tol);
}

/* Without irregularity the frames are the ideal ones exactly: p = (s, +-gauge/2, 0) from
 * the origin, t1 = x, t2 = y, n = z; the section axes are tilted 1:40 toward the centre. */
static void test_ideal_frames(void) {
    char err[WR_ERR_MAX] = "";
    wrTrackDef def = wrDefaultTrackDef();
    def.origin[0] = 10.0;
    def.origin[2] = 0.5;
    wrTrack *t = NULL;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_OK);
    if (!t) return;
    const double s[4] = {0.0, 1.25, 333.3, -7.0};
    double a = atan(1.0 / 40.0);
    for (int i = 0; i < 4; i++) {
        wrRailFrame L, R;
        RT_CHECK(wrTrackRailFrames(t, s[i], &L, &R, err, sizeof err) == WR_OK);
        RT_CHECK(L.p[0] == 10.0 + s[i] && L.p[1] == 0.7175 && L.p[2] == 0.5);
        RT_CHECK(R.p[0] == 10.0 + s[i] && R.p[1] == -0.7175 && R.p[2] == 0.5);
        const wrRailFrame *f[2] = {&L, &R};
        for (int k = 0; k < 2; k++) {
            RT_CHECK(f[k]->t1[0] == 1.0 && f[k]->t1[1] == 0.0 && f[k]->t1[2] == 0.0);
            RT_CHECK(f[k]->t2[0] == 0.0 && f[k]->t2[1] == 1.0 && f[k]->t2[2] == 0.0);
            RT_CHECK(f[k]->n[0] == 0.0 && f[k]->n[1] == 0.0 && f[k]->n[2] == 1.0);
            RT_CHECK(f[k]->longCurvature == 0.0);
            checkOrthonormal(f[k], 1e-15);
        }
        /* nr leans toward the track centre: -y on the left rail, +y on the right */
        RT_NEAR(L.nr[1], -sin(a), 1e-16);
        RT_NEAR(R.nr[1], sin(a), 1e-16);
        RT_NEAR(L.nr[2], cos(a), 1e-16);
        RT_NEAR(L.inclination, a, 0.0);
        RT_NEAR(R.inclination, -a, 0.0);
        /* a profile point 1 m below the profile origin (z down) lies along -nr */
        double q[3];
        wrRailFrameProfileToWorld(&L, 0.0, 0.0, 0.0, 1.0, q);
        RT_NEAR(q[1], 0.7175 + sin(a), 1e-15);
        RT_NEAR(q[2], 0.5 - cos(a), 1e-15);
        /* the field side (profile +y) is +y on the left rail, -y on the right */
        wrRailFrameProfileToWorld(&R, 0.0, 0.0, 1.0, 0.0, q);
        RT_NEAR(q[1], -0.7175 - cos(a), 1e-15);
        wrRailFrameSectionToWorld(&R, -0.75, 0.01, q);
        RT_NEAR(q[1], -0.75, 1e-15);
        RT_NEAR(q[2], 0.51, 1e-15);
    }
    wrTrackDestroy(t);
}

/* A default track (standard gauge, 1:40) on the irregularity irr (NULL: ideal); NULL, with
 * a failed check, when it cannot be made. */
static wrTrack *trackOn(const wrIrregularity *irr) {
    char err[WR_ERR_MAX] = "";
    wrTrackDef def = wrDefaultTrackDef();
    def.irregularity = irr;
    wrTrack *t = NULL;
    wrStatus st = wrTrackCreate(&def, &t, err, sizeof err);
    if (st != WR_OK) fprintf(stderr, "  %s\n", err);
    RT_CHECK(st == WR_OK);
    return t;
}

/* The 60E1 rail and the S1002 wheel; 0 (and a failed check, nothing left allocated) when
 * either cannot be made. */
static int railAndWheel(wrProfile **rail, wrProfile **wheel) {
    char err[WR_ERR_MAX] = "";
    *rail = *wheel = NULL;
    RT_CHECK(wrProfileCreate60E1(rail, err, sizeof err) == WR_OK);
    RT_CHECK(wrProfileCreateS1002(wheel, err, sizeof err) == WR_OK);
    if (*rail && *wheel) return 1;
    wrProfileDestroy(*rail);
    wrProfileDestroy(*wheel);
    *rail = *wheel = NULL;
    return 0;
}

/* On a German-high random track, 2000 random distances: frames orthonormal to 1e-14 (a few
 * round-offs), and both rails share the sleeper line (t2_L and t2_R differ only by the
 * rails' different slopes, so both are orthogonal to p_L - p_R's normal component). */
static void test_orthonormal_random_track(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef idef = wrDefaultIrregularityDef();
    idef.spectrum = WR_SPECTRUM_GERMAN_HIGH;
    idef.length = 500.0;
    idef.seed = 99;
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityGenerate(&idef, &irr, err, sizeof err) == WR_OK);
    RT_CHECK(irr != NULL);
    wrTrack *t = irr ? trackOn(irr) : NULL;
    if (!t) {
        wrIrregularityDestroy(irr);
        return;
    }
    uint64_t x = 88172645463325252ull; /* xorshift64 for the test's own sample points */
    double maxTilt = 0.0;
    for (int i = 0; i < 2000; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        double s = 1500.0 * (double)(x >> 11) / 9007199254740992.0 - 500.0;
        wrRailFrame L, R;
        RT_CHECK(wrTrackRailFrames(t, s, &L, &R, err, sizeof err) == WR_OK);
        checkOrthonormal(&L, 1e-14);
        checkOrthonormal(&R, 1e-14);
        double d[3] = {L.p[0] - R.p[0], L.p[1] - R.p[1], L.p[2] - R.p[2]};
        RT_NEAR(dot3(d, L.n), 0.0, 1e-14); /* sleeper line lies in both track planes */
        RT_NEAR(dot3(d, R.n), 0.0, 1e-14);
        maxTilt = fmax(maxTilt, fabs(L.t1[2]));
    }
    printf("  max |pitch slope| of the left rail on 'high' track: %.2e\n", maxTilt);
    RT_CHECK(maxTilt > 1e-4); /* the frames really moved */
    wrTrackDestroy(t);
    wrIrregularityDestroy(irr);
}

/* Builds a periodic 200 m irregularity of one sine of amplitude A [m] and wavelength lam
 * [m] in the columns selected by mask (bit 0 yL, 1 zL, 2 yR, 3 zR) with sign per column. */
static wrIrregularity *sineIrregularity(double A, double lam, const double sign[4]) {
    int n = 2001;
    double dx = 0.1;
    double *col[5];
    for (int c = 0; c < 5; c++)
        col[c] = malloc(sizeof(double) * (size_t)n);
    for (int j = 0; j < n; j++) {
        double s = j * dx;
        col[0][j] = s;
        double v = j == n - 1 ? 0.0 : A * sin(2.0 * M_PI * s / lam);
        for (int c = 0; c < 4; c++)
            col[c + 1][j] = sign[c] * v;
    }
    wrIrregularity *irr = NULL;
    char err[WR_ERR_MAX] = "";
    if (wrIrregularityFromSamples(n, col[0], col[1], col[2], col[3], col[4], 1, &irr, err,
                                  sizeof err) != WR_OK)
        fprintf(stderr, "  %s\n", err);
    for (int c = 0; c < 5; c++)
        free(col[c]);
    return irr;
}

/* Vertical sine z = A sin(k s) on both rails (A = 5 mm, lambda = 20 m, sampled every
 * 0.1 m): the frame pitches with the slope, t1 = (1, 0, z')/sqrt(1 + z'^2) and
 * n = (-z', 0, 1)/sqrt(...).  Reference: the analytic derivative A k cos(k s).  Tolerance:
 * the periodic cubic spline's slope error for k h = 0.031 is about (kh)^3/24 relative,
 * 1.3e-6 of A k = 1.6e-3, i.e. 2e-9; 1e-8 is allowed. */
static void test_frame_follows_vertical_sine(void) {
    char err[WR_ERR_MAX] = "";
    double A = 0.005, lam = 20.0, k = 2.0 * M_PI / lam;
    const double sign[4] = {0, 1, 0, 1};
    wrIrregularity *irr = sineIrregularity(A, lam, sign);
    RT_CHECK(irr != NULL);
    wrTrack *t = irr ? trackOn(irr) : NULL;
    if (!t) {
        wrIrregularityDestroy(irr);
        return;
    }
    double worst = 0.0;
    for (int i = 0; i <= 40; i++) {
        double s = 3.03 + 0.5 * i;
        wrRailFrame L, R;
        RT_CHECK(wrTrackRailFrames(t, s, &L, &R, err, sizeof err) == WR_OK);
        double z = A * sin(k * s), dz = A * k * cos(k * s), nl = sqrt(1.0 + dz * dz);
        RT_NEAR(L.p[2], z, 1e-9); /* value error of the spline: (kh)^4/384 A ~ 1e-11 m */
        RT_NEAR(L.t1[2], dz / nl, 1e-8);
        RT_NEAR(L.t1[0], 1.0 / nl, 1e-10);
        RT_NEAR(L.n[0], -dz / nl, 1e-8);
        RT_NEAR(R.t1[2], dz / nl, 1e-8);
        RT_NEAR(L.t2[1], 1.0, 1e-15); /* no roll, no yaw */
        /* crest-positive curvature A k^2 sin(ks)/(1+z'^2)^1.5 = 4.9e-4 1/m at most; the
         * spline's second derivative errs by about (kh)^2/12 = 8e-5 of it: 1e-7 allowed */
        RT_NEAR(L.longCurvature, A * k * k * sin(k * s) / (nl * nl * nl), 1e-7);
        worst = fmax(worst, fabs(L.t1[2] - dz / nl));
    }
    printf("  vertical sine: worst slope error %.2e (slope amplitude %.2e)\n", worst, A * k);
    wrTrackDestroy(t);
    wrIrregularityDestroy(irr);
}

/* The fade-in (wrTrackDef.fadeStart/fadeLength): before the start the ideal track exactly,
 * after the fade the unfaded frames bit for bit, at the fade's middle half the deviation
 * (the smoothstep is 1/2 there), and everywhere the frame's slope and curvature agree with
 * central differences of the rail's own position (the product rule in the derivatives). */
static void test_fade_in(void) {
    char err[WR_ERR_MAX] = "";
    double A = 0.005, lam = 20.0, s0 = 40.0, L = 50.0;
    const double sign[4] = {0.3, 1, -0.2, 1};
    wrIrregularity *irr = sineIrregularity(A, lam, sign);
    RT_CHECK(irr != NULL);
    if (!irr) return;
    wrTrackDef def = wrDefaultTrackDef();
    def.irregularity = irr;
    wrTrack *full = NULL, *faded = NULL;
    RT_CHECK(wrTrackCreate(&def, &full, err, sizeof err) == WR_OK);
    def.fadeStart = s0;
    def.fadeLength = L;
    RT_CHECK(wrTrackCreate(&def, &faded, err, sizeof err) == WR_OK);
    if (full && faded) {
        wrRailFrame a, b, r;
        RT_CHECK(wrTrackRailFrames(faded, 39.9, &a, &r, err, sizeof err) == WR_OK);
        RT_CHECK(a.p[1] == 0.7175 && a.p[2] == 0.0 && a.t1[0] == 1.0 && a.longCurvature == 0.0);
        RT_CHECK(r.p[1] == -0.7175 && r.p[2] == 0.0);
        for (double s = 90.0; s < 120.0; s += 1.37) {
            RT_CHECK(wrTrackRailFrames(faded, s, &a, NULL, err, sizeof err) == WR_OK);
            RT_CHECK(wrTrackRailFrames(full, s, &b, NULL, err, sizeof err) == WR_OK);
            RT_CHECK(memcmp(a.p, b.p, sizeof a.p) == 0 && memcmp(a.t1, b.t1, sizeof a.t1) == 0 &&
                     memcmp(a.t2, b.t2, sizeof a.t2) == 0 && memcmp(a.n, b.n, sizeof a.n) == 0 &&
                     a.longCurvature == b.longCurvature);
        }
        double mid = s0 + 0.5 * L;
        RT_CHECK(wrTrackRailFrames(faded, mid, &a, NULL, err, sizeof err) == WR_OK);
        RT_CHECK(wrTrackRailFrames(full, mid, &b, NULL, err, sizeof err) == WR_OK);
        RT_NEAR(a.p[2], 0.5 * b.p[2], 1e-15);
        RT_NEAR(a.p[1] - 0.7175, 0.5 * (b.p[1] - 0.7175), 1e-15);
        double worstSlope = 0.0, worstCurv = 0.0, h = 1e-3;
        for (double s = s0 - 1.0; s <= s0 + L + 1.0; s += 0.731) {
            wrRailFrame m, c, p;
            RT_CHECK(wrTrackRailFrames(faded, s - h, &m, NULL, err, sizeof err) == WR_OK);
            RT_CHECK(wrTrackRailFrames(faded, s, &c, NULL, err, sizeof err) == WR_OK);
            RT_CHECK(wrTrackRailFrames(faded, s + h, &p, NULL, err, sizeof err) == WR_OK);
            double dz = (p.p[2] - m.p[2]) / (2 * h), dy = (p.p[1] - m.p[1]) / (2 * h);
            double d2z = (p.p[2] - 2 * c.p[2] + m.p[2]) / (h * h);
            double q = 1.0 + dz * dz;
            worstSlope = fmax(worstSlope, fabs(c.t1[2] / c.t1[0] - dz));
            worstSlope = fmax(worstSlope, fabs(c.t1[1] / c.t1[0] - dy));
            worstCurv = fmax(worstCurv, fabs(c.longCurvature + d2z / (q * sqrt(q))));
        }
        /* central differences err by h^2/6 z''' ~ 1e-6 x 5e-3 x (2 pi / 20)^3 ~ 2e-10 in the
         * slope; the second difference's rounding, ~4e-16 x 1 / h^2, ~1e-9 in curvature */
        printf("  fade-in over %g m from s = %g m: slope vs central difference %.2e, curvature "
               "%.2e 1/m (peak curvature %.2e)\n",
               L, s0, worstSlope, worstCurv, A * pow(2 * M_PI / lam, 2));
        RT_CHECK(worstSlope < 1e-8);
        RT_CHECK(worstCurv < 1e-6);
    }
    def.fadeLength = -1.0;
    wrTrack *bad = NULL;
    RT_CHECK(wrTrackCreate(&def, &bad, err, sizeof err) == WR_EINVAL && bad == NULL);
    RT_CHECK(strstr(err, "wrTrackDef.fadeLength") != NULL);
    printf("  %s\n", err);
    def.fadeLength = 10.0;
    def.fadeStart = NAN;
    RT_CHECK(wrTrackCreate(&def, &bad, err, sizeof err) == WR_EINVAL && bad == NULL);
    RT_CHECK(strstr(err, "wrTrackDef.fadeStart") != NULL);
    wrTrackDestroy(full);
    wrTrackDestroy(faded);
    wrIrregularityDestroy(irr);
}

/* Lateral sine y = A sin(k s) on the left rail only: the left frame yaws,
 * t1 = (1, y', 0)/sqrt(1 + y'^2), t2 = (-y', 1, 0)/sqrt(...); the right rail stays ideal. */
static void test_frame_follows_lateral_sine(void) {
    char err[WR_ERR_MAX] = "";
    double A = 0.004, lam = 25.0, k = 2.0 * M_PI / lam;
    const double sign[4] = {1, 0, 0, 0};
    wrIrregularity *irr = sineIrregularity(A, lam, sign);
    RT_CHECK(irr != NULL);
    wrTrack *t = irr ? trackOn(irr) : NULL;
    if (!t) {
        wrIrregularityDestroy(irr);
        return;
    }
    for (int i = 0; i <= 40; i++) {
        double s = 1.7 + 0.61 * i;
        wrRailFrame L, R;
        RT_CHECK(wrTrackRailFrames(t, s, &L, &R, err, sizeof err) == WR_OK);
        double dy = A * k * cos(k * s), nl = sqrt(1.0 + dy * dy);
        RT_NEAR(L.p[1], 0.7175 + A * sin(k * s), 1e-9);
        RT_NEAR(L.t1[1], dy / nl, 1e-8);
        RT_NEAR(L.t2[0], -dy / nl, 1e-8);
        RT_NEAR(L.n[2], 1.0, 1e-15);
        RT_NEAR(R.t1[0], 1.0, 1e-15);
        RT_NEAR(R.t2[1], 1.0, 1e-15);
    }
    wrTrackDestroy(t);
    wrIrregularityDestroy(irr);
}

/* Cross-level sine z_L = +A sin, z_R = -A sin: both frames roll by
 * phi = atan(2 A sin(k s) / gauge) about x (the sleeper line), and pitch with +-z'. */
static void test_frame_follows_crosslevel(void) {
    char err[WR_ERR_MAX] = "";
    double A = 0.003, lam = 30.0, k = 2.0 * M_PI / lam;
    const double sign[4] = {0, 1, 0, -1};
    wrIrregularity *irr = sineIrregularity(A, lam, sign);
    RT_CHECK(irr != NULL);
    wrTrack *t = irr ? trackOn(irr) : NULL;
    if (!t) {
        wrIrregularityDestroy(irr);
        return;
    }
    for (int i = 0; i <= 20; i++) {
        double s = 2.2 + 1.3 * i;
        wrRailFrame L, R;
        RT_CHECK(wrTrackRailFrames(t, s, &L, &R, err, sizeof err) == WR_OK);
        double phi = atan2(2.0 * A * sin(k * s), 1.435);
        /* the sleeper line is exactly (0, cos phi, sin phi); t2 is it made orthogonal to
         * t1 (pitch z' <= A k = 6.3e-4): t2_z = sin phi (1 - z'^2) + ..., so its y, z
         * components and n's y component move by O(z'^2 sin phi) <= 2.4e-9 */
        RT_NEAR(L.t2[1], cos(phi), 3e-9);
        RT_NEAR(L.t2[2], sin(phi), 3e-9);
        RT_NEAR(R.t2[2], sin(phi), 3e-9);
        RT_NEAR(L.n[1], -sin(phi), 3e-9);
        checkOrthonormal(&L, 1e-14);
    }
    wrTrackDestroy(t);
    wrIrregularityDestroy(irr);
}

/* Bad inputs: a def not from the default function, gauge and inclination out of range,
 * a NaN distance, and a distance outside a measured (non-periodic) record. */
static void test_bad_inputs(void) {
    char err[WR_ERR_MAX] = "";
    wrTrack *t = NULL;
    wrTrackDef def;
    memset(&def, 0, sizeof def);
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_EINVAL && t == NULL);
    RT_CHECK(strstr(err, "wrTrackDef was not made by wrDefaultTrackDef()") != NULL);
    RT_CHECK(wrTrackCreate(NULL, &t, err, sizeof err) == WR_EINVAL && t == NULL);
    def = wrDefaultTrackDef();
    def.gaugeDepth = 0.05;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrTrackDef.gaugeDepth") != NULL);
    def = wrDefaultTrackDef();
    def.gauge = 2.0;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrTrackDef.gauge") != NULL);
    def = wrDefaultTrackDef();
    def.railInclination = -0.1;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_EINVAL &&
             strstr(err, "railInclination") != NULL);
    def = wrDefaultTrackDef();
    def.alignment = (wrAlignment)3;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_EINVAL &&
             strstr(err, "alignment") != NULL);

    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityLoad(RAILODE_TEST_DATA "/irr_good_m.txt", loadDef(), &irr, err,
                                sizeof err) == WR_OK);
    def = wrDefaultTrackDef();
    def.irregularity = irr;
    RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_OK);
    if (!t) {
        wrIrregularityDestroy(irr);
        return;
    }
    wrRailFrame L;
    RT_CHECK(wrTrackRailFrames(t, NAN, &L, NULL, err, sizeof err) == WR_EINVAL &&
             strstr(err, "is not a finite number"));
    RT_CHECK(wrTrackRailFrames(t, 3.0, &L, NULL, err, sizeof err) == WR_EINVAL &&
             strstr(err, "outside"));
    RT_CHECK(wrTrackRailFrames(t, 1.0, &L, NULL, err, sizeof err) == WR_OK);
    RT_NEAR(L.p[1], 0.7175 + 0.002, 1e-15); /* the file's yL at s = 1 m */
    wrTrackDestroy(t);
    wrIrregularityDestroy(irr);
}

/* 60E1 at 1:40: the gauge point found by wrTrackRailGaugeOffset maps, through the frame, to
 * exactly `depth` below the frame origin (p - 0.014 n, to the 1e-12 m of the bisection),
 * and the tilted rail's top touches the top-of-rail plane.  The offsets are printed; their
 * plausibility range (30..40 mm: half the 72 mm head width less the 1:20 side's slope; the
 * crown origin at most 0.2 mm below the tilted top: 300 mm (1 - cos(1/40)) = 0.094 mm) is
 * checked. */
static void test_gauge_offset_60e1(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *rail = NULL;
    if (wrProfileCreate60E1(&rail, err, sizeof err) != WR_OK) {
        fprintf(stderr, "  60E1: %s\n", err);
        RT_CHECK(!"60E1 profile");
        return;
    }
    wrTrack *t = trackOn(NULL); /* 1:40, gauge measured 14 mm below the top */
    double yO = 0, zO = 0;
    RT_CHECK(t && wrTrackRailGaugeOffset(t, rail, &yO, &zO, err, sizeof err) == WR_OK);
    printf("  60E1 1:40: profile origin %.4f mm field-side of the gauge point, %.4f mm below "
           "the top\n",
           1e3 * yO, 1e3 * zO);
    RT_CHECK(yO > 0.030 && yO < 0.040);
    RT_CHECK(zO >= 0.0 && zO < 2e-4);
    wrRailFrame F[2];
    RT_CHECK(t && wrTrackRailFrames(t, 5.0, &F[0], &F[1], err, sizeof err) == WR_OK);
    for (int k = 0; k < 2 && t; k++) {
        /* find the gauge-side profile point 14 mm below the top again, in world coordinates */
        double lo = -0.037, hi = 0.0, q[3];
        for (int it = 0; it < 200; it++) {
            double m = 0.5 * (lo + hi);
            wrRailFrameProfileToWorld(&F[k], yO, zO, m, wrProfileZ(rail, m), q);
            if (q[2] < -0.014)
                lo = m;
            else
                hi = m;
        }
        wrRailFrameProfileToWorld(&F[k], yO, zO, 0.5 * (lo + hi), wrProfileZ(rail, 0.5 * (lo + hi)),
                                  q);
        RT_NEAR(q[1], F[k].p[1], 1e-9);
        RT_NEAR(q[2], -0.014, 1e-9);
        /* the highest world point of the tilted rail is at z = 0 */
        double top = -1.0;
        for (double y = -0.03; y <= 0.03; y += 1e-5) {
            wrRailFrameProfileToWorld(&F[k], yO, zO, y, wrProfileZ(rail, y), q);
            top = fmax(top, q[2]);
        }
        RT_NEAR(top, 0.0, 1e-9); /* scan step 0.01 mm on a 300 mm crown: < 2e-10 m */
    }
    wrTrackDestroy(t);
    wrProfileDestroy(rail);
}

/* The offsets follow the track's own section (its railInclination and gaugeDepth, no copy
 * by the caller): on an untilted track the crown is the top (zOrigin = 0 to the golden
 * section's 1e-12 m) and the gauge point lies gaugeDepth below it on the untilted profile,
 * z(-yOrigin) = gaugeDepth to the bisection's 1e-9 m; for 10 and 20 mm alike.  Bad
 * arguments are WR_EINVAL naming the function. */
static void test_gauge_offset_follows_track(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *rail, *wheel;
    if (!railAndWheel(&rail, &wheel)) return;
    const double depth[2] = {0.010, 0.020};
    wrTrack *t = NULL;
    for (int k = 0; k < 2; k++) {
        wrTrackDef def = wrDefaultTrackDef();
        def.railInclination = 0.0;
        def.gaugeDepth = depth[k];
        t = NULL;
        RT_CHECK(wrTrackCreate(&def, &t, err, sizeof err) == WR_OK);
        double yO = NAN, zO = NAN;
        RT_CHECK(t && wrTrackRailGaugeOffset(t, rail, &yO, &zO, err, sizeof err) == WR_OK);
        RT_NEAR(zO, 0.0, 1e-12);
        RT_NEAR(wrProfileZ(rail, -yO), depth[k], 1e-9);
        wrTrackDestroy(t);
    }
    t = trackOn(NULL);
    double yO, zO;
    RT_CHECK(wrTrackRailGaugeOffset(NULL, rail, &yO, &zO, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrTrackRailGaugeOffset: track, rail") == err);
    RT_CHECK(wrTrackRailGaugeOffset(t, rail, NULL, &zO, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrTrackRailGaugeOffset") == err);
    RT_CHECK(wrTrackRailGaugeOffset(t, wheel, &yO, &zO, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrTrackRailGaugeOffset: profile 'S1002' is not a rail profile"));
    wrTrackDestroy(t);
    wrProfileDestroy(rail);
    wrProfileDestroy(wheel);
}

/* The two modules agree on the rail frame (wr_geometry.h uses the frames of this file):
 * points of 60E1 placed by wrRailFrameProfileToWorld (with wrTrackRailGaugeOffset) lie on the
 * rail height function of the contact search, wrWheelRailRailHeight, on both rails.
 * Tolerance 1e-8 m: the search resamples the inclined rail every 50 um with a cubic
 * spline (error ~ h^4 kappa^3 < 1e-9 m on R13) and finds its own gauge point numerically. */
static void test_frame_agrees_with_contact_search(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *rail, *wheel;
    if (!railAndWheel(&rail, &wheel)) return;
    wrGeometryDef g = wrDefaultGeometryDef();
    wrTrack *t = trackOn(NULL);
    double yO = 0.0, zO = 0.0;
    RT_CHECK(t && wrTrackRailGaugeOffset(t, rail, &yO, &zO, err, sizeof err) == WR_OK);
    wrRailFrame F[2];
    RT_CHECK(t && wrTrackRailFrames(t, 0.0, &F[0], &F[1], err, sizeof err) == WR_OK);
    double worst = 0.0;
    for (int k = 0; k < 2 && t; k++) {
        wrWheelRail *wr = NULL;
        RT_CHECK(wrWheelRailCreate(&g, t, wheel, rail, k == 0 ? WR_SIDE_LEFT : WR_SIDE_RIGHT, &wr,
                                   err, sizeof err) == WR_OK);
        if (!wr) {
            fprintf(stderr, "  %s\n", err);
            continue;
        }
        int checked = 0;
        for (double yp = -0.030; yp <= 0.030; yp += 5e-4) {
            double q[3];
            wrRailFrameProfileToWorld(&F[k], yO, zO, yp, wrProfileZ(rail, yp), q);
            wrRailHeight h = wrWheelRailRailHeight(wr, q[1] - F[k].p[1]);
            if (!h.inside) continue;
            double z = h.railZ;
            worst = fmax(worst, fabs(z - (q[2] - F[k].p[2])));
            checked++;
        }
        RT_CHECK(checked > 100);
        wrWheelRailDestroy(wr);
    }
    printf("  60E1 placed by the track frame vs the contact search's rail: worst %.2e m\n", worst);
    RT_NEAR(worst, 0.0, 1e-8);
    wrTrackDestroy(t);
    wrProfileDestroy(rail);
    wrProfileDestroy(wheel);
}

int main(int argc, char **argv) {
    RT_RUN(test_frame_agrees_with_contact_search);
    RT_RUN(test_gauge_offset_60e1);
    RT_RUN(test_gauge_offset_follows_track);
    RT_RUN(test_ideal_frames);
    RT_RUN(test_orthonormal_random_track);
    RT_RUN(test_frame_follows_vertical_sine);
    RT_RUN(test_frame_follows_lateral_sine);
    RT_RUN(test_frame_follows_crosslevel);
    RT_RUN(test_bad_inputs);
    RT_RUN(test_fade_in);
    return rtFinish();
}
