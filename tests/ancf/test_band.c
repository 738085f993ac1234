/* test_band.c - the two numberings of the free coordinates and the dynamics on each.
 *
 * ancfMeshFinalize numbers the free coordinates node by node in reverse Cuthill-McKee
 * order when that keeps every matrix entry within 32 coordinates of the diagonal (a line:
 * the catenary), and the dynamics then factor and solve with their own band code
 * (ancf/band.c); otherwise it takes CHOLMOD's fill-reducing order and the dynamics use
 * CHOLMOD.  This test runs both paths on meshes at rest in static equilibrium (found by
 * ancfStaticSolve, which always factors with CHOLMOD: an independent solver): a step of
 * either scheme must keep the state, so a wrong factor or solve shows as drift or as extra
 * Newton corrections.
 *   - band path: the 3-span catenary of the dynamics tests;
 *   - CHOLMOD path: a 20 m wire of 40 elements hung by 11 springs from one short wire above
 *     it (a hub: the short wire's 2 nodes neighbour 22 nodes of the long one, so no
 *     numbering has a half-bandwidth below 11 nodes = 44 coordinates > 32).
 * Drift tolerance 1e-9 m over 50 steps of 1 ms: the start accelerations are the static
 * residual (< 1e-6 N) over the mass, ~1e-6 m/s^2, i.e. ~1e-9 m in 50 ms. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ancf.h"
#include "rtest.h"
#include "short_run.h"

/* The hub mesh (see the top of the file), finalised, in static equilibrium; NULL on failure. */
static ancfMesh *hubMesh(void) {
    char err[ANCF_ERR_MAX] = "";
    ancfMesh *m = NULL;
    RT_CHECK(ancfMeshCreate(&m, err, sizeof err) == ANCF_OK);
    if (!m) return NULL;
    double xa[41], za[41], xb[2] = {9.5, 10.5}, zb[2] = {1.0, 1.0};
    for (int i = 0; i < 41; i++) {
        xa[i] = 0.5 * i;
        za[i] = 0.0;
    }
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = 41;
    wd.x = xa;
    wd.z = za;
    wd.lambda0 = 0.999;
    int a = -1, b = -1;
    RT_CHECK(ancfMeshAddWire(m, &wd, &a, err, sizeof err) == ANCF_OK);
    wd.nodeCount = 2;
    wd.x = xb;
    wd.z = zb;
    wd.lambda0 = 1.0;
    RT_CHECK(ancfMeshAddWire(m, &wd, &b, err, sizeof err) == ANCF_OK);
    RT_CHECK(ancfMeshFixNode(m, ancfWireNode(m, a, 0), ANCF_FIX_POSITION, err, sizeof err) ==
             ANCF_OK);
    RT_CHECK(ancfMeshFixNode(m, ancfWireNode(m, a, 40), ANCF_FIX_POSITION, err, sizeof err) ==
             ANCF_OK);
    for (int k = 0; k < 2; k++) /* the hub held fully */
        RT_CHECK(ancfMeshFixNode(m, ancfWireNode(m, b, k), ANCF_FIX_ALL, err, sizeof err) ==
                 ANCF_OK);
    for (int i = 0; i <= 10; i++) {
        ancfSpringDef sd = ancfDefaultSpringDef();
        sd.a = (ancfPoint){b, 0.5};
        sd.b = (ancfPoint){a, 2.0 * i};
        sd.k = 1e4;
        sd.law = ANCF_SPRING_LINEAR;
        sd.freeLength = hypot(10.0 - 2.0 * i, 1.0);
        RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, sizeof err) == ANCF_OK);
    }
    RT_CHECK(ancfMeshFinalize(m, err, sizeof err) == ANCF_OK);
    ancfStaticDef sdef = ancfDefaultStaticDef();
    ancfStaticReport rep;
    ancfStatus s = ancfStaticSolve(m, &sdef, &rep, err, sizeof err);
    RT_CHECK(s == ANCF_OK);
    if (s != ANCF_OK) {
        printf("  %s\n", err);
        ancfMeshDestroy(m);
        return NULL;
    }
    return m;
}

/* 50 steps of scheme on m from its state; returns the largest drift of any coordinate [m]
 * and the corrections in *iters (-1 and a failed check on failure). */
static double stayAtRest(ancfMesh *m, ancfScheme scheme, long *iters) {
    char err[ANCF_ERR_MAX] = "";
    int nq = 4 * ancfMeshNodeCount(m);
    double *q0 = malloc(sizeof(double) * nq), *q = malloc(sizeof(double) * nq);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.scheme = scheme;
    ancfDynamics *d = NULL;
    ancfStatus s = q0 && q ? ancfDynamicsCreate(m, &dd, &d, err, sizeof err) : ANCF_ENOMEM;
    RT_CHECK(s == ANCF_OK);
    double drift = -1.0;
    if (s == ANCF_OK) {
        ancfMeshGetState(m, q0, NULL);
        for (int k = 0; s == ANCF_OK && k < 50; k++)
            s = ancfDynamicsStep(d, NULL, 0, NULL, err, sizeof err);
        RT_CHECK(s == ANCF_OK);
        if (s != ANCF_OK) printf("  %s\n", err);
        ancfMeshGetState(m, q, NULL);
        drift = 0.0;
        for (int i = 0; i < nq; i++)
            drift = fmax(drift, fabs(q[i] - q0[i]));
        ancfDynamicsCounters(d, NULL, iters, NULL);
        ancfMeshSetState(m, q0, NULL, err, sizeof err); /* the next run starts at rest again */
    }
    ancfDynamicsDestroy(d);
    free(q0);
    free(q);
    return drift;
}

static void checkAtRest(ancfMesh *m, const char *what) {
    for (int k = 0; k < 2; k++) {
        long iters = -1;
        ancfScheme scheme = k ? ANCF_SCHEME_MODIFIED_NEWTON : ANCF_SCHEME_NEWTON;
        double drift = stayAtRest(m, scheme, &iters);
        printf("  %s, %s scheme: %d unknowns, 50 steps: drift %.3e m (tolerance 1e-9 m), %ld "
               "corrections\n",
               what, k ? "fast" : "reference", ancfMeshDofCount(m), drift, iters);
        RT_CHECK(drift >= 0.0 && drift <= 1e-9);
        RT_CHECK(iters >= 0 && iters <= 2 * 50); /* at rest: at most two per step */
    }
}

static void test_band_path_at_rest(void) {
    ancfCatenary *cat = shortRunCatenary();
    if (!cat) return;
    checkAtRest(ancfCatenaryMesh(cat), "catenary (band numbering)");
    ancfCatenaryDestroy(cat);
}

static void test_fill_reducing_path_at_rest(void) {
    ancfMesh *m = hubMesh();
    if (!m) return;
    checkAtRest(m, "hub (fill-reducing numbering)");
    ancfMeshDestroy(m);
}

int main(int argc, char **argv) {
    RT_RUN(test_band_path_at_rest);
    RT_RUN(test_fill_reducing_path_at_rest);
    return rtFinish();
}
