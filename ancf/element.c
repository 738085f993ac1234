/* element.c - the planar ANCF cable element: shape functions, mass, gravity, elastic forces.
 *
 * Strain measures: choice A of ancf.md (Gerstmayr & Irschik 2008, JSV 318, the extensible
 * "elastic line" element, also Exudyn's ANCFCable2D), extended by a stress-free stretch
 * lambda0 of the element:
 *     axial strain   eps = |r'| / lambda0 - 1
 *     bending        K   = e_z.(r' x r'') / |r'|^2   (= d(theta)/ds, the rotation rate of the
 *                                                   tangent per reference arc length)
 *     U = 1/2 int EA eps^2 ds0 + 1/2 int EI (K/lambda0)^2 ds0     (seed paper eqs. 6-7)
 * with the stress-free arc length ds0 = lambda0 ds, i.e. both integrals are material ones
 * over the stress-free element: the tension is EA eps and the moment EI dtheta/ds0.  With
 * lambda0 = 1 this is exactly the element of Gerstmayr & Irschik.  Choice A gives eps linear
 * in the stretch, so a straight element in its reference shape carries exactly
 * T = EA (1/lambda0 - 1); the cantilever reference of ancf.md item 1 is for this element.
 *
 * Quadrature: 3 Gauss points for both terms, in one loop (r', r'' and 1/|r'| computed once
 * per point).  Justification for the axial term, where ancf.md lists 5 points as the usual
 * full integration: for the nearly straight elements of a wire, eps = |r'|/lambda0 - 1 is
 * to first order the quadratic r'.t/lambda0 - 1, so eps^2 is a quartic that the 3-point
 * rule (exact to degree 5) integrates exactly; 5 points add cost, not accuracy.  Measured
 * on the large-deflection cantilever (test_cantilever.c): the same limit and order (5.6)
 * as with 5 points; the 16-element tip error is 0.88e-6 m with 3 points, 1.10e-6 m with 5.
 * 3 points also integrate the bending integrand K^2 of a cubic exactly when |r'| is
 * constant.  The fused 3-point loop takes less than half the time of 5 + 3 points
 * (F: ~70 ns instead of ~180 ns per element on the development machine).
 *
 * The tangent K = dF/de is analytic.  Both terms are written with the 2-vectors a = r',
 * b = r'' at a Gauss point and the 2x2 blocks A (r'-r'' couplings written Sp^T A Sp), B
 * (Sp^T B Spp) and C (Spp^T C Spp), because S = [S1 I, ..., S4 I] makes every term a scalar
 * shape-function product times a 2x2 block.  No allocation, no pow(). */
#include <math.h>
#include <string.h>

#include "ancf_gauss.h"
#include "ancf_internal.h"

void ancf_shape(double xi, double l, double S[4], double dS[4], double ddS[4]) {
    double x2 = xi * xi, x3 = x2 * xi;
    /* cubic Hermite functions of ancf.md; derivatives with respect to s = xi l */
    if (S) {
        S[0] = 1.0 - 3.0 * x2 + 2.0 * x3;
        S[1] = l * (xi - 2.0 * x2 + x3);
        S[2] = 3.0 * x2 - 2.0 * x3;
        S[3] = l * (x3 - x2);
    }
    if (dS) {
        dS[0] = (6.0 * x2 - 6.0 * xi) / l;
        dS[1] = 1.0 - 4.0 * xi + 3.0 * x2;
        dS[2] = (6.0 * xi - 6.0 * x2) / l;
        dS[3] = 3.0 * x2 - 2.0 * xi;
    }
    if (ddS) {
        ddS[0] = (12.0 * xi - 6.0) / (l * l);
        ddS[1] = (6.0 * xi - 4.0) / l;
        ddS[2] = (6.0 - 12.0 * xi) / (l * l);
        ddS[3] = (6.0 * xi - 2.0) / l;
    }
}

void ancf_element_mass(double rhoA, double l, double M[64]) {
    /* rhoA l times the 4x4 block of ancf.md, Kronecker the 2x2 identity */
    const double m4[4][4] = {{13.0 / 35.0, 11.0 * l / 210.0, 9.0 / 70.0, -13.0 * l / 420.0},
                             {11.0 * l / 210.0, l * l / 105.0, 13.0 * l / 420.0, -l * l / 140.0},
                             {9.0 / 70.0, 13.0 * l / 420.0, 13.0 / 35.0, -11.0 * l / 210.0},
                             {-13.0 * l / 420.0, -l * l / 140.0, -11.0 * l / 210.0, l * l / 105.0}};
    memset(M, 0, 64 * sizeof(double));
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = rhoA * l * m4[i][j];
            M[(2 * i) * 8 + 2 * j] = v;
            M[(2 * i + 1) * 8 + 2 * j + 1] = v;
        }
}

void ancf_element_gravity(double rhoA, double l, double g, double Q[8]) {
    /* int S^T (0, -rhoA g) ds = -rhoA l g [1/2, l/12, 1/2, -l/12] on the z entries */
    double w = rhoA * l * g;
    memset(Q, 0, 8 * sizeof(double));
    Q[1] = -0.5 * w;
    Q[3] = -w * l / 12.0;
    Q[5] = -0.5 * w;
    Q[7] = w * l / 12.0;
}

/* Adds the blocks s'_k s'_m A + s'_k s''_m B + s''_k s'_m B^T + s''_k s''_m C to K (8x8),
 * upper block triangle only (m >= k); the caller mirrors. */
static void addBlocks(double K[64], const double sp[4], const double spp[4], const double A[4],
                      const double B[4], const double C[4]) {
    for (int k = 0; k < 4; k++)
        for (int m = k; m < 4; m++) {
            double aa = sp[k] * sp[m], ab = sp[k] * spp[m], ba = spp[k] * sp[m],
                   bb = spp[k] * spp[m];
            double *row0 = K + (2 * k) * 8 + 2 * m, *row1 = row0 + 8;
            /* block (r, c) = aa A_rc + ab B_rc + ba B_cr + bb C_rc */
            row0[0] += aa * A[0] + ab * B[0] + ba * B[0] + bb * C[0];
            row0[1] += aa * A[1] + ab * B[1] + ba * B[2] + bb * C[1];
            row1[0] += aa * A[2] + ab * B[2] + ba * B[1] + bb * C[2];
            row1[1] += aa * A[3] + ab * B[3] + ba * B[3] + bb * C[3];
        }
}

void ancf_element_eval(const double e[8], const double *ve, double l, double lambda0, double EA,
                       double EI, double F[8], double *Kv, double *K, double *U) {
    double energy = 0.0;
    double il = 1.0 / lambda0, ill = 1.0 / l;
    const double c1[4] = {ill, 1.0, ill, 1.0};             /* dS/ds = c1 dN/dxi */
    const double c2[4] = {ill * ill, ill, ill * ill, ill}; /* d2S/ds2 = c2 d2N/dxi2 */
    memset(F, 0, 8 * sizeof(double));
    if (Kv) memset(Kv, 0, 8 * sizeof(double));
    if (K) memset(K, 0, 64 * sizeof(double));

    /* one loop over the 3 Gauss points for both terms: a = r', b = r'' and 1/|a| once */
    for (int p = 0; p < 3; p++) {
        const double sp[4] = {ANCF_GAUSS_DN1[p][0] * c1[0], ANCF_GAUSS_DN1[p][1],
                              ANCF_GAUSS_DN1[p][2] * c1[2], ANCF_GAUSS_DN1[p][3]};
        const double spp[4] = {ANCF_GAUSS_DN2[p][0] * c2[0], ANCF_GAUSS_DN2[p][1] * c2[1],
                               ANCF_GAUSS_DN2[p][2] * c2[2], ANCF_GAUSS_DN2[p][3] * c2[3]};
        double ax = sp[0] * e[0] + sp[1] * e[2] + sp[2] * e[4] + sp[3] * e[6];
        double az = sp[0] * e[1] + sp[1] * e[3] + sp[2] * e[5] + sp[3] * e[7];
        double bx = spp[0] * e[0] + spp[1] * e[2] + spp[2] * e[4] + spp[3] * e[6];
        double bz = spp[0] * e[1] + spp[1] * e[3] + spp[2] * e[5] + spp[3] * e[7];
        double g = ax * ax + az * az, n = sqrt(g), in = 1.0 / n, ig = in * in;

        /* axial, eps = n/lambda0 - 1: F = Wa phi Sp^T a, phi = eps/(lambda0 n), and
         * K = Wa Sp^T [c3 a a^T + phi I] Sp, c3 = 1/(lambda0 n^3) */
        double Wa = ANCF_GAUSS_W[p] * l * EA * lambda0; /* ds0 = lambda0 ds */
        double eps = n * il - 1.0;
        double phi = il * il - il * in;
        double c3 = il * in * ig;
        energy += 0.5 * Wa * eps * eps;
        /* the generalised force is Sp^T G1 + Spp^T G2 */
        double G1x = Wa * phi * ax, G1z = Wa * phi * az, G2x = 0.0, G2z = 0.0;

        /* bending, Kb = c/g with c = a x b: dKb/de = Sp^T u + Spp^T w,
         * u = p_a/g - 2 c a/g^2, w = p_b/g, p_a = dc/da = (bz, -bx), p_b = dc/db = (-az, ax) */
        double Wb = ANCF_GAUSS_W[p] * l * EI * il; /* (Kb/lambda0)^2 ds0 = Kb^2 ds / lambda0 */
        double c = ax * bz - az * bx, kb = c * ig;
        double pax = bz, paz = -bx, pbx = -az, pbz = ax;
        double ux = pax * ig - 2.0 * c * ax * ig * ig, uz = paz * ig - 2.0 * c * az * ig * ig;
        double wx = pbx * ig, wz = pbz * ig;
        if (EI > 0.0) {
            energy += 0.5 * Wb * kb * kb;
            G1x += Wb * kb * ux;
            G1z += Wb * kb * uz;
            G2x = Wb * kb * wx;
            G2z = Wb * kb * wz;
        }
        for (int k = 0; k < 4; k++) {
            F[2 * k] += sp[k] * G1x + spp[k] * G2x;
            F[2 * k + 1] += sp[k] * G1z + spp[k] * G2z;
        }

        if (Kv) {
            /* directional derivative along ve: da = Sp ve, db = Spp ve */
            double dax = sp[0] * ve[0] + sp[1] * ve[2] + sp[2] * ve[4] + sp[3] * ve[6];
            double daz = sp[0] * ve[1] + sp[1] * ve[3] + sp[2] * ve[5] + sp[3] * ve[7];
            double ad = c3 * (ax * dax + az * daz); /* dphi = (a.da) / (lambda0 n^3) */
            double H1x = Wa * (ad * ax + phi * dax), H1z = Wa * (ad * az + phi * daz);
            double H2x = 0.0, H2z = 0.0;
            if (EI > 0.0) {
                double dbx = spp[0] * ve[0] + spp[1] * ve[2] + spp[2] * ve[4] + spp[3] * ve[6];
                double dbz = spp[0] * ve[1] + spp[1] * ve[3] + spp[2] * ve[5] + spp[3] * ve[7];
                double dk = ux * dax + uz * daz + wx * dbx + wz * dbz;
                double dg = 2.0 * (ax * dax + az * daz);
                double dc = dax * bz - daz * bx + ax * dbz - az * dbx;
                double ig2 = ig * ig;
                /* du = dp_a/g - p_a dg/g^2 - 2 (dc a + c da)/g^2 + 4 c a dg/g^3 */
                double dux = dbz * ig - pax * dg * ig2 - 2.0 * (dc * ax + c * dax) * ig2 +
                             4.0 * c * ax * dg * ig2 * ig;
                double duz = -dbx * ig - paz * dg * ig2 - 2.0 * (dc * az + c * daz) * ig2 +
                             4.0 * c * az * dg * ig2 * ig;
                double dwx = -daz * ig - pbx * dg * ig2, dwz = dax * ig - pbz * dg * ig2;
                H1x += Wb * (dk * ux + kb * dux);
                H1z += Wb * (dk * uz + kb * duz);
                H2x = Wb * (dk * wx + kb * dwx);
                H2z = Wb * (dk * wz + kb * dwz);
            }
            for (int k = 0; k < 4; k++) {
                Kv[2 * k] += sp[k] * H1x + spp[k] * H2x;
                Kv[2 * k + 1] += sp[k] * H1z + spp[k] * H2z;
            }
        }

        if (K) {
            double A[4] = {Wa * (c3 * ax * ax + phi), Wa * c3 * ax * az, Wa * c3 * ax * az,
                           Wa * (c3 * az * az + phi)};
            double B[4] = {0, 0, 0, 0}, C[4] = {0, 0, 0, 0};
            if (EI > 0.0) {
                /* Wb [dK dK^T + Kb d2K], d2K = d2c/g - (dc dg^T + dg dc^T)/g^2
                 *     + 2 c dg dg^T/g^3 - c d2g/g^2, dg = 2 Sp^T a, d2g = 2 Sp^T Sp,
                 *     d2c = Sp^T J Spp + Spp^T J^T Sp, J = [[0, 1], [-1, 0]] */
                double ig2 = ig * ig, ig3 = ig2 * ig;
                A[0] += Wb * (ux * ux + kb * (-4.0 * pax * ax * ig2 + 8.0 * c * ax * ax * ig3 -
                                              2.0 * c * ig2));
                A[1] += Wb * (ux * uz +
                              kb * (-2.0 * (pax * az + ax * paz) * ig2 + 8.0 * c * ax * az * ig3));
                A[2] = A[1];
                A[3] += Wb * (uz * uz + kb * (-4.0 * paz * az * ig2 + 8.0 * c * az * az * ig3 -
                                              2.0 * c * ig2));
                B[0] = Wb * (ux * wx + kb * (-2.0 * ax * pbx * ig2));
                B[1] = Wb * (ux * wz + kb * (ig - 2.0 * ax * pbz * ig2));
                B[2] = Wb * (uz * wx + kb * (-ig - 2.0 * az * pbx * ig2));
                B[3] = Wb * (uz * wz + kb * (-2.0 * az * pbz * ig2));
                C[0] = Wb * wx * wx;
                C[1] = C[2] = Wb * wx * wz;
                C[3] = Wb * wz * wz;
            }
            addBlocks(K, sp, spp, A, B, C);
        }
    }
    if (K) /* mirror the upper block triangle */
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                if (j / 2 < i / 2) K[i * 8 + j] = K[j * 8 + i];
    if (U) *U = energy;
}

void ancf_element_forces(const double e[8], double l, double lambda0, double EA, double EI,
                         double F[8], double K[64], double *U) {
    ancf_element_eval(e, NULL, l, lambda0, EA, EI, F, NULL, K, U);
}

void ancf_element_tangent_product(const double e[8], const double v[8], double l, double lambda0,
                                  double EA, double EI, double Kv[8]) {
    double F[8];
    ancf_element_eval(e, v, l, lambda0, EA, EI, F, Kv, NULL, NULL);
}
