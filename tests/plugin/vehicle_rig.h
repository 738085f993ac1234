/* vehicle_rig.h - the world, stepper, profiles (analytic S1002 on 60E1) and ideal straight
 * track a vehicle test runs on, shared by test_vehicle.c and test_vehicle_running.c. */
#ifndef VEHICLE_RIG_H
#define VEHICLE_RIG_H

#include "railode.h"

#include <string.h>

#define GRAV 9.81

typedef struct Rig {
    dWorldID world;
    roStepper *st;
    wrProfile *wheel, *rail;
    wrTrack *track;
    wrIrregularity *irr; /* of the track, NULL for the ideal one */
    roVehicle *veh;
} Rig;

static void rigDestroy(Rig *r) {
    roStepperDestroy(r->st);
    if (r->world) dWorldDestroy(r->world);
    wrTrackDestroy(r->track);
    wrIrregularityDestroy(r->irr);
    wrProfileDestroy(r->wheel);
    wrProfileDestroy(r->rail);
    memset(r, 0, sizeof *r);
}

/* The world (gravity GRAV), stepper, profiles and track; no vehicle yet. 0 on failure. */
static int rigCreate(Rig *r, char *err) {
    memset(r, 0, sizeof *r);
    wrTrackDef td = wrDefaultTrackDef();
    if (wrProfileCreateS1002(&r->wheel, err, RO_ERR_MAX) != WR_OK ||
        wrProfileCreate60E1(&r->rail, err, RO_ERR_MAX) != WR_OK ||
        wrTrackCreate(&td, &r->track, err, RO_ERR_MAX) != WR_OK)
        return 0;
    r->world = dWorldCreate();
    dWorldSetGravity(r->world, 0, 0, -GRAV);
    roStepperDef sd = roDefaultStepperDef();
    return roStepperCreate(r->world, NULL, &sd, &r->st, err, RO_ERR_MAX) == RO_OK;
}

/* The rig's profiles and track into a vehicle definition. */
static void give(Rig *r, roVehicleDef *d) {
    d->wheelset.wheel = r->wheel;
    d->wheelset.rail = r->rail;
    d->wheelset.track = r->track;
}

#endif
