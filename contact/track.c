/* track.c - track geometry: the design alignment (straight for now) plus the irregularity,
 * giving each rail's origin and orthonormal frame at a distance along the track.
 *
 * Construction of the frames (wr_track.h, wrRailFrame):
 *   p(s)  = origin + (s, +-gauge/2 + y(s), z(s))           rail origin with irregularity
 *   t1    = (1, y', z') / |(1, y', z')|                     tangent of the rail's line
 *   d     = p_L - p_R                                       sleeper line (carries the roll
 *                                                           that cross-level gives)
 *   t2    = (d - (d.t1) t1) / |...|,   n = t1 x t2           Gram-Schmidt, right-handed
 * so the small rotations that the irregularity slopes give (yaw y', pitch z', roll
 * (z_L - z_R)/gauge) are exact rather than linearised.  The rail inclination rotates
 * (t2, n) about t1 into the rail section axes (t2r, nr). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wr_internal.h"
#include "wr_profile.h"
#include "wr_track.h"

#define WR_TRACK_DEF_MAGIC 0x54524b31 /* "TRK1" */
/* Sampling step of wrTrackRailGaugeOffset, m (the default wrGeometryDef.railSampleStep). */
#define WR_GAUGE_OFFSET_STEP 5e-5

struct wrTrack {
    wrTrackDef def;
    double cosI, sinI; /* of the rail inclination */
};

wrTrackDef wrDefaultTrackDef(void) {
    wrTrackDef d;
    memset(&d, 0, sizeof d);
    d.alignment = WR_ALIGNMENT_STRAIGHT;
    d.gauge = 1.435;                      /* standard gauge */
    d.railInclination = atan(1.0 / 40.0); /* 1:40 (wheel_rail.md, European track) */
    d.gaugeDepth = 0.014;                 /* EN 13848-1 */
    d.irregularity = NULL;
    d.cookie = WR_TRACK_DEF_MAGIC;
    return d;
}

wrStatus wrTrackCreate(const wrTrackDef *def, wrTrack **out, char *err, size_t errSize) {
    if (!out) {
        wr_set_error(err, errSize, "wrTrackCreate: out is NULL");
        return WR_EINVAL;
    }
    *out = NULL;
    if (!wr_check_cookie(def ? &def->cookie : NULL, WR_TRACK_DEF_MAGIC, "wrTrackDef",
                         "wrDefaultTrackDef", err, errSize))
        return WR_EINVAL;
    if (def->alignment != WR_ALIGNMENT_STRAIGHT) {
        wr_set_error(err, errSize,
                     "wrTrackDef.alignment = %d, expected WR_ALIGNMENT_STRAIGHT (0), the only one",
                     (int)def->alignment);
        return WR_EINVAL;
    }
    const char *originName[3] = {"wrTrackDef.origin[0]", "wrTrackDef.origin[1]",
                                 "wrTrackDef.origin[2]"};
    for (int i = 0; i < 3; i++)
        if (!wr_check_range(originName[i], def->origin[i], -INFINITY, WR_OPEN, INFINITY, WR_OPEN,
                            err, errSize))
            return WR_EINVAL;
    if (!wr_check_range("wrTrackDef.gauge", def->gauge, 1.0, WR_CLOSED, 1.7, WR_CLOSED, err,
                        errSize) ||
        !wr_check_range("wrTrackDef.railInclination", def->railInclination, 0.0, WR_CLOSED, 0.1,
                        WR_CLOSED, err, errSize) ||
        !wr_check_range("wrTrackDef.gaugeDepth", def->gaugeDepth, 0.005, WR_CLOSED, 0.03, WR_CLOSED,
                        err, errSize) ||
        !wr_check_range("wrTrackDef.fadeStart", def->fadeStart, -INFINITY, WR_OPEN, INFINITY,
                        WR_OPEN, err, errSize) ||
        !wr_check_range("wrTrackDef.fadeLength", def->fadeLength, 0.0, WR_CLOSED, 1e6, WR_CLOSED,
                        err, errSize))
        return WR_EINVAL;
    wrTrack *t = calloc(1, sizeof *t);
    if (!t) {
        wr_set_error(err, errSize, "wrTrackCreate: out of memory");
        return WR_ENOMEM;
    }
    t->def = *def;
    t->cosI = cos(def->railInclination);
    t->sinI = sin(def->railInclination);
    *out = t;
    return WR_OK;
}

void wrTrackDestroy(wrTrack *track) { free(track); }

double wrTrackGauge(const wrTrack *track) { return track->def.gauge; }
double wrTrackRailInclination(const wrTrack *track) { return track->def.railInclination; }
double wrTrackGaugeDepth(const wrTrack *track) { return track->def.gaugeDepth; }

static double dot3(const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Fills one rail's frame from its origin, slopes and the sleeper direction d (unit). */
static void buildFrame(const wrTrack *t, wrSide side, double s, const double p[3], double dy,
                       double dz, double d2z, const double d[3], wrRailFrame *f) {
    double inclination = side * t->def.railInclination, sinI = side * t->sinI;
    f->s = s;
    memcpy(f->p, p, sizeof f->p);
    double tl = sqrt(1.0 + dy * dy + dz * dz), q = 1.0 + dz * dz;
    f->longCurvature = -d2z / (q * sqrt(q));
    f->t1[0] = 1.0 / tl;
    f->t1[1] = dy / tl;
    f->t1[2] = dz / tl;
    double dt = dot3(d, f->t1);
    double v[3] = {d[0] - dt * f->t1[0], d[1] - dt * f->t1[1], d[2] - dt * f->t1[2]};
    double vl = sqrt(dot3(v, v));
    for (int i = 0; i < 3; i++)
        f->t2[i] = v[i] / vl;
    cross3(f->t1, f->t2, f->n);
    /* rotation about t1 by `inclination`: t2r = c t2 + s n, nr = -s t2 + c n */
    double c = t->cosI;
    for (int i = 0; i < 3; i++) {
        f->t2r[i] = c * f->t2[i] + sinI * f->n[i];
        f->nr[i] = -sinI * f->t2[i] + c * f->n[i];
    }
    f->inclination = inclination;
    f->side = side;
    f->lateral0 = side * 0.5 * t->def.gauge;
}

/* The fade-in (wr_track.h, wrTrackDef.fadeStart/fadeLength) applied to the irregularity at s:
 * c -> w c, c' -> w' c + w c', c'' -> w'' c + 2 w' c' + w c'' for each rail's y and z. */
static void fade(const wrTrackDef *d, double s, wrRailIrregularity *ir) {
    double L = d->fadeLength, u = (s - d->fadeStart) / L;
    if (u >= 1.0) return;
    double w = 0.0, w1 = 0.0, w2 = 0.0;
    if (u > 0.0) {
        double u2 = u * u;
        w = u2 * u * (10.0 - 15.0 * u + 6.0 * u2);
        w1 = 30.0 * u2 * (1.0 - u) * (1.0 - u) / L;
        w2 = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (L * L);
    }
    double *c[4] = {&ir->yL, &ir->zL, &ir->yR, &ir->zR};
    double *c1[4] = {&ir->dyL, &ir->dzL, &ir->dyR, &ir->dzR};
    double *c2[4] = {&ir->d2yL, &ir->d2zL, &ir->d2yR, &ir->d2zR};
    for (int i = 0; i < 4; i++) {
        double v = *c[i], v1 = *c1[i], v2 = *c2[i];
        *c2[i] = w2 * v + 2.0 * w1 * v1 + w * v2;
        *c1[i] = w1 * v + w * v1;
        *c[i] = w * v;
    }
}

wrStatus wrTrackIrregularityAt(const wrTrack *track, double s, wrRailIrregularity *out, char *err,
                               size_t errSize) {
    if (!track || !out) {
        wr_set_error(err, errSize, "wrTrackIrregularityAt: track and out must not be NULL");
        return WR_EINVAL;
    }
    memset(out, 0, sizeof *out);
    if (!track->def.irregularity) return WR_OK;
    wrStatus st = wrIrregularityEval(track->def.irregularity, s, out, err, errSize);
    if (st != WR_OK) return st;
    if (track->def.fadeLength > 0.0) fade(&track->def, s, out);
    return WR_OK;
}

wrStatus wrTrackRailFrames(const wrTrack *track, double s, wrRailFrame *left, wrRailFrame *right,
                           char *err, size_t errSize) {
    if (!track) {
        wr_set_error(err, errSize, "wrTrackRailFrames: track must not be NULL");
        return WR_EINVAL;
    }
    if (!wr_check_range("wrTrackRailFrames: s", s, -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize))
        return WR_EINVAL;
    wrRailIrregularity ir;
    wrStatus st = wrTrackIrregularityAt(track, s, &ir, err, errSize);
    if (st != WR_OK) return st;
    const double *o = track->def.origin;
    double hg = 0.5 * track->def.gauge;
    double pL[3] = {o[0] + s, o[1] + hg + ir.yL, o[2] + ir.zL};
    double pR[3] = {o[0] + s, o[1] - hg + ir.yR, o[2] + ir.zR};
    double d[3] = {pL[0] - pR[0], pL[1] - pR[1], pL[2] - pR[2]};
    double dl = sqrt(dot3(d, d));
    if (!(d[1] > 0.5 * track->def.gauge) || !isfinite(dl)) {
        wr_set_error(err, errSize,
                     "wrTrackRailFrames: at s = %.6g m the rails are %.6g m apart laterally "
                     "(irregularity yL = %g, yR = %g m is not small against the gauge)",
                     s, d[1], ir.yL, ir.yR);
        return WR_EINVAL;
    }
    for (int i = 0; i < 3; i++)
        d[i] /= dl;
    if (left) buildFrame(track, WR_SIDE_LEFT, s, pL, ir.dyL, ir.dzL, ir.d2zL, d, left);
    if (right) buildFrame(track, WR_SIDE_RIGHT, s, pR, ir.dyR, ir.dzR, ir.d2zR, d, right);
    return WR_OK;
}

void wrRailFrameSectionToWorld(const wrRailFrame *f, double trackY, double trackZ, double out[3]) {
    double u = trackY - f->lateral0;
    for (int i = 0; i < 3; i++)
        out[i] = f->p[i] + u * f->t2[i] + trackZ * f->n[i];
}

void wrRailFrameProfileToWorld(const wrRailFrame *f, double yOrigin, double zOrigin, double yp,
                               double zp, double out[3]) {
    for (int i = 0; i < 3; i++) {
        double o = f->p[i] + f->side * yOrigin * f->t2[i] - zOrigin * f->n[i];
        out[i] = o + f->side * yp * f->t2r[i] - zp * f->nr[i];
    }
}

/* ---------------------------------------------------------------------------------- */
/* The tilted rail's section: top and gauge point (one computation for the library)     */
/* ---------------------------------------------------------------------------------- */

#define GOLDEN_ITERS 48
#define INVPHI 0.6180339887498949

/* Inclined rail point of profile coordinate u: sigma the side, beta the signed inclination. */
static void railMap(const wrProfile *rail, double sigma, double beta, double u, double *Y,
                    double *Z) {
    double w = wrProfileZ(rail, u);
    double up = sigma * u, wp = -w;
    *Y = up * cos(beta) - wp * sin(beta);
    *Z = up * sin(beta) + wp * cos(beta);
}

void wr_rail_section_free(wrRailSection *sec) {
    if (!sec) return;
    free(sec->u);
    free(sec->y);
    free(sec->z);
    sec->u = sec->y = sec->z = NULL;
}

wrStatus wr_rail_section(const char *fn, const wrProfile *rail, wrSide side, double inclination,
                         double step, double gaugeDepth, wrRailSection *sec, char *err,
                         size_t errSize) {
    memset(sec, 0, sizeof *sec);
    double sigma = side, beta = sigma * inclination;
    /* sample the inclined rail, ascending in Y */
    double u0, u1;
    wrProfileGetRange(rail, &u0, &u1);
    size_t n = (size_t)ceil((u1 - u0) / step) + 1;
    if (!(u1 > u0) || n < 8) {
        wr_set_error(err, errSize,
                     "%s: the rail profile '%s' spans only %g m (at least 8 samples of %g m are "
                     "needed)",
                     fn, wrProfileGetName(rail), u1 - u0, step);
        return WR_EINVAL;
    }
    double *us = malloc(n * sizeof *us), *ry = malloc(n * sizeof *ry), *rz = malloc(n * sizeof *rz);
    if (!us || !ry || !rz) {
        free(us);
        free(ry);
        free(rz);
        wr_set_error(err, errSize, "%s: out of memory", fn);
        return WR_ENOMEM;
    }
    sec->n = n;
    sec->u = us;
    sec->y = ry;
    sec->z = rz;
    /* the same u samples on both sides, so that the right rail is the left one's exact
       mirror; the right rail's u runs toward -Y, hence its samples are stored reversed */
    for (size_t k = 0; k < n; k++) {
        size_t j = side > 0 ? k : n - 1 - k;
        double u = k == n - 1 ? u1 : u0 + (double)k * step;
        us[j] = u;
        railMap(rail, sigma, beta, u, &ry[j], &rz[j]);
    }
    /* the top, refined by golden section on the exact inclined profile */
    size_t top = 0;
    for (size_t k = 1; k < n; k++)
        if (rz[k] > rz[top]) top = k;
    double a = us[top > 0 ? top - 1 : top], b = us[top + 1 < n ? top + 1 : top];
    if (a > b) {
        double t = a;
        a = b;
        b = t;
    }
    for (int it = 0; it < GOLDEN_ITERS; it++) {
        double c = b - INVPHI * (b - a), d = a + INVPHI * (b - a), Y, Zc, Zd;
        railMap(rail, sigma, beta, c, &Y, &Zc);
        railMap(rail, sigma, beta, d, &Y, &Zd);
        if (Zc > Zd)
            b = d;
        else
            a = c;
    }
    railMap(rail, sigma, beta, 0.5 * (a + b), &sec->yTop, &sec->zTop);
    /* the longest run with strictly increasing Y through the top (steep ends may fold) */
    size_t lo = top, hi = top;
    while (lo > 0 && ry[lo - 1] < ry[lo])
        lo--;
    while (hi + 1 < n && ry[hi + 1] > ry[hi])
        hi++;
    sec->top = top;
    sec->lo = lo;
    sec->hi = hi;
    /* gauge point: from the top toward the track centre (-Y on the left rail, +Y on the
       right) to the first crossing of the depth gaugeDepth */
    double zg = sec->zTop - gaugeDepth;
    long kg = -1;
    if (side > 0) {
        for (size_t k = top; k > lo; k--)
            if (rz[k - 1] <= zg) {
                kg = (long)k - 1;
                break;
            }
    } else {
        for (size_t k = top; k < hi; k++)
            if (rz[k + 1] <= zg) {
                kg = (long)k + 1;
                break;
            }
    }
    if (kg < 0) {
        wr_set_error(err, errSize,
                     "%s: the rail profile '%s' does not reach gaugeDepth = %g m below its top "
                     "on the gauge side",
                     fn, wrProfileGetName(rail), gaugeDepth);
        wr_rail_section_free(sec);
        return WR_EINVAL;
    }
    /* bisection on the exact profile between the bracketing samples */
    double ua = us[kg], ub = us[side > 0 ? kg + 1 : kg - 1];
    for (int it = 0; it < 60; it++) {
        double um = 0.5 * (ua + ub), Y, Z;
        railMap(rail, sigma, beta, um, &Y, &Z);
        if (Z <= zg)
            ua = um;
        else
            ub = um;
    }
    double Zg;
    railMap(rail, sigma, beta, 0.5 * (ua + ub), &sec->yGauge, &Zg);
    return WR_OK;
}

wrStatus wrTrackRailGaugeOffset(const wrTrack *track, const struct wrProfile *rail, double *yOrigin,
                                double *zOrigin, char *err, size_t errSize) {
    const char *fn = "wrTrackRailGaugeOffset";
    if (!track || !rail || !yOrigin || !zOrigin) {
        wr_set_error(err, errSize, "%s: track, rail, yOrigin or zOrigin is NULL", fn);
        return WR_EINVAL;
    }
    if (wrProfileGetKind(rail) != WR_PROFILE_RAIL) {
        wr_set_error(err, errSize, "%s: profile '%s' is not a rail profile", fn,
                     wrProfileGetName(rail));
        return WR_EINVAL;
    }
    /* the track's section (checked by wrTrackCreate); the left rail's: its Y is the distance
       toward the field side */
    wrRailSection sec;
    wrStatus st = wr_rail_section(fn, rail, WR_SIDE_LEFT, track->def.railInclination,
                                  WR_GAUGE_OFFSET_STEP, track->def.gaugeDepth, &sec, err, errSize);
    if (st != WR_OK) return st;
    *yOrigin = -sec.yGauge;
    *zOrigin = sec.zTop;
    wr_rail_section_free(&sec);
    if (!isfinite(*yOrigin) || !isfinite(*zOrigin)) {
        wr_set_error(err, errSize, "%s: non-finite result for '%s'", fn, wrProfileGetName(rail));
        return WR_ENAN;
    }
    return WR_OK;
}
