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
 *                  when-slow] [--slow-iterations N] [--tol-displacement M]   (see --help)
 *
 * Timings are of this machine and this build; compare runs on the same machine. */
#include "ancf_catenary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "cli.h"

enum { O_STEPS, O_TOL_RESIDUAL, O_REFACTOR, O_SLOW_ITERATIONS, O_TOL_DISPLACEMENT, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"steps", 1},
                                            {"tol-residual", 1},
                                            {"refactor", 1},
                                            {"slow-iterations", 1},
                                            {"tol-displacement", 1}};
static const char *const kRefactorNames[] = {"every-iteration", "every-step", "when-slow"};
static const ancfRefactor kRefactorOf[] = {ANCF_REFACTOR_EVERY_ITERATION, ANCF_REFACTOR_EVERY_STEP,
                                           ANCF_REFACTOR_WHEN_SLOW};

static void usage(FILE *f) {
    fprintf(f, "usage: bench_catenary [--steps N] [--tol-residual N] [--refactor POLICY] "
               "[--slow-iterations N] [--tol-displacement M]\n"
               "  --steps N            macro steps of 1 ms, 1..8640 (default 8640 = 600 m at "
               "250 km/h)\n"
               "  --tol-residual N     Newton residual tolerance [N], (0, 1000] (default: the "
               "library's)\n"
               "  --refactor POLICY    every-iteration, every-step or when-slow (default)\n"
               "  --slow-iterations N  when-slow only: renew the factor after a step needing "
               "more, 1..100\n"
               "                       (default: the library's)\n"
               "  --tol-displacement M scaled convergence test: last correction below M [m], "
               "[0, 0.01];\n"
               "                       0 = off, the tight reference (default: the library's, "
               "2e-6)\n"
               "  -h, --help           this text\n"
               "A benchmark: it always prints its timings.\n");
}

/* Parses the options into dd and steps; returns -1 to go on, else the exit code. */
static int parseOptions(int argc, char **argv, ancfDynamicsDef *dd, int *steps) {
    cliParser p;
    cliParserInit(&p, "bench_catenary", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1, policy = 2;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_STEPS:
            ok = cliParseInt(&p, k, v, 1, 8640, steps);
            break;
        case O_TOL_RESIDUAL:
            ok = cliParseNumber(&p, k, v, 0.0, 1e3, CLI_OPEN_LO, &dd->tolResidual);
            break;
        case O_SLOW_ITERATIONS:
            ok = cliParseInt(&p, k, v, 1, 100, &dd->slowIterations);
            break;
        case O_TOL_DISPLACEMENT: /* 0 switches the scaled convergence test off */
            ok = cliParseNumber(&p, k, v, 0.0, 1e-2, CLI_CLOSED, &dd->tolDisplacement);
            break;
        case O_REFACTOR:
            ok = cliParseChoice(&p, k, v, kRefactorNames, 3, &policy);
            if (ok) dd->refactor = kRefactorOf[policy];
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    if (cliGiven(&p, O_SLOW_ITERATIONS) && policy != 2)
        return cliUsageError(&p,
                             "--slow-iterations and --refactor %s cannot be used together: "
                             "--slow-iterations applies to --refactor when-slow only",
                             kRefactorNames[policy]);
    return -1;
}

int main(int argc, char **argv) {
    const double speed = 250.0 / 3.6, force = 120.0, h = 1e-3; /* en50318.md */
    int steps = 8640;
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.h = h;
    int rc = parseOptions(argc, argv, &dd, &steps);
    if (rc >= 0) return rc;

    char err[ANCF_ERR_MAX];
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    ancfCatenary *cat = NULL;
    double t0 = cliNow();
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, ANCF_ERR_MAX);
    double tForm = cliNow() - t0;
    if (s != ANCF_OK) {
        fprintf(stderr, "bench_catenary: %s: %s\n", ancfStatusName(s), err);
        return 1;
    }
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    t0 = cliNow();
    ancfDynamics *dyn = NULL;
    ancfDynamicsCreate(m, &dd, &dyn, err, ANCF_ERR_MAX);
    double tCreate = cliNow() - t0;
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
    double tRun = cliNow();
    for (int k = 0; k < steps; k++) {
        ancfPointLoad load;
        load.p.wire = cw;
        if (ancfWireLocateX(m, cw, speed * (k + 0.5) * h, &load.p.s, NULL, 0) != ANCF_OK) break;
        load.fx = 0.0;
        load.fz = force;
        ancfStepReport sr;
        double ts = cliNow();
        s = ancfDynamicsStep(dyn, &load, 1, &sr, err, ANCF_ERR_MAX);
        wall[k] = cliNow() - ts;
        if (s != ANCF_OK) {
            fprintf(stderr, "bench_catenary: step %d: %s: %s\n", k, ancfStatusName(s), err);
            break;
        }
        iters += sr.iterations;
        facts += sr.factorizations;
        if (sr.iterations > maxIters) maxIters = sr.iterations;
        done++;
    }
    double total = cliNow() - tRun;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);

    qsort(wall, done, sizeof(double), cliCompareDouble);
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
    return done == steps ? CLI_EXIT_OK : CLI_EXIT_FAILED;
}
