/* vehicle.c - the vehicle builder (railode.h): car body, two bogies, four wheelsets.
 *
 * Layout (body frames parallel to the world's at the start): car body centre at
 * (startX, 0, carBodyHeight); bogie i at x = startX + (1 - 2 i) bogieSpacing / 2, z =
 * bogieHeight; wheelset 2 i + j of bogie i at x_bogie + (1 - 2 j) wheelbase / 2, y = 0, z =
 * the static axle height z_w below.
 *
 * Static wheelset height: wrWheelsetEquilibrium gives the centred wheelset's rigid contact
 * (both smallest gaps zero) at axle height r0 + pose.z; under the static wheel load Q0
 * (vertical) each wheel's main point carries the normal force N = Q0 / cos(contactAngle)
 * (no creep force at rest), whose Hertz approach delta (wrHertzAtContact at that force) is a
 * normal overlap; the vertical drop that gives it is delta / cos(contactAngle) (the gap is
 * vertical, penetration = -gap cos(contactAngle), wr_geometry.h).  z_w = r0 + pose.z - that
 * drop (the mean of the two wheels: the profiles are the same on both sides by default).
 *
 * Static forces (statically determinate, symmetric vehicle; W = g times a mass):
 *   secondary, per side:        F_s = W_c / 4
 *   primary, per axle box:      F_p = (W_c / 2 + W_b) / 4
 *   wheel load (vertical):      Q0  = F_p + W_w / 2
 * so the 8 wheel loads sum to W_c + 2 W_b + 4 W_w.  Each element is added with
 * nominalFromPlacement = 1 and its static force as preload (roSuspensionDef: f_i > 0 pushes
 * body2's point along +e_i): secondary body1 = bogie, body2 = car body, preload_z = +F_s;
 * primary body1 = bogie (the frame turns with the bogie, not with the spinning axle), body2
 * = wheelset, preload_z = -F_p (the bogie pushes the axle box down).  Both points of an
 * element are the same world point at placement (the axle box on the axle line; the
 * secondary seat at secondaryHeight), so the element has zero length and acts there. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ro_internal.h"

struct roVehicle {
    roVehicleDef def;
    char name[64];
    dBodyID body[RO_VEHICLE_BODY_COUNT];
    roWheelset *ws[4];
    double wheelLoad;      /* Q0 [N] */
    double wheelsetHeight; /* z_w [m] */
    double rollingRadius;  /* of the centred wheelset [m] */
    roStepper *st;         /* its stepper, for the time */
    roSuspension *el[RO_VEHICLE_MAX_ELEMENTS];
    int elCount;
    dJointID motor; /* RO_SPEED_HELD: the linear motor car body - world along x */
    dJointFeedback motorFeedback;
    double motorForce; /* of the last sub-step [N] */
};

roVehicleDef roDefaultVehicleDef(void) {
    roVehicleDef d;
    memset(&d, 0, sizeof d);
    /* Manchester benchmark vehicle 1 (Iwnicki 1998), vehicle.md; * recalled there */
    d.carBodyMass = 32000.0;
    d.carBodyInertia[0] = 5.68e4; /* * */
    d.carBodyInertia[1] = 1.97e6;
    d.carBodyInertia[2] = 1.97e6; /* * */
    d.bogieMass = 2615.0;
    d.bogieInertia[0] = 1722.0; /* * */
    d.bogieInertia[1] = 1476.0;
    d.bogieInertia[2] = 3067.0; /* * */
    d.wheelsetMass = 1813.0;
    d.wheelsetInertia[0] = 1120.0; /* * */
    d.wheelsetInertia[1] = 112.0;  /* * (spin) */
    d.wheelsetInertia[2] = 1120.0; /* * */
    d.bogieSpacing = 19.0;
    d.wheelbase = 2.56;
    d.carBodyHeight = 1.8;          /* [choice] */
    d.bogieHeight = 0.6;            /* [choice] */
    d.carBodyLength = 26.0;         /* [choice] */
    d.carBodyWidth = 2.9;           /* [choice] */
    d.roofHeight = 3.9;             /* [choice] */
    d.primaryHalfSpacing = 1.0;     /* [choice] */
    d.primaryStiffness[0] = 31.4e6; /* * */
    d.primaryStiffness[1] = 3.88e6; /* * */
    d.primaryStiffness[2] = 1.22e6;
    d.primaryDamping[2] = 4000.0;
    d.secondaryHalfSpacing = 1.0;    /* [choice] */
    d.secondaryHeight = 0.6;         /* [choice] */
    d.secondaryStiffness[0] = 1.6e5; /* * [choice: as the lateral] */
    d.secondaryStiffness[1] = 1.6e5; /* * */
    d.secondaryStiffness[2] = 4.3e5;
    d.secondaryDamping[1] = 32000.0; /* * */
    d.secondaryDamping[2] = 20000.0;
    d.yawDamping = 0.0;
    d.yawDamperHalfSpacing = 1.3; /* [choice] */
    d.antiRollStiffness = 0.0;
    d.roofPoint[0] = 0.5 * d.bogieSpacing;
    d.roofPoint[2] = d.roofHeight - d.carBodyHeight;
    d.startX = 0.0;
    d.speed = 0.0;
    d.wheelset = roDefaultWheelsetDef();
    d.wheelset.creepSpeedMin = 2.0; /* [choice], railode.h */
    d.speedControl = RO_SPEED_HELD; /* [choice], railode.h */
    d.tractionForceMax = 1.3e5;     /* [choice]: 0.3 x the weight, railode.h */
    d.rollLimit = 0.15;             /* [choice], railode.h */
    d.name = NULL;
    d.cookie = RO_COOKIE_VEHICLE;
    return d;
}

roVehicleDef roSeedVehicleDef(void) {
    /* the seed paper's Table 1 (vehicle.md); every other field is roDefaultVehicleDef()'s
     * (Manchester vehicle 1 and its [choice]s): inertias, lateral and longitudinal
     * suspension, heights, envelope, wheel and contact */
    roVehicleDef d = roDefaultVehicleDef();
    d.carBodyMass = 37500.0;
    d.bogieMass = 3825.0;
    d.wheelsetMass = 1836.0;
    d.bogieSpacing = 17.25;
    d.wheelbase = 2.5;
    d.primaryStiffness[2] = 50000.0;
    d.primaryDamping[2] = 10000.0;
    d.secondaryStiffness[2] = 86000.0;
    d.secondaryDamping[2] = 30000.0;
    d.roofPoint[0] = 0.5 * d.bogieSpacing; /* above the leading bogie [choice] */
    return d;
}

static roStatus chk(const char *field, double v, double lo, int loOpen, double hi, int hiOpen,
                    char *err, size_t errSize) {
    char name[96];
    snprintf(name, sizeof name, "roVehicleDef.%s", field);
    return ro_check_range(NULL, name, v, lo, loOpen, hi, hiOpen, err, errSize);
}

static roStatus chk3(const char *field, const double *v, double lo, int loOpen, double hi,
                     int hiOpen, char *err, size_t errSize) {
    for (int i = 0; i < 3; i++) {
        char name[48];
        snprintf(name, sizeof name, "%s[%d]", field, i);
        roStatus s = chk(name, v[i], lo, loOpen, hi, hiOpen, err, errSize);
        if (s != RO_OK) return s;
    }
    return RO_OK;
}

/* An attachment point must lie inside its body's envelope. */
static roStatus outside(const char *field, double v, double lo, double hi, const char *body,
                        char *err, size_t errSize) {
    if (isfinite(v) && v >= lo && v <= hi) return RO_OK;
    ro_set_error(err, errSize,
                 "roVehicleDef.%s = %g m lies outside the %s, expected [%g, %g] (its envelope)",
                 field, v, body, lo, hi);
    return RO_EINVAL;
}

#define TRY(call)                                                                                  \
    do {                                                                                           \
        roStatus s_ = (call);                                                                      \
        if (s_ != RO_OK) return s_;                                                                \
    } while (0)

/* The contact library's rigid wheelset of the def (validated wheelset def). */
static roStatus makeGeometry(const roVehicleDef *def, wrWheelset **geo, char *err, size_t errSize) {
    const roWheelsetDef *w = &def->wheelset;
    char sub[RO_ERR_MAX] = "";
    wrStatus s =
        wrWheelsetCreate(&w->geometry, w->track, w->wheel, w->wheelRight ? w->wheelRight : w->wheel,
                         w->rail, w->railRight ? w->railRight : w->rail, geo, sub, sizeof sub);
    if (s != WR_OK) {
        *geo = NULL;
        ro_set_error(err, errSize, "roVehicleDef.wheelset.geometry: %s", sub);
        return s == WR_ENOMEM ? RO_ENOMEM : RO_EINVAL;
    }
    return RO_OK;
}

/* The vehicle is placed in its static state on the design track, so the rails under its
 * wheelsets at the start must be the design rails: an irregularity there would put the
 * wheels into the rails (or above them) at t = 0, an impact that is no part of the run.
 * RO_VEHICLE_START_DEVIATION [m]: 1 um [choice: under the Hertz approach of ~0.1 mm of a
 * static wheel load it changes the load by ~1.5 %, F ~ delta^1.5]. */
#define RO_VEHICLE_START_DEVIATION 1e-6

/* The track position x of bogie i (0 leading) and of wheelset k = 2 i + j (j = 0 leading in
 * its bogie) at the start [m]. */
static double bogieX(const roVehicleDef *def, int i) {
    return def->startX + (1 - 2 * i) * 0.5 * def->bogieSpacing;
}
static double wheelsetX(const roVehicleDef *def, int k) {
    return bogieX(def, k / 2) + (1 - 2 * (k % 2)) * 0.5 * def->wheelbase;
}

static roStatus startOnDesignTrack(const roVehicleDef *def, char *err, size_t errSize) {
    const wrTrack *track = def->wheelset.track;
    wrRailFrame f;
    char sub[RO_ERR_MAX] = "";
    if (wrTrackRailFrames(track, 0.0, &f, NULL, sub, sizeof sub) != WR_OK) {
        ro_set_error(err, errSize, "roVehicleDef.wheelset.track at s = 0: %s", sub);
        return RO_EINVAL;
    }
    double originX = f.p[0];
    for (int k = 0; k < 4; k++) {
        double x = wheelsetX(def, k);
        wrRailIrregularity ir;
        if (wrTrackIrregularityAt(track, x - originX, &ir, sub, sizeof sub) != WR_OK) {
            ro_set_error(err, errSize,
                         "roVehicleDef.startX = %g m: the track under wheelset %d (s = %g m): %s",
                         def->startX, k, x - originX, sub);
            return RO_EINVAL;
        }
        double dev = fmax(fmax(fabs(ir.yL), fabs(ir.zL)), fmax(fabs(ir.yR), fabs(ir.zR)));
        if (dev > RO_VEHICLE_START_DEVIATION) {
            ro_set_error(err, errSize,
                         "roVehicleDef.startX = %g m: the track's irregularity under wheelset %d "
                         "(s = %g m) is %.3g mm, expected at most %g mm: the vehicle starts in "
                         "its static state on the design track; let the irregularity begin "
                         "ahead of it (wrTrackDef.fadeStart, fadeLength)",
                         def->startX, k, x - originX, 1e3 * dev, 1e3 * RO_VEHICLE_START_DEVIATION);
            return RO_EINVAL;
        }
    }
    return RO_OK;
}

roStatus roVehicleDefValidate(const roVehicleDef *def, char *err, size_t errSize) {
    if (!def || def->cookie != RO_COOKIE_VEHICLE) {
        ro_set_error(err, errSize,
                     "roVehicleDef was not made by roDefaultVehicleDef() or roSeedVehicleDef()");
        return RO_EINVAL;
    }
    TRY(chk("carBodyMass", def->carBodyMass, 0, 1, 1e6, 0, err, errSize));
    TRY(chk("bogieMass", def->bogieMass, 0, 1, 1e6, 0, err, errSize));
    TRY(chk("wheelsetMass", def->wheelsetMass, 0, 1, 1e6, 0, err, errSize));
    TRY(chk3("carBodyInertia", def->carBodyInertia, 0, 1, 1e9, 0, err, errSize));
    TRY(chk3("bogieInertia", def->bogieInertia, 0, 1, 1e9, 0, err, errSize));
    TRY(chk3("wheelsetInertia", def->wheelsetInertia, 0, 1, 1e9, 0, err, errSize));
    TRY(chk("bogieSpacing", def->bogieSpacing, 0, 1, 40, 0, err, errSize));
    TRY(chk("wheelbase", def->wheelbase, 0, 1, 10, 0, err, errSize));
    if (def->wheelbase >= def->bogieSpacing) {
        ro_set_error(err, errSize,
                     "roVehicleDef.wheelbase = %g m is out of range, expected (0, bogieSpacing "
                     "= %g) (the bogies would overlap)",
                     def->wheelbase, def->bogieSpacing);
        return RO_EINVAL;
    }
    TRY(chk("carBodyHeight", def->carBodyHeight, 1, 1, 4, 0, err, errSize));
    double r0 = def->wheelset.geometry.wheelRadius;
    TRY(chk("bogieHeight", def->bogieHeight, isfinite(r0) ? r0 : 0.0, 1, def->carBodyHeight, 1, err,
            errSize));
    TRY(chk("carBodyLength", def->carBodyLength, 0, 1, 60, 0, err, errSize));
    TRY(chk("carBodyWidth", def->carBodyWidth, 0, 1, 5, 0, err, errSize));
    TRY(chk("roofHeight", def->roofHeight, def->carBodyHeight, 1, 6, 0, err, errSize));
    if (def->bogieSpacing + def->wheelbase > def->carBodyLength) {
        ro_set_error(err, errSize,
                     "roVehicleDef.bogieSpacing = %g m with wheelbase = %g m puts the wheelsets "
                     "outside the car body, expected bogieSpacing + wheelbase <= carBodyLength = "
                     "%g m",
                     def->bogieSpacing, def->wheelbase, def->carBodyLength);
        return RO_EINVAL;
    }
    TRY(outside("primaryHalfSpacing", def->primaryHalfSpacing, 1e-3, 1.25, "wheelset", err,
                errSize));
    TRY(chk3("primaryStiffness", def->primaryStiffness, 0, 0, 1e10, 0, err, errSize));
    TRY(chk3("primaryDamping", def->primaryDamping, 0, 0, 1e8, 0, err, errSize));
    double halfW = 0.5 * def->carBodyWidth;
    TRY(outside("secondaryHalfSpacing", def->secondaryHalfSpacing, 1e-3, halfW, "car body", err,
                errSize));
    TRY(outside("secondaryHeight", def->secondaryHeight, def->bogieHeight, def->carBodyHeight,
                "bodies it joins (bogieHeight to carBodyHeight)", err, errSize));
    TRY(chk3("secondaryStiffness", def->secondaryStiffness, 0, 0, 1e10, 0, err, errSize));
    TRY(chk3("secondaryDamping", def->secondaryDamping, 0, 0, 1e8, 0, err, errSize));
    TRY(chk("yawDamping", def->yawDamping, 0, 0, 1e8, 0, err, errSize));
    TRY(outside("yawDamperHalfSpacing", def->yawDamperHalfSpacing, 1e-3, halfW, "car body", err,
                errSize));
    TRY(chk("antiRollStiffness", def->antiRollStiffness, 0, 0, 1e10, 0, err, errSize));
    TRY(outside("roofPoint[0]", def->roofPoint[0], -0.5 * def->carBodyLength,
                0.5 * def->carBodyLength, "car body", err, errSize));
    TRY(outside("roofPoint[1]", def->roofPoint[1], -halfW, halfW, "car body", err, errSize));
    TRY(outside("roofPoint[2]", def->roofPoint[2], -def->carBodyHeight,
                def->roofHeight - def->carBodyHeight, "car body", err, errSize));
    TRY(chk("startX", def->startX, -INFINITY, 1, INFINITY, 1, err, errSize));
    TRY(chk("speed", def->speed, 0, 0, RO_VEHICLE_SPEED_MAX, 0, err, errSize));
    if (def->speedControl != RO_SPEED_FREE && def->speedControl != RO_SPEED_HELD) {
        ro_set_error(err, errSize,
                     "roVehicleDef.speedControl = %d is out of range, expected RO_SPEED_FREE "
                     "(0) or RO_SPEED_HELD (1)",
                     def->speedControl);
        return RO_EINVAL;
    }
    TRY(chk("tractionForceMax", def->tractionForceMax, 0, 1, 1e7, 0, err, errSize));
    TRY(chk("rollLimit", def->rollLimit, 0, 1, 1.5, 0, err, errSize));
    char sub[RO_ERR_MAX] = "";
    if (roWheelsetDefValidate(&def->wheelset, sub, sizeof sub) != RO_OK) {
        ro_set_error(err, errSize, "roVehicleDef.wheelset: %s", sub);
        return RO_EINVAL;
    }
    /* the wheelset must fit the track's gauge (the contact library checks it) */
    wrWheelset *geo = NULL;
    roStatus s = makeGeometry(def, &geo, err, errSize);
    wrWheelsetDestroy(geo);
    if (s != RO_OK) return s;
    return startOnDesignTrack(def, err, errSize);
}

/* The vehicle as a force producer: it adds no force (its wheelsets and elements are
 * producers of their own; the speed motor is an ODE joint); it is one so that the stepper
 * owns it like everything added, and its after() reads the motor's force of the sub-step. */
static roStatus vehicleBefore(void *self, roStepper *st, double t, double h, char *err,
                              size_t errSize) {
    (void)self;
    (void)st;
    (void)t;
    (void)h;
    (void)err;
    (void)errSize;
    return RO_OK;
}
/* The car body's roll about x (roVehicleState.carBodyRoll): the world z components of its y
 * and z axes (row 2 of ODE's rows of 4), sin and cos of the roll for a pure roll. */
static double carBodyRoll(const roVehicle *v) {
    const dReal *R = dBodyGetRotation(v->body[0]);
    return atan2(R[9], R[10]);
}

static roStatus vehicleAfter(void *self, roStepper *st, double t, double h, char *err,
                             size_t errSize) {
    (void)st;
    roVehicle *v = self;
    /* the joint's force on body1 (the car body), world frame */
    if (v->motor) v->motorForce = v->motorFeedback.f1[0];
    double roll = carBodyRoll(v);
    if (fabs(roll) > v->def.rollLimit) {
        ro_set_error(err, errSize,
                     "t = %.6f s: %s: the car body has rolled %.3f rad, beyond rollLimit %.3g "
                     "rad: the vehicle is rolling over (a suspension whose roll stiffness is "
                     "below gravity's overturning moment, as the seed preset's, or a lateral "
                     "impact)",
                     t + h, v->name, roll, v->def.rollLimit);
        return RO_EUNSTABLE;
    }
    return RO_OK;
}
static void vehicleDestroySelf(void *self) { free(self); }

/* The static wheelset: axle height z_w and rolling radius (header comment). */
static roStatus staticWheelset(const roVehicleDef *def, double Q0, double *zw, double *rRoll,
                               double *kz, char *err, size_t errSize) {
    wrWheelset *geo = NULL;
    TRY(makeGeometry(def, &geo, err, errSize));
    wrWheelsetPose pose = {0.0, 0.0, 0.0, 0.0};
    wrContactSet set[2];
    char sub[RO_ERR_MAX] = "";
    wrStatus ws = wrWheelsetEquilibrium(geo, &pose, &set[0], &set[1], sub, sizeof sub);
    wrWheelsetDestroy(geo);
    if (ws != WR_OK) {
        ro_set_error(err, errSize,
                     "roStepperAddVehicle: no rigid contact of the centred wheelset on its "
                     "track: %s",
                     sub);
        return ws == WR_ENOCONTACT ? RO_ENOCONTACT : RO_EINVAL;
    }
    double drop = 0.0, r = 0.0;
    *kz = 0.0;
    for (int k = 0; k < 2; k++) {
        const wrContactPoint *p = &set[k].pt[set[k].main];
        double c = cos(p->contactAngle);
        wrHertzContactDef hd = def->wheelset.hertz;
        hd.load = WR_HERTZ_LOAD_FORCE;
        hd.N = Q0 > 0.0 ? Q0 / c : 0.0;
        wrHertzContact hc;
        if (wrHertzAtContact(&hd, p, 0.0, NULL, &hc, sub, sizeof sub) != WR_OK) {
            ro_set_error(err, errSize,
                         "roStepperAddVehicle: the static Hertz contact of the %s wheel: %s",
                         k == 0 ? "left" : "right", sub);
            return RO_EINVAL;
        }
        drop += 0.5 * hc.penetration / c;
        r += 0.5 * p->rollingRadius;
        /* Hertz N ~ delta^1.5: dN/d delta = 1.5 N / delta, vertically times cos^2 */
        if (hc.penetration > 0.0) *kz += 1.5 * hd.N * c * c / hc.penetration;
    }
    *zw = def->wheelset.geometry.wheelRadius + pose.z - drop;
    *rRoll = r;
    return RO_OK;
}

static dBodyID makeBody(dWorldID w, double mass, const double I[3], double x, double z,
                        double speed) {
    dBodyID b = dBodyCreate(w);
    dMass m;
    /* the full tensor about the centre of mass, products zero in the body's principal axes */
    dMassSetParameters(&m, mass, 0, 0, 0, I[0], I[1], I[2], 0, 0, 0);
    dBodySetMass(b, &m);
    dBodySetPosition(b, x, 0.0, z);
    dBodySetLinearVel(b, speed, 0.0, 0.0);
    return b;
}

roStatus roStepperAddVehicle(roStepper *st, const roVehicleDef *def, roVehicle **out, char *err,
                             size_t errSize) {
    if (out) *out = NULL;
    if (!st) {
        ro_set_error(err, errSize, "roStepperAddVehicle: stepper is NULL");
        return RO_EINVAL;
    }
    TRY(roVehicleDefValidate(def, err, errSize));
    if (!out) {
        ro_set_error(err, errSize, "roStepperAddVehicle: out is NULL");
        return RO_EINVAL;
    }
    if (st->started) {
        ro_set_error(err, errSize, "roStepperAddVehicle: the stepper has started");
        return RO_ESTATE;
    }
    int need =
        1 + 4 + 8 + 4 + (def->yawDamping > 0.0 ? 4 : 0) + (def->antiRollStiffness > 0.0 ? 2 : 0);
    if (st->producerCount + need > RO_MAX_PRODUCERS) {
        ro_set_error(err, errSize,
                     "roStepperAddVehicle: the stepper has room for %d more force producers, the "
                     "vehicle needs %d (RO_MAX_PRODUCERS = %d)",
                     RO_MAX_PRODUCERS - st->producerCount, need, RO_MAX_PRODUCERS);
        return RO_EINVAL;
    }
    dVector3 grav;
    dWorldGetGravity(st->world, grav);
    if (grav[0] != 0.0 || grav[1] != 0.0 || !(grav[2] <= 0.0) || !isfinite(grav[2])) {
        ro_set_error(err, errSize,
                     "roStepperAddVehicle: the world's gravity (%g, %g, %g) m/s^2 is not along "
                     "-z (the static loads need it so)",
                     grav[0], grav[1], grav[2]);
        return RO_EINVAL;
    }
    double g = -grav[2];
    double Fs = def->carBodyMass * g / 4.0;
    double Fp = (0.5 * def->carBodyMass + def->bogieMass) * g / 4.0;
    double Q0 = Fp + 0.5 * def->wheelsetMass * g;
    double zw, rRoll, kz;
    TRY(staticWheelset(def, Q0, &zw, &rRoll, &kz, err, errSize));
    /* the explicit Hertz force's sub-step (railode.h, RO_VEHICLE_CONTACT_OMEGA_H) */
    double omega = sqrt(kz / def->wheelsetMass);
    if (omega * st->h > RO_VEHICLE_CONTACT_OMEGA_H) {
        ro_set_error(err, errSize,
                     "roStepperAddVehicle: ODE sub-step %g s too long for the wheel-rail "
                     "contact (%.3g N/m on %g kg): omega h = %.3g, expected at most %g, a "
                     "sub-step of at most %.3g s (roStepperDef.subSteps)",
                     st->h, kz, def->wheelsetMass, omega * st->h, RO_VEHICLE_CONTACT_OMEGA_H,
                     RO_VEHICLE_CONTACT_OMEGA_H / omega);
        return RO_EINVAL;
    }

    roVehicle *v = calloc(1, sizeof *v);
    if (!v) {
        ro_set_error(err, errSize, "roStepperAddVehicle: out of memory");
        return RO_ENOMEM;
    }
    v->def = *def;
    snprintf(v->name, sizeof v->name, "%s", def->name ? def->name : "vehicle");
    v->def.name = v->name;
    v->wheelLoad = Q0;
    v->wheelsetHeight = zw;
    v->rollingRadius = rRoll;
    v->st = st;
    ro_producer pr = {vehicleBefore, vehicleAfter, NULL, vehicleDestroySelf, v, RO_PRODUCER_OTHER};
    roStatus s = ro_stepper_add_producer(st, pr, err, errSize);
    if (s != RO_OK) {
        free(v);
        return s;
    }
    /* from here on the vehicle belongs to the stepper */
    const double V = def->speed, x0 = def->startX;
    v->body[0] =
        makeBody(st->world, def->carBodyMass, def->carBodyInertia, x0, def->carBodyHeight, V);
    double xb[2], xw[4];
    for (int i = 0; i < 2; i++) {
        xb[i] = bogieX(def, i);
        v->body[1 + i] =
            makeBody(st->world, def->bogieMass, def->bogieInertia, xb[i], def->bogieHeight, V);
        for (int j = 0; j < 2; j++) {
            int k = 2 * i + j;
            xw[k] = wheelsetX(def, k);
            v->body[3 + k] =
                makeBody(st->world, def->wheelsetMass, def->wheelsetInertia, xw[k], zw, V);
            dBodySetAngularVel(v->body[3 + k], 0.0, V / rRoll, 0.0);
        }
    }
    char sub[RO_ERR_MAX] = "";
    char nm[96];
    for (int k = 0; k < 4 && s == RO_OK; k++) {
        roWheelsetDef wd = def->wheelset;
        snprintf(nm, sizeof nm, "%s wheelset %d", v->name, k);
        wd.name = nm;
        s = roStepperAddWheelset(st, v->body[3 + k], &wd, &v->ws[k], sub, sizeof sub);
    }
    /* primary: per axle box, bogie (body1) - wheelset (body2) */
    for (int k = 0; k < 4 && s == RO_OK; k++) {
        int i = k / 2;
        for (int side = 0; side < 2 && s == RO_OK; side++) {
            double y = (side == 0 ? 1.0 : -1.0) * def->primaryHalfSpacing;
            roSuspensionDef e = roDefaultSuspensionDef();
            e.body1 = v->body[1 + i];
            e.body2 = v->body[3 + k];
            e.point1[0] = xw[k] - xb[i];
            e.point1[1] = y;
            e.point1[2] = zw - def->bogieHeight;
            e.point2[1] = y;
            for (int a = 0; a < 3; a++) {
                e.stiffness[a] = def->primaryStiffness[a];
                e.damping[a] = def->primaryDamping[a];
            }
            e.preload[2] = -Fp;
            e.nominalFromPlacement = 1;
            snprintf(nm, sizeof nm, "%s primary %d%s", v->name, k, side == 0 ? "L" : "R");
            e.name = nm;
            s = roStepperAddSuspension(st, &e, &v->el[v->elCount], sub, sizeof sub);
            if (s == RO_OK) v->elCount++;
        }
    }
    /* secondary: per side, bogie (body1) - car body (body2); yaw dampers, anti-roll bars */
    for (int i = 0; i < 2 && s == RO_OK; i++) {
        for (int side = 0; side < 2 && s == RO_OK; side++) {
            double y = (side == 0 ? 1.0 : -1.0) * def->secondaryHalfSpacing;
            roSuspensionDef e = roDefaultSecondarySuspensionDef();
            e.body1 = v->body[1 + i];
            e.body2 = v->body[0];
            e.point1[1] = y;
            e.point1[2] = def->secondaryHeight - def->bogieHeight;
            e.point2[0] = xb[i] - x0;
            e.point2[1] = y;
            e.point2[2] = def->secondaryHeight - def->carBodyHeight;
            for (int a = 0; a < 3; a++) {
                e.stiffness[a] = def->secondaryStiffness[a];
                e.damping[a] = def->secondaryDamping[a];
            }
            e.preload[2] = Fs;
            e.nominalFromPlacement = 1;
            snprintf(nm, sizeof nm, "%s secondary %d%s", v->name, i, side == 0 ? "L" : "R");
            e.name = nm;
            s = roStepperAddSuspension(st, &e, &v->el[v->elCount], sub, sizeof sub);
            if (s == RO_OK) v->elCount++;
            if (s == RO_OK && def->yawDamping > 0.0) {
                roSuspensionDef yd = roDefaultYawDamperDef();
                yd.body1 = v->body[1 + i];
                yd.body2 = v->body[0];
                double yy = (side == 0 ? 1.0 : -1.0) * def->yawDamperHalfSpacing;
                yd.point1[1] = yy;
                yd.point1[2] = e.point1[2];
                yd.point2[0] = e.point2[0];
                yd.point2[1] = yy;
                yd.point2[2] = e.point2[2];
                yd.damping[0] = def->yawDamping;
                yd.nominalFromPlacement = 1;
                snprintf(nm, sizeof nm, "%s yaw damper %d%s", v->name, i, side == 0 ? "L" : "R");
                yd.name = nm;
                s = roStepperAddSuspension(st, &yd, &v->el[v->elCount], sub, sizeof sub);
                if (s == RO_OK) v->elCount++;
            }
        }
        if (s == RO_OK && def->antiRollStiffness > 0.0) {
            roSuspensionDef ar = roDefaultAntiRollBarDef();
            ar.body1 = v->body[1 + i];
            ar.body2 = v->body[0];
            ar.point2[0] = xb[i] - x0;
            ar.point2[2] = def->bogieHeight - def->carBodyHeight;
            ar.rotStiffness[0] = def->antiRollStiffness;
            ar.nominalFromPlacement = 1;
            snprintf(nm, sizeof nm, "%s anti-roll bar %d", v->name, i);
            ar.name = nm;
            s = roStepperAddSuspension(st, &ar, &v->el[v->elCount], sub, sizeof sub);
            if (s == RO_OK) v->elCount++;
        }
    }
    if (s == RO_OK && def->speedControl == RO_SPEED_HELD) {
        /* the speed motor (railode.h, roVehicleDef.speedControl): one velocity row along the
         * world's x (axis frame 0 = global), body2 = the world */
        v->motor = dJointCreateLMotor(st->world, 0);
        if (!v->motor) {
            snprintf(sub, sizeof sub, "dJointCreateLMotor failed");
            s = RO_ENOMEM;
        } else {
            dJointAttach(v->motor, v->body[0], 0);
            dJointSetLMotorNumAxes(v->motor, 1);
            dJointSetLMotorAxis(v->motor, 0, 0, 1.0, 0.0, 0.0);
            dJointSetLMotorParam(v->motor, dParamVel, V);
            dJointSetLMotorParam(v->motor, dParamFMax, def->tractionForceMax);
            dJointSetFeedback(v->motor, &v->motorFeedback);
        }
    }
    if (s != RO_OK) {
        /* the definition was valid: only memory or ODE can fail here; the elements added
         * act on the bodies, which stay; the model is not to be stepped */
        ro_set_error(err, errSize, "roStepperAddVehicle: %s", sub);
        st->broken = 1;
        return s;
    }
    *out = v;
    return RO_OK;
}

dBodyID roVehicleBody(const roVehicle *v, int which) {
    if (!v || which < 0 || which >= RO_VEHICLE_BODY_COUNT) return NULL;
    return v->body[which];
}

roWheelset *roVehicleWheelset(const roVehicle *v, int i) {
    if (!v || i < 0 || i >= 4) return NULL;
    return v->ws[i];
}

void roVehicleRoofPoint(const roVehicle *v, double out[3]) {
    if (!v) {
        out[0] = out[1] = out[2] = NAN;
        return;
    }
    dVector3 p;
    dBodyGetRelPointPos(v->body[0], v->def.roofPoint[0], v->def.roofPoint[1], v->def.roofPoint[2],
                        p);
    for (int i = 0; i < 3; i++)
        out[i] = p[i];
}

const roVehicleDef *roVehicleGetDef(const roVehicle *v) { return v ? &v->def : NULL; }

double roVehicleStaticWheelLoad(const roVehicle *v) { return v ? v->wheelLoad : NAN; }

double roVehicleCarBodyDesignHeight(const roVehicle *v) { return v ? v->def.carBodyHeight : NAN; }

roSuspension *roVehicleElement(const roVehicle *v, int i) {
    if (!v || i < 0 || i >= v->elCount) return NULL;
    return v->el[i];
}

void roVehicleGetState(const roVehicle *v, roVehicleState *out) {
    if (!out) return;
    memset(out, 0, sizeof *out);
    if (!v) {
        out->time = NAN;
        return;
    }
    out->time = roStepperTime(v->st);
    for (int b = 0; b < RO_VEHICLE_BODY_COUNT; b++) {
        roVehicleBodyState *o = &out->body[b];
        const dReal *p = dBodyGetPosition(v->body[b]), *R = dBodyGetRotation(v->body[b]);
        const dReal *lv = dBodyGetLinearVel(v->body[b]), *av = dBodyGetAngularVel(v->body[b]);
        for (int i = 0; i < 3; i++) {
            o->position[i] = p[i];
            o->velocity[i] = lv[i];
            o->angularVelocity[i] = av[i];
            for (int j = 0; j < 3; j++)
                o->rotation[3 * i + j] = R[4 * i + j]; /* ODE's dMatrix3: rows of 4 */
        }
    }
    for (int k = 0; k < 4; k++) {
        roWheelsetGetWheel(v->ws[k], WR_SIDE_LEFT, &out->wheel[k][0]);
        roWheelsetGetWheel(v->ws[k], WR_SIDE_RIGHT, &out->wheel[k][1]);
    }
    out->elementCount = v->elCount;
    for (int i = 0; i < v->elCount; i++)
        roSuspensionGetState(v->el[i], &out->element[i]);
    out->motorForce = v->motor ? v->motorForce : 0.0;
    out->carBodyRoll = carBodyRoll(v);
}

roStatus roVehicleSetSpeed(roVehicle *v, double speed, char *err, size_t errSize) {
    if (!v) {
        ro_set_error(err, errSize, "roVehicleSetSpeed: vehicle is NULL");
        return RO_EINVAL;
    }
    if (!v->motor) {
        ro_set_error(err, errSize,
                     "roVehicleSetSpeed: %s has no speed motor (roVehicleDef.speedControl is "
                     "RO_SPEED_FREE)",
                     v->name);
        return RO_EINVAL;
    }
    TRY(ro_check_range("roVehicleSetSpeed", "speed", speed, 0.0, 0, RO_VEHICLE_SPEED_MAX, 0, err,
                       errSize));
    dJointSetLMotorParam(v->motor, dParamVel, speed);
    return RO_OK;
}
