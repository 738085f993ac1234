/* test_catenary_sensitivity.c - sensitivity of the static catenary to its [choice] defaults.
 *
 * The steady arm's vertical stiffness (300 N/m) is a modelling choice of en50318.md, not a
 * sourced value.  This test prints how the static elasticity at a support and at mid-span
 * depends on it, and checks the result against an exact property of a linear system: a
 * grounded spring k at the loaded point adds exactly k to the point's stiffness, so
 * 1/e(k) - 1/e(0) = k at a support (e = elasticity, m/N).  The test force is small (10 N)
 * so that the catenary stays in its linear range (no dropper goes slack); the remaining
 * nonlinearity of the wires bounds the tolerance (1 %). */
#include "ancf_catenary.h"
#include "rtest.h"

static ancfCatenary *build(double steadyArmStiffness) {
    char err[ANCF_ERR_MAX] = "";
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    def.spanCount = 5; /* support 2 and span 2 are far enough from the ends for this check */
    def.steadyArmStiffness = steadyArmStiffness;
    ancfCatenary *cat = NULL;
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, ANCF_ERR_MAX);
    RT_CHECK(s == ANCF_OK);
    if (s != ANCF_OK) fprintf(stderr, "  %s\n", err);
    return cat;
}

static void test_steady_arm_stiffness(void) {
    const double ks[] = {0.0, 100.0, 300.0, 1000.0, 3000.0};
    const int nk = (int)(sizeof ks / sizeof ks[0]);
    double eSupport[5], eMid[5];
    printf("  steady-arm k [N/m]   support [mm/N]   mid-span [mm/N]\n");
    for (int i = 0; i < nk; i++) {
        char err[ANCF_ERR_MAX] = "";
        ancfCatenary *cat = build(ks[i]);
        if (!cat) return;
        double xs = ancfCatenarySupportX(cat, 2), xm = 0.5 * (xs + ancfCatenarySupportX(cat, 3));
        RT_CHECK(ancfCatenaryElasticity(cat, xs, 10.0, &eSupport[i], err, ANCF_ERR_MAX) == ANCF_OK);
        RT_CHECK(ancfCatenaryElasticity(cat, xm, 10.0, &eMid[i], err, ANCF_ERR_MAX) == ANCF_OK);
        printf("  %17.0f %16.4f %17.4f\n", ks[i], 1e3 * eSupport[i], 1e3 * eMid[i]);
        ancfCatenaryDestroy(cat);
    }
    for (int i = 1; i < nk; i++) {
        /* exact additivity of a parallel spring at the loaded point */
        RT_REL(1.0 / eSupport[i] - 1.0 / eSupport[0], ks[i], 0.01);
        /* a stiffer arm never makes the wire softer anywhere */
        RT_CHECK(eSupport[i] < eSupport[i - 1]);
        RT_CHECK(eMid[i] < eMid[i - 1]);
    }
    /* the documented conclusion of en50318.md: a weak arm (<= 1 kN/m) changes the support
     * stiffness of a few kN/m only by its own value, i.e. by less than a quarter here */
    RT_CHECK(eSupport[0] / eSupport[3] < 1.25);
}

int main(int argc, char **argv) {
    RT_RUN(test_steady_arm_stiffness);
    return rtFinish();
}
