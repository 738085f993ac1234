/* test_kalker.c - Kalker's coefficients: the embedded table equals the data file, the
 * interpolation in a/b and nu, the worked values of wheel_rail.md, the FASTSIM
 * flexibilities, and Kalker's linear theory as the creep interface computes it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rtest.h"
#include "wr_creep.h"
#include "wr_internal.h"

/* Every number of tests/data/kalker_coefficients.csv (a copy of the reference file) equals
 * the embedded table bit for bit: both come from the same decimal text. */
static void test_table_matches_file(void) {
    const char *path = RAILODE_TEST_DATA "/kalker_coefficients.csv";
    FILE *f = fopen(path, "r");
    RT_CHECK(f != NULL);
    if (!f) return;
    int rows = 0;
    const double *t = wr_kalker_table(&rows);
    RT_CHECK(rows == 19);
    char line[1024];
    int r = 0, mismatches = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || strncmp(line, "case", 4) == 0) continue;
        char *p = strchr(line, ','); /* skip the case column */
        for (int k = 0; k < 14 && p; k++) {
            double v = strtod(p + 1, NULL);
            if (r < rows && v != t[r * 14 + k]) mismatches++;
            p = strchr(p + 1, ',');
        }
        r++;
    }
    fclose(f);
    RT_CHECK(r == rows);
    RT_CHECK(mismatches == 0);
}

/* Worked value of wheel_rail.md: nu = 0.28, a/b = 2 gives C11 = 5.2037, C22 = 4.9715,
 * C23 = 2.6566, C33 = 0.7989 (printed to 4 decimals: tolerance 5e-5 absolute). */
static void test_worked_coefficients(void) {
    char err[WR_ERR_MAX];
    wrKalkerCoeffs c;
    RT_CHECK(wrKalkerCoefficients(2.0, 0.28, &c, err, sizeof err) == WR_OK);
    printf("  nu = 0.28, a/b = 2: C11 = %.5f C22 = %.5f C23 = %.5f C33 = %.5f\n", c.c11, c.c22,
           c.c23, c.c33);
    RT_NEAR(c.c11, 5.2037, 5e-5);
    RT_NEAR(c.c22, 4.9715, 5e-5);
    RT_NEAR(c.c23, 2.6566, 5e-5);
    RT_NEAR(c.c33, 0.7989, 5e-5);
}

/* At the table's nodes (a/b from the g column, nu = 0, 1/4, 1/2) the interpolation returns
 * the table values (1e-12 relative: only the Lagrange weights' round-off); between two nodes
 * in a/b the value lies between its neighbours (the table is monotone in g). */
static void test_interpolation_nodes(void) {
    char err[WR_ERR_MAX];
    int rows = 0;
    const double *t = wr_kalker_table(&rows);
    const double nus[3] = {0.0, 0.25, 0.5};
    for (int r = 0; r < rows; r++) {
        double g = t[r * 14], ab = t[r * 14 + 1] <= 1.0 ? g : 1.0 / g;
        for (int j = 0; j < 3; j++) {
            wrKalkerCoeffs c;
            RT_CHECK(wrKalkerCoefficients(ab, nus[j], &c, err, sizeof err) == WR_OK);
            RT_REL(c.c11, t[r * 14 + 2 + j], 1e-12);
            RT_REL(c.c22, t[r * 14 + 5 + j], 1e-12);
            RT_REL(c.c23, t[r * 14 + 8 + j], 1e-12);
            RT_REL(c.c33, t[r * 14 + 11 + j], 1e-12);
        }
    }
    wrKalkerCoeffs lo, mid, hi;
    RT_CHECK(wrKalkerCoefficients(2.0, 0.28, &lo, err, sizeof err) == WR_OK);
    RT_CHECK(wrKalkerCoefficients(2.2, 0.28, &mid, err, sizeof err) == WR_OK);
    RT_CHECK(wrKalkerCoefficients(2.5, 0.28, &hi, err, sizeof err) == WR_OK);
    RT_CHECK(mid.c11 > lo.c11 && mid.c11 < hi.c11);
    RT_CHECK(mid.c23 > lo.c23 && mid.c23 < hi.c23);
    RT_CHECK(mid.c33 < lo.c33 && mid.c33 > hi.c33);
    /* continuity across a/b = 1 where the table switches from g = a/b to g = b/a */
    wrKalkerCoeffs l1, r1;
    RT_CHECK(wrKalkerCoefficients(1.0 - 1e-9, 0.3, &l1, err, sizeof err) == WR_OK);
    RT_CHECK(wrKalkerCoefficients(1.0 + 1e-9, 0.3, &r1, err, sizeof err) == WR_OK);
    RT_REL(l1.c11, r1.c11, 1e-8);
    RT_REL(l1.c33, r1.c33, 1e-8);
}

/* Worked flexibilities of wheel_rail.md: a = 8, b = 4 mm, nu = 0.28, G = 82 000 N/mm^2:
 * L1 = 4.9996e-5, L2 = 5.2331e-5, L3 = 4.0790e-5 mm^3/N (1 mm^3/N = 1e-9 m^3/N here, in SI).
 * To the 5 digits printed: tolerance half a unit of the last digit, 1e-4 relative. */
static void test_worked_flexibilities(void) {
    char err[WR_ERR_MAX];
    wrKalkerCoeffs c;
    double L[3];
    RT_CHECK(wrKalkerCoefficients(2.0, 0.28, &c, err, sizeof err) == WR_OK);
    RT_CHECK(wrFastsimFlexibilities(8e-3, 4e-3, 82e9, &c, L, err, sizeof err) == WR_OK);
    printf("  L1 = %.5e, L2 = %.5e, L3 = %.5e mm^3/N\n", L[0] * 1e9, L[1] * 1e9, L[2] * 1e9);
    RT_REL(L[0] * 1e9, 4.9996e-5, 1e-4);
    RT_REL(L[1] * 1e9, 5.2331e-5, 1e-4);
    RT_REL(L[2] * 1e9, 4.0790e-5, 1e-4);
}

/* Kalker's linear theory through wrCreepForces: the formulas of wheel_rail.md with the
 * coefficients above (1e-14 relative: the same arithmetic), and its odd symmetry. */
static void test_linear_theory(void) {
    char err[WR_ERR_MAX];
    wrCreepDef d = wrDefaultCreepDef();
    d.method = WR_CREEP_LINEAR;
    d.a = 8e-3;
    d.b = 4e-3;
    wrCreepage c = wrDefaultCreepage();
    c.xi = 1e-4;
    c.eta = -2e-4;
    c.phi = 0.05;
    wrCreepResult r;
    wrKalkerCoeffs k;
    RT_CHECK(wrKalkerCoefficients(2.0, 0.28, &k, err, sizeof err) == WR_OK);
    RT_CHECK(wrCreepForces(&d, &c, &r, NULL, 0, err, sizeof err) == WR_OK);
    RT_CHECK(r.slipFraction < 1.0 && r.warnings == 0); /* below mu N: no warning */
    double G = 82e9, ab = 32e-6;
    RT_REL(r.Fx, -G * ab * k.c11 * c.xi, 1e-14);
    RT_REL(r.Fy, -G * ab * k.c22 * c.eta - G * pow(ab, 1.5) * k.c23 * c.phi, 1e-14);
    RT_REL(r.Mz, G * pow(ab, 1.5) * k.c23 * c.eta - G * ab * ab * k.c33 * c.phi, 1e-14);
}

int main(int argc, char **argv) {
    RT_RUN(test_table_matches_file);
    RT_RUN(test_worked_coefficients);
    RT_RUN(test_interpolation_nodes);
    RT_RUN(test_worked_flexibilities);
    RT_RUN(test_linear_theory);
    return rtFinish();
}
