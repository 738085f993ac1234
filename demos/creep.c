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
#include <time.h>

#include "wr_creep.h"
#include "wr_hertz.h"

static const char *kHelp =
    "creep - tangential wheel-rail contact forces (Kalker linear theory, FASTSIM, Polach,\n"
    "        Shen-Hedrick-Elkins) for one contact ellipse.  SI units throughout.\n"
    "\n"
    "usage: creep [options]                       one `name value unit` line per result\n"
    "       creep --sweep xi --from 0 --to 0.01 --steps 50 [options]   a creep curve as CSV\n"
    "\n"
    "Contact patch (either the semi-axes, or curvatures for Hertz):\n"
    "  --a M          semi-axis along the rolling direction, m            (default 6e-3)\n"
    "  --b M          lateral semi-axis, m; a/b must lie in [0.1, 10]      (default 4e-3)\n"
    "  --A K --B K    principal relative curvatures, 1/m: A along the rolling direction,\n"
    "                 B lateral (A = (1/r + rail)/2, B = (wheel + rail profile curvature)/2,\n"
    "                 convex positive).  When given, a and b come from Hertz with N, E, nu.\n"
    "  --E PA         Young's modulus of wheel and rail for Hertz, Pa      (default 210e9)\n"
    "  --N NEWTON     normal force, N                                      (default 1e5)\n"
    "Material and friction:\n"
    "  --G PA         combined shear modulus, Pa                           (default 82e9)\n"
    "  --nu NU        Poisson's ratio, 0 .. 0.5                            (default 0.28)\n"
    "  --mu MU        friction coefficient                                  (default 0.3)\n"
    "Creepages (rigid slip of the WHEEL relative to the RAIL divided by the rolling speed V):\n"
    "  --xi X         longitudinal, (v_wheel - v_rail).t1 / V, -: > 0 when the wheel is braked\n"
    "                 (its contact point slides forward)                  (default 0)\n"
    "  --eta Y        lateral, (v_wheel - v_rail).t2 / V, -                (default 0)\n"
    "  --phi P        spin, (w_wheel - w_rail).n / V, 1/m                  (default 0)\n"
    "Method:\n"
    "  --method M     linear | fastsim | polach | she | all                 (default fastsim)\n"
    "  --nx N --ny N  FASTSIM grid: elements per strip, strips, 1 .. 1000  (default 20 20)\n"
    "  --bound B      FASTSIM traction bound: parabolic (Kalker 1982) | elliptic (Hertz)\n"
    "  --ka K --ks K  Polach (2005) reduction factors in (0, 1]             (default 1 1)\n"
    "  --map          also print FASTSIM's adhesion (.) / slip (S) map, rolling toward the left\n"
    "  --time         also print the cost of one call in microseconds (median of 21 batches\n"
    "                 after a warm-up, CLOCK_MONOTONIC; a rough figure on a shared machine)\n"
    "  Bad input prints only its error: a, b must be >= 1e-6 m (WR_CREEP_SEMI_AXIS_MIN).\n"
    "Creep curve:\n"
    "  --sweep C      sweep creepage C = xi | eta | phi (others held) and print CSV\n"
    "  --from X --to Y --steps N   its range and number of intervals      (default 0 .. 0.01, 40)\n"
    "\n"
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
    "  creep --sweep xi --from 0 --to 0.01 --steps 40 --method all > curve.csv\n";

static int usageError(const char *msg, const char *arg) {
    fprintf(stderr, "creep: %s%s%s\n(see creep --help)\n", msg, arg ? ": " : "", arg ? arg : "");
    return 2;
}

/* A finite number from text, entirely consumed. */
static int parseNum(const char *s, double *v) {
    char *end = NULL;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && isfinite(*v);
}

typedef struct opts {
    wrCreepDef def;
    wrCreepage c;
    double A, B, E;
    int haveA, haveB, all, map, time;
    const char *sweep;
    double from, to;
    int steps;
} opts;

static double seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmpDouble(const void *x, const void *y) {
    double a = *(const double *)x, b = *(const double *)y;
    return a < b ? -1 : a > b;
}

/* Median cost of one wrCreepForces call in microseconds: batches sized to ~2 ms each. */
static double timePerCall(const wrCreepDef *d, const wrCreepage *c) {
    wrCreepResult r;
    char err[WR_ERR_MAX];
    volatile double sink = 0.0;
    int reps = 1;
    double t0 = seconds();
    while (seconds() - t0 < 2e-3 && reps < (1 << 24)) { /* warm-up, sizes the batch */
        wrCreepForces(d, c, &r, NULL, 0, err, sizeof err);
        sink += r.Fy;
        reps++;
    }
    double t[21];
    for (int s = 0; s < 21; s++) {
        double b0 = seconds();
        for (int i = 0; i < reps; i++) {
            wrCreepForces(d, c, &r, NULL, 0, err, sizeof err);
            sink += r.Fy;
        }
        t[s] = (seconds() - b0) / reps * 1e6;
    }
    (void)sink;
    qsort(t, 21, sizeof t[0], cmpDouble);
    return t[10];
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
    for (int i = 1; i < argc; i++) {
        const char *k = argv[i];
        if (!strcmp(k, "--help") || !strcmp(k, "-h")) {
            fputs(kHelp, stdout);
            return 0;
        }
        if (!strcmp(k, "--map")) {
            o.map = 1;
            continue;
        }
        if (!strcmp(k, "--time")) {
            o.time = 1;
            continue;
        }
        if (i + 1 >= argc) return usageError("option needs a value", k);
        const char *v = argv[++i];
        double x = 0.0;
        int isNum = parseNum(v, &x);
        if (!strcmp(k, "--method")) {
            if (!strcmp(v, "linear"))
                o.def.method = WR_CREEP_LINEAR;
            else if (!strcmp(v, "fastsim"))
                o.def.method = WR_CREEP_FASTSIM;
            else if (!strcmp(v, "polach"))
                o.def.method = WR_CREEP_POLACH;
            else if (!strcmp(v, "she"))
                o.def.method = WR_CREEP_SHE;
            else if (!strcmp(v, "all"))
                o.all = 1;
            else
                return usageError("--method must be linear, fastsim, polach, she or all, not", v);
        } else if (!strcmp(k, "--bound")) {
            if (!strcmp(v, "parabolic"))
                o.def.bound = WR_BOUND_PARABOLIC;
            else if (!strcmp(v, "elliptic"))
                o.def.bound = WR_BOUND_ELLIPTIC;
            else
                return usageError("--bound must be parabolic or elliptic, not", v);
        } else if (!strcmp(k, "--sweep")) {
            if (strcmp(v, "xi") && strcmp(v, "eta") && strcmp(v, "phi"))
                return usageError("--sweep must be xi, eta or phi, not", v);
            o.sweep = v;
        } else if (!isNum) {
            fprintf(stderr, "creep: %s needs a finite number, got '%s'\n(see creep --help)\n", k,
                    v);
            return 2;
        } else if (!strcmp(k, "--a"))
            o.def.a = x;
        else if (!strcmp(k, "--b"))
            o.def.b = x;
        else if (!strcmp(k, "--A")) {
            o.A = x;
            o.haveA = 1;
        } else if (!strcmp(k, "--B")) {
            o.B = x;
            o.haveB = 1;
        } else if (!strcmp(k, "--E"))
            o.E = x;
        else if (!strcmp(k, "--N"))
            o.def.N = x;
        else if (!strcmp(k, "--G"))
            o.def.G = x;
        else if (!strcmp(k, "--nu"))
            o.def.nu = x;
        else if (!strcmp(k, "--mu"))
            o.def.mu = x;
        else if (!strcmp(k, "--xi"))
            o.c.xi = x;
        else if (!strcmp(k, "--eta"))
            o.c.eta = x;
        else if (!strcmp(k, "--phi"))
            o.c.phi = x;
        else if (!strcmp(k, "--ka"))
            o.def.polachKA = x;
        else if (!strcmp(k, "--ks"))
            o.def.polachKS = x;
        else if (!strcmp(k, "--from"))
            o.from = x;
        else if (!strcmp(k, "--to"))
            o.to = x;
        else if (!strcmp(k, "--nx") || !strcmp(k, "--ny") || !strcmp(k, "--steps")) {
            if (x != floor(x) || x < 1 || x > 100000)
                return usageError("a positive whole number is needed for", k);
            if (!strcmp(k, "--nx"))
                o.def.nx = (int)x;
            else if (!strcmp(k, "--ny"))
                o.def.ny = (int)x;
            else
                o.steps = (int)x;
        } else
            return usageError("unknown option", k);
    }
    if (o.haveA != o.haveB) return usageError("--A and --B go together", NULL);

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
            return 2;
        }
        o.def.a = hc.a;
        o.def.b = hc.b;
    }
    const wrCreepMethod all[4] = {WR_CREEP_LINEAR, WR_CREEP_FASTSIM, WR_CREEP_POLACH, WR_CREEP_SHE};
    int nm = o.all ? 4 : 1;
    const wrCreepMethod *ms = o.all ? all : &o.def.method;
    size_t mapSize = (size_t)o.def.nx * (size_t)o.def.ny;
    unsigned char *map = o.map ? malloc(mapSize) : NULL;
    if (o.map && !map) return usageError("out of memory for the slip map", NULL);

    /* check every input first, so a bad --a is named as such, not as a bad a/b */
    wrKalkerCoeffs k;
    if (wrCreepDefValidate(&o.def, err, sizeof err) != WR_OK ||
        wrCreepageValidate(&o.c, err, sizeof err) != WR_OK ||
        wrKalkerCoefficients(o.def.a / o.def.b, o.def.nu, &k, err, sizeof err) != WR_OK) {
        fprintf(stderr, "creep: %s\n", err);
        free(map);
        return 2;
    }
    double xiC = o.def.mu * o.def.N / (o.def.a * o.def.b * o.def.G * k.c11);
    if (!isfinite(xiC)) { /* cannot happen within wrCreepDefValidate's ranges; never print inf */
        fprintf(stderr, "creep: saturation creepage xi_c = %g is not finite\n", xiC);
        free(map);
        return 2;
    }

    if (!o.sweep) {
        /* ---- single evaluation: all methods first ---- */
        wrCreepResult res[4];
        double us[4] = {0.0, 0.0, 0.0, 0.0};
        for (int q = 0; q < nm; q++) {
            if (evaluate(&o, ms[q], o.c, &res[q], map, mapSize)) {
                free(map);
                return 2;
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
            printf("approach %.6g m\n", hc.penetration);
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
    } else {
        /* ---- creep curve: every row computed before the CSV starts ---- */
        int rows = o.steps + 1;
        double *tab = malloc(sizeof(double) * (size_t)rows * (size_t)(3 + 3 * nm));
        if (!tab) {
            free(map);
            return usageError("out of memory for the creep curve", NULL);
        }
        for (int s = 0; s < rows; s++) {
            wrCreepage c = o.c;
            double v = o.from + (o.to - o.from) * s / o.steps;
            if (!strcmp(o.sweep, "xi"))
                c.xi = v;
            else if (!strcmp(o.sweep, "eta"))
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
                    return 2;
                }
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
    }
    free(map);
    return 0;
}
