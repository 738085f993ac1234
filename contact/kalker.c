/* kalker.c - Kalker's linear creep coefficients (table + interpolation) and the FASTSIM
 * flexibilities derived from them. */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>

/* Kalker (1990), "Three-dimensional elastic bodies in rolling contact", table E.3: for each
 * row g, a/b, then C11, C22, C23, C33, each at nu = 0, 0.25, 0.5.  g = a/b for a <= b and
 * g = b/a for a > b.  Copied from tests/data/kalker_coefficients.csv (test_kalker checks that
 * the two agree). */
#define KALKER_ROWS 19
static const double kTable[KALKER_ROWS][14] = {
    {0.1, 0.1, 2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7},
    {0.2, 0.2, 2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66},
    {0.3, 0.3, 2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72},
    {0.4, 0.4, 2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77},
    {0.5, 0.5, 2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22},
    {0.6, 0.6, 2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86},
    {0.7, 0.7, 3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60},
    {0.8, 0.8, 3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42},
    {0.9, 0.9, 3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27},
    {1.0, 1.0, 3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16},
    {0.9, 1.1111, 3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06},
    {0.8, 1.25, 3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.954},
    {0.7, 1.4286, 3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.852},
    {0.6, 1.6667, 4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.751},
    {0.5, 2.0, 4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.650},
    {0.4, 2.5, 4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.549},
    {0.3, 3.3333, 5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.446},
    {0.2, 5.0, 6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.341},
    {0.1, 10.0, 10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.228},
};

const double *wr_kalker_table(int *rows) {
    if (rows) *rows = KALKER_ROWS;
    return &kTable[0][0];
}

wrStatus wrKalkerCoefficients(double aOverB, double nu, wrKalkerCoeffs *c, char *err,
                              size_t errSize) {
    if (!c) {
        wr_set_error(err, errSize, "wrKalkerCoefficients: the coefficients pointer is NULL");
        return WR_EINVAL;
    }
    if (!wr_check_range("wrKalkerCoefficients: a/b", aOverB, 0.1, WR_CLOSED, 10.0, WR_CLOSED, err,
                        errSize) ||
        !wr_check_range("wrKalkerCoefficients: nu", nu, 0.0, WR_CLOSED, 0.5, WR_CLOSED, err,
                        errSize))
        return WR_EINVAL;
    /* one coordinate over both halves of the table: s = g on the a <= b side, s = 2 - g on the
     * a > b side, so that the rows sit at s = 0.1, 0.2, ..., 1.9 and linear in s is linear in g */
    double s = aOverB <= 1.0 ? aOverB : 2.0 - 1.0 / aOverB;
    int i = (int)floor((s - 0.1) / 0.1);
    if (i < 0) i = 0;
    if (i > KALKER_ROWS - 2) i = KALKER_ROWS - 2;
    double s0 = kTable[i][1] <= 1.0 ? kTable[i][0] : 2.0 - kTable[i][0];
    double s1 = kTable[i + 1][1] <= 1.0 ? kTable[i + 1][0] : 2.0 - kTable[i + 1][0];
    double w = (s - s0) / (s1 - s0);
    /* Lagrange weights of 1/C through nu = 0, 1/4, 1/2 (wheel_rail.md) */
    double l0 = 8.0 * (nu - 0.25) * (nu - 0.5);
    double l1 = -16.0 * nu * (nu - 0.5);
    double l2 = 8.0 * nu * (nu - 0.25);
    double out[4];
    for (int k = 0; k < 4; k++) {
        double inv = 0.0;
        for (int j = 0; j < 3; j++) {
            double cij = (1.0 - w) * kTable[i][2 + 3 * k + j] + w * kTable[i + 1][2 + 3 * k + j];
            inv += (j == 0 ? l0 : j == 1 ? l1 : l2) / cij;
        }
        out[k] = 1.0 / inv;
    }
    c->c11 = out[0];
    c->c22 = out[1];
    c->c23 = out[2];
    c->c33 = out[3];
    return WR_OK;
}

wrStatus wrFastsimFlexibilities(double a, double b, double G, const wrKalkerCoeffs *c, double L[3],
                                char *err, size_t errSize) {
    if (!c || !L) {
        wr_set_error(err, errSize, "wrFastsimFlexibilities: c or L is NULL");
        return WR_EINVAL;
    }
    if (!wr_check_range("wrFastsimFlexibilities: a", a, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrFastsimFlexibilities: b", b, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrFastsimFlexibilities: G", G, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize))
        return WR_EINVAL;
    if (!(c->c11 > 0.0 && c->c22 > 0.0 && c->c23 > 0.0)) {
        wr_set_error(err, errSize,
                     "wrFastsimFlexibilities: the Kalker coefficients c11, c22, c23 = %g, %g, %g, "
                     "expected > 0",
                     c->c11, c->c22, c->c23);
        return WR_EINVAL;
    }
    /* Kalker 1982: flexibilities that make the simplified theory exact in the linear limit */
    L[0] = 8.0 * a / (3.0 * c->c11 * G);
    L[1] = 8.0 * a / (3.0 * c->c22 * G);
    L[2] = M_PI * a * sqrt(a / b) / (4.0 * G * c->c23);
    return WR_OK;
}
