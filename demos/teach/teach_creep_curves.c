/* teach_creep_curves.c - creep-force curves of one wheel-rail contact patch: Kalker's linear
 * theory, FASTSIM and Polach (contact/wr_creep.h).
 *
 * Shows: the longitudinal creep force |Fx| against the longitudinal creepage xi (pure
 * longitudinal slip: eta = phi = 0) for one elliptic patch of semi-axes a (rolling direction)
 * and b, normal force N, friction coefficient mu.  The reader should see
 *  - at small creepage all three on one straight line, Kalker's slope G a b C11 (Kalker 1967,
 *    C11 from Kalker's table for a/b and nu): the patch sticks almost everywhere, the
 *    tangential stress is the linear elastic one (the printed slopes at xi = xi_c / 1000,
 *    xi_c = mu N / (G a b C11) the creepage where the straight line would reach mu N);
 *  - the linear theory going on rising without bound (it knows no friction), while FASTSIM
 *    (Kalker's simplified theory, 1982: the slip zone grows from the trailing edge) and
 *    Polach's closed form (1999: F = (2 mu N / pi) (eps / (1 + eps^2) + atan eps),
 *    eps = (pi / 4) xi / xi_c) bend over and saturate at mu N: the whole patch slides (the
 *    printed forces at the largest creepage against mu N);
 *  - FASTSIM reaching mu N at a finite creepage (3 xi_c with the parabolic traction bound:
 *    full sliding), Polach only approaching it.
 * Plot (creep_curves.png): |Fx| / (mu N) against xi / xi_c, the three methods and the line
 * mu N.  Files: creep_curves.csv, creep_curves.gp, creep_curves.png. */
#include <math.h>
#include <stdio.h>

#include "teach.h"
#include "wr_creep.h"

static const char *kHelp =
    "teach_creep_curves - longitudinal creep force against creepage for one contact patch:\n"
    "        Kalker's linear theory, FASTSIM and Polach; the linear slope at small creepage\n"
    "        and the saturation at mu N.  SI units.\n"
    "\n"
    "usage: teach_creep_curves [options]\n"
    "  --a M          semi-axis along the rolling direction, m, [1e-4, 0.05] (default 6e-3)\n"
    "  --b M          lateral semi-axis, m, [1e-4, 0.05]; a/b in [0.1, 10] (default 4e-3)\n"
    "  --N NEWTON     normal force, N, [1, 1e6]                          (default 1e5)\n"
    "  --mu MU        friction coefficient, [0.01, 1]                    (default 0.3)\n"
    "  --G PA         combined shear modulus, Pa, [1e9, 1e12]            (default 82e9)\n"
    "  --nu NU        Poisson's ratio, [0, 0.5]                          (default 0.28)\n"
    "  --range R      largest creepage as a multiple of xi_c = mu N / (G a b C11),\n"
    "                 [3, 100]                                           (default 10)\n"
    "  --steps N      intervals of the curve, 10 .. 10000                (default "
    "200)\n" TEACH_OUTPUT_HELP
    "Writes creep_curves.csv, creep_curves.gp and (with gnuplot) creep_curves.png into the\n"
    "run folder; `creep --help` explains the quantities and the signs.\n"
    "\n";

static void usage(FILE *f) { fputs(kHelp, f); }

enum { O_A, O_B, O_N, O_MU, O_G, O_NU, O_RANGE, O_STEPS, O_OUT, O_FORCE, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"a", 1},   {"b", 1},    {"N", 1},     {"mu", 1},
                                            {"G", 1},   {"nu", 1},   {"range", 1}, {"steps", 1},
                                            {"out", 1}, {"force", 0}};

#define SMALL_FRACTION 1e-3 /* the slopes are taken at xi_c / 1000: |F| = mu N / 1000 */

enum { F_CSV, F_SCRIPT, F_PNG, F_FILES };
static const char *const kFiles[F_FILES] = {"creep_curves.csv", "creep_curves.gp",
                                            "creep_curves.png"};
static const wrCreepMethod kMethods[3] = {WR_CREEP_LINEAR, WR_CREEP_FASTSIM, WR_CREEP_POLACH};

/* |Fx| of each method at creepage xi; 1 on success (else printed). */
static int forces(const wrCreepDef *def, double xi, double F[3]) {
    char err[256];
    for (int q = 0; q < 3; q++) {
        wrCreepDef d = *def;
        d.method = kMethods[q];
        wrCreepage c = wrDefaultCreepage();
        c.xi = xi;
        wrCreepResult r;
        if (wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) != WR_OK) {
            fprintf(stderr, "teach_creep_curves: %s\n", err);
            return 0;
        }
        F[q] = -r.Fx; /* the force opposes the slip: Fx < 0 for xi > 0 */
    }
    return 1;
}

int main(int argc, char **argv) {
    wrCreepDef def = wrDefaultCreepDef();
    double range = 10.0;
    int steps = 200, force = 0;
    const char *outDir = NULL, *v;
    cliParser p;
    cliParserInit(&p, "teach_creep_curves", usage, kOptions, O_COUNT, argc, argv);
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        if (teachOutputOption(&p, k, O_OUT, O_FORCE, v, &outDir, &force, &ok)) continue;
        switch (k) {
        case O_A:
            ok = cliParseNumber(&p, k, v, 1e-4, 0.05, CLI_CLOSED, &def.a);
            break;
        case O_B:
            ok = cliParseNumber(&p, k, v, 1e-4, 0.05, CLI_CLOSED, &def.b);
            break;
        case O_N:
            ok = cliParseNumber(&p, k, v, 1.0, 1e6, CLI_CLOSED, &def.N);
            break;
        case O_MU:
            ok = cliParseNumber(&p, k, v, 0.01, 1.0, CLI_CLOSED, &def.mu);
            break;
        case O_G:
            ok = cliParseNumber(&p, k, v, 1e9, 1e12, CLI_CLOSED, &def.G);
            break;
        case O_NU:
            ok = cliParseNumber(&p, k, v, 0.0, 0.5, CLI_CLOSED, &def.nu);
            break;
        case O_RANGE:
            ok = cliParseNumber(&p, k, v, 3.0, 100.0, CLI_CLOSED, &range);
            break;
        case O_STEPS:
            ok = cliParseInt(&p, k, v, 10, 10000, &steps);
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    if (!(def.a / def.b >= 0.1 && def.a / def.b <= 10.0))
        return cliUsageError(&p,
                             "--a %g and --b %g: a/b = %g is out of range, expected [0.1, 10] "
                             "(Kalker's table)",
                             def.a, def.b, def.a / def.b);
    wrKalkerCoeffs kc;
    char err[256];
    if (wrKalkerCoefficients(def.a / def.b, def.nu, &kc, err, sizeof err) != WR_OK) {
        fprintf(stderr, "teach_creep_curves: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    teachOutput out;
    int rc = teachOutputPrepare(&out, "teach_creep_curves", outDir, force, kFiles, F_FILES);
    if (rc >= 0) return rc;
    const double slope = def.G * def.a * def.b * kc.c11, muN = def.mu * def.N;
    const double xic = muN / slope, xiMax = range * xic;
    printf("patch a = %g m, b = %g m, N = %g N, mu = %g, G = %g Pa, nu = %g: Kalker C11 = %.4f\n",
           def.a, def.b, def.N, def.mu, def.G, def.nu, kc.c11);
    printf("Kalker's linear slope G a b C11 = %.6g N; saturation creepage xi_c = mu N / "
           "(G a b C11) = %.4e\n",
           slope, xic);
    double Fs[3], Fl[3];
    ok = forces(&def, SMALL_FRACTION * xic, Fs) && forces(&def, xiMax, Fl);
    if (ok) {
        double xs = SMALL_FRACTION * xic;
        printf("slope at xi = %.3e (xi_c / %g): linear %.6g N, FASTSIM %.6g N (%+.3f %%), "
               "Polach %.6g N (%+.3f %%)\n",
               xs, 1.0 / SMALL_FRACTION, Fs[0] / xs, Fs[1] / xs, 100 * (Fs[1] / xs / slope - 1),
               Fs[2] / xs, 100 * (Fs[2] / xs / slope - 1));
        printf("saturation at xi = %.4e (%g xi_c): FASTSIM %.6g N (%+.3f %%), Polach %.6g N "
               "(%+.3f %%) of mu N = %.6g N; linear %.6g N (%.1f mu N)\n",
               xiMax, range, Fl[1], 100 * (Fl[1] / muN - 1), Fl[2], 100 * (Fl[2] / muN - 1), muN,
               Fl[0], Fl[0] / muN);
    }
    FILE *f = ok ? teachOpen(&out, F_CSV) : NULL;
    ok = ok && f;
    if (ok) fprintf(f, "xi_-,xi_over_xic_-,linear_Fx_N,fastsim_Fx_N,polach_Fx_N,muN_N\n");
    for (int i = 0; ok && i <= steps; i++) {
        double xi = xiMax * i / steps, F[3];
        ok = forces(&def, xi, F);
        if (ok) fprintf(f, "%.6e,%.6f,%.6g,%.6g,%.6g,%.6g\n", xi, xi / xic, F[0], F[1], F[2], muN);
    }
    ok = teachClose(&out, f, F_CSV) && ok;
    FILE *g = ok ? teachOpen(&out, F_SCRIPT) : NULL;
    if (g)
        fprintf(g,
                "# teach_creep_curves: |Fx| / (mu N) against xi / xi_c\n"
                "set terminal pngcairo size 900,600\nset output 'creep_curves.png'\n"
                "set datafile separator ','\nset grid\nset key bottom right\n"
                "set title 'longitudinal creep force, a = %g mm, b = %g mm, N = %g kN, mu = %g "
                "(xi_c = %.3g)'\nset xlabel 'creepage xi / xi_c'\n"
                "set ylabel '|Fx| / (mu N)'\nset yrange [0:1.3]\n"
                "plot 'creep_curves.csv' skip 1 u 2:($3/$6) w l dt 2 lw 2 t 'Kalker linear', "
                "'' skip 1 u 2:($4/$6) w l lw 2 t 'FASTSIM', '' skip 1 u 2:($5/$6) w l lw 2 "
                "t 'Polach', 1 w l lc rgb 'black' t 'mu N'\n",
                1e3 * def.a, 1e3 * def.b, 1e-3 * def.N, def.mu, xic);
    ok = ok && g && teachClose(&out, g, F_SCRIPT);
    ok = teachFinish(&out, ok, force, F_SCRIPT, F_PNG, 1);
    return cliFinishOutput("teach_creep_curves", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
