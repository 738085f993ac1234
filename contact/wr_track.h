/* wr_track.h - the track: irregularities (synthesised from a PSD or read from a file) and
 * the position and frame of each rail at any distance along the track.
 *
 * Two objects:
 *   wrIrregularity  per-rail lateral and vertical deviations from the design geometry,
 *                   sampled along the track and interpolated with cubic splines.  Made by
 *                   wrIrregularityGenerate (random, from the German high-speed spectra),
 *                   wrIrregularityLoad (a measured file) or wrIrregularityFromSamples.
 *   wrTrack         the design geometry (straight for now) plus an optional irregularity;
 *                   wrTrackRailFrames gives each rail's origin and orthonormal frame.
 *
 * Frames follow wr_common.h: world x forward along the track, y to the left looking
 * forward, z up.  The left rail is the one at +y.  All lengths in m, angles in rad.
 * Evaluation functions do not allocate and may be called from several threads at once on
 * the same object (they only read it). */
#ifndef WR_TRACK_H
#define WR_TRACK_H

#include <stddef.h>
#include <stdint.h>

#include "wr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------ */
/* Irregularity spectra                                                                  */
/* ------------------------------------------------------------------------------------ */

/* Which PSD the generator uses.  GERMAN_LOW / GERMAN_HIGH use the published constants of
 * the German high-speed spectra for low / high irregularity (irregularity.c names them and
 * says how far they were verified); CUSTOM uses the def's A and Omega fields in the same
 * functional form. */
typedef enum wrSpectrum {
    WR_SPECTRUM_GERMAN_LOW = 0,
    WR_SPECTRUM_GERMAN_HIGH,
    WR_SPECTRUM_CUSTOM
} wrSpectrum;

/* The four statistically independent irregularity channels of the German spectra.
 *   LEVEL       vertical profile of the track centre, z_v = (z_L + z_R)/2          [m]
 *   CROSSLEVEL  cross-level angle theta_c, with z_L - z_R = 2 b theta_c            [rad]
 *   ALIGNMENT   lateral alignment of the track centre, y_a = (y_L + y_R)/2         [m]
 *   GAUGE       gauge deviation g = y_L - y_R (positive = wider)                   [m]
 * Per rail (b = halfRailDistance):
 *   z_L = z_v + b theta_c,  z_R = z_v - b theta_c,  y_L = y_a + g/2,  y_R = y_a - g/2. */
typedef enum wrIrrChannel {
    WR_IRR_LEVEL = 0,
    WR_IRR_CROSSLEVEL,
    WR_IRR_ALIGNMENT,
    WR_IRR_GAUGE,
    WR_IRR_CHANNELS
} wrIrrChannel;

/* Upper bound of the CUSTOM roughness constants Av, Aa, Ag [m rad]: 1e-4 is ~100 times the
 * German high-irregularity level constant (1.080e-6), i.e. ~10 times its rms deviation (the
 * rms scales with sqrt(A)), a few centimetres; larger values describe no track that a
 * vehicle-dynamics run can use and are taken as a unit mistake (modelling choice). */
#define WR_IRR_A_MAX 1e-4

/* Plausibility bound of a measured deviation [m] in wrIrregularityLoad: track
 * irregularities are millimetres (maintenance limits are tens of mm), so |deviation| > 0.1 m
 * means a file in millimetres read as metres (modelling choice). */
#define WR_IRR_MAX_DEVIATION 0.1

/* Definition of a synthesised irregularity.  Fill it with wrDefaultIrregularityDef() and
 * change fields; wrIrregularityGenerate rejects a def that did not come from there. */
typedef struct wrIrregularityDef {
    wrSpectrum spectrum;     /* GERMAN_LOW (default), GERMAN_HIGH or CUSTOM.  For the two German
                                spectra the A and Omega fields below are ignored (the
                                published constants are used); set CUSTOM to use your own. */
    double Av;               /* level roughness [m rad], 0..WR_IRR_A_MAX (low 4.032e-7,
                                high 1.080e-6) */
    double Aa;               /* alignment roughness [m rad], 0..WR_IRR_A_MAX (low 2.119e-7,
                                high 6.125e-7) */
    double Ag;               /* gauge roughness [m rad], 0..WR_IRR_A_MAX (low 0.532e-7,
                                high 1.032e-7) */
    double omegaC;           /* cut-off wavenumber Omega_c [rad/m], > 0 (0.8246) */
    double omegaR;           /* cut-off wavenumber Omega_r [rad/m], > 0 (0.0206) */
    double omegaS;           /* cut-off wavenumber Omega_s [rad/m], > 0 (0.4380) */
    double halfRailDistance; /* b: half the lateral distance of the rails [m], 0.5..1.0
                                (0.75 m, standard gauge, as in the spectra's definition) */
    int channels[WR_IRR_CHANNELS]; /* 1 = synthesise this channel, 0 = keep it zero (all 1) */
    double lambdaMin;              /* shortest wavelength synthesised [m], >= 2*dx (1 m) */
    double lambdaMax;              /* longest wavelength synthesised [m], <= length (120 m) */
    double length;                 /* track length [m]; rounded up to a whole number N of samples
                                      whose prime factors are 2, 3 and 5 only (fast FFT), so the
                                      record may be a few per cent longer (1000 m) */
    double dx;                     /* sampling step [m], > 0; keep <= lambdaMin/8 for < 1 % spline
                                      amplitude error at the shortest wavelength (0.1 m) */
    uint64_t seed;                 /* random phases; the same seed gives the same track (1) */
    int cookie;                    /* set by wrDefaultIrregularityDef; do not change */
} wrIrregularityDef;

/* The default def: German high-speed LOW irregularity, all four channels, wavelengths
 * 1..120 m (the vehicle-dynamics band, wheel_rail.md), 1000 m long, sampled every 0.1 m,
 * seed 1. */
wrIrregularityDef wrDefaultIrregularityDef(void);

/* The one-sided PSD S(Omega) of one channel of the def's spectrum, at wavenumber omega
 * [rad/m] >= 0: [m^2/(rad/m)] for LEVEL, ALIGNMENT and GAUGE, [rad^2/(rad/m)] for
 * CROSSLEVEL.  Uses the German constants for GERMAN_LOW/HIGH, the def's fields for
 * CUSTOM.  The variance of a channel is the integral of S over the synthesised band.
 * NaN (a programmer error, as an accessor's bad index) for a NULL def, a def not made by
 * wrDefaultIrregularityDef, a spectrum that is not a wrSpectrum or a channel outside
 * [0, WR_IRR_CHANNELS); the CUSTOM fields are not range-checked here (wrIrregularityGenerate
 * does). */
double wrIrregularityPsd(const wrIrregularityDef *def, wrIrrChannel channel, double omega);

/* ------------------------------------------------------------------------------------ */
/* Irregularity objects                                                                  */
/* ------------------------------------------------------------------------------------ */

typedef struct wrIrregularity wrIrregularity;

/* Per-rail deviations at one distance, and their derivatives along the track. */
typedef struct wrRailIrregularity {
    double yL, zL, yR, zR;         /* lateral and vertical deviation, left and right rail [m] */
    double dyL, dzL, dyR, dzR;     /* their slopes d/ds [-] */
    double d2yL, d2zL, d2yR, d2zR; /* their second derivatives d2/ds2 [1/m] */
} wrRailIrregularity;

/* Synthesises a random irregularity by the sum of harmonics (wheel_rail.md)
 *   c(x) = sum_k sqrt(2 S(Omega_k) dOmega) cos(Omega_k x + phi_k),
 * with Omega_k = 2 pi k / L the Fourier wavenumbers of the record (dOmega = 2 pi / L)
 * inside [2 pi/lambdaMax, 2 pi/lambdaMin] and phases phi_k uniform in [0, 2 pi) from a
 * seeded splitmix64 generator.  The sum is evaluated exactly by one inverse real FFT per
 * channel.  The record is periodic with period L = N dx (see `length`), so the track can
 * be evaluated at any s (it repeats).  On success *out owns new memory (free it with
 * wrIrregularityDestroy). */
wrStatus wrIrregularityGenerate(const wrIrregularityDef *def, wrIrregularity **out, char *err,
                                size_t errSize);

/* How wrIrregularityLoad interprets a file. */
typedef struct wrIrregularityLoadDef {
    double unitScale; /* metres per file unit of the four irregularity columns:
                         1 = m, 0.001 = mm; 0 (default) = from a header comment
                         "# units: mm" (or "# units = mm"; the units mm, cm, dm, m, in, as
                         in wrProfileLoad) in the file, metres if none.
                         The distance column is always in metres. */
    int cookie;       /* set by wrDefaultIrregularityLoadDef; do not change */
} wrIrregularityLoadDef;

/* unitScale 0 (from the file), with the cookie set. */
wrIrregularityLoadDef wrDefaultIrregularityLoadDef(void);

/* Reads a measured irregularity file: one line per point with five numbers
 *   s  yL  zL  yR  zR
 * (distance [m], then lateral and vertical deviation of the left and right rail),
 * separated by blanks, tabs, commas or semicolons.  Lines whose first non-blank character
 * is '#' and blank lines are skipped.  The distance must increase strictly; at least 3
 * points are needed.  Errors (message names the file and line): WR_EIO missing or
 * unreadable file or a directory; WR_EFORMAT an empty file, binary data, no data line, wrong
 * column count, a value that is not a finite number (NaN, inf, text), non-increasing distance, a
 * bad units header, a deviation above WR_IRR_MAX_DEVIATION (0.1 m) after the unit scale (the
 * message names the line and suggests "# units: mm"). The record is not periodic: evaluating
 * outside [first s, last s] is an error. */
wrStatus wrIrregularityLoad(const char *path, const wrIrregularityLoadDef *def,
                            wrIrregularity **out, char *err, size_t errSize);

/* Builds an irregularity from caller samples (n >= 3, s strictly increasing, all finite;
 * SI units).  periodic = 1 makes the record repeat with period s[n-1] - s[0] and requires
 * the last sample to equal the first in every column.  The arrays are copied. */
wrStatus wrIrregularityFromSamples(int n, const double *s, const double *yL, const double *zL,
                                   const double *yR, const double *zR, int periodic,
                                   wrIrregularity **out, char *err, size_t errSize);

/* Frees an irregularity; NULL is a no-op. */
void wrIrregularityDestroy(wrIrregularity *irr);

/* Number of stored samples, the record's start and length [m], and whether it repeats. */
int wrIrregularitySampleCount(const wrIrregularity *irr);
double wrIrregularityStart(const wrIrregularity *irr);
double wrIrregularityLength(const wrIrregularity *irr);
int wrIrregularityIsPeriodic(const wrIrregularity *irr);

/* Read-only view of the stored samples (n = wrIrregularitySampleCount values each):
 * column 0 = s, 1 = yL, 2 = zL, 3 = yR, 4 = zR.  For a generated record the last sample
 * repeats the first (at s = L).  NULL for a bad column. */
const double *wrIrregularitySamples(const wrIrregularity *irr, int column);

/* Deviations, slopes and second derivatives at distance s [m], interpolated by cubic splines
 * (periodic ones for a periodic record, natural ones otherwise).  WR_EINVAL when s is not finite
 * or, for a non-periodic record, outside it (the message gives s and the record's range);
 * WR_ENAN when an interpolated value is not finite. */
wrStatus wrIrregularityEval(const wrIrregularity *irr, double s, wrRailIrregularity *out, char *err,
                            size_t errSize);

/* ------------------------------------------------------------------------------------ */
/* Track geometry and rail frames                                                        */
/* ------------------------------------------------------------------------------------ */

/* Design alignment.  Only STRAIGHT exists now; curves, transitions and cant will be new
 * values of this enum with their own def fields, so callers that use STRAIGHT keep working. */
typedef enum wrAlignment { WR_ALIGNMENT_STRAIGHT = 0 } wrAlignment;

/* Definition of a track.  Fill it with wrDefaultTrackDef(). */
typedef struct wrTrackDef {
    wrAlignment alignment;  /* design alignment (STRAIGHT) */
    double origin[3];       /* world position of the track centre at s = 0 [m] (0,0,0);
                               the straight track runs along +x from there */
    double gauge;           /* track gauge [m], 1.0..1.7 (1.435 m, standard gauge, EN 13848-1) */
    double railInclination; /* inclination of each rail toward the track centre [rad],
                               0..0.1 (atan(1/40) = 0.024995, the 1:40 of European track) */
    double gaugeDepth;      /* depth below the rail top where the gauge is measured [m],
                               0.005..0.03 (0.014 m, EN 13848-1) */
    const wrIrregularity *irregularity; /* borrowed, may be NULL (ideal track); must outlive
                                the track.  Its s is the track's s. */
    /* A fade-in of the irregularity, so that a vehicle can start at rest in equilibrium on the
     * ideal track and run onto the irregular one without an impact: the irregularity is
     * multiplied by w(s) = 0 for s <= fadeStart, the quintic smoothstep 10 u^3 - 15 u^4 +
     * 6 u^5 of u = (s - fadeStart) / fadeLength in between (w, w' and w'' continuous), 1 for
     * s >= fadeStart + fadeLength; the slopes and curvatures of the rails include w's
     * derivatives (product rule).  fadeLength [m], [0, 1e6]: 0 (default) = no fade, the whole
     * irregularity everywhere; fadeStart [m], finite: 0.  A fade of 50 m or more keeps the
     * ramp's own wavelengths beyond the vehicle-dynamics band (wheel_rail.md: 1..120 m waves
     * stay, the ramp adds no content at 1..30 m). */
    double fadeStart;
    double fadeLength;
    int cookie; /* set by wrDefaultTrackDef; do not change */
} wrTrackDef;

/* Straight, at the origin, standard gauge, 1:40, gaugeDepth 0.014 m, no irregularity, no
 * fade. */
wrTrackDef wrDefaultTrackDef(void);

typedef struct wrTrack wrTrack;

/* Checks the def and creates the track.  WR_EINVAL names a bad field.  The irregularity is
 * borrowed (must outlive the track; only read). */
wrStatus wrTrackCreate(const wrTrackDef *def, wrTrack **out, char *err, size_t errSize);
/* Frees the track (not its irregularity); NULL is a no-op. */
void wrTrackDestroy(wrTrack *track);

/* The track's section: gauge [m], rail inclination [rad], gauge depth [m] of its def. */
double wrTrackGauge(const wrTrack *track);
double wrTrackRailInclination(const wrTrack *track);
double wrTrackGaugeDepth(const wrTrack *track);

/* The frame of one rail at distance s.
 *
 * Origin p: the rail's gauge point carried up to the top-of-rail level, i.e. the design
 * point (s, +-gauge/2, 0) relative to the track origin, displaced by the irregularity
 * (y, z of that rail).  Gauge is measured between the gauge points, gaugeDepth below the top
 * of the rails (EN 13848-1; wrTrackRailGaugeOffset finds a profile's gauge point).
 *
 * Track-plane frame (t1, t2, n), right-handed, orthonormal:
 *   t1  unit tangent of the rail's line p(s): (1, y', z') normalised,
 *   t2  the direction from the right to the left rail origin (the sleeper line, which
 *       carries the cross-level roll), made orthogonal to t1,
 *   n   = t1 x t2, the normal (up).
 * For an ideal straight track t1 = x, t2 = y, n = z for both rails.
 *
 * Rail section axes (t2r, nr): t2 and n rotated about t1 by `inclination`, which is
 * +railInclination for the left rail and -railInclination for the right one, so that nr
 * leans toward the track centre (1:40).  How a rail profile (wr_profile.h: y toward the
 * field side, z down, untilted, origin on the crown) is placed, see
 * wrRailFrameProfileToWorld. */
typedef struct wrRailFrame {
    double s;                  /* distance along the track [m] */
    double p[3];               /* origin [m], world frame */
    double t1[3], t2[3], n[3]; /* track-plane frame [-], world components */
    double t2r[3], nr[3];      /* rail section axes after the inclination [-] */
    double inclination;        /* signed rotation about t1 from (t2, n) to (t2r, nr) [rad] */
    double longCurvature;      /* curvature of the rail's line in its vertical plane [1/m],
                                  convex (crest) positive: -z''/(1 + z'^2)^1.5; this is
                                  wrContactCurvatures.railLongCurvature of wr_hertz.h */
    wrSide side;               /* the rail's side: the field side is side*t2 */
    double lateral0;           /* design lateral position of p in the track section [m]
                                  (+gauge/2 left, -gauge/2 right) */
} wrRailFrame;

/* Both rail frames at distance s [m].  Either output may be NULL.  WR_EINVAL when s is not
 * finite or outside a non-periodic irregularity record, or when the irregularity brings the
 * rails within gauge/2 of each other; WR_ENAN from the irregularity.  Does not allocate. */
wrStatus wrTrackRailFrames(const wrTrack *track, double s, wrRailFrame *left, wrRailFrame *right,
                           char *err, size_t errSize);

/* The irregularity of both rails at s as the track applies it (with its fade-in; all zero
 * for an ideal track).  Errors as wrIrregularityEval's (s outside a measured record). */
wrStatus wrTrackIrregularityAt(const wrTrack *track, double s, wrRailIrregularity *out, char *err,
                               size_t errSize);

/* Maps a point of the ideal track cross-section (trackY [m] lateral from the track centre,
 * positive left; trackZ [m] up from the top-of-rail plane: wrContactPoint.trackY/trackZ)
 * that moves with this rail to the world: p + (trackY - lateral0) t2 + trackZ n.  Use it for
 * contact points computed by a contact search that works in the ideal section: the rail's
 * irregularity displaces and rotates its neighbourhood rigidly. */
void wrRailFrameSectionToWorld(const wrRailFrame *f, double trackY, double trackZ, double out[3]);

/* Maps a point (yp, zp) [m] of an untilted rail profile in the wr_profile.h convention
 * (yp toward the field side, zp down, origin on the crown) to the world, with the rail
 * tilted by the frame's inclination about its profile origin and that origin placed at
 *     o = p + side*yOrigin*t2 - zOrigin*n:
 *     out = o + side*yp*t2r - zp*nr.
 * yOrigin, zOrigin [m] are the offsets from wrTrackRailGaugeOffset for that profile (for 60E1
 * at 1:40 about 35 mm and 0.1 mm). */
void wrRailFrameProfileToWorld(const wrRailFrame *f, double yOrigin, double zOrigin, double yp,
                               double zp, double out[3]);

struct wrProfile;

/* Where a rail profile's origin sits relative to the gauge point, for the rail of this track
 * (tilted by its railInclination toward the track centre, the gauge measured its gaugeDepth
 * below the top: the track owns its section, the caller copies nothing):
 *   *zOrigin  [m] how far the profile origin lies below the top of the tilted rail
 *             (its highest point), >= 0;
 *   *yOrigin  [m] the distance, along the track plane toward the field side, from the
 *             gauge point to the profile origin; the gauge point is the point of the gauge
 *             face (the profile's y < 0 side) gaugeDepth below the top.
 * The same computation as the contact search's (wr_geometry.h), on the profile sampled
 * every 0.05 mm: the top refined by golden section, the gauge point by bisection.
 * WR_EINVAL for a NULL track, profile or output, a non-rail profile, or a gauge side that
 * does not reach gaugeDepth below the top; WR_ENAN for a non-finite result. */
wrStatus wrTrackRailGaugeOffset(const wrTrack *track, const struct wrProfile *rail, double *yOrigin,
                                double *zOrigin, char *err, size_t errSize);

#ifdef __cplusplus
}
#endif
#endif
