/* test_warnings.c - the warning channel of ancf (ancf.h, ancfWarning): each warning is raised
 * where its trouble happens, counted per run and reported per call, and a run without the
 * trouble raises none.
 *
 * Model: the EN 50318 contact wire (20 kN, 1.35 kg/m, EA = 17.7 MN, EI = 195 N m^2) over one
 * 60 m span of 120 elements, pinned at both ends, sagged under gravity (static start). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ancf.h"
#include "rtest.h"

enum { NE = 120, NN = NE + 1 };

static ancfMesh *span(int *w) {
    char err[ANCF_ERR_MAX];
    double x[NN], z[NN];
    for (int k = 0; k < NN; k++) {
        x[k] = 60.0 * k / NE;
        z[k] = 0.0;
    }
    ancfMesh *m = NULL;
    RT_CHECK(ancfMeshCreate(&m, err, sizeof err) == ANCF_OK);
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = NN;
    wd.x = x;
    wd.z = z;
    wd.lambda0 = 1.0 / (1.0 + 20e3 / wd.material.EA);
    RT_CHECK(ancfMeshAddWire(m, &wd, w, err, sizeof err) == ANCF_OK);
    RT_CHECK(ancfMeshFixNode(m, ancfWireNode(m, *w, 0), ANCF_FIX_POSITION, err, sizeof err) ==
             ANCF_OK);
    RT_CHECK(ancfMeshFixNode(m, ancfWireNode(m, *w, NE), ANCF_FIX_POSITION, err, sizeof err) ==
             ANCF_OK);
    RT_CHECK(ancfMeshFinalize(m, err, sizeof err) == ANCF_OK);
    ancfStaticDef sd = ancfDefaultStaticDef();
    ancfStaticReport sr;
    RT_CHECK(ancfStaticSolve(m, &sd, &sr, err, sizeof err) == ANCF_OK);
    RT_CHECK(sr.warnings == 0u);
    return m;
}

/* Steps of each run that reported each warning (from the step reports). */
static long reported[ANCF_WARN_COUNT];

/* Runs steps steps of dd with a force fz [N] at mid-span switched on at the first step;
 * returns the dynamics object (the mesh in *mesh), the OR of the step reports' warnings
 * and, in reported[], how many steps reported each. */
static ancfDynamics *run(const ancfDynamicsDef *dd, double fz, int steps, ancfMesh **mesh,
                         unsigned *warnings, int *maxIterations) {
    memset(reported, 0, sizeof reported);
    char err[ANCF_ERR_MAX];
    int w;
    ancfMesh *m = *mesh = span(&w);
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, dd, &d, err, sizeof err) == ANCF_OK);
    *warnings = 0u;
    *maxIterations = 0;
    for (int s = 0; s < steps && d; s++) {
        ancfPointLoad ld = {{w, 30.0}, 0.0, fz};
        ancfStepReport rep;
        if (ancfDynamicsStep(d, &ld, 1, &rep, err, sizeof err) != ANCF_OK) {
            printf("  step %d: %s\n", s, err);
            RT_CHECK(0);
            break;
        }
        *warnings |= rep.warnings;
        for (int k = 0; k < ANCF_WARN_COUNT; k++)
            reported[k] += (rep.warnings >> k) & 1u;
        if (rep.iterations > *maxIterations) *maxIterations = rep.iterations;
    }
    return d;
}

static void printCounts(const char *what, const ancfDynamics *d, int maxIt) {
    printf("  %s (max %d iterations/step):", what, maxIt);
    for (int w = 0; w < ANCF_WARN_COUNT; w++) {
        long n = ancfDynamicsWarningCount(d, (ancfWarning)w);
        printf(" %s %ld", ancfWarningName((ancfWarning)w), n);
        RT_CHECK(n == reported[w]); /* the run's count is the sum of the step reports */
    }
    printf("\n");
}

/* A 2 kN blow switched on at once at mid-span of the resting wire (twenty times the contact
 * force): the wire kinks under it and the factor kept from the resting wire is far from the
 * tangent, so Newton needs more than slowIterations = 4 corrections in many of the first 20
 * steps (11 on the development machine).  The same run under the 100 N of a pantograph
 * needs no more than 2 and raises nothing. */
static void test_newton_slow(void) {
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    ancfMesh *m;
    unsigned wm;
    int maxIt;
    ancfDynamics *d = run(&dd, 2.0e3, 20, &m, &wm, &maxIt);
    printCounts("2 kN blow", d, maxIt);
    long slow = ancfDynamicsWarningCount(d, ANCF_WARN_NEWTON_SLOW);
    RT_CHECK(maxIt > dd.slowIterations);
    RT_CHECK(slow >= 1 && slow <= 20);
    RT_CHECK(wm & (1u << ANCF_WARN_NEWTON_SLOW));
    RT_CHECK(ancfDynamicsWarningCount(d, ANCF_WARN_NEWTON_STAGNATED) == 0);
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_NEWTON_SLOW), "ANCF_WARN_NEWTON_SLOW") == 0);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);

    d = run(&dd, 100.0, 20, &m, &wm, &maxIt);
    printCounts("100 N", d, maxIt);
    RT_CHECK(wm == 0u);
    for (int w = 0; w < ANCF_WARN_COUNT; w++)
        RT_CHECK(ancfDynamicsWarningCount(d, (ancfWarning)w) == 0);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

/* A step tolerance of 1e-4 m (a tenth of a millimetre, instead of 1e-10 m) with the scaled
 * test off: the iteration stops on the small correction while the residual is still far
 * above max(tolResidual, floor), and every such step is reported.  With the default
 * definition the same run converges on the scaled test and raises nothing. */
static void test_newton_stagnated(void) {
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.tolDisplacement = 0.0;
    dd.tolStep = 1e-4;
    ancfMesh *m;
    unsigned wm;
    int maxIt;
    ancfDynamics *d = run(&dd, 100.0, 20, &m, &wm, &maxIt);
    printCounts("tolStep 1e-4 m", d, maxIt);
    long st = ancfDynamicsWarningCount(d, ANCF_WARN_NEWTON_STAGNATED);
    RT_CHECK(st >= 1 && st <= 20);
    RT_CHECK(wm & (1u << ANCF_WARN_NEWTON_STAGNATED));
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_NEWTON_STAGNATED), "ANCF_WARN_NEWTON_STAGNATED") ==
             0);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);

    dd = ancfDefaultDynamicsDef();
    d = run(&dd, 100.0, 20, &m, &wm, &maxIt);
    printCounts("default definition", d, maxIt);
    RT_CHECK(wm == 0u);
    RT_CHECK(ancfDynamicsWarningCount(d, ANCF_WARN_NEWTON_STAGNATED) == 0);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

int main(int argc, char **argv) {
    RT_RUN(test_newton_slow);
    RT_RUN(test_newton_stagnated);
    return rtFinish();
}
