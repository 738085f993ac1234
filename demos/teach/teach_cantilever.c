/* teach_cantilever.c - an ANCF cantilever against Euler-Bernoulli beam theory.
 *
 * Shows: the ancf/ API end to end (mesh, one wire, a clamped node, a point force or gravity,
 * the static Newton solver) on a steel beam of square section clamped at x = 0.
 *  1. A small tip load P (P L^2 / E I = 1e-3): the tip deflection against Euler-Bernoulli's
 *     P L^3 / (3 E I) for 1, 2, 4 .. elements.  The reader should see agreement to 1e-7 (the
 *     geometric nonlinearity of the small load) at every count and along the whole beam: the ANCF
 * cable element interpolates the position by cubic Hermite polynomials, and the exact deflection P
 * x^2 (3 L - x) / (6 E I) is itself a cubic.
 *  2. Its own weight as a uniform load q (q L^3 / E I = 1e-3) against q L^4 / (8 E I): the
 *     tip (a node) is again exact to round-off - Hermite cubic beam elements with consistent
 *     loads are exact at the nodes (Tong 1969) - but between the nodes the exact quartic
 *     q x^2 (6 L^2 - 4 L x + x^2) / (24 E I) is only approached: the largest error along the
 *     beam (200 points) falls by 16 per doubling of the elements (order 4).
 *  3. A large tip load (P L^2 / E I = 3 by default) reached in steps: the linear theory
 *     predicts a tip drop of L (the tip would move straight down by the beam's length), the
 *     geometrically exact ANCF beam bends into Euler's elastica and drops 0.60325 L
 *     (Bisshopp & Drucker 1945, the inextensible elastica) while its tip moves back by
 *     0.25442 L: linear theory overestimates the drop by 66 %.
 * Plot (cantilever.png): left, tip drop against load with the linear line; right, the largest
 * error along the beam of both small-load cases, relative to the tip deflection, against the
 * number of elements (log-log).
 * Files: convergence.csv, loadpath.csv, cantilever.gp, cantilever.png. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ancf.h"
#include "teach.h"

static const char *kHelp =
    "teach_cantilever - an ANCF cantilever (a clamped steel beam of square section) bending\n"
    "        under a tip load and under its own weight, against Euler-Bernoulli's\n"
    "        P L^3 / (3 E I) and q L^4 / (8 E I) for growing element counts, and under a large\n"
    "        tip load where the linear theory fails.  SI units.\n"
    "\n"
    "usage: teach_cantilever [options]\n"
    "  --length M       beam length, m, [0.1, 100]                        (default 2)\n"
    "  --young PA       Young's modulus, Pa, [1e6, 1e13]                  (default 2.07e11)\n"
    "  --side M         side of the square section, m, [1e-3, 1], at most --length / 10\n"
    "                   (a slender beam: Euler-Bernoulli ignores shear)   (default 0.1)\n"
    "  --elements N     largest element count of the convergence table, 1 .. 64, doubled\n"
    "                   from 1                                            (default 32)\n"
    "  --load-ratio K   the large tip load as P L^2 / (E I), [0.01, 10]  (default "
    "3)\n" TEACH_OUTPUT_HELP
    "Prints the tables and the figures; writes convergence.csv, loadpath.csv, cantilever.gp\n"
    "and (with gnuplot) cantilever.png into the run folder.\n"
    "\n";

static void usage(FILE *f) { fputs(kHelp, f); }

enum { O_LENGTH, O_YOUNG, O_SIDE, O_ELEMENTS, O_RATIO, O_OUT, O_FORCE, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"length", 1},   {"young", 1},      {"side", 1},
                                            {"elements", 1}, {"load-ratio", 1}, {"out", 1},
                                            {"force", 0}};

#define SMALL_RATIO 1e-3      /* P L^2 / EI and q L^3 / EI of the linear cases: deflection 3e-4 L */
#define PATH_STEPS 12         /* solves of the load path */
#define ELASTICA_DROP 0.60325 /* tip drop / L at P L^2 / EI = 3, Bisshopp & Drucker 1945 */
#define ELASTICA_BACK 0.25442 /* tip pull-back / L there (same source) */

typedef struct Beam {
    double L, E, side, ratio;
    int maxElements;
} Beam;

/* The tip displacement (u along x, w along z) of the beam with ne elements under a tip force
 * P (downward) or, when P = 0, under its weight q per length, and (maxErr not NULL) the
 * largest |deflection - Euler-Bernoulli's| over 200 points, relative to Euler-Bernoulli's
 * tip deflection; 1 on success (else printed). */
static int solve(const Beam *b, int ne, double P, double q, int steps, double u[2],
                 double *maxErr) {
    char err[ANCF_ERR_MAX];
    double x[65], z[65];
    for (int k = 0; k <= ne; k++) {
        x[k] = b->L * k / ne;
        z[k] = 0.0;
    }
    const double g = 9.81, A = b->side * b->side;
    ancfMesh *m = NULL;
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = ne + 1;
    wd.x = x;
    wd.z = z;
    wd.material.EA = b->E * A;
    wd.material.EI = b->E * A * A / 12.0;            /* I = side^4 / 12 */
    wd.material.rhoA = P > 0.0 ? 7850.0 * A : q / g; /* the weight is the load when P = 0 */
    int w = -1;
    ancfPoint tip = {0, b->L};
    ancfStatus st = ancfMeshCreate(&m, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshSetGravity(m, P > 0.0 ? 0.0 : g, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshAddWire(m, &wd, &w, err, sizeof err);
    if (st == ANCF_OK)
        st = ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, sizeof err);
    if (st == ANCF_OK && P > 0.0)
        st = ancfMeshAddPointForce(m, tip, 0.0, -P, NULL, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshFinalize(m, err, sizeof err);
    if (st == ANCF_OK) {
        ancfStaticDef sd = ancfDefaultStaticDef();
        sd.loadSteps = steps;
        sd.tolResidual = 1e-9 * (P > 0.0 ? P : q * b->L); /* moves the tip by ~1e-9 of it */
        sd.tolStep = 1e-13 * b->L;
        st = ancfStaticSolve(m, &sd, NULL, err, sizeof err);
    }
    double r[2] = {NAN, NAN};
    if (st == ANCF_OK) st = ancfWireEval(m, tip, r, NULL, NULL, err, sizeof err);
    if (st != ANCF_OK) fprintf(stderr, "teach_cantilever: %s: %s\n", ancfStatusName(st), err);
    const double EI = wd.material.EI, Lb = b->L;
    for (int i = 0; maxErr && st == ANCF_OK && i <= 200; i++) {
        ancfPoint pt = {w, Lb * i / 200.0};
        double rp[2], xs = pt.s;
        ancfWireEval(m, pt, rp, NULL, NULL, NULL, 0);
        double eb = P > 0.0 ? P * xs * xs * (3 * Lb - xs) / (6 * EI)
                            : q * xs * xs * (6 * Lb * Lb - 4 * Lb * xs + xs * xs) / (24 * EI);
        double tipEb = P > 0.0 ? P * Lb * Lb * Lb / (3 * EI) : q * pow(Lb, 4) / (8 * EI);
        double e = fabs(-rp[1] - eb) / tipEb;
        if (i == 0 || e > *maxErr) *maxErr = e;
    }
    u[0] = r[0] - b->L;
    u[1] = r[1];
    ancfMeshDestroy(m);
    return st == ANCF_OK;
}

static int parseOptions(int argc, char **argv, Beam *b, const char **out, int *force) {
    cliParser p;
    cliParserInit(&p, "teach_cantilever", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        if (teachOutputOption(&p, k, O_OUT, O_FORCE, v, out, force, &ok)) continue;
        switch (k) {
        case O_LENGTH:
            ok = cliParseNumber(&p, k, v, 0.1, 100.0, CLI_CLOSED, &b->L);
            break;
        case O_YOUNG:
            ok = cliParseNumber(&p, k, v, 1e6, 1e13, CLI_CLOSED, &b->E);
            break;
        case O_SIDE:
            ok = cliParseNumber(&p, k, v, 1e-3, 1.0, CLI_CLOSED, &b->side);
            break;
        case O_ELEMENTS:
            ok = cliParseInt(&p, k, v, 1, 64, &b->maxElements);
            break;
        case O_RATIO:
            ok = cliParseNumber(&p, k, v, 0.01, 10.0, CLI_CLOSED, &b->ratio);
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    if (b->side > b->L / 10.0)
        return cliUsageError(&p,
                             "--side %g and --length %g: the beam is not slender, expected "
                             "side <= length / 10",
                             b->side, b->L);
    return -1;
}

enum { F_CONV, F_PATH, F_SCRIPT, F_PNG, F_FILES };
static const char *const kFiles[F_FILES] = {"convergence.csv", "loadpath.csv", "cantilever.gp",
                                            "cantilever.png"};

static void writeScript(FILE *g, const Beam *b) {
    fprintf(g,
            "# teach_cantilever: tip drop against load; convergence of the small-load cases\n"
            "set terminal pngcairo size 1200,500\nset output 'cantilever.png'\n"
            "set datafile separator ','\nset key autotitle columnhead top left\nset grid\n"
            "set multiplot layout 1,2 title 'ANCF cantilever, L = %g m, square %g m, "
            "E = %g Pa'\n",
            b->L, b->side, b->E);
    fprintf(g,
            "set xlabel 'tip load P L^2 / (E I)'\nset ylabel 'tip displacement / L'\n"
            "plot 'loadpath.csv' u 1:($3/%g) w lp pt 7 t 'ANCF: drop', '' u 1:($4/%g) w lp "
            "t 'ANCF: pull-back', '' u 1:($5/%g) w l dt 2 lw 2 t 'linear: P L^3/(3 E I)'\n",
            b->L, b->L, b->L);
    fprintf(g, "set logscale xy\nset format y '10^{%%L}'\nset xlabel 'elements'\nset ylabel "
               "'largest error along the beam / tip deflection'\n"
               "set key top right\nplot 'convergence.csv' u 1:($5+1e-16) w lp pt 7 t "
               "'tip load (exact: a cubic)', '' u 1:($9+1e-16) w lp pt 5 t "
               "'own weight (a quartic): h^4', '' u 1:(abs($8)+1e-16) w lp pt 4 t "
               "'own weight at the tip (a node: exact)'\nunset multiplot\n");
}

int main(int argc, char **argv) {
    Beam b = {2.0, 2.07e11, 0.1, 3.0, 32};
    const char *outDir = NULL;
    int force = 0, rc = parseOptions(argc, argv, &b, &outDir, &force);
    if (rc >= 0) return rc;
    teachOutput out;
    rc = teachOutputPrepare(&out, "teach_cantilever", outDir, force, kFiles, F_FILES);
    if (rc >= 0) return rc;
    const double EI = b.E * pow(b.side, 4) / 12.0, L3 = b.L * b.L * b.L;
    const double P = SMALL_RATIO * EI / (b.L * b.L), q = SMALL_RATIO * EI / L3;
    const double ebTip = P * L3 / (3.0 * EI), ebUniform = q * L3 * b.L / (8.0 * EI);
    printf("(tip: relative error of the tip deflection; along: the largest error over the beam "
           "relative to the tip deflection)\n");
    printf("cantilever L = %g m, square section %g m, E = %g Pa: E I = %.6g N m^2\n", b.L, b.side,
           b.E, EI);
    printf("%8s %14s %10s %10s %14s %10s %10s\n", "elements", "tip load w [m]", "tip", "along",
           "weight w [m]", "tip", "along");
    FILE *f = teachOpen(&out, F_CONV);
    int ok = f != NULL;
    if (ok)
        fprintf(f, "elements,tipload_w_m,tipload_eb_m,tipload_err_rel,"
                   "tipload_maxerr_rel,weight_w_m,weight_eb_m,weight_err_rel,"
                   "weight_maxerr_rel\n");
    double lastTip = NAN, lastUni = NAN;
    int ne = 1;
    for (; ok && ne <= b.maxElements; ne *= 2) {
        double u1[2], u2[2], m1 = NAN, m2 = NAN;
        ok = solve(&b, ne, P, 0.0, 1, u1, &m1) && solve(&b, ne, 0.0, q, 1, u2, &m2);
        if (!ok) break;
        lastTip = -u1[1];
        lastUni = -u2[1];
        double e1 = lastTip / ebTip - 1.0, e2 = lastUni / ebUniform - 1.0;
        printf("%8d %14.7e %+9.4f%% %9.2e %14.7e %+9.4f%% %9.2e\n", ne, lastTip, 100 * e1, m1,
               lastUni, 100 * e2, m2);
        fprintf(f, "%d,%.10e,%.10e,%.6e,%.6e,%.10e,%.10e,%.6e,%.6e\n", ne, lastTip, ebTip, e1, m1,
                lastUni, ebUniform, e2, m2);
    }
    ne /= 2;
    ok = teachClose(&out, f, F_CONV) && ok;
    if (ok) {
        printf("tip load P = %.6g N (P L^2 / E I = %g), %d elements: tip deflection %.7e m, "
               "Euler-Bernoulli P L^3 / (3 E I) %.7e m, %+.4f %%\n",
               P, SMALL_RATIO, ne, lastTip, ebTip, 100 * (lastTip / ebTip - 1));
        printf("uniform load q = %.6g N/m (its weight), %d elements: tip deflection %.7e m, "
               "Euler-Bernoulli q L^4 / (8 E I) %.7e m, %+.4f %%\n",
               q, ne, lastUni, ebUniform, 100 * (lastUni / ebUniform - 1));
    }
    /* the load path to the large load: each point a solve from the straight beam, in as many
     * load steps as the load's ratio needs (one per 0.25 of P L^2 / EI) */
    f = ok ? teachOpen(&out, F_PATH) : NULL;
    ok = ok && f;
    if (ok) fprintf(f, "load_ratio_PL2_over_EI,P_N,tip_drop_m,tip_pullback_m,linear_drop_m\n");
    const int neLarge = ne > 16 ? ne : 16;
    double drop = NAN, back = NAN, linear = NAN;
    for (int k = 1; ok && k <= PATH_STEPS; k++) {
        double ratio = b.ratio * k / PATH_STEPS, Pk = ratio * EI / (b.L * b.L), u[2];
        ok = solve(&b, neLarge, Pk, 0.0, 1 + (int)(4.0 * ratio), u, NULL);
        drop = -u[1];
        back = -u[0];
        linear = Pk * L3 / (3.0 * EI);
        if (ok) fprintf(f, "%.6g,%.8g,%.10e,%.10e,%.10e\n", ratio, Pk, drop, back, linear);
    }
    ok = teachClose(&out, f, F_PATH) && ok;
    if (ok) {
        printf("large tip load P L^2 / E I = %g, %d elements: tip drop %.5f L, pull-back %.5f L; "
               "linear theory %.5f L (%+.1f %% off the ANCF beam)",
               b.ratio, neLarge, drop / b.L, back / b.L, linear / b.L, 100 * (linear / drop - 1));
        if (fabs(b.ratio - 3.0) < 1e-12)
            printf("; elastica %.5f L, %.5f L (Bisshopp & Drucker 1945, inextensible)",
                   ELASTICA_DROP, ELASTICA_BACK);
        printf("\n");
    }
    f = ok ? teachOpen(&out, F_SCRIPT) : NULL;
    if (f) writeScript(f, &b);
    ok = ok && f && teachClose(&out, f, F_SCRIPT);
    ok = teachFinish(&out, ok, force, F_SCRIPT, F_PNG, 1);
    return cliFinishOutput("teach_cantilever", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
