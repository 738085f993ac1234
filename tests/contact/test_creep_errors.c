/* test_creep_errors.c - bad input to the creep functions: one test per parameter.  Each must
 * return WR_EINVAL (never crash, never a silent NaN), leave the result untouched, and name
 * the parameter in the message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rtest.h"
#include "wr_creep.h"

static wrCreepage goodCreep(void) {
    wrCreepage c = wrDefaultCreepage();
    c.xi = 1e-3;
    c.eta = -5e-4;
    c.phi = 0.2;
    return c;
}

/* Runs every method on (d, c) and checks WR_EINVAL with `word` in the message and the
 * result left as it was (all fields 12345). */
static void expectInvalid(wrCreepDef d, wrCreepage c, const char *word) {
    for (int m = 0; m < 4; m++) {
        d.method = (wrCreepMethod)m;
        char err[WR_ERR_MAX] = "";
        wrCreepResult r = {12345.0, 12345.0, 12345.0, 12345.0, 0u};
        wrStatus st = wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err);
        RT_CHECK(st == WR_EINVAL);
        RT_CHECK(strstr(err, word) != NULL);
        RT_CHECK(r.Fx == 12345.0 && r.Fy == 12345.0 && r.Mz == 12345.0);
        if (st != WR_EINVAL || !strstr(err, word))
            fprintf(stderr, "  method %d: status %s, message '%s', expected '%s'\n", m,
                    wrStatusName(st), err, word);
    }
}

static void test_bad_a(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.a = 0.0;
    expectInvalid(d, goodCreep(), "wrCreepDef.a");
    d.a = -1e-3;
    expectInvalid(d, goodCreep(), "wrCreepDef.a");
    d.a = NAN;
    expectInvalid(d, goodCreep(), "wrCreepDef.a");
}

static void test_bad_b(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.b = 0.0;
    expectInvalid(d, goodCreep(), "wrCreepDef.b");
    d.b = INFINITY;
    expectInvalid(d, goodCreep(), "wrCreepDef.b");
}

/* Finite but unphysical semi-axes below WR_CREEP_SEMI_AXIS_MIN = 1e-6 m (wr_creep.h): the
 * demo's `--a 1e-300 --b 1e-300` once printed xi_c = inf before failing.  Every method and
 * every per-method entry point must refuse them; the bound itself is accepted with finite
 * forces. */
static void test_tiny_semi_axes(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.a = 1e-300;
    d.b = 1e-300;
    expectInvalid(d, goodCreep(), "wrCreepDef.a = 1e-300 is out of range, expected [1e-06, inf)");
    d.a = 4e-6;
    d.b = 0.99e-6;
    expectInvalid(d, goodCreep(), "wrCreepDef.b = 9.9e-07 is out of range, expected [1e-06, inf)");
    char err[WR_ERR_MAX] = "";
    wrCreepage c = goodCreep();
    wrCreepResult r;
    RT_CHECK(wrCreepLinear(&d, &c, &r, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepDef.b"));
    RT_CHECK(wrCreepShe(&d, &c, &r, err, sizeof err) == WR_EINVAL && strstr(err, "wrCreepDef.b"));
    RT_CHECK(wrCreepPolach(&d, &c, &r, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepDef.b"));
    RT_CHECK(wrCreepFastsim(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepDef.b"));
    printf("  a = 4e-6, b = 0.99e-6 m: %s\n", err);
    d.a = WR_CREEP_SEMI_AXIS_MIN;
    d.b = WR_CREEP_SEMI_AXIS_MIN;
    for (int m = 0; m < 4; m++) {
        d.method = (wrCreepMethod)m;
        RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
        RT_CHECK(isfinite(r.Fx) && isfinite(r.Fy) && isfinite(r.Mz));
    }
}

static void test_bad_ratio(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.a = 1e-2;
    d.b = 5e-4; /* a/b = 20 is outside Kalker's table */
    expectInvalid(d, goodCreep(), "a/b");
}

static void test_bad_mu(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.mu = -0.1;
    expectInvalid(d, goodCreep(), "wrCreepDef.mu");
    d.mu = NAN;
    expectInvalid(d, goodCreep(), "wrCreepDef.mu");
}

static void test_bad_nu(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.nu = -0.01;
    expectInvalid(d, goodCreep(), "wrCreepDef.nu");
    d.nu = 0.51;
    expectInvalid(d, goodCreep(), "[0, 0.5]");
}

static void test_bad_N(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.N = -1.0;
    expectInvalid(d, goodCreep(), "wrCreepDef.N");
    d.N = NAN;
    expectInvalid(d, goodCreep(), "wrCreepDef.N");
}

static void test_bad_G(void) {
    wrCreepDef d = wrDefaultCreepDef();
    d.G = 0.0;
    expectInvalid(d, goodCreep(), "wrCreepDef.G = 0 is out of range, expected (0, inf)");
    d.G = -82e9;
    expectInvalid(d, goodCreep(), "wrCreepDef.G = -8.2e+10 is out of range");
    d.G = NAN;
    expectInvalid(d, goodCreep(), "wrCreepDef.G = nan is not a finite number");
}

static void test_nan_creepages(void) {
    wrCreepDef d = wrDefaultCreepDef();
    wrCreepage c = goodCreep();
    c.xi = NAN;
    expectInvalid(d, c, "wrCreepage.xi");
    c = goodCreep();
    c.eta = NAN;
    expectInvalid(d, c, "wrCreepage.eta");
    c = goodCreep();
    c.phi = INFINITY;
    expectInvalid(d, c, "wrCreepage.phi");
    c = goodCreep();
    c.direction = 0;
    expectInvalid(d, c, "direction");
}

static void test_bad_grid(void) {
    wrCreepDef d = wrDefaultCreepDef();
    char err[WR_ERR_MAX];
    wrCreepage c = goodCreep();
    wrCreepResult r;
    d.nx = 0;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL && strstr(err, "nx"));
    d.nx = 20;
    d.ny = 0;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL && strstr(err, "ny"));
    d.ny = 1001;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL && strstr(err, "ny"));
    /* a per-method function checks its own method's fields, not those of def->method */
    RT_CHECK(wrCreepLinear(&d, &c, &r, err, sizeof err) == WR_OK);
    RT_CHECK(wrCreepShe(&d, &c, &r, err, sizeof err) == WR_OK);
    RT_CHECK(wrCreepPolach(&d, &c, &r, err, sizeof err) == WR_OK);
    RT_CHECK(wrCreepFastsim(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepDef.ny = 1001"));
    d.method = WR_CREEP_LINEAR;
    RT_CHECK(wrCreepFastsim(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepDef.ny = 1001"));
    /* the grid is not used by the other methods, so it is not checked for them */
    d.method = WR_CREEP_POLACH;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
    /* a grid of one cell is legal */
    d.method = WR_CREEP_FASTSIM;
    d.nx = d.ny = 1;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK && isfinite(r.Fx) &&
             isfinite(r.Mz));
}

static void test_bad_slip_map(void) {
    wrCreepDef d = wrDefaultCreepDef();
    char err[WR_ERR_MAX];
    wrCreepage c = goodCreep();
    wrCreepResult r;
    unsigned char map[10];
    /* each entry point names itself (one check shared by both) */
    const char *want = "slipMapSize = 10 is out of range, expected [nx*ny = 400, inf)";
    RT_CHECK(wrCreepForces(&d, &c, &r, map, sizeof map, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepForces: ") == err && strstr(err, want));
    RT_CHECK(wrCreepFastsim(&d, &c, &r, map, sizeof map, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepFastsim: ") == err && strstr(err, want));
    printf("  %s\n", err);
}

static void test_bad_enums(void) {
    wrCreepDef d = wrDefaultCreepDef();
    char err[WR_ERR_MAX];
    wrCreepage c = goodCreep();
    wrCreepResult r;
    d.method = (wrCreepMethod)7;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "method"));
    d = wrDefaultCreepDef();
    d.bound = (wrTractionBound)3;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "bound"));
    d = wrDefaultCreepDef();
    d.method = WR_CREEP_POLACH;
    d.polachKA = 0.0;
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL &&
             strstr(err, "polachKA"));
    RT_CHECK(wrCreepForces(NULL, &c, &r, NULL, 0, err, sizeof err) == WR_EINVAL);
    RT_CHECK(wrCreepForces(&d, NULL, &r, NULL, 0, err, sizeof err) == WR_EINVAL);
}

static void test_bad_kalker_input(void) {
    char err[WR_ERR_MAX];
    wrKalkerCoeffs k;
    double L[3];
    RT_CHECK(wrKalkerCoefficients(0.05, 0.28, &k, err, sizeof err) == WR_EINVAL &&
             strstr(err, "a/b"));
    RT_CHECK(wrKalkerCoefficients(2.0, 0.6, &k, err, sizeof err) == WR_EINVAL && strstr(err, "nu"));
    RT_CHECK(wrKalkerCoefficients(NAN, 0.28, &k, err, sizeof err) == WR_EINVAL);
    RT_CHECK(wrKalkerCoefficients(2.0, 0.28, &k, err, sizeof err) == WR_OK);
    RT_CHECK(wrFastsimFlexibilities(-1.0, 1e-3, 82e9, &k, L, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrFastsimFlexibilities: a"));
    RT_CHECK(wrFastsimFlexibilities(1e-3, 1e-3, 0.0, &k, L, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrFastsimFlexibilities: G"));
}

static void test_bad_kinematics(void) {
    char err[WR_ERR_MAX];
    wrCreepKinematics k = {{0.01, 0, 0}, {0, 0, 0}, {0, -40, 0}, {0, 0, 0},
                           {1, 0, 0},    {0, 1, 0}, {0, 0, 1},   20.0};
    wrCreepage c;
    RT_CHECK(wrCreepages(&k, &c, err, sizeof err) == WR_OK);
    wrCreepKinematics b = k;
    b.V = 0.0;
    RT_CHECK(wrCreepages(&b, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepKinematics.V"));
    b = k;
    b.n[2] = -1.0; /* left-handed frame */
    RT_CHECK(wrCreepages(&b, &c, err, sizeof err) == WR_EINVAL && strstr(err, "orthonormal"));
    b = k;
    b.t1[0] = 1.01; /* not unit */
    RT_CHECK(wrCreepages(&b, &c, err, sizeof err) == WR_EINVAL && strstr(err, "orthonormal"));
    b = k;
    b.wWheel[1] = NAN;
    RT_CHECK(wrCreepages(&b, &c, err, sizeof err) == WR_EINVAL &&
             strstr(err, "wrCreepKinematics.wWheel"));
}

int main(int argc, char **argv) {
    RT_RUN(test_bad_a);
    RT_RUN(test_bad_b);
    RT_RUN(test_tiny_semi_axes);
    RT_RUN(test_bad_ratio);
    RT_RUN(test_bad_mu);
    RT_RUN(test_bad_nu);
    RT_RUN(test_bad_N);
    RT_RUN(test_bad_G);
    RT_RUN(test_nan_creepages);
    RT_RUN(test_bad_grid);
    RT_RUN(test_bad_slip_map);
    RT_RUN(test_bad_enums);
    RT_RUN(test_bad_kalker_input);
    RT_RUN(test_bad_kinematics);
    return rtFinish();
}
