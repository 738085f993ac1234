/* test_vehicle_running.c - the vehicle running at a held speed (railode.h, roVehicleDef
 * speedControl, roVehicleGetState).
 *
 * References:
 *  - a centred symmetric vehicle on straight ideal track (S1002 on 60E1 1:40, 1435 mm) has
 *    nothing to excite it: held at 30 m/s it runs at that speed (0.1 % after a 0.1 s start),
 *    every wheelset stays on the track centre (0.1 mm), every wheel carries its static load
 *    Q0 = (m_c / 2 + m_b) g / 4 + m_w g / 2 (1 %: the vertical dynamics are at rest; what
 *    remains is the Hertz contact's response to the pitch of the creep forces' lever arms),
 *    and the wheelsets spin at V / r0, r0 the rolling radius of the centred wheelset
 *    (0.5 %: the creepage of a free-rolling wheelset is the resistance's, ~1e-5);
 *  - Newton along x for the whole vehicle: the motor's force plus the rails' x forces on the
 *    8 wheels equal the rate of the total momentum (the motor's force is the sum of the
 *    longitudinal creep forces in a steady run), 1 % of the largest force of the window;
 *  - determinism: two runs give the same state bit for bit (the hash of roVehicleState);
 *  - a 2 mm lateral offset of the leading wheelset at 20 m/s: the kinematic (Klingel)
 *    motion of the wheelset in its bogie; it decays below the critical speed.  The test
 *    prints the envelope per 0.5 s and checks it does not grow beyond the initial offset
 *    (a growth would be reported as above the critical speed, not tuned away). */
#include "railode.h"
#include "ro_internal.h"
#include "rtest.h"
#include "vehicle_rig.h"

#include <math.h>
#include <string.h>

/* The rig with the vehicle of d at speed V. 0 on failure. */
static int rigCreateVehicle(Rig *r, roVehicleDef d, double V, char *err) {
    if (!rigCreate(r, err)) return 0;
    give(r, &d);
    d.speed = V;
    return roStepperAddVehicle(r->st, &d, &r->veh, err, RO_ERR_MAX) == RO_OK;
}

/* rigCreateVehicle with the test's failure handling: on failure a failed check, the message
 * printed and the rig freed; 1 when it is ready. */
static int rigOpenVehicle(Rig *r, roVehicleDef d, double V, char *err) {
    int ok = rigCreateVehicle(r, d, V, err);
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(r);
    }
    return ok;
}

static double spinOf(const roVehicleBodyState *b) {
    /* the angular velocity along the axle (body y = column 1 of the rotation) */
    return b->angularVelocity[0] * b->rotation[1] + b->angularVelocity[1] * b->rotation[4] +
           b->angularVelocity[2] * b->rotation[7];
}

static double totalMomentumX(const roVehicleDef *d, const roVehicleState *s) {
    double p = d->carBodyMass * s->body[0].velocity[0];
    for (int i = 0; i < 2; i++)
        p += d->bogieMass * s->body[RO_VEHICLE_BOGIE(i)].velocity[0];
    for (int k = 0; k < 4; k++)
        p += d->wheelsetMass * s->body[RO_VEHICLE_WHEELSET(k)].velocity[0];
    return p;
}

static double railForceX(const roVehicleState *s) {
    double f = 0.0;
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 2; j++)
            f += s->wheel[k][j].force[0];
    return f;
}

/* (1) 30 m/s held on straight ideal track for 2 s. */
static void test_held_speed(void) {
    const double V = 30.0, T = 2.0, tStart = 0.1;
    Rig r;
    char err[RO_ERR_MAX] = "";
    roVehicleDef d = roDefaultVehicleDef();
    int ok = rigCreateVehicle(&r, d, V, err);
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(&r);
        return;
    }
    double Q0 = roVehicleStaticWheelLoad(r.veh);
    roVehicleState s, prev;
    roVehicleGetState(r.veh, &prev);
    RT_CHECK(prev.elementCount == 12);
    roStatus st = RO_OK;
    int steps = (int)lround(T / roStepperMacroStep(r.st));
    double dv = 0.0, ymax = 0.0, qdev = 0.0, spinDev = 0.0, r0 = NAN;
    double balWorst = 0.0, fScale = 0.0, motorMax = 0.0, motorMean = 0.0, creepMean = 0.0;
    int nMean = 0;
    double P0 = NAN, t0 = NAN;
    for (int n = 0; n < steps && st == RO_OK; n++) {
        st = roStepperStep(r.st, err, sizeof err);
        roVehicleGetState(r.veh, &s);
        double h = s.time - prev.time;
        /* Newton along x over the macro step: the forces of its last sub-step stand for the
         * step (they change by far less than 1 % in 1 ms in this run) */
        double dP = (totalMomentumX(&d, &s) - totalMomentumX(&d, &prev)) / h;
        double F = s.motorForce + railForceX(&s);
        fScale = fmax(fScale, fmax(fabs(s.motorForce), fabs(railForceX(&s))));
        if (s.time > tStart) {
            if (isnan(P0)) {
                P0 = totalMomentumX(&d, &prev);
                t0 = prev.time;
            }
            balWorst = fmax(balWorst, fabs(F - dP));
            dv = fmax(dv, fabs(s.body[0].velocity[0] - V) / V);
            motorMax = fmax(motorMax, fabs(s.motorForce));
            motorMean += s.motorForce;
            creepMean += railForceX(&s);
            nMean++;
            for (int k = 0; k < 4; k++) {
                const roVehicleBodyState *b = &s.body[RO_VEHICLE_WHEELSET(k)];
                ymax = fmax(ymax, fabs(b->position[1]));
                double rr =
                    0.5 * (s.wheel[k][0].pt[0].rollingRadius + s.wheel[k][1].pt[0].rollingRadius);
                if (isnan(r0)) r0 = rr;
                spinDev = fmax(spinDev, fabs(spinOf(b) - V / r0) / (V / r0));
                for (int j = 0; j < 2; j++)
                    qdev = fmax(qdev, fabs(s.wheel[k][j].force[2] - Q0) / Q0);
            }
        }
        prev = s;
    }
    RT_CHECK(st == RO_OK);
    if (st != RO_OK) printf("  %s\n", err);
    motorMean /= nMean;
    creepMean /= nMean;
    double dPmean = (totalMomentumX(&d, &s) - P0) / (s.time - t0);
    printf("  30 m/s held, %.2f s: car body speed off V by at most %.2e after %.2f s; "
           "wheelsets' |y| at most %.3e mm; wheel loads off Q0 = %.1f N by at most %.2e; "
           "spin off V / r0 (r0 = %.5f m) by at most %.2e\n",
           s.time, dv, tStart, 1e3 * ymax, Q0, qdev, r0, spinDev);
    printf("  motor force: mean %.3f N, largest |F| %.3f N; rails' x forces mean %.3f N; "
           "Newton along x (motor + rails - dP/dt) worst %.3e N, largest force of the run "
           "%.3f N; mean dP/dt %.3f N (motor - (dP/dt - rails) = %.3e N)\n",
           motorMean, motorMax, creepMean, balWorst, fScale, dPmean,
           motorMean - (dPmean - creepMean));
    printf("  element 0 (primary 0L) force (%.1f, %.1f, %.1f) N, element 8 (secondary 0L) "
           "(%.1f, %.1f, %.1f) N\n",
           s.element[0].force[0], s.element[0].force[1], s.element[0].force[2],
           s.element[8].force[0], s.element[8].force[1], s.element[8].force[2]);
    RT_NEAR(dv, 0.0, 1e-3);
    RT_NEAR(ymax, 0.0, 1e-4);
    RT_NEAR(qdev, 0.0, 1e-2);
    RT_NEAR(spinDev, 0.0, 5e-3);
    RT_NEAR(balWorst, 0.0, 1e-2 * fScale);
    /* the mean over the window: the motor's force is minus the rails' plus what the
     * vehicle's momentum took */
    RT_NEAR(motorMean, dPmean - creepMean, 1e-2 * fabs(motorMean));
    RT_CHECK(motorMean > 0.0); /* the motor pushes against the rolling resistance */
    for (int k = 0; k < 4; k++)
        for (int w = 0; w < RO_WARN_COUNT; w++)
            RT_CHECK(roWheelsetWarningCount(roVehicleWheelset(r.veh, k), (roWarning)w) == 0);
    rigDestroy(&r);
}

/* The hash of the vehicle's state after `seconds` at speed V, 0 on failure. */
static unsigned long long runHash(double V, double seconds) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    unsigned long long h = 0;
    if (rigCreateVehicle(&r, roDefaultVehicleDef(), V, err)) {
        int steps = (int)lround(seconds / roStepperMacroStep(r.st));
        roStatus st = RO_OK;
        h = RT_HASH_START;
        for (int n = 0; n < steps && st == RO_OK; n++) {
            st = roStepperStep(r.st, err, sizeof err);
            roVehicleState s;
            roVehicleGetState(r.veh, &s);
            h = rtHash(h, s.body, sizeof s.body);
            h = rtHash(h, &s.motorForce, sizeof s.motorForce);
            for (int k = 0; k < 4; k++)
                for (int j = 0; j < 2; j++)
                    h = rtHash(h, s.wheel[k][j].force, sizeof s.wheel[k][j].force);
        }
        if (st != RO_OK) h = 0;
    }
    if (!h) printf("  %s\n", err);
    rigDestroy(&r);
    return h;
}

/* (2) Two runs of 0.3 s at 30 m/s, bit for bit. */
static void test_determinism(void) {
    unsigned long long a = runHash(30.0, 0.3), b = runHash(30.0, 0.3);
    printf("  hashes %016llx %016llx\n", a, b);
    RT_CHECK(a != 0 && a == b);
}

/* (3) The leading wheelset 2 mm off centre at the start, 20 m/s held. */
static void test_lateral_offset(void) {
    const double V = 20.0, T = 3.0, y0 = 2e-3;
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpenVehicle(&r, roDefaultVehicleDef(), V, err)) return;
    dBodyID w0 = roVehicleBody(r.veh, RO_VEHICLE_WHEELSET(0));
    const dReal *p = dBodyGetPosition(w0);
    dBodySetPosition(w0, p[0], y0, p[2]);
    int steps = (int)lround(T / roStepperMacroStep(r.st)), per = steps / 6;
    double env[6] = {0}, ymaxAll = 0.0;
    roStatus st = RO_OK;
    for (int n = 0; n < steps && st == RO_OK; n++) {
        st = roStepperStep(r.st, err, sizeof err);
        double y = fabs(dBodyGetPosition(w0)[1]);
        env[n / per < 6 ? n / per : 5] = fmax(env[n / per < 6 ? n / per : 5], y);
        ymaxAll = fmax(ymaxAll, y);
    }
    RT_CHECK(st == RO_OK);
    if (st != RO_OK) printf("  %s\n", err);
    printf("  2 mm offset of wheelset 0 at 20 m/s: largest |y| per 0.5 s:");
    for (int i = 0; i < 6; i++)
        printf(" %.4f", 1e3 * env[i]);
    printf(" mm (ratio last / first %.3f)\n", env[5] / env[0]);
    RT_CHECK(env[5] < env[0]);
    RT_CHECK(ymaxAll <= 1.05 * y0);
    rigDestroy(&r);
}

/* (5) roVehicleSetSpeed: a step from 30 to 28 m/s is reached at the rate the traction bound
 * allows (a = F_max / m_total: the motor pulls at its bound, within 1 %, until it is there),
 * then held; a ramp followed step by step stays on it; bad calls are refused naming why. */
static void test_set_speed(void) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    roVehicleDef d = roDefaultVehicleDef();
    d.tractionForceMax = 2e4; /* a = 0.45 m/s^2 on 44 482 kg: 2 m/s in 4.4 s */
    int ok = rigCreateVehicle(&r, d, 30.0, err);
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(&r);
        return;
    }
    /* the wheelsets' spin slows with them: their spin inertia counts as 4 I_y / r0^2 of mass */
    double r0 = d.wheelset.geometry.wheelRadius;
    double mTot =
        d.carBodyMass + 2 * d.bogieMass + 4 * d.wheelsetMass + 4 * d.wheelsetInertia[1] / (r0 * r0);
    RT_CHECK(roVehicleSetSpeed(r.veh, 28.0, err, sizeof err) == RO_OK);
    roStatus st = RO_OK;
    roVehicleState s;
    double tReach = NAN, forceDev = 0.0;
    for (int n = 0; n < 6000 && st == RO_OK; n++) {
        st = roStepperStep(r.st, err, sizeof err);
        roVehicleGetState(r.veh, &s);
        double v = s.body[0].velocity[0];
        if (isnan(tReach) && v < 28.0 + 1e-6) tReach = s.time;
        if (n > 10 && v > 28.2) forceDev = fmax(forceDev, fabs(s.motorForce + d.tractionForceMax));
    }
    RT_CHECK(st == RO_OK);
    double tWant = 2.0 * mTot / d.tractionForceMax;
    printf("  30 -> 28 m/s with a 20 kN bound: reached after %.3f s (2 m_eff / F_max = %.3f s), "
           "motor force off -20 kN by at most %.1f N on the way; at %.1f s: %.9f m/s\n",
           tReach, tWant, forceDev, s.time, s.body[0].velocity[0]);
    /* measured 0.5 % longer: the longitudinal creep of the braked wheelsets (they lag the
     * car body through the suspension) is not in the momentum estimate; 1 % allowed */
    RT_REL(tReach, tWant, 0.01);
    RT_CHECK(forceDev < 0.01 * d.tractionForceMax);
    RT_NEAR(s.body[0].velocity[0], 28.0, 1e-6);
    /* a ramp of -0.2 m/s^2 set every macro step: the target moves 2e-4 m/s per step; the
     * motor holds it within a twentieth of that (1e-5 m/s; 1e-6 measured) */
    double worst = 0.0;
    for (int n = 0; n < 2000 && st == RO_OK; n++) {
        double target = 28.0 - 0.2 * (n + 1) * 1e-3;
        RT_CHECK(roVehicleSetSpeed(r.veh, target, err, sizeof err) == RO_OK);
        st = roStepperStep(r.st, err, sizeof err);
        roVehicleGetState(r.veh, &s);
        worst = fmax(worst, fabs(s.body[0].velocity[0] - target));
    }
    printf("  ramp -0.2 m/s^2 over 2 s: off the target by at most %.2e m/s\n", worst);
    RT_CHECK(st == RO_OK);
    RT_NEAR(worst, 0.0, 1e-5);
    RT_CHECK(roVehicleSetSpeed(r.veh, -1.0, err, sizeof err) == RO_EINVAL);
    RT_CHECK(strstr(err, "roVehicleSetSpeed: speed = -1 is out of range") != NULL);
    printf("  %s\n", err);
    RT_CHECK(roVehicleSetSpeed(r.veh, 250.0, err, sizeof err) == RO_EINVAL);
    RT_CHECK(roVehicleSetSpeed(NULL, 20.0, err, sizeof err) == RO_EINVAL);
    rigDestroy(&r);
    d = roDefaultVehicleDef();
    d.speedControl = RO_SPEED_FREE;
    ok = rigCreateVehicle(&r, d, 30.0, err);
    RT_CHECK(ok);
    if (ok) {
        RT_CHECK(roVehicleSetSpeed(r.veh, 20.0, err, sizeof err) == RO_EINVAL);
        RT_CHECK(strstr(err, "RO_SPEED_FREE") != NULL);
        printf("  %s\n", err);
    }
    rigDestroy(&r);
}

/* (4) RO_SPEED_FREE: no motor (force 0), the vehicle coasts at its start speed; the two
 * new fields refused out of range with the field named. */
static void test_free_and_fields(void) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    roVehicleDef d = roDefaultVehicleDef();
    d.speedControl = RO_SPEED_FREE;
    int ok = rigCreateVehicle(&r, d, 30.0, err);
    RT_CHECK(ok);
    if (ok) {
        roStatus st = RO_OK;
        for (int n = 0; n < 200 && st == RO_OK; n++)
            st = roStepperStep(r.st, err, sizeof err);
        RT_CHECK(st == RO_OK);
        roVehicleState s;
        roVehicleGetState(r.veh, &s);
        printf("  free, after %.2f s: motor force %g N, car body at %.6f m/s\n", s.time,
               s.motorForce, s.body[0].velocity[0]);
        RT_CHECK(s.motorForce == 0.0);
        /* the rolling resistance (~8 N of the held run) takes 4e-5 m/s in 0.2 s */
        RT_NEAR(s.body[0].velocity[0], 30.0, 1e-3);
    } else {
        printf("  %s\n", err);
    }
    d = roDefaultVehicleDef();
    d.wheelset.wheel = r.wheel;
    d.wheelset.rail = r.rail;
    d.wheelset.track = r.track;
    d.speedControl = 2;
    RT_CHECK(roVehicleDefValidate(&d, err, sizeof err) == RO_EINVAL);
    RT_CHECK(strstr(err, "roVehicleDef.speedControl") != NULL);
    printf("  %s\n", err);
    d.speedControl = RO_SPEED_HELD;
    d.tractionForceMax = 0.0;
    RT_CHECK(roVehicleDefValidate(&d, err, sizeof err) == RO_EINVAL);
    RT_CHECK(strstr(err, "roVehicleDef.tractionForceMax") != NULL);
    printf("  %s\n", err);
    roVehicleState z;
    roVehicleGetState(NULL, &z);
    RT_CHECK(isnan(z.time) && z.elementCount == 0);
    RT_CHECK(roVehicleElement(r.veh, 12) == NULL && roVehicleElement(r.veh, 11) != NULL);
    rigDestroy(&r);
}

/* One instability case: the leading wheelset of a 20 m/s run given velocity (vy, vz) at
 * the start; the run must stop with `want`, the message naming the time, the wheelset and
 * `cause`, and the model refuse to go on (ESTATE). */
static void instability(double vy, double vz, roStatus want, const char *cause) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    if (!rigOpenVehicle(&r, roDefaultVehicleDef(), 20.0, err)) return;
    dBodyID w0 = roVehicleBody(r.veh, RO_VEHICLE_WHEELSET(0));
    const dReal *v = dBodyGetLinearVel(w0);
    dBodySetLinearVel(w0, v[0], vy, vz);
    roStatus st = RO_OK;
    int n = 0;
    for (; n < 1000 && st == RO_OK; n++)
        st = roStepperStep(r.st, err, sizeof err);
    printf("  wheelset 0 given (vy, vz) = (%g, %g) m/s: status %d after %d steps: %s\n", vy, vz,
           (int)st, n, err);
    RT_CHECK(st == want);
    RT_CHECK(strstr(err, "t = ") != NULL);
    RT_CHECK(strstr(err, "wheelset 0") != NULL);
    RT_CHECK(strstr(err, cause) != NULL);
    char err2[RO_ERR_MAX] = "";
    RT_CHECK(roStepperStep(r.st, err2, sizeof err2) == RO_ESTATE);
    rigDestroy(&r);
}

/* (5) Instability stops the run, no crash and no ODE abort: a lateral blow of 3 m/s on the
 * leading wheelset (the flange impact drives the Hertz contact beyond maxPenetration: a
 * diverging contact, ENAN) and an upward throw of 6 m/s (the wheels lift off beyond
 * liftLimit: left the rail, ENOCONTACT). */
static void test_instability_stops(void) {
    instability(3.0, 0.0, RO_EUNSTABLE, "maxPenetration");
    instability(0.0, 6.0, RO_ENOCONTACT, "left its rail");
}

int main(int argc, char **argv) {
    dInitODE2(0);
    RT_RUN(test_held_speed);
    RT_RUN(test_determinism);
    RT_RUN(test_lateral_offset);
    RT_RUN(test_free_and_fields);
    RT_RUN(test_set_speed);
    RT_RUN(test_instability_stops);
    dCloseODE();
    return rtFinish();
}
