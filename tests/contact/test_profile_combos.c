/* test_profile_combos.c - every wheel and rail profile of tests/data and the analytic ones, in
 * every combination, at the inclinations 0, 1:20, 1:30, 1:35, 1:40 and 1:60 (issue 7): the
 * geometry functions and the equivalent conicity succeed, and every contact point lies on
 * the true surfaces.
 *
 * Wheels: the analytic S1002 and MBench_S1002_v3.prw.  Rails: the analytic 60E1,
 * uic60_true.prr, MBench_UIC60_v3.prr turned back by its own 1:40 (wrProfileFileDef.railCant,
 * the right use of that file) and the same file as read, canted twice (the case that used
 * to end on an interpolation spike: it must not, whatever the inclination).
 *
 * "On the true surface": the search works on the inclined rail resampled every
 * railSampleStep (geometry.c); its points must lie on the rail profile itself placed by
 * wrWheelRailRailPlacement.  A contact point (railY, railZ) is the wheel's point (wheelS) at
 * the zone's centroid; the true rail below it, Ztrue(railY), is found on the exact placed
 * profile (bisection in the profile coordinate u), and the vertical distance
 * d = railZ - Ztrue must lie in [gap - tol, max(minGap, 0) + contactBand + tol]: the
 * zone's gaps lie between its minimum and the band level.  tol = 0.1 um: the measured
 * worst is 3.3e-10 m (printed; the cubic or Steffen interpolation of the 50 um resampling,
 * largest on the steep flanks), so 0.1 um leaves a margin of 300 while staying 1/200 of
 * the 20 um band and 1/200000 of the 22 mm spike the old spline made.  The wheel point
 * lies on the wheel profile: its rolling radius is r0 + z_wheel(wheelS) (yaw 0), to
 * 1e-12 m.  No search warning is expected.  With the former natural cubic spline the
 * geometry functions of MBench_UIC60 as read fail at 1:35 and 1:40 (checked when this test
 * was written).  Runs in about 2 s (48 pairs x 81 shifts). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data_profile.h"
#include "rtest.h"
#include "wr_geometry.h"
#include "wr_profile.h"
#include "wr_track.h"

#define NY 81 /* shifts -10 .. 10 mm every 0.25 mm */
#define TOL_SURFACE 1e-7

static wrProfile *load(const char *name, double railCant) {
    wrProfileFileDef d = wrDefaultProfileFileDef();
    d.railCant = railCant;
    return loadDataProfile(name, &d);
}

/* The placed rail profile at u: y = y0 + side u cos a + w sin a, z = z0 + side u sin a - w cos a
 * (wrWheelRailRailPlacement). */
static void placed(const wrProfile *rail, double side, double y0, double z0, double a, double u,
                   double *Y, double *Z) {
    double w = wrProfileZ(rail, u);
    *Y = y0 + side * u * cos(a) + w * sin(a);
    *Z = z0 + side * u * sin(a) - w * cos(a);
}

/* Ztrue at railY: bisection in u around u0 (Y(u) is monotonic near a contact); NaN when the
 * bracket holds no crossing. */
static double trueRailZ(const wrProfile *rail, const wrWheelRail *wr, double side, double railY,
                        double u0) {
    double y0, z0, a, Y, Z;
    wrWheelRailRailPlacement(wr, &y0, &z0, &a);
    double ua = u0 - 5e-4, ub = u0 + 5e-4, Ya, Yb;
    placed(rail, side, y0, z0, a, ua, &Ya, &Z);
    placed(rail, side, y0, z0, a, ub, &Yb, &Z);
    if ((Ya - railY) * (Yb - railY) > 0) return NAN;
    for (int it = 0; it < 80; it++) {
        double um = 0.5 * (ua + ub);
        placed(rail, side, y0, z0, a, um, &Y, &Z);
        if ((Y - railY) * (Ya - railY) > 0) {
            ua = um;
            Ya = Y;
        } else
            ub = um;
    }
    placed(rail, side, y0, z0, a, 0.5 * (ua + ub), &Y, &Z);
    return Z;
}

typedef struct {
    const char *name;
    double conicity[6];
} pairResult;

static void test_every_pair_and_inclination(void) {
    wrProfile *wheels[2] = {NULL, NULL}, *rails[4] = {NULL, NULL, NULL, NULL};
    char err[WR_ERR_MAX];
    RT_CHECK(wrProfileCreateS1002(&wheels[0], err, sizeof err) == WR_OK);
    wheels[1] = load("MBench_S1002_v3.prw", 0.0);
    RT_CHECK(wrProfileCreate60E1(&rails[0], err, sizeof err) == WR_OK);
    rails[1] = load("uic60_true.prr", 0.0);
    rails[2] = load("MBench_UIC60_v3.prr", atan(1.0 / 40.0));
    rails[3] = load("MBench_UIC60_v3.prr", 0.0);
    const char *railName[4] = {"60E1", "uic60_true", "MBench_UIC60 railCant 1:40",
                               "MBench_UIC60 as read"};
    const double inclN[6] = {0, 20, 30, 35, 40, 60};
    for (int i = 0; i < 2; i++)
        if (!wheels[i]) return;
    for (int i = 0; i < 4; i++)
        if (!rails[i]) return;
    double y[NY], dr[NY];
    wrGeometryRow rows[NY];
    for (int k = 0; k < NY; k++)
        y[k] = (k - (NY - 1) / 2) * 2.5e-4;
    double worstAbove = 0.0, worstBelow = 0.0;
    const char *worstPair = "";
    long points = 0;
    printf("  equivalent conicity at 3 mm (incl 0, 1:20, 1:30, 1:35, 1:40, 1:60):\n");
    for (int iw = 0; iw < 2; iw++)
        for (int ir = 0; ir < 4; ir++) {
            char line[256];
            int len = snprintf(line, sizeof line, "    %-12s on %-27s",
                               iw ? "MBench_S1002" : "S1002", railName[ir]);
            for (int ii = 0; ii < 6; ii++) {
                wrTrackDef td = wrDefaultTrackDef();
                td.railInclination = inclN[ii] > 0 ? atan(1.0 / inclN[ii]) : 0.0;
                wrTrack *track = NULL;
                wrWheelset *ws = NULL;
                wrWheelRail *wrs[2] = {NULL, NULL};
                wrGeometryDef gd = wrDefaultGeometryDef();
                RT_CHECK(wrTrackCreate(&td, &track, err, sizeof err) == WR_OK);
                RT_CHECK(wrWheelsetCreate(&gd, track, wheels[iw], wheels[iw], rails[ir], rails[ir],
                                          &ws, err, sizeof err) == WR_OK);
                RT_CHECK(wrWheelRailCreate(&gd, track, wheels[iw], rails[ir], WR_SIDE_LEFT, &wrs[0],
                                           err, sizeof err) == WR_OK);
                RT_CHECK(wrWheelRailCreate(&gd, track, wheels[iw], rails[ir], WR_SIDE_RIGHT,
                                           &wrs[1], err, sizeof err) == WR_OK);
                if (!ws || !wrs[0] || !wrs[1]) {
                    wrWheelRailDestroy(wrs[0]);
                    wrWheelRailDestroy(wrs[1]);
                    wrWheelsetDestroy(ws);
                    wrTrackDestroy(track);
                    continue;
                }
                /* from the centre outward on each side, as conicity does */
                wrStatus st = wrWheelsetGeometryFunctions(ws, y + NY / 2, NY / 2 + 1, rows + NY / 2,
                                                          err, sizeof err);
                double yneg[NY / 2 + 1];
                wrGeometryRow rneg[NY / 2 + 1];
                for (int k = 0; k <= NY / 2; k++)
                    yneg[k] = -y[NY / 2 + k];
                if (st == WR_OK)
                    st = wrWheelsetGeometryFunctions(ws, yneg, NY / 2 + 1, rneg, err, sizeof err);
                if (st != WR_OK)
                    fprintf(stderr, "  %s on %s at 1:%g: %s\n", wrProfileGetName(wheels[iw]),
                            railName[ir], inclN[ii], err);
                RT_CHECK(st == WR_OK);
                double lambda = NAN;
                if (st == WR_OK) {
                    for (int k = 1; k <= NY / 2; k++)
                        rows[NY / 2 - k] = rneg[k];
                    for (int k = 0; k < NY; k++)
                        dr[k] = rows[k].dr;
                    st = wrEquivalentConicity(y, dr, NY, 0.003, gd.wheelRadius,
                                              wrWheelsetHalfTapingDistance(ws), &lambda, NULL, err,
                                              sizeof err);
                    if (st != WR_OK)
                        fprintf(stderr, "  conicity %s on %s at 1:%g: %s\n",
                                wrProfileGetName(wheels[iw]), railName[ir], inclN[ii], err);
                    RT_CHECK(st == WR_OK && lambda > 0.0);
                    /* every contact point of every row on the true surfaces */
                    for (int k = 0; k < NY; k++) {
                        wrWheelsetPose pose = {rows[k].y, rows[k].z, rows[k].roll, 0.0};
                        wrContactSet cs[2];
                        RT_CHECK(wrWheelsetContact(ws, &pose, &cs[0], &cs[1], err, sizeof err) ==
                                 WR_OK);
                        for (int s = 0; s < 2; s++) {
                            double side = s == 0 ? 1.0 : -1.0;
                            for (int j = 0; j < cs[s].n; j++) {
                                const wrContactPoint *c = &cs[s].pt[j];
                                double zt = trueRailZ(rails[ir], wrs[s], side, c->railY, c->railU);
                                double d = c->railZ - zt;
                                double hi = fmax(cs[s].minGap, 0.0) + gd.contactBand;
                                points++;
                                RT_CHECK(zt == zt);
                                if (!(d >= c->gap - TOL_SURFACE && d <= hi + TOL_SURFACE)) {
                                    RT_CHECK(d >= c->gap - TOL_SURFACE && d <= hi + TOL_SURFACE);
                                    fprintf(stderr,
                                            "  off the rail: %s on %s at 1:%g, y %.2f mm, side "
                                            "%+g: d %.3g m, gap %.3g m\n",
                                            wrProfileGetName(wheels[iw]), railName[ir], inclN[ii],
                                            rows[k].y * 1e3, side, d, c->gap);
                                }
                                if (c->gap - d > worstBelow) {
                                    worstBelow = c->gap - d;
                                    worstPair = railName[ir];
                                }
                                if (d - hi > worstAbove) worstAbove = d - hi;
                                RT_NEAR(c->rollingRadius,
                                        gd.wheelRadius + wrProfileZ(wheels[iw], c->wheelS), 1e-12);
                            }
                        }
                    }
                }
                len += snprintf(line + len, sizeof line - (size_t)len, " %7.4f", lambda);
                /* no warning expected from the searches */
                for (int w = 0; w < WR_WARN_COUNT; w++)
                    RT_CHECK(wrWheelsetWarningCount(ws, (wrWarning)w) == 0);
                wrWheelRailDestroy(wrs[0]);
                wrWheelRailDestroy(wrs[1]);
                wrWheelsetDestroy(ws);
                wrTrackDestroy(track);
            }
            printf("%s\n", line);
        }
    printf("  %ld contact points checked: worst below the zone's gap %.3g m (%s), worst above "
           "the band %.3g m (tol %.1g m)\n",
           points, worstBelow, worstPair, worstAbove, TOL_SURFACE);
    for (int i = 0; i < 2; i++)
        wrProfileDestroy(wheels[i]);
    for (int i = 0; i < 4; i++)
        wrProfileDestroy(rails[i]);
}

int main(int argc, char **argv) {
    RT_RUN(test_every_pair_and_inclination);
    return rtFinish();
}
