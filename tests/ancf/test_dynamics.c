/* test_dynamics.c - the generalised-alpha integrator: energy, damping, period, moving load.
 *
 * Model: the EN 50318 contact wire (en50318.md: T = 20 kN, 1.35 kg/m, EA = 17.7 MN,
 * EI = 195 N m^2) over one 60 m span, pinned at both ends, pre-tension through lambda0,
 * 120 elements of 0.5 m, gravity off unless said.  Its first mode is sin(pi x/L) with the
 * beam-string frequency of ancf.md item 3 (f1 = 1.01431 Hz). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ancf.h"
#include "rtest.h"

static const double T = 20e3, RHOA = 1.35, EA = 17.7e6, EI = 195.0, LEN = 60.0;
enum { NE = 120, NN = NE + 1 };

/* Every scenario of this file runs without numerical trouble: no step may raise a warning
 * (ancf.h, ancfWarning); the test that provokes them is test_warnings.c. */
static void expectNoWarnings(const ancfDynamics *d) {
    for (int w = 0; w < ANCF_WARN_COUNT; w++) {
        long n = ancfDynamicsWarningCount(d, (ancfWarning)w);
        if (n != 0) printf("  unexpected %s: %ld steps\n", ancfWarningName((ancfWarning)w), n);
        RT_CHECK(n == 0);
    }
}

static double f1Formula(void) {
    double k = M_PI / LEN;
    return 1.0 / (2.0 * LEN) * sqrt(T / RHOA) * sqrt(1.0 + k * k * EI / T);
}

/* The pinned wire with Rayleigh alpha, beta and gravity g; finalised. */
static ancfMesh *span(double alpha, double beta, double g, int *w) {
    char err[ANCF_ERR_MAX];
    double x[NN], z[NN];
    for (int k = 0; k < NN; k++) {
        x[k] = LEN * k / NE;
        z[k] = 0.0;
    }
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    ancfMeshSetGravity(m, g, err, ANCF_ERR_MAX);
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = NN;
    wd.x = x;
    wd.z = z;
    wd.material.EA = EA;
    wd.material.EI = EI;
    wd.material.rhoA = RHOA;
    wd.material.alpha = alpha;
    wd.material.beta = beta;
    wd.lambda0 = 1.0 / (1.0 + T / EA);
    wd.name = "contact";
    ancfMeshAddWire(m, &wd, w, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, *w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, *w, NE), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    if (ancfMeshFinalize(m, err, ANCF_ERR_MAX) != ANCF_OK) printf("  finalize: %s\n", err);
    return m;
}

/* Displaces the wire into its first mode z = A sin(pi x/L), at rest. */
static void pluck(ancfMesh *m, double A) {
    char err[ANCF_ERR_MAX];
    double q[4 * NN], v[4 * NN] = {0};
    ancfMeshGetState(m, q, NULL);
    for (int k = 0; k < NN; k++) {
        double x = q[4 * k];
        q[4 * k + 1] = A * sin(M_PI * x / LEN);
        q[4 * k + 3] = A * M_PI / LEN * cos(M_PI * x / LEN);
    }
    ancfMeshSetState(m, q, v, err, ANCF_ERR_MAX);
}

static double totalEnergy(const ancfMesh *m) {
    double K, U, S, G;
    ancfMeshEnergy(m, &K, &U, &S, &G);
    return K + U + S + G;
}

/* Undamped free vibration with rhoInf = 1 (trapezoidal rule: exactly energy-conserving for
 * linear systems, ancf.md item 6): over 1000 steps of 1 ms the total energy stays within
 * 1e-6 of the vibration energy E0 - E_straight (stricter than 1e-6 of the total, which is
 * dominated by the pre-tension's strain energy). */
static void test_energy_conserved(void) {
    char err[ANCF_ERR_MAX];
    int w;
    ancfMesh *m = span(0.0, 0.0, 0.0, &w);
    double Estraight = totalEnergy(m);
    pluck(m, 0.01);
    double E0 = totalEnergy(m), Evib = E0 - Estraight;
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.rhoInf = 1.0;
    dd.tolResidual = 1e-9;
    ancfDynamics *d = NULL;
    ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX);
    RT_CHECK(d != NULL);
    double worst = 0.0;
    int fails = 0;
    for (int s = 0; s < 1000 && d; s++) {
        ancfStepReport rep;
        if (ancfDynamicsStep(d, NULL, 0, &rep, err, ANCF_ERR_MAX) != ANCF_OK) {
            printf("  step %d: %s\n", s, err);
            fails++;
            break;
        }
        double dE = fabs(totalEnergy(m) - E0);
        worst = dE > worst ? dE : worst;
    }
    printf("  vibration energy %.6e J (total %.6e J); largest drift over 1000 steps %.2e J = "
           "%.2e of the vibration energy\n",
           Evib, E0, worst, worst / Evib);
    RT_CHECK(fails == 0);
    RT_NEAR(worst, 0.0, 1e-6 * Evib);
    expectNoWarnings(d);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

/* With Rayleigh damping and/or numerical damping (rhoInf < 1) the total energy never
 * increases: checked at every one of 1000 steps.  Allowed per step: 5e-12 of the total
 * energy (3.4e-9 J), the noise floor of measuring it: the ~700 J of pre-strain energy make
 * the energy sensitive to the roundoff of the positions (ulp(30 m) = 3.6e-15 m changes an
 * element's strain energy by T ulp ~ 1e-10 J; 120 elements at random ~1.6e-9 J).  The
 * allowance is 2.6e-3 of what Rayleigh damping removes per step (1.3e-6 J); with numerical
 * damping alone only 3e-8 J go in the whole second, so that case checks monotonicity at the
 * noise level and that energy was lost. */
static void test_energy_decreases(void) {
    const double cases[3][3] = {{0.0125, 1e-4, 1.0}, {0.0, 0.0, 0.8}, {0.0125, 1e-4, 0.6}};
    for (int c = 0; c < 3; c++) {
        char err[ANCF_ERR_MAX];
        int w;
        ancfMesh *m = span(cases[c][0], cases[c][1], 0.0, &w);
        pluck(m, 0.01);
        double Eprev = totalEnergy(m), E0 = Eprev;
        ancfDynamicsDef dd = ancfDefaultDynamicsDef();
        dd.rhoInf = cases[c][2];
        dd.tolResidual = 1e-9;
        ancfDynamics *d = NULL;
        ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX);
        int increases = 0, fails = 0;
        double worstRise = 0.0, Emax = E0;
        for (int s = 0; s < 1000 && d; s++) {
            ancfStepReport rep;
            if (ancfDynamicsStep(d, NULL, 0, &rep, err, ANCF_ERR_MAX) != ANCF_OK) {
                printf("  %s\n", err);
                fails++;
                break;
            }
            double E = totalEnergy(m);
            if (E - Eprev > 5e-12 * fabs(E0)) increases++;
            worstRise = E - Eprev > worstRise ? E - Eprev : worstRise;
            Emax = E > Emax ? E : Emax;
            Eprev = E;
        }
        printf("  alpha %g 1/s, beta %g s, rhoInf %.1f: energy lost in 1 s %.3e J, steps with a "
               "rise %d (largest rise %.1e J)\n",
               cases[c][0], cases[c][1], cases[c][2], E0 - Eprev, increases, worstRise);
        RT_CHECK(fails == 0);
        RT_CHECK(increases == 0);
        RT_CHECK(Emax <= E0 + 5e-12 * fabs(E0));
        RT_CHECK(E0 - Eprev > 0.0);
        expectNoWarnings(d);
        ancfDynamicsDestroy(d);
        ancfMeshDestroy(m);
    }
}

/* Mid-span displacement history of a plucked wire: period from the zero crossings (linear
 * interpolation) and the damping ratio from the peaks (parabola through three samples). */
static void vibrate(double alpha, double beta, int steps, double *period, double *zeta) {
    char err[ANCF_ERR_MAX];
    int w;
    ancfMesh *m = span(alpha, beta, 0.0, &w);
    pluck(m, 0.01);
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.rhoInf = 1.0;
    dd.tolResidual = 1e-9;
    ancfDynamics *d = NULL;
    ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX);
    ancfPoint mid = {w, LEN / 2};
    double z0, z1, z2, r[2], h = dd.h;
    ancfWireEval(m, mid, r, NULL, NULL, NULL, 0);
    z1 = r[1];
    z0 = z1;
    double firstCross = -1, lastCross = -1, firstPeak = 0, lastPeak = 0;
    int crossings = 0, peaks = 0;
    for (int s = 1; s <= steps && d; s++) {
        if (ancfDynamicsStep(d, NULL, 0, NULL, err, ANCF_ERR_MAX) != ANCF_OK) {
            printf("  %s\n", err);
            break;
        }
        ancfWireEval(m, mid, r, NULL, NULL, NULL, 0);
        z2 = r[1];
        if ((z1 > 0) != (z2 > 0)) {
            double tc = (s - 1 + z1 / (z1 - z2)) * h;
            if (crossings == 0) firstCross = tc;
            lastCross = tc;
            crossings++;
        }
        if (s >= 2 && z1 > z0 && z1 >= z2) { /* a positive peak at step s-1 */
            double den = z0 - 2 * z1 + z2;
            double peak = z1 - 0.125 * (z2 - z0) * (z2 - z0) / den;
            if (peaks == 0) firstPeak = peak;
            lastPeak = peak;
            peaks++;
        }
        z0 = z1;
        z1 = z2;
    }
    *period = crossings > 1 ? 2.0 * (lastCross - firstCross) / (crossings - 1) : 0.0;
    /* peaks: the start (t = 0) is a peak as well; count cycles between the detected ones */
    double delta = peaks > 1 ? log(firstPeak / lastPeak) / (peaks - 1) : 0.0;
    *zeta = delta / sqrt(4 * M_PI * M_PI + delta * delta);
    expectNoWarnings(d);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
}

/* Independent reference 1: the free vibration period vs the beam-string formula.  The
 * trapezoidal rule lengthens the period by (omega h)^2/12 = 3e-6, the 1 cm amplitude raises
 * the tension by ~1 N (5e-5 of T), 120 elements are exact to 1e-7 for mode 1: tolerance
 * 1e-4 relative. */
static void test_period_first_mode(void) {
    double period, zeta;
    vibrate(0.0, 0.0, 3000, &period, &zeta);
    printf("  period %.6f s, formula 1/f1 = %.6f s\n", period, 1.0 / f1Formula());
    RT_REL(period, 1.0 / f1Formula(), 1e-4);
}

/* Independent reference 2: the damping ratio of mode 1 under Rayleigh damping with the full
 * tangent (tension part included): zeta = alpha/(2 omega) + beta omega/2 (modal damping of
 * D = alpha M + beta K_t; en50318.md values alpha = 0.0125 1/s, beta = 1e-4 s give
 * 1.30e-3 at 1.014 Hz).  With a stiffness that left out the tension the beta part would
 * nearly vanish (EI share 1e-3) and zeta would be 0.98e-3.  Measured from 8 cycles of peaks;
 * tolerance 2 % (peak interpolation and the trapezoidal rule's damping error are < 1e-3). */
static void test_rayleigh_damping_ratio(void) {
    double period, zeta;
    const double alpha = 0.0125, beta = 1e-4;
    vibrate(alpha, beta, 8200, &period, &zeta);
    double om = 2 * M_PI * f1Formula(), ref = alpha / (2 * om) + beta * om / 2;
    printf("  damping ratio of mode 1: %.5e, Rayleigh formula %.5e\n", zeta, ref);
    RT_REL(zeta, ref, 0.02);
}

/* A moving load on the sagged wire (gravity on, static start): 100 N upwards travelling at
 * 250 km/h (0.57 c), 1 ms steps, rhoInf 0.9, Rayleigh damping.  Prints the Newton
 * iterations and factorisations per step for the three refactor policies; checks that the
 * factor reuse saves factorisations and that all policies give the same answer (1e-6 m:
 * each step converges to 1e-6 N, i.e. ~1e-12 m in the stiffest direction, so the policies
 * differ by far less). */
static void test_moving_load_policies(void) {
    /* the three reuse policies with the default convergence test, and as the reference the
     * tight test alone (tolDisplacement = 0: residual below the round-off floor) */
    const char *names[4] = {"every iteration", "every step", "when slow", "tight reference"};
    double zEnd[4];
    for (int pol = 0; pol < 4; pol++) {
        char err[ANCF_ERR_MAX];
        int w;
        ancfMesh *m = span(0.0125, 1e-4, 9.81, &w);
        ancfStaticDef so = ancfDefaultStaticDef();
        ancfStaticReport srep;
        RT_CHECK(ancfStaticSolve(m, &so, &srep, err, ANCF_ERR_MAX) == ANCF_OK);
        RT_CHECK(srep.warnings == 0u);
        ancfDynamicsDef dd = ancfDefaultDynamicsDef();
        dd.refactor = pol < 3 ? (ancfRefactor)pol : ANCF_REFACTOR_EVERY_ITERATION;
        if (pol == 3) dd.tolDisplacement = 0.0;
        ancfDynamics *d = NULL;
        ancfDynamicsCreate(m, &dd, &d, err, ANCF_ERR_MAX);
        RT_CHECK(d != NULL);
        double speed = 250.0 / 3.6;
        int steps = (int)(LEN / speed / dd.h), maxIt = 0, fails = 0;
        for (int s = 0; s < steps && d; s++) {
            ancfPointLoad ld = {{w, speed * (s + 0.5) * dd.h}, 0.0, 100.0};
            ancfStepReport rep;
            if (ancfDynamicsStep(d, &ld, 1, &rep, err, ANCF_ERR_MAX) != ANCF_OK) {
                printf("  %s\n", err);
                fails++;
                break;
            }
            maxIt = rep.iterations > maxIt ? rep.iterations : maxIt;
        }
        long ns, ni, nf;
        ancfDynamicsCounters(d, &ns, &ni, &nf);
        ancfPoint mid = {w, LEN / 2};
        double r[2];
        ancfWireEval(m, mid, r, NULL, NULL, NULL, 0);
        zEnd[pol] = r[1];
        printf("  %-16s: %ld steps, %.2f iterations/step (max %d), %.3f factorisations/step\n",
               names[pol], ns, (double)ni / ns, maxIt, (double)nf / ns);
        RT_CHECK(fails == 0);
        /* reuse must save factorisations against one per step */
        if (pol == ANCF_REFACTOR_WHEN_SLOW) RT_CHECK((double)nf / ns < 0.5);
        expectNoWarnings(d);
        ancfDynamicsDestroy(d);
        ancfMeshDestroy(m);
    }
    RT_NEAR(zEnd[1], zEnd[0], 1e-6);
    RT_NEAR(zEnd[2], zEnd[0], 1e-6);
    /* the scaled convergence test stops when the last correction is below tolDisplacement
     * (2e-6 m); Newton contracts by ~1e-3 per iteration here, so each policy must sit within
     * that bound of the tight solution */
    for (int pol = 0; pol < 3; pol++)
        RT_NEAR(zEnd[pol], zEnd[3], ancfDefaultDynamicsDef().tolDisplacement);
}

int main(int argc, char **argv) {
    RT_RUN(test_energy_conserved);
    RT_RUN(test_energy_decreases);
    RT_RUN(test_period_first_mode);
    RT_RUN(test_rayleigh_damping_ratio);
    RT_RUN(test_moving_load_policies);
    return rtFinish();
}
