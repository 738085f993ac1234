/* test_long_catenary.c - slow validations of the EN 50318 catenary's dynamics under a
 * constant 120 N uplift force moving at 250 km/h (the pantograph's static force and the
 * first EN 50318 speed, en50318.md).
 *
 * Reference: convergence.  en50318.md (modelling lessons) reports that with 0.5 m elements
 * and 1 ms steps the results did not move when the step or the element length was halved;
 * this test measures the same for our model on the largest uplift of the contact wire at
 * the support between the two analysis spans (x = 300 m) and under the load.
 * Tolerance 0.5 %, from the discretisation: at 1 ms the generalised-alpha period error at
 * 20 Hz (the EN 50318 filter limit) is (omega h)^2/12 = 0.13 %, and 0.5 m elements put
 * 12 elements on the 6 m wavelength of a 20 Hz wave (c = 121.7 m/s), whose cubic Hermite
 * dispersion error is of the same order; the measured changes were 0.04 - 0.24 %.
 * The load runs from x = 0 to 330 m, past the support.  A run at 300 km/h checks that the
 * uplift grows as the load speed approaches the wave speed (ancf.md item 7). */
#include "ancf_catenary.h"
#include "rtest.h"

static char err[ANCF_ERR_MAX];

typedef struct Result {
    double supportUplift; /* max uplift at x = 300 m [m] */
    double loadUplift;    /* max uplift under the load for 240 <= x <= 330 m [m] */
    double staticUplift;  /* 120 N static at 300 m: force * elasticity [m] */
    int ok;
} Result;

static Result run(double elementLength, double dt, double speedKmh) {
    Result res = {0, 0, 0, 0};
    const double v = speedKmh / 3.6, F = 120.0, xSup = 300.0, xEnd = 330.0;
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    def.elementLength = elementLength;
    ancfCatenary *cat = NULL;
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, ANCF_ERR_MAX);
    if (s != ANCF_OK) {
        fprintf(stderr, "ancfCatenaryCreate: %s\n", err);
        RT_CHECK(s == ANCF_OK);
        return res;
    }
    ancfMesh *m = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    double e;
    RT_CHECK(ancfCatenaryElasticity(cat, xSup, 100.0, &e, err, ANCF_ERR_MAX) == ANCF_OK);
    res.staticUplift = F * e;
    double sSup, r[2], z0;
    RT_CHECK(ancfWireLocateX(m, cw, xSup, &sSup, NULL, 0) == ANCF_OK);
    ancfPoint ps = {cw, sSup};
    ancfWireEval(m, ps, r, NULL, NULL, NULL, 0);
    z0 = r[1];

    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.h = dt;
    ancfDynamics *dyn = NULL;
    ancfDynamicsCreate(m, &dd, &dyn, err, ANCF_ERR_MAX);
    RT_CHECK(dyn != NULL);
    if (!dyn) {
        ancfCatenaryDestroy(cat);
        return res;
    }
    int steps = (int)(xEnd / (v * dt));
    res.ok = 1;
    for (int k = 0; k < steps; k++) {
        double x = v * (k + 0.5) * dt, zs;
        ancfPointLoad load = {{cw, 0.0}, 0.0, F};
        if (ancfWireLocateX(m, cw, x, &load.p.s, NULL, 0) != ANCF_OK) {
            res.ok = 0;
            break;
        }
        ancfStepReport sr;
        if (ancfDynamicsStep(dyn, &load, 1, &sr, err, ANCF_ERR_MAX) != ANCF_OK) {
            fprintf(stderr, "step %d: %s\n", k, err);
            res.ok = 0;
            break;
        }
        ancfWireEval(m, ps, r, NULL, NULL, NULL, 0);
        if (r[1] - z0 > res.supportUplift) res.supportUplift = r[1] - z0;
        if (x >= 240.0) {
            ancfWireEval(m, load.p, r, NULL, NULL, NULL, 0);
            ancfCatenaryStaticHeight(cat, x, &zs, NULL, 0);
            if (r[1] - zs > res.loadUplift) res.loadUplift = r[1] - zs;
        }
    }
    RT_CHECK(res.ok);
    printf("  %g km/h, element %.3f m, dt %.4f s: max uplift at the support %.3f mm, under the "
           "load %.3f mm (static 120 N at the support %.3f mm)\n",
           speedKmh, elementLength, dt, res.supportUplift * 1e3, res.loadUplift * 1e3,
           res.staticUplift * 1e3);
    fflush(stdout);
    for (int w = 0; w < ANCF_WARN_COUNT; w++) { /* no numerical trouble expected */
        long n = ancfDynamicsWarningCount(dyn, (ancfWarning)w);
        if (n != 0) printf("  unexpected %s: %ld steps\n", ancfWarningName((ancfWarning)w), n);
        RT_CHECK(n == 0);
    }
    ancfDynamicsDestroy(dyn);
    ancfCatenaryDestroy(cat);
    return res;
}

static void test_moving_load_converged(void) {
    Result base = run(0.5, 1e-3, 250.0);
    Result halfDt = run(0.5, 5e-4, 250.0);
    Result halfH = run(0.25, 1e-3, 250.0);
    Result fast = run(0.5, 1e-3, 300.0);
    if (!base.ok || !halfDt.ok || !halfH.ok || !fast.ok) return;
    RT_REL(halfDt.supportUplift, base.supportUplift, 0.005);
    RT_REL(halfDt.loadUplift, base.loadUplift, 0.005);
    RT_REL(halfH.supportUplift, base.supportUplift, 0.005);
    RT_REL(halfH.loadUplift, base.loadUplift, 0.005);
    /* a load moving at 0.57 of the wave speed lifts the support more than the same force
     * standing there (a string's steady moving-load deflection grows as 1/sqrt(1 - (v/c)^2)) */
    RT_CHECK(base.supportUplift > base.staticUplift);
    /* ... and more at 300 km/h (0.68 c) than at 250 km/h (0.57 c): ancf.md item 7 */
    RT_CHECK(fast.supportUplift > base.supportUplift);
}

int main(int argc, char **argv) {
    RT_RUN(test_moving_load_converged);
    return rtFinish();
}
