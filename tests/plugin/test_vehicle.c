/* test_vehicle.c - the vehicle builder (railode.h): car body, two bogies, four wheelsets.
 *
 * References:
 *  - static: a vehicle at rest on straight ideal track (S1002 on 60E1 = UIC60, 1:40,
 *    1435 mm) carries its weight on its wheels (Newton: the vertical contact forces sum to
 *    (m_c + 2 m_b + 4 m_w) g, 0.1 %); by the symmetry of the vehicle each of the 8 wheels
 *    carries an eighth (0.5 %); the suspension's preloads make the placement the equilibrium,
 *    so the car body stays at its design height (1 mm: with the seed's 50 kN/m primary
 *    springs 1 mm is 50 N of a 55 kN spring load, 0.1 %);
 *  - running: a vehicle started at speed V keeps rolling, its wheelsets spinning at
 *    V / r (r the rolling radius of the centred wheelset), with no traction;
 *  - bad definitions: one per error class, the message names the field, nothing is added
 *    to the stepper (no ODE call is made before the definition is found good). */
#include "railode.h"
#include "ro_internal.h"
#include "rtest.h"
#include "vehicle_rig.h"

#include <math.h>
#include <string.h>

/* kick 0: the build's own state (it must already be the equilibrium: the car body moves by
 * less than 1 um); kick 1: the car body pushed down at 0.05 m/s and pitching at 0.01 rad/s,
 * the leading bogie pitching at 0.05 rad/s, left to settle for `seconds`. */
static void staticCase(const char *what, roVehicleDef d, int kick, double seconds) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    int ok = rigCreate(&r, err);
    give(&r, &d);
    if (ok) ok = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err) == RO_OK;
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s: %s\n", what, err);
        rigDestroy(&r);
        return;
    }
    double M = d.carBodyMass + 2 * d.bogieMass + 4 * d.wheelsetMass, W = M * GRAV;
    double z0 = roVehicleCarBodyDesignHeight(r.veh);
    dBodyID car = roVehicleBody(r.veh, RO_VEHICLE_CAR_BODY);
    if (kick) {
        dBodySetLinearVel(car, 0.0, 0.0, -0.05);
        dBodySetAngularVel(car, 0.0, 0.01, 0.0);
        dBodySetAngularVel(roVehicleBody(r.veh, RO_VEHICLE_BOGIE(0)), 0.0, 0.05, 0.0);
    }
    roStatus s = RO_OK;
    int steps = (int)lround(seconds / roStepperMacroStep(r.st));
    double zmin = INFINITY, zmax = -INFINITY;
    for (int k = 0; k < steps && s == RO_OK; k++) {
        s = roStepperStep(r.st, err, sizeof err);
        double z = dBodyGetPosition(car)[2];
        zmin = fmin(zmin, z);
        zmax = fmax(zmax, z);
    }
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s: %s\n", what, err);
    double Q[8], sum = 0.0;
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 2; j++) {
            roWheelState ws;
            roWheelsetGetWheel(roVehicleWheelset(r.veh, k), j == 0 ? WR_SIDE_LEFT : WR_SIDE_RIGHT,
                               &ws);
            Q[2 * k + j] = ws.force[2];
            sum += ws.force[2];
        }
    double mean = sum / 8.0, worst = 0.0;
    for (int i = 0; i < 8; i++)
        worst = fmax(worst, fabs(Q[i] - mean) / mean);
    double zc = dBodyGetPosition(car)[2];
    double roof[3];
    roVehicleRoofPoint(r.veh, roof);
    printf("  %s after %.2f s: wheel loads sum %.2f N, weight %.2f N (%.0f kg): off by %.2e; "
           "mean %.2f N (builder's static Q0 %.2f N), worst wheel off the mean by %.2e\n",
           what, roStepperTime(r.st), sum, W, M, (sum - W) / W, mean,
           roVehicleStaticWheelLoad(r.veh), worst);
    printf("  %s: car body at %.4f mm from its design height %.3f m (range over the run "
           "%.4f .. %.4f mm); roof point (%.3f, %.3f, %.4f) m\n",
           what, 1e3 * (zc - z0), z0, 1e3 * (zmin - z0), 1e3 * (zmax - z0), roof[0], roof[1],
           roof[2]);
    for (int i = 0; i < 8; i++)
        printf("    wheel %d%s: %.2f N\n", i / 2, i % 2 ? "R" : "L", Q[i]);
    RT_REL(sum, W, 1e-3);
    for (int i = 0; i < 8; i++)
        RT_REL(Q[i], mean, 5e-3);
    RT_NEAR(zc, z0, kick ? 1e-3 : 1e-6);
    if (!kick) RT_NEAR(zmax - zmin, 0.0, 1e-6);
    if (!kick) RT_NEAR(roof[2], d.roofHeight, 1e-6);
    for (int k = 0; k < 4; k++)
        for (int w = 0; w < RO_WARN_COUNT; w++)
            RT_CHECK(roWheelsetWarningCount(roVehicleWheelset(r.veh, k), (roWarning)w) == 0);
    rigDestroy(&r);
}

/* (1) Manchester benchmark vehicle 1 at rest: as built (0.5 s), kicked and settled (5 s: its
 * car body bounce, 4 x 4.3e5 N/m under 32 t, is 1.2 Hz and 17 % damped, e^-1.2 a second; the
 * bogie bounce on 4 x 1.22e6 N/m with 4 x 4000 N s/m, 6.9 Hz, only 7 %, e^-3 a second). */
static void test_static_manchester(void) {
    staticCase("Manchester as built", roDefaultVehicleDef(), 0, 0.5);
    staticCase("Manchester kicked", roDefaultVehicleDef(), 1, 5.0);
}

/* (2) The seed paper's vehicle at rest (soft, preloaded suspension): as built, kicked and
 * settled (8 s: its car body bounces on the secondary and primary springs in series, 0.35 Hz,
 * lightly damped: the 15 mm swing of the kick is 0.8 mm at 5 s, 0.12 mm at 8 s).  The kick is
 * symmetric (bounce and pitch): with the seed's soft vertical springs at the preset's spacings
 * the vehicle is unstable in roll (railode.h, roSeedVehicleDef). */
static void test_static_seed(void) {
    staticCase("seed as built", roSeedVehicleDef(), 0, 0.5);
    staticCase("seed kicked", roSeedVehicleDef(), 1, 8.0);
}

/* (3) Started at 20 m/s, the wheelsets roll: spin V / r, the vehicle runs on. */
static void test_rolling(void) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    int ok = rigCreate(&r, err);
    roVehicleDef d = roDefaultVehicleDef();
    give(&r, &d);
    d.speed = 20.0;
    if (ok) ok = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err) == RO_OK;
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(&r);
        return;
    }
    /* the rolling radius of the centred wheelset, from the contact after the first step */
    roStatus s = RO_OK;
    for (int k = 0; k < 300 && s == RO_OK; k++)
        s = roStepperStep(r.st, err, sizeof err);
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    dBodyID car = roVehicleBody(r.veh, RO_VEHICLE_CAR_BODY);
    double x = dBodyGetPosition(car)[0], vx = dBodyGetLinearVel(car)[0];
    printf("  after %.2f s at 20 m/s: car body at x = %.4f m (20 t = %.4f), vx = %.5f m/s\n",
           roStepperTime(r.st), x, 20.0 * roStepperTime(r.st), vx);
    RT_NEAR(vx, 20.0, 0.02);
    RT_NEAR(x, 20.0 * roStepperTime(r.st), 0.01);
    for (int k = 0; k < 4; k++) {
        dBodyID b = roVehicleBody(r.veh, RO_VEHICLE_WHEELSET(k));
        const dReal *R = dBodyGetRotation(b), *om = dBodyGetAngularVel(b);
        double spin = om[0] * R[1] + om[1] * R[5] + om[2] * R[9];
        roWheelState L;
        roWheelsetGetWheel(roVehicleWheelset(r.veh, k), WR_SIDE_LEFT, &L);
        double rr = L.pt[0].rollingRadius;
        printf("    wheelset %d: spin %.4f rad/s, V / r = %.4f rad/s (r = %.5f m), "
               "axle turned %.3f rad about y\n",
               k, spin, dBodyGetLinearVel(b)[0] / rr, rr, atan2(R[2], R[0]));
        RT_REL(spin, dBodyGetLinearVel(b)[0] / rr, 2e-3);
    }
    rigDestroy(&r);
}

/* One bad definition: refused with the field named, nothing added to the stepper. */
static void refused(Rig *r, const roVehicleDef *d, const char *field) {
    char err[RO_ERR_MAX] = "";
    roStatus sv = roVehicleDefValidate(d, err, sizeof err);
    RT_CHECK(sv == RO_EINVAL);
    RT_CHECK(strstr(err, field) != NULL);
    int before = r->st->producerCount;
    roVehicle *v = (roVehicle *)1;
    char err2[RO_ERR_MAX] = "";
    roStatus s = roStepperAddVehicle(r->st, d, &v, err2, sizeof err2);
    RT_CHECK(s == RO_EINVAL);
    RT_CHECK(v == NULL);
    RT_CHECK(r->st->producerCount == before);
    RT_CHECK(strcmp(err, err2) == 0);
    printf("  %s: %s\n", field, err2);
}

/* (4) Bad definitions, one per error class. */
/* A vehicle placed on an irregular stretch is refused (its static state is on the design
 * track), naming startX and the fade-in that fixes it; with the irregularity faded in ahead
 * of the leading wheelset it is built. */
static void test_start_on_irregular_track(void) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    RT_CHECK(rigCreate(&r, err));
    wrIrregularityDef id = wrDefaultIrregularityDef();
    RT_CHECK(wrIrregularityGenerate(&id, &r.irr, err, sizeof err) == WR_OK);
    wrTrackDef td = wrDefaultTrackDef();
    td.irregularity = r.irr;
    wrTrackDestroy(r.track);
    r.track = NULL;
    RT_CHECK(wrTrackCreate(&td, &r.track, err, sizeof err) == WR_OK);
    roVehicleDef d = roDefaultVehicleDef();
    give(&r, &d);
    roStatus s = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err);
    printf("  %s\n", err);
    RT_CHECK(s == RO_EINVAL && r.veh == NULL);
    RT_CHECK(strstr(err, "roVehicleDef.startX") && strstr(err, "fadeStart"));
    wrTrackDestroy(r.track);
    td.fadeStart = 0.5 * (d.bogieSpacing + d.wheelbase) + 0.5;
    td.fadeLength = 50.0;
    RT_CHECK(wrTrackCreate(&td, &r.track, err, sizeof err) == WR_OK);
    give(&r, &d);
    s = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err);
    RT_CHECK(s == RO_OK);
    if (s != RO_OK) printf("  %s\n", err);
    rigDestroy(&r);
}

/* A sub-step too long for the explicit Hertz contact is refused naming it and the longest one
 * accepted; the stepper's default (0.1 ms) and 0.2 ms are accepted (RO_VEHICLE_CONTACT_OMEGA_H). */
static void test_sub_step_too_long(void) {
    const int subSteps[3] = {1, 5, 10};
    const roStatus want[3] = {RO_EINVAL, RO_OK, RO_OK};
    for (int i = 0; i < 3; i++) {
        Rig r;
        char err[RO_ERR_MAX] = "";
        memset(&r, 0, sizeof r);
        wrTrackDef td = wrDefaultTrackDef();
        RT_CHECK(wrProfileCreateS1002(&r.wheel, err, sizeof err) == WR_OK);
        RT_CHECK(wrProfileCreate60E1(&r.rail, err, sizeof err) == WR_OK);
        RT_CHECK(wrTrackCreate(&td, &r.track, err, sizeof err) == WR_OK);
        r.world = dWorldCreate();
        dWorldSetGravity(r.world, 0, 0, -GRAV);
        roStepperDef sd = roDefaultStepperDef();
        sd.subSteps = subSteps[i];
        RT_CHECK(roStepperCreate(r.world, NULL, &sd, &r.st, err, sizeof err) == RO_OK);
        roVehicleDef d = roSeedVehicleDef();
        give(&r, &d);
        roStatus s = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err);
        printf("  %2d sub-steps per 1 ms: %s%s%s\n", subSteps[i], roStatusName(s),
               err[0] ? ": " : "", err);
        RT_CHECK(s == want[i]);
        if (s != RO_OK) RT_CHECK(strstr(err, "too long") && strstr(err, "roStepperDef.subSteps"));
        rigDestroy(&r);
    }
}

static void test_bad_definitions(void) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    int ok = rigCreate(&r, err);
    RT_CHECK(ok);
    if (!ok) {
        rigDestroy(&r);
        return;
    }
    roVehicleDef good = roSeedVehicleDef();
    give(&r, &good);
    RT_CHECK(roVehicleDefValidate(&good, err, sizeof err) == RO_OK);
    roVehicleDef d;
    /* non-positive mass or inertia */
    d = good;
    d.carBodyMass = 0.0;
    refused(&r, &d, "roVehicleDef.carBodyMass");
    d = good;
    d.wheelsetMass = -1836.0;
    refused(&r, &d, "roVehicleDef.wheelsetMass");
    d = good;
    d.bogieInertia[1] = 0.0;
    refused(&r, &d, "roVehicleDef.bogieInertia[1]");
    d = good;
    d.carBodyInertia[2] = NAN;
    refused(&r, &d, "roVehicleDef.carBodyInertia[2]");
    /* a wheelset that does not fit the gauge: flange backs 1.45 m apart on 1.435 m */
    d = good;
    d.wheelset.geometry.flangeBackSpacing = 1.45;
    refused(&r, &d, "flangeBackSpacing");
    /* negative stiffness (and damping) */
    d = good;
    d.primaryStiffness[2] = -50000.0;
    refused(&r, &d, "roVehicleDef.primaryStiffness[2]");
    d = good;
    d.secondaryStiffness[1] = -1.0;
    refused(&r, &d, "roVehicleDef.secondaryStiffness[1]");
    d = good;
    d.secondaryDamping[2] = -1.0;
    refused(&r, &d, "roVehicleDef.secondaryDamping[2]");
    /* attachment points outside any body */
    d = good;
    d.roofPoint[0] = 20.0;
    refused(&r, &d, "roVehicleDef.roofPoint[0]");
    d = good;
    d.roofPoint[2] = 3.0; /* 1.8 + 3 m above the rail, over the 3.9 m roof */
    refused(&r, &d, "roVehicleDef.roofPoint[2]");
    d = good;
    d.primaryHalfSpacing = 2.0;
    refused(&r, &d, "roVehicleDef.primaryHalfSpacing");
    d = good;
    d.secondaryHalfSpacing = 1.6;
    refused(&r, &d, "roVehicleDef.secondaryHalfSpacing");
    /* no profile, no cookie */
    d = good;
    d.wheelset.rail = NULL;
    refused(&r, &d, "roVehicleDef.wheelset: roWheelsetDef.rail");
    d = good;
    d.cookie = 0;
    refused(&r, &d, "roDefaultVehicleDef");
    /* after all this the good one builds */
    roVehicle *v = NULL;
    RT_CHECK(roStepperAddVehicle(r.st, &good, &v, err, sizeof err) == RO_OK);
    RT_CHECK(v != NULL);
    RT_CHECK(roVehicleBody(v, RO_VEHICLE_BODY_COUNT) == NULL);
    RT_CHECK(roVehicleWheelset(v, 4) == NULL);
    rigDestroy(&r);
}

int main(int argc, char **argv) {
    dInitODE2(0);
    RT_RUN(test_bad_definitions);
    RT_RUN(test_start_on_irregular_track);
    RT_RUN(test_sub_step_too_long);
    RT_RUN(test_static_manchester);
    RT_RUN(test_static_seed);
    RT_RUN(test_rolling);
    dCloseODE();
    return rtFinish();
}
