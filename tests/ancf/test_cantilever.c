/* test_cantilever.c - large-deflection cantilever under a tip load, static (ancf.md item 1).
 *
 * L = 2 m, E = 2.07e11 Pa, b = h = 0.1 m (A = 0.01 m^2, I = b h^3/12 = 8.333e-6 m^4),
 * clamped at x = 0 (position and slope), tip force P = 3 EI/L^2 downward (PL^2/EI = 3).
 * Reference: converged tip displacement of the extensible planar element (Gerstmayr &
 * Irschik 2008, quoted in ancf.md): u_x = -0.508537304 m, u_z = -1.207239855 m.
 * Checks: tip within 1e-6 m with 16 elements and within 1e-7 m with 32; observed
 * convergence order >= 3.5 between 4, 8 and 16 elements (ancf.md: the error falls as
 * h^4-h^5). */
#include <math.h>
#include <stdio.h>

#include "ancf.h"
#include "rtest.h"

static const double LEN = 2.0, E = 2.07e11, B = 0.1;
static const double UX = -0.508537304, UZ = -1.207239855;

/* Solves the cantilever with ne elements; tip displacement into u, returns the status. */
static ancfStatus solve(int ne, double load, double EA, double tolRel, double u[2],
                        ancfStaticReport *rep) {
    char err[ANCF_ERR_MAX];
    double x[65], z[65];
    for (int k = 0; k <= ne; k++) {
        x[k] = LEN * k / ne;
        z[k] = 0.0;
    }
    double I = B * B * B * B / 12.0, EI = E * I;
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    ancfMeshSetGravity(m, 0.0, err, ANCF_ERR_MAX);
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = ne + 1;
    wd.x = x;
    wd.z = z;
    wd.material.EA = EA;
    wd.material.EI = EI;
    wd.material.rhoA = 7850.0 * B * B;
    int w = -1;
    ancfMeshAddWire(m, &wd, &w, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    ancfPoint tip = {w, LEN};
    double P = load * EI / (LEN * LEN);
    ancfMeshAddPointForce(m, tip, 0.0, -P, NULL, err, ANCF_ERR_MAX);
    ancfStatus st = ancfMeshFinalize(m, err, ANCF_ERR_MAX);
    if (st == ANCF_OK) {
        ancfStaticDef o = ancfDefaultStaticDef();
        o.loadSteps = 10;
        o.tolResidual = tolRel * P;
        o.tolStep = 1e-12;
        st = ancfStaticSolve(m, &o, rep, err, ANCF_ERR_MAX);
        RT_CHECK(!rep || rep->warnings == 0u); /* no tension-only springs: no active set */
    }
    if (st != ANCF_OK) printf("  %s: %s\n", ancfStatusName(st), err);
    double r[2];
    ancfWireEval(m, tip, r, NULL, NULL, NULL, 0);
    u[0] = r[0] - LEN;
    u[1] = r[1];
    ancfMeshDestroy(m);
    return st;
}

static void test_cantilever_convergence(void) {
    const int ns[4] = {4, 8, 16, 32};
    double errs[4];
    for (int i = 0; i < 4; i++) {
        double u[2];
        ancfStaticReport rep;
        /* residual tolerance 1e-9 P: a residual force of that size moves the tip by about
         * 1e-9 P / (3 EI/L^3) = 2e-9 m, far below the 1e-6 m checked; the roundoff floor of
         * the axial forces (~1e-16 EA / l per element) stays below it */
        RT_CHECK(solve(ns[i], 3.0, E * B * B, 1e-9, u, &rep) == ANCF_OK);
        errs[i] = hypot(u[0] - UX, u[1] - UZ);
        printf("  %2d elements: tip (%.9f, %.9f) m, error %.3e m, %d Newton iterations\n", ns[i],
               u[0], u[1], errs[i], rep.iterations);
        /* the task: within 1e-6 m with 16 elements (measured 0.88e-6 m; with a 5-point
         * axial rule it would be 1.10e-6 m, see element.c); and convergence to the
         * reference itself, not to a nearby limit: 32 elements within 1e-7 m (4.4e-8 m) */
        if (ns[i] == 16) {
            RT_NEAR(u[0], UX, 1e-6);
            RT_NEAR(u[1], UZ, 1e-6);
        }
        if (ns[i] == 32) RT_CHECK(errs[i] < 1e-7);
    }
    double o1 = log(errs[0] / errs[1]) / log(2.0), o2 = log(errs[1] / errs[2]) / log(2.0);
    double o3 = log(errs[2] / errs[3]) / log(2.0);
    printf("  observed order 4->8: %.2f, 8->16: %.2f, 16->32: %.2f\n", o1, o2, o3);
    RT_CHECK(o1 >= 3.5);
    RT_CHECK(o2 >= 3.5);
}

/* Inextensible elastica (ancf.md item 2), PL^2/EI = 3: u/L = 0.25442, v/L = 0.60325.
 * EA is raised 100-fold: the axial strain P/EA ~ 6e-6 then changes u/L, v/L by ~6e-6, the
 * reference is rounded to 5e-6 and 32 elements are converged to ~1e-6, so the tolerance
 * is 1.5e-5.  (A stiffer EA needs finer meshes: with EA x 1e4 and 16 elements the cable
 * element shows membrane locking, v/L = 0.60292.) */
static void test_elastica_inextensible(void) {
    double u[2];
    ancfStaticReport rep;
    RT_CHECK(solve(32, 3.0, 100.0 * E * B * B, 1e-8, u, &rep) == ANCF_OK);
    printf("  elastica: u/L = %.6f, v/L = %.6f\n", -u[0] / LEN, -u[1] / LEN);
    RT_NEAR(-u[0] / LEN, 0.25442, 1.5e-5);
    RT_NEAR(-u[1] / LEN, 0.60325, 1.5e-5);
}

int main(int argc, char **argv) {
    RT_RUN(test_cantilever_convergence);
    RT_RUN(test_elastica_inextensible);
    return rtFinish();
}
