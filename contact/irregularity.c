/* irregularity.c - track irregularity: PSD synthesis, the measured-file reader, and the
 * spline interpolation of per-rail deviations.
 *
 * Spectra (German high-speed, "low" and "high" irregularity), Omega in rad/m:
 *   S_v(W) = A_v Wc^2 / ((W^2 + Wr^2)(W^2 + Wc^2))                        level      [m^2/(rad/m)]
 *   S_a(W) = A_a Wc^2 / ((W^2 + Wr^2)(W^2 + Wc^2))                        alignment  [m^2/(rad/m)]
 *   S_c(W) = (A_v/b^2) Wc^2 W^2 / ((W^2 + Wr^2)(W^2 + Wc^2)(W^2 + Ws^2))  cross-level [1/(rad/m)]
 *   S_g(W) = A_g Wc^2 W^2 / ((W^2 + Wr^2)(W^2 + Wc^2)(W^2 + Ws^2))        gauge      [m^2/(rad/m)]
 * Wc = 0.8246, Wr = 0.0206, Ws = 0.4380 rad/m; low: A_v = 4.032e-7, A_a = 2.119e-7,
 * A_g = 0.532e-7 m rad; high: A_v = 1.080e-6, A_a = 6.125e-7, A_g = 1.032e-7 m rad;
 * b = 0.75 m, half the lateral distance of the rails.
 *
 * Source check (done 2026-12-13 with the project's search tool, docs and pages corpora):
 * the functional form - cut-offs Wc, Wr, Ws, cross-level as an angle PSD in 1/(rad/m) with
 * b "one half of right and left rail center distance" - is confirmed by a published
 * paper's summary (scite.ai report "Experimental and numerical study on ...", eqs. 19-23).
 * No stored page gave the numeric constants.  S_v/S_a constants and Wc, Wr agree with
 * wheel_rail.md (itself "recalled from the literature"); Ws and the gauge constants A_g
 * are the values tabulated for the same spectra in the railway literature (e.g. Zhai,
 * Vehicle-Track Coupled Dynamics, Springer 2020; Lei, High-Speed Railway Track Dynamics,
 * Springer 2017, ch. 5 "Track Irregularity Power Spectrum and Numerical Simulation", whose
 * existence and subject the search confirmed, not its numbers), quoted from memory and NOT
 * verified here.  Check them against the original (ORE/ERRI) definition before relying on
 * them quantitatively; CUSTOM takes corrected values without a code change.
 *
 * Synthesis: sum of harmonics on the record's own Fourier grid (wr_track.h), evaluated
 * exactly with GSL's mixed-radix inverse real FFT.  The random phases come from
 * splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
 * OOPSLA 2014): pure 64-bit integer arithmetic, hence bit-identical on every machine;
 * the track itself is bit-identical for the same libm and GSL (cos/sin and FFT twiddles). */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_spline.h>

#include "wr_internal.h"
#include "wr_track.h"

#define WR_IRREGULARITY_DEF_MAGIC 0x49525231      /* "IRR1" */
#define WR_IRREGULARITY_LOAD_DEF_MAGIC 0x4952524c /* "IRRL" */
#define IRR_MAX_SAMPLES 200000000 /* 20 000 km at 0.1 m: beyond this the def is a mistake */
#define IRR_LINE_MAX 4096

struct wrIrregularity {
    int n;                 /* samples */
    int periodic;          /* 1: the record repeats with period len */
    double s0, len;        /* first distance and record length [m] */
    double *col[5];        /* s, yL, zL, yR, zR (one block, col[0] owns it) */
    gsl_spline *spline[4]; /* yL, zL, yR, zR over s */
};

/* ---------------------------------------------------------------- random numbers */

static uint64_t splitmix64(uint64_t *state) {
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint64_t wr_irregularity_random(uint64_t *state) { return state ? splitmix64(state) : 0; }

/* Uniform in [0, 1) with 53 random bits. */
static double uniform01(uint64_t *state) {
    return (double)(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---------------------------------------------------------------- spectra */

typedef struct spectrumConst {
    double Av, Aa, Ag, wc, wr, ws;
} spectrumConst;

static spectrumConst spectrumOf(const wrIrregularityDef *def) {
    spectrumConst c = {def->Av, def->Aa, def->Ag, def->omegaC, def->omegaR, def->omegaS};
    if (def->spectrum == WR_SPECTRUM_GERMAN_LOW) {
        c = (spectrumConst){4.032e-7, 2.119e-7, 0.532e-7, 0.8246, 0.0206, 0.4380};
    } else if (def->spectrum == WR_SPECTRUM_GERMAN_HIGH) {
        c = (spectrumConst){1.080e-6, 6.125e-7, 1.032e-7, 0.8246, 0.0206, 0.4380};
    }
    return c;
}

static double psdOf(const spectrumConst *c, double b, wrIrrChannel ch, double w) {
    double w2 = w * w;
    double base = c->wc * c->wc / ((w2 + c->wr * c->wr) * (w2 + c->wc * c->wc));
    double high = w2 / (w2 + c->ws * c->ws); /* the extra factor of cross-level and gauge */
    switch (ch) {
    case WR_IRR_LEVEL:
        return c->Av * base;
    case WR_IRR_ALIGNMENT:
        return c->Aa * base;
    case WR_IRR_CROSSLEVEL:
        return c->Av / (b * b) * base * high;
    case WR_IRR_GAUGE:
        return c->Ag * base * high;
    default:
        return 0.0;
    }
}

double wrIrregularityPsd(const wrIrregularityDef *def, wrIrrChannel channel, double omega) {
    /* a programmer error, not a spectrum: NaN, never a plausible number (wr_track.h) */
    if (!def || def->cookie != WR_IRREGULARITY_DEF_MAGIC || (int)channel < 0 ||
        (int)channel >= (int)WR_IRR_CHANNELS || (int)def->spectrum < (int)WR_SPECTRUM_GERMAN_LOW ||
        (int)def->spectrum > (int)WR_SPECTRUM_CUSTOM)
        return NAN;
    spectrumConst c = spectrumOf(def);
    return psdOf(&c, def->halfRailDistance, channel, fabs(omega));
}

wrIrregularityDef wrDefaultIrregularityDef(void) {
    wrIrregularityDef d;
    memset(&d, 0, sizeof d);
    d.spectrum = WR_SPECTRUM_GERMAN_LOW;
    d.Av = 4.032e-7; /* German low irregularity, see the file header */
    d.Aa = 2.119e-7;
    d.Ag = 0.532e-7;
    d.omegaC = 0.8246;
    d.omegaR = 0.0206;
    d.omegaS = 0.4380;
    d.halfRailDistance = 0.75; /* b of the spectra's definition, standard gauge */
    for (int i = 0; i < WR_IRR_CHANNELS; i++)
        d.channels[i] = 1;
    d.lambdaMin = 1.0; /* wheel_rail.md: about 1-120 m for vehicle dynamics */
    d.lambdaMax = 120.0;
    d.length = 1000.0; /* modelling choice: longer than any run of the demos' scenarios */
    d.dx = 0.1;        /* lambdaMin/10: spline amplitude error < 0.2 % at 1 m */
    d.seed = 1;
    d.cookie = WR_IRREGULARITY_DEF_MAGIC;
    return d;
}

wrIrregularityLoadDef wrDefaultIrregularityLoadDef(void) {
    wrIrregularityLoadDef d;
    d.unitScale = 0.0;
    d.cookie = WR_IRREGULARITY_LOAD_DEF_MAGIC;
    return d;
}

/* ---------------------------------------------------------------- the object */

void wrIrregularityDestroy(wrIrregularity *irr) {
    if (!irr) return;
    for (int i = 0; i < 4; i++)
        if (irr->spline[i]) gsl_spline_free(irr->spline[i]);
    free(irr->col[0]);
    free(irr);
}

/* Allocates an object of n samples with uninitialised columns. */
static wrIrregularity *irrAlloc(int n) {
    wrIrregularity *irr = calloc(1, sizeof *irr);
    if (!irr) return NULL;
    double *block = malloc(sizeof(double) * 5 * (size_t)n);
    if (!block) {
        free(irr);
        return NULL;
    }
    irr->n = n;
    for (int i = 0; i < 5; i++)
        irr->col[i] = block + (size_t)i * (size_t)n;
    return irr;
}

/* Builds the splines once the columns are filled and checked (GSL would abort on bad x). */
static wrStatus irrFinish(wrIrregularity *irr, int periodic, char *err, size_t errSize) {
    const gsl_interp_type *type = periodic ? gsl_interp_cspline_periodic : gsl_interp_cspline;
    irr->periodic = periodic;
    irr->s0 = irr->col[0][0];
    irr->len = irr->col[0][irr->n - 1] - irr->s0;
    for (int i = 0; i < 4; i++) {
        irr->spline[i] = gsl_spline_alloc(type, (size_t)irr->n);
        if (!irr->spline[i]) {
            wr_set_error(err, errSize, "irregularity: cannot allocate a spline of %d points",
                         irr->n);
            return WR_ENOMEM;
        }
        if (gsl_spline_init(irr->spline[i], irr->col[0], irr->col[i + 1], (size_t)irr->n)) {
            wr_set_error(err, errSize, "irregularity: the spline of %d points cannot be built",
                         irr->n);
            return WR_EINVAL;
        }
    }
    return WR_OK;
}

int wrIrregularitySampleCount(const wrIrregularity *irr) { return irr ? irr->n : 0; }
double wrIrregularityStart(const wrIrregularity *irr) { return irr ? irr->s0 : 0.0; }
double wrIrregularityLength(const wrIrregularity *irr) { return irr ? irr->len : 0.0; }
int wrIrregularityIsPeriodic(const wrIrregularity *irr) { return irr ? irr->periodic : 0; }

const double *wrIrregularitySamples(const wrIrregularity *irr, int column) {
    if (!irr || column < 0 || column > 4) return NULL;
    return irr->col[column];
}

/* The four spline columns' values (yL, zL, yR, zR) into one row of wrRailIrregularity. */
static void setRail(const double v[4], double *yL, double *zL, double *yR, double *zR) {
    *yL = v[0];
    *zL = v[1];
    *yR = v[2];
    *zR = v[3];
}

wrStatus wrIrregularityEval(const wrIrregularity *irr, double s, wrRailIrregularity *out, char *err,
                            size_t errSize) {
    if (!irr || !out) {
        wr_set_error(err, errSize, "wrIrregularityEval: irr and out must not be NULL");
        return WR_EINVAL;
    }
    if (!isfinite(s)) {
        wr_set_error(err, errSize, "wrIrregularityEval: distance s = %g is not finite", s);
        return WR_EINVAL;
    }
    double x = s, xEnd = irr->col[0][irr->n - 1];
    if (irr->periodic) {
        double t = fmod(s - irr->s0, irr->len);
        if (t < 0.0) t += irr->len;
        /* s0 + t may round past the last knot; GSL aborts outside its range, so clamp */
        x = fmin(irr->s0 + t, xEnd);
    } else if (s < irr->s0 || s > xEnd) {
        wr_set_error(err, errSize,
                     "wrIrregularityEval: s = %.6g m is outside the irregularity record "
                     "[%.6g, %.6g] m",
                     s, irr->s0, xEnd);
        return WR_EINVAL;
    }
    /* an accelerator of this call only (no shared state: safe from several threads): the
     * four channels' splines share their knots (col[0]), so the first of the 12 evaluations
     * bisects for the interval and the other 11 find it in the cache; the interval, and so
     * every result, is the one GSL's bisection without an accelerator gives */
    gsl_interp_accel acc = {0, 0, 0};
    double v[4], d[4], d2[4];
    for (int i = 0; i < 4; i++) {
        if (gsl_spline_eval_e(irr->spline[i], x, &acc, &v[i]) ||
            gsl_spline_eval_deriv_e(irr->spline[i], x, &acc, &d[i]) ||
            gsl_spline_eval_deriv2_e(irr->spline[i], x, &acc, &d2[i])) {
            wr_set_error(err, errSize,
                         "wrIrregularityEval: s = %.6g m is outside the spline's range", s);
            return WR_EINVAL;
        }
    }
    setRail(v, &out->yL, &out->zL, &out->yR, &out->zR);
    setRail(d, &out->dyL, &out->dzL, &out->dyR, &out->dzR);
    setRail(d2, &out->d2yL, &out->d2zL, &out->d2yR, &out->d2zR);
    for (int i = 0; i < 4; i++) {
        if (!(isfinite(v[i]) && isfinite(d[i]) && isfinite(d2[i]))) {
            wr_set_error(err, errSize,
                         "wrIrregularityEval: interpolated value not finite at s = %.6g m "
                         "(channel %d: %g, slope %g, curvature %g)",
                         s, i, v[i], d[i], d2[i]);
            return WR_ENAN;
        }
    }
    return WR_OK;
}

/* Checks caller or file columns: s strictly increasing, all finite.  `where` prefixes the
 * message (a file name or the function). */
static wrStatus checkColumns(const wrIrregularity *irr, const char *where, char *err,
                             size_t errSize) {
    const char *name[5] = {"s", "yL", "zL", "yR", "zR"};
    for (int j = 0; j < irr->n; j++) {
        for (int c = 0; c < 5; c++) {
            if (!isfinite(irr->col[c][j])) {
                wr_set_error(err, errSize, "%s: sample %d: %s = %g is not a finite number", where,
                             j, name[c], irr->col[c][j]);
                return WR_EINVAL;
            }
        }
        if (j > 0 && !(irr->col[0][j] > irr->col[0][j - 1])) {
            wr_set_error(err, errSize,
                         "%s: sample %d: s = %.9g is not greater than the previous %.9g "
                         "(distance must increase strictly)",
                         where, j, irr->col[0][j], irr->col[0][j - 1]);
            return WR_EINVAL;
        }
    }
    return WR_OK;
}

wrStatus wrIrregularityFromSamples(int n, const double *s, const double *yL, const double *zL,
                                   const double *yR, const double *zR, int periodic,
                                   wrIrregularity **out, char *err, size_t errSize) {
    if (!out || !s || !yL || !zL || !yR || !zR) {
        wr_set_error(err, errSize, "wrIrregularityFromSamples: NULL array or output");
        return WR_EINVAL;
    }
    *out = NULL;
    if (!wr_check_int("wrIrregularityFromSamples: n (samples)", n, 3, INT_MAX, err, errSize))
        return WR_EINVAL;
    wrIrregularity *irr = irrAlloc(n);
    if (!irr) {
        wr_set_error(err, errSize, "wrIrregularityFromSamples: out of memory for %d samples", n);
        return WR_ENOMEM;
    }
    const double *src[5] = {s, yL, zL, yR, zR};
    for (int c = 0; c < 5; c++)
        memcpy(irr->col[c], src[c], sizeof(double) * (size_t)n);
    wrStatus st = checkColumns(irr, "wrIrregularityFromSamples", err, errSize);
    if (st == WR_OK && periodic) {
        for (int c = 1; c < 5; c++) {
            if (irr->col[c][n - 1] != irr->col[c][0]) {
                wr_set_error(err, errSize,
                             "wrIrregularityFromSamples: periodic record, but column %d's last "
                             "sample %g differs from its first %g",
                             c, irr->col[c][n - 1], irr->col[c][0]);
                st = WR_EINVAL;
                break;
            }
        }
    }
    if (st == WR_OK) st = irrFinish(irr, periodic ? 1 : 0, err, errSize);
    if (st != WR_OK) {
        wrIrregularityDestroy(irr);
        return st;
    }
    *out = irr;
    return WR_OK;
}

/* ---------------------------------------------------------------- synthesis */

/* The smallest integer >= n whose prime factors are 2, 3, 5 (GSL's FFT is then fast). */
static long smooth235(long n) {
    for (long m = n < 1 ? 1 : n;; m++) {
        long r = m;
        while (r % 2 == 0)
            r /= 2;
        while (r % 3 == 0)
            r /= 3;
        while (r % 5 == 0)
            r /= 5;
        if (r == 1) return m;
    }
}

static wrStatus checkDef(const wrIrregularityDef *d, char *err, size_t errSize) {
    if (!wr_check_cookie(d ? &d->cookie : NULL, WR_IRREGULARITY_DEF_MAGIC, "wrIrregularityDef",
                         "wrDefaultIrregularityDef", err, errSize))
        return WR_EINVAL;
    if (d->spectrum < WR_SPECTRUM_GERMAN_LOW || d->spectrum > WR_SPECTRUM_CUSTOM) {
        wr_set_error(err, errSize, "wrIrregularityDef.spectrum = %d is not a wrSpectrum",
                     (int)d->spectrum);
        return WR_EINVAL;
    }
    if (!wr_check_range("wrIrregularityDef.dx", d->dx, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrIrregularityDef.length", d->length, 0.0, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrIrregularityDef.lambdaMin (2 dx: Nyquist)", d->lambdaMin, 2.0 * d->dx,
                        WR_CLOSED, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrIrregularityDef.length/dx (samples)", d->length / d->dx, 0.0, WR_OPEN,
                        (double)IRR_MAX_SAMPLES, WR_OPEN, err, errSize) ||
        !wr_check_range("wrIrregularityDef.lambdaMax", d->lambdaMax, d->lambdaMin, WR_OPEN,
                        d->length, WR_CLOSED, err, errSize) ||
        !wr_check_range("wrIrregularityDef.halfRailDistance", d->halfRailDistance, 0.5, WR_CLOSED,
                        1.0, WR_CLOSED, err, errSize))
        return WR_EINVAL;
    if (d->spectrum == WR_SPECTRUM_CUSTOM) {
        /* upper bound WR_IRR_A_MAX: see wr_track.h */
        if (!wr_check_range("wrIrregularityDef.Av", d->Av, 0.0, WR_CLOSED, WR_IRR_A_MAX, WR_CLOSED,
                            err, errSize) ||
            !wr_check_range("wrIrregularityDef.Aa", d->Aa, 0.0, WR_CLOSED, WR_IRR_A_MAX, WR_CLOSED,
                            err, errSize) ||
            !wr_check_range("wrIrregularityDef.Ag", d->Ag, 0.0, WR_CLOSED, WR_IRR_A_MAX, WR_CLOSED,
                            err, errSize) ||
            !wr_check_range("wrIrregularityDef.omegaC", d->omegaC, 0.0, WR_OPEN, INFINITY, WR_OPEN,
                            err, errSize) ||
            !wr_check_range("wrIrregularityDef.omegaR", d->omegaR, 0.0, WR_OPEN, INFINITY, WR_OPEN,
                            err, errSize) ||
            !wr_check_range("wrIrregularityDef.omegaS", d->omegaS, 0.0, WR_OPEN, INFINITY, WR_OPEN,
                            err, errSize))
            return WR_EINVAL;
    }
    return WR_OK;
}

/* One channel: c_j = sum_k A_k cos(2 pi k j / N + phi_k) via the halfcomplex backward FFT
 * x_j = z_0 + 2 sum_k [Re z_k cos(2 pi jk/N) - Im z_k sin(2 pi jk/N)], so
 * Re z_k = A_k cos(phi_k)/2, Im z_k = A_k sin(phi_k)/2. */
static void synthChannel(const spectrumConst *c, double b, wrIrrChannel ch, long N, double L,
                         long kmin, long kmax, uint64_t seed, double *data,
                         const gsl_fft_halfcomplex_wavetable *wt, gsl_fft_real_workspace *ws) {
    /* an own stream per channel, so switching one channel off leaves the others unchanged */
    uint64_t state = seed ^ (0xD1B54A32D192ED03ull * (uint64_t)(ch + 1));
    double dW = 2.0 * M_PI / L;
    memset(data, 0, sizeof(double) * (size_t)N);
    for (long k = kmin; k <= kmax; k++) {
        double phi = 2.0 * M_PI * uniform01(&state);
        double amp = sqrt(2.0 * psdOf(c, b, ch, (double)k * dW) * dW);
        data[2 * k - 1] = 0.5 * amp * cos(phi);
        data[2 * k] = 0.5 * amp * sin(phi);
    }
    gsl_fft_halfcomplex_backward(data, 1, (size_t)N, wt, ws);
}

wrStatus wrIrregularityGenerate(const wrIrregularityDef *def, wrIrregularity **out, char *err,
                                size_t errSize) {
    if (!out) {
        wr_set_error(err, errSize, "wrIrregularityGenerate: out is NULL");
        return WR_EINVAL;
    }
    *out = NULL;
    wrStatus st = checkDef(def, err, errSize);
    if (st != WR_OK) return st;

    long N = smooth235((long)ceil(def->length / def->dx - 1e-9));
    if (N < 4) N = 4;
    double L = (double)N * def->dx;
    /* harmonics with lambdaMin <= L/k <= lambdaMax, below Nyquist (k < N/2) */
    long kmin = (long)ceil(L / def->lambdaMax - 1e-9);
    long kmax = (long)floor(L / def->lambdaMin + 1e-9);
    if (kmin < 1) kmin = 1;
    if (2 * kmax >= N) kmax = (N - 1) / 2;
    if (kmin > kmax) {
        wr_set_error(err, errSize,
                     "wrIrregularityGenerate: no harmonic of the %g m record lies in the band "
                     "%g..%g m: lengthen the track or widen the band",
                     L, def->lambdaMin, def->lambdaMax);
        return WR_EINVAL;
    }

    wrIrregularity *irr = irrAlloc((int)N + 1);
    double *ch[WR_IRR_CHANNELS] = {NULL};
    gsl_fft_halfcomplex_wavetable *wt = gsl_fft_halfcomplex_wavetable_alloc((size_t)N);
    gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc((size_t)N);
    int ok = irr && wt && ws;
    for (int c = 0; ok && c < WR_IRR_CHANNELS; c++) {
        ch[c] = calloc((size_t)N, sizeof(double));
        ok = ch[c] != NULL;
    }
    if (!ok) {
        wr_set_error(err, errSize, "wrIrregularityGenerate: out of memory for %ld samples", N);
        st = WR_ENOMEM;
        goto done;
    }

    spectrumConst sc = spectrumOf(def);
    double b = def->halfRailDistance;
    for (int c = 0; c < WR_IRR_CHANNELS; c++)
        if (def->channels[c])
            synthChannel(&sc, b, (wrIrrChannel)c, N, L, kmin, kmax, def->seed, ch[c], wt, ws);

    /* per-rail signals from the four channels (wr_track.h, wrIrrChannel) */
    for (long j = 0; j <= N; j++) {
        long i = j == N ? 0 : j; /* the closing sample repeats the first: periodic spline */
        double zv = ch[WR_IRR_LEVEL][i], th = ch[WR_IRR_CROSSLEVEL][i];
        double ya = ch[WR_IRR_ALIGNMENT][i], g = ch[WR_IRR_GAUGE][i];
        irr->col[0][j] = (double)j * def->dx;
        irr->col[1][j] = ya + 0.5 * g;
        irr->col[2][j] = zv + b * th;
        irr->col[3][j] = ya - 0.5 * g;
        irr->col[4][j] = zv - b * th;
    }
    st = irrFinish(irr, 1, err, errSize);

done:
    for (int c = 0; c < WR_IRR_CHANNELS; c++)
        free(ch[c]);
    if (wt) gsl_fft_halfcomplex_wavetable_free(wt);
    if (ws) gsl_fft_real_workspace_free(ws);
    if (st != WR_OK) {
        wrIrregularityDestroy(irr);
        return st;
    }
    *out = irr;
    return WR_OK;
}

/* ---------------------------------------------------------------- file reader */

static int isSep(int ch) {
    return ch == ' ' || ch == '\t' || ch == ',' || ch == ';' || ch == '\r' || ch == '\n';
}

/* Rows of the file: the five columns, then the row's line number (for messages). */
#define ROW_W 6

typedef struct growBuf {
    double *v;
    size_t n, cap;
} growBuf;

static int growPush(growBuf *g, const double row[ROW_W]) {
    if (g->n + ROW_W > g->cap) {
        size_t cap = g->cap ? 2 * g->cap : ROW_W * 256;
        double *v = realloc(g->v, cap * sizeof(double));
        if (!v) return 0;
        g->v = v;
        g->cap = cap;
    }
    memcpy(g->v + g->n, row, ROW_W * sizeof(double));
    g->n += ROW_W;
    return 1;
}

wrStatus wrIrregularityLoad(const char *path, const wrIrregularityLoadDef *def,
                            wrIrregularity **out, char *err, size_t errSize) {
    if (!path || !out) {
        wr_set_error(err, errSize, "wrIrregularityLoad: path and out must not be NULL");
        return WR_EINVAL;
    }
    *out = NULL;
    if (!wr_check_cookie(def ? &def->cookie : NULL, WR_IRREGULARITY_LOAD_DEF_MAGIC,
                         "wrIrregularityLoadDef", "wrDefaultIrregularityLoadDef", err, errSize) ||
        !wr_check_range("wrIrregularityLoadDef.unitScale (0: from the file)", def->unitScale, 0.0,
                        WR_CLOSED, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    FILE *f;
    wrStatus st = wr_open_text(path, "an irregularity file", "lines 's yL zL yR zR' (wr_track.h)",
                               &f, err, errSize);
    if (st != WR_OK) return st;
    static const char *colName[5] = {"s", "yL", "zL", "yR", "zR"};
    char line[IRR_LINE_MAX];
    growBuf g = {NULL, 0, 0};
    double fileScale = 0.0;
    int lineNo = 0, prevLine = 0;
    while (fgets(line, sizeof line, f)) {
        lineNo++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n' && !feof(f)) {
            wr_set_error(err, errSize, "%s:%d: line longer than %d characters", path, lineNo,
                         IRR_LINE_MAX - 2);
            st = WR_EFORMAT;
            break;
        }
        const char *p = line;
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
            p++;
        if (*p == '\0') continue;
        if (*p == '#') {
            double perMetre = 0.0;
            int h = wr_units_comment(p, path, lineNo, &perMetre, err, errSize);
            if (h < 0) {
                st = WR_EFORMAT;
                break;
            }
            if (h > 0) {
                double sc = 1.0 / perMetre; /* metres per file unit */
                if (fileScale != 0.0 && fileScale != sc) {
                    wr_set_error(err, errSize, "%s:%d: a second units header contradicts the first",
                                 path, lineNo);
                    st = WR_EFORMAT;
                    break;
                }
                fileScale = sc;
            }
            continue;
        }
        /* split into tokens; count them before parsing so the column count is reported */
        const char *tok[8];
        int ntok = 0;
        for (const char *q = p; *q;) {
            while (*q && isSep((unsigned char)*q))
                q++;
            if (!*q) break;
            if (ntok < 8) tok[ntok] = q;
            ntok++;
            while (*q && !isSep((unsigned char)*q))
                q++;
        }
        if (ntok != 5) {
            wr_set_error(err, errSize, "%s:%d: %d columns, expected 5 (s yL zL yR zR)", path,
                         lineNo, ntok);
            st = WR_EFORMAT;
            break;
        }
        double row[ROW_W];
        row[5] = (double)lineNo;
        for (int c = 0; c < 5 && st == WR_OK; c++) {
            char *end = NULL;
            row[c] = strtod(tok[c], &end);
            if (end == tok[c] || (*end && !isSep((unsigned char)*end))) {
                int w = 0;
                while (tok[c][w] && !isSep((unsigned char)tok[c][w]) && w < 24)
                    w++;
                wr_set_error(err, errSize, "%s:%d: column %d (%s): '%.*s' is not a number", path,
                             lineNo, c + 1, colName[c], w, tok[c]);
                st = WR_EFORMAT;
            } else if (!isfinite(row[c])) {
                wr_set_error(err, errSize, "%s:%d: column %d (%s): %g is not a finite number", path,
                             lineNo, c + 1, colName[c], row[c]);
                st = WR_EFORMAT;
            }
        }
        if (st != WR_OK) break;
        if (g.n > 0 && !(row[0] > g.v[g.n - ROW_W])) {
            wr_set_error(err, errSize,
                         "%s:%d: distance %.9g m is not greater than %.9g m on line %d "
                         "(distance must increase strictly)",
                         path, lineNo, row[0], g.v[g.n - ROW_W], prevLine);
            st = WR_EFORMAT;
            break;
        }
        if (!growPush(&g, row)) {
            wr_set_error(err, errSize, "%s:%d: out of memory", path, lineNo);
            st = WR_ENOMEM;
            break;
        }
        prevLine = lineNo;
    }
    if (st == WR_OK && ferror(f)) {
        wr_set_error(err, errSize, "%s: read error after line %d (%s)", path, lineNo,
                     strerror(errno));
        st = WR_EIO;
    }
    fclose(f);
    size_t n = g.n / ROW_W;
    if (st == WR_OK && n == 0) {
        wr_set_error(err, errSize,
                     "%s: no data lines (the file holds only comments or blank lines)", path);
        st = WR_EFORMAT;
    } else if (st == WR_OK && n < 3) {
        wr_set_error(err, errSize, "%s: %zu data lines, need at least 3 for the spline", path, n);
        st = WR_EFORMAT;
    } else if (st == WR_OK && n > (size_t)IRR_MAX_SAMPLES) {
        wr_set_error(err, errSize, "%s: %zu data lines, at most %d supported", path, n,
                     IRR_MAX_SAMPLES);
        st = WR_EFORMAT;
    }
    wrIrregularity *irr = NULL;
    if (st == WR_OK) {
        irr = irrAlloc((int)n);
        if (!irr) {
            wr_set_error(err, errSize, "%s: out of memory for %zu samples", path, n);
            st = WR_ENOMEM;
        }
    }
    if (st == WR_OK) {
        double scale = def->unitScale > 0.0 ? def->unitScale : (fileScale > 0.0 ? fileScale : 1.0);
        /* an integer number of units per metre (mm: 1000) divides, so 1.5 mm becomes
         * exactly the double nearest 0.0015 m (one correctly rounded operation) */
        double per = 1.0 / scale, perInt = round(per);
        int divide = fabs(per - perInt) <= 1e-9 * per;
        for (size_t j = 0; j < n && st == WR_OK; j++) {
            const double *row = g.v + ROW_W * j;
            irr->col[0][j] = row[0];
            for (int c = 1; c < 5; c++) {
                double v = divide ? row[c] / perInt : row[c] * scale;
                irr->col[c][j] = v;
                if (fabs(v) > WR_IRR_MAX_DEVIATION) { /* wr_track.h: a unit mistake */
                    wr_set_error(err, errSize,
                                 "%s:%d: column %d (%s): deviation %g m exceeds the plausible "
                                 "%g m (track irregularities are millimetres): if the file is "
                                 "in mm, add a line '# units: mm'",
                                 path, (int)row[5], c + 1, colName[c], v, WR_IRR_MAX_DEVIATION);
                    st = WR_EFORMAT;
                    break;
                }
            }
        }
        if (st == WR_OK) st = irrFinish(irr, 0, err, errSize);
    }
    free(g.v);
    if (st != WR_OK) {
        wrIrregularityDestroy(irr);
        return st;
    }
    *out = irr;
    return WR_OK;
}
