/* polach.c - Polach's closed-form creep forces with his spin term.
 *
 * Sources: O. Polach, "A fast wheel-rail forces calculation computer code", Vehicle System
 * Dynamics 33 suppl. (1999) 728-739 [P99] (the method, the spin term and its FORTRAN listing);
 * O. Polach, "Creep forces in simulations of traction vehicles running on adhesion limit",
 * Wear 258 (2005) 992-1000 [P05] (the reduction factors kA, kS, which P05 takes with
 * kS <= kA <= 1; kA = kS = 1 is P99; P05's slip-velocity dependent friction is not modelled
 * here, mu is constant).  Neither paper's text was at hand: the formulas below are the ones
 * this file's first author wrote down, checked against each other, against Kalker's linear
 * theory, against their derivation and against two public implementations read for the
 * purpose; the printed equation numbers could not be checked, so they are labelled (P1) ..
 * (P9).  Kalker sign convention of wr_creep.h (forces oppose the creepage); eta and phi add
 * in the linear theory (Fy = -G ab C22 eta - G (ab)^1.5 C23 phi), as Polach's s_y and psi do,
 * so his s_y + psi a is eta + phi a, and (P7) carries the sign that makes its small-spin
 * limit -G (ab)^1.5 C23 phi (the form "-(9/16) ..." belongs to forces along the creepage).
 *
 *   (P1) s_yC = eta + phi a  if |eta + phi a| > |eta|, else eta   [P99: spin counts only where
 *        it raises the lateral creepage.  One public implementation has the test reversed;
 *        that gives s_C = 0 and no force at all for pure spin, against (P7)'s linear limit]
 *   (P2) s_C = sqrt(xi^2 + s_yC^2),  s = sqrt(xi^2 + eta^2)
 *   (P3) C_jj = sqrt((C11 xi/s)^2 + (C22 eta/s)^2)              [P99, with C = 3 G C_jj/(8 a)]
 *   (P4) eps = (2/3) C pi a^2 b s_C/(mu N) = G pi a b C_jj s_C/(4 mu N)   [P99; wheel_rail.md]
 *   (P5) F = (2 mu N/pi) (kA eps/(1 + (kA eps)^2) + arctan(kS eps))  [P05; kA = kS = 1: P99]
 *   (P6) K_S = 1 + 6.3 (1 - exp(-a/b)),
 *        eps_M = (8/3) G b sqrt(ab) C23 s_C/(K_S mu N)                          [P99]
 *   (P7) F_yS = (9/16) a mu N K_M K_S phi/s_C                                   [P99]
 *   (P8) K_M = |eps_M| (d^3/3 - d^2/2 + 1/6) - sqrt((1 - d^2)^3)/3,
 *        d = (eps_M^2 - 1)/(eps_M^2 + 1)                                        [P99]
 *   (P9) Fx = -F xi/s_C,  Fy = -F eta/s_C + F_yS                                [P99]
 *
 * (P8) is the first moment, int_{-1}^{1} x t(x) dx, of the traction profile behind (P5),
 * t = min(eps (1 - x), sqrt(1 - x^2)) (adhesion from the leading edge x = 1 down to d, slip
 * below); its zeroth moment is (P5)'s eps/(1 + eps^2) + arctan eps.  With 1 - d = 2/(1 +
 * eps_M^2) the expression reduces exactly to
 *        K_M = -(2/3) eps_M/(1 + eps_M^2)^2,   hence   F_yS = -G (ab)^1.5 C23 phi/(1 + eps_M^2)^2,
 * Kalker's linear spin force divided by (1 + eps_M^2)^2.  That form is used: the printed one
 * cancels to O(eps_M^-3) out of O(1) terms (at eps_M = 1e5 it is wrong by four orders, and it
 * gave |Fy| = 2.8 mu N at N = 1e-12 N, phi = 1 1/m with fixed a, b), and eps_M^2 overflowing
 * gave NaN.  Consequences of Polach's form, not of this code: the pure-spin force peaks at
 * eps_M = 1/sqrt(3) with |Fy| = (27 sqrt(3)/384) K_S mu N (0.785 mu N at a/b = 2) and then
 * falls as eps_M^-3, much faster than FASTSIM's (test_polach.c prints both).
 *
 * eps_M is taken with s_C, as this file's first author recalled P99; the two public
 * implementations read while checking it use |s_yC| there instead (P99's text was not at
 * hand).  s_C keeps Kalker's linear theory exact for xi with spin (|s_yC| would scale the
 * small-creepage spin force by |s_yC|/s_C); test_polach.c pins that limit.  C_jj for pure
 * spin (s = 0) is never used: it multiplies xi = eta = 0.  Polach gives no spin moment: Mz
 * is the linear-theory moment scaled by |F|/|F_linear| (see wr_creep.h). */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>

/* x/(1 + x^2) for x >= 0 without overflow of x^2 (x may be +inf when mu N is tiny) */
static double ratioSat(double x) { return x > 1.0 ? 1.0 / (x + 1.0 / x) : x / (1.0 + x * x); }

/* Unchecked: the caller ran wrCreepDefValidate with the Polach fields and looked k up. */
wrStatus wr_creep_polach_kernel(const wrCreepDef *d, const wrCreepage *c, const wrKalkerCoeffs *kc,
                                wrCreepResult *r, char *err, size_t errSize) {
    wr_creep_linear_kernel(d, c, kc, r);
    double fxl = r->Fx, fyl = r->Fy, mzl = r->Mz;
    r->Fx = r->Fy = r->Mz = r->slipFraction = 0.0;
    r->warnings = 0u; /* saturated: nothing beyond friction */
    if (!isfinite(fxl) || !isfinite(fyl) || !isfinite(mzl)) {
        wr_set_error(err, errSize,
                     "polach: the linear-theory force overflows for the creepage (%g, %g, "
                     "%g 1/m)",
                     c->xi, c->eta, c->phi);
        return WR_ENAN;
    }
    double muN = d->mu * d->N;
    double a = d->a, b = d->b;
    /* (P1), (P2) */
    double syc = fabs(c->eta + c->phi * a) > fabs(c->eta) ? c->eta + c->phi * a : c->eta;
    double sc = hypot(c->xi, syc);
    if (muN <= 0.0 || sc == 0.0) return WR_OK;
    const wrKalkerCoeffs k = *kc;
    double s = hypot(c->xi, c->eta);
    /* (P3): C22 for s = 0 is a placeholder, F is multiplied by xi = eta = 0 then */
    double cjj = s > 0.0 ? hypot(k.c11 * c->xi / s, k.c22 * c->eta / s) : k.c22;
    /* (P4), (P5): force of the resultant creepage */
    double eps = d->G * M_PI * a * b * cjj * sc / (4.0 * muN);
    double F = 2.0 * muN / M_PI * (ratioSat(d->polachKA * eps) + atan(d->polachKS * eps));
    /* (P6)-(P8): lateral force of the spin, K_M in its exact reduced form */
    double ks = 1.0 + 6.3 * (1.0 - exp(-a / b));
    double em = 8.0 / 3.0 * d->G * b * sqrt(a * b) * k.c23 * sc / (ks * muN);
    double q = em > 1.0 ? 1.0 / em : em; /* em/(1 + em^2)^2 = q^3/(1 + q^2)^2 with q = 1/em */
    double q2 = (1.0 + q * q) * (1.0 + q * q);
    double km = -2.0 / 3.0 * (em > 1.0 ? q * q * q / q2 : q / q2);
    /* phi/s_C <= 2/a by (P1), so F_yS stays finite */
    double fys = 9.0 / 16.0 * a * muN * km * ks * (c->phi / sc);
    /* (P9) */
    r->Fx = -F * c->xi / sc;
    r->Fy = -F * c->eta / sc + fys;
    double flin = hypot(fxl, fyl);
    double fpol = hypot(r->Fx, r->Fy);
    r->Mz = flin > 0.0 ? mzl * (fpol / flin) : mzl;
    r->slipFraction = fpol / muN;
    return WR_OK;
}

wrStatus wrCreepPolach(const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r, char *err,
                       size_t errSize) {
    /* kA and kS are checked whatever def->method says */
    wrKalkerCoeffs k;
    wrStatus st = wr_creep_prepare("wrCreepPolach", WR_CREEP_POLACH, d, c, r, &k, err, errSize);
    if (st != WR_OK) return st;
    return wr_creep_polach_kernel(d, c, &k, r, err, errSize);
}
