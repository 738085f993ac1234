/* test_fast_contact.c - the fast contact evaluation (wr_fast.h) against the full search
 * (wrWheelRailContact, the reference: a second implementation with the exact profiles and
 * golden-section refinement) over a sweep of poses (issue 7).
 *
 * Pairs: the analytic S1002 on the analytic 60E1, and MBench_S1002_v3.prw on
 * MBench_UIC60_v3.prr turned back by its own cant (wrProfileRailTilt of the file as read,
 * then loaded again with that railCant), both on a 1:40 track, left and right wheels.
 * Poses: wheelset shift -8 .. 8 mm every 0.1 mm, rolls 0 and +-4 mrad, yaws 0, +-2 and
 * +-10 mrad, and the wheel lowered from touching by 10, 50 and 150 um (about 10, 40 and
 * 200 kN on the tread).  At every pose:
 *   - the same status and the same zones (count, tread/flange: the flange zone found
 *     whenever the full search finds it, and no other);
 *   - normal forces by the same Hertz call on each point (wrHertzShapeAtContact,
 *     wrHertzAtPenetration, steel): each zone's force and the wheel's total within 1 % of
 *     the full search's total (the figure; the measured worst is printed: 4.6e-5 on
 *     S1002/60E1, 1.4e-5 on MBench, from the parabolic refinement of the minimum gap);
 *   - the worst differences of contact position (wheelS, railY), contact angle, rolling
 *     radius and penetration are printed; the position is checked within 1 um (a
 *     hundredth of the 0.1 mm search step; measured 1.4e-7 m on S1002/60E1, 4.8e-8 m on
 *     MBench: the centroid sums of the cells the fast path samples, fast.c 3c; its zone
 *     minimum within 5e-11 m);
 *   - no warning and no fallback.
 * Also: repeats are bit-identical (a pose evaluated again after others), the fallback
 * answers and is counted where no wheel point lies above the rail, a bad definition is
 * rejected with its message, and the cost of both on one time-loop trajectory (medians of
 * alternated batches) is printed with the ratio, never checked (a test does not pass or
 * fail on time; that the fast path is taken is the fallback count's check; the target is
 * 10; measured figures in fast.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "data_profile.h"
#include "rtest.h"
#include "wr_fast.h"
#include "wr_geometry.h"
#include "wr_hertz.h"
#include "wr_profile.h"
#include "wr_track.h"

#define TOL_FORCE 0.01    /* of the wheel's total normal force (issue 7) */
#define TOL_POSITION 1e-6 /* m, see above */

static int cmpDouble(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Normal force of a point by Hertz (steel on steel); 0 when not in overlap; -1 when the point
 * is not Hertzian (wheel + rail curvature <= 0: the chain cannot run there). */
static double pointForce(const wrContactPoint *p, double Estar) {
    if (p->penetration <= 0.0) return 0.0;
    wrHertzShape shape;
    if (wrHertzShapeAtContact(p, 0.0, Estar, &shape, NULL, 0) != WR_OK) return -1.0;
    wrHertzDampingDef d = wrDefaultHertzDampingDef();
    wrHertzContact c;
    if (wrHertzAtPenetration(&shape, p->penetration, 0.0, &d, &c, NULL, 0) != WR_OK) return -1.0;
    return c.N;
}

typedef struct {
    double force, position, angle, radius, penetration, minGap;
    long poses, flange, twoPoint, nonHertz, zoneMismatch, flangeMissed, statusMismatch;
    double usFast, usFull;
} sweepStats;

/* The median cost per evaluation of both on the same time-loop trajectory: the wheelset
 * hunting with 3 mm, 1 mrad roll and 2 mrad yaw at 1 Hz, sub-steps of 0.1 ms, the wheel
 * pressed 100 um below touching at the centre (about 100 kN); 41 batches of 300 calls of
 * each, alternated so that both see the same machine load. */
static void trajectoryCost(wrFastContact *fc, double yCentre, double *usFast, double *usFull) {
    enum { BATCHES = 41, CALLS = 300 };
    wrWheelRail *wr = wrFastContactWheelRail(fc);
    wrGeometryDef g = wrDefaultGeometryDef();
    wrWheelPose p0 = {yCentre, g.wheelRadius, 0.0, 0.0};
    wrContactSet s;
    *usFast = *usFull = NAN;
    if (wrWheelRailContact(wr, &p0, &s, NULL, 0) != WR_OK) return;
    p0.z -= s.minGap + 1e-4;
    double tf[BATCHES], tr[BATCHES];
    long step = 0, bad = 0, fb = wrFastContactFallbackCount(fc);
    for (int b = 0; b < BATCHES; b++) {
        for (int m = 0; m < 2; m++) {
            double t0 = now();
            for (int i = 0; i < CALLS; i++) {
                double w = 2.0 * M_PI * 1e-4 * (double)(step + i);
                wrWheelPose p = p0;
                p.y += 0.003 * sin(w);
                p.roll = 1e-3 * sin(w);
                p.yaw = 0.002 * cos(w);
                wrStatus st = m == 0 ? wrFastContactEvaluate(fc, &p, &s, NULL, 0)
                                     : wrWheelRailContact(wr, &p, &s, NULL, 0);
                bad += st != WR_OK;
            }
            (m == 0 ? tf : tr)[b] = 1e6 * (now() - t0) / CALLS;
        }
        step += CALLS;
    }
    RT_CHECK(bad == 0);
    RT_CHECK(wrFastContactFallbackCount(fc) == fb);
    qsort(tf, BATCHES, sizeof tf[0], cmpDouble);
    qsort(tr, BATCHES, sizeof tr[0], cmpDouble);
    *usFast = tf[BATCHES / 2];
    *usFull = tr[BATCHES / 2];
}

static void sweepPair(const char *name, const wrProfile *wheel, const wrProfile *rail) {
    char err[WR_ERR_MAX] = "";
    wrTrackDef td = wrDefaultTrackDef(); /* 1:40 */
    wrTrack *track = NULL;
    RT_CHECK(wrTrackCreate(&td, &track, err, sizeof err) == WR_OK);
    wrGeometryDef g = wrDefaultGeometryDef();
    wrFastContactDef fd = wrDefaultFastContactDef();
    double Estar;
    RT_CHECK(wrHertzModulus(210e9, 0.28, 210e9, 0.28, &Estar, NULL, 0) == WR_OK);
    double e0 = 0.5 * g.flangeBackSpacing + g.tapingOffset;
    static const double rolls[] = {-0.004, 0.0, 0.004};
    static const double yaws[] = {-0.01, -0.002, 0.0, 0.002, 0.01};
    static const double lower[] = {1e-5, 5e-5, 1.5e-4};
    enum { NSHIFT = 161 };
    for (int side = WR_SIDE_LEFT; side >= WR_SIDE_RIGHT; side -= 2) {
        wrFastContact *fc = NULL;
        wrStatus st =
            wrFastContactCreate(&fd, &g, track, wheel, rail, (wrSide)side, &fc, err, sizeof err);
        if (st != WR_OK) fprintf(stderr, "create: %s\n", err);
        RT_CHECK(st == WR_OK);
        if (st != WR_OK) continue;
        wrWheelRail *wr = wrFastContactWheelRail(fc);
        sweepStats S;
        memset(&S, 0, sizeof S);
        for (size_t ir = 0; ir < 3; ir++)
            for (size_t iy = 0; iy < 5; iy++) {
                for (int is = 0; is < NSHIFT; is++) {
                    double d = -8e-3 + 1e-4 * is;
                    wrWheelPose pose = {side * (e0 - 0.5 * td.gauge) + d, g.wheelRadius, rolls[ir],
                                        yaws[iy]};
                    wrContactSet ref, fast;
                    RT_CHECK(wrWheelRailContact(wr, &pose, &ref, err, sizeof err) == WR_OK);
                    double z0 = pose.z - ref.minGap;
                    for (size_t il = 0; il < 3; il++) {
                        pose.z = z0 - lower[il];
                        wrStatus sr = wrWheelRailContact(wr, &pose, &ref, err, sizeof err);
                        wrStatus sf = wrFastContactEvaluate(fc, &pose, &fast, err, sizeof err);
                        S.poses++;
                        if (sr != sf) {
                            S.statusMismatch++;
                            continue;
                        }
                        if (sr != WR_OK) continue;
                        S.minGap = fmax(S.minGap, fabs(fast.minGap - ref.minGap));
                        int flR = 0, flF = 0;
                        for (int k = 0; k < ref.n; k++)
                            flR |= ref.pt[k].contactAngle >= g.flangeAngle;
                        for (int k = 0; k < fast.n; k++)
                            flF |= fast.pt[k].contactAngle >= g.flangeAngle;
                        S.flange += flR;
                        S.twoPoint += ref.n >= 2;
                        if (flR && !flF) S.flangeMissed++;
                        if (ref.n != fast.n || flR != flF) {
                            S.zoneMismatch++;
                            continue;
                        }
                        double NR = 0, NF = 0, nR[WR_MAX_CONTACTS], nF[WR_MAX_CONTACTS];
                        int hertzian = 1;
                        for (int k = 0; k < ref.n; k++) {
                            const wrContactPoint *a = &ref.pt[k], *b = &fast.pt[k];
                            S.position = fmax(S.position, fabs(a->wheelS - b->wheelS));
                            S.position = fmax(S.position, fabs(a->railY - b->railY));
                            S.angle = fmax(S.angle, fabs(a->contactAngle - b->contactAngle));
                            S.radius = fmax(S.radius, fabs(a->rollingRadius - b->rollingRadius));
                            S.penetration =
                                fmax(S.penetration, fabs(a->penetration - b->penetration));
                            nR[k] = pointForce(a, Estar);
                            nF[k] = pointForce(b, Estar);
                            if (nR[k] < 0 || nF[k] < 0) {
                                hertzian = 0;
                                if ((nR[k] < 0) != (nF[k] < 0)) S.zoneMismatch++;
                                continue;
                            }
                            NR += nR[k];
                            NF += nF[k];
                        }
                        if (!hertzian) {
                            S.nonHertz++;
                            continue;
                        }
                        if (NR <= 0) continue;
                        for (int k = 0; k < ref.n; k++)
                            S.force = fmax(S.force, fabs(nF[k] - nR[k]) / NR);
                        S.force = fmax(S.force, fabs(NF - NR) / NR);
                    }
                }
            }
        trajectoryCost(fc, side * (e0 - 0.5 * td.gauge), &S.usFast, &S.usFull);
        printf("  %s, %s wheel: %ld poses (%ld with flange contact, %ld with two points, %ld "
               "with a non-Hertzian point)\n"
               "    worst: force %.2e of the wheel's, position %.2e m, contact angle %.2e rad, "
               "rolling radius %.2e m, penetration %.2e m, min gap %.2e m\n"
               "    zone mismatches %ld, flange missed %ld, status mismatches %ld, fallbacks "
               "%ld; rail table error %.1e m\n"
               "    cost per evaluation on a time-loop trajectory (median of 41 batches): fast "
               "%.2f us, full %.2f us, ratio %.1f\n",
               name, side > 0 ? "left" : "right", S.poses, S.flange, S.twoPoint, S.nonHertz,
               S.force, S.position, S.angle, S.radius, S.penetration, S.minGap, S.zoneMismatch,
               S.flangeMissed, S.statusMismatch, wrFastContactFallbackCount(fc),
               wrFastContactRailTableError(fc), S.usFast, S.usFull, S.usFull / S.usFast);
        RT_CHECK(S.flange > 0); /* the sweep reaches the flange */
        RT_CHECK(S.statusMismatch == 0);
        RT_CHECK(S.zoneMismatch == 0);
        RT_CHECK(S.flangeMissed == 0);
        RT_CHECK(S.force <= TOL_FORCE);
        RT_CHECK(S.position <= TOL_POSITION);
        RT_CHECK(wrFastContactFallbackCount(fc) == 0);
        for (int w = 0; w < WR_WARN_COUNT; w++)
            RT_CHECK(wrFastContactWarningCount(fc, (wrWarning)w) == 0);
        wrFastContactDestroy(fc);
    }
    wrTrackDestroy(track);
}

static void test_sweep_s1002_60e1(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *w = NULL, *r = NULL;
    RT_CHECK(wrProfileCreateS1002(&w, err, sizeof err) == WR_OK);
    RT_CHECK(wrProfileCreate60E1(&r, err, sizeof err) == WR_OK);
    if (w && r) sweepPair("S1002 / 60E1 1:40", w, r);
    wrProfileDestroy(w);
    wrProfileDestroy(r);
}

static void test_sweep_mbench(void) {
    wrProfileFileDef d = wrDefaultProfileFileDef();
    wrProfile *w = loadDataProfile("MBench_S1002_v3.prw", &d);
    wrProfile *asRead = loadDataProfile("MBench_UIC60_v3.prr", &d);
    if (!w || !asRead) {
        wrProfileDestroy(w);
        wrProfileDestroy(asRead);
        return;
    }
    /* its own cant, detected (wr_profile.h: a canted file is turned back by railCant) */
    d.railCant = wrProfileRailTilt(asRead);
    printf("  MBench_UIC60_v3.prr: detected cant %.5f rad (1:40 = %.5f)\n", d.railCant,
           atan(1.0 / 40.0));
    RT_CHECK(fabs(d.railCant - atan(1.0 / 40.0)) < 2e-3);
    wrProfile *r = loadDataProfile("MBench_UIC60_v3.prr", &d);
    if (r) sweepPair("MBench_S1002 / MBench_UIC60 1:40", w, r);
    wrProfileDestroy(w);
    wrProfileDestroy(asRead);
    wrProfileDestroy(r);
}

/* Repeats are bit-identical, whatever was evaluated in between. */
static void test_repeat_bit_identical(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *w = NULL, *r = NULL;
    wrTrackDef td = wrDefaultTrackDef();
    wrTrack *track = NULL;
    RT_CHECK(wrProfileCreateS1002(&w, err, sizeof err) == WR_OK);
    RT_CHECK(wrProfileCreate60E1(&r, err, sizeof err) == WR_OK);
    RT_CHECK(wrTrackCreate(&td, &track, err, sizeof err) == WR_OK);
    wrGeometryDef g = wrDefaultGeometryDef();
    wrFastContactDef fd = wrDefaultFastContactDef();
    wrFastContact *fc = NULL;
    RT_CHECK(wrFastContactCreate(&fd, &g, track, w, r, WR_SIDE_LEFT, &fc, err, sizeof err) ==
             WR_OK);
    if (!fc) return;
    wrWheelPose a = {0.0325 + 0.0065, 0.4599, 0.001, 0.003}, b = {0.0325 - 0.004, 0.4598, 0, 0};
    wrContactSet s1, s2, s3;
    memset(&s1, 0, sizeof s1);
    memset(&s2, 0, sizeof s2);
    memset(&s3, 0, sizeof s3);
    RT_CHECK(wrFastContactEvaluate(fc, &a, &s1, err, sizeof err) == WR_OK);
    RT_CHECK(wrFastContactEvaluate(fc, &b, &s2, err, sizeof err) == WR_OK);
    RT_CHECK(wrFastContactEvaluate(fc, &a, &s3, err, sizeof err) == WR_OK);
    RT_CHECK(memcmp(&s1, &s3, sizeof s1) == 0);
    printf("  repeat: hash %016llx = %016llx (%d points)\n", rtHash(RT_HASH_START, &s1, sizeof s1),
           rtHash(RT_HASH_START, &s3, sizeof s3), s1.n);
    /* the fallback: no wheel point above the rail -> the full search's WR_ENOCONTACT */
    wrWheelPose away = {0.19, 0.46, 0, 0};
    long before = wrFastContactFallbackCount(fc);
    wrStatus st = wrFastContactEvaluate(fc, &away, &s2, err, sizeof err);
    printf("  far pose: %s \"%s\", fallbacks %ld -> %ld\n", wrStatusName(st), err, before,
           wrFastContactFallbackCount(fc));
    RT_CHECK(st == WR_ENOCONTACT);
    RT_CHECK(wrFastContactFallbackCount(fc) == before + 1);
    /* a bad pose: the full search's message */
    wrWheelPose bad = {0.03, 0.46, 0.2, 0};
    RT_CHECK(wrFastContactEvaluate(fc, &bad, &s2, err, sizeof err) == WR_EINVAL);
    RT_CHECK(strstr(err, "wrWheelPose.roll = 0.2 is out of range") != NULL);
    wrFastContactDestroy(fc);
    wrTrackDestroy(track);
    wrProfileDestroy(w);
    wrProfileDestroy(r);
}

/* The read-only tables are shared between objects that made the same (fast.c): objects of
 * the same wheel on the same rail, one of a second profile object of the same shape (the
 * sharing is by content), and a right wheel (its own rail tables) give the same bits as an
 * object made alone, in any order of creation and destruction (a table freed while shared
 * would be read after its free: the sanitizer build catches that, and the bits change). */
static void test_shared_tables(void) {
    char err[WR_ERR_MAX] = "";
    wrProfile *w = NULL, *w2 = NULL, *r = NULL;
    wrTrackDef td = wrDefaultTrackDef();
    wrTrack *track = NULL;
    RT_CHECK(wrProfileCreateS1002(&w, err, sizeof err) == WR_OK);
    RT_CHECK(wrProfileCreateS1002(&w2, err, sizeof err) == WR_OK);
    RT_CHECK(wrProfileCreate60E1(&r, err, sizeof err) == WR_OK);
    RT_CHECK(wrTrackCreate(&td, &track, err, sizeof err) == WR_OK);
    wrGeometryDef g = wrDefaultGeometryDef();
    wrFastContactDef fd = wrDefaultFastContactDef();
    const wrWheelPose pl = {0.0325 + 0.003, 0.4599, 0.001, 0.002};
    const wrWheelPose pr = {0.0325 - 0.003, 0.4599, -0.001, 0.002};
    /* the references: each made alone, evaluated, destroyed */
    wrContactSet ref[2];
    for (int side = 0; side < 2; side++) {
        wrFastContact *fc = NULL;
        memset(&ref[side], 0, sizeof ref[side]);
        RT_CHECK(wrFastContactCreate(&fd, &g, track, w, r, side ? WR_SIDE_RIGHT : WR_SIDE_LEFT, &fc,
                                     err, sizeof err) == WR_OK);
        if (!fc) return;
        RT_CHECK(wrFastContactEvaluate(fc, side ? &pr : &pl, &ref[side], err, sizeof err) == WR_OK);
        wrFastContactDestroy(fc);
    }
    wrFastContact *fc[4] = {NULL, NULL, NULL, NULL};
    const wrProfile *wheel[4] = {w, w, w2, w};
    const wrSide side[4] = {WR_SIDE_LEFT, WR_SIDE_LEFT, WR_SIDE_LEFT, WR_SIDE_RIGHT};
    for (int q = 0; q < 4; q++)
        RT_CHECK(wrFastContactCreate(&fd, &g, track, wheel[q], r, side[q], &fc[q], err,
                                     sizeof err) == WR_OK);
    int same = 0;
    const int order[4] = {1, 0, 3, 2}; /* destroyed in this order, the others evaluated */
    for (int k = 0; k < 4; k++) {
        for (int q = 0; q < 4; q++) {
            if (!fc[q]) continue;
            wrContactSet s;
            memset(&s, 0, sizeof s);
            int right = side[q] == WR_SIDE_RIGHT;
            RT_CHECK(wrFastContactEvaluate(fc[q], right ? &pr : &pl, &s, err, sizeof err) == WR_OK);
            int eq = memcmp(&s, &ref[right], sizeof s) == 0;
            RT_CHECK(eq);
            same += eq;
        }
        wrFastContactDestroy(fc[order[k]]);
        fc[order[k]] = NULL;
    }
    printf("  shared tables: %d of 10 evaluations bit-identical to the objects made alone "
           "(%d and %d points)\n",
           same, ref[0].n, ref[1].n);
    RT_CHECK(same == 10);
    wrTrackDestroy(track);
    wrProfileDestroy(w);
    wrProfileDestroy(w2);
    wrProfileDestroy(r);
}

static void test_def_errors(void) {
    char err[WR_ERR_MAX] = "";
    wrFastContactDef d = wrDefaultFastContactDef();
    RT_CHECK(wrFastContactDefValidate(&d, err, sizeof err) == WR_OK);
    d.railTableStep = 1e-3;
    RT_CHECK(wrFastContactDefValidate(&d, err, sizeof err) == WR_EINVAL);
    printf("  %s\n", err);
    RT_CHECK(strcmp(err, "wrFastContactDef.railTableStep = 0.001 is out of range, expected "
                         "[1e-06, 0.0001]") == 0);
    wrFastContactDef raw;
    memset(&raw, 0, sizeof raw);
    RT_CHECK(wrFastContactDefValidate(&raw, err, sizeof err) == WR_EINVAL);
    RT_CHECK(strstr(err, "wrDefaultFastContactDef") != NULL);
    wrFastContact *fc = (wrFastContact *)&raw;
    RT_CHECK(wrFastContactCreate(&raw, NULL, NULL, NULL, NULL, WR_SIDE_LEFT, &fc, err,
                                 sizeof err) == WR_EINVAL);
    RT_CHECK(fc == NULL);
    wrFastContactDestroy(NULL);
}

int main(int argc, char **argv) {
    RT_RUN(test_def_errors);
    RT_RUN(test_repeat_bit_identical);
    RT_RUN(test_shared_tables);
    RT_RUN(test_sweep_s1002_60e1);
    RT_RUN(test_sweep_mbench);
    return rtFinish();
}
