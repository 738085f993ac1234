/* test_creep_methods.c - the four methods behind wrCreepForces against each other: the
 * common linear limit, saturation, the Shen-Hedrick-Elkins cubic, Polach's spin term and
 * reduction factors, the friction limit over a sweep, and the dispatch of the interface.
 * Case: a = 6 mm, b = 3 mm, N = 100 kN, mu = 0.3, G = 82 GPa, nu = 0.28, FASTSIM 20x20. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "creep_check.h"
#include "rtest.h"
#include "wr_creep.h"

static wrCreepDef caseDef(wrCreepMethod m) {
    wrCreepDef d = creepCase(m);
    d.nx = d.ny = 20;
    return d;
}

/* The case's forces by method m; WR_OK and only the expected warnings (creep_check.h). */
static wrCreepResult run(wrCreepMethod m, double xi, double eta, double phi) {
    wrCreepDef d = caseDef(m);
    return creepRun(&d, xi, eta, phi);
}

/* Saturation creepages of the case: xi_c = mu N/(ab G C11), eta_c with C22, phi_c with
 * (ab)^1.5 C23. */
static void satCreep(double *xc, double *ec, double *pc) {
    wrCreepDef d = caseDef(WR_CREEP_LINEAR);
    wrKalkerCoeffs k;
    char err[WR_ERR_MAX];
    RT_CHECK(wrKalkerCoefficients(d.a / d.b, d.nu, &k, err, sizeof err) == WR_OK);
    double muN = d.mu * d.N, ab = d.a * d.b;
    *xc = muN / (ab * d.G * k.c11);
    *ec = muN / (ab * d.G * k.c22);
    *pc = muN / (d.G * pow(ab, 1.5) * k.c23);
}

/* At 1e-3 and 1e-2 of saturation, pure xi, pure eta, pure spin and eta with spin: Polach,
 * FASTSIM and SHE agree with the linear theory and with each other within 2 % (the brief's
 * tolerance; the expected deviations are FASTSIM's midpoint error ~0.15 % plus its first-order
 * departure t/3 ~0.3 % at t = 1e-2, SHE's t/3, Polach's (2/3) eps^2).  With xi and eta
 * together Polach's single coefficient C_jj turns the force slightly (C11 != C22) while
 * keeping the resultant |F| exact: the resultant is compared, the components printed. */
static void test_small_creepage_agreement(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    const double lvl[2] = {1e-3, 1e-2};
    for (int l = 0; l < 2; l++) {
        double cases[4][3] = {{lvl[l] * xc, 0, 0},
                              {0, lvl[l] * ec, 0},
                              {0, 0, lvl[l] * pc},
                              {0, 0.7 * lvl[l] * ec, -0.5 * lvl[l] * pc}};
        for (int c = 0; c < 4; c++) {
            wrCreepResult lin = run(WR_CREEP_LINEAR, cases[c][0], cases[c][1], cases[c][2]);
            wrCreepResult fs = run(WR_CREEP_FASTSIM, cases[c][0], cases[c][1], cases[c][2]);
            wrCreepResult po = run(WR_CREEP_POLACH, cases[c][0], cases[c][1], cases[c][2]);
            wrCreepResult sh = run(WR_CREEP_SHE, cases[c][0], cases[c][1], cases[c][2]);
            double fl = c == 0 ? lin.Fx : lin.Fy, ff = c == 0 ? fs.Fx : fs.Fy;
            double fp = c == 0 ? po.Fx : po.Fy, fh = c == 0 ? sh.Fx : sh.Fy;
            printf("  t = %.0e case %d: FASTSIM/lin = %.5f Polach/lin = %.5f SHE/lin = %.5f "
                   "Polach/FASTSIM = %.5f\n",
                   lvl[l], c, ff / fl, fp / fl, fh / fl, fp / ff);
            RT_REL(ff, fl, 0.02);
            RT_REL(fp, fl, 0.02);
            RT_REL(fh, fl, 0.02);
            RT_REL(fp, ff, 0.02);
        }
        wrCreepResult lin = run(WR_CREEP_LINEAR, lvl[l] * xc, lvl[l] * ec, 0);
        wrCreepResult po = run(WR_CREEP_POLACH, lvl[l] * xc, lvl[l] * ec, 0);
        wrCreepResult fs = run(WR_CREEP_FASTSIM, lvl[l] * xc, lvl[l] * ec, 0);
        printf("  t = %.0e xi+eta: Polach Fx/lin = %.4f Fy/lin = %.4f, |F| Polach/lin = %.5f "
               "FASTSIM/lin = %.5f\n",
               lvl[l], po.Fx / lin.Fx, po.Fy / lin.Fy, hypot(po.Fx, po.Fy) / hypot(lin.Fx, lin.Fy),
               hypot(fs.Fx, fs.Fy) / hypot(lin.Fx, lin.Fy));
        RT_REL(hypot(po.Fx, po.Fy), hypot(lin.Fx, lin.Fy), 0.02);
        RT_REL(hypot(fs.Fx, fs.Fy), hypot(lin.Fx, lin.Fy), 0.02);
    }
}

/* SHE: the cubic F' = mu N (t - t^2/3 + t^3/27) at t = 1.5 gives exactly 0.875 mu N, and
 * mu N for t >= 3 (1e-14: closed form).  Polach at 20 xi_c: eps = 5 pi, F/(mu N) = (2/pi)
 * (eps/(1 + eps^2) + arctan eps) = 1 - 1e-4 (evaluated here, 1e-12). */
static void test_saturation_laws(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    double muN = 0.3 * 1e5;
    wrCreepResult s1 = run(WR_CREEP_SHE, 1.5 * xc, 0, 0), s2 = run(WR_CREEP_SHE, 0, -3.5 * ec, 0);
    RT_REL(-s1.Fx, 0.875 * muN, 1e-14);
    RT_REL(s2.Fy, muN, 1e-14);
    wrCreepResult p = run(WR_CREEP_POLACH, 20.0 * xc, 0, 0);
    double eps = 5.0 * M_PI;
    RT_REL(-p.Fx, muN * 2.0 / M_PI * (eps / (1.0 + eps * eps) + atan(eps)), 1e-12);
    RT_REL(-p.Fx, muN, 0.005);
}

/* Polach's spin term (Polach 2000) reduces to Kalker's -G (ab)^1.5 C23 phi for small spin
 * (1e-5 relative at 1e-4 phi_c: the next term is O(eps_M^2)); at large pure spin the lateral
 * force first rises and then falls again (the slip field turns about the patch centre):
 * printed over phi/phi_c = 0.1 .. 50 with FASTSIM beside it; asserted |Fy| <= mu N for both. */
static void test_polach_spin(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    wrCreepResult lin = run(WR_CREEP_LINEAR, 0, 0, 1e-4 * pc),
                  po = run(WR_CREEP_POLACH, 0, 0, 1e-4 * pc);
    RT_REL(po.Fy, lin.Fy, 1e-5);
    const double lv[6] = {0.1, 0.5, 1.0, 3.0, 10.0, 50.0};
    for (int i = 0; i < 6; i++) {
        wrCreepResult p = run(WR_CREEP_POLACH, 0, 0, lv[i] * pc),
                      f = run(WR_CREEP_FASTSIM, 0, 0, lv[i] * pc);
        printf("  phi = %5.1f phi_c: Fy/muN Polach = %.4f FASTSIM = %.4f  Mz Polach = %.3f FASTSIM "
               "= %.3f N m\n",
               lv[i], p.Fy / 3e4, f.Fy / 3e4, p.Mz, f.Mz);
        RT_CHECK(fabs(p.Fy) <= 3e4 && fabs(f.Fy) <= 3e4);
    }
}

/* Polach (2005) reduction factors: in the linear limit F = (2 mu N/pi)(kA eps + kS eps), so
 * the slope is (kA + kS)/2 of Kalker's (kA = 0.5, kS = 1: 0.75, 1e-6 relative at eps ~ 1e-3). */
static void test_polach_reduction(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    wrCreepDef d = caseDef(WR_CREEP_POLACH);
    d.polachKA = 0.5;
    wrCreepage c = wrDefaultCreepage();
    c.xi = 1e-3 * xc;
    wrCreepResult r, l;
    char err[WR_ERR_MAX];
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
    creepCheckWarnings(&d, &r);
    l = run(WR_CREEP_LINEAR, c.xi, 0, 0);
    RT_REL(r.Fx, 0.75 * l.Fx, 1e-6);
}

/* No saturating method exceeds the friction limit: |(Fx, Fy)| <= mu N (1 + 1e-12) over a grid
 * of creepage combinations up to 5 times saturation, spin of both signs included. */
static void test_friction_limit(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    const wrCreepMethod m[3] = {WR_CREEP_FASTSIM, WR_CREEP_POLACH, WR_CREEP_SHE};
    double worst[3] = {0, 0, 0};
    for (int i = -2; i <= 2; i++)
        for (int j = -2; j <= 2; j++)
            for (int k = -2; k <= 2; k++)
                for (int q = 0; q < 3; q++) {
                    wrCreepResult r = run(m[q], 2.5 * i * xc, 2.5 * j * ec, 2.5 * k * pc);
                    double f = hypot(r.Fx, r.Fy) / 3e4;
                    if (f > worst[q]) worst[q] = f;
                }
    printf("  max |F|/(mu N): FASTSIM %.6f Polach %.6f SHE %.6f\n", worst[0], worst[1], worst[2]);
    for (int q = 0; q < 3; q++)
        RT_CHECK(worst[q] <= 1.0 + 1e-12);
}

/* The symmetries that wr_creep.h promises for every method, bitwise: the mirror
 * (xi, -eta, -phi) -> (Fx, -Fy, -Mz) and the reversal of all creepages -> -(Fx, Fy, Mz),
 * at small and at saturating creepage with spin. */
static void test_symmetry_all_methods(void) {
    double xc, ec, pc;
    satCreep(&xc, &ec, &pc);
    const double lv[2] = {0.05, 2.0};
    for (int m = 0; m < 4; m++)
        for (int l = 0; l < 2; l++) {
            double xi = 0.4 * lv[l] * xc, eta = -0.7 * lv[l] * ec, phi = 0.5 * lv[l] * pc;
            wrCreepResult r = run((wrCreepMethod)m, xi, eta, phi);
            wrCreepResult mi = run((wrCreepMethod)m, xi, -eta, -phi);
            wrCreepResult rv = run((wrCreepMethod)m, -xi, -eta, -phi);
            RT_CHECK(mi.Fx == r.Fx && mi.Fy == -r.Fy && mi.Mz == -r.Mz);
            RT_CHECK(rv.Fx == -r.Fx && rv.Fy == -r.Fy && rv.Mz == -r.Mz);
        }
}

/* The interface dispatches to the method functions (bitwise equal results for rolling toward
 * +t1), and the methods are really different at saturation. */
static void test_interface_dispatch(void) {
    char err[WR_ERR_MAX];
    wrCreepage c = wrDefaultCreepage();
    c.xi = 4e-4;
    c.eta = -6e-4;
    c.phi = 0.3;
    wrCreepResult r, s;
    for (int m = 0; m < 4; m++) {
        wrCreepDef d = caseDef((wrCreepMethod)m);
        RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
        creepCheckWarnings(&d, &r);
        wrStatus st = m == 0   ? wrCreepLinear(&d, &c, &s, err, sizeof err)
                      : m == 1 ? wrCreepFastsim(&d, &c, &s, NULL, 0, err, sizeof err)
                      : m == 2 ? wrCreepPolach(&d, &c, &s, err, sizeof err)
                               : wrCreepShe(&d, &c, &s, err, sizeof err);
        RT_CHECK(st == WR_OK);
        RT_CHECK(r.Fx == s.Fx && r.Fy == s.Fy && r.Mz == s.Mz && r.warnings == s.warnings);
        printf("  %-8s Fx = %9.1f Fy = %9.1f Mz = %8.3f\n", wrCreepMethodName((wrCreepMethod)m),
               r.Fx, r.Fy, r.Mz);
    }
    RT_CHECK(strcmp(wrCreepMethodName(WR_CREEP_SHE), "she") == 0);
}

/* The creep warning: Kalker's linear theory does not saturate, so a creepage whose linear
 * force exceeds mu N raises WR_WARN_CREEP_BEYOND_FRICTION (slipFraction > 1); the saturating
 * methods at the same creepage, and the linear theory at a small one, raise nothing. */
static void test_beyond_friction_warning(void) {
    char err[WR_ERR_MAX] = "";
    wrCreepDef d = wrDefaultCreepDef();
    wrCreepage c = wrDefaultCreepage();
    c.xi = 0.01; /* ~ten times the saturation creepage of the default contact */
    wrCreepResult r;
    d.method = WR_CREEP_LINEAR;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
    RT_CHECK(r.slipFraction > 1.0 && r.warnings == 1u << WR_WARN_CREEP_BEYOND_FRICTION);
    RT_CHECK(wrCreepLinear(&d, &c, &r, err, sizeof err) == WR_OK &&
             r.warnings == 1u << WR_WARN_CREEP_BEYOND_FRICTION);
    printf("  linear at xi = 0.01: |F| = %.2f mu N, %s\n", r.slipFraction,
           wrWarningName(WR_WARN_CREEP_BEYOND_FRICTION));
    RT_CHECK(
        strcmp(wrWarningName(WR_WARN_CREEP_BEYOND_FRICTION), "WR_WARN_CREEP_BEYOND_FRICTION") == 0);
    const wrCreepMethod sat[3] = {WR_CREEP_FASTSIM, WR_CREEP_POLACH, WR_CREEP_SHE};
    for (int q = 0; q < 3; q++) {
        d.method = sat[q];
        r.warnings = 12345u;
        RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK && r.warnings == 0);
    }
    d.method = WR_CREEP_LINEAR;
    c.xi = 1e-5;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK && r.warnings == 0);
}

int main(int argc, char **argv) {
    RT_RUN(test_small_creepage_agreement);
    RT_RUN(test_saturation_laws);
    RT_RUN(test_polach_spin);
    RT_RUN(test_polach_reduction);
    RT_RUN(test_friction_limit);
    RT_RUN(test_symmetry_all_methods);
    RT_RUN(test_interface_dispatch);
    RT_RUN(test_beyond_friction_warning);
    return rtFinish();
}
