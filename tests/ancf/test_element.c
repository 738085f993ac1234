/* test_element.c - the ANCF cable element: mass, gravity, elastic forces, their Jacobian.
 *
 * References: ancf.md (mass matrix, gravity load, strain measures of choice A) and exact
 * identities (rigid translation, rotation invariance, derivative of the energy). */
#include <math.h>
#include <stdlib.h>

#include "ancf.h"
#include "ancf_element.h"
#include "rtest.h"

/* A curved, stretched element: nodes at (0.1, 0.2) and (0.55, 0.35), slopes of different
 * directions and lengths, so that every term of the tangent is exercised. */
static const double E0[8] = {0.1, 0.2, 0.95, 0.25, 0.55, 0.35, 1.02, -0.3};
static const double L0 = 0.5, LAM = 0.97, EA = 1.2e6, EI = 350.0;

/* Total mass: a rigid translation e = [1,0,0,0,1,0,0,0] has e^T M e = rhoA l (exact). */
static void test_mass_total(void) {
    double M[64];
    ancf_element_mass(1.35, 0.4873, M);
    for (int c = 0; c < 2; c++) {
        double e[8] = {0};
        e[c] = e[4 + c] = 1.0;
        double s = 0.0;
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                s += e[i] * M[i * 8 + j] * e[j];
        RT_REL(s, 1.35 * 0.4873, 1e-12);
    }
    /* symmetric, and the mesh's kinetic energy of a translating 60 m wire with a point
     * mass and a massive spring is m v^2 / 2 (consistent masses S^T S m are exact for
     * rigid translation because S1 + S3 = 1) */
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++)
            RT_CHECK(M[i * 8 + j] == M[j * 8 + i]);
    enum { N = 37 };
    double x[N], z[N];
    for (int k = 0; k < N; k++) {
        x[k] = 60.0 * k / (N - 1) + 0.3 * sin(0.7 * k); /* uneven element lengths */
        z[k] = 0.2 * cos(0.3 * k);
    }
    x[N - 1] = 60.0 + 0.3 * sin(0.7 * (N - 1));
    char err[ANCF_ERR_MAX];
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = N;
    wd.x = x;
    wd.z = z;
    int w = -1;
    ancfMeshAddWire(m, &wd, &w, err, ANCF_ERR_MAX);
    RT_CHECK(w == 0);
    /* a point mass of 2 kg and a spring of 3 kg (lumped half at each end) add 5 kg */
    RT_CHECK(ancfMeshAddPointMass(m, (ancfPoint){w, 7.3}, 2.0, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfSpringDef sd = ancfDefaultSpringDef();
    sd.a = (ancfPoint){w, 5.0};
    sd.b = (ancfPoint){w, 21.7};
    sd.freeLength = 16.0;
    sd.mass = 3.0;
    RT_CHECK(ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    double q[4 * N], v[4 * N];
    ancfMeshGetState(m, q, v);
    /* a rigid translation (1.5, -0.5) m/s: slopes do not change */
    for (int k = 0; k < N; k++) {
        v[4 * k] = 1.5;
        v[4 * k + 1] = -0.5;
        v[4 * k + 2] = v[4 * k + 3] = 0.0;
    }
    RT_CHECK(ancfMeshSetState(m, q, v, err, ANCF_ERR_MAX) == ANCF_OK);
    double T;
    ancfMeshEnergy(m, &T, NULL, NULL, NULL);
    double mass = 1.35 * ancfWireLength(m, w) + 5.0;
    RT_REL(T, 0.5 * mass * (1.5 * 1.5 + 0.5 * 0.5), 1e-12);
    ancfMeshDestroy(m);
}

/* Consistent gravity: the z entries at the positions sum to -rhoA l g, the moments cancel. */
static void test_gravity_total(void) {
    double Q[8];
    ancf_element_gravity(1.35, 0.4873, 9.81, Q);
    RT_REL(Q[1] + Q[5], -1.35 * 0.4873 * 9.81, 1e-12);
    RT_NEAR(Q[3] + Q[7], 0.0, 1e-15);
    RT_CHECK(Q[0] == 0.0 && Q[2] == 0.0 && Q[4] == 0.0 && Q[6] == 0.0);
}

/* A straight element stretched to |r'| = s: U = EA lambda0 l (s/lambda0 - 1)^2 / 2 exactly
 * (energy of the stress-free length lambda0 l), and the end forces are the tension
 * EA (s/lambda0 - 1) along the axis. */
static void test_straight_tension(void) {
    double s = 1.003, c = cos(0.4), sn = sin(0.4);
    double e[8] = {0, 0, s * c, s * sn, s * L0 * c, s * L0 * sn, s * c, s * sn};
    double F[8], U;
    ancf_element_forces(e, L0, LAM, EA, EI, F, NULL, &U);
    double eps = s / LAM - 1.0, T = EA * eps;
    RT_REL(U, 0.5 * EA * eps * eps * LAM * L0, 1e-12);
    /* generalised force at node B's position = tension along the axis; slope entries are
     * zero by symmetry of the integrand */
    RT_REL(F[4], T * c, 1e-12);
    RT_REL(F[5], T * sn, 1e-12);
    RT_REL(F[0], -T * c, 1e-12);
    RT_NEAR(F[2], 0.0, 1e-9 * T);
    RT_NEAR(F[6], 0.0, 1e-9 * T);
}

/* Rotation invariance: rotating the element leaves U unchanged (the strain measures are
 * objective). */
static void test_rotation_invariance(void) {
    double F[8], U0, U1, er[8];
    ancf_element_forces(E0, L0, LAM, EA, EI, F, NULL, &U0);
    double th = 1.1, c = cos(th), s = sin(th);
    for (int k = 0; k < 4; k++) {
        er[2 * k] = c * E0[2 * k] - s * E0[2 * k + 1];
        er[2 * k + 1] = s * E0[2 * k] + c * E0[2 * k + 1];
    }
    ancf_element_forces(er, L0, LAM, EA, EI, F, NULL, &U1);
    RT_REL(U1, U0, 1e-12);
}

/* F = dU/de by central differences.  Step h = 1e-6 (coordinates of order 1): truncation
 * h^2 |U'''| ~ 1e-12 |U| scale, roundoff eps |U|/h ~ 1e-10 |U|; tolerance 1e-7 of max|F|. */
static void test_force_is_energy_gradient(void) {
    double F[8], Fd[8], U;
    ancf_element_forces(E0, L0, LAM, EA, EI, F, NULL, &U);
    double fmax = 0.0;
    for (int i = 0; i < 8; i++)
        fmax = fmax > fabs(F[i]) ? fmax : fabs(F[i]);
    for (int i = 0; i < 8; i++) {
        double e[8], Up, Um, h = 1e-6;
        for (int k = 0; k < 8; k++)
            e[k] = E0[k];
        e[i] += h;
        ancf_element_forces(e, L0, LAM, EA, EI, Fd, NULL, &Up);
        e[i] -= 2 * h;
        ancf_element_forces(e, L0, LAM, EA, EI, Fd, NULL, &Um);
        RT_NEAR(F[i], (Up - Um) / (2 * h), 1e-7 * fmax);
    }
}

/* Analytic Jacobian vs central differences of F.  h = 1e-6: truncation ~h^2 |F'''| and
 * roundoff ~1e-16 |F|/h = 1e-10 |F|, so 1e-6 of max|K| is a safe bound that still catches
 * any wrong term (a missing term is of order 1e-2 .. 1 of max|K|).  Checked with and without
 * bending, and the product K v without forming K. */
static void test_jacobian_fd(void) {
    const double eis[2] = {EI, 0.0};
    for (int t = 0; t < 2; t++) {
        double F[8], K[64], Fp[8], Fm[8];
        ancf_element_forces(E0, L0, LAM, EA, eis[t], F, K, NULL);
        double kmax = 0.0, worst = 0.0;
        for (int i = 0; i < 64; i++)
            kmax = kmax > fabs(K[i]) ? kmax : fabs(K[i]);
        for (int j = 0; j < 8; j++) {
            double e[8], h = 1e-6;
            for (int k = 0; k < 8; k++)
                e[k] = E0[k];
            e[j] += h;
            ancf_element_forces(e, L0, LAM, EA, eis[t], Fp, NULL, NULL);
            e[j] -= 2 * h;
            ancf_element_forces(e, L0, LAM, EA, eis[t], Fm, NULL, NULL);
            for (int i = 0; i < 8; i++) {
                double fd = (Fp[i] - Fm[i]) / (2 * h);
                double d = fabs(fd - K[i * 8 + j]);
                worst = d > worst ? d : worst;
                RT_NEAR(K[i * 8 + j], fd, 1e-6 * kmax);
            }
        }
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                RT_NEAR(K[i * 8 + j], K[j * 8 + i], 1e-12 * kmax);
        printf("  EI = %g: max |K - K_fd| / max|K| = %.2e\n", eis[t], worst / kmax);
        double v[8] = {0.3, -0.2, 0.11, 0.5, -0.7, 0.25, -0.05, 0.4}, Kv[8];
        ancf_element_tangent_product(E0, v, L0, LAM, EA, eis[t], Kv);
        for (int i = 0; i < 8; i++) {
            double s = 0.0;
            for (int j = 0; j < 8; j++)
                s += K[i * 8 + j] * v[j];
            RT_NEAR(Kv[i], s, 1e-12 * kmax);
        }
    }
}

/* Shape functions: partition of unity for positions, interpolation at the ends, and the
 * derivative of S is dS (central differences, h = 1e-6, tolerance 1e-8). */
static void test_shape(void) {
    double S[4], dS[4], ddS[4], Sp[4], Sm[4], dSp[4], dSm[4];
    for (double xi = 0.0; xi <= 1.0; xi += 0.125) {
        ancf_shape(xi, L0, S, dS, ddS);
        RT_NEAR(S[0] + S[2], 1.0, 1e-15);
        double h = 1e-6;
        ancf_shape(xi + h, L0, Sp, dSp, NULL);
        ancf_shape(xi - h, L0, Sm, dSm, NULL);
        for (int k = 0; k < 4; k++) {
            RT_NEAR(dS[k], (Sp[k] - Sm[k]) / (2 * h * L0), 1e-8);
            RT_NEAR(ddS[k], (dSp[k] - dSm[k]) / (2 * h * L0), 1e-6);
        }
    }
    ancf_shape(1.0, L0, S, dS, NULL);
    RT_NEAR(S[2], 1.0, 1e-15);
    RT_NEAR(dS[3], 1.0, 1e-15);
}

int main(int argc, char **argv) {
    RT_RUN(test_shape);
    RT_RUN(test_mass_total);
    RT_RUN(test_gravity_total);
    RT_RUN(test_straight_tension);
    RT_RUN(test_rotation_invariance);
    RT_RUN(test_force_is_energy_gradient);
    RT_RUN(test_jacobian_fd);
    return rtFinish();
}
