/* test_fastsim.c - FASTSIM (Kalker 1982): the linear limit against Kalker's linear theory,
 * saturation, exact symmetries, the slip map, and convergence with the grid.
 * Case: a = 6 mm, b = 3 mm (a/b = 2), N = 100 kN, mu = 0.3, G = 82 GPa, nu = 0.28. */
#include <math.h>
#include <stdio.h>

#include "creep_check.h"
#include "rtest.h"
#include "wr_creep.h"

static wrCreepDef caseDef(int n, wrTractionBound bound) {
    wrCreepDef d = creepCase(WR_CREEP_FASTSIM);
    d.nx = d.ny = n;
    d.bound = bound;
    return d;
}

static wrKalkerCoeffs coeffs(const wrCreepDef *d) {
    wrKalkerCoeffs k;
    char err[WR_ERR_MAX];
    RT_CHECK(wrKalkerCoefficients(d->a / d->b, d->nu, &k, err, sizeof err) == WR_OK);
    return k;
}

static wrCreepage creep(double xi, double eta, double phi) {
    wrCreepage c = wrDefaultCreepage();
    c.xi = xi;
    c.eta = eta;
    c.phi = phi;
    return c;
}

/* The def's forces; WR_OK and only the expected warnings (creep_check.h). */
static wrCreepResult run(const wrCreepDef *d, wrCreepage c) { return creepForces(d, c); }

/* Pure xi, eta, phi at 1e-3 of the saturation creepage (xi_c = mu N/(a b G C11), and the
 * same with C22, and phi_c = mu N/(G (ab)^1.5 C23)): FASTSIM's Fx(xi), Fy(eta), Fy(phi) are
 * within 1 % of Kalker's linear theory on 10x10 and 20x20 grids (the flexibilities make the
 * continuous simplified theory exact there; what is left is the midpoint rule across the
 * strips, ~0.5 % at ny = 10).  The spin moments are not exact in the simplified theory:
 * continuous values Mz(eta) = eta pi a^3 b/(4 L2) and Mz(phi) = -(8/15) a^2 b^3 phi/L3
 * (integrals of the FASTSIM traction), checked to the same 1 %; their ratio to Kalker's
 * exact C23, C33 terms is printed (the known deficit of FASTSIM's spin moment, ~20 %). */
static void test_linear_limit(void) {
    const int grids[2] = {10, 20};
    for (int gi = 0; gi < 2; gi++) {
        wrCreepDef d = caseDef(grids[gi], WR_BOUND_PARABOLIC);
        wrKalkerCoeffs k = coeffs(&d);
        double L[3];
        char err[WR_ERR_MAX];
        RT_CHECK(wrFastsimFlexibilities(d.a, d.b, d.G, &k, L, err, sizeof err) == WR_OK);
        double a = d.a, b = d.b, G = d.G, ab = a * b, muN = d.mu * d.N;
        double xi = 1e-3 * muN / (ab * G * k.c11), eta = 1e-3 * muN / (ab * G * k.c22);
        double phi = 1e-3 * muN / (G * pow(ab, 1.5) * k.c23);
        wrCreepResult rx = run(&d, creep(xi, 0, 0)), ry = run(&d, creep(0, eta, 0)),
                      rs = run(&d, creep(0, 0, phi));
        RT_REL(rx.Fx, -G * ab * k.c11 * xi, 0.01);
        RT_REL(ry.Fy, -G * ab * k.c22 * eta, 0.01);
        RT_REL(rs.Fy, -G * pow(ab, 1.5) * k.c23 * phi, 0.01);
        RT_REL(ry.Mz, eta * M_PI * a * a * a * b / (4.0 * L[1]), 0.01);
        /* Mz(phi) integrates y^2 (1 - y^2/b^2) across the strips: the midpoint rule's own error for
         * that integrand is +2.46 % at ny = 10 and +0.62 % at ny = 20, hence 3 % and 1 % */
        RT_REL(rs.Mz, -(8.0 / 15.0) * a * a * b * b * b * phi / L[2],
               grids[gi] == 10 ? 0.03 : 0.01);
        RT_CHECK(rx.slipFraction == 0.0 && ry.slipFraction == 0.0 && rs.slipFraction == 0.0);
        printf("  %2dx%-2d  Fx/lin = %.5f  Fy(eta)/lin = %.5f  Fy(phi)/lin = %.5f  "
               "Mz(eta)/Kalker = %.4f  Mz(phi)/Kalker = %.4f\n",
               grids[gi], grids[gi], rx.Fx / (-G * ab * k.c11 * xi),
               ry.Fy / (-G * ab * k.c22 * eta), rs.Fy / (-G * pow(ab, 1.5) * k.c23 * phi),
               ry.Mz / (G * pow(ab, 1.5) * k.c23 * eta), rs.Mz / (-G * ab * ab * k.c33 * phi));
    }
}

/* At 20 times the saturation creepage (pure xi, pure eta, and both at once) the whole patch
 * slides and |F| = mu N: within 0.5 % for both bounds, on 10x10 and 20x20.  (The bound is
 * normalised to carry mu N on the discrete grid, so the residue is the unslid leading cell.) */
static void test_saturation(void) {
    const int grids[2] = {10, 20};
    const wrTractionBound bounds[2] = {WR_BOUND_PARABOLIC, WR_BOUND_ELLIPTIC};
    for (int bi = 0; bi < 2; bi++) {
        for (int gi = 0; gi < 2; gi++) {
            wrCreepDef d = caseDef(grids[gi], bounds[bi]);
            wrKalkerCoeffs k = coeffs(&d);
            double muN = d.mu * d.N, ab = d.a * d.b;
            double xs = 20.0 * muN / (ab * d.G * k.c11), es = 20.0 * muN / (ab * d.G * k.c22);
            wrCreepResult r1 = run(&d, creep(xs, 0, 0)), r2 = run(&d, creep(0, -es, 0));
            wrCreepResult r3 = run(&d, creep(0.6 * xs, 0.8 * es, 0));
            RT_REL(hypot(r1.Fx, r1.Fy), muN, 0.005);
            RT_REL(hypot(r2.Fx, r2.Fy), muN, 0.005);
            RT_REL(hypot(r3.Fx, r3.Fy), muN, 0.005);
            RT_CHECK(r1.Fx < 0.0 && r2.Fy > 0.0);
            printf("  %-9s %2dx%-2d |F|/muN = %.6f %.6f %.6f  slip fraction %.4f\n",
                   bi ? "elliptic" : "parabolic", grids[gi], grids[gi], hypot(r1.Fx, r1.Fy) / muN,
                   hypot(r2.Fx, r2.Fy) / muN, hypot(r3.Fx, r3.Fy) / muN, r1.slipFraction);
        }
    }
}

/* Symmetries, bitwise (==, not a tolerance): the mirror (xi, -eta, -phi) -> (Fx, -Fy, -Mz)
 * and the reversal of all creepages -> -(Fx, Fy, Mz), on even and odd grids, both bounds, near
 * saturation where the slip logic matters. */
static void test_symmetry_exact(void) {
    const int grids[3] = {10, 15, 20};
    for (int bi = 0; bi < 2; bi++) {
        for (int gi = 0; gi < 3; gi++) {
            wrCreepDef d = caseDef(grids[gi], bi ? WR_BOUND_ELLIPTIC : WR_BOUND_PARABOLIC);
            double xi = 7e-4, eta = -1.1e-3, phi = 0.9;
            wrCreepResult r = run(&d, creep(xi, eta, phi));
            wrCreepResult m = run(&d, creep(xi, -eta, -phi));
            wrCreepResult n = run(&d, creep(-xi, -eta, -phi));
            RT_CHECK(m.Fx == r.Fx && m.Fy == -r.Fy && m.Mz == -r.Mz);
            RT_CHECK(n.Fx == -r.Fx && n.Fy == -r.Fy && n.Mz == -r.Mz);
            RT_CHECK(m.slipFraction == r.slipFraction);
        }
    }
}

/* Reversing the rolling direction through the whole chain kinematics -> creepages -> forces:
 * the same contact rotated by 180 degrees about n (V -> -V, slip velocity reversed in the
 * track frame, spin unchanged) gives (-Fx, -Fy, Mz) in the track frame, bitwise. */
static void test_rolling_direction_exact(void) {
    char err[WR_ERR_MAX];
    wrCreepKinematics k = {{0.012, -0.02, 0.0}, {0, 0, 0}, {0.0, -43.0, 18.0}, {0, 0, 0},
                           {1, 0, 0},           {0, 1, 0}, {0, 0, 1},          20.0};
    wrCreepKinematics kb = k;
    kb.V = -20.0;
    kb.vWheel[0] = -k.vWheel[0];
    kb.vWheel[1] = -k.vWheel[1];
    kb.wWheel[0] = -k.wWheel[0];
    kb.wWheel[1] = -k.wWheel[1];
    wrCreepage c, cb;
    RT_CHECK(wrCreepages(&k, &c, err, sizeof err) == WR_OK);
    RT_CHECK(wrCreepages(&kb, &cb, err, sizeof err) == WR_OK);
    RT_CHECK(c.direction == 1 && cb.direction == -1);
    RT_CHECK(c.xi == cb.xi && c.eta == cb.eta && c.phi == cb.phi);
    RT_NEAR(c.xi, 0.012 / 20.0, 1e-18);
    RT_NEAR(c.phi, 18.0 / 20.0, 1e-15);
    for (int m = 0; m < 4; m++) {
        wrCreepDef d = caseDef(20, WR_BOUND_PARABOLIC);
        d.method = (wrCreepMethod)m;
        wrCreepResult r = run(&d, c), rb = run(&d, cb);
        RT_CHECK(rb.Fx == -r.Fx && rb.Fy == -r.Fy && rb.Mz == r.Mz);
    }
}

/* The slip map: all adhesion in the linear limit; at xi = xi_c/2 every strip adheres at its
 * leading cell, slides at its trailing cell and changes state once (Kalker's picture of
 * pure creep); the area of the marked cells equals the reported slip fraction (1e-12). */
static void test_slip_map(void) {
    wrCreepDef d = caseDef(12, WR_BOUND_PARABOLIC);
    d.ny = 9;
    wrKalkerCoeffs k = coeffs(&d);
    double xic = d.mu * d.N / (d.a * d.b * d.G * k.c11);
    unsigned char map[12 * 9];
    char err[WR_ERR_MAX];
    wrCreepResult r;
    wrCreepage c = creep(0.5 * xic, 0, 0);
    RT_CHECK(wrCreepForces(&d, &c, &r, map, sizeof map, err, sizeof err) == WR_OK);
    creepCheckWarnings(&d, &r);
    double slipArea = 0.0, area = 0.0, dy = 2.0 * d.b / d.ny;
    int changesOk = 1;
    for (int j = 0; j < d.ny; j++) {
        double y = (j + 0.5 - 0.5 * d.ny) * dy,
               dx = 2.0 * d.a * sqrt(1.0 - y * y / (d.b * d.b)) / d.nx;
        int changes = 0;
        for (int i = 0; i < d.nx; i++) {
            slipArea += map[j * d.nx + i] * dx * dy;
            area += dx * dy;
            if (i > 0 && map[j * d.nx + i] != map[j * d.nx + i - 1]) changes++;
        }
        if (!(map[j * d.nx] == 0 && map[j * d.nx + d.nx - 1] == 1 && changes == 1)) changesOk = 0;
    }
    RT_CHECK(changesOk);
    RT_REL(slipArea / area, r.slipFraction, 1e-12);
    printf("  xi = xi_c/2, 12x9: slip fraction %.4f; map (S = slip, rolling toward the left, +y "
           "up):\n",
           r.slipFraction);
    for (int j = d.ny - 1; j >= 0; j--) { /* print with +y up, leading edge left */
        printf("    ");
        for (int i = 0; i < d.nx; i++)
            printf("%c", map[j * d.nx + i] ? 'S' : '.');
        printf("\n");
    }
    c = creep(1e-3 * xic, 0, 0);
    RT_CHECK(wrCreepForces(&d, &c, &r, map, sizeof map, err, sizeof err) == WR_OK);
    creepCheckWarnings(&d, &r);
    int any = 0;
    for (int i = 0; i < 12 * 9; i++)
        any |= map[i];
    RT_CHECK(any == 0);
    /* Continuous simplified theory, parabolic bound, pure creep: adhesion traction
     * -(xi/L1)(a_y - x) meets the bound (2 mu N/(pi a^3 b))(a_y^2 - x^2) where a_y + x = l, so
     * every strip slides over the same length l = 3 pi a/32 in front of its trailing
     * edge (at xi = xi_c/2); the slip area fraction is int min(l, 2 a_y) dy / (pi a b).  On a
     * 1000 x 50 grid the slip length is resolved to one cell (dx/l < 0.7 %): tolerance 1 %. */
    wrCreepDef f = caseDef(1000, WR_BOUND_PARABOLIC);
    f.ny = 50;
    c = creep(0.5 * xic, 0, 0);
    RT_CHECK(wrCreepForces(&f, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
    creepCheckWarnings(&f, &r);
    double l = 3.0 * M_PI * f.a / 32.0, sum = 0.0;
    int m = 200000;
    for (int j = 0; j < m; j++) {
        double y = -f.b + (j + 0.5) * 2.0 * f.b / m, ay = f.a * sqrt(1.0 - y * y / (f.b * f.b));
        sum += fmin(l, 2.0 * ay) * 2.0 * f.b / m;
    }
    printf("  1000x50: slip fraction %.5f, continuous simplified theory %.5f\n", r.slipFraction,
           sum / (M_PI * f.a * f.b));
    RT_REL(r.slipFraction, sum / (M_PI * f.a * f.b), 0.01);
}

/* The nonlinear range against the continuous simplified theory.  For pure xi and the
 * parabolic bound each strip adheres from its leading edge until a_y + x = l, with
 * l = xi a^2/(L1 g0), g0 = 2 mu N/(pi a b), and slides behind; its force is
 * (xi/L1)(2a_y - l)^2/2 + (g0/a^2) [a_y^2 x - x^3/3] from -a_y to l - a_y (the whole strip
 * slides when l >= 2a_y).  Integrated across y with 2e5 midpoints (error < 1e-8).  FASTSIM on
 * 400x400 must agree within 2e-4 at xi/xi_c = 0.25, 0.5, 1, 2: the stick-slip line is the
 * straight x = l - a_y here, so the grid error is the midpoint rule's O(1/n^2) plus at most
 * one cut cell per strip, O(1/n) with a small constant; 20x20 is printed beside it. */
static void test_simplified_theory_pure_creep(void) {
    wrCreepDef d = caseDef(400, WR_BOUND_PARABOLIC);
    wrKalkerCoeffs k = coeffs(&d);
    double L[3];
    char err[WR_ERR_MAX];
    RT_CHECK(wrFastsimFlexibilities(d.a, d.b, d.G, &k, L, err, sizeof err) == WR_OK);
    double a = d.a, b = d.b, muN = d.mu * d.N, g0 = 2.0 * muN / (M_PI * a * b);
    double xic = muN / (a * b * d.G * k.c11);
    const double lv[4] = {0.25, 0.5, 1.0, 2.0};
    for (int q = 0; q < 4; q++) {
        double xi = lv[q] * xic, l = xi * a * a / (L[0] * g0), F = 0.0;
        int m = 200000;
        for (int j = 0; j < m; j++) {
            double y = -b + (j + 0.5) * 2.0 * b / m, ay = a * sqrt(1.0 - y * y / (b * b));
            double f;
            if (l >= 2.0 * ay) {
                f = g0 / (a * a) * (4.0 / 3.0) * ay * ay * ay;
            } else {
                double x1 = l - ay, la = 2.0 * ay - l;
                f = xi / L[0] * la * la / 2.0 + g0 / (a * a) *
                                                    ((ay * ay * x1 - x1 * x1 * x1 / 3.0) -
                                                     (-ay * ay * ay + ay * ay * ay / 3.0));
            }
            F += f * 2.0 * b / m;
        }
        wrCreepResult r = run(&d, creep(xi, 0, 0));
        wrCreepDef d20 = caseDef(20, WR_BOUND_PARABOLIC);
        wrCreepResult r20 = run(&d20, creep(xi, 0, 0));
        printf(
            "  xi = %.2f xi_c: simplified theory Fx/muN = %.6f; FASTSIM 400x400 %.6f, 20x20 %.6f\n",
            lv[q], F / muN, -r.Fx / muN, -r20.Fx / muN);
        RT_REL(-r.Fx, F, 2e-4);
    }
}

/* Convergence with the grid, n x n for n = 5 .. 320, on a combined case near saturation
 * (eta and spin at half their saturation values); the sequence is printed.  The midpoint
 * rule is O(h^2) where the traction is smooth but the stick-slip line cuts cells, which makes
 * the method first order overall: successive differences must shrink by a ratio near 1/2.
 * Asserted: the ratio <= 0.6 for the last four differences of Fy; for Mz the ratio falls
 * toward 1/2 from above (asserted: decreasing over the last three, the last <= 0.6), and the 20x20
 * force within 0.5 % of the Richardson limit 2 F(320) - F(160) of a first-order sequence (the spin
 * moment's error at 20x20 is printed, not asserted: it is several per cent). */
static void test_grid_convergence(void) {
    wrCreepDef d = caseDef(5, WR_BOUND_PARABOLIC);
    wrKalkerCoeffs k = coeffs(&d);
    double muN = d.mu * d.N, ab = d.a * d.b;
    wrCreepage c =
        creep(0.0, 0.5 * muN / (ab * d.G * k.c22), 0.5 * muN / (d.G * pow(ab, 1.5) * k.c23));
    double fy[7], mz[7];
    int n = 5;
    for (int i = 0; i < 7; i++, n *= 2) {
        d.nx = d.ny = n;
        wrCreepResult r = run(&d, c);
        fy[i] = r.Fy;
        mz[i] = r.Mz;
        printf("  %3dx%-3d Fy = %.3f N  Mz = %.6f N m  slip %.4f", n, n, r.Fy, r.Mz,
               r.slipFraction);
        if (i) printf("  dFy = %.3g  dMz = %.3g", fy[i] - fy[i - 1], mz[i] - mz[i - 1]);
        printf("\n");
    }
    for (int i = 3; i < 7; i++)
        RT_CHECK(fabs(fy[i] - fy[i - 1]) <= 0.6 * fabs(fy[i - 1] - fy[i - 2]));
    double q[7];
    for (int i = 4; i < 7; i++)
        q[i] = fabs(mz[i] - mz[i - 1]) / fabs(mz[i - 1] - mz[i - 2]);
    printf("  Mz difference ratios from 40x40: %.3f %.3f %.3f\n", q[4], q[5], q[6]);
    RT_CHECK(q[5] < q[4] && q[6] < q[5] && q[6] <= 0.6);
    double fyInf = 2.0 * fy[6] - fy[5], mzInf = 2.0 * mz[6] - mz[5];
    printf("  Richardson limit: Fy = %.2f N, Mz = %.5f N m; 20x20 error: Fy %.3f %%, Mz %.2f %%; "
           "10x10: Fy %.3f %%, Mz %.2f %%\n",
           fyInf, mzInf, 100.0 * (fy[2] - fyInf) / fabs(fyInf),
           100.0 * (mz[2] - mzInf) / fabs(mzInf), 100.0 * (fy[1] - fyInf) / fabs(fyInf),
           100.0 * (mz[1] - mzInf) / fabs(mzInf));
    RT_REL(fy[2], fyInf, 0.005);
}

/* The library's kernel (strips in mirror pairs, two pairs at a time in vector lanes where
 * the processor has them, the bound factored into a strip and a column factor) against
 * Kalker's algorithm written out here strip by strip, element by element, with the bound
 * evaluated at each element centre from its definition, 1 - x^2/a^2 - y^2/b^2 (or its root),
 * and normalised by its own discrete integral: a second implementation of the same
 * discretisation, so the two agree to rounding (relative 1e-12 of mu N, which a wrong sign,
 * a swapped lane, a wrong step or a wrong bound anywhere exceeds by orders of magnitude).
 * Grids: 20 x 20 (the default), 21 x 21 and 7 x 5 (odd: the centre strip alone) and 20 x 2
 * (one pair, no quad), both bounds; creepages from the linear range to full sliding, with
 * spin. */
static void referenceFastsim(const wrCreepDef *d, const wrCreepage *c, double out[4]) {
    wrKalkerCoeffs k = coeffs(d);
    double L[3];
    char err[WR_ERR_MAX];
    RT_CHECK(wrFastsimFlexibilities(d->a, d->b, d->G, &k, L, err, sizeof err) == WR_OK);
    int nx = d->nx, ny = d->ny, ell = d->bound == WR_BOUND_ELLIPTIC;
    double a = d->a, b = d->b, dy = 2.0 * b / ny, shape = 0.0, area = 0.0;
    for (int pass = 0; pass < 2; pass++) {
        double scale = pass ? d->mu * d->N / shape : 0.0;
        for (int q = 0; q < 4; q++)
            out[q] = 0.0;
        for (int j = 0; j < ny; j++) {
            double y = (j + 0.5 - 0.5 * ny) * dy, ay = a * sqrt(1.0 - (y / b) * (y / b));
            double dx = 2.0 * ay / nx, px = 0.0, py = 0.0;
            if (!pass) area += 2.0 * ay * dy;
            for (int i = 0; i < nx; i++) {
                double x = ay - (i + 0.5) * dx, h = i ? dx : 0.5 * dx, xm = x + 0.5 * h;
                double sh = 1.0 - (x / a) * (x / a) - (y / b) * (y / b);
                if (sh < 0.0) sh = 0.0;
                double g = ell ? sqrt(sh) : sh;
                if (!pass) {
                    shape += g * dx * dy;
                    continue;
                }
                g *= scale;
                px -= h * (c->xi / L[0] - c->phi * y / L[2]);
                py -= h * (c->eta / L[1] + c->phi * xm / L[2]);
                double p = sqrt(px * px + py * py);
                if (p > g) {
                    px *= g / p;
                    py *= g / p;
                    out[3] += dx * dy;
                }
                out[0] += px * dx * dy;
                out[1] += py * dx * dy;
                out[2] += (x * py - y * px) * dx * dy;
            }
        }
    }
    out[3] /= area;
}

static void test_against_reference(void) {
    const int grids[4][2] = {{20, 20}, {21, 21}, {7, 5}, {20, 2}};
    const double cr[5][3] = {
        {1e-5, 0, 0}, {0, -2e-4, 0.05}, {1e-3, 5e-4, -0.3}, {-3e-3, 2e-3, 0.8}, {0.02, -0.01, 2}};
    double worst = 0.0, worstS = 0.0;
    for (int gi = 0; gi < 4; gi++)
        for (int bnd = 0; bnd < 2; bnd++)
            for (int ci = 0; ci < 5; ci++) {
                wrCreepDef d = caseDef(grids[gi][0], bnd ? WR_BOUND_ELLIPTIC : WR_BOUND_PARABOLIC);
                d.ny = grids[gi][1];
                wrCreepage c = creep(cr[ci][0], cr[ci][1], cr[ci][2]);
                wrCreepResult r = run(&d, c);
                double ref[4];
                referenceFastsim(&d, &c, ref);
                double muN = d.mu * d.N;
                double e = fmax(fabs(r.Fx - ref[0]), fabs(r.Fy - ref[1])) / muN;
                e = fmax(e, fabs(r.Mz - ref[2]) / (muN * d.a));
                worst = fmax(worst, e);
                worstS = fmax(worstS, fabs(r.slipFraction - ref[3]));
                RT_CHECK(e < 1e-12);
                RT_CHECK(fabs(r.slipFraction - ref[3]) < 1e-12);
            }
    printf("  library vs reference FASTSIM, 40 cases: max force/moment difference %.2e of mu N "
           "(mu N a), slip fraction %.2e\n",
           worst, worstS);
}

int main(int argc, char **argv) {
    RT_RUN(test_linear_limit);
    RT_RUN(test_saturation);
    RT_RUN(test_symmetry_exact);
    RT_RUN(test_rolling_direction_exact);
    RT_RUN(test_slip_map);
    RT_RUN(test_simplified_theory_pure_creep);
    RT_RUN(test_grid_convergence);
    RT_RUN(test_against_reference);
    return rtFinish();
}
