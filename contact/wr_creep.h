/* wr_creep.h - tangential wheel-rail contact: creepages, Kalker's coefficients, and the
 * creep forces of four methods behind one call (linear theory, FASTSIM, Polach,
 * Shen-Hedrick-Elkins).
 *
 * Units: SI (m, N, Pa, rad, s).  No allocation, no printing; errors come back as a
 * wrStatus with a message (into err, errSize) naming the parameter and its range.
 *
 * SIGN CONVENTION (one for the whole library)
 *   Contact frame: t1 along the rail (track x), t2 lateral in the tangent plane, n the contact
 *   normal pointing into the wheel, right-handed (t1 x t2 = n).  The "rolling frame" is
 *   (t1, t2, n) when the wheel rolls toward +t1 and (-t1, -t2, n) when it rolls toward -t1.
 *   Creepages (seed eq. 10-11) are the rigid slip of the WHEEL relative to the RAIL, in the
 *   rolling frame, divided by the rolling speed |V|:
 *       xi  = (v_w - v_r).t1 / V,    eta = (v_w - v_r).t2 / V,    phi = (w_w - w_r).n / |V|
 *   (V signed along t1; v_w, v_r are the material velocities of wheel and rail at the contact
 *   point, w_w, w_r their angular velocities).  xi, eta are dimensionless, phi is in 1/m.
 *   Forces are those the RAIL exerts ON THE WHEEL, in the (t1, t2, n) frame: Fx along t1,
 *   Fy along t2, Mz about n.  In the rolling frame, Kalker's linear theory reads
 *       Fx = -G a b C11 xi,
 *       Fy = -G a b C22 eta - G (ab)^1.5 C23 phi,
 *       Mz =  G (ab)^1.5 C23 eta - G (ab)^2 C33 phi          (wheel_rail.md),
 *   so the force opposes the slip: a braked wheel (omega r < V, its contact point slides
 *   forward, xi > 0) gets Fx < 0.  a is the semi-axis along the rolling direction, b lateral.
 *   Symmetries that hold exactly (bitwise) for every method: (xi, eta, phi) -> -(xi, eta, phi)
 *   reverses (Fx, Fy, Mz); the mirror (xi, -eta, -phi) gives (Fx, -Fy, -Mz); rolling the other
 *   way (V -> -V with the situation rotated by 180 degrees about n) gives (-Fx, -Fy, Mz). */
#ifndef WR_CREEP_H
#define WR_CREEP_H

#include <stddef.h>

#include "wr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- creepages ------------------------------------------------------------------------ */

/* Creepages in the rolling frame (see the sign convention above). */
typedef struct wrCreepage {
    double xi;     /* longitudinal creepage, -, finite (|xi| < 0.1 in practice) */
    double eta;    /* lateral creepage, -, finite */
    double phi;    /* spin creepage, 1/m, finite (|phi| < 5 1/m typical on flanges) */
    int direction; /* +1: rolling toward +t1 (forces are returned as computed), -1: toward -t1
                      (Fx, Fy are turned back into the (t1, t2) frame).  wrCreepages sets it. */
} wrCreepage;

/* A creepage of (0, 0, 0) rolling toward +t1. */
wrCreepage wrDefaultCreepage(void);

/* Kinematics of one contact point, all vectors in one frame (e.g. the world frame). */
typedef struct wrCreepKinematics {
    double vWheel[3]; /* velocity of the wheel material at the contact point, m/s */
    double vRail[3];  /* velocity of the rail material at the contact point, m/s (0 for a fixed
                         track) */
    double wWheel[3]; /* angular velocity of the wheel(set), rad/s */
    double wRail[3];  /* angular velocity of the rail, rad/s (0 for a fixed track) */
    double t1[3];     /* unit vector along the rail at the contact point */
    double t2[3];     /* unit lateral vector in the tangent plane */
    double n[3];      /* unit contact normal, t1 x t2 = n (orthonormal to 1e-6) */
    double V; /* rolling speed along t1, m/s, |V| >= 1e-3 (e.g. the wheelset's forward speed) */
} wrCreepKinematics;

/* Creepages per seed eq. 10-11 in the rolling frame; direction = sign(V).  WR_EINVAL when a
 * vector is not finite, the frame is not right-handed orthonormal, or |V| < 1e-3 m/s (creepage
 * is undefined at standstill). */
wrStatus wrCreepages(const wrCreepKinematics *k, wrCreepage *c, char *err, size_t errSize);

/* ---- Kalker's coefficients ------------------------------------------------------------ */

typedef struct wrKalkerCoeffs {
    double c11, c22, c23, c33; /* dimensionless, > 0 */
} wrKalkerCoeffs;

/* Kalker's linear creep coefficients for the ellipse ratio aOverB in [0.1, 10] and Poisson's
 * ratio nu in [0, 0.5].  Kalker (1990) table E.3, embedded.  Interpolation: linear in the
 * table's parameter g (g = a/b for a <= b, g = b/a for a > b) within each half, and 1/C
 * quadratic in nu through the columns nu = 0, 1/4, 1/2 (wheel_rail.md). */
wrStatus wrKalkerCoefficients(double aOverB, double nu, wrKalkerCoeffs *c, char *err,
                              size_t errSize);

/* FASTSIM flexibilities L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = pi a sqrt(a/b)/(4 G C23)
 * (Kalker 1982; m^3/N in SI), so that FASTSIM reproduces the linear theory's Fx(xi), Fy(eta),
 * Fy(phi) exactly.  a, b > 0 m, G > 0 Pa. */
wrStatus wrFastsimFlexibilities(double a, double b, double G, const wrKalkerCoeffs *c, double L[3],
                                char *err, size_t errSize);

/* ---- creep forces --------------------------------------------------------------------- */

typedef enum wrCreepMethod {
    WR_CREEP_LINEAR = 0, /* Kalker's linear theory: no saturation, valid for |F| << mu N */
    WR_CREEP_FASTSIM, /* Kalker's simplified theory, FASTSIM algorithm (Kalker 1982) on an nx x ny
                         grid */
    WR_CREEP_POLACH,  /* Polach's closed form with its spin term (both in Polach 1999) */
    WR_CREEP_SHE      /* Shen-Hedrick-Elkins (1983) saturation of the linear theory */
} wrCreepMethod;

typedef enum wrTractionBound {
    /* g = mu 2N/(pi a b) (1 - x^2/a^2 - y^2/b^2): Kalker's FASTSIM original */
    WR_BOUND_PARABOLIC = 0,
    /* g = mu 3N/(2 pi a b) sqrt(1 - x^2/a^2 - y^2/b^2): the Hertz pressure */
    WR_BOUND_ELLIPTIC
} wrTractionBound;

/* Smallest semi-axis a, b accepted by wrCreepDefValidate, m.  1 um: a wheel-rail contact carrying
 * even 1 N has semi-axes of ~0.15 mm (Hertz, steel, r = 0.46 m); a patch below 1 um is
 * smaller than the surface roughness, where the continuum theory of Kalker does not apply,
 * and tiny values overflow xi_c = mu N/(a b G C11) (a modelling choice). */
#define WR_CREEP_SEMI_AXIS_MIN 1e-6

/* Everything a creep-force evaluation needs besides the creepages. */
typedef struct wrCreepDef {
    wrCreepMethod method; /* default WR_CREEP_FASTSIM */
    /* semi-axis along the rolling direction, m, >= WR_CREEP_SEMI_AXIS_MIN (2e-3 .. 1e-2
       typical); default 6e-3 */
    double a;
    double b;  /* lateral semi-axis, m, >= WR_CREEP_SEMI_AXIS_MIN, with a/b in [0.1, 10];
                  default 4e-3.  The a, b
                  defaults are only placeholders of the order of a wheel tread contact
                  at 100 kN; take them from wrHertzAtForce. */
    double N;  /* normal force, N, >= 0; default 1e5 (a 20 t axle load shared by two wheels) */
    double G;  /* combined shear modulus, Pa, > 0; default 82e9 (steel, wheel_rail.md) */
    double nu; /* Poisson's ratio, in [0, 0.5]; default 0.28 (steel, wheel_rail.md) */
    double mu; /* friction coefficient, >= 0 (0.1 wet .. 0.5 dry); default 0.3, a common
                  dry-rail modelling value (a modelling choice, not a material constant) */
    int nx;    /* FASTSIM elements along each strip (x), 1 .. 1000; default 20 */
    int ny;    /* FASTSIM strips across the ellipse (y), 1 .. 1000; default 20 (the
                  classical 10 .. 20, Kalker 1982; see test_fastsim for the convergence) */
    wrTractionBound bound; /* FASTSIM traction bound; default WR_BOUND_PARABOLIC (Kalker 1982) */
    double polachKA; /* Polach (2005) reduction of the initial slope in the adhesion area, (0, 1];
                        default 1 = the original theory of Polach 1999 (no reduction) */
    double polachKS; /* Polach (2005) reduction in the slip area, (0, 1];
                        default 1 = the original theory */
    int cookie;      /* set by wrDefaultCreepDef; do not change */
} wrCreepDef;

/* The defaults documented field by field above. */
wrCreepDef wrDefaultCreepDef(void);

/* Forces on the wheel in the (t1, t2, n) frame. */
typedef struct wrCreepResult {
    double Fx;           /* longitudinal force, N */
    double Fy;           /* lateral force, N */
    double Mz;           /* spin moment about the contact normal, N m */
    double slipFraction; /* FASTSIM: fraction of the contact area that slips, 0 .. 1; the other
                            methods: |F|/(mu N) as a measure of saturation (0 when mu N = 0) */
    unsigned warnings;   /* bit mask 1u << wrWarning of what the call raised (wr_common.h):
                            WR_WARN_CREEP_BEYOND_FRICTION when the linear theory's |F| exceeds
                            mu N > 0 (slipFraction > 1); the other methods saturate: 0 */
} wrCreepResult;

/* Creep forces by def->method for creepage c.  slipMap (FASTSIM only; NULL when not wanted)
 * receives nx*ny cells, cell [j*nx + i] for strip j (j = 0 at y = -b in the rolling frame) and
 * element i (i = 0 at the leading edge): 1 = slip, 0 = adhesion; slipMapSize is its size in
 * bytes and must be >= nx*ny.  For the methods without a grid a non-NULL slipMap is left alone.
 * Mz of Polach and SHE: these methods give no spin moment of their own; the linear-theory
 * moment is scaled by the same saturation factor |F|/|F_linear| as the force (a documented
 * modelling choice).  Validates every input: WR_EINVAL names the parameter and its range. */
wrStatus wrCreepForces(const wrCreepDef *def, const wrCreepage *c, wrCreepResult *r,
                       unsigned char *slipMap, size_t slipMapSize, char *err, size_t errSize);

/* The methods one by one, each with the full checks of wrCreepForces (which itself checks
 * once and calls the same internal kernels, so results are bit-identical).  Each returns
 * forces in the rolling frame (direction is ignored).  Each checks its own method's fields
 * whatever def->method says (def->method itself is not read: wrCreepLinear takes a FASTSIM
 * def with any grid). */
wrStatus wrCreepLinear(const wrCreepDef *def, const wrCreepage *c, wrCreepResult *r, char *err,
                       size_t errSize);
wrStatus wrCreepFastsim(const wrCreepDef *def, const wrCreepage *c, wrCreepResult *r,
                        unsigned char *slipMap, size_t slipMapSize, char *err, size_t errSize);
wrStatus wrCreepPolach(const wrCreepDef *def, const wrCreepage *c, wrCreepResult *r, char *err,
                       size_t errSize);
wrStatus wrCreepShe(const wrCreepDef *def, const wrCreepage *c, wrCreepResult *r, char *err,
                    size_t errSize);

/* Checks every field of def (the method-specific ones only for def->method); WR_EINVAL
 * names the first bad field as wrCreepDef.field, or a def not made by wrDefaultCreepDef. */
wrStatus wrCreepDefValidate(const wrCreepDef *def, char *err, size_t errSize);

/* Checks a creepage: finite xi, eta, phi and direction +-1; WR_EINVAL names the field. */
wrStatus wrCreepageValidate(const wrCreepage *c, char *err, size_t errSize);

/* Name of a method ("linear", "fastsim", "polach", "she"), or "unknown". */
const char *wrCreepMethodName(wrCreepMethod m);

#ifdef __cplusplus
}
#endif
#endif
