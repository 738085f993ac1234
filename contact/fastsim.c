/* fastsim.c - Kalker's FASTSIM (Kalker 1982, "A fast algorithm for the simplified theory of
 * rolling contact", Vehicle System Dynamics 11) on an nx x ny grid, no allocation.
 *
 * Simplified theory: the surface displacement is u = L p.  In steady rolling toward +x the
 * material crosses the patch from the leading edge x = +a(y) to the trailing edge, and in
 * adhesion du/dx equals the rigid slip w = (xi - phi y, eta + phi x), so from p = 0 at the
 * leading edge (wheel_rail.md, "FASTSIM"):
 *     p_x <- p_x - h (xi/L1 - phi y/L3),   p_y <- p_y - h (eta/L2 + phi x_m/L3),
 * for a step h toward the trailing edge whose midpoint is x_m.  Where |p| exceeds the
 * traction bound g the element slips and p is scaled back to g along its own direction.
 *
 * Discretisation (choices documented here, tested in test_fastsim):
 *   - strips of equal width 2b/ny at y_j = (j + 1/2 - ny/2) 2b/ny, so that y_{ny-1-j} = -y_j
 *     exactly; each strip holds nx elements of equal length 2a(y)/nx; p is evaluated at the
 *     element centres (a first half step h = dx/2, then h = dx), which integrates the linear
 *     slip field exactly, and the forces are sums of p dx dy (midpoint rule).
 *   - the bound is scaled so that its discrete integral equals mu N exactly on every grid
 *     (the discrete pressure carries the whole normal force), so full sliding gives
 *     |F| = mu N to round-off whatever the grid.
 *   - strips are added in mirror pairs (j, ny-1-j), which makes the mirror symmetry
 *     (xi, eta, phi) -> (xi, -eta, -phi) bitwise exact. */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>

typedef struct fsCtx {
    double xi, eta, phi;  /* creepages, -, -, 1/m */
    double iL1, iL2, iL3; /* inverse flexibilities, N/m^3 */
    double a, b;          /* semi-axes, m */
    int nx;
    int elliptic;  /* 1: elliptic bound, 0: parabolic */
    double gScale; /* bound = gScale * shape(x, y), N/m^2 */
} fsCtx;

/* The bound's shape: 1 - x^2/a^2 - y^2/b^2 = (ay^2 - x^2)/a^2, or its square root. */
static double boundShape(const fsCtx *k, double ay, double x) {
    double s = (ay - x) * (ay + x) / (k->a * k->a);
    if (s < 0.0) s = 0.0;
    return k->elliptic ? sqrt(s) : s;
}

/* One strip at lateral position y: adds nothing, returns the strip's sums (already times dx)
 * in out = {Fx, Fy, Mz, slipping length} and marks its cells in map (may be NULL). */
static void fsStrip(const fsCtx *k, double y, unsigned char *map, double out[4]) {
    double ay = k->a * sqrt(fmax(0.0, 1.0 - (y / k->b) * (y / k->b)));
    double dx = 2.0 * ay / k->nx;
    double wx = k->xi * k->iL1 - k->phi * y * k->iL3; /* x slip rate of this strip, per metre */
    double px = 0.0, py = 0.0, fx = 0.0, fy = 0.0, mz = 0.0;
    int nslip = 0;
    double xprev = ay;
    for (int i = 0; i < k->nx; i++) {
        double x = ay - (i + 0.5) * dx;
        double h = xprev - x;
        double xm = 0.5 * (xprev + x);
        xprev = x;
        px -= h * wx;
        py -= h * (k->eta * k->iL2 + k->phi * xm * k->iL3);
        double g = k->gScale * boundShape(k, ay, x);
        double p2 = px * px + py * py;
        int slip = p2 > g * g;
        if (slip) { /* slide: traction on the bound, along its own direction */
            double f = g / sqrt(p2);
            px *= f;
            py *= f;
            nslip++;
        }
        if (map) map[i] = (unsigned char)slip;
        fx += px;
        fy += py;
        mz += x * py - y * px;
    }
    out[0] = fx * dx;
    out[1] = fy * dx;
    out[2] = mz * dx;
    out[3] = nslip * dx;
}

wrStatus wr_fastsim_check_map(const char *fn, const wrCreepDef *d, size_t slipMapSize, char *err,
                              size_t errSize) {
    if (slipMapSize < (size_t)d->nx * (size_t)d->ny) {
        wr_set_error(err, errSize,
                     "%s: slipMapSize = %zu is out of range, expected [nx*ny = %d, inf)", fn,
                     slipMapSize, d->nx * d->ny);
        return WR_EINVAL;
    }
    return WR_OK;
}

wrStatus wrCreepFastsim(const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r,
                        unsigned char *slipMap, size_t slipMapSize, char *err, size_t errSize) {
    /* the grid and the bound are checked whatever def->method says */
    wrKalkerCoeffs kc;
    wrStatus st = wr_creep_prepare("wrCreepFastsim", WR_CREEP_FASTSIM, d, c, r, &kc, err, errSize);
    if (st != WR_OK) return st;
    if (slipMap) {
        st = wr_fastsim_check_map("wrCreepFastsim", d, slipMapSize, err, errSize);
        if (st != WR_OK) return st;
    }
    return wr_creep_fastsim_kernel(d, c, &kc, r, slipMap, err, errSize);
}

/* Unchecked: the caller ran wrCreepDefValidate with the FASTSIM fields, checked slipMap's size
 * and looked kc up. */
wrStatus wr_creep_fastsim_kernel(const wrCreepDef *d, const wrCreepage *c, const wrKalkerCoeffs *kc,
                                 wrCreepResult *r, unsigned char *slipMap, char *err,
                                 size_t errSize) {
    int nx = d->nx, ny = d->ny;
    /* the flexibilities' own range checks are four comparisons, already implied by the
     * caller's wrCreepDefValidate; the call keeps their formula in one place (kalker.c) */
    double L[3];
    wrStatus st = wrFastsimFlexibilities(d->a, d->b, d->G, kc, L, err, errSize);
    if (st != WR_OK) return st;

    fsCtx k = {c->xi,      c->eta, c->phi, 1.0 / L[0], 1.0 / L[1],
               1.0 / L[2], d->a,   d->b,   nx,         d->bound == WR_BOUND_ELLIPTIC,
               0.0};
    double dy = 2.0 * d->b / ny;
    /* discrete integral of the bound's shape, to scale it to mu N exactly */
    double shapeSum = 0.0, area = 0.0;
    for (int j = 0; j < ny; j++) {
        double y = (j + 0.5 - 0.5 * ny) * dy;
        double ay = d->a * sqrt(fmax(0.0, 1.0 - (y / d->b) * (y / d->b)));
        double dx = 2.0 * ay / nx;
        area += 2.0 * ay;
        if (!k.elliptic) { /* midpoint sum of (ay^2 - x^2)/a^2 over nx cells, closed form */
            shapeSum += 2.0 * ay * ay * ay / (d->a * d->a) * (2.0 / 3.0 + 1.0 / (3.0 * nx * nx));
        } else {
            double s = 0.0;
            for (int i = 0; i < nx; i++)
                s += boundShape(&k, ay, ay - (i + 0.5) * dx);
            shapeSum += s * dx;
        }
    }
    shapeSum *= dy;
    area *= dy;
    k.gScale = shapeSum > 0.0 ? d->mu * d->N / shapeSum : 0.0;

    /* strips in mirror pairs: exact y-mirror symmetry of the sums */
    double F[4] = {0.0, 0.0, 0.0, 0.0};
    for (int j = 0; j < ny / 2; j++) {
        int jm = ny - 1 - j;
        double sA[4], sB[4];
        fsStrip(&k, (j + 0.5 - 0.5 * ny) * dy, slipMap ? slipMap + (size_t)j * nx : NULL, sA);
        fsStrip(&k, (jm + 0.5 - 0.5 * ny) * dy, slipMap ? slipMap + (size_t)jm * nx : NULL, sB);
        for (int q = 0; q < 4; q++)
            F[q] += sA[q] + sB[q];
    }
    if (ny % 2) {
        double sM[4];
        int jc = ny / 2;
        fsStrip(&k, 0.0, slipMap ? slipMap + (size_t)jc * nx : NULL, sM);
        for (int q = 0; q < 4; q++)
            F[q] += sM[q];
    }
    r->Fx = F[0] * dy;
    r->Fy = F[1] * dy;
    r->Mz = F[2] * dy;
    r->slipFraction = area > 0.0 ? F[3] * dy / area : 0.0;
    r->warnings = 0u; /* bounded by the traction bound: nothing beyond friction */
    return WR_OK;
}
