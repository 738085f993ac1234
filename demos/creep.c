/* creep.c - creep forces of a wheel-rail contact by any method, as single values or as a
 * creep curve (CSV), from the command line.  `creep --help` explains the quantities.
 *
 * Shows: the chain Hertz (optional, from curvatures) -> Kalker coefficients -> creep forces
 * with linear theory, FASTSIM, Polach and Shen-Hedrick-Elkins behind wrCreepForces.
 * Sections: options, Hertz, single evaluation or sweep, output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "wr_creep.h"
#include "wr_hertz.h"

static const char *kHelp =
    "creep - tangential wheel-rail contact forces (Kalker linear theory, FASTSIM, Polach,\n"
    "        Shen-Hedrick-Elkins) for one contact ellipse.  SI units throughout.\n"
    "\n"
    "usage: creep [options]                       one `name value unit` line per result\n"
    "       creep --sweep xi --from 0 --to 0.01 --steps 50 [options]   a creep curve as CSV\n"
    "\n"
    "Contact patch (either the semi-axes, or curvatures for Hertz; not both):\n"
    "  --a M          semi-axis along the rolling direction, m, [1e-6, 1]   (default 6e-3)\n"
    "  --b M          lateral semi-axis, m, [1e-6, 1]; a/b in [0.1, 10]     (default 4e-3)\n"
    "  --A K --B K    principal relative curvatures, 1/m, [1e-4, 1e4]: A along the rolling\n"
    "                 direction, B lateral (A = (1/r + rail)/2, B = (wheel + rail profile\n"
    "                 curvature)/2, convex positive).  Together; then a and b come from Hertz\n"
    "                 with N, E, nu (nu < 0.5), and must fit the ranges of --a, --b (both\n"
    "                 ends, and a/b); Hertz also prints Estar, penetration, contact_stiffness\n"
    "                 and peak_pressure.\n"
    "  --E PA         Young's modulus of wheel and rail for Hertz (with --A/--B only), Pa,\n"
    "                 [2e6, 1.5e13]                                        (default 210e9)\n"
    "  --N NEWTON     normal force, N, [0, 1e7]                            (default 1e5)\n"
    "Material and friction:\n"
    "  --G PA         combined shear modulus, Pa, [1e6, 1e13]              (default 82e9)\n"
    "  --nu NU        Poisson's ratio, [0, 0.5]                            (default 0.28)\n"
    "  --mu MU        friction coefficient, [0, 10]                        (default 0.3)\n"
    "Creepages (rigid slip of the WHEEL relative to the RAIL divided by the rolling speed V):\n"
    "  --xi X         longitudinal, (v_wheel - v_rail).t1 / V, -, [-1, 1]: > 0 when the wheel\n"
    "                 is braked (its contact point slides forward)        (default 0)\n"
    "  --eta Y        lateral, (v_wheel - v_rail).t2 / V, -, [-1, 1]       (default 0)\n"
    "  --phi P        spin, (w_wheel - w_rail).n / V, 1/m, [-100, 100]     (default 0)\n"
    "Method:\n"
    "  --method M     linear | fastsim | polach | she | all                 (default fastsim)\n"
    "  --nx N --ny N  FASTSIM grid: elements per strip, strips, 1 .. 1000  (default 20 20)\n"
    "  --bound B      FASTSIM traction bound: parabolic (Kalker 1982, default) | elliptic\n"
    "  --ka K --ks K  Polach (2005) reduction factors in (0, 1]             (default 1 1)\n"
    "  --map          also print FASTSIM's adhesion (.) / slip (S) map, rolling toward the left\n"
    "  --timing       also print the cost of one call in microseconds (median of 21 batches\n"
    "                 after a warm-up, CLOCK_MONOTONIC; a rough figure on a shared machine)\n"
    "  --nx, --ny, --bound and --map need --method fastsim or all; --ka, --ks polach or all.\n"
    "Creep curve:\n"
    "  --sweep C      sweep creepage C = xi | eta | phi (others held) and print CSV; not with\n"
    "                 --map, --timing or the option of C itself\n"
    "  --from X --to Y --steps N   its range, within C's range, and number of intervals,\n"
    "                 1 .. 100000 (default 0 .. 0.01, 40); only with --sweep\n"
    "Bad input prints only its error, before any result.  Warnings of the creep call\n"
    "(wr_common.h; e.g. WR_WARN_CREEP_BEYOND_FRICTION: the linear theory's force exceeds\n"
    "mu N) go to stderr after the results, one line each: `creep: warning NAME (METHOD)`,\n"
    "with a sweep `creep: warning NAME (METHOD, K of M rows)`; stdout stays the results.\n"
    "\n";

/* the help in two parts: ISO C's string length limit */
static const char *kHelpSigns =
    "Signs: t1 along the rail in the rolling direction, t2 lateral, n the contact normal into\n"
    "the wheel (t1 x t2 = n).  Forces are those of the rail ON THE WHEEL and oppose the slip:\n"
    "Fx = -G a b C11 xi, Fy = -G a b C22 eta - G (ab)^1.5 C23 phi, Mz = G (ab)^1.5 C23 eta\n"
    "- G (ab)^2 C33 phi in the linear limit (Kalker).  The saturation creepage\n"
    "xi_c = mu N / (a b G C11) marks where the linear force would reach mu N; FASTSIM, Polach\n"
    "and SHE stay below mu N.  Polach and SHE give no spin moment of their own: their Mz is\n"
    "the linear one scaled by the force's saturation factor.\n"
    "\n"
    "Examples:\n"
    "  creep --xi 1e-3 --method all\n"
    "  creep --A 1.086 --B 1.667 --N 1e4 --eta 3e-4 --phi 0.3 --map      (S1002/UIC60-like)\n"
    "  creep --sweep xi --from 0 --to 0.01 --steps 40 --method all > curve.csv\n"
    "\n";

static void usage(FILE *f) {
    fputs(kHelp, f);
    fputs(kHelpSigns, f);
}

/* ---- options ---- */

enum {
    O_A_SEMI,
    O_B_SEMI,
    O_A_CURV,
    O_B_CURV,
    O_E,
    O_N,
    O_G,
    O_NU,
    O_MU,
    O_XI,
    O_ETA,
    O_PHI,
    O_METHOD,
    O_NX,
    O_NY,
    O_BOUND,
    O_KA,
    O_KS,
    O_MAP,
    O_TIMING,
    O_SWEEP,
    O_FROM,
    O_TO,
    O_STEPS,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {
    {"a", 1},      {"b", 1},      {"A", 1},     {"B", 1},     {"E", 1},   {"N", 1},
    {"G", 1},      {"nu", 1},     {"mu", 1},    {"xi", 1},    {"eta", 1}, {"phi", 1},
    {"method", 1}, {"nx", 1},     {"ny", 1},    {"bound", 1}, {"ka", 1},  {"ks", 1},
    {"map", 0},    {"timing", 0}, {"sweep", 1}, {"from", 1},  {"to", 1},  {"steps", 1}};

/* Ranges of the options: the library's documented ranges (wr_creep.h, wr_hertz.h) where it
 * gives both ends; where it leaves an end open (G > 0, N >= 0, mu >= 0, finite creepages),
 * a bound far outside wheel-rail contact that keeps every product finite. */
#define CREEP_AXIS_MAX 1.0  /* semi-axis, m: a contact patch of 2 m is no wheel on a rail */
#define CREEP_CURV_MIN 1e-4 /* curvatures A, B, 1/m: B/A stays within Hertz's [1e-8, 1e8] */
#define CREEP_CURV_MAX 1e4
#define CREEP_N_MAX 1e7        /* normal force, N: 1000 t on one wheel */
#define CREEP_MU_MAX 10.0      /* friction coefficient: 0.1 wet .. 0.5 dry rail */
#define CREEP_SLIP_MAX 1.0     /* |xi|, |eta|: sliding at the rolling speed ends rolling */
#define CREEP_SPIN_MAX 100.0   /* |phi|, 1/m: sin(gamma)/r is < 5 1/m on flanges */
#define CREEP_STEPS_MAX 100000 /* intervals of a creep curve */

static const char *const kMethodNames[] = {"linear", "fastsim", "polach", "she", "all"};
static const wrCreepMethod kMethodOf[] = {WR_CREEP_LINEAR, WR_CREEP_FASTSIM, WR_CREEP_POLACH,
                                          WR_CREEP_SHE, WR_CREEP_FASTSIM};
static const char *const kBoundNames[] = {"parabolic", "elliptic"};
static const wrTractionBound kBoundOf[] = {WR_BOUND_PARABOLIC, WR_BOUND_ELLIPTIC};
static const char *const kSweepNames[] = {"xi", "eta", "phi"};

typedef struct opts {
    wrCreepDef def;
    wrCreepage c;
    double A, B, E;
    int haveA, all, map, time;
    int sweep; /* -1: none, else 0 xi, 1 eta, 2 phi */
    double from, to;
    int steps;
} opts;

/* Option-level checks that involve several options; 0 when all is well (else printed). */
static int checkCombinations(const cliParser *p, const opts *o, int method) {
    const char *semi = "give the semi-axes --a --b or the curvatures --A --B for Hertz";
    const char *sweepOnly = "it sets the range of a creep curve";
    if (cliConflicts(p, O_A_SEMI, O_A_CURV, semi) || cliConflicts(p, O_A_SEMI, O_B_CURV, semi) ||
        cliConflicts(p, O_B_SEMI, O_A_CURV, semi) || cliConflicts(p, O_B_SEMI, O_B_CURV, semi) ||
        cliRequires(p, O_A_CURV, O_B_CURV, "Hertz needs both curvatures") ||
        cliRequires(p, O_B_CURV, O_A_CURV, "Hertz needs both curvatures") ||
        cliRequires(p, O_E, O_A_CURV, "Young's modulus is used only by Hertz") ||
        cliRequires(p, O_FROM, O_SWEEP, sweepOnly) || cliRequires(p, O_TO, O_SWEEP, sweepOnly) ||
        cliRequires(p, O_STEPS, O_SWEEP, sweepOnly) ||
        cliConflicts(p, O_MAP, O_SWEEP, "the slip map belongs to a single evaluation") ||
        cliConflicts(p, O_TIMING, O_SWEEP, "timing belongs to a single evaluation"))
        return 1;
    int fastsim = method == 1 || method == 4, polach = method == 2 || method == 4;
    const int fastsimOnly[] = {O_MAP, O_NX, O_NY, O_BOUND}, polachOnly[] = {O_KA, O_KS};
    for (int i = 0; i < 4; i++)
        if (cliGiven(p, fastsimOnly[i]) && !fastsim)
            return cliUsageError(p,
                                 "--%s and --method %s cannot be used together: --%s is a "
                                 "FASTSIM option (--method fastsim or all)",
                                 kOptions[fastsimOnly[i]].name, kMethodNames[method],
                                 kOptions[fastsimOnly[i]].name);
    for (int i = 0; i < 2; i++)
        if (cliGiven(p, polachOnly[i]) && !polach)
            return cliUsageError(p,
                                 "--%s and %s--method %s cannot be used together: --%s is a "
                                 "Polach option (--method polach or all)",
                                 kOptions[polachOnly[i]].name,
                                 cliGiven(p, O_METHOD) ? "" : "the default ", kMethodNames[method],
                                 kOptions[polachOnly[i]].name);
    if (o->sweep >= 0 && cliGiven(p, O_XI + o->sweep))
        return cliUsageError(p, "--%s and --sweep %s cannot be used together: the sweep sets %s",
                             kSweepNames[o->sweep], kSweepNames[o->sweep], kSweepNames[o->sweep]);
    if (o->haveA && !(o->def.nu < 0.5))
        return cliUsageError(p, "--nu %g with --A/--B: Hertz needs nu in [0, 0.5)", o->def.nu);
    if (!o->haveA && !(o->def.a / o->def.b >= 0.1 && o->def.a / o->def.b <= 10.0))
        return cliUsageError(p,
                             "--a %g and --b %g: a/b = %g is out of range, expected [0.1, 10] "
                             "(Kalker's table)",
                             o->def.a, o->def.b, o->def.a / o->def.b);
    return 0;
}

/* Parses the options into o; returns -1 to go on, else the exit code. */
static int parseOptions(int argc, char **argv, opts *o) {
    cliParser p;
    cliParserInit(&p, "creep", usage, kOptions, O_COUNT, argc, argv);
    const char *v, *fromText = NULL, *toText = NULL;
    const double slip = CREEP_SLIP_MAX, spin = CREEP_SPIN_MAX;
    int method = 1, choice = 0, ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_A_SEMI:
            ok = cliParseNumber(&p, k, v, WR_CREEP_SEMI_AXIS_MIN, CREEP_AXIS_MAX, CLI_CLOSED,
                                &o->def.a);
            break;
        case O_B_SEMI:
            ok = cliParseNumber(&p, k, v, WR_CREEP_SEMI_AXIS_MIN, CREEP_AXIS_MAX, CLI_CLOSED,
                                &o->def.b);
            break;
        case O_A_CURV:
            ok = cliParseNumber(&p, k, v, CREEP_CURV_MIN, CREEP_CURV_MAX, CLI_CLOSED, &o->A);
            o->haveA = 1;
            break;
        case O_B_CURV:
            ok = cliParseNumber(&p, k, v, CREEP_CURV_MIN, CREEP_CURV_MAX, CLI_CLOSED, &o->B);
            break;
        case O_E: /* keeps E* = E / (2 (1 - nu^2)) in Hertz's range for every nu in [0, 0.5) */
            ok = cliParseNumber(&p, k, v, 2.0 * WR_HERTZ_ESTAR_MIN, 1.5 * WR_HERTZ_ESTAR_MAX,
                                CLI_CLOSED, &o->E);
            break;
        case O_N:
            ok = cliParseNumber(&p, k, v, 0.0, CREEP_N_MAX, CLI_CLOSED, &o->def.N);
            break;
        case O_G: /* the physical range of a contact modulus (wr_hertz.h) */
            ok = cliParseNumber(&p, k, v, WR_HERTZ_ESTAR_MIN, WR_HERTZ_ESTAR_MAX, CLI_CLOSED,
                                &o->def.G);
            break;
        case O_NU:
            ok = cliParseNumber(&p, k, v, 0.0, 0.5, CLI_CLOSED, &o->def.nu);
            break;
        case O_MU:
            ok = cliParseNumber(&p, k, v, 0.0, CREEP_MU_MAX, CLI_CLOSED, &o->def.mu);
            break;
        case O_XI:
            ok = cliParseNumber(&p, k, v, -slip, slip, CLI_CLOSED, &o->c.xi);
            break;
        case O_ETA:
            ok = cliParseNumber(&p, k, v, -slip, slip, CLI_CLOSED, &o->c.eta);
            break;
        case O_PHI:
            ok = cliParseNumber(&p, k, v, -spin, spin, CLI_CLOSED, &o->c.phi);
            break;
        case O_METHOD:
            ok = cliParseChoice(&p, k, v, kMethodNames, 5, &method);
            if (ok) o->def.method = kMethodOf[method];
            o->all = method == 4;
            break;
        case O_NX:
            ok = cliParseInt(&p, k, v, 1, 1000, &o->def.nx);
            break;
        case O_NY:
            ok = cliParseInt(&p, k, v, 1, 1000, &o->def.ny);
            break;
        case O_BOUND:
            ok = cliParseChoice(&p, k, v, kBoundNames, 2, &choice);
            if (ok) o->def.bound = kBoundOf[choice];
            break;
        case O_KA:
            ok = cliParseNumber(&p, k, v, 0.0, 1.0, CLI_OPEN_LO, &o->def.polachKA);
            break;
        case O_KS:
            ok = cliParseNumber(&p, k, v, 0.0, 1.0, CLI_OPEN_LO, &o->def.polachKS);
            break;
        case O_MAP:
            o->map = 1;
            break;
        case O_TIMING:
            o->time = 1;
            break;
        case O_SWEEP:
            ok = cliParseChoice(&p, k, v, kSweepNames, 3, &o->sweep);
            break;
        case O_FROM:
            fromText = v;
            break; /* parsed below, in the swept creepage's range */
        case O_TO:
            toText = v;
            break;
        case O_STEPS:
            ok = cliParseInt(&p, k, v, 1, CREEP_STEPS_MAX, &o->steps);
            break;
        }
    }
    if (!ok || checkCombinations(&p, o, method)) return CLI_EXIT_USAGE;
    if (o->sweep >= 0) {
        double lim = o->sweep == 2 ? CREEP_SPIN_MAX : CREEP_SLIP_MAX;
        if ((fromText && !cliParseNumber(&p, O_FROM, fromText, -lim, lim, CLI_CLOSED, &o->from)) ||
            (toText && !cliParseNumber(&p, O_TO, toText, -lim, lim, CLI_CLOSED, &o->to)))
            return CLI_EXIT_USAGE;
    }
    return -1;
}

/* ---- timing ---- */

/* One wrCreepForces call, for cliMedianMicros. */
typedef struct timedCall {
    wrCreepDef def;
    wrCreepage c;
    volatile double sink; /* keeps the results alive so the optimiser cannot drop calls */
} timedCall;

static int callCreep(void *ctx) {
    timedCall *t = ctx;
    wrCreepResult r;
    char err[WR_ERR_MAX];
    wrCreepForces(&t->def, &t->c, &r, NULL, 0, err, sizeof err);
    t->sink += r.Fy;
    return 0;
}

/* Median cost of one wrCreepForces call in microseconds (21 batches after a warm-up). */
static double timePerCall(const wrCreepDef *d, const wrCreepage *c) {
    timedCall t = {*d, *c, 0.0};
    return cliMedianMicros(callCreep, &t, 21, 0.01);
}

/* One method at one creepage; prints the error and returns nonzero on failure. */
static int evaluate(const opts *o, wrCreepMethod m, wrCreepage c, wrCreepResult *r,
                    unsigned char *map, size_t mapSize) {
    char err[WR_ERR_MAX];
    wrCreepDef d = o->def;
    d.method = m;
    wrStatus st =
        wrCreepForces(&d, &c, r, m == WR_CREEP_FASTSIM ? map : NULL, mapSize, err, sizeof err);
    if (st != WR_OK) {
        fprintf(stderr, "creep: %s: %s\n", wrStatusName(st), err);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv) {
    /* ---- options ---- */
    opts o;
    memset(&o, 0, sizeof o);
    o.def = wrDefaultCreepDef();
    o.c = wrDefaultCreepage();
    o.E = 210e9;
    o.from = 0.0;
    o.to = 0.01;
    o.steps = 40;
    o.sweep = -1;
    int rc = parseOptions(argc, argv, &o);
    if (rc >= 0) return rc;

    /* Everything is checked and computed first, printed last: a bad input prints nothing
     * but its error (not half a result). */

    /* ---- Hertz: semi-axes from the curvatures ---- */
    char err[WR_ERR_MAX];
    double es = 0.0;
    wrHertzContact hc;
    memset(&hc, 0, sizeof hc);
    if (o.haveA) {
        wrHertzShape s;
        wrStatus st = wrHertzModulus(o.E, o.def.nu, o.E, o.def.nu, &es, err, sizeof err);
        if (st == WR_OK) st = wrHertzShapeCompute(o.A, o.B, es, &s, err, sizeof err);
        if (st == WR_OK) st = wrHertzAtForce(&s, o.def.N, &hc, err, sizeof err);
        if (st != WR_OK) {
            fprintf(stderr, "creep: Hertz: %s: %s\n", wrStatusName(st), err);
            return st == WR_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_FAILED;
        }
        o.def.a = hc.a;
        o.def.b = hc.b;
        /* the ranges of --a and --b (and of a/b), at both ends */
        if (!(hc.a >= WR_CREEP_SEMI_AXIS_MIN && hc.b >= WR_CREEP_SEMI_AXIS_MIN &&
              hc.a <= CREEP_AXIS_MAX && hc.b <= CREEP_AXIS_MAX && hc.a / hc.b >= 0.1 &&
              hc.a / hc.b <= 10.0)) {
            fprintf(stderr,
                    "creep: --A %g --B %g --N %g: the Hertz ellipse a = %g m, b = %g m (with --E "
                    "%g, --nu %g) is outside the ranges of --a and --b, expected a, b in [%g, %g] "
                    "m and a/b in [0.1, 10] (see creep --help)\n",
                    o.A, o.B, o.def.N, hc.a, hc.b, o.E, o.def.nu, WR_CREEP_SEMI_AXIS_MIN,
                    CREEP_AXIS_MAX);
            return CLI_EXIT_USAGE;
        }
    }
    const wrCreepMethod all[4] = {WR_CREEP_LINEAR, WR_CREEP_FASTSIM, WR_CREEP_POLACH, WR_CREEP_SHE};
    int nm = o.all ? 4 : 1;
    const wrCreepMethod *ms = o.all ? all : &o.def.method;
    size_t mapSize = (size_t)o.def.nx * (size_t)o.def.ny;
    unsigned char *map = o.map ? malloc(mapSize) : NULL;
    if (o.map && !map) {
        fprintf(stderr, "creep: out of memory for the slip map\n");
        return CLI_EXIT_FAILED;
    }

    /* check every input first, so a bad --a is named as such, not as a bad a/b */
    wrKalkerCoeffs k;
    if (wrCreepDefValidate(&o.def, err, sizeof err) != WR_OK ||
        wrCreepageValidate(&o.c, err, sizeof err) != WR_OK ||
        wrKalkerCoefficients(o.def.a / o.def.b, o.def.nu, &k, err, sizeof err) != WR_OK) {
        fprintf(stderr, "creep: %s\n", err);
        free(map);
        return CLI_EXIT_USAGE;
    }
    double xiC = o.def.mu * o.def.N / (o.def.a * o.def.b * o.def.G * k.c11);
    if (!isfinite(xiC)) { /* cannot happen within wrCreepDefValidate's ranges; never print inf */
        fprintf(stderr, "creep: saturation creepage xi_c = %g is not finite\n", xiC);
        free(map);
        return CLI_EXIT_FAILED;
    }

    if (o.sweep < 0) {
        /* ---- single evaluation: all methods first ---- */
        wrCreepResult res[4];
        double us[4] = {0.0, 0.0, 0.0, 0.0};
        for (int q = 0; q < nm; q++) {
            if (evaluate(&o, ms[q], o.c, &res[q], map, mapSize)) {
                free(map);
                return CLI_EXIT_FAILED;
            }
            if (o.time) {
                wrCreepDef d = o.def;
                d.method = ms[q];
                us[q] = timePerCall(&d, &o.c);
            }
        }
        /* ---- output ---- */
        if (o.haveA) {
            printf("Estar %.6g Pa\n", es);
            printf("penetration %.6g m\n", hc.penetration);
            printf("contact_stiffness %.6g N/m\n", hc.dNdPenetration);
            printf("peak_pressure %.6g Pa\n", hc.p0);
        }
        printf("a %.6g m\nb %.6g m\nN %.6g N\nC11 %.5f -\nC22 %.5f -\nC23 %.5f -\nC33 %.5f -\n",
               o.def.a, o.def.b, o.def.N, k.c11, k.c22, k.c23, k.c33);
        printf("xi_c %.6g -\n", xiC);
        for (int q = 0; q < nm; q++) {
            const wrCreepResult *r = &res[q];
            const char *name = wrCreepMethodName(ms[q]);
            printf("%s.Fx %.6g N\n%s.Fy %.6g N\n%s.Mz %.6g N*m\n", name, r->Fx + 0.0, name,
                   r->Fy + 0.0, name, r->Mz + 0.0);
            printf("%s.%s %.6g -\n", name,
                   ms[q] == WR_CREEP_FASTSIM ? "slip_fraction" : "saturation", r->slipFraction);
            if (o.time) printf("%s.time_per_call %.4g us\n", name, us[q]);
            if (map && ms[q] == WR_CREEP_FASTSIM) { /* only FASTSIM writes the map */
                for (int j = o.def.ny - 1; j >= 0; j--) {
                    printf("# ");
                    for (int i = 0; i < o.def.nx; i++)
                        putchar(map[(size_t)j * o.def.nx + i] ? 'S' : '.');
                    putchar('\n');
                }
            }
        }
        for (int q = 0; q < nm; q++)
            for (int w = 0; w < WR_WARN_COUNT; w++)
                if (res[q].warnings & (1u << w))
                    fprintf(stderr, "creep: warning %s (%s)\n", wrWarningName((wrWarning)w),
                            wrCreepMethodName(ms[q]));
    } else {
        /* ---- creep curve: every row computed before the CSV starts ---- */
        int rows = o.steps + 1;
        double *tab = malloc(sizeof(double) * (size_t)rows * (size_t)(3 + 3 * nm));
        if (!tab) {
            free(map);
            fprintf(stderr, "creep: out of memory for the creep curve\n");
            return CLI_EXIT_FAILED;
        }
        long warned[4][WR_WARN_COUNT];
        memset(warned, 0, sizeof warned);
        for (int s = 0; s < rows; s++) {
            wrCreepage c = o.c;
            double v = o.from + (o.to - o.from) * s / o.steps;
            if (o.sweep == 0)
                c.xi = v;
            else if (o.sweep == 1)
                c.eta = v;
            else
                c.phi = v;
            double *row = tab + (size_t)s * (size_t)(3 + 3 * nm);
            row[0] = c.xi;
            row[1] = c.eta;
            row[2] = c.phi;
            for (int q = 0; q < nm; q++) {
                wrCreepResult r;
                if (evaluate(&o, ms[q], c, &r, NULL, 0)) {
                    free(tab);
                    free(map);
                    return CLI_EXIT_FAILED;
                }
                for (int w = 0; w < WR_WARN_COUNT; w++)
                    warned[q][w] += (r.warnings & (1u << w)) != 0;
                row[3 + 3 * q] = r.Fx + 0.0; /* + 0.0: no "-0" */
                row[4 + 3 * q] = r.Fy + 0.0;
                row[5 + 3 * q] = r.Mz + 0.0;
            }
        }
        printf("xi_-,eta_-,phi_1/m");
        for (int q = 0; q < nm; q++) {
            const char *n = wrCreepMethodName(ms[q]);
            printf(",%s_Fx_N,%s_Fy_N,%s_Mz_Nm", n, n, n);
        }
        printf("\n");
        for (int s = 0; s < rows; s++) {
            const double *row = tab + (size_t)s * (size_t)(3 + 3 * nm);
            printf("%.6g,%.6g,%.6g", row[0], row[1], row[2]);
            for (int q = 0; q < 3 * nm; q++)
                printf(",%.6g", row[3 + q]);
            printf("\n");
        }
        free(tab);
        for (int q = 0; q < nm; q++)
            for (int w = 0; w < WR_WARN_COUNT; w++)
                if (warned[q][w])
                    fprintf(stderr, "creep: warning %s (%s, %ld of %d rows)\n",
                            wrWarningName((wrWarning)w), wrCreepMethodName(ms[q]), warned[q][w],
                            rows);
    }
    free(map);
    return cliFinishOutput("creep", CLI_EXIT_OK);
}
