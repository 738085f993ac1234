/* bench_catenary.c - cost of the EN 50318 catenary's wire dynamics.
 *
 * Builds the EN 50318:2002 reference catenary with the default mesh (0.5 m elements, ~2 400
 * elements), then integrates the wires for 8.64 s (600 m at 250 km/h) under a constant
 * 120 N upward force moving at 250 km/h, one macro step of 1 ms at a time, and prints:
 * elements, degrees of freedom, the time of form finding, the median and worst wall time
 * per macro step, Newton iterations and factorisations, the peak memory (getrusage) and
 * the real-time factor (simulated time / wall time; > 1 is faster than real time).
 *
 *   bench_catenary [--steps N] [--tol-residual N] [--refactor every-iteration|every-step|
 *                  when-slow] [--slow-iterations N]
 *
 * Timings are of this machine and this build; compare runs on the same machine. */
#include "ancf_catenary.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmpDouble(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void usage(FILE *f) {
    fprintf(f, "usage: bench_catenary [--steps N] [--tol-residual N] [--refactor POLICY] "
               "[--slow-iterations N] [--tol-displacement M]\n"
               "  --steps N            macro steps of 1 ms, 1..8640 (default 8640 = 600 m at "
               "250 km/h)\n"
               "  --tol-residual N     Newton residual tolerance [N], > 0 (default: the "
               "library's)\n"
               "  --refactor POLICY    every-iteration, every-step or when-slow (default)\n"
               "  --slow-iterations N  when-slow: renew the factor after a step needing more "
               "(default: the library's)\n"
               "  --tol-displacement M scaled convergence test: last correction below M [m]; "
               "0 = off,\n"
               "                       the tight reference (default: the library's, 2e-6)\n");
}

static int parsePositive(const char *opt, const char *text, double hi, double *v) {
    char *end = NULL;
    errno = 0;
    double x = text ? strtod(text, &end) : NAN;
    if (!text || end == text || *end || errno || !(x > 0) || !(x <= hi)) {
        fprintf(stderr, "bench_catenary: %s '%s': expected a number in (0, %g]\n", opt,
                text ? text : "(missing)", hi);
        return 0;
    }
    *v = x;
    return 1;
}

static int parseWhole(const char *opt, const char *text, int lo, int hi, int *v) {
    char *end = NULL;
    errno = 0;
    long x = text ? strtol(text, &end, 10) : 0;
    if (!text || end == text || *end || errno || x < lo || x > hi) {
        fprintf(stderr, "bench_catenary: %s '%s': expected a whole number in %d..%d\n", opt,
                text ? text : "(missing)", lo, hi);
        return 0;
    }
    *v = (int)x;
    return 1;
}

int main(int argc, char **argv) {
    const double speed = 250.0 / 3.6, force = 120.0, h = 1e-3; /* en50318.md */
    int steps = 8640;
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.h = h;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--steps")) {
            if (!parseWhole(a, val, 1, 8640, &steps)) return 2;
            i++;
        } else if (!strcmp(a, "--tol-residual")) {
            if (!parsePositive(a, val, 1e3, &dd.tolResidual)) return 2;
            i++;
        } else if (!strcmp(a, "--slow-iterations")) {
            if (!parseWhole(a, val, 1, 100, &dd.slowIterations)) return 2;
            i++;
        } else if (!strcmp(a, "--tol-displacement")) {
            /* 0 switches the scaled convergence test off (the tight reference) */
            if (val && !strcmp(val, "0"))
                dd.tolDisplacement = 0.0;
            else if (!parsePositive(a, val, 1e-2, &dd.tolDisplacement))
                return 2;
            i++;
        } else if (!strcmp(a, "--refactor")) {
            if (val && !strcmp(val, "every-iteration"))
                dd.refactor = ANCF_REFACTOR_EVERY_ITERATION;
            else if (val && !strcmp(val, "every-step"))
                dd.refactor = ANCF_REFACTOR_EVERY_STEP;
            else if (val && !strcmp(val, "when-slow"))
                dd.refactor = ANCF_REFACTOR_WHEN_SLOW;
            else {
                fprintf(stderr,
                        "bench_catenary: --refactor '%s': expected every-iteration, "
                        "every-step or when-slow\n",
                        val ? val : "(missing)");
                return 2;
            }
            i++;
        } else {
            fprintf(stderr, "bench_catenary: unknown option '%s' (try --help)\n", a);
            return 2;
        }
    }

    char err[ANCF_ERR_MAX];
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    ancfCatenary *cat = NULL;
    double t0 = now();
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, ANCF_ERR_MAX);
    double tForm = now() - t0;
    if (s != ANCF_OK) {
        fprintf(stderr, "bench_catenary: %s: %s\n", ancfStatusName(s), err);
        return 1;
    }
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    t0 = now();
    ancfDynamics *dyn = NULL;
    ancfDynamicsCreate(m, &dd, &dyn, err, ANCF_ERR_MAX);
    double tCreate = now() - t0;
    double *wall = malloc(sizeof(double) * steps);
    if (!dyn || !wall) {
        fprintf(stderr, "bench_catenary: ancfDynamicsCreate: %s\n", dyn ? "out of memory" : err);
        free(wall);
        ancfDynamicsDestroy(dyn);
        ancfCatenaryDestroy(cat);
        return 1;
    }

    long iters = 0, facts = 0;
    int maxIters = 0, done = 0;
    double tRun = now();
    for (int k = 0; k < steps; k++) {
        ancfPointLoad load;
        load.p.wire = cw;
        if (ancfWireLocateX(m, cw, speed * (k + 0.5) * h, &load.p.s, NULL, 0) != ANCF_OK) break;
        load.fx = 0.0;
        load.fz = force;
        ancfStepReport sr;
        double ts = now();
        s = ancfDynamicsStep(dyn, &load, 1, &sr, err, ANCF_ERR_MAX);
        wall[k] = now() - ts;
        if (s != ANCF_OK) {
            fprintf(stderr, "bench_catenary: step %d: %s: %s\n", k, ancfStatusName(s), err);
            break;
        }
        iters += sr.iterations;
        facts += sr.factorizations;
        if (sr.iterations > maxIters) maxIters = sr.iterations;
        done++;
    }
    double total = now() - tRun;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);

    qsort(wall, done, sizeof(double), cmpDouble);
    double simT = done * h;
    printf("bench_catenary: EN 50318:2002 catenary, 120 N moving at 250 km/h, h = %g s, "
           "rhoInf = %g, refactor policy %d, tolResidual %g N, tolDisplacement %g m\n",
           h, dd.rhoInf, (int)dd.refactor, dd.tolResidual, dd.tolDisplacement);
    printf("  elements                 %d\n", ancfMeshElementCount(m));
    printf("  degrees of freedom       %d\n", ancfMeshDofCount(m));
    printf("  form finding             %.3f s\n", tForm);
    printf("  dynamics create          %.3f s\n", tCreate);
    printf("  steps                    %d (%.3f s simulated)\n", done, simT);
    if (done > 0) {
        printf("  wall per step            median %.3f ms, worst %.3f ms, mean %.3f ms\n",
               1e3 * wall[done / 2], 1e3 * wall[done - 1], 1e3 * total / done);
        printf("  Newton iterations        %.2f per step (max %d)\n", (double)iters / done,
               maxIters);
        printf("  factorisations           %ld (%.3f per step)\n", facts, (double)facts / done);
    }
    printf("  peak memory (max RSS)    %.1f MB\n", ru.ru_maxrss / 1024.0);
    printf("  real-time factor         %.3f (simulated / wall; > 1 is faster than real time)\n",
           total > 0 ? simT / total : 0.0);
    free(wall);
    ancfDynamicsDestroy(dyn);
    ancfCatenaryDestroy(cat);
    return done == steps ? 0 : 1;
}
