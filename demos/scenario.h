/* demos/scenario.h - the scenario of a railsim run: every parameter of every module, the
 * definitions of the libraries (ancfCatenaryDef, roVehicleDef, roPantographDef, ...) plus
 * what a run needs beyond them (profile files, irregularity, run length and procedure,
 * outputs), in one plain struct that a scenario file, --set and --preset fill.
 *
 *     rsScenario sc;
 *     rsScenarioDefault(&sc);                          the seed's integrated model
 *     rsScenarioLoad(&sc, "my.ini", err, sizeof err);  a file's keys over it
 *     rsScenarioSet(&sc, "vehicle.speed_kmh=300", err, sizeof err);
 *     rsScenarioDump(&sc, stdout);                     a commented scenario file
 *
 * The struct holds values only: no pointer to a library object (profiles, track,
 * irregularity, catenary are made from it by the run, demos/railsim.c), so a scenario can
 * be copied, compared and written back.  Strings are fixed arrays (paths up to
 * RS_PATH_MAX - 1 bytes). */
#ifndef RAILODE_DEMOS_SCENARIO_H
#define RAILODE_DEMOS_SCENARIO_H

#include <stddef.h>
#include <stdio.h>

#include "ancf_catenary.h"
#include "railode.h"
#include "ro_stats.h"
#include "wr_profile.h"
#include "wr_track.h"

#define RS_PATH_MAX 512
#define RS_PANTOGRAPHS_MAX 2
#define RS_ERR_MAX                                                                                 \
    512 /* recommended size of the error buffers below (a library's message                        \
           with the file, line, section and key before it) */

/* Which catenary the pantographs run under (rsScenario.catenaryModel). */
typedef enum rsCatenaryModel {
    RS_CATENARY_FLEXIBLE = 0, /* the ANCF catenary, stepped with the vehicle (default) */
    RS_CATENARY_RIGID = 1,    /* the contact wire held at its static shape */
    RS_CATENARY_LUMPED = 2    /* a spring under the head whose stiffness follows the ANCF
                                 catenary's static elasticity along the span */
} rsCatenaryModel;

/* A wheel or rail profile: the analytic one of the library (file empty) or a file read by
 * wrProfileLoad with the file def's options (mirrors, cant). */
typedef struct rsProfileSource {
    char file[RS_PATH_MAX]; /* "" = analytic: S1002 for a wheel, 60E1 (UIC60) for a rail */
    wrProfileFileDef read;  /* wrDefaultProfileFileDef() */
} rsProfileSource;

/* The track beyond wrTrackDef: its irregularity. */
typedef struct rsIrregularity {
    int enabled;                /* 1: an irregular track (default, the seed's), 0: ideal */
    char file[RS_PATH_MAX];     /* "" (default): synthesised from def; else a measured record read
                                   by wrIrregularityLoad with `load` (def is then unused) */
    wrIrregularityLoadDef load; /* wrDefaultIrregularityLoadDef() (units from the file) */
    wrIrregularityDef def;      /* wrDefaultIrregularityDef() (German high-speed low, seed 1) */
    double fadeGap;    /* the fade-in starts this far ahead of the leading wheelset [m]: 1 */
    double fadeLength; /* its length [m]: 50 (wr_track.h: no content at 1..30 m) */
} rsIrregularity;

/* What a run writes (demos layer). */
typedef struct rsOutput {
    char folder[RS_PATH_MAX]; /* "" = out/railsim-YYYYmmdd-HHMMSS (a new one each run) */
    int plots;                /* 1: gnuplot plots when gnuplot is installed (default), 0: none */
    double sampleRate;        /* time-series rows per simulated second [Hz]: 1000 (every
                                 macro step) */
    int progress;             /* 1: a progress line on a terminal (default), 0: never */
} rsOutput;

/* The run's procedure (the seed's section 5). */
typedef struct rsRun {
    double speed;      /* forward speed [m/s]: 250 km/h */
    double length;     /* track run of the vehicle after the settling [m]: 600 (the seed) */
    double settleTime; /* the static settling of vehicle and pantograph at rest, with the
                          static uplift force applied, before the run [s]: 1 */
    double startX;     /* track position of the car body's centre at the start [m]; without
                          a vehicle (vehicle 0) the first pantograph's head (its carrier) */
    rsCatenaryModel catenaryModel; /* RS_CATENARY_FLEXIBLE */
    int compare; /* 1: run all three catenary models and compare (railsim --compare) */
    int vehicle; /* 1: the vehicle runs, the pantographs on its roof (RO_BASE_BODY,
                    default); 0: no vehicle, the pantographs on carriers at `speed`
                    (RO_BASE_CARRIER, the EN 50318 case) */
} rsRun;

typedef struct rsScenario {
    char name[64]; /* the scenario's name (preset or file stem): "seed" */
    rsRun run;
    roVehicleDef vehicle;        /* wheelset.wheel/rail/track are set by the run, not here */
    rsProfileSource wheel, rail; /* both sides alike */
    wrTrackDef track;            /* irregularity set by the run from `irregularity` */
    rsIrregularity irregularity;
    ancfCatenaryDef catenary;
    roStepperDef stepper; /* the catenary's integrator (macro step), ODE sub-steps */
    int pantographs;      /* 1..RS_PANTOGRAPHS_MAX: 1 */
    roPantographDef pantograph[RS_PANTOGRAPHS_MAX]; /* base = RO_BASE_BODY on the roof */
    double pantographSpacing; /* the second pantograph this far behind the first [m] */
    roStatsDef stats;
    rsOutput output;
} rsScenario;

/* The embedded default: the seed's integrated model (vehicle of Table 1 completed as
 * documented in scenario.c, S1002 on UIC60 1:40, 600 m with irregularity, 10 spans of the
 * EN 50318 catenary, one pantograph on the roof, 250 km/h). */
void rsScenarioDefault(rsScenario *sc);

/* The built-in presets (names for --preset): rsPresetCount() of them. */
int rsPresetCount(void);
const char *rsPresetName(int i);
const char *rsPresetSummary(int i);
/* Fills *sc with preset `name`; 0 and a message naming the known presets when unknown. */
int rsScenarioPreset(rsScenario *sc, const char *name, char *err, size_t errSize);

/* Key by key, what a scenario file holds and where each value goes (the table of
 * scenario.c).  rsScenarioDump writes them all; a program's --help may list them. */
int rsSectionCount(void);
const char *rsSectionName(int i); /* "run", "vehicle", ... (NULL out of range) */
int rsSectionKeyCount(int i);     /* keys of section i, aliases included (-1 out of range) */
const char *rsSectionKeyName(int i, int k); /* key k of section i (NULL out of range) */

/* Reads a scenario file over *sc (keys not in the file keep their values).  Returns 1, or 0
 * with a message "FILE:LINE: [section] key: what was expected" for: a missing or unreadable
 * file, an unknown section or key, a key given twice (or with its alias: speed, speed_kmh),
 * a malformed, NaN, infinite or underflowing number, a value out of range, an unknown name
 * of an enum, a line that is no key, section or comment, an indented line that continues a
 * key other than a list, a NUL byte, a line longer than libinih's buffer (198 characters);
 * *sc is then unchanged.  Comments start a line with '#' or ';', or follow a value after
 * " ;".  A relative path (profiles, irregularity file) is taken from the file's folder and
 * stored absolute. */
int rsScenarioLoad(rsScenario *sc, const char *path, char *err, size_t errSize);
/* The same from text in memory (size bytes, not necessarily NUL-terminated), messages naming
 * `name` as the file: the parser of rsScenarioLoad, which reads the file and calls this. */
int rsScenarioLoadBuffer(rsScenario *sc, const char *text, size_t size, const char *name, char *err,
                         size_t errSize);
/* One "section.key=value" over *sc (the --set option); 1, or 0 with a message naming it. */
int rsScenarioSet(rsScenario *sc, const char *assignment, char *err, size_t errSize);
/* Checks the whole scenario (each library's Validate plus the cross-checks of a run);
 * 1, or 0 with a message naming section and key. */
int rsScenarioValidate(const rsScenario *sc, char *err, size_t errSize);
/* Writes *sc as a commented scenario file (every key, its unit, range and where its
 * default comes from, then the fields that are no keys) that rsScenarioLoad reads back to the
 * same values (rsScenarioEqual); numbers as the shortest of %.15g, %.16g, %.17g that reads
 * back exactly.  0 on a write error or a value a file cannot hold (a text with ';', control
 * characters or outer blanks, a line beyond libinih's buffer: a path of more than ~180
 * characters). */
int rsScenarioDump(const rsScenario *sc, FILE *f);
/* 1 when a and b hold the same value, bit for bit, in every key and in every field that is
 * no key (cookies, the fields the run derives; not the pointers, not padding); else 0 and
 * the first key that differs ("[vehicle] car_body_mass") in diff.  Load and set keep the
 * derived fields consistent with the keys. */
int rsScenarioEqual(const rsScenario *a, const rsScenario *b, char *diff, size_t diffSize);

/* What a run builds from a scenario (rsScenarioValidate builds them too, to check them; the
 * catenary is not built there, only validated).  Each returns 1, or 0 with a message naming
 * section and key; the objects are the caller's (wrProfileDestroy, wrIrregularityDestroy,
 * wrTrackDestroy). */
/* The wheel and rail profiles: the analytic S1002 and 60E1, or the files. */
int rsScenarioMakeProfiles(const rsScenario *sc, wrProfile **wheel, wrProfile **rail, char *err,
                           size_t errSize);
/* The irregularity (*irr NULL when irregularity.enabled is 0) and the track over it, the
 * irregularity faded in from irregularity.fadeGap ahead of the leading wheelset on
 * (wrTrackDef.fadeStart, fadeLength; the fade needs the vehicle's start, so without a vehicle
 * it starts at the track's origin). */
int rsScenarioMakeTrack(const rsScenario *sc, wrIrregularity **irr, wrTrack **track, char *err,
                        size_t errSize);
/* The vehicle's definition as the run uses it: sc->vehicle with startX and speed from [run]
 * and the wheelset's profiles and track (borrowed pointers, may be NULL for a check-free
 * copy). */
roVehicleDef rsScenarioVehicleDef(const rsScenario *sc, const wrProfile *wheel,
                                  const wrProfile *rail, const wrTrack *track);
/* Pantograph i's definition as the run uses it: base, startX, speed from [run] (carrier), or
 * the car body `carBody` with the mount point vehicle.roofPoint (the second pantograph
 * pantographSpacing behind the first). */
roPantographDef rsScenarioPantographDef(const rsScenario *sc, int i, dBodyID carBody);
/* Track position x of pantograph i's head at the start [m] (the roof point's x for a
 * vehicle, start_x less i spacings for carriers). */
double rsScenarioPantographStartX(const rsScenario *sc, int i);
/* The statistics' definition as the run uses it: sc->stats sampled at every macro step
 * (sampleRate = 1 / solver.macro_step). */
roStatsDef rsScenarioStatsDef(const rsScenario *sc);

#endif
