/* scenario.c - the scenario of a railsim run: one table of keys, the INI reader over it
 * (inih), --set, the checks, the commented dump and the presets.
 *
 * The table.  One row per key: section, key, type, the field's offset in rsScenario (or in
 * the section's struct, for the sections that repeat a struct: [pantograph] and
 * [pantograph2], [contact_wire] and [messenger_wire]), unit, accepted range (in the unit of
 * the file's value), the library field the row sets as the libraries' Validate messages name
 * it (so that a library's message about "roVehicleDef.carBodyMass" comes back as "[vehicle]
 * car_body_mass"), and a one-line doc with the default's source (taken from the field's
 * comment in the library header).  Everything else (load, set, dump, equality, the range
 * check of rsScenarioValidate) walks the table: a field added to a library is one row here.
 *
 * Fields that are not keys (kNotSettable below, listed in every dump): the cookies, the
 * pointers (names, borrowed bodies, profiles, track, per-span arrays), and the fields the run
 * derives from other keys (the vehicle's and pantographs' start and speed from [run], the
 * statistics' sample rate from the macro step, the track's fade from [irregularity]).
 *
 * The reader.  Debian's libinih (r55) is built with its defaults: INI_HANDLER_LINENO 0 (the
 * handler gets no line number), INI_MAX_LINE 200, INI_ALLOW_MULTILINE 1 (an indented line
 * continues the previous key), INI_ALLOW_INLINE_COMMENTS 1 with ';' only.  So the file is
 * read into memory and fed to ini_parse_stream by a reader of our own that counts lines (the
 * handler is called for the line the reader returned last), refuses a line longer than the
 * library's buffer (inih would cut it and read the rest as a line of its own), refuses NUL
 * bytes, and sees the section lines, so that an unknown section is an error even when it
 * holds no key.  Lists (roof_point, positions, mass) may continue on indented lines; any
 * other continuation is an error.  The first error (by line) is reported; nothing of a
 * failed file is applied (it is read into a copy). */
#include "scenario.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

/* ------------------------------------------------------------------------------------- */
/* The table                                                                             */
/* ------------------------------------------------------------------------------------- */

typedef enum KeyType {
    K_DOUBLE, /* a finite number */
    K_AUTO,   /* a finite number, or "auto" stored as NaN (pantograph head_height) */
    K_INT,    /* an integer */
    K_BOOL,   /* true/false, yes/no, on/off, 1/0 into an int */
    K_ENUM,   /* one of names[] into an int (the C enum's value is the name's index) */
    K_STRING, /* text into char[n] */
    K_PATH,   /* a file path into char[n]; relative paths in a file are taken from its folder */
    K_VEC3,   /* "x, y, z" into double[3] */
    K_LIST,   /* up to n numbers "a, b, ..." into double[n]; the count into the int at countOff,
                 or, without one, the rest of the array set to 0 */
    K_U64     /* an unsigned 64-bit integer (a seed) */
} KeyType;

#define NO_COUNT ((size_t)-1)

typedef struct Key {
    const char *key;
    KeyType type;
    size_t off;      /* offset from the section's base */
    size_t n;        /* K_STRING/K_PATH: array size; K_LIST: the most values */
    size_t countOff; /* K_LIST: offset of the count (NO_COUNT: none) */
    double div;      /* stored = file value / div (1, or 3.6 for km/h) */
    double lo, hi;   /* accepted range of the file value */
    int loOpen, hiOpen;
    const char *const *names; /* K_ENUM: NULL-terminated names */
    const char *unit;         /* "" when dimensionless */
    const char *field; /* the library field(s) it sets, '|'-separated, as messages name them */
    const char *doc;   /* what it is; the default and its source */
    int alias;         /* >= 0: another key of the section for the same field */
} Key;

typedef struct Section {
    const char *name;
    const Key *keys;
    int count;
    size_t base; /* offset of the section's struct in rsScenario */
    const char *doc;
} Section;

typedef rsScenario S;
typedef roPantographDef P;
typedef ancfCatenaryWire W;

#define INF INFINITY
#define ROW(K, T, f, u, LO, LC, HI, HC, fld, d)                                                    \
    {                                                                                              \
        .key = K, .type = T, .off = offsetof(S, f), .countOff = NO_COUNT, .div = 1.0, .lo = LO,    \
        .hi = HI, .loOpen = LC, .hiOpen = HC, .unit = u, .field = fld, .doc = d, .alias = -1       \
    }
#define DBL(K, f, u, LO, LC, HI, HC, fld, d) ROW(K, K_DOUBLE, f, u, LO, LC, HI, HC, fld, d)
#define INT(K, f, LO, HI, fld, d) ROW(K, K_INT, f, "", LO, 0, HI, 0, fld, d)
#define BOOL(K, f, fld, d) ROW(K, K_BOOL, f, "", 0, 0, 1, 0, fld, d)
#define VEC3(K, f, u, LO, LC, HI, HC, fld, d) ROW(K, K_VEC3, f, u, LO, LC, HI, HC, fld, d)
#define ENUM(K, f, nm, fld, d)                                                                     \
    {                                                                                              \
        .key = K, .type = K_ENUM, .off = offsetof(S, f), .countOff = NO_COUNT, .div = 1.0,         \
        .names = nm, .unit = "", .field = fld, .doc = d, .alias = -1                               \
    }
#define STR(K, T, f, fld, d)                                                                       \
    {                                                                                              \
        .key = K, .type = T, .off = offsetof(S, f), .n = sizeof(((S *)0)->f),                      \
        .countOff = NO_COUNT, .div = 1.0, .unit = "", .field = fld, .doc = d, .alias = -1          \
    }
/* rows of a struct that a section repeats (relative offsets) */
#define RROW(ST, K, T, f, u, LO, LC, HI, HC, fld, d)                                               \
    {                                                                                              \
        .key = K, .type = T, .off = offsetof(ST, f), .countOff = NO_COUNT, .div = 1.0, .lo = LO,   \
        .hi = HI, .loOpen = LC, .hiOpen = HC, .unit = u, .field = fld, .doc = d, .alias = -1       \
    }
#define RENUM(ST, K, f, nm, fld, d)                                                                \
    {                                                                                              \
        .key = K, .type = K_ENUM, .off = offsetof(ST, f), .countOff = NO_COUNT, .div = 1.0,        \
        .names = nm, .unit = "", .field = fld, .doc = d, .alias = -1                               \
    }

static const char *const kCatenaryModels[] = {"flexible", "rigid", "lumped", NULL};
static const char *const kSpeedControl[] = {"free", "held", NULL};
static const char *const kCreepMethods[] = {"linear", "fastsim", "polach", "she", NULL};
static const char *const kTractionBounds[] = {"parabolic", "elliptic", NULL};
static const char *const kProfileKinds[] = {"wheel", "rail", "from_file", NULL};
static const char *const kAlignments[] = {"straight", NULL};
static const char *const kSpectra[] = {"german_low", "german_high", "custom", NULL};
static const char *const kPresagLaws[] = {"parabolic", NULL};
static const char *const kSupports[] = {"fixed", "spring", NULL};
static const char *const kEnds[] = {"weight", "fixed", NULL};
static const char *const kSpringLaws[] = {"linear", "tension_only", NULL};
static const char *const kContactModes[] = {"penalty", "ode_joint", "bilateral", NULL};
static const char *const kGeometries[] = {"strip", "planar", NULL};
static const char *const kPredictions[] = {"extrapolate", "hold", NULL};
static const char *const kSchemes[] = {"newton", "modified_newton", NULL};
static const char *const kRefactors[] = {"every_iteration", "every_step", "when_slow", NULL};

/* Each enum is stored through an int. */
_Static_assert(sizeof(rsCatenaryModel) == sizeof(int), "enum size");
_Static_assert(sizeof(wrCreepMethod) == sizeof(int), "enum size");
_Static_assert(sizeof(wrTractionBound) == sizeof(int), "enum size");
_Static_assert(sizeof(wrProfileKind) == sizeof(int), "enum size");
_Static_assert(sizeof(wrAlignment) == sizeof(int), "enum size");
_Static_assert(sizeof(wrSpectrum) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfCatenaryPresagLaw) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfCatenarySupport) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfCatenaryEnds) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfSpringLaw) == sizeof(int), "enum size");
_Static_assert(sizeof(roContactMode) == sizeof(int), "enum size");
_Static_assert(sizeof(roContactGeometry) == sizeof(int), "enum size");
_Static_assert(sizeof(roWirePrediction) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfScheme) == sizeof(int), "enum size");
_Static_assert(sizeof(ancfRefactor) == sizeof(int), "enum size");
_Static_assert(sizeof(uint64_t) == sizeof(double), "seed size");

static const Key kRun[] = {
    STR("name", K_STRING, name, "",
        "the scenario's name (the preset's); railsim names its "
        "output after it; \"seed\" [choice]"),
    BOOL("vehicle", run.vehicle, "",
         "1: the vehicle runs, the pantographs on its roof; 0: no vehicle, the pantographs on "
         "carriers (the EN 50318 case); 1 (the seed's integrated model)"),
    {.key = "speed_kmh",
     .type = K_DOUBLE,
     .off = offsetof(S, run.speed),
     .countOff = NO_COUNT,
     .div = 3.6,
     .lo = 0,
     .hi = 900,
     .unit = "km/h",
     .field = "roVehicleDef.speed|roPantographDef.speed",
     .doc = "forward speed of the run (give it or speed, not both); 250 km/h: the seed's run, "
            "EN 50318's lower speed [2]",
     .alias = -1},
    {.key = "speed",
     .type = K_DOUBLE,
     .off = offsetof(S, run.speed),
     .countOff = NO_COUNT,
     .div = 1.0,
     .lo = 0,
     .hi = 250,
     .unit = "m/s",
     .field = "",
     .doc = "the same in SI (the dump writes speed_kmh when it reads back exactly)",
     .alias = 2},
    DBL("length", run.length, "m", 0, 1, 1e5, 0, "",
        "track run of the vehicle (or the carriers) after the settling; 600: the seed's track"),
    DBL("settle_time", run.settleTime, "s", 0, 0, 100, 0, "",
        "static settling at rest with the static uplift force applied, before the run; 1 "
        "[choice: the seed's Fig. 9 settles within it]"),
    DBL("start_x", run.startX, "m", -1e6, 0, 1e6, 0, "roVehicleDef.startX|roPantographDef.startX",
        "track x of the car body's centre at the start (without vehicle: the first head's); the "
        "seed: the pantograph at the catenary's first support of its first span, as en50318's "
        "run starts, so start_x = that x - roof_point x"),
    ENUM("catenary_model", run.catenaryModel, kCatenaryModels, "",
         "the catenary under the pantographs: flexible (ANCF), rigid (held at its static "
         "shape), lumped (a spring following the static elasticity); flexible"),
    BOOL("compare", run.compare, "", "1: run all three catenary models and compare; 0"),
    INT("pantographs", pantographs, 1, RS_PANTOGRAPHS_MAX, "",
        "pantographs in the run ([pantograph], [pantograph2]); 1 (the seed)"),
    DBL("pantograph_spacing", pantographSpacing, "m", 0, 0, 1e4, 0, "",
        "the second pantograph this far behind the first (on the roof: inside the car body); "
        "the seed: bogie_spacing, over the trailing bogie [choice]"),
};

static const Key kVehicle[] = {
    DBL("car_body_mass", vehicle.carBodyMass, "kg", 0, 1, 1e6, 0, "roVehicleDef.carBodyMass",
        "37 500: the seed's Table 1 (roSeedVehicleDef; Manchester 32 000)"),
    DBL("bogie_mass", vehicle.bogieMass, "kg", 0, 1, 1e6, 0, "roVehicleDef.bogieMass",
        "3 825: the seed's Table 1 (Manchester 2 615)"),
    DBL("wheelset_mass", vehicle.wheelsetMass, "kg", 0, 1, 1e6, 0, "roVehicleDef.wheelsetMass",
        "1 836: the seed's Table 1 (Manchester 1 813)"),
    VEC3("car_body_inertia", vehicle.carBodyInertia, "kg m^2", 0, 1, 1e9, 0,
         "roVehicleDef.carBodyInertia",
         "roll, pitch, yaw about the centre of mass; Manchester 5.68e4*, 1.97e6, 1.97e6* (* "
         "recalled, vehicle.md)"),
    VEC3("bogie_inertia", vehicle.bogieInertia, "kg m^2", 0, 1, 1e9, 0, "roVehicleDef.bogieInertia",
         "Manchester 1 722*, 1 476, 3 067* (* recalled)"),
    VEC3("wheelset_inertia", vehicle.wheelsetInertia, "kg m^2", 0, 1, 1e9, 0,
         "roVehicleDef.wheelsetInertia", "y is the spin; Manchester 1 120*, 112*, 1 120*"),
    DBL("bogie_spacing", vehicle.bogieSpacing, "m", 0, 1, 40, 0, "roVehicleDef.bogieSpacing",
        "between the bogie centres; 17.25: the seed's Table 1 (Manchester 19)"),
    DBL("wheelbase", vehicle.wheelbase, "m", 0, 1, 10, 0, "roVehicleDef.wheelbase",
        "between a bogie's wheelsets; 2.5: the seed's Table 1 (Manchester 2.56)"),
    DBL("car_body_height", vehicle.carBodyHeight, "m", 1, 1, 4, 0, "roVehicleDef.carBodyHeight",
        "centre of mass above the rail top; 1.8 [choice, a typical coach]"),
    DBL("bogie_height", vehicle.bogieHeight, "m", 0, 1, 4, 1, "roVehicleDef.bogieHeight",
        "centre of mass above the rail top, (wheel_radius, car_body_height); 0.6 [choice]"),
    DBL("car_body_length", vehicle.carBodyLength, "m", 0, 1, 60, 0, "roVehicleDef.carBodyLength",
        "envelope; 26 [choice: 19 m between the bogies plus two 3.5 m overhangs]"),
    DBL("car_body_width", vehicle.carBodyWidth, "m", 0, 1, 5, 0, "roVehicleDef.carBodyWidth",
        "envelope; 2.9 [choice, UIC loading gauge]"),
    DBL("roof_height", vehicle.roofHeight, "m", 1, 1, 6, 0, "roVehicleDef.roofHeight",
        "roof above the rail top, (car_body_height, 6]; 3.9 [choice]"),
    VEC3("roof_point", vehicle.roofPoint, "m", -60, 0, 60, 0, "roVehicleDef.roofPoint",
         "the pantograph's mount, car body frame, inside the envelope; (+bogie_spacing / 2, 0, "
         "roof_height - car_body_height) [choice: above the leading bogie]"),
    ENUM("speed_control", vehicle.speedControl, kSpeedControl, "roVehicleDef.speedControl",
         "held: a motor on the car body holds the speed; free: it coasts; held [choice]"),
    DBL("traction_force_max", vehicle.tractionForceMax, "N", 0, 1, 1e7, 0,
        "roVehicleDef.tractionForceMax",
        "bound of the speed motor's force; 1.3e5 [choice: adhesion limit 0.3 m g]"),
    DBL("roll_limit", vehicle.rollLimit, "rad", 0, 1, 1.5, 0, "roVehicleDef.rollLimit",
        "a car body roll beyond it stops the run (rolled over); 0.15 [choice]"),
};

static const Key kSuspension[] = {
    DBL("primary_half_spacing", vehicle.primaryHalfSpacing, "m", 0, 1, 1.25, 0,
        "roVehicleDef.primaryHalfSpacing",
        "lateral half-spacing of the axle boxes; the seed: 1.25 [choice, see the anti-roll bar]"),
    VEC3("primary_stiffness", vehicle.primaryStiffness, "N/m", 0, 0, 1e10, 0,
         "roVehicleDef.primaryStiffness",
         "per axle box along x, y, z; 31.4e6*, 3.88e6* (Manchester, * recalled), 50 000 (the "
         "seed's Table 1)"),
    VEC3("primary_damping", vehicle.primaryDamping, "N s/m", 0, 0, 1e8, 0,
         "roVehicleDef.primaryDamping", "per axle box; 0, 0 (Manchester), 10 000 (the seed)"),
    DBL("secondary_half_spacing", vehicle.secondaryHalfSpacing, "m", 0, 1, 2.5, 0,
        "roVehicleDef.secondaryHalfSpacing",
        "lateral half-spacing of the secondary springs, (0, car_body_width / 2]; 1.0 [choice]"),
    DBL("secondary_height", vehicle.secondaryHeight, "m", 0, 1, 4, 0,
        "roVehicleDef.secondaryHeight",
        "seats above the rail top, [bogie_height, car_body_height]; 0.6 [choice]"),
    VEC3("secondary_stiffness", vehicle.secondaryStiffness, "N/m", 0, 0, 1e10, 0,
         "roVehicleDef.secondaryStiffness",
         "per side along x, y, z; 1.6e5* [choice: as the lateral], 1.6e5* (Manchester), 86 000 "
         "(the seed)"),
    VEC3("secondary_damping", vehicle.secondaryDamping, "N s/m", 0, 0, 1e8, 0,
         "roVehicleDef.secondaryDamping", "per side; 0, 32 000* (Manchester), 30 000 (the seed)"),
    DBL("yaw_damping", vehicle.yawDamping, "N s/m", 0, 0, 1e8, 0, "roVehicleDef.yawDamping",
        "yaw damper per bogie side, 0 = none; 0 (no source gives one)"),
    DBL("yaw_damper_half_spacing", vehicle.yawDamperHalfSpacing, "m", 0, 1, 2.5, 0,
        "roVehicleDef.yawDamperHalfSpacing", "(0, car_body_width / 2]; 1.3 [choice]"),
    DBL("anti_roll_stiffness", vehicle.antiRollStiffness, "N m/rad", 0, 0, 1e10, 0,
        "roVehicleDef.antiRollStiffness",
        "anti-roll bar per bogie; the seed: 2e6 [choice: the seed's model is planar and has no "
        "roll stiffness; with its soft vertical springs the 3-D vehicle rolls over "
        "(roSeedVehicleDef); an anti-roll bar and axle boxes at the wheelset's end (1.25 m) "
        "complete it.  Sensitivity (bench_vehicle --preset seed --primary-half-spacing 1.25, "
        "600 m at 250 km/h on the German low irregularity): 1e6, 2e6, 4e6 give a car body roll "
        "within 30, 16, 11 mrad, the largest wheel load 766, 665, 623 kN, and the vertical rms "
        "of wheelset 0, bogie 0 and car body 2.50, 1.23, 0.73-0.74 mm alike (the seed's Fig. 10 "
        "does not depend on it); 5e5 and any rate with the 1.0 m spacing roll over (the primary "
        "stage's 4 k_z b^2 is below the sprung masses' overturning moment)]"),
};

static const Key kWheelset[] = {
    DBL("creep_speed_min", vehicle.wheelset.creepSpeedMin, "m/s", 0, 1, 100, 0,
        "roWheelsetDef.creepSpeedMin",
        "creepages taken at this speed below it; 2 [choice: stable explicit creep at 0.1 ms]"),
    DBL("max_penetration", vehicle.wheelset.maxPenetration, "m", 0, 1, 0.01, 0,
        "roWheelsetDef.maxPenetration", "beyond it the run stops (unstable); 1e-3 [choice]"),
    DBL("lift_limit", vehicle.wheelset.liftLimit, "m", 0, 1, 0.5, 0, "roWheelsetDef.liftLimit",
        "a wheel farther off its rail has left it; 0.03 [choice, above the flange height]"),
    BOOL("fast_contact", vehicle.wheelset.fastContact, "roWheelsetDef.fastContact",
         "1: the tabulated contact (wr_fast.h), 0: the full search; 1 [choice]"),
    DBL("flange_back_spacing", vehicle.wheelset.geometry.flangeBackSpacing, "m", 0.9, 0, 1.7, 0,
        "wrGeometryDef.flangeBackSpacing", "1.360 (EN 13715 / UIC standard-gauge wheelsets)"),
    DBL("taping_offset", vehicle.wheelset.geometry.tapingOffset, "m", 0.03, 0, 0.1, 0,
        "wrGeometryDef.tapingOffset", "flange back to taping line; 0.070 (EN 13715 S1002)"),
    DBL("wheel_radius", vehicle.wheelset.geometry.wheelRadius, "m", 0.2, 0, 0.8, 0,
        "wrGeometryDef.wheelRadius", "nominal radius at the taping line; 0.46 (wheel_rail.md)"),
    DBL("search_step", vehicle.wheelset.geometry.searchStep, "m", 1e-5, 0, 2e-3, 0,
        "wrGeometryDef.searchStep", "grid step along the wheel profile; 1e-4 [choice]"),
    DBL("contact_band", vehicle.wheelset.geometry.contactBand, "m", 1e-7, 0, 1e-3, 0,
        "wrGeometryDef.contactBand", "gap band of a contact zone; 2e-5 [choice]"),
    DBL("rail_sample_step", vehicle.wheelset.geometry.railSampleStep, "m", 1e-6, 0, 1e-3, 0,
        "wrGeometryDef.railSampleStep", "resampling of the inclined rail; 5e-5"),
    DBL("max_wheel_slope", vehicle.wheelset.geometry.maxWheelSlope, "", 1, 0, 100, 0,
        "wrGeometryDef.maxWheelSlope", "steeper wheel points are no candidates; 5.67 (80 deg)"),
    DBL("flange_angle", vehicle.wheelset.geometry.flangeAngle, "rad", 0.1, 0, 1.5, 0,
        "wrGeometryDef.flangeAngle", "contact angle counted as flange contact; pi/4"),
    INT("coarse_factor", vehicle.wheelset.geometry.coarseFactor, 1, 64,
        "wrGeometryDef.coarseFactor", "coarse-to-fine search, 1 = full grid; 8"),
    DBL("coarse_margin", vehicle.wheelset.geometry.coarseMargin, "m", 0, 0, 0.01, 0,
        "wrGeometryDef.coarseMargin",
        "bound of the gap's dip between coarse samples; 2e-4 [choice]"),
};

static const Key kContact[] = {
    DBL("wheel_young_modulus", vehicle.wheelset.hertz.wheelE, "Pa", 0, 1, INF, 1,
        "roWheelsetDef.hertz.wheelE|wrHertzContactDef.wheelE", "210e9 (steel, wheel_rail.md)"),
    DBL("wheel_poisson_ratio", vehicle.wheelset.hertz.wheelNu, "", 0, 0, 0.5, 1,
        "roWheelsetDef.hertz.wheelNu|wrHertzContactDef.wheelNu", "0.28 (steel, wheel_rail.md)"),
    DBL("rail_young_modulus", vehicle.wheelset.hertz.railE, "Pa", 0, 1, INF, 1,
        "roWheelsetDef.hertz.railE|wrHertzContactDef.railE", "210e9 (steel)"),
    DBL("rail_poisson_ratio", vehicle.wheelset.hertz.railNu, "", 0, 0, 0.5, 1,
        "roWheelsetDef.hertz.railNu|wrHertzContactDef.railNu", "0.28 (steel)"),
    DBL("damping_alpha", vehicle.wheelset.hertz.dampingAlpha, "s/m", 0, 0, 10, 0,
        "roWheelsetDef.hertz.dampingAlpha|wrHertzContactDef.dampingAlpha",
        "Hunt-Crossley factor; 5 (RO_WHEEL_DAMPING_ALPHA [choice]: ~3 % of critical)"),
    ENUM("creep_method", vehicle.wheelset.creep.method, kCreepMethods, "wrCreepDef.method",
         "linear, fastsim, polach, she; fastsim (wrDefaultCreepDef)"),
    DBL("shear_modulus", vehicle.wheelset.creep.G, "Pa", 0, 1, INF, 1, "wrCreepDef.G",
        "combined shear modulus; 82e9 (steel, wheel_rail.md)"),
    DBL("creep_poisson_ratio", vehicle.wheelset.creep.nu, "", 0, 0, 0.5, 0, "wrCreepDef.nu",
        "of Kalker's coefficients; 0.28 (steel)"),
    DBL("friction", vehicle.wheelset.creep.mu, "", 0, 0, INF, 1, "wrCreepDef.mu",
        "coefficient of friction; 0.3 [choice: a common dry-rail value]"),
    INT("fastsim_nx", vehicle.wheelset.creep.nx, 1, 1000, "wrCreepDef.nx",
        "FASTSIM elements along a strip; 20"),
    INT("fastsim_ny", vehicle.wheelset.creep.ny, 1, 1000, "wrCreepDef.ny",
        "FASTSIM strips; 20 (Kalker 1982)"),
    ENUM("traction_bound", vehicle.wheelset.creep.bound, kTractionBounds, "wrCreepDef.bound",
         "FASTSIM traction bound; parabolic (Kalker 1982)"),
    DBL("polach_ka", vehicle.wheelset.creep.polachKA, "", 0, 1, 1, 0, "wrCreepDef.polachKA",
        "Polach 2005 reduction in the adhesion area; 1 (Polach 1999)"),
    DBL("polach_ks", vehicle.wheelset.creep.polachKS, "", 0, 1, 1, 0, "wrCreepDef.polachKS",
        "Polach 2005 reduction in the slip area; 1 (Polach 1999)"),
};

#define PROFILE_KEYS(P_, NAME)                                                                     \
    STR(NAME "_file", K_PATH, P_.file, "",                                                         \
        "\"\" = analytic (S1002 wheel, 60E1 rail), else a SIMPACK or plain file (wrProfileLoad); " \
        "relative to the scenario file's folder"),                                                 \
        ENUM(NAME "_kind", P_.read.kind, kProfileKinds, "wrProfileFileDef.kind",                   \
             "what the file holds: from_file (its header) or wheel / rail; from_file"),            \
        DBL(NAME "_length_scale", P_.read.lengthScale, "m", 0, 1, 1, 0,                            \
            "wrProfileFileDef.lengthScale",                                                        \
            "metres per file length unit unless the file says; 1e-3 (millimetres)"),               \
        BOOL(NAME "_mirror_y", P_.read.mirrorY, "wrProfileFileDef.mirrorY", "y -> -y; 0"),         \
        BOOL(NAME "_mirror_z", P_.read.mirrorZ, "wrProfileFileDef.mirrorZ", "z -> -z; 0"),         \
        DBL(NAME "_cant", P_.read.railCant, "rad", -0.1, 0, 0.1, 0, "wrProfileFileDef.railCant",   \
            "the inclination a rail file already has (0 for a wheel); 0"),                         \
        DBL(NAME "_min_spacing", P_.read.spline.minSpacing, "m", 0, 0, 1e-3, 0,                    \
            "wrProfileSplineDef.minSpacing", "closer points are dropped; 1e-5")

static const Key kProfiles[] = {PROFILE_KEYS(wheel, "wheel"), PROFILE_KEYS(rail, "rail")};

static const Key kTrack[] = {
    ENUM("alignment", track.alignment, kAlignments, "wrTrackDef.alignment",
         "design alignment; straight (the only one)"),
    VEC3("origin", track.origin, "m", -1e6, 0, 1e6, 0, "wrTrackDef.origin",
         "world position of the track centre at s = 0; 0, 0, 0"),
    DBL("gauge", track.gauge, "m", 1.0, 0, 1.7, 0, "wrTrackDef.gauge",
        "1.435 (standard gauge, EN 13848-1)"),
    DBL("rail_inclination", track.railInclination, "rad", 0, 0, 0.1, 0,
        "wrTrackDef.railInclination", "toward the track centre; atan(1/40) (European track)"),
    DBL("gauge_depth", track.gaugeDepth, "m", 0.005, 0, 0.03, 0, "wrTrackDef.gaugeDepth",
        "below the rail top; 0.014 (EN 13848-1)"),
};

static const Key kIrregularity[] = {
    BOOL("enabled", irregularity.enabled, "", "1: an irregular track (the seed's), 0: ideal; 1"),
    STR("file", K_PATH, irregularity.file, "",
        "\"\" = synthesised (below); else a measured record \"s yL zL yR zR\" "
        "(wrIrregularityLoad)"),
    DBL("unit_scale", irregularity.load.unitScale, "m", 0, 0, 1, 0,
        "wrIrregularityLoadDef.unitScale",
        "metres per file unit of the deviations, 0 = from the file's \"# units:\"; 0"),
    ENUM("spectrum", irregularity.def.spectrum, kSpectra, "wrIrregularityDef.spectrum",
         "german_low, german_high (published constants) or custom (av .. omega_s); german_low"),
    DBL("av", irregularity.def.Av, "m rad", 0, 0, WR_IRR_A_MAX, 0, "wrIrregularityDef.Av",
        "custom: level roughness; 4.032e-7 (German low)"),
    DBL("aa", irregularity.def.Aa, "m rad", 0, 0, WR_IRR_A_MAX, 0, "wrIrregularityDef.Aa",
        "custom: alignment roughness; 2.119e-7 (German low)"),
    DBL("ag", irregularity.def.Ag, "m rad", 0, 0, WR_IRR_A_MAX, 0, "wrIrregularityDef.Ag",
        "custom: gauge roughness; 0.532e-7 (German low)"),
    DBL("omega_c", irregularity.def.omegaC, "rad/m", 0, 1, INF, 1, "wrIrregularityDef.omegaC",
        "custom: cut-off wavenumber; 0.8246"),
    DBL("omega_r", irregularity.def.omegaR, "rad/m", 0, 1, INF, 1, "wrIrregularityDef.omegaR",
        "custom: cut-off wavenumber; 0.0206"),
    DBL("omega_s", irregularity.def.omegaS, "rad/m", 0, 1, INF, 1, "wrIrregularityDef.omegaS",
        "custom: cut-off wavenumber; 0.4380"),
    DBL("half_rail_distance", irregularity.def.halfRailDistance, "m", 0.5, 0, 1.0, 0,
        "wrIrregularityDef.halfRailDistance", "b of the spectra; 0.75 (standard gauge)"),
    BOOL("level", irregularity.def.channels[WR_IRR_LEVEL], "wrIrregularityDef.channels",
         "synthesise the vertical level; 1"),
    BOOL("cross_level", irregularity.def.channels[WR_IRR_CROSSLEVEL], "wrIrregularityDef.channels",
         "synthesise the cross-level; 1"),
    BOOL("alignment", irregularity.def.channels[WR_IRR_ALIGNMENT], "wrIrregularityDef.channels",
         "synthesise the lateral alignment; 1"),
    BOOL("gauge", irregularity.def.channels[WR_IRR_GAUGE], "wrIrregularityDef.channels",
         "synthesise the gauge deviation; 1"),
    DBL("lambda_min", irregularity.def.lambdaMin, "m", 0, 1, 1e4, 0, "wrIrregularityDef.lambdaMin",
        "shortest wavelength, >= 2 dx; 1 (wheel_rail.md: 1..120 m)"),
    DBL("lambda_max", irregularity.def.lambdaMax, "m", 0, 1, 1e5, 0, "wrIrregularityDef.lambdaMax",
        "longest wavelength, <= length; 120"),
    DBL("length", irregularity.def.length, "m", 0, 1, 1e6, 0, "wrIrregularityDef.length",
        "record length (rounded up for the FFT); 1000 [choice: longer than the run]"),
    DBL("dx", irregularity.def.dx, "m", 0, 1, 100, 0, "wrIrregularityDef.dx",
        "sampling step; 0.1 (lambda_min / 10)"),
    ROW("seed", K_U64, irregularity.def.seed, "", 0, 0, 0, 0, "wrIrregularityDef.seed",
        "random phases; 1"),
    DBL("fade_gap", irregularity.fadeGap, "m", 0, 0, 1e4, 0, "wrTrackDef.fadeStart",
        "the fade-in starts this far ahead of the leading wheelset; 1 [choice]"),
    DBL("fade_length", irregularity.fadeLength, "m", 0, 0, 1e6, 0, "wrTrackDef.fadeLength",
        "its length; 50 (wr_track.h: the ramp adds no content at 1..30 m)"),
};

static const Key kCatenary[] = {
    INT("span_count", catenary.spanCount, 1, 1000, "ancfCatenaryDef.spanCount",
        "spans of the modelled line; 10 [2] (EN 50318)"),
    INT("extra_spans", catenary.extraSpans, 0, 100, "ancfCatenaryDef.extraSpans",
        "copies of the end spans added at each end; 3 [choice] (RO_EN50318_EXTRA_SPANS: end "
        "reflections stay out of the analysis section; the library's default is 0)"),
    DBL("span_length", catenary.spanLength, "m", 0, 1, 500, 0, "ancfCatenaryDef.spanLength",
        "60 [2] (2015 benchmark: 55)"),
    DBL("encumbrance", catenary.encumbrance, "m", 0, 1, 10, 0, "ancfCatenaryDef.encumbrance",
        "messenger above the contact wire at a support; 1.2 [1]"),
    DBL("contact_wire_height", catenary.contactWireHeight, "m", 0, 0, 20, 0,
        "ancfCatenaryDef.contactWireHeight", "at the supports; 5.3 [1]"),
    ENUM("presag_law", catenary.presagLaw, kPresagLaws, "ancfCatenaryDef.presagLaw",
         "parabolic (the only law) [choice]"),
    DBL("presag", catenary.presag, "m", 0, 0, 10, 1, "ancfCatenaryDef.presag",
        "contact wire pre-sag at mid-span, < encumbrance; 0 [1] (2015 benchmark: 0.055)"),
    DBL("stagger", catenary.stagger, "m", 0, 0, 1, 0, "ancfCatenaryDef.stagger",
        "+- at alternate supports (strip contact only); 0.2 [choice]"),
    ENUM("messenger_support", catenary.messengerSupport, kSupports,
         "ancfCatenaryDef.messengerSupport", "interior supports: fixed or spring; fixed [1]"),
    DBL("messenger_support_stiffness", catenary.messengerSupportStiffness, "N/m", 0, 1, 1e10, 0,
        "ancfCatenaryDef.messengerSupportStiffness", "spring support; 5e4 [1]"),
    DBL("messenger_support_damping", catenary.messengerSupportDamping, "N s/m", 0, 0, 1e6, 0,
        "ancfCatenaryDef.messengerSupportDamping", "spring support; 0 [choice]"),
    DBL("steady_arm_stiffness", catenary.steadyArmStiffness, "N/m", 0, 0, 1e10, 0,
        "ancfCatenaryDef.steadyArmStiffness", "vertical; 300 [choice: a hinged arm, en50318.md]"),
    DBL("steady_arm_damping", catenary.steadyArmDamping, "N s/m", 0, 0, 1e6, 0,
        "ancfCatenaryDef.steadyArmDamping", "0 [choice]"),
    DBL("steady_arm_mass", catenary.steadyArmMass, "kg", 0, 0, 100, 0,
        "ancfCatenaryDef.steadyArmMass", "lumped on the contact wire at a support; 0 [choice]"),
    ENUM("ends", catenary.ends, kEnds, "ancfCatenaryDef.ends",
         "weight (balance weights) or fixed (anchored, pre-strain); weight [choice]"),
    DBL("element_length", catenary.elementLength, "m", 0, 1, 10, 0, "ancfCatenaryDef.elementLength",
        "target ANCF element length; 0.5 [choice, en50318.md lessons]"),
    DBL("gravity", catenary.gravity, "m/s^2", 0, 0, 100, 0, "ancfCatenaryDef.gravity",
        "9.81 [choice]"),
    DBL("form_tolerance", catenary.formTolerance, "m", 0, 1, 1, 0, "ancfCatenaryDef.formTolerance",
        "form finding's height error; 1e-5 [choice]"),
    INT("form_max_iterations", catenary.formMaxIterations, 0, 1000,
        "ancfCatenaryDef.formMaxIterations", "form finding's passes; 20 [choice]"),
};

static const Key kDroppers[] = {
    {.key = "positions",
     .type = K_LIST,
     .off = offsetof(S, catenary.dropperX),
     .n = ANCF_CAT_MAX_DROPPERS,
     .countOff = offsetof(S, catenary.droppersPerSpan),
     .div = 1.0,
     .lo = 0,
     .hi = 500,
     .loOpen = 1,
     .hiOpen = 1,
     .unit = "m",
     .field = "ancfCatenaryDef.dropperX|ancfCatenaryDef.droppersPerSpan",
     .doc = "from the span's left support, increasing, their count the droppers per span (none: "
            "empty); 9 [1] at 4.5 + k 6.375 [choice] (2015 benchmark: 4.5 + k 5.75)",
     .alias = -1},
    DBL("stiffness", catenary.dropperStiffness, "N/m", 0, 1, 1e10, 0,
        "ancfCatenaryDef.dropperStiffness", "axial; 1e5 [2]"),
    DBL("damping", catenary.dropperDamping, "N s/m", 0, 0, 1e6, 0, "ancfCatenaryDef.dropperDamping",
        "axial; 0 [choice]"),
    ENUM("law", catenary.dropperLaw, kSpringLaws, "ancfCatenaryDef.dropperLaw",
         "tension_only (a dropper buckles) [2] or linear"),
    DBL("mass", catenary.dropperMass, "kg", 0, 0, 100, 0, "ancfCatenaryDef.dropperMass",
        "half lumped at each end; 0 [choice]"),
    DBL("contact_clamp_mass", catenary.contactClampMass, "kg", 0, 0, 100, 0,
        "ancfCatenaryDef.contactClampMass", "0 [1] (2015 benchmark: 0.195)"),
    DBL("messenger_clamp_mass", catenary.messengerClampMass, "kg", 0, 0, 100, 0,
        "ancfCatenaryDef.messengerClampMass", "0 [1] (2015 benchmark: 0.165)"),
};

#define WIRE_KEYS(NAME, T0, M0, E0, I0)                                                            \
    {                                                                                              \
        RROW(W, "tension", K_DOUBLE, tension, "N", 0, 1, 1e7, 0,                                   \
             "ancfCatenaryDef." NAME ".tension", "horizontal tension; " T0),                       \
            RROW(W, "rho_a", K_DOUBLE, rhoA, "kg/m", 0, 1, 1000, 0,                                \
                 "ancfCatenaryDef." NAME ".rhoA", "mass per length; " M0),                         \
            RROW(W, "ea", K_DOUBLE, EA, "N", 0, 1, INF, 1, "ancfCatenaryDef." NAME ".EA",          \
                 "axial stiffness, > 2 tension; " E0),                                             \
            RROW(W, "ei", K_DOUBLE, EI, "N m^2", 0, 0, 1e9, 0, "ancfCatenaryDef." NAME ".EI",      \
                 "bending stiffness; " I0),                                                        \
            RROW(W, "alpha", K_DOUBLE, alpha, "1/s", 0, 0, 1000, 0,                                \
                 "ancfCatenaryDef." NAME ".alpha",                                                 \
                 "Rayleigh damping, mass part; 0.0125 [choice]"),                                  \
            RROW(W, "beta", K_DOUBLE, beta, "s", 0, 0, 1, 0, "ancfCatenaryDef." NAME ".beta",      \
                 "Rayleigh damping, stiffness part; 1e-4 [choice]")                                \
    }

static const Key kContactWire[] =
    WIRE_KEYS("contactWire", "20 000 [2] (2015 benchmark: 22 000)", "1.35 [2]",
              "118 GPa x 150 mm^2 = 17.7e6 [2]", "195 [1]");
static const Key kMessengerWire[] = WIRE_KEYS("messengerWire", "16 000 [1]", "1.07 [1]",
                                              "110 GPa x 65.49 mm^2 = 7.2039e6 [1]", "131.7 [1]");

#define PLIST(K, f, u, LO, LC, HI, fld, d)                                                         \
    {                                                                                              \
        .key = K, .type = K_LIST, .off = offsetof(P, f), .n = RO_PANTOGRAPH_MAX_LEVELS,            \
        .countOff = NO_COUNT, .div = 1.0, .lo = LO, .hi = HI, .loOpen = LC, .unit = u,             \
        .field = fld, .doc = d, .alias = -1                                                        \
    }
static const Key kPantograph[] = {
    RROW(P, "level_count", K_INT, levelCount, "", 1, 0, RO_PANTOGRAPH_MAX_LEVELS, 0,
         "roPantographDef.levelCount", "lumped masses, level 0 the head; 2 [1] (EN 50318)"),
    PLIST("mass", mass, "kg", 0, 1, 1e4, "roPantographDef.mass",
          "per level from the head (unlisted levels 0); 7.2, 15 [1]"),
    PLIST("stiffness", stiffness, "N/m", 0, 0, 1e9, "roPantographDef.stiffness",
          "level i to i + 1, the last to the base; 4200, 50 [1]"),
    PLIST("damping", damping, "N s/m", 0, 0, 1e6, "roPantographDef.damping",
          "beside each spring; 10, 90 [1]"),
    RROW(P, "uplift_force", K_DOUBLE, upliftForce, "N", 0, 0, 1e4, 0, "roPantographDef.upliftForce",
         "static uplift; 120 [1] (the seed; 110.5 elsewhere)"),
    RROW(P, "uplift_level", K_INT, upliftLevel, "", 0, 0, RO_PANTOGRAPH_MAX_LEVELS - 1, 0,
         "roPantographDef.upliftLevel", "level it acts on; 1, the frame [1]"),
    RROW(P, "aero_a", K_DOUBLE, aeroA, "N", -1e4, 0, 1e4, 0, "roPantographDef.aeroA",
         "aerodynamic uplift a + b v^2: a; 0 [1]"),
    RROW(P, "aero_b", K_DOUBLE, aeroB, "N s^2/m^2", -10, 0, 10, 0, "roPantographDef.aeroB",
         "b; 0 [1]"),
    RROW(P, "aero_level", K_INT, aeroLevel, "", 0, 0, RO_PANTOGRAPH_MAX_LEVELS - 1, 0,
         "roPantographDef.aeroLevel", "level it acts on; 0 [choice]"),
    RROW(P, "weight", K_BOOL, weight, "", 0, 0, 1, 0, "roPantographDef.weight",
         "1: gravity acts on the levels; 0 [1] (EN 50318 states the net static force)"),
    RROW(P, "y", K_DOUBLE, y, "m", -5, 0, 5, 0, "roPantographDef.y",
         "carrier: lateral position of the centre line; 0 [choice]"),
    RROW(P, "head_height", K_AUTO, headHeight, "m", -1e3, 0, 1e3, 0, "roPantographDef.headHeight",
         "static height of the working surface, or auto: seated on the wire; auto"),
    RROW(P, "base_height", K_DOUBLE, baseHeight, "m", -1e3, 0, 1e3, 0, "roPantographDef.baseHeight",
         "carrier: height of the carrier, below the head; 4.0 [choice]"),
    RENUM(P, "contact_mode", contact.mode, kContactModes, "roPantographDef.contact.mode",
          "penalty, ode_joint or bilateral; penalty [1] (EN 50318)"),
    RROW(P, "contact_stiffness", K_DOUBLE, contact.stiffness, "N/m", 0, 1, 1e9, 0,
         "roPantographDef.contact.stiffness", "50 000 [1] en50318.md"),
    RROW(P, "contact_damping", K_DOUBLE, contact.damping, "N s/m", 0, 0, 1e6, 0,
         "roPantographDef.contact.damping", "0 [1]"),
    RROW(P, "wire_radius", K_DOUBLE, contact.wireRadius, "m", 0, 1, 0.05, 0,
         "roPantographDef.contact.wireRadius", "6.91e-3 [choice: round 150 mm^2 wire]"),
    RENUM(P, "contact_geometry", contact.geometry, kGeometries, "roPantographDef.contact.geometry",
          "strip (libccd against the strip) or planar (EN 50318 law); strip [choice]"),
    RROW(P, "strip_length", K_DOUBLE, strip.length, "m", 0, 1, 5, 0, "roStripDef.length",
         "horn tip to horn tip; 1.6 [1] (EN 50367 Euro pantograph)"),
    RROW(P, "strip_working_width", K_DOUBLE, strip.workingWidth, "m", 0, 1, 5, 1,
         "roStripDef.workingWidth", "flat working surface, < strip_length; 1.0 [choice]"),
    RROW(P, "strip_horn_drop", K_DOUBLE, strip.hornDrop, "m", 0, 1, 1, 1, "roStripDef.hornDrop",
         "horn tips below the working surface, < strip_depth; 0.1 [choice]"),
    RROW(P, "strip_thickness", K_DOUBLE, strip.thickness, "m", 0, 1, 0.5, 0, "roStripDef.thickness",
         "along the track; 0.04 [choice]"),
    RROW(P, "strip_depth", K_DOUBLE, strip.depth, "m", 0, 1, 1, 0, "roStripDef.depth",
         "underside below the working surface; 0.12 [choice]"),
};

static const Key kSolver[] = {
    DBL("macro_step", stepper.catenary.h, "s", 0, 1, 1, 0, "ancfDynamicsDef.h",
        "the catenary's step, the stepper's macro step; 1e-3 [choice, en50318.md lessons]"),
    INT("sub_steps", stepper.subSteps, 1, 10000, "roStepperDef.subSteps",
        "ODE steps per macro step; 10 (0.1 ms) [choice]"),
    ENUM("prediction", stepper.prediction, kPredictions, "roStepperDef.prediction",
         "the wire seen in the sub-steps: extrapolate or hold; extrapolate [choice]"),
    ENUM("scheme", stepper.catenary.scheme, kSchemes, "ancfDynamicsDef.scheme",
         "newton (the reference) or modified_newton (fast); modified_newton [choice] "
         "(roDefaultStepperDef)"),
    DBL("rho_inf", stepper.catenary.rhoInf, "", 0, 0, 1, 0, "ancfDynamicsDef.rhoInf",
        "generalised-alpha spectral radius at infinity; 0.9 [choice]"),
    INT("max_iterations", stepper.catenary.maxIterations, 1, 1000, "ancfDynamicsDef.maxIterations",
        "Newton iterations per step; 20 [choice]"),
    DBL("tol_residual", stepper.catenary.tolResidual, "N", 0, 1, INF, 1,
        "ancfDynamicsDef.tolResidual", "1e-6 [choice]"),
    DBL("tol_step", stepper.catenary.tolStep, "m", 0, 1, INF, 1, "ancfDynamicsDef.tolStep",
        "1e-10 [choice]"),
    ENUM("refactor", stepper.catenary.refactor, kRefactors, "ancfDynamicsDef.refactor",
         "factor reuse: every_iteration, every_step, when_slow; when_slow [choice]"),
    INT("slow_iterations", stepper.catenary.slowIterations, 1, 1000,
        "ancfDynamicsDef.slowIterations", "when_slow renews the factor after these; 4 [choice]"),
    DBL("tol_displacement", stepper.catenary.tolDisplacement, "m", 0, 0, INF, 1,
        "ancfDynamicsDef.tolDisplacement", "scaled test, 0 = off; 2e-6 [choice]"),
    DBL("tol_load_fraction", stepper.catenary.tolLoadFraction, "", 0, 1, 1, 0,
        "ancfDynamicsDef.tolLoadFraction", "scaled test; 1e-3 [choice]"),
    DBL("tol_correction", stepper.catenary.tolCorrection, "m", 0, 1, INF, 1,
        "ancfDynamicsDef.tolCorrection", "modified_newton's acceptance; 1e-5 [choice]"),
    INT("threads", stepper.catenary.threads, 1, 16, "ancfDynamicsDef.threads",
        "modified_newton's force pass; 1 [choice]"),
};

static const Key kStatistics[] = {
    DBL("cutoff", stats.cutoff, "Hz", 0, 1, INF, 1, "roStatsDef.cutoff",
        "low-pass cut-off, [rate / 200, rate / 2) of the macro steps' rate; 20 [1] en50318.md"),
    INT("order", stats.order, 1, 10, "roStatsDef.order",
        "Butterworth order of one pass (run forward and back); 4 [choice]"),
    DBL("section_start", stats.sectionStart, "m", -1e6, 0, 1e6, 0, "roStatsDef.sectionStart",
        "analysis section, the catenary's x (0 at its first support, extra spans included); "
        "420 [1]: spans 5 and 6 of the 10 x 60 m after the 3 extra spans (180 m + 240 m)"),
    DBL("section_end", stats.sectionEnd, "m", -1e6, 0, 1e6, 0, "roStatsDef.sectionEnd",
        "> section_start; 540 [1] (180 m + 360 m)"),
};

static const Key kOutput[] = {
    STR("folder", K_STRING, output.folder, "",
        "\"\" = out/railsim-YYYYmmdd-HHMMSS, a new one each run"),
    BOOL("plots", output.plots, "", "1: gnuplot plots when gnuplot is installed; 1"),
    DBL("sample_rate", output.sampleRate, "Hz", 0, 1, 1e6, 0, "",
        "time-series rows per simulated second in the CSV files, at most the macro steps' "
        "rate (every k-th step, k = round(rate / sample_rate)); the statistics use every "
        "step; 1000"),
    BOOL("progress", output.progress, "", "1: a progress line on a terminal; 1"),
};

#define SEC(nm, tab, b, d)                                                                         \
    { nm, tab, (int)(sizeof tab / sizeof tab[0]), b, d }
static const Section kSections[] = {
    SEC("run", kRun, 0, "the run's procedure"),
    SEC("vehicle", kVehicle, 0, "the vehicle (roVehicleDef): masses, inertias, geometry"),
    SEC("suspension", kSuspension, 0, "primary and secondary suspension (roVehicleDef)"),
    SEC("wheelset", kWheelset, 0, "the wheelsets' contact (roWheelsetDef, wrGeometryDef)"),
    SEC("contact", kContact, 0, "wheel-rail materials and creep (wrHertzContactDef, wrCreepDef)"),
    SEC("profiles", kProfiles, 0, "wheel and rail profiles (wrProfileFileDef), both sides alike"),
    SEC("track", kTrack, 0, "the track (wrTrackDef)"),
    SEC("irregularity", kIrregularity, 0, "the track's irregularity (wrIrregularityDef)"),
    SEC("catenary", kCatenary, 0, "the catenary's layout (ancfCatenaryDef)"),
    SEC("contact_wire", kContactWire, offsetof(S, catenary.contactWire), "the contact wire"),
    SEC("messenger_wire", kMessengerWire, offsetof(S, catenary.messengerWire), "the messenger"),
    SEC("droppers", kDroppers, 0, "the droppers and clamps (ancfCatenaryDef)"),
    SEC("pantograph", kPantograph, offsetof(S, pantograph[0]), "the first pantograph"),
    SEC("pantograph2", kPantograph, offsetof(S, pantograph[1]),
        "the second pantograph (run.pantographs = 2)"),
    SEC("solver", kSolver, 0, "the steps (roStepperDef, ancfDynamicsDef)"),
    SEC("statistics", kStatistics, 0, "the EN 50318 statistics (roStatsDef)"),
    SEC("output", kOutput, 0, "what a run writes"),
};
#define NSECTIONS ((int)(sizeof kSections / sizeof kSections[0]))
#define MAX_KEYS 32

/* Fields of rsScenario that are no key, and why (every dump lists them). */
typedef struct Unset {
    const char *what;
    size_t off, size; /* compared by rsScenarioEqual (0: a pointer, not compared) */
} Unset;
#define UNSET(w, f)                                                                                \
    { w, offsetof(S, f), sizeof(((S *)0)->f) }
static const Unset kNotSettable[] = {
    UNSET("cookies of every def (set by the Default functions)", vehicle.cookie),
    UNSET("", vehicle.wheelset.cookie),
    UNSET("", vehicle.wheelset.geometry.cookie),
    UNSET("", vehicle.wheelset.hertz.cookie),
    UNSET("", vehicle.wheelset.creep.cookie),
    UNSET("", wheel.read.cookie),
    UNSET("", wheel.read.spline.cookie),
    UNSET("", rail.read.cookie),
    UNSET("", rail.read.spline.cookie),
    UNSET("", track.cookie),
    UNSET("", irregularity.def.cookie),
    UNSET("", irregularity.load.cookie),
    UNSET("", catenary.cookie),
    UNSET("", stepper.cookie),
    UNSET("", stepper.catenary.cookie),
    UNSET("", pantograph[0].cookie),
    UNSET("", pantograph[0].strip.cookie),
    UNSET("", pantograph[1].cookie),
    UNSET("", pantograph[1].strip.cookie),
    UNSET("", stats.cookie),
    UNSET("vehicle.startX, speed: from [run] start_x, speed_kmh", vehicle.startX),
    UNSET("", vehicle.speed),
    UNSET("pantograph startX, speed, base, mountPoint: from [run] (vehicle, start_x, speed_kmh, "
          "pantograph_spacing) and [vehicle] roof_point",
          pantograph[0].startX),
    UNSET("", pantograph[0].speed),
    UNSET("", pantograph[0].base),
    UNSET("", pantograph[0].mountPoint),
    UNSET("", pantograph[1].startX),
    UNSET("", pantograph[1].speed),
    UNSET("", pantograph[1].base),
    UNSET("", pantograph[1].mountPoint),
    UNSET("statistics sampleRate: one sample per macro step (1 / solver.macro_step)",
          stats.sampleRate),
    UNSET("track fadeStart, fadeLength: from [irregularity] fade_gap, fade_length and the "
          "vehicle's start",
          track.fadeStart),
    UNSET("", track.fadeLength),
    UNSET("hertz load, N: a run loads the contact by its penetration (roWheelsetDefValidate); "
          "hertz railLongCurvature: the track's frames give it (must be 0)",
          vehicle.wheelset.hertz.load),
    UNSET("", vehicle.wheelset.hertz.N),
    UNSET("", vehicle.wheelset.hertz.railLongCurvature),
    UNSET("creep a, b, N: set at each contact point from Hertz", vehicle.wheelset.creep.a),
    UNSET("", vehicle.wheelset.creep.b),
    UNSET("", vehicle.wheelset.creep.N),
    UNSET("solver startLoadCount: the run's static contact forces (with startLoads)",
          stepper.catenary.startLoadCount),
    {"pointers, set by the run or not expressible as values: names (vehicle, wheelset, "
     "pantograph: for messages), the borrowed profiles, track, irregularity and bodies, the "
     "right-side profiles (wheelRight, railRight: both sides alike), the catenary's per-span "
     "arrays spanLengths and spanDropperX (equal spans, the same droppers in each), the start "
     "loads",
     0, 0},
};
#define NUNSET ((int)(sizeof kNotSettable / sizeof kNotSettable[0]))

static void resolve(rsScenario *sc);

int rsSectionCount(void) { return NSECTIONS; }
const char *rsSectionName(int i) { return i >= 0 && i < NSECTIONS ? kSections[i].name : NULL; }
int rsSectionKeyCount(int i) { return i >= 0 && i < NSECTIONS ? kSections[i].count : -1; }
const char *rsSectionKeyName(int i, int k) {
    return i >= 0 && i < NSECTIONS && k >= 0 && k < kSections[i].count ? kSections[i].keys[k].key
                                                                       : NULL;
}

/* ------------------------------------------------------------------------------------- */
/* Messages and values                                                                   */
/* ------------------------------------------------------------------------------------- */

static void setError(char *err, size_t errSize, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void setError(char *err, size_t errSize, const char *fmt, ...) {
    if (!err || errSize == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errSize, fmt, ap);
    va_end(ap);
}

static void *fieldAt(rsScenario *sc, const Section *s, const Key *k) {
    return (char *)sc + s->base + k->off;
}
static const void *fieldAtC(const rsScenario *sc, const Section *s, const Key *k) {
    return (const char *)sc + s->base + k->off;
}

/* The shortest of %.15g, %.16g, %.17g that reads back to v. */
static void formatDouble(double v, char *buf, size_t n) {
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, v);
        if (strtod(buf, NULL) == v && (v != 0.0 || signbit(strtod(buf, NULL)) == signbit(v)))
            return;
    }
}

static void formatRange(const Key *k, char *buf, size_t n) {
    char lo[32], hi[32];
    if (isinf(k->lo))
        snprintf(lo, sizeof lo, "-inf");
    else
        formatDouble(k->lo, lo, sizeof lo);
    if (isinf(k->hi))
        snprintf(hi, sizeof hi, "inf");
    else
        formatDouble(k->hi, hi, sizeof hi);
    snprintf(buf, n, "%c%s, %s%c", k->loOpen ? '(' : '[', lo, hi, k->hiOpen ? ')' : ']');
}

static int inRange(const Key *k, double v) {
    if (k->loOpen ? !(v > k->lo) : !(v >= k->lo)) return 0;
    if (k->hiOpen ? !(v < k->hi) : !(v <= k->hi)) return 0;
    return 1;
}

static int enumCount(const Key *k) {
    int n = 0;
    while (k->names[n])
        n++;
    return n;
}

static void enumList(const Key *k, char *buf, size_t n) {
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; k->names[i] && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? ", " : "", k->names[i]);
}

/* Why a value cannot be read: the text after "[section] key: ". */
typedef struct Why {
    char text[RS_ERR_MAX];
} Why;

static const char *trimmed(const char *s, const char *e, char *out, size_t n) {
    while (s < e && isspace((unsigned char)*s))
        s++;
    while (e > s && isspace((unsigned char)e[-1]))
        e--;
    size_t len = (size_t)(e - s);
    if (len >= n) len = n - 1;
    memcpy(out, s, len);
    out[len] = '\0';
    return out;
}

/* A finite number, the whole text; 1 or 0 with why. */
static int parseNumber(const char *text, const Key *k, double *out, Why *why) {
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || !text[0] || isspace((unsigned char)text[0])) {
        snprintf(why->text, sizeof why->text, "'%s' is not a number, expected a number%s%s", text,
                 k->unit[0] ? " in " : "", k->unit);
        return 0;
    }
    if (!isfinite(v)) {
        snprintf(why->text, sizeof why->text, "'%s' is not a finite number", text);
        return 0;
    }
    if (errno == ERANGE) {
        snprintf(why->text, sizeof why->text,
                 "'%s' underflows (a number this small is taken for a mistake)", text);
        return 0;
    }
    *out = v;
    return 1;
}

static int checkRange(const Key *k, double v, const char *text, Why *why) {
    if (inRange(k, v)) return 1;
    char r[96];
    formatRange(k, r, sizeof r);
    snprintf(why->text, sizeof why->text, "%s is out of range, expected %s%s%s", text, r,
             k->unit[0] ? " " : "", k->unit);
    return 0;
}

/* Numbers separated by commas into v (at most max); 1 or 0 with why. */
static int parseList(const char *text, const Key *k, double *v, int max, int *count, Why *why) {
    int n = 0;
    const char *p = text;
    if (!*text) {
        *count = 0;
        return 1;
    }
    for (;;) {
        const char *comma = strchr(p, ',');
        const char *e = comma ? comma : p + strlen(p);
        char item[96];
        if ((size_t)(e - p) >= sizeof item) {
            snprintf(why->text, sizeof why->text, "an item of '%.60s...' is too long", text);
            return 0;
        }
        trimmed(p, e, item, sizeof item);
        if (n == max) {
            snprintf(why->text, sizeof why->text, "more than %d values, expected at most %d", max,
                     max);
            return 0;
        }
        double x;
        if (!item[0] && !comma && n > 0) break; /* a trailing comma: the list may go on */
        if (!item[0]) {
            snprintf(why->text, sizeof why->text,
                     "'%s' has an empty item, expected numbers separated by commas", text);
            return 0;
        }
        if (!parseNumber(item, k, &x, why)) return 0;
        if (!checkRange(k, x, item, why)) return 0;
        v[n++] = x;
        if (!comma) break;
        p = comma + 1;
    }
    *count = n;
    return 1;
}

/* A path into dst: a relative one is taken from dir (the scenario file's folder, or the
 * working directory for --set) and written absolute, so that a dump reads back the same
 * wherever it is written. */
static int setPath(char *dst, size_t n, const char *value, const char *dir, Why *why) {
    for (const char *c = value; *c; c++)
        if ((unsigned char)*c < 0x20 || *c == 0x7f) {
            snprintf(why->text, sizeof why->text, "a control character in the path");
            return 0;
        }
    int len;
    if (value[0] && value[0] != '/' && dir && dir[0])
        len = snprintf(dst, n, "%s/%s", dir, value);
    else
        len = snprintf(dst, n, "%s", value);
    if (len < 0 || (size_t)len >= n) {
        snprintf(why->text, sizeof why->text, "the path is longer than %zu bytes", n - 1);
        dst[0] = '\0';
        return 0;
    }
    return 1;
}

/* Applies value to key k of section s in sc; append: a continuation line of a list. */
static int applyValue(rsScenario *sc, const Section *s, const Key *k, const char *value,
                      const char *dir, int append, int *listHave, Why *why) {
    void *f = fieldAt(sc, s, k);
    double v;
    switch (k->type) {
    case K_DOUBLE:
    case K_AUTO:
        if (k->type == K_AUTO && strcmp(value, "auto") == 0) {
            *(double *)f = NAN;
            return 1;
        }
        if (!parseNumber(value, k, &v, why)) {
            if (k->type == K_AUTO)
                snprintf(why->text + strlen(why->text), sizeof why->text - strlen(why->text),
                         " or auto");
            return 0;
        }
        if (!checkRange(k, v, value, why)) return 0;
        *(double *)f = v / k->div;
        return 1;
    case K_INT:
    case K_BOOL: {
        if (k->type == K_BOOL) {
            static const char *const t[] = {"1", "true", "yes", "on"};
            static const char *const n[] = {"0", "false", "no", "off"};
            for (int i = 0; i < 4; i++) {
                if (strcmp(value, t[i]) == 0) return *(int *)f = 1, 1;
                if (strcmp(value, n[i]) == 0) return *(int *)f = 0, 1;
            }
            snprintf(why->text, sizeof why->text,
                     "'%s' is not a truth value, expected true or false (1, 0, yes, no, on, off)",
                     value);
            return 0;
        }
        char *end;
        errno = 0;
        long x = strtol(value, &end, 10);
        if (end == value || *end || !value[0] || isspace((unsigned char)value[0])) {
            snprintf(why->text, sizeof why->text, "'%s' is not an integer, expected an integer",
                     value);
            return 0;
        }
        if (errno == ERANGE || !inRange(k, (double)x)) {
            char r[96];
            formatRange(k, r, sizeof r);
            snprintf(why->text, sizeof why->text, "%s is out of range, expected %s", value, r);
            return 0;
        }
        *(int *)f = (int)x;
        return 1;
    }
    case K_ENUM:
        for (int i = 0; k->names[i]; i++)
            if (strcmp(value, k->names[i]) == 0) {
                *(int *)f = i;
                return 1;
            }
        {
            char list[256];
            enumList(k, list, sizeof list);
            snprintf(why->text, sizeof why->text, "'%s' is not a name it knows, expected one of %s",
                     value, list);
        }
        return 0;
    case K_STRING:
        for (const char *c = value; *c; c++)
            if ((unsigned char)*c < 0x20 || *c == 0x7f) {
                snprintf(why->text, sizeof why->text, "a control character in the text");
                return 0;
            }
        if (strlen(value) >= k->n) {
            snprintf(why->text, sizeof why->text, "the text is longer than %zu bytes", k->n - 1);
            return 0;
        }
        snprintf((char *)f, k->n, "%s", value);
        return 1;
    case K_PATH:
        return setPath((char *)f, k->n, value, dir, why);
    case K_VEC3: {
        double x[3];
        int n = 0;
        if (!parseList(value, k, x, 3, &n, why)) return 0;
        if (n != 3) {
            snprintf(why->text, sizeof why->text, "'%s' has %d values, expected three: x, y, z",
                     value, n);
            return 0;
        }
        memcpy(f, x, sizeof x);
        return 1;
    }
    case K_LIST: {
        double *arr = (double *)f;
        int *count = k->countOff != NO_COUNT ? (int *)((char *)sc + k->countOff) : NULL;
        int have = append ? *listHave : 0;
        double x[ANCF_CAT_MAX_DROPPERS];
        int n = 0;
        if (append && !value[0]) return 1;
        if (!parseList(value, k, x, (int)k->n - have, &n, why)) {
            if (append && strstr(why->text, "more than"))
                snprintf(why->text, sizeof why->text, "more than %zu values, expected at most %zu",
                         k->n, k->n);
            return 0;
        }
        for (int i = 0; i < n; i++)
            arr[have + i] = x[i];
        for (size_t i = (size_t)(have + n); i < k->n; i++)
            arr[i] = 0.0;
        if (count) *count = have + n;
        *listHave = have + n;
        return 1;
    }
    case K_U64: {
        char *end;
        errno = 0;
        if (!isdigit((unsigned char)value[0])) {
            snprintf(why->text, sizeof why->text,
                     "'%s' is not an unsigned integer, expected 0 .. 18446744073709551615", value);
            return 0;
        }
        unsigned long long x = strtoull(value, &end, 10);
        if (*end || errno == ERANGE) {
            snprintf(why->text, sizeof why->text,
                     "'%s' is not an unsigned integer, expected 0 .. 18446744073709551615", value);
            return 0;
        }
        *(uint64_t *)f = (uint64_t)x;
        return 1;
    }
    }
    return 0;
}

static int findSection(const char *name) {
    for (int i = 0; i < NSECTIONS; i++)
        if (strcmp(kSections[i].name, name) == 0) return i;
    return -1;
}

static int findKey(const Section *s, const char *name) {
    for (int i = 0; i < s->count; i++)
        if (strcmp(s->keys[i].key, name) == 0) return i;
    return -1;
}

/* Edit distance of two short names (for "did you mean"). */
static int distance(const char *a, const char *b) {
    size_t la = strlen(a), lb = strlen(b);
    if (la > 40 || lb > 40) return 99;
    int d[41][41];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < c) c = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < c) c = d[i][j - 1] + 1;
            d[i][j] = c;
        }
    return d[la][lb];
}

static void suggestKey(const Section *s, const char *name, char *buf, size_t n) {
    int best = -1, bestD = 4;
    for (int i = 0; i < s->count; i++) {
        int dd = distance(name, s->keys[i].key);
        if (dd < bestD) bestD = dd, best = i;
    }
    if (best >= 0)
        snprintf(buf, n, " (did you mean %s?)", s->keys[best].key);
    else
        snprintf(buf, n, " (railsim --dump-default lists the keys)");
}

static void sectionList(char *buf, size_t n) {
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < NSECTIONS && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s[%s]", i ? " " : "", kSections[i].name);
}

/* ------------------------------------------------------------------------------------- */
/* The reader                                                                            */
/* ------------------------------------------------------------------------------------- */

typedef struct Parse {
    rsScenario *sc;
    const char *name; /* the file's name for messages */
    char dir[RS_PATH_MAX];
    const char *text;
    size_t size, pos;
    int line;     /* the line the reader returned last (1-based) */
    int indented; /* it starts with a blank */
    int section;  /* the section of the reader's last section line: index, -1 unknown,
                     -2 none yet */
    int lastSection, lastKey, lastLine; /* the handler's previous key */
    int sectionLine;                    /* the line of the last section line seen */
    int listHave;                       /* values of the list being read (continuations) */
    int given[NSECTIONS][MAX_KEYS];     /* the line a key was given on, 0: not given */
    int errLine;                        /* the first error's line, 0: none */
    char err[2 * RS_ERR_MAX + 32];      /* name, line and message; cut to errSize on return */
} Parse;

static void parseError(Parse *p, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void parseError(Parse *p, int line, const char *fmt, ...) {
    if (p->errLine && p->errLine <= line) return;
    char msg[RS_ERR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(p->err, sizeof p->err, "%s:%d: %s", p->name, line, msg);
    p->errLine = line;
}

/* ini_reader: the next line of the buffer into str (at most num - 1 bytes). */
static char *readLine(char *str, int num, void *stream) {
    Parse *p = stream;
    if (p->pos >= p->size || (p->errLine && p->errLine <= p->line)) return NULL;
    size_t start = p->pos, end = start;
    while (end < p->size && p->text[end] != '\n')
        end++;
    p->line++;
    p->pos = end < p->size ? end + 1 : end;
    size_t len = end - start;
    if (len > 0 && p->text[start + len - 1] == '\r') len--; /* CRLF */
    if (memchr(p->text + start, '\0', len)) {
        parseError(p, p->line, "a NUL byte: this is not a text file");
        return NULL;
    }
    if (num < 3 || len > (size_t)num - 2) {
        parseError(p, p->line,
                   "the line is %zu characters long, expected at most %d (the line buffer of "
                   "libinih; a list may continue on indented lines)",
                   len, num - 2);
        return NULL;
    }
    memcpy(str, p->text + start, len);
    str[len] = '\n';
    str[len + 1] = '\0';
    p->indented = len > 0 && (str[0] == ' ' || str[0] == '\t');
    /* a section line: note it, so that an empty unknown section is an error too */
    const char *c = str;
    while (*c == ' ' || *c == '\t')
        c++;
    if (*c == '[') {
        const char *close = strchr(c, ']');
        if (close) {
            char name[64];
            size_t n = (size_t)(close - c - 1);
            if (n >= sizeof name) n = sizeof name - 1;
            memcpy(name, c + 1, n);
            name[n] = '\0';
            p->section = findSection(name);
            p->sectionLine = p->line;
            p->lastSection = p->lastKey = -1; /* inih forgets the previous key here too */
            if (p->section < 0) {
                char list[512];
                sectionList(list, sizeof list);
                parseError(p, p->line, "[%s]: unknown section, expected one of %s", name, list);
            }
        }
    }
    return str;
}

static int handler(void *user, const char *section, const char *name, const char *value) {
    Parse *p = user;
    int line = p->line;
    if (!section[0]) {
        parseError(p, line, "%s: a key before any [section], expected a section line first", name);
        return 1;
    }
    if (line == p->sectionLine) {
        parseError(p, line,
                   "[%s] %s: an indented section line is read as the continuation of the key "
                   "above (libinih): do not indent section lines",
                   section, name);
        return 1;
    }
    int si = findSection(section);
    if (si < 0) return 1; /* reported at its section line */
    const Section *s = &kSections[si];
    int ki = findKey(s, name);
    /* an indented line after a key: inih hands it over as a continuation of that key */
    int continuation =
        p->indented && si == p->lastSection && ki >= 0 && ki == p->lastKey && line > p->lastLine;
    if (continuation) {
        const Key *k = &s->keys[ki];
        if (k->type != K_LIST) {
            parseError(p, line,
                       "[%s] %s: an indented line continues its value (line %d); only a list "
                       "continues on indented lines: do not indent keys",
                       section, name, p->lastLine);
            return 1;
        }
        Why why;
        if (!applyValue(p->sc, s, k, value, p->dir, 1, &p->listHave, &why))
            parseError(p, line, "[%s] %s (continued): %s", section, name, why.text);
        p->lastLine = line;
        return 1;
    }
    if (ki < 0) {
        char hint[96];
        suggestKey(s, name, hint, sizeof hint);
        parseError(p, line, "[%s] %s: unknown key%s", section, name, hint);
        return 1;
    }
    int primary = s->keys[ki].alias >= 0 ? s->keys[ki].alias : ki;
    for (int j = 0; j < s->count; j++) {
        int pj = s->keys[j].alias >= 0 ? s->keys[j].alias : j;
        if (pj == primary && p->given[si][j]) {
            if (j == ki)
                parseError(p, line, "[%s] %s: given twice, first on line %d", section, name,
                           p->given[si][j]);
            else
                parseError(p, line, "[%s] %s: the same value was given as %s on line %d", section,
                           name, s->keys[j].key, p->given[si][j]);
            return 1;
        }
    }
    p->given[si][ki] = line;
    p->lastSection = si;
    p->lastKey = ki;
    p->lastLine = line;
    Why why;
    if (!applyValue(p->sc, s, &s->keys[ki], value, p->dir, 0, &p->listHave, &why))
        parseError(p, line, "[%s] %s: %s", section, name, why.text);
    return 1;
}

/* The text of line n (for a syntax error's message). */
static void lineText(const char *text, size_t size, int n, char *out, size_t outSize) {
    size_t pos = 0;
    for (int l = 1; l < n && pos < size; pos++)
        if (text[pos] == '\n') l++;
    size_t e = pos;
    while (e < size && text[e] != '\n' && text[e] != '\r' && e - pos < 60)
        e++;
    trimmed(text + pos, text + e, out, outSize);
}

/* The absolute folder of a file name (the working directory for a bare name); "" when it
 * cannot be resolved (relative paths are then kept as given). */
static void folderOf(const char *name, char *dir, size_t n) {
    char part[RS_PATH_MAX];
    const char *slash = name ? strrchr(name, '/') : NULL;
    if (!slash)
        snprintf(part, sizeof part, ".");
    else if (slash == name)
        snprintf(part, sizeof part, "/");
    else
        snprintf(part, sizeof part, "%.*s", (int)(slash - name), name);
    char *abs = realpath(part, NULL);
    if (abs && strlen(abs) < n)
        snprintf(dir, n, "%s", abs);
    else
        dir[0] = '\0';
    free(abs);
}

int rsScenarioLoadBuffer(rsScenario *sc, const char *text, size_t size, const char *name, char *err,
                         size_t errSize) {
    if (!sc || (!text && size)) {
        setError(err, errSize, "rsScenarioLoadBuffer: NULL scenario or text");
        return 0;
    }
    if (!name) name = "(text)";
    Parse *p = calloc(1, sizeof *p);
    rsScenario *copy = malloc(sizeof *copy);
    if (!p || !copy) {
        free(p);
        free(copy);
        setError(err, errSize, "%s: out of memory", name);
        return 0;
    }
    memcpy(copy, sc, sizeof *copy);
    p->sc = copy;
    p->name = name;
    folderOf(name, p->dir, sizeof p->dir);
    p->text = text ? text : "";
    p->size = size;
    p->section = -2;
    p->lastSection = p->lastKey = -1;
    int syntax = ini_parse_stream(readLine, p, handler, p);
    if (syntax > 0 && (!p->errLine || syntax < p->errLine)) {
        char t[64];
        lineText(p->text, p->size, syntax, t, sizeof t);
        snprintf(p->err, sizeof p->err,
                 "%s:%d: '%s': expected 'key = value', a [section] line or a comment", name, syntax,
                 t);
        p->errLine = syntax;
    } else if (syntax < 0 && !p->errLine) {
        snprintf(p->err, sizeof p->err, "%s: the parser ran out of memory", name);
        p->errLine = -1;
    }
    int ok = p->errLine == 0;
    if (ok) {
        resolve(copy);
        memcpy(sc, copy, sizeof *sc);
    } else
        setError(err, errSize, "%s", p->err);
    free(copy);
    free(p);
    return ok;
}

/* The largest scenario file read [bytes] [choice]: the dump of every key is about 30 kB; a
 * file 1000 times larger is no scenario. */
#define RS_FILE_MAX (32u << 20)

int rsScenarioLoad(rsScenario *sc, const char *path, char *err, size_t errSize) {
    if (!path) {
        setError(err, errSize, "rsScenarioLoad: NULL path");
        return 0;
    }
    FILE *f = fopen(path, "rb");
    if (!f) {
        setError(err, errSize, "%s: cannot open the scenario file: %s", path, strerror(errno));
        return 0;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    int ok = buf != NULL;
    while (ok) {
        if (n == cap) {
            if (cap >= RS_FILE_MAX) {
                setError(err, errSize, "%s: larger than %u bytes, expected a scenario file", path,
                         RS_FILE_MAX);
                ok = 0;
                break;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                ok = 0;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) {
                setError(err, errSize, "%s: cannot read the scenario file: %s", path,
                         strerror(errno));
                ok = 0;
            }
            break;
        }
    }
    fclose(f);
    if (!buf) setError(err, errSize, "%s: out of memory", path);
    if (ok) ok = rsScenarioLoadBuffer(sc, buf, n, path, err, errSize);
    free(buf);
    return ok;
}

int rsScenarioSet(rsScenario *sc, const char *assignment, char *err, size_t errSize) {
    if (!sc || !assignment) {
        setError(err, errSize, "rsScenarioSet: NULL scenario or assignment");
        return 0;
    }
    const char *dot = strchr(assignment, '.'), *eq = strchr(assignment, '=');
    if (!eq || !dot || dot > eq) {
        setError(err, errSize, "--set '%s': expected section.key=value", assignment);
        return 0;
    }
    char section[64], key[64], value[RS_PATH_MAX + 64];
    trimmed(assignment, dot, section, sizeof section);
    trimmed(dot + 1, eq, key, sizeof key);
    if (strlen(eq + 1) >= sizeof value) {
        setError(err, errSize, "--set '%.40s...': the value is too long", assignment);
        return 0;
    }
    trimmed(eq + 1, eq + 1 + strlen(eq + 1), value, sizeof value);
    int si = findSection(section);
    if (si < 0) {
        char list[512];
        sectionList(list, sizeof list);
        setError(err, errSize, "--set '%s': [%s]: unknown section, expected one of %s", assignment,
                 section, list);
        return 0;
    }
    const Section *s = &kSections[si];
    int ki = findKey(s, key);
    if (ki < 0) {
        char hint[96];
        suggestKey(s, key, hint, sizeof hint);
        setError(err, errSize, "--set '%s': [%s] %s: unknown key%s", assignment, section, key,
                 hint);
        return 0;
    }
    rsScenario *copy = malloc(sizeof *copy);
    if (!copy) {
        setError(err, errSize, "--set '%s': out of memory", assignment);
        return 0;
    }
    memcpy(copy, sc, sizeof *copy);
    Why why;
    char dir[RS_PATH_MAX];
    folderOf(NULL, dir, sizeof dir);
    int have = 0;
    int ok = applyValue(copy, s, &s->keys[ki], value, dir, 0, &have, &why);
    if (ok) {
        resolve(copy);
        memcpy(sc, copy, sizeof *sc);
    } else
        setError(err, errSize, "--set '%s': [%s] %s: %s", assignment, section, key, why.text);
    free(copy);
    return ok;
}

/* ------------------------------------------------------------------------------------- */
/* Dump and equality                                                                     */
/* ------------------------------------------------------------------------------------- */

/* A value as the file writes it into buf; 0 when it cannot be written so that it reads back
 * (a text with control characters, a comment sign or outer blanks). */
static int formatValue(const rsScenario *sc, const Section *s, const Key *k, char *buf, size_t n,
                       const char **keyName) {
    const void *f = fieldAtC(sc, s, k);
    *keyName = k->key;
    buf[0] = '\0';
    switch (k->type) {
    case K_DOUBLE:
    case K_AUTO: {
        double v = *(const double *)f;
        if (k->type == K_AUTO && isnan(v)) {
            snprintf(buf, n, "auto");
            return 1;
        }
        if (k->div != 1.0) {
            /* a file value that gives v exactly (v div or a neighbour), else the SI alias */
            double u0 = v * k->div;
            for (int i = 0; i <= 8; i++) {
                double u = u0;
                for (int j = 0; j < (i + 1) / 2; j++)
                    u = nextafter(u, i % 2 ? INFINITY : -INFINITY);
                char t[40];
                formatDouble(u, t, sizeof t);
                if (strtod(t, NULL) / k->div == v) {
                    snprintf(buf, n, "%s", t);
                    return 1;
                }
            }
            for (int j = 0; j < s->count; j++)
                if (s->keys[j].alias >= 0 && &s->keys[s->keys[j].alias] == k) {
                    *keyName = s->keys[j].key;
                    formatDouble(v, buf, n);
                    return 1;
                }
            return 0;
        }
        formatDouble(v, buf, n);
        return 1;
    }
    case K_INT:
        snprintf(buf, n, "%d", *(const int *)f);
        return 1;
    case K_BOOL:
        snprintf(buf, n, "%s", *(const int *)f ? "true" : "false");
        return 1;
    case K_ENUM: {
        int v = *(const int *)f;
        if (v < 0 || v >= enumCount(k)) return 0;
        snprintf(buf, n, "%s", k->names[v]);
        return 1;
    }
    case K_STRING:
    case K_PATH: {
        const char *t = f;
        size_t len = strnlen(t, k->n);
        if (len == k->n) return 0;
        if (len && (isspace((unsigned char)t[0]) || isspace((unsigned char)t[len - 1]))) return 0;
        for (size_t i = 0; i < len; i++)
            if ((unsigned char)t[i] < 0x20 || t[i] == 0x7f) return 0;
        if (strstr(t, ";")) return 0; /* an inline comment for inih */
        snprintf(buf, n, "%s", t);
        return 1;
    }
    case K_VEC3: {
        const double *v = f;
        char a[3][32];
        for (int i = 0; i < 3; i++)
            formatDouble(v[i], a[i], sizeof a[i]);
        snprintf(buf, n, "%s, %s, %s", a[0], a[1], a[2]);
        return 1;
    }
    case K_LIST: {
        const double *v = f;
        int count;
        if (k->countOff != NO_COUNT) {
            count = *(const int *)((const char *)sc + k->countOff);
            if (count < 0 || (size_t)count > k->n) return 0; /* the values beyond are unused */
        } else {
            for (count = (int)k->n; count > 0 && v[count - 1] == 0.0 && !signbit(v[count - 1]);)
                count--;
        }
        size_t used = 0;
        for (int i = 0; i < count && used < n; i++) {
            char t[32];
            formatDouble(v[i], t, sizeof t);
            /* six values a line; the rest on indented continuation lines */
            used += (size_t)snprintf(buf + used, n - used, "%s%s",
                                     i == 0 ? "" : (i % 6 ? ", " : ",\n    "), t);
        }
        return used < n;
    }
    case K_U64:
        snprintf(buf, n, "%llu", (unsigned long long)*(const uint64_t *)f);
        return 1;
    }
    return 0;
}

/* Writes text as comment lines of at most ~96 characters. */
static void writeComment(FILE *f, const char *text) {
    const char *p = text;
    while (*p) {
        size_t len = strlen(p);
        size_t cut = len;
        if (len > 94) {
            cut = 94;
            while (cut > 40 && p[cut] != ' ')
                cut--;
        }
        fprintf(f, "# %.*s\n", (int)cut, p);
        p += cut;
        while (*p == ' ')
            p++;
    }
}

int rsScenarioDump(const rsScenario *sc, FILE *f) {
    if (!sc || !f) return 0;
    rsScenario *def = malloc(sizeof *def);
    if (!def) return 0;
    rsScenarioDefault(def);
    int ok = 1;
    fprintf(
        f,
        "# railsim scenario \"%s\" (rsScenarioDump).  Every key with its unit, range and "
        "the\n# default of the seed's model (rsScenarioDefault) with its source: [2] two "
        "sources,\n# [1] one, [choice] a documented modelling choice (en50318.md).  "
        "Comments start a\n# line with '#' or ';' (after a value: \" ;\"); lists may continue on "
        "indented lines.\n",
        sc->name);
    for (int si = 0; si < NSECTIONS && ok; si++) {
        const Section *s = &kSections[si];
        fprintf(f, "\n[%s]\n", s->name);
        writeComment(f, s->doc);
        for (int ki = 0; ki < s->count && ok; ki++) {
            const Key *k = &s->keys[ki];
            if (k->alias >= 0) continue;
            char value[1024], dflt[1024], range[128] = "", line[2048];
            const char *name, *dname;
            if (!formatValue(sc, s, k, value, sizeof value, &name)) {
                ok = 0;
                break;
            }
            if (!formatValue(def, s, k, dflt, sizeof dflt, &dname))
                snprintf(dflt, sizeof dflt, "?");
            for (char *c = dflt; *c; c++)
                if (*c == '\n') *c = ' ';
            if (k->type == K_DOUBLE || k->type == K_AUTO || k->type == K_INT || k->type == K_VEC3 ||
                k->type == K_LIST) {
                formatRange(k, range, sizeof range);
            } else if (k->type == K_ENUM) {
                enumList(k, range, sizeof range);
            } else if (k->type == K_BOOL) {
                snprintf(range, sizeof range, "true or false");
            } else if (k->type == K_U64) {
                snprintf(range, sizeof range, "[0, 2^64)");
            } else {
                snprintf(range, sizeof range, "text");
            }
            snprintf(line, sizeof line, "%s%s%s%s, %s. %s", k->key, k->unit[0] ? " [" : "", k->unit,
                     k->unit[0] ? "]" : "", range, k->doc);
            char dline[1100];
            snprintf(dline, sizeof dline, "seed default: %s%s", dflt[0] ? dflt : "\"\"",
                     k->alias < 0 && k->div != 1.0 ? " (or speed [m/s])" : "");
            /* every line must fit the reader's buffer */
            for (const char *l = value, *nl; l; l = nl ? nl + 1 : NULL) {
                nl = strchr(l, '\n');
                size_t len = nl ? (size_t)(nl - l) : strlen(l);
                if (l == value) len += strlen(name) + 3;
                if (len > INI_MAX_LINE - 2) ok = 0;
            }
            if (!ok) break;
            writeComment(f, line);
            writeComment(f, dline);
            fprintf(f, "%s = %s\n", name, value);
        }
    }
    if (ok) {
        fprintf(f, "\n");
        writeComment(f, "Not settable (the run fills them or they are no values):");
        for (int i = 0; i < NUNSET; i++)
            if (kNotSettable[i].what[0]) writeComment(f, kNotSettable[i].what);
    }
    free(def);
    return ok && !ferror(f);
}

static size_t keySize(const Key *k) {
    switch (k->type) {
    case K_DOUBLE:
    case K_AUTO:
    case K_U64:
        return sizeof(double);
    case K_INT:
    case K_BOOL:
    case K_ENUM:
        return sizeof(int);
    case K_STRING:
    case K_PATH:
        return k->n;
    case K_VEC3:
        return 3 * sizeof(double);
    case K_LIST:
        return k->n * sizeof(double);
    }
    return 0;
}

int rsScenarioEqual(const rsScenario *a, const rsScenario *b, char *diff, size_t diffSize) {
    for (int si = 0; si < NSECTIONS; si++) {
        const Section *s = &kSections[si];
        for (int ki = 0; ki < s->count; ki++) {
            const Key *k = &s->keys[ki];
            size_t n = keySize(k);
            int same;
            if (k->type == K_STRING || k->type == K_PATH)
                same = strncmp(fieldAtC(a, s, k), fieldAtC(b, s, k), n) == 0;
            else if (k->countOff != NO_COUNT) { /* the values in use */
                int ca = *(const int *)((const char *)a + k->countOff);
                int cb = *(const int *)((const char *)b + k->countOff);
                same =
                    ca == cb && ca >= 0 && (size_t)ca <= k->n &&
                    memcmp(fieldAtC(a, s, k), fieldAtC(b, s, k), (size_t)ca * sizeof(double)) == 0;
            } else
                same = memcmp(fieldAtC(a, s, k), fieldAtC(b, s, k), n) == 0;
            if (!same) {
                setError(diff, diffSize, "[%s] %s", s->name, k->key);
                return 0;
            }
        }
    }
    for (int i = 0; i < NUNSET; i++) {
        const Unset *u = &kNotSettable[i];
        if (u->size && memcmp((const char *)a + u->off, (const char *)b + u->off, u->size) != 0) {
            setError(diff, diffSize, "a field that is no key, at offset %zu (%s)", u->off,
                     u->what[0] ? u->what : "see kNotSettable");
            return 0;
        }
    }
    return 1;
}

/* ------------------------------------------------------------------------------------- */
/* Defaults and presets                                                                  */
/* ------------------------------------------------------------------------------------- */

/* The seed pantograph's wanted start: the catenary's first support of its first defined span
 * (en50318's run starts the head there, behind it only the extra spans). */
static double firstSpanX(const rsScenario *sc) {
    return sc->catenary.extraSpans * sc->catenary.spanLength;
}

void rsScenarioDefault(rsScenario *sc) {
    if (!sc) return;
    memset(sc, 0, sizeof *sc);
    snprintf(sc->name, sizeof sc->name, "seed");
    sc->run.vehicle = 1;
    sc->run.speed = 250.0 / 3.6; /* the seed's run */
    sc->run.length = 600.0;      /* the seed's 600 m track */
    sc->run.settleTime = 1.0;    /* [choice] */
    sc->run.catenaryModel = RS_CATENARY_FLEXIBLE;
    sc->run.compare = 0;
    /* the seed's vehicle, completed for roll stability in 3-D (the comment of
     * anti_roll_stiffness in the table: measured with bench_vehicle) */
    sc->vehicle = roSeedVehicleDef();
    sc->vehicle.antiRollStiffness = 2.0e6;
    sc->vehicle.primaryHalfSpacing = 1.25;
    sc->wheel.read = wrDefaultProfileFileDef();
    sc->rail.read = wrDefaultProfileFileDef();
    sc->track = wrDefaultTrackDef(); /* 1:40, standard gauge */
    sc->irregularity.enabled = 1;
    sc->irregularity.load = wrDefaultIrregularityLoadDef();
    sc->irregularity.def = wrDefaultIrregularityDef(); /* German low, seed 1 */
    sc->irregularity.fadeGap = 1.0;
    sc->irregularity.fadeLength = 50.0;
    sc->catenary = ancfDefaultCatenaryDef(); /* EN 50318, 10 spans */
    /* with the EN 50318 run's extra spans at both ends [choice, railode.h]: the anchored
     * line ends' reflections do not reach the analysis section (the seed gives no line
     * ends; the same choice as the EN 50318 validation, whose figures it then reproduces) */
    sc->catenary.extraSpans = RO_EN50318_EXTRA_SPANS;
    sc->stepper = roDefaultStepperDef();
    sc->pantographs = 1;
    for (int i = 0; i < RS_PANTOGRAPHS_MAX; i++) {
        sc->pantograph[i] = roDefaultPantographDef();
        sc->pantograph[i].base = RO_BASE_BODY;
    }
    sc->pantographSpacing = sc->vehicle.bogieSpacing; /* [choice] over the trailing bogie */
    /* field by field: roDefaultStatsDef leaves its padding unset, and the struct's bytes are
     * to be the same in two defaults (memset above) */
    roStatsDef st = roDefaultStatsDef();
    sc->stats.cutoff = st.cutoff;
    sc->stats.order = st.order;
    sc->stats.sectionStart = firstSpanX(sc) + st.sectionStart; /* spans 5 and 6 of the ten */
    sc->stats.sectionEnd = firstSpanX(sc) + st.sectionEnd;
    sc->stats.cookie = st.cookie;
    sc->stats.sampleRate = 1.0 / sc->stepper.catenary.h;
    sc->output.plots = 1;
    sc->output.sampleRate = 1000.0;
    sc->output.progress = 1;
    sc->run.startX = firstSpanX(sc) - sc->vehicle.roofPoint[0];
    resolve(sc);
}

/* The EN 50318 case: the pantograph on a carrier, no vehicle, the catenary with the run's
 * extra spans (RO_EN50318_EXTRA_SPANS), the statistics over spans 5 and 6 of the ten. */
static void en50318(rsScenario *sc, double kmh) {
    rsScenarioDefault(sc);
    snprintf(sc->name, sizeof sc->name, "en50318-%.0f", kmh);
    sc->run.vehicle = 0;
    sc->run.speed = kmh / 3.6;
    sc->run.settleTime = 0.0; /* the run starts in static contact (roStepperStart) */
    sc->irregularity.enabled = 0;
    sc->catenary.extraSpans = RO_EN50318_EXTRA_SPANS;
    double x0 = firstSpanX(sc);
    sc->run.startX = x0;
    sc->run.length = sc->catenary.spanCount * sc->catenary.spanLength;
    for (int i = 0; i < RS_PANTOGRAPHS_MAX; i++)
        sc->pantograph[i].base = RO_BASE_CARRIER;
    sc->stats.sectionStart = x0 + 240.0;
    sc->stats.sectionEnd = x0 + 360.0;
    resolve(sc);
}

/* The 2015 benchmark-style catenary (Bruni et al. 2015 as en50318.md describes it) with a
 * three-mass pantograph on a carrier at 320 km/h.
 * What ancfCatenaryDef and roPantographDef express: 55 m spans, 22 kN contact wire, 9
 * droppers at 4.5 m + k 5.75 m, 55 mm pre-sag (parabolic), clamp masses 0.195 / 0.165 kg,
 * three lumped levels, two pantographs.
 * [choice] where en50318.md gives nothing: the messenger (16 kN and the rest) and the
 * wires' sections stay EN 50318's; the pantograph's masses, springs and dampers are the
 * values of the order of the benchmark's three-mass pantographs used by
 * tests/plugin/test_pantograph.c (6, 9, 17 kg; 7 000, 15 000, 80 N/m; 10, 0, 70 N s/m, the
 * uplift on the lowest level), not the benchmark's own; the static force 120 N and the
 * spacing of two pantographs (200 m) likewise.
 * Not expressible yet: the benchmark's stitch wires and steady-arm geometry beyond a vertical
 * spring and mass, dropper-specific masses and stiffnesses, a span-varying dropper set other
 * than through per-span arrays (spanDropperX, not a key), the head's two collector strips and
 * their own suspension (one lumped head level), the pantographs' aerodynamic forces per
 * level beyond a + b v^2 on one level, and a contact wire's wear or irregularity. */
static void benchmark2015(rsScenario *sc, int two) {
    rsScenarioDefault(sc);
    snprintf(sc->name, sizeof sc->name, two ? "benchmark2015-two" : "benchmark2015");
    sc->run.vehicle = 0;
    sc->run.speed = 320.0 / 3.6;
    sc->run.settleTime = 0.0;
    sc->irregularity.enabled = 0;
    ancfCatenaryDef *c = &sc->catenary;
    c->spanLength = 55.0;
    c->contactWire.tension = 22000.0;
    c->droppersPerSpan = 9;
    for (int k = 0; k < ANCF_CAT_MAX_DROPPERS; k++)
        c->dropperX[k] = k < 9 ? 4.5 + 5.75 * k : 0.0;
    c->presag = 0.055;
    c->contactClampMass = 0.195;
    c->messengerClampMass = 0.165;
    c->extraSpans = RO_EN50318_EXTRA_SPANS;
    if (two) c->spanCount = 14; /* room for the second pantograph 200 m behind */
    const double m[3] = {6.0, 9.0, 17.0}, k[3] = {7000.0, 15000.0, 80.0}, d[3] = {10.0, 0.0, 70.0};
    for (int i = 0; i < RS_PANTOGRAPHS_MAX; i++) {
        roPantographDef *p = &sc->pantograph[i];
        p->base = RO_BASE_CARRIER;
        p->levelCount = 3;
        for (int j = 0; j < 3; j++) {
            p->mass[j] = m[j];
            p->stiffness[j] = k[j];
            p->damping[j] = d[j];
        }
        p->upliftLevel = 2;
    }
    double x0 = firstSpanX(sc);
    sc->run.length = 10 * c->spanLength;
    if (two) {
        sc->pantographs = 2;
        sc->pantographSpacing = 200.0;
        sc->run.startX = x0 + sc->pantographSpacing; /* the trailing one at the first support */
        /* spans 4 and 5 after the leading one's start: both heads run through them */
        sc->stats.sectionStart = sc->run.startX + 4 * c->spanLength;
        sc->stats.sectionEnd = sc->run.startX + 6 * c->spanLength;
    } else {
        sc->run.startX = x0;
        sc->stats.sectionStart = x0 + 4 * c->spanLength; /* spans 5 and 6 of the ten */
        sc->stats.sectionEnd = x0 + 6 * c->spanLength;
    }
    resolve(sc);
}

static void manchester(rsScenario *sc) {
    rsScenarioDefault(sc);
    snprintf(sc->name, sizeof sc->name, "manchester");
    sc->vehicle = roDefaultVehicleDef();
    sc->pantographSpacing = sc->vehicle.bogieSpacing;
    sc->run.startX = firstSpanX(sc) - sc->vehicle.roofPoint[0];
    resolve(sc);
}

typedef struct Preset {
    const char *name, *summary;
} Preset;
static const Preset kPresets[] = {
    {"seed", "the seed's integrated model: its vehicle (roll-completed) on S1002/60E1 1:40 with "
             "irregularity, 10 EN 50318 spans, one roof pantograph, 250 km/h, 600 m (default)"},
    {"en50318-250", "EN 50318:2002 reference case at 250 km/h: the pantograph on a carrier, no "
                    "vehicle"},
    {"en50318-300", "EN 50318:2002 reference case at 300 km/h"},
    {"manchester", "the seed's case with the Manchester benchmark vehicle (roDefaultVehicleDef)"},
    {"benchmark2015", "2015 benchmark-style catenary (55 m, 22 kN, pre-sag, clamps), a three-mass "
                      "pantograph on a carrier at 320 km/h"},
    {"benchmark2015-two", "the same with two pantographs 200 m apart"},
};
#define NPRESETS ((int)(sizeof kPresets / sizeof kPresets[0]))

int rsPresetCount(void) { return NPRESETS; }
const char *rsPresetName(int i) { return i >= 0 && i < NPRESETS ? kPresets[i].name : NULL; }
const char *rsPresetSummary(int i) { return i >= 0 && i < NPRESETS ? kPresets[i].summary : NULL; }

int rsScenarioPreset(rsScenario *sc, const char *name, char *err, size_t errSize) {
    if (!sc || !name) {
        setError(err, errSize, "rsScenarioPreset: NULL scenario or name");
        return 0;
    }
    if (strcmp(name, "seed") == 0)
        rsScenarioDefault(sc);
    else if (strcmp(name, "en50318-250") == 0)
        en50318(sc, 250.0);
    else if (strcmp(name, "en50318-300") == 0)
        en50318(sc, 300.0);
    else if (strcmp(name, "manchester") == 0)
        manchester(sc);
    else if (strcmp(name, "benchmark2015") == 0)
        benchmark2015(sc, 0);
    else if (strcmp(name, "benchmark2015-two") == 0)
        benchmark2015(sc, 1);
    else {
        char list[256];
        size_t used = 0;
        list[0] = '\0';
        for (int i = 0; i < NPRESETS && used < sizeof list; i++)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "",
                                     kPresets[i].name);
        setError(err, errSize, "preset '%s' is unknown, expected one of %s", name, list);
        return 0;
    }
    return 1;
}

/* ------------------------------------------------------------------------------------- */
/* What the run builds, and the checks                                                   */
/* ------------------------------------------------------------------------------------- */

/* The leading wheelset's track position at the start [m]. */
static double leadingWheelsetX(const rsScenario *sc) {
    return sc->run.startX + 0.5 * sc->vehicle.bogieSpacing + 0.5 * sc->vehicle.wheelbase;
}

/* Where the irregularity's fade-in starts (track s) [m]: fadeGap ahead of the leading
 * wheelset; the track's origin without a vehicle. */
static double trackFadeStart(const rsScenario *sc) {
    return sc->run.vehicle ? leadingWheelsetX(sc) - sc->track.origin[0] + sc->irregularity.fadeGap
                           : 0.0;
}

double rsScenarioPantographStartX(const rsScenario *sc, int i) {
    if (sc->run.vehicle)
        return sc->run.startX + sc->vehicle.roofPoint[0] - i * sc->pantographSpacing;
    return sc->run.startX - i * sc->pantographSpacing;
}

roVehicleDef rsScenarioVehicleDef(const rsScenario *sc, const wrProfile *wheel,
                                  const wrProfile *rail, const wrTrack *track) {
    roVehicleDef v = sc->vehicle;
    v.startX = sc->run.startX;
    v.speed = sc->run.speed;
    v.wheelset.wheel = wheel;
    v.wheelset.rail = rail;
    v.wheelset.track = track;
    return v;
}

roPantographDef rsScenarioPantographDef(const rsScenario *sc, int i, dBodyID carBody) {
    roPantographDef p = sc->pantograph[i < 0 ? 0 : i >= RS_PANTOGRAPHS_MAX ? 1 : i];
    p.speed = sc->run.speed;
    p.startX = rsScenarioPantographStartX(sc, i);
    if (sc->run.vehicle) {
        p.base = RO_BASE_BODY;
        p.mountBody = carBody;
        for (int j = 0; j < 3; j++)
            p.mountPoint[j] = sc->vehicle.roofPoint[j];
        p.mountPoint[0] -= i * sc->pantographSpacing;
    } else {
        p.base = RO_BASE_CARRIER;
        p.mountBody = NULL;
    }
    return p;
}

/* The fields the run derives from the keys (kNotSettable), kept consistent in the struct
 * after every default, preset, load and set, so that two scenarios with the same keys are
 * equal in every field. */
static void resolve(rsScenario *sc) {
    roVehicleDef v = rsScenarioVehicleDef(sc, NULL, NULL, NULL);
    sc->vehicle.startX = v.startX;
    sc->vehicle.speed = v.speed;
    for (int i = 0; i < RS_PANTOGRAPHS_MAX; i++) {
        roPantographDef p = rsScenarioPantographDef(sc, i, NULL);
        sc->pantograph[i].base = p.base;
        sc->pantograph[i].startX = p.startX;
        sc->pantograph[i].speed = p.speed;
        memcpy(sc->pantograph[i].mountPoint, p.mountPoint, sizeof p.mountPoint);
    }
    sc->stats.sampleRate = 1.0 / sc->stepper.catenary.h;
    sc->track.fadeStart = trackFadeStart(sc);
    sc->track.fadeLength = sc->irregularity.fadeLength;
}

roStatsDef rsScenarioStatsDef(const rsScenario *sc) {
    roStatsDef s = sc->stats;
    s.sampleRate = 1.0 / sc->stepper.catenary.h;
    return s;
}

/* A library's message with "[section] key: " before it: the key whose library field the
 * message names (the longest match, so that "wrGeometryDef.searchStep" wins over
 * "roVehicleDef.wheelset"), searched in the sections given. */
static void mapMessage(const char *msg, const char *const *sections, int n, char *err,
                       size_t errSize) {
    const Section *bestS = NULL;
    const Key *bestK = NULL;
    size_t bestLen = 0;
    for (int i = 0; i < n; i++) {
        int si = findSection(sections[i]);
        if (si < 0) continue;
        const Section *s = &kSections[si];
        for (int ki = 0; ki < s->count; ki++) {
            const char *f = s->keys[ki].field;
            while (f && *f) {
                const char *bar = strchr(f, '|');
                size_t len = bar ? (size_t)(bar - f) : strlen(f);
                char part[96];
                if (len > 0 && len < sizeof part) {
                    memcpy(part, f, len);
                    part[len] = '\0';
                    for (const char *hit = msg; (hit = strstr(hit, part)) != NULL; hit++) {
                        char next = hit[len];
                        if (!(isalnum((unsigned char)next) || next == '_') && len > bestLen) {
                            bestLen = len;
                            bestS = s;
                            bestK = &s->keys[ki];
                        }
                    }
                }
                f = bar ? bar + 1 : NULL;
            }
        }
    }
    if (bestK)
        setError(err, errSize, "[%s] %s: %s", bestS->name, bestK->key, msg);
    else
        setError(err, errSize, "[%s]: %s", sections[0], msg);
}

/* Every key's value in its range (the struct may have been filled in code). */
static int checkKeys(const rsScenario *sc, char *err, size_t errSize) {
    for (int si = 0; si < NSECTIONS; si++) {
        const Section *s = &kSections[si];
        if (si == findSection("pantograph2") && sc->pantographs < 2) continue;
        for (int ki = 0; ki < s->count; ki++) {
            const Key *k = &s->keys[ki];
            if (k->alias >= 0) continue;
            const void *f = fieldAtC(sc, s, k);
            double v[ANCF_CAT_MAX_DROPPERS];
            int n = 0;
            switch (k->type) {
            case K_DOUBLE:
            case K_AUTO:
                if (k->type == K_AUTO && isnan(*(const double *)f)) break;
                v[n++] = *(const double *)f * k->div;
                break;
            case K_INT:
            case K_BOOL:
                v[n++] = *(const int *)f;
                break;
            case K_ENUM:
                if (*(const int *)f < 0 || *(const int *)f >= enumCount(k)) {
                    char list[256];
                    enumList(k, list, sizeof list);
                    setError(err, errSize, "[%s] %s = %d is not one of %s", s->name, k->key,
                             *(const int *)f, list);
                    return 0;
                }
                break;
            case K_VEC3:
                memcpy(v, f, 3 * sizeof(double));
                n = 3;
                break;
            case K_LIST:
                n = k->countOff != NO_COUNT ? *(const int *)((const char *)sc + k->countOff) : 0;
                if (n < 0 || (size_t)n > k->n) {
                    setError(err, errSize, "[%s] %s: %d values, expected at most %zu", s->name,
                             k->key, n, k->n);
                    return 0;
                }
                memcpy(v, f, (size_t)n * sizeof(double));
                break;
            case K_STRING:
            case K_PATH:
                if (strnlen(f, k->n) == k->n) {
                    setError(err, errSize, "[%s] %s is not NUL-terminated", s->name, k->key);
                    return 0;
                }
                break;
            case K_U64:
                break;
            }
            for (int i = 0; i < n; i++)
                if (!inRange(k, v[i])) {
                    char r[96], t[32];
                    formatRange(k, r, sizeof r);
                    formatDouble(v[i], t, sizeof t);
                    setError(err, errSize, "[%s] %s = %s is out of range, expected %s%s%s", s->name,
                             k->key, t, r, k->unit[0] ? " " : "", k->unit);
                    return 0;
                }
        }
    }
    return 1;
}

static int makeProfile(const rsProfileSource *src, wrProfileKind kind, const char *key,
                       wrProfile **out, char *err, size_t errSize) {
    char sub[RS_ERR_MAX];
    wrStatus st;
    *out = NULL;
    if (!src->file[0]) {
        st = kind == WR_PROFILE_WHEEL ? wrProfileCreateS1002(out, sub, sizeof sub)
                                      : wrProfileCreate60E1(out, sub, sizeof sub);
    } else {
        if (src->read.kind != WR_PROFILE_KIND_FROM_FILE && src->read.kind != kind) {
            setError(err, errSize,
                     "[profiles] %s_kind = %s: the %s profile must be %s or "
                     "from_file",
                     key, kProfileKinds[src->read.kind], key, kProfileKinds[kind]);
            return 0;
        }
        st = wrProfileLoad(src->file, &src->read, out, sub, sizeof sub);
    }
    if (st != WR_OK) {
        *out = NULL;
        setError(err, errSize, "[profiles] %s_file: %s", key, sub);
        return 0;
    }
    if (wrProfileGetKind(*out) != kind) {
        setError(err, errSize, "[profiles] %s_file '%s' holds a %s profile, expected a %s", key,
                 src->file, kProfileKinds[wrProfileGetKind(*out)], kProfileKinds[kind]);
        wrProfileDestroy(*out);
        *out = NULL;
        return 0;
    }
    return 1;
}

int rsScenarioMakeProfiles(const rsScenario *sc, wrProfile **wheel, wrProfile **rail, char *err,
                           size_t errSize) {
    *wheel = *rail = NULL;
    if (!makeProfile(&sc->wheel, WR_PROFILE_WHEEL, "wheel", wheel, err, errSize)) return 0;
    if (!makeProfile(&sc->rail, WR_PROFILE_RAIL, "rail", rail, err, errSize)) {
        wrProfileDestroy(*wheel);
        *wheel = NULL;
        return 0;
    }
    return 1;
}

int rsScenarioMakeTrack(const rsScenario *sc, wrIrregularity **irr, wrTrack **track, char *err,
                        size_t errSize) {
    char sub[RS_ERR_MAX];
    *irr = NULL;
    *track = NULL;
    if (sc->irregularity.enabled) {
        wrStatus st;
        if (sc->irregularity.file[0])
            st = wrIrregularityLoad(sc->irregularity.file, &sc->irregularity.load, irr, sub,
                                    sizeof sub);
        else
            st = wrIrregularityGenerate(&sc->irregularity.def, irr, sub, sizeof sub);
        if (st != WR_OK) {
            *irr = NULL;
            const char *const secs[] = {"irregularity"};
            if (sc->irregularity.file[0])
                setError(err, errSize, "[irregularity] file: %s", sub);
            else
                mapMessage(sub, secs, 1, err, errSize);
            return 0;
        }
    }
    wrTrackDef td = sc->track;
    td.irregularity = *irr;
    td.fadeLength = sc->irregularity.fadeLength;
    td.fadeStart = trackFadeStart(sc);
    if (wrTrackCreate(&td, track, sub, sizeof sub) != WR_OK) {
        *track = NULL;
        wrIrregularityDestroy(*irr);
        *irr = NULL;
        const char *const secs[] = {"track", "irregularity"};
        mapMessage(sub, secs, 2, err, errSize);
        return 0;
    }
    return 1;
}

static int checkVehicle(const rsScenario *sc, char *err, size_t errSize) {
    wrProfile *wheel = NULL, *rail = NULL;
    wrIrregularity *irr = NULL;
    wrTrack *track = NULL;
    char sub[RS_ERR_MAX];
    int ok = rsScenarioMakeProfiles(sc, &wheel, &rail, err, errSize) &&
             rsScenarioMakeTrack(sc, &irr, &track, err, errSize);
    if (ok) {
        roVehicleDef v = rsScenarioVehicleDef(sc, wheel, rail, track);
        if (roVehicleDefValidate(&v, sub, sizeof sub) != RO_OK) {
            const char *const secs[] = {"vehicle", "suspension",   "wheelset", "contact",
                                        "track",   "irregularity", "run"};
            mapMessage(sub, secs, 7, err, errSize);
            ok = 0;
        }
    }
    /* the run within the irregularity's record (a generated one repeats: not beyond it) */
    if (ok && irr) {
        double s0 = wrIrregularityStart(irr), s1 = s0 + wrIrregularityLength(irr);
        double end = leadingWheelsetX(sc) + sc->run.length - sc->track.origin[0];
        if (end > s1) {
            setError(err, errSize,
                     "[run] length = %g m: the leading wheelset would run to s = %g m, beyond the "
                     "irregularity's record [%g, %g] m ([irregularity] length or file)",
                     sc->run.length, end, s0, s1);
            ok = 0;
        }
    }
    wrTrackDestroy(track);
    wrIrregularityDestroy(irr);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
    return ok;
}

int rsScenarioValidate(const rsScenario *sc, char *err, size_t errSize) {
    char sub[RS_ERR_MAX];
    if (!sc) {
        setError(err, errSize, "rsScenarioValidate: NULL scenario");
        return 0;
    }
    if (!checkKeys(sc, err, errSize)) return 0;
    if (ancfCatenaryDefValidate(&sc->catenary, sub, sizeof sub) != ANCF_OK) {
        const char *const secs[] = {"catenary", "contact_wire", "messenger_wire", "droppers"};
        mapMessage(sub, secs, 4, err, errSize);
        return 0;
    }
    if (ancfDynamicsDefValidate(&sc->stepper.catenary, sub, sizeof sub) != ANCF_OK) {
        const char *const secs[] = {"solver"};
        mapMessage(sub, secs, 1, err, errSize);
        return 0;
    }
    double rate = 1.0 / sc->stepper.catenary.h;
    if (!(sc->stats.cutoff >= rate / 200.0 && sc->stats.cutoff < rate / 2.0)) {
        setError(err, errSize,
                 "[statistics] cutoff = %g Hz is out of range, expected [%g, %g) Hz (the macro "
                 "steps' rate / 200 and / 2, [solver] macro_step = %g s)",
                 sc->stats.cutoff, rate / 200.0, rate / 2.0, sc->stepper.catenary.h);
        return 0;
    }
    if (!(sc->stats.sectionEnd > sc->stats.sectionStart)) {
        setError(err, errSize, "[statistics] section_end = %g m is not beyond section_start = %g m",
                 sc->stats.sectionEnd, sc->stats.sectionStart);
        return 0;
    }
    if (sc->output.sampleRate > rate * (1.0 + 1e-12)) {
        setError(err, errSize,
                 "[output] sample_rate = %g Hz is above the macro steps' rate %g Hz ([solver] "
                 "macro_step)",
                 sc->output.sampleRate, rate);
        return 0;
    }
    /* the pantographs: alone (as on a carrier: the car body is the run's), then their runs
     * under the catenary */
    const ancfCatenaryDef *c = &sc->catenary;
    double line = c->spanLength * (c->spanCount + 2 * c->extraSpans);
    const char *const pnames[] = {"pantograph", "pantograph2"};
    for (int i = 0; i < sc->pantographs; i++) {
        roPantographDef p = rsScenarioPantographDef(sc, i, NULL);
        p.base = RO_BASE_CARRIER;
        if (roPantographDefValidate(&p, sub, sizeof sub) != RO_OK) {
            const char *const secs[] = {pnames[i], "run"};
            mapMessage(sub, secs, 2, err, errSize);
            return 0;
        }
        double xr = sc->vehicle.roofPoint[0] - i * sc->pantographSpacing;
        if (sc->run.vehicle && fabs(xr) > 0.5 * sc->vehicle.carBodyLength) {
            setError(err, errSize,
                     "[run] pantograph_spacing = %g m puts pantograph %d at x = %g m of the car "
                     "body, outside its length %g m ([vehicle] car_body_length, roof_point)",
                     sc->pantographSpacing, i + 1, xr, sc->vehicle.carBodyLength);
            return 0;
        }
        double x0 = rsScenarioPantographStartX(sc, i), x1 = x0 + sc->run.length;
        if (x0 < 0.0 || x1 > line) {
            setError(err, errSize,
                     "[run] length = %g m: pantograph %d would run from x = %g m to %g m, outside "
                     "the catenary's [0, %g] m ([run] start_x, pantograph_spacing; [catenary] "
                     "span_count, span_length, extra_spans)",
                     sc->run.length, i + 1, x0, x1, line);
            return 0;
        }
        if (sc->stats.sectionStart < x0 || sc->stats.sectionEnd > x1) {
            setError(err, errSize,
                     "[statistics] section_start = %g m, section_end = %g m: pantograph %d runs "
                     "over [%g, %g] m only, expected the section inside it",
                     sc->stats.sectionStart, sc->stats.sectionEnd, i + 1, x0, x1);
            return 0;
        }
    }
    if (sc->run.vehicle) return checkVehicle(sc, err, errSize);
    return 1;
}
