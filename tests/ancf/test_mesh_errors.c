/* test_mesh_errors.c - every bad definition and numerical failure gives a status code and a
 * message naming the item, never a crash or a silent NaN.  One test each. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ancf.h"
#include "ancf_catenary.h"
#include "rtest.h"

static double X3[3] = {0.0, 1.0, 2.0}, Z3[3] = {0.0, 0.0, 0.0};

static ancfWireDef goodWire(void) {
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = 3;
    wd.x = X3;
    wd.z = Z3;
    wd.name = "cw";
    return wd;
}

/* Adds the wire def to a fresh mesh; expects EINVAL, no index and a message containing want. */
static void expectWireError(const ancfWireDef *wd, const char *want) {
    char err[ANCF_ERR_MAX] = "";
    ancfMesh *m = NULL;
    RT_CHECK(ancfMeshCreate(&m, err, ANCF_ERR_MAX) == ANCF_OK);
    int w = 7;
    RT_CHECK(ancfMeshAddWire(m, wd, &w, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(w == -1);
    RT_CHECK(strstr(err, want) != NULL);
    printf("  %s\n", err);
    ancfMeshDestroy(m);
}

static void test_zero_length_element(void) {
    double x[3] = {0.0, 1.0, 1.0};
    ancfWireDef wd = goodWire();
    wd.x = x;
    expectWireError(&wd, "element 1");
}

static void test_node_count(void) {
    ancfWireDef wd = goodWire();
    wd.nodeCount = 1; /* zero elements */
    expectWireError(&wd, "ancfWireDef.nodeCount = 1 is out of range, expected [2, inf)");
    wd.nodeCount = 0;
    expectWireError(&wd, "ancfWireDef.nodeCount = 0");
}

static void test_nan_coordinate(void) {
    double z[3] = {0.0, NAN, 0.0};
    ancfWireDef wd = goodWire();
    wd.z = z;
    expectWireError(&wd, "ancfWireDef.z[1] = nan is not a finite number");
}

static void test_zero_slope(void) {
    double sx[3] = {1.0, 0.0, 1.0}, sz[3] = {0.0, 0.0, 0.0};
    ancfWireDef wd = goodWire();
    wd.slopeX = sx;
    wd.slopeZ = sz;
    expectWireError(&wd, "node 1 has a zero slope");
}

static void test_bad_material(void) {
    ancfWireDef wd = goodWire();
    wd.material.EA = 0.0;
    expectWireError(&wd,
                    "wire 'cw': ancfWireDef.material.EA = 0 is out of range, expected (0, inf)");
    wd = goodWire();
    wd.material.EA = -5.0;
    expectWireError(&wd, "ancfWireDef.material.EA = -5");
    wd = goodWire();
    wd.material.rhoA = 0.0;
    expectWireError(&wd, "ancfWireDef.material.rhoA = 0");
    wd = goodWire();
    wd.material.EI = -1.0;
    expectWireError(&wd, "ancfWireDef.material.EI = -1");
    wd = goodWire();
    wd.material.beta = -1e-4;
    expectWireError(&wd, "ancfWireDef.material.beta = -0.0001");
}

static void test_bad_lambda0(void) {
    ancfWireDef wd = goodWire();
    wd.lambda0 = 0.0;
    expectWireError(&wd, "ancfWireDef.lambda0 = 0 is out of range, expected (0, 1.5]");
    double lam[2] = {1.0, 2.0};
    wd = goodWire();
    wd.elementLambda0 = lam;
    expectWireError(&wd, "ancfWireDef.elementLambda0[1] = 2");
}

/* A mesh with one good wire for the discrete-element tests. */
static ancfMesh *oneWire(int *w, char *err) {
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    ancfWireDef wd = goodWire();
    ancfMeshAddWire(m, &wd, w, err, ANCF_ERR_MAX);
    return m;
}

static void test_point_outside_wire(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfPoint p = {w, 2.5}; /* the wire is 2 m long */
    RT_CHECK(ancfMeshAddPointMass(m, p, 1.0, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "outside wire 'cw'") != NULL);
    printf("  %s\n", err);
    p.s = -0.1;
    RT_CHECK(ancfMeshAddPointForce(m, p, 0.0, 1.0, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "outside") != NULL);
    double r[2];
    p.s = 3.0;
    RT_CHECK(ancfWireEval(m, p, r, NULL, NULL, NULL, 0) == ANCF_EINVAL);
    ancfMeshDestroy(m);
}

static void test_unknown_wire(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfSpringDef sd = ancfDefaultSpringDef();
    sd.a.wire = w;
    sd.a.s = 0.5;
    sd.b.wire = 7;
    sd.b.s = 0.5;
    RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "unknown wire 7") != NULL);
    printf("  %s\n", err);
    ancfGroundSpringDef gd = ancfDefaultGroundSpringDef(); /* wire left at -1 */
    RT_CHECK(ancfMeshAddGroundSpring(m, &gd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "unknown wire -1") != NULL);
    ancfMeshDestroy(m);
}

static void test_bad_spring(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfSpringDef sd = ancfDefaultSpringDef();
    sd.a.wire = sd.b.wire = w;
    sd.a.s = 0.5;
    sd.b.s = 1.5;
    sd.k = 0.0;
    RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "spring 0: ancfSpringDef.k = 0 is out of range") != NULL);
    printf("  %s\n", err);
    sd.k = 1e5;
    sd.freeLength = -1.0;
    RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfSpringDef.freeLength = -1") != NULL);
    ancfGroundSpringDef gd = ancfDefaultGroundSpringDef();
    gd.p.wire = w;
    gd.kz = -300.0;
    RT_CHECK(ancfMeshAddGroundSpring(m, &gd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfGroundSpringDef.kz = -300") != NULL);
    ancfMeshDestroy(m);
}

static void test_call_order(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfStaticDef sd = ancfDefaultStaticDef();
    RT_CHECK(ancfStaticSolve(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_ESTATE);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    ancfDynamics *d = (ancfDynamics *)&dd; /* must be reset to NULL on failure */
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_ESTATE);
    RT_CHECK(d == NULL);
    RT_CHECK(strstr(err, "Finalize") != NULL);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfWireDef wd = goodWire();
    RT_CHECK(ancfMeshAddWire(m, &wd, NULL, err, ANCF_ERR_MAX) == ANCF_ESTATE);
    RT_CHECK(strstr(err, "finalised") != NULL);
    printf("  %s\n", err);
    RT_CHECK(ancfMeshFixNode(m, 0, ANCF_FIX_X, err, ANCF_ERR_MAX) == ANCF_ESTATE);
    ancfMeshDestroy(m);
    /* an empty mesh cannot be finalised */
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    ancfMeshDestroy(m);
}

/* An unsupported wire under gravity: the stiffness has rigid-body modes. */
static void test_singular_unsupported(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfStaticDef sd = ancfDefaultStaticDef();
    RT_CHECK(ancfStaticSolve(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_ESINGULAR);
    RT_CHECK(strstr(err, "singular") != NULL);
    printf("  %s\n", err);
    double f[2];
    RT_CHECK(ancfModalAnalysis(m, 2, f, NULL, err, ANCF_ERR_MAX) == ANCF_ESINGULAR);
    ancfMeshDestroy(m);
}

/* Newton non-convergence: a slack (unstressed) cable with a pinned end, 1 iteration
 * allowed for a large-deflection problem. */
static void test_newton_noconv(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    ancfPoint tip = {w, 2.0};
    ancfMeshAddPointForce(m, tip, 0.0, -500.0, NULL, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    double q0[12];
    ancfMeshGetState(m, q0, NULL);
    ancfStaticDef o = ancfDefaultStaticDef();
    o.maxIterations = 1;
    RT_CHECK(ancfStaticSolve(m, &o, NULL, err, ANCF_ERR_MAX) == ANCF_ENOCONV);
    RT_CHECK(strstr(err, "did not converge") != NULL);
    printf("  %s\n", err);
    /* the state is left as it was */
    double q1[12];
    ancfMeshGetState(m, q1, NULL);
    RT_CHECK(memcmp(q0, q1, sizeof q0) == 0);
    ancfMeshDestroy(m);
}

/* NaN: rejected in a state, and a step that blows up reports ENAN (or ENOCONV) with the
 * time, leaving the mesh at the start of the step. */
static void test_nan_state(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    int pf = -1;
    ancfMeshAddPointForce(m, (ancfPoint){w, 2.0}, 0.0, 0.0, &pf, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    double q[12], v[12] = {0};
    ancfMeshGetState(m, q, NULL);
    q[5] = NAN;
    RT_CHECK(ancfMeshSetState(m, q, v, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "node 1 (z)") != NULL && strstr(err, "is not a finite number") != NULL);
    printf("  %s\n", err);
    ancfMeshGetState(m, q, NULL);
    RT_CHECK(isfinite(q[5]));
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(d != NULL);
    RT_CHECK(ancfDynamicsStep(d, NULL, 0, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    double qs[12];
    ancfMeshGetState(m, qs, NULL);
    /* an absurd force makes the Newton iterates overflow */
    RT_CHECK(ancfMeshSetPointForce(m, pf, 1e300, 1e300, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfStatus st = ancfDynamicsStep(d, NULL, 0, NULL, err, ANCF_ERR_MAX);
    RT_CHECK(st == ANCF_ENAN || st == ANCF_ENOCONV);
    RT_CHECK(strstr(err, "t = 0.002") != NULL);
    printf("  %s: %s\n", ancfStatusName(st), err);
    ancfMeshGetState(m, q, NULL);
    RT_CHECK(memcmp(q, qs, sizeof q) == 0);
    RT_NEAR(ancfDynamicsTime(d), 0.001, 1e-15);
    /* a NaN load is refused before anything moves */
    ancfPointLoad ld = {{w, 1.0}, NAN, 0.0};
    RT_CHECK(ancfDynamicsStep(d, &ld, 1, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

static void test_bad_options(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    ancfDynamics *d = NULL;
    dd.h = 0.0;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.h = 0 is out of range, expected (0, 1]") != NULL);
    printf("  %s\n", err);
    dd.h = 1e300; /* a step of 1e300 s is no time step */
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.h = 1e+300") != NULL);
    dd = ancfDefaultDynamicsDef();
    dd.rhoInf = 1.5;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.rhoInf = 1.5") != NULL);
    /* an infinite tolerance would accept the predictor as the solution */
    dd = ancfDefaultDynamicsDef();
    dd.tolResidual = INFINITY;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.tolResidual = inf is not a finite number") != NULL);
    printf("  %s\n", err);
    dd = ancfDefaultDynamicsDef();
    dd.tolStep = INFINITY;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.tolStep") != NULL);
    dd = ancfDefaultDynamicsDef();
    dd.maxIterations = 0;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef.maxIterations = 0 is out of range, expected [1, 1000]") !=
             NULL);
    RT_CHECK(d == NULL);
    ancfStaticDef o = ancfDefaultStaticDef();
    o.tolResidual = INFINITY;
    RT_CHECK(ancfStaticSolve(m, &o, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfStaticDef.tolResidual = inf is not a finite number") != NULL);
    o = ancfDefaultStaticDef();
    o.loadSteps = 0;
    RT_CHECK(ancfStaticSolve(m, &o, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfStaticDef.loadSteps = 0 is out of range, expected [1, 10000]") !=
             NULL);
    double f[1];
    RT_CHECK(ancfModalAnalysis(m, 0, f, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfModalAnalysis: count = 0 is out of range") != NULL);
    RT_CHECK(ancfMeshSetGravity(m, NAN, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfMeshSetGravity: g = nan is not a finite number") != NULL);
    RT_CHECK(ancfMeshSetElementLambda0(m, w, 5, 0.99, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "no element 5") != NULL);
    printf("  %s\n", err);
    ancfMeshDestroy(m);
}

/* A def not made by its Default function, or NULL, is EINVAL naming the type and the
 * Default function; a failed create leaves *out NULL. */
static void test_defs_not_from_default(void) {
    char err[ANCF_ERR_MAX] = "";
    int w;
    ancfMesh *m = oneWire(&w, err);
    ancfWireDef wd;
    memset(&wd, 0, sizeof wd); /* filled by hand: no cookie */
    wd.nodeCount = 3;
    wd.x = X3;
    wd.z = Z3;
    wd.material = goodWire().material;
    wd.lambda0 = 1.0;
    RT_CHECK(ancfMeshAddWire(m, &wd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfMeshAddWire: the ancfWireDef was not made by ancfDefaultWireDef()") !=
             NULL);
    printf("  %s\n", err);
    RT_CHECK(ancfMeshAddWire(m, NULL, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfWireDef is NULL") != NULL);
    ancfSpringDef sd = ancfDefaultSpringDef();
    sd.a.wire = sd.b.wire = w;
    sd.b.s = 1.0;
    sd.cookie = 0;
    RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDefaultSpringDef()") != NULL);
    ancfGroundSpringDef gd = ancfDefaultGroundSpringDef();
    gd.p.wire = w;
    gd.cookie = 1;
    RT_CHECK(ancfMeshAddGroundSpring(m, &gd, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDefaultGroundSpringDef()") != NULL);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfDynamics *d = NULL;
    RT_CHECK(ancfDynamicsCreate(m, NULL, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDynamicsDef is NULL") != NULL);
    RT_CHECK(d == NULL);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.cookie = 0;
    RT_CHECK(ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfDefaultDynamicsDef()") != NULL);
    ancfStaticDef sdef = ancfDefaultStaticDef();
    sdef.cookie = 0;
    RT_CHECK(ancfStaticSolve(m, &sdef, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfStaticSolve: the ancfStaticDef was not made by "
                         "ancfDefaultStaticDef()") != NULL);
    RT_CHECK(ancfStaticSolve(m, NULL, NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfStaticDef is NULL") != NULL);
    ancfMeshDestroy(m);
    RT_CHECK(ancfMeshCreate(NULL, err, ANCF_ERR_MAX) == ANCF_EINVAL);
    RT_CHECK(strstr(err, "ancfMeshCreate: out is NULL") != NULL);
}

/* The error buffer: NULL is allowed, and a small buffer gets a cut, terminated message. */
static void test_error_buffer(void) {
    ancfMesh *m = NULL;
    RT_CHECK(ancfMeshCreate(&m, NULL, 0) == ANCF_OK);
    RT_CHECK(ancfMeshSetGravity(m, NAN, NULL, 0) == ANCF_EINVAL);
    char small[12];
    memset(small, 'x', sizeof small);
    RT_CHECK(ancfMeshSetGravity(m, NAN, small, sizeof small) == ANCF_EINVAL);
    RT_CHECK(strlen(small) == sizeof small - 1);
    RT_CHECK(strncmp(small, "ancfMeshSetG", sizeof small - 1) == 0);
    ancfMeshDestroy(m);
    /* every Destroy accepts NULL */
    ancfMeshDestroy(NULL);
    ancfDynamicsDestroy(NULL);
    ancfCatenaryDestroy(NULL);
}

/* The status values are those of CONTRIBUTING.md, the same in every module. */
static void test_status_values(void) {
    RT_CHECK(ANCF_OK == 0 && ANCF_EINVAL == 1 && ANCF_ESTATE == 2 && ANCF_ENOMEM == 3);
    RT_CHECK(ANCF_ENOCONV == 6 && ANCF_ESINGULAR == 7 && ANCF_ENAN == 8);
    RT_CHECK(strcmp(ancfStatusName(ANCF_ESINGULAR), "ANCF_ESINGULAR") == 0);
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_NEWTON_SLOW), "ANCF_WARN_NEWTON_SLOW") == 0);
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_NEWTON_STAGNATED), "ANCF_WARN_NEWTON_STAGNATED") ==
             0);
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_ACTIVE_SET), "ANCF_WARN_ACTIVE_SET") == 0);
    RT_CHECK(strcmp(ancfWarningName(ANCF_WARN_COUNT), "ANCF_WARN_UNKNOWN") == 0);
    RT_CHECK(ancfDynamicsWarningCount(NULL, ANCF_WARN_NEWTON_SLOW) == -1);
}

int main(int argc, char **argv) {
    RT_RUN(test_zero_length_element);
    RT_RUN(test_node_count);
    RT_RUN(test_nan_coordinate);
    RT_RUN(test_zero_slope);
    RT_RUN(test_bad_material);
    RT_RUN(test_bad_lambda0);
    RT_RUN(test_point_outside_wire);
    RT_RUN(test_unknown_wire);
    RT_RUN(test_bad_spring);
    RT_RUN(test_call_order);
    RT_RUN(test_singular_unsupported);
    RT_RUN(test_newton_noconv);
    RT_RUN(test_nan_state);
    RT_RUN(test_bad_options);
    RT_RUN(test_defs_not_from_default);
    RT_RUN(test_error_buffer);
    RT_RUN(test_status_values);
    return rtFinish();
}
