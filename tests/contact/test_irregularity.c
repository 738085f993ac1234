/* test_irregularity.c - track irregularity: PSD synthesis against the target spectra,
 * determinism of the seed, and the measured-file reader's good and bad inputs.
 *
 * The PSD check: a 10 km track (German low and high spectra, 1..120 m, dx = 0.1 m) is
 * re-sampled through the public spline evaluation at points shifted by 0.37 dx from the
 * generator's grid (so the check also covers the interpolation), split back into the four
 * channels, and its one-sided periodogram S(W_k) = dx |X_k|^2 / (pi N) is averaged over
 * octave bands and compared with the target's octave mean (Simpson's rule on the formula).
 * Estimator bias: the record is periodic over its length and the generator places every
 * harmonic on a Fourier bin of the record, so the rectangular window leaks nothing and no
 * window correction applies; the phases are random but the amplitudes are not, so the
 * periodogram has no variance.  What remains is the spline's amplitude error (< 0.3 % at
 * 10 samples per shortest wavelength) and the Riemann sum of the band (< 0.1 %): the
 * tolerance is 2 %, tighter than the 10 % the issue asks for. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_fft_real.h>

#include "rtest.h"
#include "wr_internal.h"
#include "wr_track.h"

/* Target octave mean of the def's channel spectrum by Simpson's rule (2000 panels). */
/* The default wrIrregularityLoadDef (units from the file). */
static const wrIrregularityLoadDef *loadDef(void) {
    static wrIrregularityLoadDef d;
    d = wrDefaultIrregularityLoadDef();
    return &d;
}

static double octaveMean(const wrIrregularityDef *d, wrIrrChannel ch, double w0, double w1) {
    int n = 2000;
    double h = (w1 - w0) / n, sum = 0.0;
    for (int i = 0; i <= n; i++) {
        double f = wrIrregularityPsd(d, ch, w0 + i * h);
        sum += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
    }
    return sum * h / 3.0 / (w1 - w0);
}

/* One-sided periodogram of x[0..n) sampled at dx, in place into psd[0..n/2]. */
static void periodogram(double *x, long n, double dx, double *psd) {
    gsl_fft_real_wavetable *wt = gsl_fft_real_wavetable_alloc((size_t)n);
    gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc((size_t)n);
    gsl_fft_real_transform(x, 1, (size_t)n, wt, ws);
    psd[0] = 0.0;
    for (long k = 1; 2 * k < n; k++) {
        double re = x[2 * k - 1], im = x[2 * k];
        psd[k] = dx * (re * re + im * im) / (M_PI * (double)n);
    }
    gsl_fft_real_wavetable_free(wt);
    gsl_fft_real_workspace_free(ws);
}

/* Generates 10 km of the given spectrum and checks all four channels per octave. */
static void checkSpectrum10km(wrSpectrum spectrum, uint64_t seed) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef d = wrDefaultIrregularityDef();
    d.spectrum = spectrum;
    d.length = 10000.0;
    d.seed = seed;
    wrIrregularity *irr = NULL;
    wrStatus st = wrIrregularityGenerate(&d, &irr, err, sizeof err);
    RT_CHECK(st == WR_OK);
    if (st != WR_OK) {
        fprintf(stderr, "  %s\n", err);
        return;
    }
    double L = wrIrregularityLength(irr);
    RT_NEAR(L, 10000.0, 1e-6); /* 100 000 = 2^5 5^5 samples: no rounding up needed */
    long n = (long)llround(L / d.dx);
    double b = d.halfRailDistance;
    double *ch[WR_IRR_CHANNELS], *psd = malloc(sizeof(double) * (size_t)(n / 2 + 1));
    for (int c = 0; c < WR_IRR_CHANNELS; c++)
        ch[c] = malloc(sizeof(double) * (size_t)n);
    for (long j = 0; j < n; j++) {
        wrRailIrregularity r;
        if (wrIrregularityEval(irr, ((double)j + 0.37) * d.dx, &r, err, sizeof err) != WR_OK) {
            RT_CHECK(!"eval failed");
            break;
        }
        ch[WR_IRR_LEVEL][j] = 0.5 * (r.zL + r.zR);
        ch[WR_IRR_CROSSLEVEL][j] = (r.zL - r.zR) / (2.0 * b);
        ch[WR_IRR_ALIGNMENT][j] = 0.5 * (r.yL + r.yR);
        ch[WR_IRR_GAUGE][j] = r.yL - r.yR;
    }
    const char *name[WR_IRR_CHANNELS] = {"level", "cross-level", "alignment", "gauge"};
    double wLo = 2.0 * M_PI / d.lambdaMax, wHi = 2.0 * M_PI / d.lambdaMin, dW = 2.0 * M_PI / L;
    double worst = 0.0;
    for (int c = 0; c < WR_IRR_CHANNELS; c++) {
        periodogram(ch[c], n, d.dx, psd);
        for (double w0 = wLo; w0 < wHi * (1.0 - 1e-12); w0 *= 2.0) {
            double w1 = fmin(2.0 * w0, wHi);
            long k0 = (long)ceil(w0 / dW - 1e-9), k1 = (long)floor(w1 / dW + 1e-9);
            double sum = 0.0;
            for (long k = k0; k <= k1; k++)
                sum += psd[k];
            double got = sum / (double)(k1 - k0 + 1);
            double want = octaveMean(&d, (wrIrrChannel)c, w0, w1);
            double rel = (got - want) / want;
            if (fabs(rel) > fabs(worst)) worst = rel;
            printf("  %s %-11s band %6.1f..%6.1f m: PSD %.4e, target %.4e (%+.2f %%)\n",
                   spectrum == WR_SPECTRUM_GERMAN_LOW ? "low " : "high", name[c], 2.0 * M_PI / w0,
                   2.0 * M_PI / w1, got, want, 100.0 * rel);
            RT_REL(got, want, 0.02);
        }
    }
    printf("  worst octave deviation %+.3f %%\n", 100.0 * worst);
    for (int c = 0; c < WR_IRR_CHANNELS; c++)
        free(ch[c]);
    free(psd);
    wrIrregularityDestroy(irr);
}

static void test_psd_german_low_10km(void) { checkSpectrum10km(WR_SPECTRUM_GERMAN_LOW, 1); }
static void test_psd_german_high_10km(void) { checkSpectrum10km(WR_SPECTRUM_GERMAN_HIGH, 2026); }

/* The library's spectra are the formulas of wheel_rail.md with its constants (level and
 * alignment, both levels); checked at three wavenumbers to round-off. */
static void test_psd_formula(void) {
    wrIrregularityDef d = wrDefaultIrregularityDef();
    const double wc = 0.8246, wr = 0.0206, W[3] = {0.01, 0.3, 5.0};
    for (int i = 0; i < 3; i++) {
        double w2 = W[i] * W[i], base = wc * wc / ((w2 + wr * wr) * (w2 + wc * wc));
        d.spectrum = WR_SPECTRUM_GERMAN_LOW;
        RT_REL(wrIrregularityPsd(&d, WR_IRR_LEVEL, W[i]), 4.032e-7 * base, 1e-14);
        RT_REL(wrIrregularityPsd(&d, WR_IRR_ALIGNMENT, W[i]), 2.119e-7 * base, 1e-14);
        d.spectrum = WR_SPECTRUM_GERMAN_HIGH;
        RT_REL(wrIrregularityPsd(&d, WR_IRR_LEVEL, W[i]), 1.080e-6 * base, 1e-14);
        RT_REL(wrIrregularityPsd(&d, WR_IRR_ALIGNMENT, W[i]), 6.125e-7 * base, 1e-14);
    }
    /* cross-level: the level spectrum over b^2 times W^2/(W^2 + Ws^2), Ws = 0.438 rad/m */
    d.spectrum = WR_SPECTRUM_GERMAN_LOW;
    double w = 0.438;
    RT_REL(wrIrregularityPsd(&d, WR_IRR_CROSSLEVEL, w),
           wrIrregularityPsd(&d, WR_IRR_LEVEL, w) / (0.75 * 0.75) * 0.5, 1e-12);
    /* a bad def or channel is NaN (wr_track.h), never a plausible number */
    RT_CHECK(isnan(wrIrregularityPsd(&d, WR_IRR_CHANNELS, w)));
    RT_CHECK(isnan(wrIrregularityPsd(&d, (wrIrrChannel)-1, w)));
    RT_CHECK(isnan(wrIrregularityPsd(NULL, WR_IRR_LEVEL, w)));
    wrIrregularityDef bad = d;
    bad.cookie = 0;
    RT_CHECK(isnan(wrIrregularityPsd(&bad, WR_IRR_LEVEL, w)));
    bad = d;
    bad.spectrum = (wrSpectrum)3;
    RT_CHECK(isnan(wrIrregularityPsd(&bad, WR_IRR_LEVEL, w)));
}

/* The variance of each channel, rebuilt from the per-rail samples
 *   z_v = (z_L + z_R)/2, theta_c = (z_L - z_R)/(2b), y_a = (y_L + y_R)/2, g = y_L - y_R,
 * equals the integral of its PSD over the band 1..120 m (Simpson).  10 km record:
 * harmonics every 2 pi/10^4 rad/m, so the Riemann sum misses at most one grid step at the
 * band's ends, 0.4 % of the lowest octave's width; tolerance 1 %. */
static void test_variance_of_channels(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef d = wrDefaultIrregularityDef();
    d.length = 10000.0;
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_OK);
    if (!irr) return;
    int n = wrIrregularitySampleCount(irr) - 1; /* the last repeats the first */
    const double *yL = wrIrregularitySamples(irr, 1), *zL = wrIrregularitySamples(irr, 2);
    const double *yR = wrIrregularitySamples(irr, 3), *zR = wrIrregularitySamples(irr, 4);
    double b = d.halfRailDistance, var[WR_IRR_CHANNELS] = {0}, mean[WR_IRR_CHANNELS] = {0};
    for (int pass = 0; pass < 2; pass++) {
        for (int j = 0; j < n; j++) {
            double v[WR_IRR_CHANNELS] = {0.5 * (zL[j] + zR[j]), (zL[j] - zR[j]) / (2.0 * b),
                                         0.5 * (yL[j] + yR[j]), yL[j] - yR[j]};
            for (int c = 0; c < WR_IRR_CHANNELS; c++) {
                if (pass == 0)
                    mean[c] += v[c] / n;
                else
                    var[c] += (v[c] - mean[c]) * (v[c] - mean[c]) / n;
            }
        }
    }
    double wLo = 2.0 * M_PI / d.lambdaMax, wHi = 2.0 * M_PI / d.lambdaMin;
    const char *name[WR_IRR_CHANNELS] = {"level [mm]", "cross-level [mrad]", "alignment [mm]",
                                         "gauge [mm]"};
    for (int c = 0; c < WR_IRR_CHANNELS; c++) {
        double want = octaveMean(&d, (wrIrrChannel)c, wLo, wHi) * (wHi - wLo);
        printf("  low, 10 km, 1..120 m: rms %-18s %.4f, from the PSD %.4f\n", name[c],
               1e3 * sqrt(var[c]), 1e3 * sqrt(want));
        RT_REL(var[c], want, 0.01);
        RT_NEAR(mean[c], 0.0, 1e-12); /* no harmonic at k = 0: zero mean to round-off */
    }
    wrIrregularityDestroy(irr);
}

/* Same seed: bitwise identical samples.  Another seed: a different track (the two
 * realisations are independent, so their difference has about sqrt(2) times the rms). */
static void test_seed_repeatable(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef d = wrDefaultIrregularityDef();
    d.seed = 12345;
    wrIrregularity *a = NULL, *b = NULL, *c = NULL;
    RT_CHECK(wrIrregularityGenerate(&d, &a, err, sizeof err) == WR_OK);
    RT_CHECK(wrIrregularityGenerate(&d, &b, err, sizeof err) == WR_OK);
    d.seed = 12346;
    RT_CHECK(wrIrregularityGenerate(&d, &c, err, sizeof err) == WR_OK);
    if (!a || !b || !c) return;
    int n = wrIrregularitySampleCount(a);
    RT_CHECK(n == wrIrregularitySampleCount(b) && n == wrIrregularitySampleCount(c));
    for (int col = 0; col < 5; col++)
        RT_CHECK(memcmp(wrIrregularitySamples(a, col), wrIrregularitySamples(b, col),
                        sizeof(double) * (size_t)n) == 0);
    const double *za = wrIrregularitySamples(a, 2), *zc = wrIrregularitySamples(c, 2);
    double ssa = 0.0, ssd = 0.0;
    for (int j = 0; j < n; j++) {
        ssa += za[j] * za[j];
        ssd += (za[j] - zc[j]) * (za[j] - zc[j]);
    }
    printf("  rms(diff)/rms(track) for seeds 12345/12346: %.3f\n", sqrt(ssd / ssa));
    RT_CHECK(sqrt(ssd / ssa) > 0.5); /* identical tracks would give 0 */
    wrIrregularityDestroy(a);
    wrIrregularityDestroy(b);
    wrIrregularityDestroy(c);
}

/* The RNG is splitmix64: its published test vector (seed 1234567, the reference values
 * distributed with the algorithm by S. Vigna, prng.di.unimi.it) must come out exactly. */
static void test_rng_test_vector(void) {
    uint64_t st = 1234567;
    const uint64_t want[5] = {6457827717110365317ull, 3203168211198807973ull,
                              9817491932198370423ull, 4593380528125082431ull,
                              16408922859458223821ull};
    for (int i = 0; i < 5; i++)
        RT_CHECK(wr_irregularity_random(&st) == want[i]);
}

/* The synthesis is the documented sum of harmonics exactly: a band holding one harmonic
 * (L = 100 m, k = 5, lambda = 20 m) of the level channel alone must equal
 * A cos(2 pi k x / L + phi) with A = sqrt(2 S dOmega) and phi = 2 pi u from the documented
 * stream (wr_internal.h, wr_irregularity_random), to FFT round-off (1e-12 A). */
static void test_single_harmonic_exact(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef d = wrDefaultIrregularityDef();
    d.length = 100.0;
    d.lambdaMin = 19.9;
    d.lambdaMax = 20.1;
    d.seed = 77;
    for (int c = 1; c < WR_IRR_CHANNELS; c++)
        d.channels[c] = 0;
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_OK);
    if (!irr) {
        fprintf(stderr, "  %s\n", err);
        return;
    }
    uint64_t st = 77ull ^ (0xD1B54A32D192ED03ull * 1ull);
    double u = (double)(wr_irregularity_random(&st) >> 11) * (1.0 / 9007199254740992.0);
    double W = 2.0 * M_PI * 5.0 / 100.0, dW = 2.0 * M_PI / 100.0;
    double A = sqrt(2.0 * wrIrregularityPsd(&d, WR_IRR_LEVEL, W) * dW), phi = 2.0 * M_PI * u;
    int n = wrIrregularitySampleCount(irr);
    double worst = 0.0;
    for (int j = 0; j < n; j++) {
        double x = wrIrregularitySamples(irr, 0)[j];
        double want = A * cos(W * x + phi);
        worst = fmax(worst, fabs(wrIrregularitySamples(irr, 2)[j] - want));
        RT_CHECK(wrIrregularitySamples(irr, 2)[j] == wrIrregularitySamples(irr, 4)[j]);
        RT_CHECK(wrIrregularitySamples(irr, 1)[j] == 0.0);
    }
    printf("  one harmonic, A = %.3f mm: worst deviation from A cos(W x + phi) %.2e m\n", 1e3 * A,
           worst);
    RT_NEAR(worst, 0.0, 1e-12 * A);
    wrIrregularityDestroy(irr);
}

/* Each channel has its own random stream: switching the gauge channel off leaves the level
 * (z_L + z_R)/2 bit-identical and makes y_L - y_R exactly zero. */
static void test_channels_independent(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularityDef d = wrDefaultIrregularityDef();
    d.length = 200.0;
    wrIrregularity *all = NULL, *nog = NULL;
    RT_CHECK(wrIrregularityGenerate(&d, &all, err, sizeof err) == WR_OK);
    d.channels[WR_IRR_GAUGE] = 0;
    RT_CHECK(wrIrregularityGenerate(&d, &nog, err, sizeof err) == WR_OK);
    if (!all || !nog) return;
    int n = wrIrregularitySampleCount(all), same = 1, zeroGauge = 1;
    for (int j = 0; j < n; j++) {
        double la = wrIrregularitySamples(all, 2)[j] + wrIrregularitySamples(all, 4)[j];
        double ln = wrIrregularitySamples(nog, 2)[j] + wrIrregularitySamples(nog, 4)[j];
        same &= la == ln;
        zeroGauge &= wrIrregularitySamples(nog, 1)[j] == wrIrregularitySamples(nog, 3)[j];
    }
    RT_CHECK(same);
    RT_CHECK(zeroGauge);
    wrIrregularityDestroy(all);
    wrIrregularityDestroy(nog);
}

/* Bad generator defs give WR_EINVAL and a message naming the field. */
static void test_generate_bad_def(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    wrIrregularityDef d;
    memset(&d, 0, sizeof d);
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL && irr == NULL);
    RT_CHECK(strstr(err, "wrDefaultIrregularityDef") != NULL);
    d = wrDefaultIrregularityDef();
    d.dx = -0.1;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "dx") != NULL);
    d = wrDefaultIrregularityDef();
    d.lambdaMin = 0.15;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "lambdaMin") != NULL);
    d = wrDefaultIrregularityDef();
    d.lambdaMax = 2000.0;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "lambdaMax") != NULL);
    d = wrDefaultIrregularityDef();
    d.length = NAN;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "length") != NULL);
    d = wrDefaultIrregularityDef();
    d.spectrum = WR_SPECTRUM_CUSTOM;
    d.omegaC = 0.0;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "omegaC") != NULL);
    RT_CHECK(irr == NULL);
    /* CUSTOM amplitudes above WR_IRR_A_MAX = 1e-4 m rad (wr_track.h) are a unit mistake:
     * Av = 1e300 once gave a 5.7e150 m track */
    d = wrDefaultIrregularityDef();
    d.spectrum = WR_SPECTRUM_CUSTOM;
    d.Av = 1e300;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Av") != NULL);
    printf("  Av = 1e300: %s\n", err);
    d.Av = 1.01e-4;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Av") != NULL);
    d.Av = 4.032e-7;
    d.Aa = 2e-4;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Aa") != NULL);
    d.Aa = 2.119e-7;
    d.Ag = 1e10;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_EINVAL &&
             strstr(err, "Ag") != NULL);
    RT_CHECK(irr == NULL);
    /* the bound itself is accepted */
    d.Ag = WR_IRR_A_MAX;
    d.length = 200.0;
    RT_CHECK(wrIrregularityGenerate(&d, &irr, err, sizeof err) == WR_OK && irr != NULL);
    wrIrregularityDestroy(irr);
}

/* ------------------------------------------------------------------ the file reader */

#define DATA(name) RAILODE_TEST_DATA "/" name

/* The fixture's values (irr_good_m.txt) as written; the mm file holds the same in mm. */
static const double goodM[5][5] = {
    {0.0, 0.001, -0.002, 0.0005, 0.0},      {0.5, 0.0015, -0.0025, 0.001, -0.00025},
    {1.0, 0.002, -0.001, 0.0015, 0.0005},   {1.5, 0.0, 0.0, 0.0, 0.001},
    {2.0, -0.001, 0.0005, -0.0005, 0.0015},
};

static void checkGood(const wrIrregularity *irr) {
    RT_CHECK(wrIrregularitySampleCount(irr) == 5);
    RT_CHECK(!wrIrregularityIsPeriodic(irr));
    RT_CHECK(wrIrregularityStart(irr) == 0.0 && wrIrregularityLength(irr) == 2.0);
    for (int j = 0; j < 5; j++)
        for (int c = 0; c < 5; c++)
            RT_CHECK(wrIrregularitySamples(irr, c)[j] == goodM[j][c]);
    /* the spline passes through its knots: at s = 1.0 the values read back exactly up to
     * round-off of the spline's own arithmetic */
    wrRailIrregularity r;
    RT_CHECK(wrIrregularityEval(irr, 1.0, &r, NULL, 0) == WR_OK);
    RT_NEAR(r.yL, 0.002, 1e-15);
    RT_NEAR(r.zR, 0.0005, 1e-15);
}

static void test_read_good_metres(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    wrStatus st = wrIrregularityLoad(DATA("irr_good_m.txt"), loadDef(), &irr, err, sizeof err);
    RT_CHECK(st == WR_OK);
    if (st != WR_OK) {
        fprintf(stderr, "  %s\n", err);
        return;
    }
    checkGood(irr);
    wrIrregularityDestroy(irr);
}

/* mm values are divided by 1000, one correctly rounded operation: 1.5 mm gives exactly the
 * double of 0.0015 m, so the mm file reads back equal to the metre file. */
static void test_read_good_millimetres(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    wrStatus st = wrIrregularityLoad(DATA("irr_good_mm.txt"), loadDef(), &irr, err, sizeof err);
    RT_CHECK(st == WR_OK);
    if (st != WR_OK) {
        fprintf(stderr, "  %s\n", err);
        return;
    }
    checkGood(irr);
    wrIrregularityDestroy(irr);
    /* the def's unit overrides the header: read the mm file as centimetres (1.0 -> 0.01 m,
     * one division by 100, so exactly the double of 0.01) */
    wrIrregularityLoadDef ld = wrDefaultIrregularityLoadDef();
    ld.unitScale = 0.01;
    irr = NULL;
    RT_CHECK(wrIrregularityLoad(DATA("irr_good_mm.txt"), &ld, &irr, err, sizeof err) == WR_OK);
    if (irr) RT_CHECK(wrIrregularitySamples(irr, 1)[0] == 0.01);
    wrIrregularityDestroy(irr);
    /* read as metres, its 1..2.5 "m" deviations exceed the 0.1 m plausibility bound */
    ld.unitScale = 1.0;
    irr = NULL;
    RT_CHECK(wrIrregularityLoad(DATA("irr_good_mm.txt"), &ld, &irr, err, sizeof err) == WR_EFORMAT);
    RT_CHECK(irr == NULL && strstr(err, ":4: column 2 (yL)") && strstr(err, "# units: mm"));
}

/* Each bad input: its status and a message with the file name and, where there is one,
 * the line. */
static void expectLoadError(const char *path, wrStatus want, const char *fragment) {
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    wrStatus st = wrIrregularityLoad(path, loadDef(), &irr, err, sizeof err);
    printf("  %s -> %s: %s\n", strrchr(path, '/') + 1, wrStatusName(st), err);
    RT_CHECK(st == want);
    RT_CHECK(irr == NULL);
    RT_CHECK(strstr(err, path) != NULL);
    RT_CHECK(strstr(err, fragment) != NULL);
}

static void test_read_missing_file(void) {
    expectLoadError(DATA("no_such_irregularity.txt"), WR_EIO, "cannot open");
}
static void test_read_empty_file(void) {
    expectLoadError(DATA("irr_bad_empty.txt"), WR_EFORMAT, "no data lines");
}
static void test_read_non_monotonic(void) {
    expectLoadError(DATA("irr_bad_nonmonotonic.txt"), WR_EFORMAT,
                    ":5: distance 1 m is not greater");
}
static void test_read_nan(void) {
    expectLoadError(DATA("irr_bad_nan.txt"), WR_EFORMAT, ":4: column 3 (zL)");
}
static void test_read_wrong_columns(void) {
    expectLoadError(DATA("irr_bad_columns.txt"), WR_EFORMAT, ":4: 4 columns, expected 5");
}
static void test_read_not_a_number(void) {
    expectLoadError(DATA("irr_bad_text.txt"), WR_EFORMAT,
                    ":3: column 3 (zL): 'zero' is not a number");
}

/* Deviations beyond WR_IRR_MAX_DEVIATION = 0.1 m (wr_track.h) are rejected with the line,
 * the column and the hint to declare millimetres. */
static void test_read_huge_value(void) {
    expectLoadError(DATA("irr_bad_huge.txt"), WR_EFORMAT, ":4: column 2 (yL): deviation 1e+308 m");
    expectLoadError(DATA("irr_bad_huge.txt"), WR_EFORMAT, "# units: mm");
}
static void test_read_mm_without_units(void) {
    expectLoadError(DATA("irr_bad_mm_no_units.txt"), WR_EFORMAT,
                    ":3: column 2 (yL): deviation 1 m exceeds the plausible 0.1 m");
    expectLoadError(DATA("irr_bad_mm_no_units.txt"), WR_EFORMAT, "add a line '# units: mm'");
}

/* Eval checks its outputs: caller samples of +-1e308 (finite, accepted by
 * wrIrregularityFromSamples, which takes SI values as given) overflow the spline, and
 * Eval must say WR_ENAN instead of returning NaN. */
static void test_eval_not_finite(void) {
    char err[WR_ERR_MAX] = "";
    const double s[4] = {0.0, 1.0, 2.0, 3.0}, y[4] = {0.0, 1e308, -1e308, 0.0};
    const double z[4] = {0.0, 0.0, 0.0, 0.0};
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityFromSamples(4, s, y, z, z, z, 0, &irr, err, sizeof err) == WR_OK);
    if (!irr) return;
    wrRailIrregularity r;
    wrStatus st = wrIrregularityEval(irr, 1.5, &r, err, sizeof err);
    printf("  samples +-1e308, s = 1.5 m -> %s: %s\n", wrStatusName(st), err);
    RT_CHECK(st == WR_ENAN && strstr(err, "not finite") != NULL);
    wrIrregularityDestroy(irr);
}

static void test_read_unknown_units(void) {
    expectLoadError(
        DATA("irr_bad_units.txt"), WR_EFORMAT,
        ":2: unknown length unit 'inch' in the units line, expected mm, cm, dm, m or in");
}

/* The units line accepts the profile reader's units (mm, cm, dm, m, in; wr_profile.h) in
 * both spellings "units:" and "units =": a file whose deviations are 1, 2, 3, 4 of the unit
 * reads back as that many metres per unit (to 1e-15 m: one rounding of a value below 0.2 m,
 * far below the factor 2.54 between the nearest two units). */
static void test_read_units(void) {
    static const struct {
        const char *line;
        double metres;
    } unit[] = {{"# units: mm", 1e-3}, {"# units: cm", 1e-2}, {"# units = dm", 0.1},
                {"# units: m", 1.0},   {"#units=in", 0.0254}, {"## units : in  (inch)", 0.0254}};
    char dir[] = "/tmp/railode_irr_XXXXXX", path[64], err[WR_ERR_MAX] = "";
    RT_CHECK(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/units.txt", dir);
    for (size_t k = 0; k < sizeof unit / sizeof unit[0]; k++) {
        double v = unit[k].metres > 0.02 ? 0.01 : 1.0; /* 4 v below the 0.1 m plausibility bound */
        FILE *f = fopen(path, "w");
        RT_CHECK(f != NULL);
        if (!f) break;
        fprintf(f, "%s\n", unit[k].line);
        for (int j = 0; j < 3; j++)
            fprintf(f, "%d %g %g %g %g\n", j, v, 2 * v, 3 * v, 4 * v);
        fclose(f);
        wrIrregularity *irr = NULL;
        wrStatus st = wrIrregularityLoad(path, loadDef(), &irr, err, sizeof err);
        if (st != WR_OK) fprintf(stderr, "  '%s': %s\n", unit[k].line, err);
        RT_CHECK(st == WR_OK && irr != NULL);
        if (!irr) continue;
        for (int c = 1; c < 5; c++)
            RT_NEAR(wrIrregularitySamples(irr, c)[1], c * v * unit[k].metres, 1e-15);
        RT_CHECK(wrIrregularitySamples(irr, 0)[2] == 2.0); /* the distance stays in metres */
        wrIrregularityDestroy(irr);
    }
    remove(path);
    rmdir(dir);
}

/* A file without a single byte (a zero-byte file, /dev/null) is "empty file", not a
 * message about line 0 or about comments. */
static void test_read_zero_bytes(void) {
    expectLoadError("/dev/null", WR_EFORMAT, ": empty file, expected lines 's yL zL yR zR'");
    char dir[] = "/tmp/railode_irr_XXXXXX", path[64];
    RT_CHECK(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/zero.txt", dir);
    FILE *f = fopen(path, "w");
    RT_CHECK(f != NULL);
    if (f) fclose(f);
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityLoad(path, loadDef(), &irr, err, sizeof err) == WR_EFORMAT && !irr);
    RT_CHECK(strstr(err, path) == err && strstr(err, "zero.txt: empty file, expected lines"));
    printf("  zero bytes -> %s\n", err + strlen(dir) + 1); /* without the random folder */
    remove(path);
    rmdir(dir);
}

/* A measured record is not periodic: evaluating past its end is an error, not a guess. */
/* A directory is named as one (not "read error"); binary data is "not an irregularity
 * file" naming the line of the first binary byte (not a line-length complaint). */
static void test_read_directory_and_binary(void) {
    expectLoadError(DATA("bad"), WR_EIO, "is a directory");
    char dir[] = "/tmp/railode_irr_XXXXXX", path[64], err[WR_ERR_MAX] = "";
    RT_CHECK(mkdtemp(dir) != NULL);
    snprintf(path, sizeof path, "%s/binary.txt", dir);
    FILE *f = fopen(path, "wb");
    RT_CHECK(f != NULL);
    if (!f) return;
    fputs("# s yL zL yR zR\n0 0 0 0 0\n", f);
    for (int i = 0; i < 5000; i++)
        fputc((i * 37) & 0xff, f);
    fclose(f);
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityLoad(path, loadDef(), &irr, err, sizeof err) == WR_EFORMAT && !irr);
    RT_CHECK(strstr(err, "binary.txt:3:") != NULL && strstr(err, "not an irregularity file"));
    printf("  binary -> %s\n", err + strlen(dir) + 1);
    remove(path);
    rmdir(dir);
}

static void test_eval_outside_record(void) {
    char err[WR_ERR_MAX] = "";
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityLoad(DATA("irr_good_m.txt"), loadDef(), &irr, err, sizeof err) == WR_OK);
    if (!irr) return;
    wrRailIrregularity r;
    RT_CHECK(wrIrregularityEval(irr, 2.5, &r, err, sizeof err) == WR_EINVAL);
    RT_CHECK(strstr(err, "outside") != NULL);
    RT_CHECK(wrIrregularityEval(irr, NAN, &r, err, sizeof err) == WR_EINVAL);
    wrIrregularityDestroy(irr);
}

/* A periodic record repeats: knots read back at every period, including the seam s = last
 * knot (where s0 + fmod rounding could step outside the spline's range) and negative s.
 * The record starts at 0.1 m with a period of 0.6 m, values not exact in binary. */
static void test_periodic_wrap(void) {
    char err[WR_ERR_MAX] = "";
    double s[7], y[7], z[7];
    for (int j = 0; j < 7; j++) {
        s[j] = 0.1 + 0.1 * j;
        y[j] = j == 6 ? 0.0 : 1e-3 * sin(2.0 * M_PI * j / 6.0);
        z[j] = j == 6 ? 2e-3 : 2e-3 * cos(2.0 * M_PI * j / 6.0);
    }
    wrIrregularity *irr = NULL;
    RT_CHECK(wrIrregularityFromSamples(7, s, y, z, y, z, 1, &irr, err, sizeof err) == WR_OK);
    if (!irr) {
        fprintf(stderr, "  %s\n", err);
        return;
    }
    RT_CHECK(wrIrregularityIsPeriodic(irr));
    const double at[6] = {0.7, s[6], 1.3, -0.5, 0.1 + 6.0 * 0.6, 0.1 - 1000.0 * 0.6};
    for (int i = 0; i < 6; i++) {
        wrRailIrregularity r;
        RT_CHECK(wrIrregularityEval(irr, at[i], &r, err, sizeof err) == WR_OK);
        /* every one of these is a copy of the first knot, up to the wrap's round-off
         * (1e3 periods: |s| ~ 600 m, ulp 1e-13 m times slope 1e-2) */
        RT_NEAR(r.yL, 0.0, 1e-12);
        RT_NEAR(r.zL, 2e-3, 1e-12);
    }
    /* the last knot of a periodic record must equal its first */
    z[6] = 2.1e-3;
    wrIrregularity *bad = NULL;
    RT_CHECK(wrIrregularityFromSamples(7, s, y, z, y, z, 1, &bad, err, sizeof err) == WR_EINVAL &&
             !bad);
    wrIrregularityDestroy(irr);
}

int main(int argc, char **argv) {
    RT_RUN(test_periodic_wrap);
    RT_RUN(test_psd_formula);
    RT_RUN(test_psd_german_low_10km);
    RT_RUN(test_psd_german_high_10km);
    RT_RUN(test_variance_of_channels);
    RT_RUN(test_seed_repeatable);
    RT_RUN(test_rng_test_vector);
    RT_RUN(test_single_harmonic_exact);
    RT_RUN(test_channels_independent);
    RT_RUN(test_generate_bad_def);
    RT_RUN(test_read_good_metres);
    RT_RUN(test_read_good_millimetres);
    RT_RUN(test_read_missing_file);
    RT_RUN(test_read_empty_file);
    RT_RUN(test_read_non_monotonic);
    RT_RUN(test_read_nan);
    RT_RUN(test_read_wrong_columns);
    RT_RUN(test_read_not_a_number);
    RT_RUN(test_read_unknown_units);
    RT_RUN(test_read_units);
    RT_RUN(test_read_zero_bytes);
    RT_RUN(test_read_huge_value);
    RT_RUN(test_read_mm_without_units);
    RT_RUN(test_eval_not_finite);
    RT_RUN(test_eval_outside_record);
    RT_RUN(test_read_directory_and_binary);
    return rtFinish();
}
