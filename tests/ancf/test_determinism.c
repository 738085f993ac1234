/* test_determinism.c - a rerun of the catenary dynamics is bit-identical (ARCHITECTURE.md).
 *
 * A short catenary (3 spans of the EN 50318 reference, 60 m each) is form-found and run for
 * 400 steps of 1 ms under a 120 N upward point load moving at 250 km/h from x = 50 m, twice
 * from scratch in one process (a new catenary and a new dynamics object each time).  Every
 * byte of the final q and v and every field of every step report are hashed with FNV-1a
 * (64 bit); the two hashes must be equal.  The check can fail: the same run under 121 N
 * must give another hash, else the hash would not cover the state it claims to.  Both
 * schemes of ancfDynamicsDef.scheme, each on its own. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_catenary.h"
#include "rtest.h"
#include "short_run.h"

/* One run from scratch; returns the hash (0 and a failed check when the run fails). */
static uint64_t runHash(ancfScheme scheme, double force, long *steps) {
    char err[ANCF_ERR_MAX] = "";
    ancfCatenary *cat = shortRunCatenary();
    if (!cat) return 0;
    ancfStatus s = ANCF_OK;
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.scheme = scheme;
    ancfDynamics *d = NULL;
    s = ancfDynamicsCreate(m, &dd, &d, err, sizeof err);
    RT_CHECK(s == ANCF_OK);
    uint64_t h = RT_HASH_START;
    const double speed = SHORT_RUN_SPEED;
    for (int k = 0; s == ANCF_OK && k < 400; k++) {
        ancfPointLoad load = {{cw, 0.0}, 0.0, force};
        s = ancfWireLocateX(m, cw, SHORT_RUN_X0 + speed * (k + 0.5) * dd.h, &load.p.s, err,
                            sizeof err);
        ancfStepReport rep;
        if (s == ANCF_OK) s = ancfDynamicsStep(d, &load, 1, &rep, err, sizeof err);
        if (s != ANCF_OK) {
            printf("  step %d: %s\n", k, err);
            break;
        }
        /* field by field: the struct's padding bytes are not part of the result */
        h = rtHash(h, &rep.iterations, sizeof rep.iterations);
        h = rtHash(h, &rep.factorizations, sizeof rep.factorizations);
        h = rtHash(h, &rep.residual, sizeof rep.residual);
        h = rtHash(h, &rep.tolerance, sizeof rep.tolerance);
        h = rtHash(h, &rep.warnings, sizeof rep.warnings);
    }
    RT_CHECK(s == ANCF_OK);
    int nq = 4 * ancfMeshNodeCount(m);
    double *q = malloc(sizeof(double) * nq), *v = malloc(sizeof(double) * nq);
    RT_CHECK(q && v);
    if (q && v) {
        ancfMeshGetState(m, q, v);
        h = rtHash(h, q, sizeof(double) * nq);
        h = rtHash(h, v, sizeof(double) * nq);
    }
    ancfDynamicsCounters(d, steps, NULL, NULL);
    free(q);
    free(v);
    ancfDynamicsDestroy(d);
    ancfCatenaryDestroy(cat);
    return s == ANCF_OK ? h : 0;
}

static void rerun(ancfScheme scheme, uint64_t golden) {
    long n1 = 0, n2 = 0, n3 = 0;
    uint64_t h1 = runHash(scheme, 120.0, &n1);
    uint64_t h2 = runHash(scheme, 120.0, &n2);
    uint64_t h3 = runHash(scheme, 121.0, &n3);
    printf("  120 N: %ld steps, hash %016llx and %016llx; 121 N: hash %016llx\n", n1,
           (unsigned long long)h1, (unsigned long long)h2, (unsigned long long)h3);
    RT_CHECK(n1 == 400 && n2 == 400 && n3 == 400);
    RT_CHECK(h1 != 0 && h1 == h2);
    RT_CHECK(h3 != h1);
#if defined(__x86_64__) && defined(__GLIBC__)
    /* The golden hash (Box2D's habit): the same bits in every build of this code on x86-64
     * glibc (Release and the sanitizer build alike; -ffp-contract=off, no -ffast-math).  A
     * change that moves it changes the results: say so in its commit.  Elsewhere libm's sqrt
     * is still exact, but CHOLMOD's BLAS and the compiler's code may round differently, so only
     * the two-run check holds there. */
    RT_CHECK(h1 == golden);
#else
    (void)golden;
#endif
}

static void test_rerun_bit_identical(void) {
    rerun(ANCF_SCHEME_NEWTON, UINT64_C(0xe9be172ad07ba555));
}

/* the fast scheme (ANCF_SCHEME_MODIFIED_NEWTON) likewise */
static void test_rerun_bit_identical_fast(void) {
    rerun(ANCF_SCHEME_MODIFIED_NEWTON, UINT64_C(0xb2fbbd20d55a42b7));
}

int main(int argc, char **argv) {
    RT_RUN(test_rerun_bit_identical);
    RT_RUN(test_rerun_bit_identical_fast);
    return rtFinish();
}
