/* ancf_element.h - the element level of ancf/: pure functions of one planar ANCF cable
 * element, used inside the library and by the tests (not installed, not part of ancf.h).
 *
 * Coordinates of an element: e = [q_A, q_B], 8 entries, q = [x, z, dx/ds, dz/ds] per node
 * (ancf.h).  Strain measures, quadrature and their justification: element.c. */
#ifndef ANCF_ELEMENT_H
#define ANCF_ELEMENT_H

/* Shape functions S1..S4 at xi in [0,1] for an element of reference length l [m], and their
 * first and second derivatives with respect to s (not xi).  Any output may be NULL. */
void ancf_shape(double xi, double l, double S[4], double dS[4], double ddS[4]);

/* Consistent mass matrix of one element, 8x8 row-major, for mass per length rhoA [kg/m]
 * and reference length l [m]. */
void ancf_element_mass(double rhoA, double l, double M[64]);

/* Consistent gravity load of one element, 8 entries, for gravity g [m/s^2] along -z. */
void ancf_element_gravity(double rhoA, double l, double g, double Q[8]);

/* Elastic forces of one element.  e: the 8 coordinates; l: reference length [m];
 * lambda0: stress-free stretch = stress-free length / reference length (1 = unstressed in
 * the reference shape, < 1 = pre-tensioned); EA [N], EI [N m^2].
 * Outputs: F = dU/de (8 entries, the internal force: the residual adds -F), K = dF/de
 * (8x8 row-major, analytic, may be NULL), U = strain energy [J] (may be NULL). */
void ancf_element_forces(const double e[8], double l, double lambda0, double EA, double EI,
                         double F[8], double K[64], double *U);

/* K(e) v without forming K: the directional derivative of the elastic forces along v
 * (8 entries), used for the stiffness-proportional Rayleigh damping beta K_t v. */
void ancf_element_tangent_product(const double e[8], const double v[8], double l, double lambda0,
                                  double EA, double EI, double Kv[8]);

/* All of the above in one pass: F (dU/de), optionally Kv = K(e) ve (needs ve), K (8x8) and
 * U; any of Kv, K, U may be NULL. */
void ancf_element_eval(const double e[8], const double *ve, double l, double lambda0, double EA,
                       double EI, double F[8], double *Kv, double *K, double *U);

#endif
