/* ancf_gauss.h - the 3-point Gauss-Legendre rule of the element and the shape-function
 * derivatives at its points (internal: element.c and element_batch.c evaluate the same
 * quadrature, one element at a time and a batch side by side).  Tabulated at compile time;
 * the element scales them by its length (dS/ds = dN/dxi / l for S1, S3, unscaled for S2, S4). */
#ifndef ANCF_GAUSS_H
#define ANCF_GAUSS_H

/* points and weights on [0, 1] */
#define ANCF_GAUSS_X0 0.11270166537925831
#define ANCF_GAUSS_X2 0.88729833462074169
static const double ANCF_GAUSS_W[3] = {0.27777777777777778, 0.44444444444444444,
                                       0.27777777777777778};

/* dN/dxi and d2N/dxi2 of the cubic Hermite functions at x */
/* clang-format off */
#define ANCF_DN1(x) {6.0 * (x) * (x) - 6.0 * (x), 1.0 - 4.0 * (x) + 3.0 * (x) * (x), \
                     6.0 * (x) - 6.0 * (x) * (x), 3.0 * (x) * (x) - 2.0 * (x)}
#define ANCF_DN2(x) {12.0 * (x) - 6.0, 6.0 * (x) - 4.0, 6.0 - 12.0 * (x), 6.0 * (x) - 2.0}
/* clang-format on */
static const double ANCF_GAUSS_DN1[3][4] = {ANCF_DN1(ANCF_GAUSS_X0), ANCF_DN1(0.5),
                                            ANCF_DN1(ANCF_GAUSS_X2)};
static const double ANCF_GAUSS_DN2[3][4] = {ANCF_DN2(ANCF_GAUSS_X0), ANCF_DN2(0.5),
                                            ANCF_DN2(ANCF_GAUSS_X2)};

#endif
