/* railode.h - the ODE glue of railode: the front door of plugin/.
 *
 * This module couples ODE's rigid bodies (vehicle, pantograph) with the ANCF catenary
 * (ancf.h) and the wheel-rail contact library (wr_*.h).  Names carry the prefix ro.
 * Units SI throughout; the world frame has x along the track, y to the left, z up.
 *
 * It follows CONTRIBUTING.md like the two libraries: a fallible call returns an roStatus and
 * ends with (char *err, size_t errSize), a caller-owned buffer (may be NULL) that receives
 * one line naming what failed; RO_ERR_MAX is the recommended size. */
#ifndef RAILODE_H
#define RAILODE_H

#include <stddef.h>

#include <ode/ode.h>

#include "ancf_catenary.h"
#include "ro_stats.h"
#include "ro_status.h"
#include "ro_strip.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Maps a spring k [N/m], [0, inf), and damper c [N s/m], [0, inf), acting over an ODE step
 * h [s], (0, inf), onto ODE's constraint softness: ERP = h k / (h k + c), CFM = 1 / (h k + c)
 * (ODE manual, "Joint error and the error reduction parameter").  erp and cfm (either may
 * be NULL) are written on success only.  RO_EINVAL names the bad argument, or says that
 * k = c = 0 (a free joint, which no softness represents). */
roStatus roSoftnessFromSpringDamper(double h, double k, double c, double *erp, double *cfm,
                                    char *err, size_t errSize);

/* Numerical or physical trouble that is not an error: the run goes on, the report or state
 * of the call carries the bit mask (1u << w), the stepper counts them
 * (roStepperWarningCount). */
typedef enum roWarning {
    /* a pantograph's speed is at or above RO_WAVE_SPEED_WARNING (0.8) times the contact
     * wire's wave speed sqrt(T / rhoA): the wire's response grows as 1 / (1 - (v/c)^2)
     * (Doppler stiffening) and reflections pile up; above c the physics of the contact
     * changes (a wave front ahead of the head no longer exists) */
    RO_WARN_NEAR_WAVE_SPEED = 0,
    /* a macro step of the catenary raised an ancfWarning (ancf.h): the step converged, but
     * needed more Newton corrections than usual or stagnated */
    RO_WARN_CATENARY_SOLVER = 1,
    /* a collector head is not under the contact wire (beyond the line's ends): no contact */
    RO_WARN_OFF_WIRE = 2,
    /* the wire touched the strip beyond its working width (on the edge or a horn): the force
     * pushes the wire outwards, the dewirement risk */
    RO_WARN_OUTSIDE_WORKING_WIDTH = 3,
    /* a wheel's contact search raised a wrWarning (wr_common.h): contact zones dropped
     * beyond WR_MAX_CONTACTS, or a yaw beyond the search's second-order form */
    RO_WARN_CONTACT_SEARCH = 4,
    /* the linear creep theory's force exceeded mu N (it does not saturate) */
    RO_WARN_CREEP_BEYOND_FRICTION = 5,
    /* a contact beyond the range of Hertz or Kalker's table: a near-conformal point whose
     * lateral relative curvature was raised to 1 % of the rolling one, or an ellipse a/b
     * outside [0.1, 10] taken at the nearest end with the same area (wheelrail.c) */
    RO_WARN_CONTACT_RANGE = 6,
    RO_WARN_COUNT
} roWarning;

/* The enum's name as text, e.g. "RO_WARN_OFF_WIRE" ("RO_WARN_UNKNOWN" outside the enum). */
const char *roWarningName(roWarning w);

/* The speed ratio v / c at which RO_WARN_NEAR_WAVE_SPEED is raised [choice]: at 0.8 c the
 * dynamic amplification 1 / (1 - (v/c)^2) of a string under a moving load is 2.8 (0.57 c,
 * EN 50318's 250 km/h: 1.5; 0.68 c, its 300 km/h: 1.9). */
#define RO_WAVE_SPEED_WARNING 0.8

/* ---------------------------------------------------------------------------------------
 * Pantograph: N lumped masses ("levels") stacked above a base, each an ODE body that slides
 * along the base's vertical axis (an ODE slider joint), joined level to level and the last
 * level to the base by a linear spring and a viscous damper.  Level 0 is the collector head
 * (it carries the strip that touches the contact wire); the EN 50318 model has two levels
 * (head and articulation frame, en50318.md), three-level models (the 2015 benchmark) are a
 * definition away.  A static uplift force acts on one level and an optional aerodynamic
 * force a + b v^2 on another; both react on the base.
 *
 * Static state.  The springs carry a preload so that the pantograph is in equilibrium at
 * its static positions when the head presses on the wire with the static contact force
 * F0 = upliftForce + aeroA + aeroB v^2 (minus the levels' weights when weight = 1): the
 * static contact force does not depend on the spring rates or on how far the head stands
 * above the base (as for a real pantograph, whose static force is set by its uplift
 * mechanism).  The static positions: the head's working surface at headHeight, the levels
 * evenly spaced between it and the base.
 *
 * Base.  Either a kinematic carrier (an ODE kinematic body the pantograph creates, moving
 * forward at constant speed: the EN 50318 case), or a point of an ODE body (the roof of a
 * car body): the spring, damper, uplift and aerodynamic forces then react on that body. */
#define RO_PANTOGRAPH_MAX_LEVELS 4

typedef enum roPantographBase {
    RO_BASE_CARRIER = 0, /* a kinematic carrier at constant speed (EN 50318) */
    RO_BASE_BODY = 1     /* a point of the caller's ODE body (roof mounting point) */
} roPantographBase;

/* The head-wire contact (roPantographDef.contact.mode), between the collector head and the
 * contact wire point under the head's x: along z with RO_GEOMETRY_PLANAR, along the strip's
 * normal with RO_GEOMETRY_STRIP (vertical on the working surface; the wire, planar, takes
 * the vertical part); the bilateral joint always along z.  The force on the head and its
 * reaction on the wire are the same numbers (impulse balance to round-off).  The
 * penetration rate (damping, the joints' surface motion) is the head's vertical velocity
 * against that of the wire's surface under the moving head: the wire point's own velocity
 * plus its slope times the head's speed along it. */
typedef enum roContactMode {
    /* unilateral penalty: F = max(0, k d + c d'), d the penetration [m]; applied to the head
     * with dBodyAddForce at each ODE sub-step, explicit on both sides (en50318.md) */
    RO_CONTACT_PENALTY = 0,
    /* an ODE contact joint created at each sub-step while d > 0, its softness ERP/CFM from
     * k and c (roSoftnessFromSpringDamper), the wire's vertical velocity as the contact's
     * surface motion (dContactMotionN); its force, read back with dJointFeedback, goes to
     * the wire: implicit on the head side, unilateral (lambda >= 0) */
    RO_CONTACT_ODE_JOINT = 1,
    /* bilateral sliding joint (the seed paper's: contact is never lost, the force may be
     * negative): an ODE linear-motor row along z with unlimited force, whose target velocity
     * and softness make it the same spring-damper k, c as the two modes above, without the
     * unilateral limit */
    RO_CONTACT_BILATERAL = 2
} roContactMode;

/* How the head sees the wire during the ODE sub-steps of one catenary macro step (the wire
 * is advanced once per macro step, after the sub-steps: an explicit staggered coupling). */
typedef enum roWirePrediction {
    /* the wire point under the head at the macro step's start, moved on by its velocity
     * there times the time elapsed in the step: z(t) = z_n + v_n (t - t_n) [choice] */
    RO_WIRE_EXTRAPOLATE = 0,
    /* the wire point under the head as it was at the macro step's start (zero-order hold) */
    RO_WIRE_HOLD = 1
} roWirePrediction;

/* Where the head touches the wire (roPantographDef.contact.geometry). */
typedef enum roContactGeometry {
    /* the wire (a capsule: its position and tangent at the head's x from the ANCF state, its
     * lateral position from the catenary's stagger) against the collector strip (a convex
     * solid with working surface and horns, roPantographDef.strip), computed with libccd
     * (ro_strip.h): gives the lateral contact position on the strip and the horns' slope
     * [choice]; on the working surface of a level head it is the planar law below */
    RO_GEOMETRY_STRIP = 0,
    /* the planar EN 50318 law: penetration = head height - (wire centre height - wireRadius)
     * at the head's x, force vertical */
    RO_GEOMETRY_PLANAR = 1
} roContactGeometry;

/* The contact's parameters (a plain value inside roPantographDef). */
typedef struct roContactParams {
    roContactMode mode; /* RO_CONTACT_PENALTY [1] (EN 50318: unilateral penalty) */
    double stiffness;   /* k [N/m], (0, 1e9]; 50 000 [1] en50318.md */
    double damping;     /* c [N s/m], [0, 1e6]; 0 [1] (no damping in the standard) */
    /* radius of the contact wire [m], (0, 0.05]: the head touches the wire's underside, its
     * centre line (the ANCF nodes) minus this; RO_CONTACT_WIRE_RADIUS = 6.91 mm [choice],
     * the round wire of the reference's 150 mm^2 (ro_strip.h); it shifts the static head
     * height only */
    double wireRadius;
    roContactGeometry geometry; /* RO_GEOMETRY_STRIP [choice] */
} roContactParams;

typedef struct roPantographDef {
    int levelCount; /* levels, [1, RO_PANTOGRAPH_MAX_LEVELS]; 2 [1] (EN 50318) */
    /* mass of level i [kg], (0, 1e4]; level 0 is the collector head: 7.2, 15 [1] */
    double mass[RO_PANTOGRAPH_MAX_LEVELS];
    /* spring between level i and level i + 1, the last level's to the base [N/m], [0, 1e9];
     * 4200 (head to frame), 50 (frame to roof) [1] */
    double stiffness[RO_PANTOGRAPH_MAX_LEVELS];
    /* damper beside spring i [N s/m], [0, 1e6]; 10, 90 [1] */
    double damping[RO_PANTOGRAPH_MAX_LEVELS];
    double upliftForce; /* static uplift force [N], [0, 1e4]; 120 [1] (seed; 110.5 elsewhere) */
    int upliftLevel;    /* level it acts on, [0, levelCount); 1, the frame [1] */
    double aeroA;       /* aerodynamic uplift a + b v^2: a [N], [-1e4, 1e4]; 0 [1] (none in
                           the reference case) */
    double aeroB;       /* b [N s^2/m^2], [-10, 10]; 0 [1] */
    int aeroLevel;      /* level it acts on, [0, levelCount); 0 [choice] */
    /* 0: the levels ignore ODE's gravity, so upliftForce is the net static contact force
     * with the weights already balanced, as EN 50318 states the static force [1]; 1: the
     * world's gravity acts on the levels too (F0 above loses their weight) */
    int weight;
    roPantographBase base; /* RO_BASE_CARRIER [1] (EN 50318) */
    /* RO_BASE_CARRIER: the head's track position at t = 0 [m], finite; 0 [choice]: the
     * line's start (an EN 50318 run starts at the first support of its 10 spans) */
    double startX;
    /* RO_BASE_CARRIER: forward speed [m/s], [0, 250]; 250 km/h = 69.444 m/s [2] */
    double speed;
    double y; /* RO_BASE_CARRIER: lateral position of the centre line [m], [-5, 5]; 0
                 [choice]: on the track's centre line */
    /* static height of the head's working surface [m], finite, or NaN (default): the head
     * is placed on the wire at the start, pressed in by the static force (the run starts in
     * static contact); a given height must not start the head above the wire's underside by
     * more than twice the static penetration F0/k, nor lower than RO_HEAD_MAX_GAP below it
     * (when it is under the wire at all) */
    double headHeight;
    /* RO_BASE_CARRIER: height of the carrier [m], finite, below the head; 4.0 [choice]: it
     * only spaces the levels (springs are preloaded to the static state) */
    double baseHeight;
    dBodyID mountBody;       /* RO_BASE_BODY: the body it stands on (borrowed); NULL */
    double mountPoint[3];    /* RO_BASE_BODY: point of mountBody under the centre line, body
                                frame [m]; 0 (the body's centre: the vehicle gives its
                                roof point) */
    roContactParams contact; /* the head-wire contact */
    roStripDef strip;        /* the collector strip (RO_GEOMETRY_STRIP): roDefaultStripDef() */
    const char *name;        /* for messages (copied), may be NULL; "pantograph" */
    int cookie;              /* set by roDefaultPantographDef; do not change */
} roPantographDef;

/* The largest gap [m] a given headHeight may leave below the wire's underside at the start
 * (a head farther below is a definition error, not a loss of contact) [choice]. */
#define RO_HEAD_MAX_GAP 0.5

/* The EN 50318:2002 two-mass pantograph on a carrier at 250 km/h (en50318.md). */
roPantographDef roDefaultPantographDef(void);

/* Checks a definition alone (no ODE call); RO_EINVAL names the first bad field. */
roStatus roPantographDefValidate(const roPantographDef *def, char *err, size_t errSize);

typedef struct roPantograph roPantograph;

/* The state of a pantograph after the last macro step (roPantographGetState). */
typedef struct roPantographState {
    double time;                                  /* [s] */
    double x;                                     /* track position of the head's centre line [m] */
    double headHeight;                            /* height of the working surface [m] */
    double headVelocity;                          /* vertical velocity of the head [m/s] */
    double levelHeight[RO_PANTOGRAPH_MAX_LEVELS]; /* z of each level's body [m] */
    double levelVelocity[RO_PANTOGRAPH_MAX_LEVELS]; /* vertical velocities [m/s] */
    /* contact force on the wire, upward [N]: the mean over the last macro step (the
     * impulse the wire received divided by the macro step) */
    double contactForce;
    double contactForceLast; /* at the last ODE sub-step [N] */
    double penetration;      /* at the last sub-step [m]; negative: a gap */
    double wireHeight;       /* the wire's underside under the head as the head saw it at the
                                last sub-step [m] (NaN off the wire) */
    int contactSubSteps;     /* sub-steps of the last macro step with a nonzero force */
    /* where the wire touched the strip at the last sub-step in contact: head frame y [m]
     * (0 = centre line; RO_GEOMETRY_PLANAR: the wire's lateral offset from the head's centre
     * line), and whether that was beyond the working width (the dewirement risk) */
    double contactLateral;
    int onHorn;
    double headImpulse; /* total vertical impulse the contact gave the head [N s] */
    double wireImpulse; /* total upward impulse the wire received [N s] */
    unsigned warnings;  /* bit mask (1u << roWarning) of the last macro step */
} roPantographState;

/* The EN 50318 run's extra spans at each end of the 10-span line [choice] (en50318.md:
 * "enough extra length outside the analysed spans that end reflections do not reach the
 * analysis section"): a wave the head sends backwards at the start is reflected at the
 * line's left end, e behind the start, and catches up with the head at t = 2 e / (c - v)
 * (c = 121.7 m/s the contact wire's wave speed); the head leaves the analysis section
 * (spans 5 and 6) at t = 360 m / v, so e > 180 m (c - v) / v: 136 m at 250 km/h, 83 m at
 * 300 km/h; the waves it sends forwards return from the right end after the section
 * without extra spans.  3 spans = 180 m.  The head starts at the first support of the 10
 * spans and runs to the last. */
#define RO_EN50318_EXTRA_SPANS 3

/* ---------------------------------------------------------------------------------------
 * Suspension elements: a linear spring-damper between an attachment point of body1 and one
 * of body2 (or a fixed point of the world: body2 NULL), with a stiffness and a damping per
 * axis of the element's frame, which moves with body1, and optionally rotational ones about
 * the same axes.  The primary suspension is one element per axle box (axle box - bogie
 * frame), the secondary one per side (bogie - car body); a yaw damper is an element with a
 * damping along one axis only, an anti-roll bar one with a rotational stiffness about its x
 * axis only (the presets below).  Each element is a force producer of the stepper: it adds
 * its forces before every ODE sub-step.
 *
 * Law (RO_SPRING_LINEAR), for each element axis i (unit e_i, world frame):
 *     d_i  = e_i . (p2 - p1)                     p1, p2 the attachment points (world)
 *     d_i' = e_i . (v2 - v1 - w1 x (p2 - p1))    the rate seen from body1's frame
 *     f_i  = preload_i - stiffness_i (d_i - nominal_i) - damping_i d_i'
 * f = sum f_i e_i is the force on body2 (f_i > 0 pushes point2 along +e_i, away from point1
 * when d_i > 0); body1 takes -f.  Both forces act along one line, through the point
 * p1 + forceAt (p2 - p1), so the element adds no net force or moment to the system (linear
 * and angular momentum are conserved); each body takes the moment of the force about its
 * attachment point that this line implies.  The rotational part: theta, the rotation
 * vector (about the element axes) of body2's orientation relative to body1's, measured
 * from that relative orientation when the element was added; the torque on body2 about e_i
 * is -rotStiffness_i theta_i - rotDamping_i theta_i' (theta_i' = e_i . (w2 - w1)), body1
 * takes the opposite (for small rotations; a large relative rotation mixes the axes).
 *
 * Static state.  A vehicle sits at its design height whatever the stiffness when each
 * element carries its static load as preload at its nominal length: place the bodies at
 * their design positions, then add the elements with nominalFromPlacement = 1 and the
 * static forces as preloads (a soft spring would otherwise sag by the load over its rate:
 * a metre for the seed's primary springs).
 *
 * Typical use, a primary spring over the left front axle box (bodies already placed):
 *     roSuspensionDef d = roDefaultSuspensionDef();
 *     d.body1 = axle; d.body2 = bogie;       the axle box below, the frame above: d_z > 0
 *     d.point1[1] = 1.0; d.point2[0] = 1.28; d.point2[1] = 1.0; d.point2[2] = -0.2;
 *     d.preload[2] = load;                   the static force [N] the spring carries
 *     roStepperAddSuspension(st, &d, &spring, err, sizeof err);
 *     ... roStepperStep ... roSuspensionGetState(spring, &s);
 *     roStepperDestroy(st);                  frees the element too
 *
 * The element is a plain value the stepper reads at each sub-step; a nonlinear law (bump
 * stops, force tables) is a new roSpringLaw whose f_i replaces the linear one. */

/* The largest distance [m] of an attachment point from its body's centre of mass, and the
 * largest length |p2 - p1| of an element when it is added [choice]: half a 26 m car body is
 * 13 m; a point farther than this is taken for a point outside the body (a unit mistake). */
#define RO_SUSPENSION_MAX_ARM 20.0

typedef enum roSpringLaw {
    RO_SPRING_LINEAR = 0 /* f_i above; nonlinear laws (bump stops, tables) later */
} roSpringLaw;

typedef struct roSuspensionDef {
    /* the two bodies (borrowed: must outlive the element; the element adds forces to them):
     * body1 an ODE body of the stepper's world, not NULL; body2 another one, or NULL for
     * the ground (a fixed point of the world) */
    dBodyID body1, body2;
    /* attachment point on body1, body1's frame [m], within RO_SUSPENSION_MAX_ARM of its
     * centre of mass; 0 */
    double point1[3];
    /* attachment point on body2, body2's frame [m] (within RO_SUSPENSION_MAX_ARM of its
     * centre of mass), or the world point when body2 is NULL; 0 */
    double point2[3];
    /* the element's frame in body1's frame: row i is axis e_i, a rotation matrix
     * (orthonormal rows to 1e-9, right-handed); identity */
    double axes[9];
    /* translational stiffness along each axis [N/m], [0, 1e10]; roDefaultSuspensionDef:
     * 0, 0, 50 000 (the seed paper's primary vertical spring, vehicle.md; it gives no
     * other direction) */
    double stiffness[3];
    /* translational damping along each axis [N s/m], [0, 1e8]; 0, 0, 10 000 (the seed's
     * primary vertical damper) */
    double damping[3];
    /* force f_i [N] at the nominal displacement, at rest, [-1e8, 1e8]: the static load;
     * 0 (set by the vehicle builder from the static forces) */
    double preload[3];
    /* 1: nominal = d when the element is added (the bodies' placement is the design
     * position: f = preload there); 0: nominal[] as given; 1 [choice] */
    int nominalFromPlacement;
    /* nominal displacement d at which f = preload [m], each within +-RO_SUSPENSION_MAX_ARM
     * (used when nominalFromPlacement is 0); 0 */
    double nominal[3];
    /* rotational stiffness about each axis [N m/rad], [0, 1e10]; 0 */
    double rotStiffness[3];
    /* rotational damping about each axis [N m s/rad], [0, 1e8]; 0 */
    double rotDamping[3];
    /* where the line of action crosses the segment from point1 (0) to point2 (1), [0, 1];
     * 1 [choice]: through point2, the force is then the gradient of the spring's energy
     * (the frame turns with body1, which takes the moment f x (p2 - p1)), so an undamped
     * element neither creates nor loses energy; 0.5 shares that moment as a coil spring
     * clamped at both ends does in shear, 0 gives it to body2, but neither is a gradient
     * when body1 turns: an undamped pair spinning at 1 rad/s gained 26 % energy in 12 s
     * with 0.5 (tests/plugin/test_suspension.c; 1: 7e-4, ODE's bounded O(h) error) */
    double forceAt;
    roSpringLaw law;  /* RO_SPRING_LINEAR */
    const char *name; /* for messages (copied), may be NULL; "suspension" */
    int cookie;       /* set by the Default functions below; do not change */
} roSuspensionDef;

/* A primary element (axle box - bogie frame) with the seed's vertical rates (above). */
roSuspensionDef roDefaultSuspensionDef(void);
/* A secondary element (bogie - car body, one per side): 86 000 N/m and 30 000 N s/m along
 * z (the seed paper's secondary vertical spring and damper, vehicle.md), 0 elsewhere. */
roSuspensionDef roDefaultSecondarySuspensionDef(void);
/* A yaw damper: a damper along the element's x axis (longitudinal, between bogie and car
 * body at a lateral offset), no stiffness.  damping[0] is NaN: the caller gives the rate
 * (a vehicle's datum; no source of the seed gives one). */
roSuspensionDef roDefaultYawDamperDef(void);
/* An anti-roll bar: a rotational stiffness about the element's x axis (the roll axis, along
 * the track) between bogie and car body, no translational stiffness.  rotStiffness[0] is
 * NaN: the caller gives the rate [N m/rad] (a vehicle's datum). */
roSuspensionDef roDefaultAntiRollBarDef(void);

/* Checks a definition alone (no ODE call: bodies are checked for NULL and equality only);
 * RO_EINVAL names the first bad field. */
roStatus roSuspensionDefValidate(const roSuspensionDef *def, char *err, size_t errSize);

typedef struct roSuspension roSuspension;
typedef struct roStepper roStepper;

/* What an element does (roSuspensionGetState, roSuspensionEvaluate); element frame unless
 * named World. */
typedef struct roSuspensionState {
    double time;            /* start of the ODE sub-step these forces acted over [s] */
    double displacement[3]; /* d [m] */
    double deflection[3];   /* d - nominal [m] */
    double velocity[3];     /* d' [m/s] */
    double force[3];        /* f on body2 [N] (body1 takes -f) */
    double forceWorld[3];   /* f in the world frame [N] */
    double forcePoint[3];   /* a world point of the line of action [m] */
    double rotation[3];     /* theta [rad] */
    double rotationRate[3]; /* theta' [rad/s] */
    double torque[3];       /* on body2 [N m] (body1 takes the opposite) */
    double torqueWorld[3];  /* the torque in the world frame [N m] */
} roSuspensionState;

/* Adds an element to the stepper (before its start; ESTATE after): validated, then the
 * bodies' world checked against the stepper's and the element's length against
 * RO_SUSPENSION_MAX_ARM, the nominal displacement and orientation measured from the
 * bodies' placement now.  *out (not NULL) belongs to the stepper, like everything added to
 * it: roStepperDestroy frees it.  On failure *out is NULL and the stepper is as it was. */
roStatus roStepperAddSuspension(roStepper *st, const roSuspensionDef *def, roSuspension **out,
                                char *err, size_t errSize);
/* The forces of the last ODE sub-step (after a macro step: the last sub-step of it; before
 * the first step: what the element gives at its placement, time NaN).  NULL s: zeros. */
void roSuspensionGetState(const roSuspension *s, roSuspensionState *out);
/* What the element would give for the bodies' state now (no force is added; time NaN). */
void roSuspensionEvaluate(const roSuspension *s, roSuspensionState *out);
/* Its definition as resolved when added (name copied, nominal as measured). */
const roSuspensionDef *roSuspensionGetDef(const roSuspension *s);

/* ---------------------------------------------------------------------------------------
 * Stepper: the one place that advances the whole model.  One macro step H = the catenary
 * integrator's h; inside it subSteps ODE steps h_ode = H / subSteps, each preceded by every
 * force producer in a fixed order (pantographs' springs, uplift and aerodynamic forces,
 * then their contacts) and followed by their reading of the step (the ODE joints'
 * feedback); then the catenary's implicit step under the impulses of the sub-steps, each
 * applied at the wire point where it acted.  The model (world, catenary) belongs to the
 * caller; the stepper owns the pantographs added to it and the catenary's integrator. */
typedef struct roStepperDef {
    /* the catenary's integrator; its h is the macro step H [s]: 1e-3 [choice, en50318.md
     * lessons]; scheme ANCF_SCHEME_MODIFIED_NEWTON [choice]: the fast scheme, whose
     * difference from the reference is in the convergence table of stepper.c */
    ancfDynamicsDef catenary;
    int subSteps;                /* ODE steps per macro step, [1, 10000]; 10 (0.1 ms) [choice] */
    roWirePrediction prediction; /* RO_WIRE_EXTRAPOLATE [choice] */
    int cookie;                  /* set by roDefaultStepperDef; do not change */
} roStepperDef;

roStepperDef roDefaultStepperDef(void);

typedef struct roStepper roStepper;

/* Creates a stepper for the caller's ODE world (borrowed: must outlive the stepper; the
 * caller sets its gravity and owns its bodies) and catenary (borrowed, may be NULL for a
 * model without wires; the stepper integrates its mesh from the state it has when the
 * stepper starts).  dInitODE2 must have been called.  It sets two contact parameters of the
 * world, which the head's ODE contact joint relies on: the contact surface layer 0 (the
 * joint's depth is the penetration itself) and no cap on the correcting velocity
 * (dWorldSetContactMaxCorrectingVel infinity); a caller who changes them afterwards changes
 * RO_CONTACT_ODE_JOINT's law.  On failure *out is NULL. */
roStatus roStepperCreate(dWorldID world, ancfCatenary *catenary, const roStepperDef *def,
                         roStepper **out, char *err, size_t errSize);
/* Frees the stepper, what was added to it (pantographs with their ODE bodies and joints,
 * wheelsets' contact objects, suspension elements) and the catenary's integrator; not the world,
 * the catenary or the caller's bodies.  NULL is a no-op. */
void roStepperDestroy(roStepper *st);

/* Adds a pantograph (its ODE bodies are created in the stepper's world); *out (may be NULL)
 * is owned by the stepper.  ESTATE once the stepper has started. */
roStatus roStepperAddPantograph(roStepper *st, const roPantographDef *def, roPantograph **out,
                                char *err, size_t errSize);

/* Starts the run (done by the first roStepperStep when not called): the catenary's static
 * state under the static contact forces of the pantographs at their start positions (a
 * static solve), each head seated on the wire in it (headHeight NaN) or checked against it,
 * the springs' preloads, the catenary's integrator.  The run starts in static equilibrium.
 * A failed start (a head above or far below the wire, a static solve that fails) leaves a
 * stepper that refuses to start or step again (ESTATE): build a new model. */
roStatus roStepperStart(roStepper *st, char *err, size_t errSize);

/* Advances the model by one macro step.  On failure (ENAN: a NaN in a body or the wire;
 * the catenary's ENOCONV/ESINGULAR/ENAN) err gives the time, the place and the likely cause;
 * the model is then not to be stepped further (ESTATE). */
roStatus roStepperStep(roStepper *st, char *err, size_t errSize);

/* A rigid contact wire instead of (or without) a catenary: fn(user, x, t, &z, &vz) gives
 * the height z [m] of the wire's centre line above track position x [m] at time t [s] and
 * its vertical velocity vz [m/s] (the head touches z - wireRadius).  It carries every
 * contact force without moving (the pantograph-alone cases: static force, frequency
 * response).  NULL fn removes it.  EINVAL with a catenary; ESTATE once started. */
typedef void (*roRigidWireFn)(void *user, double x, double t, double *z, double *vz);
roStatus roStepperSetRigidWire(roStepper *st, roRigidWireFn fn, void *user, char *err,
                               size_t errSize);

double roStepperTime(const roStepper *st);      /* time of the last macro step [s] */
double roStepperMacroStep(const roStepper *st); /* H [s] (NaN for NULL) */
int roStepperPantographCount(const roStepper *st);
roPantograph *roStepperPantograph(roStepper *st, int i); /* NULL when out of range */
/* The catenary's integrator (NULL before the start or without a catenary), for its
 * counters; the stepper alone steps it. */
ancfDynamics *roStepperCatenaryDynamics(roStepper *st);
/* How many macro steps raised w since the start in a pantograph or the catenary (-1 for
 * NULL or w out of range); a wheelset counts its own (roWheelsetWarningCount). */
long roStepperWarningCount(const roStepper *st, roWarning w);
/* Wall time [s] spent since the start in: the catenary's steps, dWorldStep, the force
 * producers and contacts (the coupling).  Any may be NULL. */
void roStepperTimings(const roStepper *st, double *catenary, double *ode, double *coupling);
/* The coupling's wall time [s] since the start split by what the force producers are: the
 * pantographs (springs, uplift, contact), the wheel-rail contacts (geometry, Hertz, creep),
 * the suspension elements, and the rest (a vehicle's speed motor and bookkeeping); their
 * sum is the coupling time less the NaN checks.  Any may be NULL. */
void roStepperProducerTimings(const roStepper *st, double *pantograph, double *wheelRail,
                              double *suspension, double *other);

/* The pantograph's state after the last macro step. */
void roPantographGetState(const roPantograph *p, roPantographState *s);
/* Its definition as resolved at creation (name copied). */
const roPantographDef *roPantographGetDef(const roPantograph *p);
/* The static contact force F0 [N] (roPantographDef's comment). */
double roPantographStaticForce(const roPantograph *p);
/* The ODE body of level i (0: the head), NULL when out of range. */
dBodyID roPantographBody(const roPantograph *p, int level);

/* ---------------------------------------------------------------------------------------
 * Wheel-rail coupling: the wheels of an ODE wheelset body on the rails of a wrTrack.
 *
 * The wheelset is the caller's ODE body (mass, inertia, any joints): its position is the
 * centre of the axle (midway between the wheels' taping-line planes), its body y axis the
 * axle, left wheel at body +y.  It really spins about its axle; nothing about the motion is
 * prescribed.  Before every ODE sub-step (a force producer of the stepper), for each wheel:
 *   body pose -> the wheel's pose in its rail's frame at the wheel's track position
 *     (wrTrackRailFrames: the design rail plus that rail's irregularity there)
 *   -> the contact points (wrWheelRailContact: tread and flange, up to WR_MAX_CONTACTS)
 *   -> for each overlapping point the normal force of Hertz with Hunt-Crossley damping
 *     (wrHertzAtContact, explicit: the force of this sub-step's penetration and its rate)
 *   -> the creepages from the wheel material's velocity at the point (body velocity +
 *     omega x r, the rail at rest) -> the creep forces (creep.method: FASTSIM by default,
 *     linear, Polach, SHE)
 *   -> the force N n + Fx t1 + Fy t2 at the world contact point (dBodyAddForceAtPos) and
 *     the spin moment Mz n (dBodyAddTorque).
 * The integration of the normal contact, its sub-step convergence and the cost are in
 * wheelrail.c.  A run stops (roStepperStep returns the status, the message names the time,
 * the wheelset, the wheel and the likely cause) when a wheel leaves its rail
 * (RO_ENOCONTACT: no point of the wheel above its rail, its flange climbed over the rail
 * head, lifted more than liftLimit, turned beyond the search's range) or the state
 * diverges (RO_ENAN: a NaN or infinity in the body or the forces; RO_EUNSTABLE: a
 * penetration beyond maxPenetration); never by an ODE abort.
 *
 * Frames: world = track frame (x along the straight track, y left, z up).  Contact frame of a
 * point (wr_creep.h): t1 along the rail, n the contact normal (rail to wheel), t2 = n x t1. */
#include "wr_creep.h"
#include "wr_geometry.h"
#include "wr_hertz.h"
#include "wr_track.h"

typedef struct roWheelsetDef {
    /* wheel and rail profiles of both sides, borrowed (must outlive the wheelset): required */
    const wrProfile *wheel;
    const wrProfile *rail;
    /* the right wheel's and rail's when they differ, borrowed; NULL (default): as above */
    const wrProfile *wheelRight;
    const wrProfile *railRight;
    /* the track (its section, straight alignment and irregularity), borrowed: required */
    const wrTrack *track;
    /* the wheelset's geometry (flangeBackSpacing, tapingOffset, nominal radius r0 =
     * wheelRadius) and the search's resolution: wrDefaultGeometryDef() (S1002 wheelset,
     * r0 = 0.46 m, wheel_rail.md) */
    wrGeometryDef geometry;
    /* materials of wheel and rail and the contact damping (load must be
     * WR_HERTZ_LOAD_PENETRATION): wrDefaultHertzContactDef() (steel 210 GPa, 0.28) with
     * dampingAlpha = RO_WHEEL_DAMPING_ALPHA */
    wrHertzContactDef hertz;
    /* creep method and friction (method, G, nu, mu, FASTSIM grid; a, b and N are set at each
     * point): wrDefaultCreepDef() (FASTSIM 20 x 20, mu 0.3, G 82 GPa) */
    wrCreepDef creep;
    /* rolling speed below which creepages are taken at this speed [m/s], (0, 100]:
     * RO_WHEEL_CREEP_SPEED_MIN [choice] (wheelrail.c: creepage is undefined at standstill;
     * below it the creep force is a viscous law of the slip velocity) */
    double creepSpeedMin;
    /* a penetration beyond this stops the run (RO_EUNSTABLE) [m], (0, 0.01]: 1e-3 [choice]: ten
     * times the 0.1 mm approach of a 100 kN wheel load, 30 times its force (N ~ d^1.5) */
    double maxPenetration;
    /* a wheel whose smallest gap exceeds this has left its rail (RO_ENOCONTACT) [m],
     * (0, 0.5]: 0.03 [choice], above the S1002 flange height (28 mm) */
    double liftLimit;
    /* the contact evaluation in the time loop: 1 (default) the fast one (wr_fast.h: tables
     * of both profiles, equal forces to 5e-5 of the full search's over the test sweep,
     * 6-13x cheaper), 0 the full search (wrWheelRailContact), the reference; 1 [choice] */
    int fastContact;
    const char *name; /* for messages (copied), may be NULL: "wheelset" */
    int cookie;       /* set by roDefaultWheelsetDef; do not change */
} roWheelsetDef;

/* Hunt-Crossley damping factor of the default [s/m] [choice]: 5 s/m damps the ~130 Hz
 * bounce of a 1.8 t wheelset on its two Hertz contacts (9 kN each) by about 3 % of critical
 * (wheelrail.c); the track's own damping is not modelled. */
#define RO_WHEEL_DAMPING_ALPHA 5.0
/* creepSpeedMin's default [m/s] [choice], see wheelrail.c */
#define RO_WHEEL_CREEP_SPEED_MIN 1.0

/* Defaults as documented above; the profiles and the track are NULL (required). */
roWheelsetDef roDefaultWheelsetDef(void);
/* Checks a definition alone (no ODE call); RO_EINVAL names the first bad field. */
roStatus roWheelsetDefValidate(const roWheelsetDef *def, char *err, size_t errSize);

typedef struct roWheelset roWheelset;

/* Adds the wheel-rail contact of the ODE body `wheelset` (of the stepper's world;
 * borrowed: must outlive the wheelset) to the stepper's force producers, after those added
 * before.  The definition is validated completely before anything is built.  It sets the
 * body's finite rotation mode (dBodySetFiniteRotationMode 1, axis 0: full finite rotations,
 * ODE's remedy for fast-spinning bodies, wheelrail.c).  *out (may be NULL) is owned by the
 * stepper, like its pantographs: roStepperDestroy frees it (not the body, profiles or
 * track).  EINVAL (a bad def, NULL or foreign body), ESTATE once the stepper has started,
 * ENOMEM; on failure *out is NULL. */
roStatus roStepperAddWheelset(roStepper *st, dBodyID wheelset, const roWheelsetDef *def,
                              roWheelset **out, char *err, size_t errSize);

/* One contact point of a wheel at the last sub-step. */
typedef struct roWheelContact {
    double penetration;        /* normal overlap [m], > 0 in contact (< 0: a gap, no force) */
    double normalForce;        /* N [N], >= 0 (Hertz with damping) */
    double creepForce[2];      /* Fx along t1, Fy along t2: the rail's force on the wheel [N] */
    double spinMoment;         /* Mz about n [N m] */
    double xi, eta, phi;       /* creepages (wr_creep.h): -, -, 1/m; 0 without contact */
    double slipFraction;       /* of the creep method (wrCreepResult) */
    double contactAngle;       /* rad (wrContactPoint) */
    double rollingRadius;      /* m */
    double a, b;               /* Hertz semi-axes along t1 and t2 [m], 0 without contact */
    double wheelS;             /* position on the wheel: profile coordinate [m] (wr_profile.h) */
    double railU;              /* position on the rail: profile coordinate [m] */
    double railY, railZ;       /* position in the rail frame (wr_geometry.h) [m] */
    double position[3];        /* world position [m] */
    double t1[3], t2[3], n[3]; /* the contact frame, world components */
} roWheelContact;

/* The contact angle [rad] above which a contact point is on the flange (roWheelState.flange):
 * 0.35 (20 deg) [choice: S1002 on 60E1 1:40 has tread contact angles below 0.1 rad and
 * jumps to the flange root above 0.4 rad (the conicity tool's contact-angle function), so
 * any value between separates them on the usual profile pairs] */
#define RO_FLANGE_CONTACT_ANGLE 0.35

/* One wheel at the last sub-step (roWheelsetGetWheel). */
typedef struct roWheelState {
    double time; /* start of the last sub-step [s] */
    int n;       /* contact points found, 0 .. WR_MAX_CONTACTS (in contact or not) */
    roWheelContact pt[WR_MAX_CONTACTS];
    double force[3]; /* total force of the rail on the wheel, world [N] */
    /* Y: the lateral force of the rail on the wheel along the rail frame's t2, positive
     * toward the track centre (a flange force); Q: its part along the rail frame's normal
     * (the wheel load) [N]; yq = Y / Q (NaN when Q <= 0) */
    double Y, Q, yq;
    double minGap;     /* the wheel's smallest gap [m] (negative: overlap) */
    int flange;        /* 1 when a point in contact (penetration > 0) has a contact angle
                          above RO_FLANGE_CONTACT_ANGLE: the wheel runs on its flange */
    unsigned warnings; /* bit mask (1u << roWarning) of the last sub-step */
} roWheelState;

/* The state of the wheel of `side` after the last sub-step (zeros before the first). */
void roWheelsetGetWheel(const roWheelset *ws, wrSide side, roWheelState *s);
/* How many sub-steps raised w on either wheel (-1 for NULL or w out of range). */
long roWheelsetWarningCount(const roWheelset *ws, roWarning w);
/* Wall time [s] spent in this wheelset's contact (both wheels, search to forces) and the
 * number of wheel evaluations (two per sub-step); either may be NULL. */
void roWheelsetTimings(const roWheelset *ws, double *seconds, long *wheelEvaluations);
/* The body, as given. */
dBodyID roWheelsetBody(const roWheelset *ws);

/* ---------------------------------------------------------------------------------------
 * Vehicle builder: one car body on two bogies on four wheelsets, made in the stepper's
 * world from a definition.  Seven ODE bodies (car body, bogie 0 and 1, wheelsets 0..3;
 * bogie 0 and wheelsets 0, 1 lead, at +x), each with its mass and its inertia tensor about
 * its own axes (x along the track, y left, z up; wheelset: y the axle); the wheel-rail
 * contact of each wheelset (roStepperAddWheelset with def.wheelset); the primary suspension
 * (one element per axle box, bogie - wheelset, through the axle box on the axle line, so
 * that the spin moves no attachment point) and the secondary one (one element per side,
 * bogie - car body, at secondaryHeight); yaw dampers and anti-roll bars when their rates
 * are nonzero.
 *
 * Static state: the bodies are placed at their static positions (car body and bogies at
 * their design heights above the rail top, the wheelsets at the rigid-contact height of
 * wrWheelsetEquilibrium lowered by the Hertz approach under their static wheel load) and
 * each element carries its static force as preload at its placement (statically
 * determinate: secondary per side m_c g / 4, primary per axle box (m_c / 2 + m_b) g / 4,
 * wheel (m_c / 2 + m_b) g / 4 + m_w g / 2), so the vehicle starts in equilibrium whatever
 * the stiffness.  g is the world's gravity (along -z; 0 gives no preload).
 *
 * Typical use:
 *     roVehicleDef d = roDefaultVehicleDef();    or roSeedVehicleDef()
 *     d.wheelset.wheel = s1002; d.wheelset.rail = uic60; d.wheelset.track = track;
 *     roStepperAddVehicle(st, &d, &veh, err, sizeof err);
 *     ... roStepperStep ... roVehicleBody(veh, RO_VEHICLE_CAR_BODY) ...
 *     ... roVehicleGetState(veh, &state) ...      bodies, wheels, elements, motor force
 *     roStepperDestroy(st);                      the vehicle belongs to the stepper
 * The speed motor (speedControl) acts along the world's x: a straight track along x (a
 * curved track needs the motor's axis to follow the track's tangent, not done). */

typedef struct roVehicleDef {
    /* masses [kg], (0, 1e6] */
    double carBodyMass;  /* 32 000 (Manchester benchmark vehicle 1, vehicle.md) */
    double bogieMass;    /* 2 615 (Manchester) */
    double wheelsetMass; /* 1 813 (Manchester) */
    /* principal moments of inertia about the body's x (roll), y (pitch; a wheelset's spin),
     * z (yaw) axes through its centre of mass [kg m^2], (0, 1e9] */
    double carBodyInertia[3];  /* 5.68e4*, 1.97e6, 1.97e6* (Manchester; * recalled) */
    double bogieInertia[3];    /* 1 722*, 1 476, 3 067* (Manchester; * recalled) */
    double wheelsetInertia[3]; /* 1 120*, 112*, 1 120* (Manchester; * recalled) */
    double bogieSpacing; /* distance between the bogie centres [m], (0, 40]; 19 (Manchester) */
    double wheelbase;    /* distance between the wheelsets of a bogie [m], (0, 10]; 2.56
                            (Manchester) */
    /* heights of the centres of mass above the rail top [m] [choice: not in the sources;
     * they set only where the bodies sit and the suspension's lever arms]: car body (1, 4],
     * 1.8 [choice, a typical coach]; bogie (r0, carBodyHeight), 0.6 [choice] */
    double carBodyHeight;
    double bogieHeight;
    /* the car body's envelope, for the check of its attachment points (roof point, secondary
     * and yaw damper seats) [m]: length (0, 60], 26 [choice: 19 m between the bogies plus two
     * 3.5 m overhangs]; width (0, 5], 2.9 [choice, UIC loading gauge]; roof height above the
     * rail top (carBodyHeight, 6], 3.9 [choice] */
    double carBodyLength, carBodyWidth, roofHeight;
    /* lateral half-spacing of the axle boxes (primary elements) [m], (0, 1.25]: 1.0 [choice,
     * a standard-gauge axle box]; beyond 1.25 m the point lies outside the wheelset */
    double primaryHalfSpacing;
    /* primary stiffness per axle box along x, y, z [N/m], [0, 1e10]: 31.4e6*, 3.88e6*,
     * 1.22e6 (Manchester; * recalled; 1.20e6 vertical in one source) */
    double primaryStiffness[3];
    /* primary damping per axle box along x, y, z [N s/m], [0, 1e8]: 0, 0, 4 000 (Manchester) */
    double primaryDamping[3];
    /* lateral half-spacing of the secondary springs [m], (0, carBodyWidth / 2]: 1.0 [choice] */
    double secondaryHalfSpacing;
    /* height of the secondary springs' seats above the rail top [m], [bogieHeight,
     * carBodyHeight]: 0.6 [choice, at the bogie's centre of mass] */
    double secondaryHeight;
    /* secondary stiffness per side along x, y, z [N/m], [0, 1e10]: 1.6e5* [choice: as the
     * lateral], 1.6e5*, 4.3e5 (Manchester; * recalled) */
    double secondaryStiffness[3];
    /* secondary damping per side along x, y, z [N s/m], [0, 1e8]: 0, 32 000*, 20 000
     * (Manchester; * recalled) */
    double secondaryDamping[3];
    /* yaw damper per bogie side (longitudinal damper bogie - car body) [N s/m], [0, 1e8]:
     * 0 = none (default: no source gives one); at lateral half-spacing yawDamperHalfSpacing
     * [m], (0, carBodyWidth / 2]: 1.3 [choice] */
    double yawDamping;
    double yawDamperHalfSpacing;
    /* anti-roll bar per bogie (roll stiffness bogie - car body) [N m/rad], [0, 1e10]: 0 = none
     * (default) */
    double antiRollStiffness;
    /* the pantograph's mounting point on the roof, car body frame [m], inside the envelope
     * (|x| <= carBodyLength / 2, |y| <= carBodyWidth / 2, carBodyHeight + z in [0,
     * roofHeight]): (+bogieSpacing / 2, 0, roofHeight - carBodyHeight) [choice: above the
     * leading bogie, on the roof] */
    double roofPoint[3];
    double startX; /* track position x of the car body's centre at the start [m], finite; 0 */
    /* forward speed at the start [m/s], [0, RO_VEHICLE_SPEED_MAX]: 0 (at rest); every body moves at
     * it and the wheelsets spin at speed / rolling radius */
    double speed;
    /* the wheel-rail contact of every wheelset (profiles and track borrowed, given by the
     * caller: required): roDefaultWheelsetDef() (S1002 / 60E1 1:40 on 1435 mm, r0 0.46 m)
     * with creepSpeedMin 2 m/s [choice: the explicit creep force of a 55-65 kN wheel is
     * stable at the 0.1 ms sub-step above ~1.4 m/s, wheelrail.c] */
    roWheelsetDef wheelset;
    /* how the forward speed is kept during the run: RO_SPEED_HELD (default [choice]: a run
     * at a constant speed, the usual condition of a running-behaviour or current-collection
     * study) or RO_SPEED_FREE (the vehicle coasts, no traction).  Held: an ODE linear motor
     * joint (dJointCreateLMotor) between the car body and the world along the world's x,
     * target velocity `speed`, force bounded by tractionForceMax.  It constrains only the
     * car body's velocity along x (one row of the solver, no position term: the car body may
     * drift in x, and its lateral, vertical and angular motions are free); the bogies and
     * wheelsets are pulled through the suspension and roll by their creep forces, so in a
     * steady run the motor's force is the sum of the longitudinal creep forces (Newton along
     * x for the whole vehicle: F_motor + sum F_creep,x = d(P_x)/dt).  Why a motor on the car
     * body and not a torque on the axles: it holds the speed exactly (no controller gains),
     * it leaves the wheelsets' spin free (their creepages come from the contact alone), and
     * its force is the traction the run needs (roVehicleState.motorForce). */
    int speedControl;
    /* the bound of the motor's force, traction and braking [N], (0, 1e7]: 1.3e5 [choice: the
     * adhesion limit of the Manchester vehicle's weight, 0.3 x 44 482 kg x 9.81 = 131 kN: the
     * motor cannot ask more than dry wheels could transmit] */
    double tractionForceMax;
    /* a car body roll beyond this (its angle about the track's x axis, from the world z) stops
     * the run with RO_EUNSTABLE [rad], (0, 1.5]: 0.15 [choice: 8.6 deg, more than the 8 deg
     * of a tilting train's car body; no suspension of a non-tilting vehicle lets it roll a
     * third as far, so beyond it the vehicle is rolling over (the seed preset does, see
     * roSeedVehicleDef), and its results mean nothing] */
    double rollLimit;
    const char *name; /* for messages (copied), may be NULL: "vehicle" */
    int cookie;       /* set by the Default functions below; do not change */
} roVehicleDef;

/* The bound of roVehicleDef.speed and roVehicleSetSpeed [m/s]: 540 km/h, above any service
 * speed; it catches a speed given in km/h (250 read as m/s) */
#define RO_VEHICLE_SPEED_MAX 150.0

/* roVehicleDef.speedControl */
#define RO_SPEED_FREE 0
#define RO_SPEED_HELD 1

/* Manchester benchmark vehicle 1 (Iwnicki 1998), the values above (vehicle.md). */
roVehicleDef roDefaultVehicleDef(void);
/* The seed paper's vehicle (its Table 1, vehicle.md): car body 37 500 kg, bogie 3 825 kg,
 * wheelset 1 836 kg, bogie spacing 17.25 m, wheelbase 2.5 m, primary vertical 50 000 N/m /
 * 10 000 N s/m per axle box, secondary vertical 86 000 N/m / 30 000 N s/m per side; every
 * other value (inertias, lateral and longitudinal suspension, heights, wheel) from
 * roDefaultVehicleDef() (marked so in vehicle.c).  The seed's model is planar: in 3-D its soft
 * vertical springs at these spacings are unstable in roll (the roll stiffness 4 k_z b^2 of
 * the secondary, 344 kN m/rad, is below m_c g h = 441 kN m/rad, h the 1.2 m from the springs'
 * seats to the car body's centre of mass; the primary's 400 kN m/rad below the 503 kN m/rad of
 * the sprung masses over the axles): it stands in its symmetric equilibrium, and a roll
 * disturbance grows.  A run that rolls needs wider spacings, an anti-roll bar
 * (antiRollStiffness, secondary stage) and a roll-stiffer primary. */
roVehicleDef roSeedVehicleDef(void);
/* Checks a definition alone (no ODE call; the wheelset's fit to the track's gauge through
 * the contact library); RO_EINVAL names the first bad field. */
roStatus roVehicleDefValidate(const roVehicleDef *def, char *err, size_t errSize);

typedef struct roVehicle roVehicle;

/* roVehicleBody's `which` */
#define RO_VEHICLE_CAR_BODY 0
#define RO_VEHICLE_BOGIE(i) (1 + (i))    /* i = 0, 1 */
#define RO_VEHICLE_WHEELSET(i) (3 + (i)) /* i = 0 .. 3 */
#define RO_VEHICLE_BODY_COUNT 7

/* Builds the vehicle in the stepper's world (before its start; ESTATE after): validated
 * completely first (nothing is created for a bad definition), then the bodies, the wheel-
 * rail contacts and the suspension elements as above.  *out (not NULL) belongs to the
 * stepper; roStepperDestroy frees the contact and suspension objects (the ODE bodies are
 * the world's: dWorldDestroy frees them).  EINVAL (bad def, gravity not along -z, the
 * stepper without room for the vehicle's force producers), ESTATE, ENOMEM, ENOCONTACT (no
 * rigid contact of the wheelset on its track); on failure *out is NULL and the stepper is
 * as it was, except after a failure of ODE or memory midway, which leaves it broken
 * (ESTATE on the next step). */
roStatus roStepperAddVehicle(roStepper *st, const roVehicleDef *def, roVehicle **out, char *err,
                             size_t errSize);
/* The longest ODE sub-step h the builder accepts, as omega h with omega = sqrt(k_z / m_w) the
 * wheelset's bounce on its two static Hertz contacts (k_z = sum 1.5 N cos^2(contact angle) /
 * penetration; 3.2e9 N/m on the seed preset, omega h = 0.13 at 0.1 ms): 0.3 [choice: the
 * explicit Hertz force's error is first order in h, 0.28 % of the normal force at 0.1 ms and
 * 0.66 % at 0.2 ms (omega h = 0.26; wheelrail.c's convergence study); a longer step is
 * refused (EINVAL) because its results are wrong without being unstable: at 1 ms (omega h =
 * 1.3) a wheel load of 100 times the static one was seen] */
#define RO_VEHICLE_CONTACT_OMEGA_H 0.3
/* Body `which` (RO_VEHICLE_CAR_BODY, RO_VEHICLE_BOGIE(i), RO_VEHICLE_WHEELSET(i)), NULL out
 * of range. */
dBodyID roVehicleBody(const roVehicle *v, int which);
/* The wheel-rail contact of wheelset i (0 .. 3), NULL out of range. */
roWheelset *roVehicleWheelset(const roVehicle *v, int i);
/* The roof mounting point now, world frame [m] (NaN for NULL v). */
void roVehicleRoofPoint(const roVehicle *v, double out[3]);
/* The definition as resolved (name copied). */
const roVehicleDef *roVehicleGetDef(const roVehicle *v);
/* Static figures of the build: the wheel load Q0 [N] (vertical, per wheel) and the design
 * height of the car body's centre [m] (NaN for NULL v). */
double roVehicleStaticWheelLoad(const roVehicle *v);
double roVehicleCarBodyDesignHeight(const roVehicle *v);

/* The most suspension elements a vehicle adds: 8 primary, 4 secondary, 4 yaw dampers, 2
 * anti-roll bars. */
#define RO_VEHICLE_MAX_ELEMENTS 18

/* One body now, world frame. */
typedef struct roVehicleBodyState {
    double position[3];        /* centre of mass [m] */
    double rotation[9];        /* body to world, row-major 3x3 (column j = body axis j) */
    double velocity[3];        /* of the centre of mass [m/s] */
    double angularVelocity[3]; /* [rad/s] */
} roVehicleBodyState;

/* The vehicle after the last macro step (roVehicleGetState). */
typedef struct roVehicleState {
    double time; /* the stepper's time [s] (0 before the first step) */
    /* RO_VEHICLE_CAR_BODY, RO_VEHICLE_BOGIE(i), RO_VEHICLE_WHEELSET(i) */
    roVehicleBodyState body[RO_VEHICLE_BODY_COUNT];
    /* wheel[i][side] of wheelset i at the last sub-step (roWheelsetGetWheel): contact points
     * with normal and creep forces, creepages, Y, Q */
    roWheelState wheel[4][2];
    /* the elements in the order added: primary 0L, 0R, 1L .. 3R (bogie - wheelset), then per
     * bogie i: secondary iL, [yaw damper iL], secondary iR, [yaw damper iR], [anti-roll bar
     * i]; at the last sub-step (roSuspensionGetState) */
    int elementCount;
    roSuspensionState element[RO_VEHICLE_MAX_ELEMENTS];
    /* the speed motor's force on the car body along x at the last sub-step [N] (0 when
     * speedControl is RO_SPEED_FREE or before the first step) */
    double motorForce;
    /* the car body's roll about the track's x axis [rad], as roVehicleDef.rollLimit measures
     * it (atan2 of its y axis's and its z axis's world z components) */
    double carBodyRoll;
} roVehicleState;

/* Fills *out (zeros and NaN time for NULL v; nothing for NULL out). */
void roVehicleGetState(const roVehicle *v, roVehicleState *out);
/* A new target speed [m/s], [0, RO_VEHICLE_SPEED_MAX], for the speed motor of a vehicle with
 * RO_SPEED_HELD, from the next sub-step on: the motor reaches it as fast as its force bound
 * (tractionForceMax) allows and then holds it; call it every macro step for a ramp (a run
 * with slowly falling speed, bench_vehicle --critical-speed --method falling).  EINVAL for a
 * NULL vehicle, a speed out of range, or RO_SPEED_FREE (no motor). */
roStatus roVehicleSetSpeed(roVehicle *v, double speed, char *err, size_t errSize);
/* Suspension element i (0 .. elementCount - 1 in roVehicleState's order), NULL out of range. */
roSuspension *roVehicleElement(const roVehicle *v, int i);

#ifdef __cplusplus
}
#endif
#endif
