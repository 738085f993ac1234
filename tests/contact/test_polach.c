/* test_polach.c - Polach's method with spin (contact/polach.c) formula by formula: the
 * pure-spin and combined small-creepage limits against Kalker's linear theory, K_M against
 * the expression printed by Polach (1999) and against the traction moment it comes from, the
 * peak and the asymptote of the pure-spin force, boundedness at extreme spin and tiny loads,
 * and the pure-spin maximum against FASTSIM's.
 * Case: a = 6 mm, b = a/(a/b), N = 100 kN, mu = 0.3, G = 82 GPa, nu = 0.28 (wr_creep.h
 * defaults); phi_c = mu N/(G (ab)^1.5 C23) is the spin at which Kalker's linear spin force
 * reaches mu N.  Kalker's coefficients come from wrKalkerCoefficients (Kalker 1990, table E.3,
 * checked in test_kalker.c). */
#include <math.h>
#include <stdio.h>

#include "creep_check.h"
#include "rtest.h"
#include "wr_creep.h"

static wrCreepDef caseDef(wrCreepMethod m, double aOverB) {
    wrCreepDef d = wrDefaultCreepDef();
    d.method = m;
    d.a = 6e-3;
    d.b = d.a / aOverB;
    return d;
}

static wrKalkerCoeffs coeffs(const wrCreepDef *d) {
    wrKalkerCoeffs k = {0, 0, 0, 0};
    char err[WR_ERR_MAX];
    RT_CHECK(wrKalkerCoefficients(d->a / d->b, d->nu, &k, err, sizeof err) == WR_OK);
    return k;
}

static double phiCrit(const wrCreepDef *d) {
    wrKalkerCoeffs k = coeffs(d);
    return d->mu * d->N / (d->G * pow(d->a * d->b, 1.5) * k.c23);
}

/* Polach's K_S = 1 + 6.3 (1 - exp(-a/b)) (Polach 1999) */
static double polachKS(const wrCreepDef *d) { return 1.0 + 6.3 * (1.0 - exp(-d->a / d->b)); }

/* The def's forces; WR_OK and only the expected warnings (creep_check.h). */
static wrCreepResult run(const wrCreepDef *d, double xi, double eta, double phi) {
    return creepRun(d, xi, eta, phi);
}

/* Pure spin against Kalker's linear theory Fy = -G (ab)^1.5 C23 phi (wr_creep.h), within the
 * brief's 2 %, for four ellipse ratios and phi = 1e-3, 1e-2, 5e-2 phi_c.  Polach's force is
 * the linear one divided by (1 + eps_M^2)^2, eps_M = 8 phi/(3 K_S phi_c), so the expected
 * deviation is 2 eps_M^2: at most 0.8 % (a/b = 0.2, where K_S = 2.14 is smallest, at
 * 5e-2 phi_c; it would be 3 % at 0.1 phi_c).  Fx must be exactly 0. */
static void test_pure_spin_kalker_linear(void) {
    const double ratios[4] = {0.2, 1.0, 2.0, 5.0}, lv[3] = {1e-3, 1e-2, 5e-2};
    for (int i = 0; i < 4; i++) {
        wrCreepDef d = caseDef(WR_CREEP_POLACH, ratios[i]);
        wrKalkerCoeffs k = coeffs(&d);
        double pc = phiCrit(&d);
        for (int l = 0; l < 3; l++) {
            double phi = lv[l] * pc;
            double kalker = -d.G * pow(d.a * d.b, 1.5) * k.c23 * phi;
            wrCreepResult r = run(&d, 0, 0, phi);
            double em = 8.0 * lv[l] / (3.0 * polachKS(&d));
            printf("  a/b = %.1f phi = %.0e phi_c: Fy/Kalker - 1 = %+.2e (2 eps_M^2 = %.2e)\n",
                   ratios[i], lv[l], r.Fy / kalker - 1.0, 2.0 * em * em);
            RT_REL(r.Fy, kalker, 0.02);
            RT_CHECK(r.Fx == 0.0);
        }
    }
}

/* Spin with xi or eta at 1e-3 of saturation against the full linear theory (wrCreepLinear):
 * xi with spin of either sign, eta with spin that raises s_yC and spin that lowers it.  The
 * expected deviation is O(eps^2) < 1e-5; tolerance 1e-3.  With |s_yC| instead of s_C in eps_M
 * (the reading of two public implementations) the xi-with-spin spin force would be scaled by
 * |s_yC|/s_C, printed here, and this test would fail. */
static void test_combined_kalker_linear(void) {
    wrCreepDef d = caseDef(WR_CREEP_POLACH, 2.0), dl = caseDef(WR_CREEP_LINEAR, 2.0);
    wrKalkerCoeffs k = coeffs(&d);
    double muN = d.mu * d.N, ab = d.a * d.b;
    double xc = muN / (ab * d.G * k.c11), ec = muN / (ab * d.G * k.c22), pc = phiCrit(&d);
    const double cases[5][3] = {{3e-3 * xc, 0, 1e-3 * pc},
                                {3e-3 * xc, 0, -1e-3 * pc},
                                {0, 1e-3 * ec, 1e-3 * pc},
                                {0, 1e-3 * ec, -0.5e-3 * pc},
                                {0, -1e-3 * ec, 0.7e-3 * pc}};
    for (int c = 0; c < 5; c++) {
        double xi = cases[c][0], eta = cases[c][1], phi = cases[c][2];
        wrCreepResult p = run(&d, xi, eta, phi), l = run(&dl, xi, eta, phi);
        double syc = fabs(eta + phi * d.a) > fabs(eta) ? eta + phi * d.a : eta;
        printf("  case %d: Fx/lin = %.7f Fy/lin = %.7f (|s_yC|/s_C = %.3f)\n", c,
               xi != 0.0 ? p.Fx / l.Fx : 1.0, p.Fy / l.Fy, fabs(syc) / hypot(xi, syc));
        if (xi != 0.0) RT_REL(p.Fx, l.Fx, 1e-3);
        RT_REL(p.Fy, l.Fy, 1e-3);
    }
}

/* K_M of Polach (1999): |e| (d^3/3 - d^2/2 + 1/6) - sqrt((1 - d^2)^3)/3, d = (e^2-1)/(e^2+1),
 * evaluated as printed (accurate to ~1e-10 for e <= 50; it cancels beyond). */
static double kmPrinted(double e) {
    double d = (e * e - 1.0) / (e * e + 1.0), o = 1.0 - d * d;
    return fabs(e) * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - sqrt(o * o * o) / 3.0;
}

/* The same K_M as the first moment int_{-1}^{1} x t(x) dx of the traction profile
 * t = min(e (1 - x), sqrt(1 - x^2)) (adhesion from the leading edge x = 1, slip behind),
 * by Simpson's rule on each side of the crossing x0: the adhesion part in x, the slip part in
 * x = -cos(u) so that the integrand -cos(u) sin(u)^2 is smooth (1e-12 with 2000 panels). */
static double kmMoment(double e) {
    double x0 = (e * e - 1.0) / (e * e + 1.0); /* where e (1 - x) = sqrt(1 - x^2) */
    const int n = 2000;
    double ad = 0.0, sl = 0.0, h = (1.0 - x0) / n, u0 = acos(-x0), hu = u0 / n;
    for (int i = 0; i <= n; i++) {
        double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        double x = x0 + i * h, u = i * hu;
        ad += w * x * e * (1.0 - x);
        sl += w * (-cos(u)) * sin(u) * sin(u);
    }
    return ad * h / 3.0 + sl * hu / 3.0;
}

/* Pure spin at chosen eps_M: Fy = (9/16) a mu N K_M K_S phi/s_C with s_C = |phi| a
 * (Polach 1999), i.e. (9/16) mu N K_S K_M sign(phi).  polach.c uses the reduced form
 * K_M = -(2/3) e/(1 + e^2)^2; here K_M is the printed expression (1e-8 relative) and the
 * traction moment (1e-8).  Both signs of phi; a/b = 2 and 0.5. */
static void test_km_published_form(void) {
    const double ems[8] = {0.05, 0.3, 0.5773502691896258, 1.0, 2.0, 5.0, 20.0, 50.0};
    const double ratios[2] = {2.0, 0.5};
    for (int i = 0; i < 2; i++) {
        wrCreepDef d = caseDef(WR_CREEP_POLACH, ratios[i]);
        wrKalkerCoeffs k = coeffs(&d);
        double ks = polachKS(&d), muN = d.mu * d.N;
        for (int j = 0; j < 8; j++)
            for (int sg = -1; sg <= 1; sg += 2) {
                /* eps_M = (8/3) G b sqrt(ab) C23 s_C/(K_S mu N) solved for phi */
                double phi = sg * ems[j] * 3.0 * ks * muN /
                             (8.0 * d.G * d.b * sqrt(d.a * d.b) * k.c23 * d.a);
                wrCreepResult r = run(&d, 0, 0, phi);
                double want = 9.0 / 16.0 * muN * ks * kmPrinted(ems[j]) * sg;
                double mom = 9.0 / 16.0 * muN * ks * kmMoment(ems[j]) * sg;
                if (sg > 0)
                    printf("  a/b = %.1f eps_M = %6.3f: Fy/muN = %+.6e printed %+.6e moment "
                           "%+.6e\n",
                           ratios[i], ems[j], r.Fy / muN, want / muN, mom / muN);
                RT_REL(r.Fy, want, 1e-8);
                RT_REL(r.Fy, mom, 1e-8);
            }
    }
}

/* Consequences of Polach's spin term derived by hand from K_M = -(2/3) e/(1 + e^2)^2: the
 * pure-spin |Fy| peaks at eps_M = 1/sqrt(3), phi = sqrt(3) K_S phi_c/8, with
 * |Fy| = (27 sqrt(3)/384) K_S mu N (1e-12 relative; 0.1 % either side lowers it), and for
 * large eps_M, |Fy| eps_M^3 -> (3/8) K_S mu N (relative correction 2/eps_M^2: 1e-5 at
 * eps_M = 1e3, 1e-9 at 1e6). */
static void test_pure_spin_peak_and_asymptote(void) {
    wrCreepDef d = caseDef(WR_CREEP_POLACH, 2.0);
    double ks = polachKS(&d), pc = phiCrit(&d), muN = d.mu * d.N;
    double pp = sqrt(3.0) * ks / 8.0 * pc;
    double f0 = run(&d, 0, 0, pp).Fy, fm = run(&d, 0, 0, 0.999 * pp).Fy,
           fp = run(&d, 0, 0, 1.001 * pp).Fy;
    printf("  peak at %.4f phi_c: |Fy|/muN = %.6f (27 sqrt(3) K_S/384 = %.6f)\n", pp / pc,
           -f0 / muN, 27.0 * sqrt(3.0) * ks / 384.0);
    RT_REL(-f0, 27.0 * sqrt(3.0) / 384.0 * ks * muN, 1e-12);
    RT_CHECK(fabs(fm) < fabs(f0) && fabs(fp) < fabs(f0));
    const double ems[2] = {1e3, 1e6}, tol[2] = {1e-5, 1e-9};
    for (int i = 0; i < 2; i++) {
        double phi = 3.0 * ks * ems[i] / 8.0 * pc; /* eps_M = 8 phi/(3 K_S phi_c) */
        double fy = run(&d, 0, 0, phi).Fy;
        printf("  eps_M = %.0e: |Fy| eps_M^3/(K_S mu N) = %.10f (3/8)\n", ems[i],
               -fy * pow(ems[i], 3) / (ks * muN));
        RT_REL(-fy * pow(ems[i], 3), 3.0 / 8.0 * ks * muN, tol[i]);
    }
}

/* Finite, WR_OK and |(Fx, Fy)| <= mu N (1 + 1e-12) for spin up to 1e8 phi_c, with and without
 * xi and eta, and for loads down to 1e-300 N with a, b held fixed (a caller that does not
 * update the ellipse).  Before the reduced K_M the printed form gave |Fy| = 2.8 mu N at
 * N = 1e-12 N and phi = 1 1/m, and NaN for N <= 1e-200 N.  A spin whose linear-theory force
 * overflows is refused with WR_ENAN and a message. */
static void test_bounded_extreme(void) {
    wrCreepDef d = caseDef(WR_CREEP_POLACH, 1.5);
    double pc = phiCrit(&d), worst = 0.0;
    for (int e = 0; e <= 16; e++)
        for (int c = 0; c < 3; c++) {
            double phi = pow(10.0, 0.5 * e) * pc;
            double xi = c == 1 ? 2e-3 : 0.0, eta = c == 2 ? -1e-3 : 0.0;
            wrCreepResult r = run(&d, xi, eta, phi);
            double f = hypot(r.Fx, r.Fy) / (d.mu * d.N);
            RT_CHECK(isfinite(r.Fx) && isfinite(r.Fy) && isfinite(r.Mz));
            if (f > worst) worst = f;
        }
    printf("  spin up to 1e8 phi_c: max |F|/(mu N) = %.6f\n", worst);
    RT_CHECK(worst <= 1.0 + 1e-12);
    const double Ns[6] = {1e-3, 1e-9, 1e-12, 1e-15, 1e-200, 1e-300};
    for (int i = 0; i < 6; i++) {
        wrCreepDef dn = wrDefaultCreepDef();
        dn.method = WR_CREEP_POLACH;
        dn.N = Ns[i];
        wrCreepResult r = run(&dn, 0, 0, 1.0);
        double f = hypot(r.Fx, r.Fy) / (dn.mu * dn.N);
        printf("  N = %.0e N, phi = 1 1/m: |F|/(mu N) = %.3e\n", Ns[i], f);
        RT_CHECK(isfinite(f) && f <= 1.0 + 1e-12);
    }
    wrCreepage c = wrDefaultCreepage();
    c.phi = 1e308; /* G (ab)^1.5 C23 phi overflows */
    wrCreepResult r;
    char err[WR_ERR_MAX] = "";
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_ENAN);
    RT_CHECK(strstr(err, "polach") != NULL);
}

/* Largest pure-spin |Fy| over phi = 0.3 .. 4 phi_c (step 0.01 phi_c) of Polach and of this
 * library's FASTSIM (Kalker 1982, fastsim.c, 60 x 60) with its two traction bounds: the
 * parabolic one (Kalker 1982) and the elliptic one (Hertz pressure, as Polach assumes).
 * Plausibility criterion: Polach's maximum lies in the band the two FASTSIM variants span,
 * with a 1 % margin for FASTSIM's discretisation (no exact-theory figure is at hand).
 * Beyond the maximum Polach's force falls as eps_M^-3 and FASTSIM's slowly: the ratio at
 * 3 .. 50 phi_c is printed, not asserted (a property of Polach's formula, see polach.c). */
static void test_spin_maximum_vs_fastsim(void) {
    const double ratios[5] = {0.2, 0.5, 1.0, 2.0, 5.0};
    for (int i = 0; i < 5; i++) {
        wrCreepDef dp = caseDef(WR_CREEP_POLACH, ratios[i]);
        wrCreepDef df = caseDef(WR_CREEP_FASTSIM, ratios[i]);
        df.nx = df.ny = 60;
        double pc = phiCrit(&dp), muN = dp.mu * dp.N;
        double mp = 0.0, mf[2] = {0.0, 0.0};
        for (int q = 30; q <= 400; q++) {
            double phi = 0.01 * q * pc;
            mp = fmax(mp, fabs(run(&dp, 0, 0, phi).Fy));
            for (int bnd = 0; bnd < 2; bnd++) {
                df.bound = bnd == 0 ? WR_BOUND_PARABOLIC : WR_BOUND_ELLIPTIC;
                mf[bnd] = fmax(mf[bnd], fabs(run(&df, 0, 0, phi).Fy));
            }
        }
        printf("  a/b = %.1f max |Fy|/muN: Polach %.4f FASTSIM parabolic %.4f elliptic %.4f\n",
               ratios[i], mp / muN, mf[0] / muN, mf[1] / muN);
        RT_CHECK(mp <= 1.01 * mf[0] && mp >= 0.99 * mf[1]);
        if (ratios[i] != 2.0) continue;
        df.bound = WR_BOUND_PARABOLIC;
        const double lv[4] = {3.0, 5.0, 10.0, 50.0};
        for (int l = 0; l < 4; l++) {
            double fp = run(&dp, 0, 0, lv[l] * pc).Fy, ff = run(&df, 0, 0, lv[l] * pc).Fy;
            printf("    phi = %4.0f phi_c: Fy/muN Polach %.4f FASTSIM %.4f ratio %.3f\n", lv[l],
                   fp / muN, ff / muN, fp / ff);
            RT_CHECK(fabs(fp) <= muN && fabs(ff) <= muN);
        }
    }
}

int main(int argc, char **argv) {
    RT_RUN(test_pure_spin_kalker_linear);
    RT_RUN(test_combined_kalker_linear);
    RT_RUN(test_km_published_form);
    RT_RUN(test_pure_spin_peak_and_asymptote);
    RT_RUN(test_bounded_extreme);
    RT_RUN(test_spin_maximum_vs_fastsim);
    return rtFinish();
}
