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
 *     (xi, eta, phi) -> (xi, -eta, -phi) bitwise exact.
 * Cost (the time loop calls this per contact and sub-step): the bound at an element centre
 * factors into a strip factor and a column factor (boundColumns), so a call with the
 * elliptic bound takes nx + ny square roots for it and its normalisation instead of
 * 1.5 nx ny (the parabolic one saves their multiplications); the strips run
 * two mirror pairs at a time, on SSE2 as two vectors of two lanes (fsStripQuad), and a
 * sliding element's sqrt and division are the only ones left per element.  A bench_vehicle
 * run (250 km/h, irregular track, 20 x 20 parabolic) went about 1.05 x faster as a whole
 * process with the two (median of 10 pairs), FASTSIM being ~20 % of it before; test_fastsim
 * holds the kernel to
 * a reference written element by element (test_against_reference, 1e-15 of mu N). */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

typedef struct fsCtx {
    double xi, eta, phi;  /* creepages, -, -, 1/m */
    double iL1, iL2, iL3; /* inverse flexibilities, N/m^3 */
    double a, b;          /* semi-axes, m */
    int nx;
    int elliptic;     /* 1: elliptic bound, 0: parabolic */
    double gScale;    /* bound = gScale * shape(x, y), N/m^2 */
    const double *cs; /* the bound's column factors c_i (boundColumns), nx of them */
} fsCtx;

/* The bound at the element centres.  A strip of half length ay has its centres at
 * x_i = ay - (i + 1/2) dx, dx = 2 ay / nx, so ay - x_i = (i + 1/2) dx and ay + x_i =
 * (nx - i - 1/2) dx, and the shape 1 - x^2/a^2 - y^2/b^2 = (ay^2 - x_i^2)/a^2 factors into
 * (dx/a)^2 (i + 1/2)(nx - i - 1/2): a factor of the strip times a factor of the column.  So
 * the elliptic bound is gScale (dx/a) c_i with c_i = sqrt((i + 1/2)(nx - i - 1/2)) and the
 * parabolic one gScale (dx/a)^2 c_i with c_i = (i + 1/2)(nx - i - 1/2): nx square roots per
 * call instead of one per element (and none in the bound's normalisation below), the same
 * values to rounding.  Columns i and nx-1-i have the same c_i. */
static void boundColumns(int nx, int elliptic, double *cs) {
    for (int i = 0; i < nx; i++) {
        double c = (i + 0.5) * (nx - i - 0.5);
        cs[i] = elliptic ? sqrt(c) : c;
    }
}

/* The strip's factor of the bound (boundColumns): gScale (dx/a), or its square's. */
static double stripScale(const fsCtx *k, double dx) {
    double r = dx / k->a;
    return k->gScale * (k->elliptic ? r : r * r);
}

/* One strip at lateral position y: adds nothing, returns the strip's sums (already times dx)
 * in out = {Fx, Fy, Mz, slipping length} and marks its cells in map (may be NULL).
 * The context's fields are read into locals once (a store to map, an unsigned char, may
 * alias anything and would otherwise force their reload in every cell), the step h and the
 * step's midpoint x_m come from dx (h = dx/2, then dx) rather than from differences of the
 * cell centres, and the bound's 1/a^2 is one multiplication: the same sums to round-off.
 * Every operation is odd or even in (y, eta, phi) as before, so the mirror symmetry of the
 * strip pairs stays bitwise exact. */
static void fsStrip(const fsCtx *k, double y, unsigned char *map, double out[4]) {
    const double a = k->a, b = k->b, *cs = k->cs;
    const int nx = k->nx;
    double ay = a * sqrt(fmax(0.0, 1.0 - (y / b) * (y / b)));
    double dx = 2.0 * ay / nx, gs = stripScale(k, dx);
    double wx = k->xi * k->iL1 - k->phi * y * k->iL3;  /* x slip rate of this strip, per metre */
    double we = k->eta * k->iL2, wp = k->phi * k->iL3; /* y slip rate: we + wp x_m */
    double px = 0.0, py = 0.0, fx = 0.0, fy = 0.0, mz = 0.0;
    int nslip = 0;
    double h = 0.5 * dx, x = ay - 0.5 * dx, xm = ay - 0.25 * dx; /* the first half step */
    for (int i = 0; i < nx; i++) {
        px -= h * wx;
        py -= h * (we + wp * xm);
        double g = gs * cs[i]; /* the bound at the centre x (boundColumns) */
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
        h = dx; /* the next full step, from x to the next centre */
        xm = x - 0.5 * dx;
        x = ay - (i + 1.5) * dx;
    }
    out[0] = fx * dx;
    out[1] = fy * dx;
    out[2] = mz * dx;
    out[3] = nslip * dx;
}

/* The strips at y and -y together, each exactly as fsStrip computes it (the same operations
 * in the same order, so the same bits): they share ay, the cell centres and the bound, and
 * their two recursions, each a chain of dependent operations (the slip's sqrt and division
 * above all), run interleaved, which a processor overlaps.  outA, mapA: y; outB, mapB: -y. */
static void fsStripPair(const fsCtx *k, double y, unsigned char *mapA, unsigned char *mapB,
                        double outA[4], double outB[4]) {
    const double a = k->a, b = k->b, *cs = k->cs;
    const int nx = k->nx;
    const double yA = y, yB = -y;
    double ay = a * sqrt(fmax(0.0, 1.0 - (y / b) * (y / b)));
    double dx = 2.0 * ay / nx, gs = stripScale(k, dx);
    double wxA = k->xi * k->iL1 - k->phi * yA * k->iL3;
    double wxB = k->xi * k->iL1 - k->phi * yB * k->iL3;
    double we = k->eta * k->iL2, wp = k->phi * k->iL3;
    double pxA = 0.0, pyA = 0.0, fxA = 0.0, fyA = 0.0, mzA = 0.0;
    double pxB = 0.0, pyB = 0.0, fxB = 0.0, fyB = 0.0, mzB = 0.0;
    int nA = 0, nB = 0;
    double h = 0.5 * dx, x = ay - 0.5 * dx, xm = ay - 0.25 * dx;
    for (int i = 0; i < nx; i++) {
        double wy = h * (we + wp * xm);
        pxA -= h * wxA;
        pyA -= wy;
        pxB -= h * wxB;
        pyB -= wy;
        double g = gs * cs[i], g2 = g * g;
        double p2A = pxA * pxA + pyA * pyA, p2B = pxB * pxB + pyB * pyB;
        int slipA = p2A > g2, slipB = p2B > g2;
        if (slipA) {
            double f = g / sqrt(p2A);
            pxA *= f;
            pyA *= f;
            nA++;
        }
        if (slipB) {
            double f = g / sqrt(p2B);
            pxB *= f;
            pyB *= f;
            nB++;
        }
        if (mapA) mapA[i] = (unsigned char)slipA;
        if (mapB) mapB[i] = (unsigned char)slipB;
        fxA += pxA;
        fyA += pyA;
        mzA += x * pyA - yA * pxA;
        fxB += pxB;
        fyB += pyB;
        mzB += x * pyB - yB * pxB;
        h = dx;
        xm = x - 0.5 * dx;
        x = ay - (i + 1.5) * dx;
    }
    outA[0] = fxA * dx;
    outA[1] = fyA * dx;
    outA[2] = mzA * dx;
    outA[3] = nA * dx;
    outB[0] = fxB * dx;
    outB[1] = fyB * dx;
    outB[2] = mzB * dx;
    outB[3] = nB * dx;
}

#if defined(__SSE2__)
/* fsStripQuad on SSE2: each mirror pair (y, -y) is one vector of two lanes, the lanes sharing
 * the pair's step, centres and bound, so the cell's operations are those of fsStrip lane by
 * lane (the same IEEE operations in the same order: the same bits; sqrt and division are
 * correctly rounded in both).  The slide's scaling is computed only when a lane of the
 * vector slides (most cells of a lightly loaded patch adhere) and kept in the sliding lanes
 * alone (a select, where the scalar code branches): a lane that adheres keeps its p. */
static void fsStripQuad(const fsCtx *k, double y0, double y1, unsigned char *map[4],
                        double out[4][4]) {
    const double a = k->a, b = k->b, *cs = k->cs;
    const int nx = k->nx;
    const double yv[2] = {y0, y1};
    double ay[2], dx[2], h[2], x[2], xm[2], gs[2];
    __m128d wx[2], hwx[2], ys[2], px[2], py[2], fx[2], fy[2], mz[2];
    int ns[4] = {0, 0, 0, 0}, anyMap = map[0] || map[1] || map[2] || map[3];
    for (int q = 0; q < 2; q++) {
        double y = yv[q];
        ay[q] = a * sqrt(fmax(0.0, 1.0 - (y / b) * (y / b)));
        dx[q] = 2.0 * ay[q] / nx;
        gs[q] = stripScale(k, dx[q]);
        h[q] = 0.5 * dx[q];
        x[q] = ay[q] - 0.5 * dx[q];
        xm[q] = ay[q] - 0.25 * dx[q];
        /* lane 0: y, lane 1: -y (_mm_set_pd takes the high lane first) */
        wx[q] =
            _mm_set_pd(k->xi * k->iL1 - k->phi * -y * k->iL3, k->xi * k->iL1 - k->phi * y * k->iL3);
        ys[q] = _mm_set_pd(-y, y);
        px[q] = py[q] = fx[q] = fy[q] = mz[q] = _mm_setzero_pd();
        hwx[q] = _mm_mul_pd(_mm_set1_pd(h[q]), wx[q]); /* the first half step's h wx */
    }
    double we = k->eta * k->iL2, wp = k->phi * k->iL3;
    for (int i = 0; i < nx; i++) {
        for (int q = 0; q < 2; q++) {
            double g = gs[q] * cs[i];
            __m128d gv = _mm_set1_pd(g);
            __m128d wy = _mm_set1_pd(h[q] * (we + wp * xm[q]));
            px[q] = _mm_sub_pd(px[q], hwx[q]);
            py[q] = _mm_sub_pd(py[q], wy);
            __m128d p2 = _mm_add_pd(_mm_mul_pd(px[q], px[q]), _mm_mul_pd(py[q], py[q]));
            __m128d slip = _mm_cmpgt_pd(p2, _mm_set1_pd(g * g));
            int m = _mm_movemask_pd(slip);
            if (m) {
                __m128d f = _mm_div_pd(gv, _mm_sqrt_pd(p2));
                px[q] =
                    _mm_or_pd(_mm_and_pd(slip, _mm_mul_pd(px[q], f)), _mm_andnot_pd(slip, px[q]));
                py[q] =
                    _mm_or_pd(_mm_and_pd(slip, _mm_mul_pd(py[q], f)), _mm_andnot_pd(slip, py[q]));
                ns[2 * q] += m & 1;
                ns[2 * q + 1] += m >> 1;
            }
            if (anyMap) {
                if (map[2 * q]) map[2 * q][i] = (unsigned char)(m & 1);
                if (map[2 * q + 1]) map[2 * q + 1][i] = (unsigned char)(m >> 1);
            }
            fx[q] = _mm_add_pd(fx[q], px[q]);
            fy[q] = _mm_add_pd(fy[q], py[q]);
            mz[q] = _mm_add_pd(
                mz[q], _mm_sub_pd(_mm_mul_pd(_mm_set1_pd(x[q]), py[q]), _mm_mul_pd(ys[q], px[q])));
            if (i == 0) hwx[q] = _mm_mul_pd(_mm_set1_pd(dx[q]), wx[q]); /* then h = dx */
            h[q] = dx[q];
            xm[q] = x[q] - 0.5 * dx[q];
            x[q] = ay[q] - (i + 1.5) * dx[q];
        }
    }
    for (int q = 0; q < 2; q++) {
        double v[3][2];
        _mm_storeu_pd(v[0], fx[q]);
        _mm_storeu_pd(v[1], fy[q]);
        _mm_storeu_pd(v[2], mz[q]);
        for (int l = 0; l < 2; l++) {
            double d = dx[q];
            out[2 * q + l][0] = v[0][l] * d;
            out[2 * q + l][1] = v[1][l] * d;
            out[2 * q + l][2] = v[2][l] * d;
            out[2 * q + l][3] = ns[2 * q + l] * d;
        }
    }
}
#else
/* Two mirror pairs together (y0, -y0, y1, -y1), each strip exactly as fsStrip computes it:
 * four independent recursions interleaved (fsStripPair's reason, twice over).  out[q] and
 * map[q] (may be NULL) for the strips y0, -y0, y1, -y1 in that order. */
static void fsStripQuad(const fsCtx *k, double y0, double y1, unsigned char *map[4],
                        double out[4][4]) {
    const double a = k->a, b = k->b, *cs = k->cs;
    const int nx = k->nx;
    const double ys[4] = {y0, -y0, y1, -y1};
    double ay[2], dx[2], h[2], x[2], xm[2], gs[2];
    for (int q = 0; q < 2; q++) {
        double y = q ? y1 : y0;
        ay[q] = a * sqrt(fmax(0.0, 1.0 - (y / b) * (y / b)));
        dx[q] = 2.0 * ay[q] / nx;
        gs[q] = stripScale(k, dx[q]);
        h[q] = 0.5 * dx[q];
        x[q] = ay[q] - 0.5 * dx[q];
        xm[q] = ay[q] - 0.25 * dx[q];
    }
    double wx[4], px[4] = {0, 0, 0, 0}, py[4] = {0, 0, 0, 0}, fx[4] = {0, 0, 0, 0},
                  fy[4] = {0, 0, 0, 0}, mz[4] = {0, 0, 0, 0};
    int ns[4] = {0, 0, 0, 0};
    for (int q = 0; q < 4; q++)
        wx[q] = k->xi * k->iL1 - k->phi * ys[q] * k->iL3;
    double we = k->eta * k->iL2, wp = k->phi * k->iL3;
    for (int i = 0; i < nx; i++) {
        double g[2] = {gs[0] * cs[i], gs[1] * cs[i]};
        for (int q = 0; q < 4; q++) {
            int pq = q / 2;
            double wy = h[pq] * (we + wp * xm[pq]);
            px[q] -= h[pq] * wx[q];
            py[q] -= wy;
            double p2 = px[q] * px[q] + py[q] * py[q];
            int slip = p2 > g[pq] * g[pq];
            if (slip) {
                double f = g[pq] / sqrt(p2);
                px[q] *= f;
                py[q] *= f;
                ns[q]++;
            }
            if (map[q]) map[q][i] = (unsigned char)slip;
            fx[q] += px[q];
            fy[q] += py[q];
            mz[q] += x[pq] * py[q] - ys[q] * px[q];
        }
        for (int q = 0; q < 2; q++) {
            h[q] = dx[q];
            xm[q] = x[q] - 0.5 * dx[q];
            x[q] = ay[q] - (i + 1.5) * dx[q];
        }
    }
    for (int q = 0; q < 4; q++) {
        double d = dx[q / 2];
        out[q][0] = fx[q] * d;
        out[q][1] = fy[q] * d;
        out[q][2] = mz[q] * d;
        out[q][3] = ns[q] * d;
    }
}
#endif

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

    double cs[1000]; /* nx <= 1000 (wrCreepDefValidate) */
    boundColumns(nx, d->bound == WR_BOUND_ELLIPTIC, cs);
    fsCtx k = {c->xi,      c->eta, c->phi, 1.0 / L[0], 1.0 / L[1],
               1.0 / L[2], d->a,   d->b,   nx,         d->bound == WR_BOUND_ELLIPTIC,
               0.0,        cs};
    double dy = 2.0 * d->b / ny;
    /* discrete integral of the bound's shape, to scale it to mu N exactly: strip j's cells
       sum to (dx_j / a)^e C dx_j, C = sum of the c_i (boundColumns), e = 1 (elliptic) or 2 */
    double C = 0.0;
    for (int i = 0; i < nx; i++)
        C += cs[i];
    double shapeSum = 0.0, area = 0.0;
    for (int j = 0; j < ny; j++) {
        double y = (j + 0.5 - 0.5 * ny) * dy;
        double ay = d->a * sqrt(fmax(0.0, 1.0 - (y / d->b) * (y / d->b)));
        double dx = 2.0 * ay / nx, r = dx / d->a;
        area += 2.0 * ay;
        shapeSum += (k.elliptic ? r : r * r) * C * dx;
    }
    shapeSum *= dy;
    area *= dy;
    k.gScale = shapeSum > 0.0 ? d->mu * d->N / shapeSum : 0.0;

    /* strips in mirror pairs: exact y-mirror symmetry of the sums */
    double F[4] = {0.0, 0.0, 0.0, 0.0};
    int j = 0;
    for (; j + 1 < ny / 2; j += 2) { /* two pairs at a time, added in the order j, j + 1 */
        double sQ[4][4];
        unsigned char *mq[4] = {NULL, NULL, NULL, NULL};
        if (slipMap) {
            mq[0] = slipMap + (size_t)j * nx;
            mq[1] = slipMap + (size_t)(ny - 1 - j) * nx;
            mq[2] = slipMap + (size_t)(j + 1) * nx;
            mq[3] = slipMap + (size_t)(ny - 2 - j) * nx;
        }
        fsStripQuad(&k, (j + 0.5 - 0.5 * ny) * dy, (j + 1.5 - 0.5 * ny) * dy, mq, sQ);
        for (int q = 0; q < 4; q++)
            F[q] += sQ[0][q] + sQ[1][q];
        for (int q = 0; q < 4; q++)
            F[q] += sQ[2][q] + sQ[3][q];
    }
    for (; j < ny / 2; j++) {
        int jm = ny - 1 - j;
        double sA[4], sB[4];
        /* y_jm = -y_j exactly (half-integers times dy) */
        fsStripPair(&k, (j + 0.5 - 0.5 * ny) * dy, slipMap ? slipMap + (size_t)j * nx : NULL,
                    slipMap ? slipMap + (size_t)jm * nx : NULL, sA, sB);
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
