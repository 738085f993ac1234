/* test_validation_vehicle.c - the vehicle's running behaviour over whole runs (CTest label
 * `validation`): the hunting stability of the realistic preset on perfect straight track
 * below and above its critical speed, and both presets over the seed paper's 600 m of
 * irregular track at 250 km/h.
 *
 * The critical speed comes from `bench_vehicle --critical-speed --preset manchester` (a speed
 * sweep, 2 mm shift of the leading wheelset, stable when the largest |y| over the 6th second
 * is below half that of the first): between 301.6 and 303.1 km/h on this code.  The tests
 * below take 302 km/h and check the two sides the issue asks for, each against its own
 * criterion, so that a change of the vehicle model that moves the critical speed far shows
 * here. */
#include <stdlib.h>

#include "rtest.h"
#include "vehicle_rig.h"

#define V_CRIT (302.0 / 3.6) /* m/s, bench_vehicle --critical-speed --preset manchester */
#define SHIFT 2e-3           /* the disturbance of the leading wheelset [m] */

/* A flange contact on wheelset w (either wheel: roWheelState.flange) in the last sub-step. */
static int onFlange(const roVehicleState *s, int w) {
    return s->wheel[w][0].flange || s->wheel[w][1].flange;
}

static int allFinite(const roVehicleState *s) {
    for (int b = 0; b < RO_VEHICLE_BODY_COUNT; b++)
        for (int i = 0; i < 3; i++)
            if (!isfinite(s->body[b].position[i]) || !isfinite(s->body[b].velocity[i])) return 0;
    return 1;
}

/* The Manchester preset on perfect straight track at V after a 2 mm shift of wheelset 0,
 * T seconds: the largest |y| of wheelset 0 per second into peak[0 .. T-1], the flange
 * samples, finiteness.  0 when the rig or the run failed (printed). */
static int shiftedRun(double V, int T, double *peak, long *flange, int *finite) {
    Rig r;
    char err[RO_ERR_MAX] = "";
    roVehicleDef d = roDefaultVehicleDef();
    int ok = rigCreate(&r, err);
    if (ok) {
        give(&r, &d);
        d.speed = V;
        ok = roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err) == RO_OK;
    }
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s\n", err);
        rigDestroy(&r);
        return 0;
    }
    dBodyID w0 = roVehicleBody(r.veh, RO_VEHICLE_WHEELSET(0));
    const dReal *p = dBodyGetPosition(w0);
    dBodySetPosition(w0, p[0], SHIFT, p[2]);
    int perSecond = (int)lround(1.0 / roStepperMacroStep(r.st));
    roStatus st = RO_OK;
    roVehicleState s;
    *flange = 0;
    *finite = 1;
    for (int k = 0; k < T * perSecond && st == RO_OK; k++) {
        st = roStepperStep(r.st, err, sizeof err);
        roVehicleGetState(r.veh, &s);
        *finite = *finite && allFinite(&s);
        double y = fabs(s.body[RO_VEHICLE_WHEELSET(0)].position[1]);
        if (k % perSecond == 0) peak[k / perSecond] = 0.0;
        peak[k / perSecond] = fmax(peak[k / perSecond], y);
        *flange += onFlange(&s, 0);
    }
    RT_CHECK(st == RO_OK);
    if (st != RO_OK) printf("  %s\n", err);
    rigDestroy(&r);
    return st == RO_OK;
}

/* (1) At half the critical speed the 2 mm disturbance decays: the wheelset's kinematic
 * oscillation is damped by the creep forces (measured: the envelope falls to 2.5e-5 of
 * itself in 6 s; 1e-2 required, far below the sweep's criterion of one half). */
static void test_decays_at_half_critical(void) {
    double peak[6];
    long fl;
    int fin;
    if (!shiftedRun(0.5 * V_CRIT, 6, peak, &fl, &fin)) return;
    printf("  %.0f km/h (half the critical speed): largest |y| of wheelset 0 per second:",
           0.5 * V_CRIT * 3.6);
    for (int i = 0; i < 6; i++)
        printf(" %.4f", 1e3 * peak[i]);
    printf(" mm; flange samples %ld\n", fl);
    RT_CHECK(fin);
    RT_CHECK(peak[5] < 0.01 * peak[0]);
    RT_CHECK(fl == 0);
}

/* (2) Well above it (1.3 times) the disturbance grows into a bounded limit cycle with
 * flange contact: the peaks of the last two seconds agree within 1 % (a settled cycle: 0.02 %
 * measured), the
 * amplitude is the flangeway clearance, not more (the flanges bound it: S1002 on 60E1 1:40 at
 * 1435 mm touches its flange near 6-7 mm; 12 mm would be a wheel climbing), the run stays
 * finite. */
static void test_limit_cycle_above(void) {
    double peak[8];
    long fl;
    int fin;
    if (!shiftedRun(1.3 * V_CRIT, 8, peak, &fl, &fin)) return;
    printf("  %.0f km/h (1.3 x critical): largest |y| of wheelset 0 per second:",
           1.3 * V_CRIT * 3.6);
    for (int i = 0; i < 8; i++)
        printf(" %.4f", 1e3 * peak[i]);
    printf(" mm; flange samples %ld of %d\n", fl, 8000);
    RT_CHECK(fin);
    RT_CHECK(peak[7] > 2.0 * SHIFT);
    RT_REL(peak[7], peak[6], 0.01);
    RT_CHECK(peak[7] < 12e-3);
    RT_CHECK(fl > 100);
}

/* The mean vertical level of the two rails under x (the track's irregularity). */
static double railLevel(const wrTrack *t, double x) {
    wrRailIrregularity ir;
    char err[WR_ERR_MAX];
    if (wrTrackIrregularityAt(t, x, &ir, err, sizeof err) != WR_OK) return NAN;
    return 0.5 * (ir.zL + ir.zR);
}

/* The lateral position of the track's centre line under x (the rails' mean). */
static double railCentre(const wrTrack *t, double x) {
    wrRailIrregularity ir;
    char err[WR_ERR_MAX];
    if (wrTrackIrregularityAt(t, x, &ir, err, sizeof err) != WR_OK) return NAN;
    return 0.5 * (ir.yL + ir.yR);
}

/* A centred moving average over n samples of v[0 .. len-1] (shorter at the ends). */
static double shortWaveRms(const double *v, int len, int n) {
    double s2 = 0.0;
    for (int i = 0; i < len; i++) {
        int a = i - n / 2 < 0 ? 0 : i - n / 2, b = i + n / 2 >= len ? len - 1 : i + n / 2;
        double m = 0.0;
        for (int j = a; j <= b; j++)
            m += v[j];
        m /= (double)(b - a + 1);
        s2 += (v[i] - m) * (v[i] - m);
    }
    return sqrt(s2 / len);
}

/* One preset over the seed's 600 m at 250 km/h on the German low-level spectrum (seed 1,
 * wavelengths 1..120 m), faded in from 1 m ahead of the leading wheelset over 50 m. */
typedef struct IrregularRun {
    int ok;          /* the run went to its end */
    roStatus status; /* of the last step */
    double tEnd;     /* the stepper's time at the end [s] */
    char err[RO_ERR_MAX];
    double rollMax;     /* |car body roll| [rad] */
    double followWorst; /* |wheelset 0 height change - rail level change| [m] while the
                           wheelset is within 2 mm of the track's centre line (further out
                           the rolling radii lift it: ~1 mm at the flange) */
    long followSamples;
    double rms[3];      /* vertical displacement: wheelset 0, bogie 0, car body [m] */
    double shortRms[3]; /* its part above twice the bogie's bounce frequency on the primary
                           suspension, f_b = sqrt(4 k_pz / m_b) / 2 pi (a moving average
                           over 1 / (2 f_b) removed): where a suspension isolates */
    double fb;          /* f_b [Hz] */
    double qMax, yqMax, q0;
    long flange;
} IrregularRun;

static IrregularRun irregularRun(roVehicleDef d, const char *name) {
    IrregularRun out;
    memset(&out, 0, sizeof out);
    const double V = 250.0 / 3.6, length = 600.0;
    Rig r;
    char err[RO_ERR_MAX] = "";
    int ok = rigCreate(&r, err);
    if (ok) {
        wrIrregularityDef id = wrDefaultIrregularityDef();
        wrTrackDef td = wrDefaultTrackDef();
        ok = wrIrregularityGenerate(&id, &r.irr, err, sizeof err) == WR_OK;
        td.irregularity = r.irr;
        td.fadeStart = 0.5 * (d.bogieSpacing + d.wheelbase) + 1.0;
        td.fadeLength = 50.0;
        wrTrackDestroy(r.track);
        r.track = NULL;
        ok = ok && wrTrackCreate(&td, &r.track, err, sizeof err) == WR_OK;
        give(&r, &d);
        d.speed = V;
        ok = ok && roStepperAddVehicle(r.st, &d, &r.veh, err, sizeof err) == RO_OK;
    }
    RT_CHECK(ok);
    if (!ok) {
        printf("  %s: %s\n", name, err);
        rigDestroy(&r);
        return out;
    }
    const int idx[3] = {RO_VEHICLE_WHEELSET(0), RO_VEHICLE_BOGIE(0), RO_VEHICLE_CAR_BODY};
    int steps = (int)lround(length / V / roStepperMacroStep(r.st));
    double *z[3];
    for (int i = 0; i < 3; i++)
        z[i] = calloc((size_t)steps, sizeof(double));
    double z0[3];
    for (int i = 0; i < 3; i++)
        z0[i] = dBodyGetPosition(roVehicleBody(r.veh, idx[i]))[2];
    out.q0 = roVehicleStaticWheelLoad(r.veh);
    roStatus st = RO_OK;
    roVehicleState s;
    int n = 0;
    for (; n < steps && st == RO_OK; n++) {
        st = roStepperStep(r.st, err, sizeof err);
        roVehicleGetState(r.veh, &s);
        for (int i = 0; i < 3; i++)
            z[i][n] = s.body[idx[i]].position[2] - z0[i];
        out.rollMax = fmax(out.rollMax, fabs(s.carBodyRoll));
        const double *pw = s.body[RO_VEHICLE_WHEELSET(0)].position;
        if (fabs(pw[1] - railCentre(r.track, pw[0])) < 2e-3) {
            out.followWorst = fmax(out.followWorst, fabs(z[0][n] - railLevel(r.track, pw[0])));
            out.followSamples++;
        }
        for (int w = 0; w < 4; w++) {
            out.flange += onFlange(&s, w);
            for (int side = 0; side < 2; side++) {
                out.qMax = fmax(out.qMax, s.wheel[w][side].Q);
                if (isfinite(s.wheel[w][side].yq))
                    out.yqMax = fmax(out.yqMax, fabs(s.wheel[w][side].yq));
            }
        }
    }
    out.ok = st == RO_OK;
    out.status = st;
    out.tEnd = roStepperTime(r.st);
    snprintf(out.err, sizeof out.err, "%s", err);
    if (!out.ok)
        printf("  %s stopped after %.3f s (x = %.1f m): %s\n", name, out.tEnd, V * out.tEnd, err);
    out.fb = sqrt(4.0 * d.primaryStiffness[2] / d.bogieMass) / (2.0 * M_PI);
    int avg = (int)lround(1.0 / (2.0 * out.fb) / roStepperMacroStep(r.st));
    for (int i = 0; i < 3; i++) {
        double s2 = 0.0;
        for (int k = 0; k < n; k++)
            s2 += z[i][k] * z[i][k];
        out.rms[i] = sqrt(s2 / n);
        out.shortRms[i] = shortWaveRms(z[i], n, avg);
        free(z[i]);
    }
    printf("  %s, 600 m at 250 km/h, irregular: vertical displacement rms wheelset 0 / bogie 0 "
           "/ car body %.3f / %.3f / %.3f mm, above %.1f Hz (2 f_b) %.3f / %.3f / %.3f mm; "
           "wheelset 0 off the rails' level by at most %.3f mm (%ld samples within 2 mm of the "
           "centre line); car body roll up to %.1f mrad; largest Q %.1f kN (static %.1f), "
           "|Y/Q| %.2f, flange samples %ld\n",
           name, 1e3 * out.rms[0], 1e3 * out.rms[1], 1e3 * out.rms[2], 2.0 * out.fb,
           1e3 * out.shortRms[0], 1e3 * out.shortRms[1], 1e3 * out.shortRms[2],
           1e3 * out.followWorst, out.followSamples, 1e3 * out.rollMax, 1e-3 * out.qMax,
           1e-3 * out.q0, out.yqMax, out.flange);
    rigDestroy(&r);
    return out;
}

/* (3) The realistic preset over the seed's run: it completes, the wheelset follows the rails
 * (its height change is the rails' mean level change within the Hertz approach's variation,
 * delta ~ Q^(2/3) of ~0.1 mm: 0.2 mm), the suspension isolates (the vertical motion above
 * the primary's bounce frequency falls from wheelset to bogie to car body: the seed's Fig. 10,
 * the bogie's smaller than the wheelset's), the car body stays upright. */
static void test_manchester_irregular(void) {
    IrregularRun a = irregularRun(roDefaultVehicleDef(), "Manchester preset");
    RT_CHECK(a.ok);
    if (!a.ok) return;
    RT_CHECK(a.followWorst < 2e-4 && a.followSamples > 1000);
    RT_CHECK(a.shortRms[1] < a.shortRms[0]);
    RT_CHECK(a.shortRms[2] < a.shortRms[1]);
    RT_CHECK(a.rollMax < 0.01);
}

/* (4) The seed preset over the same run rolls over as its static roll stiffness predicts
 * (railode.h roSeedVehicleDef: the secondary's 4 k_z b^2 below m_c g h): the reported
 * instability of the documented parameters in 3-D, not tuned away.  The prediction is
 * computed here from the definition; the run must show it and stop cleanly, with
 * RO_EUNSTABLE naming the roll (roVehicleDef.rollLimit), not crash or run on with the car
 * body on its side; up to there the wheelset followed its rails. */
static void test_seed_irregular(void) {
    roVehicleDef d = roSeedVehicleDef();
    double kRoll = 4.0 * d.secondaryStiffness[2] * d.secondaryHalfSpacing * d.secondaryHalfSpacing;
    double kGrav = d.carBodyMass * GRAV * (d.carBodyHeight - d.secondaryHeight);
    printf("  seed preset: secondary roll stiffness %.0f kN m/rad against gravity's %.0f kN "
           "m/rad: %s predicted\n",
           1e-3 * kRoll, 1e-3 * kGrav, kRoll < kGrav ? "unstable in roll" : "stable");
    IrregularRun a = irregularRun(d, "seed preset");
    RT_CHECK(kRoll < kGrav);
    RT_CHECK(!a.ok && a.status == RO_EUNSTABLE && strstr(a.err, "rolled") != NULL);
    RT_CHECK(a.rollMax > 0.1);
    RT_CHECK(a.followWorst < 2e-4 && a.followSamples > 1000);
    /* until it rolls over: the seed's Fig. 10, the bogie's vertical motion smaller than the
     * wheelset's (its primary is soft: f_b = 1.15 Hz), above 2 f_b and in all */
    RT_CHECK(a.shortRms[1] < a.shortRms[0]);
    RT_CHECK(a.rms[1] < a.rms[0]);
}

int main(int argc, char **argv) {
    dInitODE2(0);
    RT_RUN(test_decays_at_half_critical);
    RT_RUN(test_limit_cycle_above);
    RT_RUN(test_manchester_irregular);
    RT_RUN(test_seed_irregular);
    dCloseODE();
    return rtFinish();
}
