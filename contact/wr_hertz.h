/* wr_hertz.h - Hertz normal contact of wheel and rail: the principal relative curvatures,
 * the contact ellipse, the force-penetration law N = C penetration^1.5 and a contact
 * damping model (the theory is in hertz.c).
 *
 * Units: SI (m, N, Pa, s).  Frame: the contact frame of wr_creep.h, x along the rolling
 * direction, y lateral in the tangent plane, z along the contact normal.  The semi-axis a
 * lies along x, b along y.
 *
 * Typical use: wrHertzAtContact, the one call from a point of the contact search
 * (wr_geometry.h) to its loaded ellipse (the semi-axes a, b and the normal force N that the
 * creep forces of wr_creep.h take); or, to reuse one geometry over many loads,
 * wrHertzShapeAtContact (or wrHertzCurvatures + wrHertzShapeCompute) once, then every step
 * wrHertzAtPenetration (dynamics) or wrHertzAtForce (a given load), both closed-form. */
#ifndef WR_HERTZ_H
#define WR_HERTZ_H

#include <stddef.h>

#include "wr_common.h"
#include "wr_geometry.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Geometry of one contact point as the contact search (wr_geometry.h) returns it.  The
 * curvature sign convention is that of each body seen from the other one: convex
 * positive, concave negative (a rail crown of radius 300 mm: +1/0.3 1/m; a hollow wheel
 * tread or a flange root: negative). */
typedef struct wrContactCurvatures {
    double rollingRadius; /* wheel rolling radius r at the contact point, m, > 0 (0.3 .. 0.6
                             typical) */
    double contactAngle;  /* contact angle between the tangent plane and the track plane, rad,
                             |.| < pi/2 (0.05 tread .. 1.2 flange); only its cosine enters */
    double wheelProfileCurvature; /* curvature of the wheel profile in the section plane, 1/m,
                                     convex > 0 */
    double railProfileCurvature;  /* curvature of the rail profile in the section plane, 1/m,
                                     convex > 0 */
    double railLongCurvature; /* curvature of the rail along the track (vertical curve), 1/m, 0 for
                                 a straight rail (the default of wrDefaultContactCurvatures) */
} wrContactCurvatures;

/* A zero-filled geometry with railLongCurvature = 0 (straight rail); the caller fills the
 * other fields from the contact search. */
wrContactCurvatures wrDefaultContactCurvatures(void);

/* The principal relative curvatures of Hertz's theory:
 *     A = (cos(contactAngle)/rollingRadius + railLongCurvature) / 2   (rolling direction x),
 *     B = (wheelProfileCurvature + railProfileCurvature) / 2         (lateral, y)
 * (Meusnier's theorem for the wheel's circle; the profile curvatures are taken as principal,
 * the cross term of a yawed wheelset is neglected).  WR_EINVAL (naming the field) for
 * non-finite input, rollingRadius <= 0, |contactAngle| >= pi/2, or A or B <= 0 (a conformal
 * contact: Hertz does not apply). */
wrStatus wrHertzCurvatures(const wrContactCurvatures *geo, double *A, double *B, char *err,
                           size_t errSize);

/* Contact modulus E* = [(1 - nu1^2)/E1 + (1 - nu2^2)/E2]^-1 in Pa (Johnson eq. 4.22).
 * E1, E2 > 0 Pa, nu1, nu2 in [0, 0.5), else WR_EINVAL.  Steel on steel (210 GPa, 0.28):
 * 113.9 GPa. */
wrStatus wrHertzModulus(double E1, double nu1, double E2, double nu2, double *Estar, char *err,
                        size_t errSize);

/* Everything of the Hertz solution that does not depend on the load. */
typedef struct wrHertzShape {
    double A, B;         /* principal relative curvatures, 1/m (input) */
    double Estar;        /* contact modulus, Pa (input) */
    double e;            /* eccentricity of the ellipse, in [0, 1) (0 = circle) */
    double ratio;        /* a/b, > 0 */
    double a1, b1;       /* semi-axes at N = 1 N: a = a1 N^(1/3), b = b1 N^(1/3), m/N^(1/3) */
    double penetration1; /* penetration at N = 1 N: penetration = penetration1 N^(2/3),
                            m/N^(2/3) */
    double C;            /* N = C penetration^1.5, N/m^1.5 (C = penetration1^-1.5) */
    double m, n; /* classical coefficients: a = m (3N/(4E*(A+B)))^(1/3), b likewise with n */
} wrHertzShape;

/* Physical range of the contact modulus E* accepted by wrHertzShapeCompute, Pa.  1e6 Pa is
 * below soft rubber (E ~ 1e6..1e7 Pa), 1e13 Pa far above diamond (E ~ 1.1e12 Pa): outside it
 * the input is a unit mistake, and extreme values overflow the closed forms (a modelling
 * choice of this library, documented here). */
#define WR_HERTZ_ESTAR_MIN 1e6
#define WR_HERTZ_ESTAR_MAX 1e13

/* Solves the ellipse for curvatures A, B > 0 (1/m) with 1e-8 <= B/A <= 1e8 and a contact
 * modulus Estar in [WR_HERTZ_ESTAR_MIN, WR_HERTZ_ESTAR_MAX] Pa (WR_EINVAL outside), by
 * cubic Hermite interpolation of a table of the exact solve over ln(B/A) (hertz.c; about
 * 50 ns, within 1e-9 of wrHertzShapeComputeExact below).  WR_ENAN when a result is not
 * finite; WR_ENOCONV (no bracketed root) only from the exact solve, which answers if the
 * table could not be made. */
wrStatus wrHertzShapeCompute(double A, double B, double Estar, wrHertzShape *shape, char *err,
                             size_t errSize);

/* The reference of wrHertzShapeCompute: the same shape by the exact eccentricity solve
 * (elliptic integrals to 1e-13 in ln(B/A)) at every call, ~20x dearer.  wrHertzShapeCompute
 * interpolates a table of this solve (made at its first call, thread-safe) and agrees with it
 * within 1e-9 relative in a1, b1, penetration1, C, m, n (1e-9 absolute in e) over the whole
 * range (test_hertz).  Same ranges and errors, the messages naming this function. */
wrStatus wrHertzShapeComputeExact(double A, double B, double Estar, wrHertzShape *shape, char *err,
                                  size_t errSize);

/* The chain contact point -> curvatures -> ellipse: wrHertzCurvatures of the point's
 * rollingRadius, contactAngle, wheelProfileCurvature and railProfileCurvature with
 * railLongCurvature (1/m, 0 for a straight rail; wrRailFrame.longCurvature of wr_track.h),
 * then wrHertzShapeCompute with Estar.  Bit-identical to the two calls; their errors. */
wrStatus wrHertzShapeAtContact(const wrContactPoint *p, double railLongCurvature, double Estar,
                               wrHertzShape *shape, char *err, size_t errSize);

/* The state of one loaded contact. */
typedef struct wrHertzContact {
    double N;                  /* normal force, N (>= 0; includes damping in
                                  wrHertzAtPenetration) */
    double Nelastic;           /* the elastic part C penetration^1.5, N */
    double a, b;               /* semi-axes along x and y, m */
    double penetration;        /* normal overlap of the bodies, m */
    double p0;                 /* peak pressure 3 Nelastic / (2 pi a b), Pa */
    double dNdPenetration;     /* dN/dpenetration of the total force, N/m */
    double dNdPenetrationRate; /* dN/d(penetration rate) of the total force, N s/m */
} wrHertzContact;

/* The contact at normal force N >= 0 (N = 0 gives a = b = penetration = 0), no damping.
 * WR_EINVAL for a bad shape or N; WR_ENAN (and *c unspecified) when a result overflows,
 * e.g. N near DBL_MAX. */
wrStatus wrHertzAtForce(const wrHertzShape *shape, double N, wrHertzContact *c, char *err,
                        size_t errSize);

/* Hunt-Crossley contact damping (Hunt & Crossley, J. Appl. Mech. 42, 1975):
 *     N = C penetration^1.5 (1 + alpha * d(penetration)/dt),   clipped at N >= 0,
 * with the damping factor alpha in s/m.  Unlike a linear damper the force vanishes
 * continuously at first touch.  alpha relates to the coefficient of restitution e_r at an
 * impact speed v_in by alpha = 3 (1 - e_r) / (2 v_in) (Hunt & Crossley's own estimate,
 * valid for e_r near 1), see wrHuntCrossleyAlpha. */
typedef struct wrHertzDampingDef {
    double alpha; /* Hunt-Crossley damping factor, s/m, 0 .. 10.  Default 0 (purely elastic
                     Hertz law) [choice]: the damping of a wheel-rail contact is not a material
                     constant; the vehicle model sets it (e.g. via wrHuntCrossleyAlpha). */
    int cookie;   /* set by wrDefaultHertzDampingDef; do not change */
} wrHertzDampingDef;

/* The default damping definition (alpha = 0). */
wrHertzDampingDef wrDefaultHertzDampingDef(void);

/* alpha = 3 (1 - restitution) / (2 impactSpeed), restitution in [0, 1], impactSpeed > 0 m/s;
 * WR_EINVAL otherwise. */
wrStatus wrHuntCrossleyAlpha(double restitution, double impactSpeed, double *alpha, char *err,
                             size_t errSize);

/* The contact at penetration (m; <= 0 means no contact and gives N = 0) and penetrationRate
 * (m/s, positive when closing), with the damping of def (made by wrDefaultHertzDampingDef).
 * The semi-axes follow from the elastic part of the force.  WR_EINVAL for a bad shape, def
 * or non-finite input; WR_ENAN when a result is not finite (a penetration so large that the
 * force overflows). */
wrStatus wrHertzAtPenetration(const wrHertzShape *shape, double penetration, double penetrationRate,
                              const wrHertzDampingDef *def, wrHertzContact *c, char *err,
                              size_t errSize);

/* How wrHertzAtContact loads the contact. */
typedef enum wrHertzLoad {
    WR_HERTZ_LOAD_PENETRATION = 0, /* by the point's own penetration (the search's overlap),
                                      with the penetration rate and damping: dynamics */
    WR_HERTZ_LOAD_FORCE            /* by a given normal force wrHertzContactDef.N: a static
                                      wheel load, a contact table */
} wrHertzLoad;

/* Material and load of wrHertzAtContact.  Fill with wrDefaultHertzContactDef(). */
typedef struct wrHertzContactDef {
    double wheelE; /* Young's modulus of the wheel, Pa, (0, inf), with E* in
                      [WR_HERTZ_ESTAR_MIN, WR_HERTZ_ESTAR_MAX]; default 210e9 (steel,
                      wheel_rail.md) */
    double
        wheelNu;   /* Poisson's ratio of the wheel, [0, 0.5); default 0.28 (steel, wheel_rail.md) */
    double railE;  /* Young's modulus of the rail, Pa, as wheelE; default 210e9 (steel) */
    double railNu; /* Poisson's ratio of the rail, [0, 0.5); default 0.28 (steel) */
    double railLongCurvature; /* curvature of the rail along the track (vertical curve), 1/m,
                                 finite; default 0 (a straight rail); wrRailFrame.longCurvature of
                                 wr_track.h */
    wrHertzLoad load;         /* default WR_HERTZ_LOAD_PENETRATION */
    double N;                 /* with WR_HERTZ_LOAD_FORCE: the normal force, N, [0, inf); default
                                 0 (placeholder [choice]: a load is the caller's) */
    double dampingAlpha;      /* with WR_HERTZ_LOAD_PENETRATION: the Hunt-Crossley damping
                                 factor of wrHertzDampingDef.alpha, s/m, 0 .. 10; default 0
                                 (purely elastic, see wrHertzDampingDef) */
    int cookie;               /* set by wrDefaultHertzContactDef; do not change */
} wrHertzContactDef;

/* The defaults documented field by field above, with the cookie set. */
wrHertzContactDef wrDefaultHertzContactDef(void);

/* The loaded Hertz contact of one point of the contact search, in one call: E* of the two
 * materials (wrHertzModulus), the curvatures of the point (wrHertzCurvatures: the wheel's
 * rollingRadius and contactAngle with def->railLongCurvature along x, the two profile
 * curvatures along y), the ellipse (wrHertzShapeCompute), then the load:
 *   WR_HERTZ_LOAD_PENETRATION: wrHertzAtPenetration at p->penetration and penetrationRate
 *     (m/s, positive when closing, finite) with def->dampingAlpha.  A point that does not
 *     overlap (p->penetration <= 0) gives the zero contact (N = a = b = 0) and a zero-filled
 *     shape (its C = 0 marks it as not computed) without looking at its curvatures;
 *   WR_HERTZ_LOAD_FORCE: wrHertzAtForce at def->N (penetrationRate is not read).
 * shape (may be NULL) receives the ellipse's shape (A, B, e, a/b, ...).  For the creep forces
 * (wrCreepDef of wr_creep.h) take a = c->a, b = c->b, N = c->N; Kalker's coefficients need
 * a/b and nu.  Bit-identical to the chain of the calls named above.  The yawed wheelset's
 * cross curvature and the roll of the axle in the wheel's curvature cos(contactAngle)/
 * rollingRadius are neglected (as in wrHertzCurvatures).  Errors: WR_EINVAL for a def not
 * made by wrDefaultHertzContactDef, a bad field (named as wrHertzContactDef.field), a NULL p
 * or c, and the errors of those calls (a conformal point: A or B <= 0). */
wrStatus wrHertzAtContact(const wrHertzContactDef *def, const wrContactPoint *p,
                          double penetrationRate, wrHertzShape *shape, wrHertzContact *c, char *err,
                          size_t errSize);

#ifdef __cplusplus
}
#endif
#endif
