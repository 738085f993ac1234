/* test_fast_scheme.c - the fast dynamic scheme (ANCF_SCHEME_MODIFIED_NEWTON) against the
 * reference, its determinism, and its failure paths.
 *
 * Accuracy: a short catenary (3 spans of the EN 50318 reference) run for 400 steps of 1 ms
 * under a 120 N upward load moving at 250 km/h from x = 50 m, with the tight reference
 * (ANCF_SCHEME_NEWTON, tolDisplacement = 0, the test of issue 9) and with the fast scheme at
 * its defaults.  The contact wire's height under the load and at every support, at every
 * step, and every node's x and z at the end agree within 2e-6 m (issue 9's tolerance, the
 * one the whole EN 50318 run of bench_catenary is judged by).
 *
 * Determinism: a rerun from scratch gives the same bits (FNV-1a of every step report and
 * the final q, v), and 121 N instead of 120 N gives another hash; 2 and 3 threads
 * (ancfDynamicsDef.threads) give the hash of one.
 *
 * Failures, each in the fast scheme, each leaving the mesh at the start of the step:
 * ESINGULAR (a compressed wire with a 1 s step: the effective matrix is indefinite),
 * ENOCONV (one iteration allowed under a sudden load), ENAN (a 1e300 N force overflows the
 * iterates; on 1 and 2 threads), and EINVAL for each new field of ancfDynamicsDef. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_catenary.h"
#include "rtest.h"
#include "short_run.h"

#define STEPS 400
typedef struct Trace {
    double z[STEPS][5]; /* height under the load, then at the 4 supports */
    double *q;          /* final state, 4 per node */
    int nq;
    uint64_t hash;
    long facts, iters;
    int slackSteps; /* steps that ended with a slack dropper */
} Trace;

/* When >= 0: run() first tries this step with a 1e8 N blow, which must fail after renewing
 * the factor (counted in gBlowFailures, gBlowFactorizations), then takes the step as usual. */
static int gBlowAt = -1, gBlowFailures, gBlowFactorizations;

/* One run from scratch with dd (the scheme and tolerances); 0 on failure. */
static int run(const ancfDynamicsDef *dd, double force, Trace *tr) {
    char err[ANCF_ERR_MAX] = "";
    ancfCatenary *cat = shortRunCatenary();
    if (!cat) return 0;
    ancfStatus s = ANCF_OK;
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    double sSup[4];
    for (int i = 0; i < 4; i++) {
        double x = ancfCatenarySupportX(cat, i);
        if (ancfWireLocateX(m, cw, x, &sSup[i], NULL, 0) != ANCF_OK)
            sSup[i] = x <= 0 ? 0 : ancfWireLength(m, cw);
    }
    ancfDynamics *d = NULL;
    s = ancfDynamicsCreate(m, dd, &d, err, sizeof err);
    RT_CHECK(s == ANCF_OK);
    uint64_t h = RT_HASH_START;
    const double speed = SHORT_RUN_SPEED;
    for (int k = 0; s == ANCF_OK && k < STEPS; k++) {
        ancfPointLoad load = {{cw, 0.0}, 0.0, force};
        s = ancfWireLocateX(m, cw, SHORT_RUN_X0 + speed * (k + 0.5) * dd->h, &load.p.s, err,
                            sizeof err);
        ancfStepReport rep;
        if (s == ANCF_OK && k == gBlowAt) {
            ancfPointLoad blow = load;
            blow.fz = 1e8;
            if (ancfDynamicsStep(d, &blow, 1, &rep, NULL, 0) != ANCF_OK) gBlowFailures++;
            gBlowFactorizations += rep.factorizations;
        }
        if (s == ANCF_OK) s = ancfDynamicsStep(d, &load, 1, &rep, err, sizeof err);
        if (s != ANCF_OK) {
            printf("  step %d: %s\n", k, err);
            break;
        }
        /* the tight reference accepts on tolStep (ANCF_WARN_NEWTON_STAGNATED), by design */
        if (dd->scheme == ANCF_SCHEME_MODIFIED_NEWTON) RT_CHECK(rep.warnings == 0u);
        h = rtHash(h, &rep.iterations, sizeof rep.iterations);
        h = rtHash(h, &rep.factorizations, sizeof rep.factorizations);
        h = rtHash(h, &rep.residual, sizeof rep.residual);
        int slack = 0;
        for (int i = 0; i < ancfMeshSpringCount(m); i++) {
            double len, f;
            ancfSpringState(m, i, &len, &f);
            slack = slack || f == 0.0;
        }
        tr->slackSteps += slack;
        double r[2];
        ancfWireEval(m, load.p, r, NULL, NULL, NULL, 0);
        tr->z[k][0] = r[1];
        for (int i = 0; i < 4; i++) {
            ancfPoint p = {cw, sSup[i]};
            ancfWireEval(m, p, r, NULL, NULL, NULL, 0);
            tr->z[k][1 + i] = r[1];
        }
    }
    RT_CHECK(s == ANCF_OK);
    tr->nq = 4 * ancfMeshNodeCount(m);
    tr->q = malloc(sizeof(double) * tr->nq);
    double *v = malloc(sizeof(double) * tr->nq);
    RT_CHECK(tr->q && v);
    if (tr->q && v) {
        ancfMeshGetState(m, tr->q, v);
        h = rtHash(h, tr->q, sizeof(double) * tr->nq);
        h = rtHash(h, v, sizeof(double) * tr->nq);
    }
    free(v);
    tr->hash = h;
    ancfDynamicsCounters(d, NULL, &tr->iters, &tr->facts);
    ancfDynamicsDestroy(d);
    ancfCatenaryDestroy(cat);
    return s == ANCF_OK;
}

static ancfDynamicsDef fastDef(void) {
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.scheme = ANCF_SCHEME_MODIFIED_NEWTON;
    return dd;
}

static void test_fast_vs_tight_reference(void) {
    static Trace ref, fast;
    ancfDynamicsDef rd = ancfDefaultDynamicsDef();
    rd.tolDisplacement = 0.0; /* the tight reference */
    ancfDynamicsDef fd = fastDef();
    int ok = run(&rd, 120.0, &ref) && run(&fd, 120.0, &fast);
    RT_CHECK(ok);
    if (ok) {
        double dLoad = 0.0, dSup = 0.0, dNode = 0.0;
        for (int k = 0; k < STEPS; k++) {
            dLoad = fmax(dLoad, fabs(fast.z[k][0] - ref.z[k][0]));
            for (int i = 1; i < 5; i++)
                dSup = fmax(dSup, fabs(fast.z[k][i] - ref.z[k][i]));
        }
        for (int i = 0; i < ref.nq; i += 4) {
            dNode = fmax(dNode, fabs(fast.q[i] - ref.q[i]));
            dNode = fmax(dNode, fabs(fast.q[i + 1] - ref.q[i + 1]));
        }
        printf("  %d steps: reference %.2f corrections/step, %ld factorisations; fast %.2f, %ld; "
               "steps with a slack dropper %d\n",
               STEPS, (double)ref.iters / STEPS, ref.facts, (double)fast.iters / STEPS, fast.facts,
               fast.slackSteps);
        /* droppers switch in this run: the fast scheme's factor renewal on a switch is used */
        RT_CHECK(fast.slackSteps > 0);
        printf("  largest |fast - reference|: under the load %.3e m, at the supports %.3e m, "
               "any node (x, z) at the end %.3e m (tolerance 2e-6 m)\n",
               dLoad, dSup, dNode);
        RT_CHECK(dLoad <= 2e-6);
        RT_CHECK(dSup <= 2e-6);
        RT_CHECK(dNode <= 2e-6);
        /* the fast scheme does less: fewer corrections than the reference's, plus one force
         * evaluation per step saved */
        RT_CHECK(fast.iters < ref.iters);
        /* and its work stays where it was measured (2.00 corrections and ~0.03 factorisations
         * per step here): a regression of the scheme's cost fails */
        RT_CHECK(fast.iters <= 2.2 * STEPS);
        RT_CHECK(fast.facts <= 0.1 * STEPS);
    }
    free(ref.q);
    free(fast.q);
}

static void test_rerun_bit_identical(void) {
    static Trace t1, t2, t3;
    ancfDynamicsDef dd = fastDef();
    int ok = run(&dd, 120.0, &t1) && run(&dd, 120.0, &t2) && run(&dd, 121.0, &t3);
    RT_CHECK(ok);
    printf("  hash 120 N %016llx and %016llx; 121 N %016llx\n", (unsigned long long)t1.hash,
           (unsigned long long)t2.hash, (unsigned long long)t3.hash);
    RT_CHECK(t1.hash == t2.hash);
    RT_CHECK(t1.hash != t3.hash);
    free(t1.q);
    free(t2.q);
    free(t3.q);
}

/* ancfDynamicsDef.threads: the force pass shared by 2 (and 3) threads gives the same bits as
 * one thread, over the whole run (every step report and the final state; droppers switch in
 * it, so factor renewals are covered too).  When the build has no OpenMP the pass runs on one
 * thread and the check holds trivially. */
static void test_threads_bit_identical(void) {
    static Trace t1, t2, t3;
    ancfDynamicsDef dd = fastDef();
    int ok = run(&dd, 120.0, &t1);
    dd.threads = 2;
    ok = ok && run(&dd, 120.0, &t2);
    dd.threads = 3;
    ok = ok && run(&dd, 120.0, &t3);
    RT_CHECK(ok);
    printf("  hash 1 thread %016llx, 2 threads %016llx, 3 threads %016llx\n",
           (unsigned long long)t1.hash, (unsigned long long)t2.hash, (unsigned long long)t3.hash);
    RT_CHECK(t1.hash == t2.hash);
    RT_CHECK(t1.hash == t3.hash);
    free(t1.q);
    free(t2.q);
    free(t3.q);
}

/* A failed step leaves no trace: a step refused (a 1e8 N blow that fails after renewing the
 * factor) and then taken with the normal load ends bit-identical to a run that never failed,
 * in both schemes: the factor the step started with, whether it was current and the dropper
 * states it was made for are given back with the state (CONTRIBUTING.md). */
static void test_failed_step_leaves_no_trace(void) {
    ancfDynamicsDef defs[2] = {ancfDefaultDynamicsDef(), fastDef()};
    for (int k = 0; k < 2; k++) {
        static Trace clean, blown;
        gBlowAt = -1;
        int ok = run(&defs[k], 120.0, &clean);
        gBlowAt = 100;
        gBlowFailures = gBlowFactorizations = 0;
        ok = ok && run(&defs[k], 120.0, &blown);
        gBlowAt = -1;
        RT_CHECK(ok);
        printf("  %s: the blow failed %d time(s) after %d factorisation(s); hash %016llx, clean "
               "%016llx\n",
               k ? "fast" : "reference", gBlowFailures, gBlowFactorizations,
               (unsigned long long)blown.hash, (unsigned long long)clean.hash);
        RT_CHECK(gBlowFailures == 1 && gBlowFactorizations > 0);
        RT_CHECK(blown.hash == clean.hash);
        free(clean.q);
        free(blown.q);
    }
}

/* A pinned-pinned 10 m wire of 4 elements (x = 0..10 m), tensioned by the element stretch
 * lambda0, with a point force at mid-span whose index is *pf. */
static ancfMesh *pinnedWire(double lambda0, int *pf, char *err) {
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    static const double x[5] = {0.0, 2.5, 5.0, 7.5, 10.0}, z[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = 5;
    wd.x = x;
    wd.z = z;
    wd.lambda0 = lambda0;
    int w = -1;
    ancfMeshAddWire(m, &wd, &w, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, 4), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshAddPointForce(m, (ancfPoint){w, 5.0}, 0.0, 0.0, pf, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    return m;
}

/* Runs one step of d expecting status want; the mesh's state must not move. */
static void expectFailure(ancfMesh *m, ancfDynamics *d, ancfStatus want, const char *text) {
    char err[ANCF_ERR_MAX] = "";
    double q0[20], v0[20], q1[20], v1[20];
    ancfMeshGetState(m, q0, v0);
    double t0 = ancfDynamicsTime(d);
    ancfStepReport rep;
    ancfStatus st = ancfDynamicsStep(d, NULL, 0, &rep, err, ANCF_ERR_MAX);
    printf("  %s: %s\n", ancfStatusName(st), err);
    RT_CHECK(st == want);
    RT_CHECK(strstr(err, text) != NULL);
    RT_CHECK(strstr(err, "t = ") != NULL);
    RT_CHECK(rep.warnings == 0u);
    ancfMeshGetState(m, q1, v1);
    RT_CHECK(memcmp(q0, q1, sizeof q0) == 0 && memcmp(v0, v1, sizeof v0) == 0);
    RT_CHECK(ancfDynamicsTime(d) == t0);
}

static void test_failure_singular(void) {
    char err[ANCF_ERR_MAX] = "";
    int pf;
    /* lambda0 = 1.5: the wire is 50 % longer than its span, a compression of EA/3, whose
     * negative geometric stiffness outweighs the mass term of a 1 s step */
    ancfMesh *m = pinnedWire(1.5, &pf, err);
    ancfDynamicsDef dd = fastDef();
    dd.h = 1.0;
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_OK);
    if (d) expectFailure(m, d, ANCF_ESINGULAR, "singular or not positive definite");
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

static void test_failure_noconv(void) {
    char err[ANCF_ERR_MAX] = "";
    int pf;
    ancfMesh *m = pinnedWire(0.999, &pf, err);
    ancfDynamicsDef dd = fastDef();
    dd.maxIterations = 1;
    dd.tolCorrection = 1e-12;
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(ancfMeshSetPointForce(m, pf, 0.0, -5e3, err, ANCF_ERR_MAX) == ANCF_OK);
    if (d) expectFailure(m, d, ANCF_ENOCONV, "did not converge in 1 iterations");
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

static void failureNan(int threads) {
    char err[ANCF_ERR_MAX] = "";
    int pf;
    ancfMesh *m = pinnedWire(0.999, &pf, err);
    ancfDynamicsDef dd = fastDef();
    dd.threads = threads;
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(d && ancfDynamicsStep(d, NULL, 0, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    /* an absurd force makes the iterates overflow */
    RT_CHECK(ancfMeshSetPointForce(m, pf, 1e300, 1e300, err, ANCF_ERR_MAX) == ANCF_OK);
    if (d) expectFailure(m, d, ANCF_ENAN, "non-finite");
    /* and the object goes on from the start of the failed step */
    RT_CHECK(ancfMeshSetPointForce(m, pf, 0.0, -10.0, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(d && ancfDynamicsStep(d, NULL, 0, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

/* the same with the force pass on 2 threads (the non-finite element found by either) */
static void test_failure_nan(void) {
    failureNan(1);
    failureNan(2);
}

static void test_bad_def_fields(void) {
    char err[ANCF_ERR_MAX] = "";
    int pf;
    ancfMesh *m = pinnedWire(0.999, &pf, err);
    ancfDynamicsDef dd = fastDef();
    ancfDynamics *d = NULL;
    dd.scheme = (ancfScheme)7;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL && !d);
    RT_CHECK(strstr(err, "ancfDynamicsDef.scheme") != NULL);
    printf("  %s\n", err);
    dd = fastDef();
    dd.tolCorrection = 0.0;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL && !d);
    RT_CHECK(strstr(err, "ancfDynamicsDef.tolCorrection") != NULL);
    printf("  %s\n", err);
    const int badThreads[2] = {0, 17};
    for (int k = 0; k < 2; k++) {
        dd = fastDef();
        dd.threads = badThreads[k];
        RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL && !d);
        RT_CHECK(strstr(err, "ancfDynamicsDef.threads") != NULL);
        printf("  %s\n", err);
    }
    ancfMeshDestroy(m);
}

int main(int argc, char **argv) {
    RT_RUN(test_fast_vs_tight_reference);
    RT_RUN(test_rerun_bit_identical);
    RT_RUN(test_threads_bit_identical);
    RT_RUN(test_failed_step_leaves_no_trace);
    RT_RUN(test_failure_singular);
    RT_RUN(test_failure_noconv);
    RT_RUN(test_failure_nan);
    RT_RUN(test_bad_def_fields);
    return rtFinish();
}
