/* test_softness.c - the ERP/CFM mapping of a spring-damper, checked against a simulation:
 * one ODE body on a soft contact-free ball joint row must move like the damped oscillator
 * integrated by ODE's own semi-implicit step, and the algebra against its inverse. */
#include "railode.h"
#include "rtest.h"

#include <string.h>

#include <ode/ode.h>

/* Inverse relations: k = ERP / (h CFM), c = (1 - ERP) / CFM. */
static void test_softness_roundtrip(void) {
    double h = 1e-4, k = 5e4, c = 30.0, erp = 0, cfm = 0;
    char err[RO_ERR_MAX] = "";
    RT_CHECK(roSoftnessFromSpringDamper(h, k, c, &erp, &cfm, err, sizeof err) == RO_OK);
    RT_REL(erp / (h * cfm), k, 1e-12);
    RT_REL((1.0 - erp) / cfm, c, 1e-12);
    RT_CHECK(erp > 0 && erp < 1);
}

/* Expects RO_EINVAL from the arguments and a message containing want. */
static void expectBad(double h, double k, double c, const char *want) {
    double erp = -7, cfm = -7;
    char err[RO_ERR_MAX] = "";
    RT_CHECK(roSoftnessFromSpringDamper(h, k, c, &erp, &cfm, err, sizeof err) == RO_EINVAL);
    RT_CHECK(strstr(err, want) != NULL);
    RT_CHECK(erp == -7 && cfm == -7); /* outputs untouched on failure */
    printf("  %s\n", err);
}

static void test_softness_rejects_bad_input(void) {
    expectBad(0.0, 1.0, 1.0,
              "roSoftnessFromSpringDamper: h = 0 is out of range, expected (0, inf)");
    expectBad(1e-3, -1.0, 1.0, "roSoftnessFromSpringDamper: k = -1 is out of range");
    expectBad(1e-3, 1.0, -1.0, "roSoftnessFromSpringDamper: c = -1 is out of range");
    expectBad(1e-3, 0.0, 0.0, "k = c = 0 is a free joint");
    expectBad(1e-3, NAN, 1.0, "roSoftnessFromSpringDamper: k = nan is not a finite number");
    expectBad(INFINITY, 1.0, 1.0, "h = inf is not a finite number");
    /* a NULL buffer is allowed, the status alone tells */
    RT_CHECK(roSoftnessFromSpringDamper(0.0, 1.0, 1.0, NULL, NULL, NULL, 0) == RO_EINVAL);
}

/* The status values of CONTRIBUTING.md, equal to those of ancf and contact. */
static void test_status_vocabulary(void) {
    RT_CHECK(RO_OK == 0 && RO_EINVAL == 1 && RO_ESTATE == 2 && RO_ENOMEM == 3 && RO_EIO == 4);
    RT_CHECK(RO_EFORMAT == 5 && RO_ENOCONV == 6 && RO_ESINGULAR == 7 && RO_ENAN == 8);
    RT_CHECK(RO_ENOCONTACT == 9);
    RT_CHECK(strcmp(roStatusName(RO_ENOCONTACT), "RO_ENOCONTACT") == 0);
    RT_CHECK(strcmp(roStatusName(RO_EUNSTABLE), "RO_EUNSTABLE") == 0);
    RT_CHECK(strcmp(roStatusName(RO_EINVAL), "RO_EINVAL") == 0);
    RT_CHECK(strcmp(roStatusName((roStatus)42), "RO_UNKNOWN") == 0);
}

/* A body of mass m on a vertical slider whose two stops at 0 make its limit row a soft
 * spring-damper with the given ERP/CFM; it starts at z = 0 moving up at 0.01 m/s. */
static dBodyID softSlider(dWorldID w, double m, double erp, double cfm) {
    dWorldSetGravity(w, 0, 0, 0);
    dBodyID b = dBodyCreate(w);
    dMass mass;
    dMassSetSphereTotal(&mass, m, 0.1);
    dBodySetMass(b, &mass);
    dBodySetPosition(b, 0, 0, 0);
    dJointID j = dJointCreateSlider(w, 0);
    dJointAttach(j, b, 0);
    dJointSetSliderAxis(j, 0, 0, 1);
    dJointSetSliderParam(j, dParamLoStop, 0.0);
    dJointSetSliderParam(j, dParamHiStop, 0.0);
    dJointSetSliderParam(j, dParamStopERP, erp);
    dJointSetSliderParam(j, dParamStopCFM, cfm);
    dBodySetLinearVel(b, 0, 0, 0.01);
    return b;
}

/* A body of mass m hangs on a slider joint row made soft with ERP/CFM from (k, c): its
 * free oscillation must have the period 2 pi sqrt(m/k) of the spring it represents (to
 * 1 %, the first-order step's period error at h = T/600 is far below that). */
static void test_softness_in_ode(void) {
    const double m = 10.0, k = 4000.0, c = 0.0, h = 1e-4;
    double erp, cfm;
    RT_CHECK(roSoftnessFromSpringDamper(h, k, c, &erp, &cfm, NULL, 0) == RO_OK);
    dInitODE2(0);
    dWorldID w = dWorldCreate();
    dBodyID b = softSlider(w, m, erp, cfm);
    /* time the first two upward zero crossings of z */
    double t = 0, prevZ = 0, tUp[2] = {0, 0};
    int ups = 0;
    for (int i = 0; i < 200000 && ups < 2; i++) {
        dWorldStep(w, h);
        t += h;
        double z = dBodyGetPosition(b)[2];
        if (i > 10 && prevZ < 0 && z >= 0) tUp[ups++] = t;
        prevZ = z;
    }
    RT_CHECK(ups == 2);
    RT_REL(tUp[1] - tUp[0], 2 * M_PI * sqrt(m / k), 0.01);
    dWorldDestroy(w);
    dCloseODE();
}

/* The damper half of the mapping: the same slider with c > 0 must decay with the
 * logarithmic decrement of the damped oscillator, 2 pi zeta / sqrt(1 - zeta^2) with
 * zeta = c / (2 sqrt(k m)) (zeta = 0.1 here), to 2 % (ODE's first-order step at h = T/3000
 * shifts the decrement by far less). */
static void test_softness_damper_in_ode(void) {
    const double m = 10.0, k = 4000.0, c = 40.0, h = 1e-4;
    const double zeta = c / (2.0 * sqrt(k * m));
    double erp, cfm;
    RT_CHECK(roSoftnessFromSpringDamper(h, k, c, &erp, &cfm, NULL, 0) == RO_OK);
    dInitODE2(0);
    dWorldID w = dWorldCreate();
    dBodyID b = softSlider(w, m, erp, cfm);
    /* the first two maxima of z */
    double zPrev2 = 0, zPrev = 0, peak[2] = {0, 0};
    int peaks = 0;
    for (int i = 0; i < 200000 && peaks < 2; i++) {
        dWorldStep(w, h);
        double z = dBodyGetPosition(b)[2];
        if (i > 2 && zPrev > zPrev2 && zPrev >= z && zPrev > 0) peak[peaks++] = zPrev;
        zPrev2 = zPrev;
        zPrev = z;
    }
    RT_CHECK(peaks == 2);
    if (peaks == 2) RT_REL(log(peak[0] / peak[1]), 2 * M_PI * zeta / sqrt(1 - zeta * zeta), 0.02);
    dWorldDestroy(w);
    dCloseODE();
}

int main(int argc, char **argv) {
    RT_RUN(test_softness_roundtrip);
    RT_RUN(test_softness_rejects_bad_input);
    RT_RUN(test_status_vocabulary);
    RT_RUN(test_softness_in_ode);
    RT_RUN(test_softness_damper_in_ode);
    return rtFinish();
}
