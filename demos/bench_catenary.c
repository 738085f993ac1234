/* bench_catenary.c - cost of the EN 50318 catenary's wire dynamics: the reference scheme and
 * the fast scheme side by side.
 *
 * Builds the EN 50318:2002 reference catenary with the default mesh (0.5 m elements, ~2 400
 * elements) twice, then integrates both copies for 8.64 s (600 m at 250 km/h) under a
 * constant 120 N upward force moving at 250 km/h, one macro step of 1 ms at a time: one copy
 * with the reference scheme (ANCF_SCHEME_NEWTON), the other with the fast scheme
 * (ANCF_SCHEME_MODIFIED_NEWTON), in alternating blocks of 100 steps so that both meet the
 * same load of a shared machine.  Prints for each: the wall time per step (median, 99.9th
 * percentile, worst and what the worst step did), Newton iterations, factorisations and the
 * real-time factor (simulated time / wall time; > 1 is faster than real time); then the
 * speed-up (reference / fast) and the largest difference of the contact wire's height under
 * the load and at every support between the two.
 *
 *   bench_catenary [--steps N] [--tol-correction M] [--threads N] [--tol-residual N]
 *                  [--refactor POLICY] [--slow-iterations N] [--tol-displacement M]
 *   bench_catenary --growth [--steps N] [--threads N]      (see --help)
 *
 * The reference options (--tol-residual, --refactor, --slow-iterations, --tol-displacement)
 * set the reference scheme only: --tol-displacement 0 makes it the tight reference against
 * which the fast scheme's accuracy is judged.  --growth prints the cost-growth table instead:
 * the fast scheme's step time and heap for 5, 10, 20, 40 and 80 spans of 0.5 m elements and
 * 10 spans of 0.25 m elements, per unknown.
 *
 * Timings are of this machine and this build; compare runs on the same machine. */
#include "ancf_catenary.h"

#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "cli.h"

enum {
    O_STEPS,
    O_TOL_CORRECTION,
    O_GROWTH,
    O_TOL_RESIDUAL,
    O_REFACTOR,
    O_SLOW_ITERATIONS,
    O_TOL_DISPLACEMENT,
    O_THREADS,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {
    {"steps", 1},    {"tol-correction", 1},  {"growth", 0},           {"tol-residual", 1},
    {"refactor", 1}, {"slow-iterations", 1}, {"tol-displacement", 1}, {"threads", 1}};
static const char *const kRefactorNames[] = {"every-iteration", "every-step", "when-slow"};
static const ancfRefactor kRefactorOf[] = {ANCF_REFACTOR_EVERY_ITERATION, ANCF_REFACTOR_EVERY_STEP,
                                           ANCF_REFACTOR_WHEN_SLOW};

static void usage(FILE *f) {
    fprintf(f, "usage: bench_catenary [--steps N] [--tol-correction M] [--threads N] "
               "[--tol-residual N]\n"
               "                      [--refactor POLICY] [--slow-iterations N] "
               "[--tol-displacement M]\n"
               "       bench_catenary --growth [--steps N] [--tol-correction M] [--threads N]\n"
               "  --steps N            macro steps of 1 ms, 1..8640 (default 8640 = 600 m at "
               "250 km/h;\n"
               "                       --growth: default 1000)\n"
               "  --tol-correction M   fast scheme: accept a step after a correction below M "
               "[m],\n"
               "                       (0, 0.01] (default: the library's)\n"
               "  --threads N          fast scheme: threads of the force pass, 1..16 (default "
               "1)\n"
               "  --growth             the cost-growth table of the fast scheme (5..80 spans, "
               "0.25 m\n"
               "                       elements) instead of the comparison\n"
               "  --tol-residual N     reference scheme: Newton residual tolerance [N], (0, 1000] "
               "(default:\n"
               "                       the library's)\n"
               "  --refactor POLICY    reference scheme: every-iteration, every-step or "
               "when-slow (default)\n"
               "  --slow-iterations N  reference scheme, when-slow only: renew the factor after "
               "a step\n"
               "                       needing more, 1..100 (default: the library's)\n"
               "  --tol-displacement M reference scheme: scaled convergence test, last "
               "correction below M [m],\n"
               "                       [0, 0.01]; 0 = off, the tight reference (default: the "
               "library's, 2e-6)\n"
               "  -h, --help           this text\n"
               "A benchmark: it always prints its timings.\n");
}

typedef struct Options {
    ancfDynamicsDef ref, fast;
    int steps, growth;
} Options;

/* Parses the options; returns -1 to go on, else the exit code. */
static int parseOptions(int argc, char **argv, Options *o) {
    cliParser p;
    cliParserInit(&p, "bench_catenary", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1, policy = 2;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_STEPS:
            ok = cliParseInt(&p, k, v, 1, 8640, &o->steps);
            break;
        case O_TOL_CORRECTION:
            ok = cliParseNumber(&p, k, v, 0.0, 1e-2, CLI_OPEN_LO, &o->fast.tolCorrection);
            break;
        case O_THREADS:
            ok = cliParseInt(&p, k, v, 1, 16, &o->fast.threads);
            break;
        case O_GROWTH:
            o->growth = 1;
            break;
        case O_TOL_RESIDUAL:
            ok = cliParseNumber(&p, k, v, 0.0, 1e3, CLI_OPEN_LO, &o->ref.tolResidual);
            break;
        case O_SLOW_ITERATIONS:
            ok = cliParseInt(&p, k, v, 1, 100, &o->ref.slowIterations);
            break;
        case O_TOL_DISPLACEMENT: /* 0 switches the scaled convergence test off */
            ok = cliParseNumber(&p, k, v, 0.0, 1e-2, CLI_CLOSED, &o->ref.tolDisplacement);
            break;
        case O_REFACTOR:
            ok = cliParseChoice(&p, k, v, kRefactorNames, 3, &policy);
            if (ok) o->ref.refactor = kRefactorOf[policy];
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    if (cliGiven(&p, O_SLOW_ITERATIONS) && policy != 2)
        return cliUsageError(&p,
                             "--slow-iterations and --refactor %s cannot be used together: "
                             "--slow-iterations applies to --refactor when-slow only",
                             kRefactorNames[policy]);
    const int refOnly[] = {O_TOL_RESIDUAL, O_REFACTOR, O_SLOW_ITERATIONS, O_TOL_DISPLACEMENT};
    for (int i = 0; i < 4; i++)
        if (cliConflicts(&p, O_GROWTH, refOnly[i], "--growth times the fast scheme only"))
            return CLI_EXIT_USAGE;
    if (o->growth && !cliGiven(&p, O_STEPS)) o->steps = 1000;
    return -1;
}

/* One integration of a catenary: its dynamics, the sampled points of the contact wire (the
 * load point, then every support) and per step: wall time, iterations, factorisations and the
 * heights (steps x (1 + supports)). */
typedef struct Run {
    const char *name;
    ancfCatenary *cat;
    ancfDynamics *dyn;
    int nSup;
    double *sSup;
    double *wall, *z;
    int *iters, *facts;
    int done, failed;
    double total; /* wall time of the steps [s] */
    char err[ANCF_ERR_MAX];
} Run;

static void runFree(Run *r) {
    ancfDynamicsDestroy(r->dyn);
    ancfCatenaryDestroy(r->cat);
    free(r->sSup);
    free(r->wall);
    free(r->z);
    free(r->iters);
    free(r->facts);
}

/* Builds the catenary of def and its dynamics of dd for steps steps; 0 on failure (message in
 * r->err). */
static int runInit(Run *r, const char *name, const ancfCatenaryDef *def, const ancfDynamicsDef *dd,
                   int steps) {
    memset(r, 0, sizeof *r);
    r->name = name;
    ancfStatus s = ancfCatenaryCreate(def, &r->cat, r->err, ANCF_ERR_MAX);
    if (s == ANCF_OK)
        s = ancfDynamicsCreate(ancfCatenaryMesh(r->cat), dd, &r->dyn, r->err, ANCF_ERR_MAX);
    if (s != ANCF_OK) return 0;
    ancfMesh *m = ancfCatenaryMesh(r->cat);
    int cw = ancfCatenaryContactWire(r->cat);
    r->nSup = ancfCatenarySpanCount(r->cat) + 1;
    r->sSup = malloc(sizeof(double) * r->nSup);
    r->wall = malloc(sizeof(double) * steps);
    r->z = malloc(sizeof(double) * steps * (1 + r->nSup));
    r->iters = malloc(sizeof(int) * steps);
    r->facts = malloc(sizeof(int) * steps);
    if (!r->sSup || !r->wall || !r->z || !r->iters || !r->facts) {
        snprintf(r->err, sizeof r->err, "out of memory");
        return 0;
    }
    for (int i = 0; i < r->nSup; i++) {
        double x = ancfCatenarySupportX(r->cat, i);
        if (ancfWireLocateX(m, cw, x, &r->sSup[i], NULL, 0) != ANCF_OK)
            r->sSup[i] = x <= 0 ? 0 : ancfWireLength(m, cw);
    }
    return 1;
}

/* Steps k0 .. k1-1 of run r; 0 when a step failed. */
static int runSteps(Run *r, int k0, int k1) {
    const double speed = 250.0 / 3.6, force = 120.0, h = 1e-3; /* en50318.md */
    ancfMesh *m = ancfCatenaryMesh(r->cat);
    int cw = ancfCatenaryContactWire(r->cat);
    for (int k = k0; k < k1 && !r->failed; k++) {
        ancfPointLoad load;
        load.p.wire = cw;
        if (ancfWireLocateX(m, cw, speed * (k + 0.5) * h, &load.p.s, r->err, ANCF_ERR_MAX) !=
            ANCF_OK) {
            r->failed = 1;
            break;
        }
        load.fx = 0.0;
        load.fz = force;
        ancfStepReport sr;
        double ts = cliNow();
        ancfStatus s = ancfDynamicsStep(r->dyn, &load, 1, &sr, r->err, ANCF_ERR_MAX);
        r->wall[k] = cliNow() - ts;
        r->total += r->wall[k];
        if (s != ANCF_OK) {
            fprintf(stderr, "bench_catenary: %s scheme: step %d: %s: %s\n", r->name, k,
                    ancfStatusName(s), r->err);
            r->failed = 1;
            break;
        }
        r->iters[k] = sr.iterations;
        r->facts[k] = sr.factorizations;
        double *zk = r->z + (size_t)k * (1 + r->nSup), rr[2];
        ancfWireEval(m, load.p, rr, NULL, NULL, NULL, 0);
        zk[0] = rr[1];
        for (int i = 0; i < r->nSup; i++) {
            ancfPoint p = {cw, r->sSup[i]};
            ancfWireEval(m, p, rr, NULL, NULL, NULL, 0);
            zk[1 + i] = rr[1];
        }
        r->done = k + 1;
    }
    return !r->failed;
}

typedef struct Stats {
    double median, p999, worst, mean, rt;
    int worstStep;
} Stats;

static Stats runStats(const Run *r) {
    Stats st = {0, 0, 0, 0, 0, -1};
    int n = r->done;
    if (n <= 0) return st;
    double *w = malloc(sizeof(double) * n);
    if (!w) return st;
    memcpy(w, r->wall, sizeof(double) * n);
    qsort(w, n, sizeof(double), cliCompareDouble);
    st.median = w[n / 2];
    int i999 = (int)ceil(0.999 * n) - 1;
    st.p999 = w[i999 < 0 ? 0 : i999];
    st.worst = w[n - 1];
    st.mean = r->total / n;
    st.rt = r->total > 0 ? n * 1e-3 / r->total : 0.0;
    for (int k = 0; k < n; k++)
        if (r->wall[k] == st.worst) st.worstStep = k;
    free(w);
    return st;
}

static void printRun(const Run *r, const Stats *st) {
    long it = 0, fa = 0;
    int maxIt = 0;
    for (int k = 0; k < r->done; k++) {
        it += r->iters[k];
        fa += r->facts[k];
        if (r->iters[k] > maxIt) maxIt = r->iters[k];
    }
    int n = r->done > 0 ? r->done : 1, w = st->worstStep;
    printf("  %-9s wall per step  median %.3f ms, 99.9 %% %.3f ms, worst %.3f ms, mean %.3f ms\n",
           r->name, 1e3 * st->median, 1e3 * st->p999, 1e3 * st->worst, 1e3 * st->mean);
    if (w >= 0) {
        printf("  %-9s worst step     %d: %d iteration(s), %d factorisation(s)%s\n", r->name, w,
               r->iters[w], r->facts[w],
               r->facts[w] > 0 ? " (a refactorisation)"
                               : " (no refactorisation: the machine, not the solver)");
    }
    /* what a refactorisation costs: the median of the steps with one and without */
    double *wf = malloc(sizeof(double) * n), *wn = malloc(sizeof(double) * n);
    int nf = 0, nn = 0;
    for (int k = 0; wf && wn && k < r->done; k++) {
        if (r->facts[k] > 0)
            wf[nf++] = r->wall[k];
        else
            wn[nn++] = r->wall[k];
    }
    if (wf && wn && nf > 0 && nn > 0) {
        qsort(wf, nf, sizeof(double), cliCompareDouble);
        qsort(wn, nn, sizeof(double), cliCompareDouble);
        printf("  %-9s median step     with a factorisation %.3f ms (%d steps), without %.3f ms\n",
               r->name, 1e3 * wf[nf / 2], nf, 1e3 * wn[nn / 2]);
    }
    free(wf);
    free(wn);
    printf("  %-9s Newton         %.2f corrections per step (max %d), %ld factorisations "
           "(%.3f per step)\n",
           r->name, (double)it / n, maxIt, fa, (double)fa / n);
    printf("  %-9s real-time      %.3f (simulated / wall; > 1 is faster than real time)\n", r->name,
           st->rt);
}

static int compare(const Options *o) {
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    Run ref, fast;
    double t0 = cliNow();
    int ok = runInit(&ref, "reference", &def, &o->ref, o->steps);
    double tForm = cliNow() - t0;
    if (!ok) {
        fprintf(stderr, "bench_catenary: reference scheme: %s\n", ref.err);
        runFree(&ref);
        return CLI_EXIT_FAILED;
    }
    if (!runInit(&fast, "fast", &def, &o->fast, o->steps)) {
        fprintf(stderr, "bench_catenary: fast scheme: %s\n", fast.err);
        runFree(&ref);
        runFree(&fast);
        return CLI_EXIT_FAILED;
    }
    for (int k0 = 0; k0 < o->steps; k0 += 100) {
        int k1 = k0 + 100 < o->steps ? k0 + 100 : o->steps;
        if (!runSteps(&ref, k0, k1) || !runSteps(&fast, k0, k1)) break;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    ancfMesh *m = ancfCatenaryMesh(ref.cat);
    printf("bench_catenary: EN 50318:2002 catenary, 120 N moving at 250 km/h, h = %g s, "
           "rhoInf = %g\n",
           o->ref.h, o->ref.rhoInf);
    printf("  reference: generalised-alpha Newton, refactor policy %d, tolResidual %g N, "
           "tolDisplacement %g m\n",
           (int)o->ref.refactor, o->ref.tolResidual, o->ref.tolDisplacement);
    printf("  fast:      modified Newton, implied force, tolCorrection %g m, %d thread(s)\n",
           o->fast.tolCorrection, o->fast.threads);
    printf("  elements %d, degrees of freedom %d, form finding %.3f s, steps %d / %d (%.3f s "
           "simulated)\n",
           ancfMeshElementCount(m), ancfMeshDofCount(m), tForm, ref.done, fast.done,
           ref.done * 1e-3);
    Stats sr = runStats(&ref), sf = runStats(&fast);
    printRun(&ref, &sr);
    printRun(&fast, &sf);
    int n = ref.done < fast.done ? ref.done : fast.done;
    double dLoad = 0.0, dSup = 0.0;
    int kLoad = -1, kSup = -1;
    for (int k = 0; k < n; k++) {
        const double *a = ref.z + (size_t)k * (1 + ref.nSup),
                     *b = fast.z + (size_t)k * (1 + ref.nSup);
        if (fabs(a[0] - b[0]) > dLoad) {
            dLoad = fabs(a[0] - b[0]);
            kLoad = k;
        }
        for (int i = 1; i <= ref.nSup; i++)
            if (fabs(a[i] - b[i]) > dSup) {
                dSup = fabs(a[i] - b[i]);
                kSup = k;
            }
    }
    printf("  speed-up  reference / fast: median %.2f, mean %.2f\n",
           sf.median > 0 ? sr.median / sf.median : 0.0, sf.mean > 0 ? sr.mean / sf.mean : 0.0);
    printf("  largest difference of the contact wire's height, fast - reference: under the load "
           "%.3e m (step %d), at the supports %.3e m (step %d)\n",
           dLoad, kLoad, dSup, kSup);
    printf("  peak memory (max RSS, both copies) %.1f MB\n", ru.ru_maxrss / 1024.0);
    int rc = !ref.failed && !fast.failed ? CLI_EXIT_OK : CLI_EXIT_FAILED;
    runFree(&ref);
    runFree(&fast);
    return rc;
}

/* The cost-growth table: for each mesh, the fast scheme's median step time, its corrections
 * and factorisations per step, and the heap the catenary and its dynamics hold (mallinfo2
 * before and after building them), and both per unknown relative to the 10-span line. */
static int growth(const Options *o) {
    enum { ROWS = 6 };
    const int spans[ROWS] = {5, 10, 20, 40, 80, 10};
    const double el[ROWS] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.25};
    double med[ROWS], p999[ROWS], heap[ROWS], corr[ROWS], fact[ROWS];
    int dofs[ROWS], ok[ROWS];
    int rc = CLI_EXIT_OK;
    for (int r = 0; r < ROWS; r++) {
        ancfCatenaryDef def = ancfDefaultCatenaryDef();
        def.spanCount = spans[r];
        def.elementLength = el[r];
        struct mallinfo2 mi0 = mallinfo2();
        Run run;
        ok[r] = runInit(&run, "fast", &def, &o->fast, o->steps);
        struct mallinfo2 mi1 = mallinfo2();
        /* the line is 60 m per span: the load stays on it */
        int steps = o->steps, onLine = (int)(spans[r] * 60.0 / (250.0 / 3.6) * 1e3) - 1;
        if (steps > onLine) steps = onLine;
        if (ok[r]) ok[r] = runSteps(&run, 0, steps);
        if (!ok[r]) {
            fprintf(stderr, "bench_catenary: %d spans: %s\n", spans[r], run.err);
            rc = CLI_EXIT_FAILED;
        } else {
            Stats st = runStats(&run);
            long it = 0, fa = 0;
            for (int k = 0; k < run.done; k++) {
                it += run.iters[k];
                fa += run.facts[k];
            }
            med[r] = st.median;
            p999[r] = st.p999;
            corr[r] = (double)it / run.done;
            fact[r] = (double)fa / run.done;
            heap[r] = (double)(mi1.uordblks - mi0.uordblks) + (double)(mi1.hblkhd - mi0.hblkhd);
            dofs[r] = ancfMeshDofCount(ancfCatenaryMesh(run.cat));
        }
        runFree(&run);
    }
    printf("bench_catenary --growth: fast scheme, up to %d steps of 1 ms, 120 N at 250 km/h\n",
           o->steps);
    printf("  spans  element  unknowns  median step  99.9 %%     corr/step  fact/step  heap     "
           "ns/unknown  bytes/unknown  per unknown vs 10 spans (time, heap)\n");
    for (int r = 0; r < ROWS; r++) {
        if (!ok[r]) continue;
        double t = med[r] / dofs[r], b = heap[r] / dofs[r];
        double t10 = ok[1] ? med[1] / dofs[1] : t, b10 = ok[1] ? heap[1] / dofs[1] : b;
        printf("  %5d  %5.2f m  %8d  %8.3f ms  %8.3f ms  %9.2f  %9.3f  %5.1f MB  %10.1f  %13.0f  "
               "%.2f, %.2f\n",
               spans[r], el[r], dofs[r], 1e3 * med[r], 1e3 * p999[r], corr[r], fact[r],
               heap[r] / 1048576.0, 1e9 * t, b, t / t10, b / b10);
    }
    return rc;
}

int main(int argc, char **argv) {
    Options o;
    memset(&o, 0, sizeof o);
    o.ref = ancfDefaultDynamicsDef();
    o.fast = ancfDefaultDynamicsDef();
    o.fast.scheme = ANCF_SCHEME_MODIFIED_NEWTON;
    o.ref.h = o.fast.h = 1e-3;
    o.steps = 8640;
    int rc = parseOptions(argc, argv, &o);
    if (rc >= 0) return rc;
    rc = o.growth ? growth(&o) : compare(&o);
    return cliFinishOutput("bench_catenary", rc);
}
