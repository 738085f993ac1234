/* element_batch.c - the elastic force F and the Rayleigh product K_t v of ANCF_BATCH elements
 * at once, for the fast scheme's force pass (ancf_force_split).
 *
 * The same formulas as ancf_element_eval (element.c: strain choice A, 3 Gauss points, the
 * 2-vectors a = r', b = r'' per point), written over arrays of ANCF_BATCH elements,
 * coordinate-major ("structure of arrays": entry k of element j at [k * ANCF_BATCH + j]), so
 * that every statement is a loop over the elements of the batch that the compiler turns into
 * vector instructions (no intrinsics: plain C loops; -fno-math-errno on this file lets sqrt
 * be a vector instruction, it changes no value).  Lanes are independent: an element's result
 * does not depend on its neighbours in the batch.  The bending terms are always evaluated (EI = 0
 * gives zero weights), so the loops have no branch; their results differ from ancf_element_eval's
 * only by the order of a few additions (roundoff).
 *
 * Why: ancf_element_eval is bound by the latency of one element's dependency chain (sqrt,
 * division, the sums); the batch evaluates independent elements side by side.  Measured in
 * bench_catenary (dynamics.c gives the figures). */
#include <math.h>

#include "ancf_gauss.h"
#include "ancf_internal.h"

#define NB ANCF_BATCH

/* On x86-64 with GCC, an 8-wide (AVX-512F: a whole batch in one register, and 32 registers
 * instead of 16, so the Gauss point's ~40 live values are not spilled) and a 4-wide (AVX2)
 * copy beside the baseline 2-wide (SSE2) one, chosen at load time by the CPU: the same
 * operations (no FMA: -ffp-contract=off), so the same bits.  Measured on this machine's AMD
 * EPYC (one batch of 8 elements): AVX2 245-250 ns, AVX-512F 147-152 ns. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) &&       \
    !defined(ANCF_NO_CLONES) /* ANCF_NO_CLONES: the baseline copy alone (tests/CMakeLists.txt) */
#define ANCF_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ANCF_CLONES
#endif

ANCF_CLONES

void ancf_element_batch(const double *restrict e, const double *restrict ve,
                        const double *restrict len, const double *restrict lambda0,
                        const double *restrict EA, const double *restrict EI, double *restrict F,
                        double *restrict Kv) {
    for (int k = 0; k < 8 * NB; k++) {
        F[k] = 0.0;
        Kv[k] = 0.0;
    }
    for (int p = 0; p < 3; p++) {
        for (int j = 0; j < NB; j++) {
            double l = len[j], il = 1.0 / lambda0[j], ill = 1.0 / l;
            double sp0 = ANCF_GAUSS_DN1[p][0] * ill, sp1 = ANCF_GAUSS_DN1[p][1],
                   sp2 = ANCF_GAUSS_DN1[p][2] * ill, sp3 = ANCF_GAUSS_DN1[p][3];
            double s0 = ANCF_GAUSS_DN2[p][0] * (ill * ill), s1 = ANCF_GAUSS_DN2[p][1] * ill,
                   s2 = ANCF_GAUSS_DN2[p][2] * (ill * ill), s3 = ANCF_GAUSS_DN2[p][3] * ill;
            double e0 = e[0 * NB + j], e1 = e[1 * NB + j], e2 = e[2 * NB + j], e3 = e[3 * NB + j];
            double e4 = e[4 * NB + j], e5 = e[5 * NB + j], e6 = e[6 * NB + j], e7 = e[7 * NB + j];
            double v0 = ve[0 * NB + j], v1 = ve[1 * NB + j], v2 = ve[2 * NB + j],
                   v3 = ve[3 * NB + j];
            double v4 = ve[4 * NB + j], v5 = ve[5 * NB + j], v6 = ve[6 * NB + j],
                   v7 = ve[7 * NB + j];
            double ax = sp0 * e0 + sp1 * e2 + sp2 * e4 + sp3 * e6;
            double az = sp0 * e1 + sp1 * e3 + sp2 * e5 + sp3 * e7;
            double bx = s0 * e0 + s1 * e2 + s2 * e4 + s3 * e6;
            double bz = s0 * e1 + s1 * e3 + s2 * e5 + s3 * e7;
            double g = ax * ax + az * az, n = sqrt(g), in = 1.0 / n, ig = in * in;
            double Wa = ANCF_GAUSS_W[p] * l * EA[j] * lambda0[j];
            double phi = il * il - il * in, c3 = il * in * ig;
            double Wb = ANCF_GAUSS_W[p] * l * EI[j] * il;
            double c = ax * bz - az * bx, kb = c * ig;
            double pax = bz, paz = -bx, pbx = -az, pbz = ax;
            double ux = pax * ig - 2.0 * c * ax * ig * ig, uz = paz * ig - 2.0 * c * az * ig * ig;
            double wx = pbx * ig, wz = pbz * ig;
            double G1x = Wa * phi * ax + Wb * kb * ux, G1z = Wa * phi * az + Wb * kb * uz;
            double G2x = Wb * kb * wx, G2z = Wb * kb * wz;
            /* directional derivative along ve */
            double dax = sp0 * v0 + sp1 * v2 + sp2 * v4 + sp3 * v6;
            double daz = sp0 * v1 + sp1 * v3 + sp2 * v5 + sp3 * v7;
            double dbx = s0 * v0 + s1 * v2 + s2 * v4 + s3 * v6;
            double dbz = s0 * v1 + s1 * v3 + s2 * v5 + s3 * v7;
            double ad = c3 * (ax * dax + az * daz);
            double dk = ux * dax + uz * daz + wx * dbx + wz * dbz;
            double dg = 2.0 * (ax * dax + az * daz);
            double dc = dax * bz - daz * bx + ax * dbz - az * dbx;
            double ig2 = ig * ig;
            double dux = dbz * ig - pax * dg * ig2 - 2.0 * (dc * ax + c * dax) * ig2 +
                         4.0 * c * ax * dg * ig2 * ig;
            double duz = -dbx * ig - paz * dg * ig2 - 2.0 * (dc * az + c * daz) * ig2 +
                         4.0 * c * az * dg * ig2 * ig;
            double dwx = -daz * ig - pbx * dg * ig2, dwz = dax * ig - pbz * dg * ig2;
            double H1x = Wa * (ad * ax + phi * dax) + Wb * (dk * ux + kb * dux);
            double H1z = Wa * (ad * az + phi * daz) + Wb * (dk * uz + kb * duz);
            double H2x = Wb * (dk * wx + kb * dwx), H2z = Wb * (dk * wz + kb * dwz);
            F[0 * NB + j] += sp0 * G1x + s0 * G2x;
            F[1 * NB + j] += sp0 * G1z + s0 * G2z;
            F[2 * NB + j] += sp1 * G1x + s1 * G2x;
            F[3 * NB + j] += sp1 * G1z + s1 * G2z;
            F[4 * NB + j] += sp2 * G1x + s2 * G2x;
            F[5 * NB + j] += sp2 * G1z + s2 * G2z;
            F[6 * NB + j] += sp3 * G1x + s3 * G2x;
            F[7 * NB + j] += sp3 * G1z + s3 * G2z;
            Kv[0 * NB + j] += sp0 * H1x + s0 * H2x;
            Kv[1 * NB + j] += sp0 * H1z + s0 * H2z;
            Kv[2 * NB + j] += sp1 * H1x + s1 * H2x;
            Kv[3 * NB + j] += sp1 * H1z + s1 * H2z;
            Kv[4 * NB + j] += sp2 * H1x + s2 * H2x;
            Kv[5 * NB + j] += sp2 * H1z + s2 * H2z;
            Kv[6 * NB + j] += sp3 * H1x + s3 * H2x;
            Kv[7 * NB + j] += sp3 * H1z + s3 * H2z;
        }
    }
}

ANCF_CLONES
void ancf_mass_batch(const double *restrict x, const double *restrict len,
                     const double *restrict rhoA, double *restrict y) {
    /* y = rhoA l (C(l) x on the x entries, the same on the z entries), C the 4x4 block of
     * ancf_element_mass; the same products as massTimes of assemble.c */
    for (int j = 0; j < NB; j++) {
        double l = len[j], m = rhoA[j] * l, l2 = l * l;
        double c00 = 13.0 / 35.0, c01 = l * (11.0 / 210.0), c02 = 9.0 / 70.0,
               c03 = -l * (13.0 / 420.0);
        double c11 = l2 * (1.0 / 105.0), c12 = l * (13.0 / 420.0), c13 = -l2 * (1.0 / 140.0);
        double c22 = 13.0 / 35.0, c23 = -l * (11.0 / 210.0), c33 = l2 * (1.0 / 105.0);
        for (int d = 0; d < 2; d++) {
            double x0 = x[(0 + d) * NB + j], x1 = x[(2 + d) * NB + j], x2 = x[(4 + d) * NB + j],
                   x3 = x[(6 + d) * NB + j];
            y[(0 + d) * NB + j] = m * (c00 * x0 + c01 * x1 + c02 * x2 + c03 * x3);
            y[(2 + d) * NB + j] = m * (c01 * x0 + c11 * x1 + c12 * x2 + c13 * x3);
            y[(4 + d) * NB + j] = m * (c02 * x0 + c12 * x1 + c22 * x2 + c23 * x3);
            y[(6 + d) * NB + j] = m * (c03 * x0 + c13 * x1 + c23 * x2 + c33 * x3);
        }
    }
}

ANCF_CLONES
void ancf_tangent_batch(const double *restrict e, const double *restrict len,
                        const double *restrict lambda0, const double *restrict EA,
                        const double *restrict EI, double *restrict K) {
    /* the tangent K of ancf_element_eval (element.c), the same formulas in the same order per
     * element, over ANCF_BATCH elements: entry (r, c) of element j at [(8 r + c) NB + j].  The
     * bending terms are always evaluated (EI = 0 gives zero weights) */
    for (int k = 0; k < 64 * NB; k++)
        K[k] = 0.0;
    for (int p = 0; p < 3; p++) {
        double SP[4][NB], SPP[4][NB], A[4][NB], B[4][NB], C[4][NB];
        for (int j = 0; j < NB; j++) {
            double l = len[j], il = 1.0 / lambda0[j], ill = 1.0 / l;
            double sp0 = ANCF_GAUSS_DN1[p][0] * ill, sp1 = ANCF_GAUSS_DN1[p][1],
                   sp2 = ANCF_GAUSS_DN1[p][2] * ill, sp3 = ANCF_GAUSS_DN1[p][3];
            double s0 = ANCF_GAUSS_DN2[p][0] * (ill * ill), s1 = ANCF_GAUSS_DN2[p][1] * ill,
                   s2 = ANCF_GAUSS_DN2[p][2] * (ill * ill), s3 = ANCF_GAUSS_DN2[p][3] * ill;
            double e0 = e[0 * NB + j], e1 = e[1 * NB + j], e2 = e[2 * NB + j], e3 = e[3 * NB + j];
            double e4 = e[4 * NB + j], e5 = e[5 * NB + j], e6 = e[6 * NB + j], e7 = e[7 * NB + j];
            double ax = sp0 * e0 + sp1 * e2 + sp2 * e4 + sp3 * e6;
            double az = sp0 * e1 + sp1 * e3 + sp2 * e5 + sp3 * e7;
            double bx = s0 * e0 + s1 * e2 + s2 * e4 + s3 * e6;
            double bz = s0 * e1 + s1 * e3 + s2 * e5 + s3 * e7;
            double g = ax * ax + az * az, n = sqrt(g), in = 1.0 / n, ig = in * in;
            double Wa = ANCF_GAUSS_W[p] * l * EA[j] * lambda0[j];
            double phi = il * il - il * in, c3 = il * in * ig;
            double Wb = ANCF_GAUSS_W[p] * l * EI[j] * il;
            double c = ax * bz - az * bx, kb = c * ig;
            double pax = bz, paz = -bx, pbx = -az, pbz = ax;
            double ux = pax * ig - 2.0 * c * ax * ig * ig, uz = paz * ig - 2.0 * c * az * ig * ig;
            double wx = pbx * ig, wz = pbz * ig;
            double ig2 = ig * ig, ig3 = ig2 * ig;
            double a0 = Wa * (c3 * ax * ax + phi), a1 = Wa * c3 * ax * az,
                   a3 = Wa * (c3 * az * az + phi);
            a0 += Wb * (ux * ux +
                        kb * (-4.0 * pax * ax * ig2 + 8.0 * c * ax * ax * ig3 - 2.0 * c * ig2));
            a1 += Wb *
                  (ux * uz + kb * (-2.0 * (pax * az + ax * paz) * ig2 + 8.0 * c * ax * az * ig3));
            a3 += Wb * (uz * uz +
                        kb * (-4.0 * paz * az * ig2 + 8.0 * c * az * az * ig3 - 2.0 * c * ig2));
            A[0][j] = a0;
            A[1][j] = a1;
            A[2][j] = a1;
            A[3][j] = a3;
            B[0][j] = Wb * (ux * wx + kb * (-2.0 * ax * pbx * ig2));
            B[1][j] = Wb * (ux * wz + kb * (ig - 2.0 * ax * pbz * ig2));
            B[2][j] = Wb * (uz * wx + kb * (-ig - 2.0 * az * pbx * ig2));
            B[3][j] = Wb * (uz * wz + kb * (-2.0 * az * pbz * ig2));
            C[0][j] = Wb * wx * wx;
            C[1][j] = C[2][j] = Wb * wx * wz;
            C[3][j] = Wb * wz * wz;
            SP[0][j] = sp0;
            SP[1][j] = sp1;
            SP[2][j] = sp2;
            SP[3][j] = sp3;
            SPP[0][j] = s0;
            SPP[1][j] = s1;
            SPP[2][j] = s2;
            SPP[3][j] = s3;
        }
        /* the blocks s'_k s'_m A + s'_k s''_m B + s''_k s'_m B^T + s''_k s''_m C, m >= k
         * (element.c, addBlocks) */
        for (int k = 0; k < 4; k++)
            for (int mm = k; mm < 4; mm++) {
                double *r00 = K + ((2 * k) * 8 + 2 * mm) * NB, *r01 = r00 + NB, *r10 = r00 + 8 * NB,
                       *r11 = r10 + NB;
                for (int j = 0; j < NB; j++) {
                    double aa = SP[k][j] * SP[mm][j], ab = SP[k][j] * SPP[mm][j],
                           ba = SPP[k][j] * SP[mm][j], bb = SPP[k][j] * SPP[mm][j];
                    r00[j] += aa * A[0][j] + ab * B[0][j] + ba * B[0][j] + bb * C[0][j];
                    r01[j] += aa * A[1][j] + ab * B[1][j] + ba * B[2][j] + bb * C[1][j];
                    r10[j] += aa * A[2][j] + ab * B[2][j] + ba * B[1][j] + bb * C[2][j];
                    r11[j] += aa * A[3][j] + ab * B[3][j] + ba * B[3][j] + bb * C[3][j];
                }
            }
    }
    for (int r = 0; r < 8; r++) /* mirror the upper block triangle */
        for (int c = 0; c < 8; c++)
            if (c / 2 < r / 2)
                for (int j = 0; j < NB; j++)
                    K[(8 * r + c) * NB + j] = K[(8 * c + r) * NB + j];
}
