/* profile_io.c - reading SIMPACK .prw/.prr and plain two-column profile files into a
 * wrProfile (format and conventions in wr_profile.h).  Files are opened, and their units
 * line read, as irregularity.c's (wr_open_text, wr_units_comment in wr_common.c). */
#include "wr_internal.h"
#include "wr_profile.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WR_PROFILE_FILE_DEF_MAGIC 0x50524649 /* "PRFI" */
#define LINE_MAX_ 1024

wrProfileFileDef wrDefaultProfileFileDef(void) {
    wrProfileFileDef d;
    memset(&d, 0, sizeof d);
    d.kind = WR_PROFILE_KIND_FROM_FILE;
    d.lengthScale = 1e-3;
    d.spline = wrDefaultProfileSplineDef();
    d.cookie = WR_PROFILE_FILE_DEF_MAGIC;
    return d;
}

/* The header values of a SIMPACK file (file units). */
typedef struct {
    int type; /* -1 unknown, 0 rail, 1 wheel */
    double shiftY, shiftZ, rotate;
    double bYmin, bYmax, bZmin, bZmax;
    int mirrorY, mirrorZ, inversion;
    double lenF;    /* file units per metre, 0 = not given */
    double angF;    /* file angle units per rad */
    double distMin; /* file units */
    double smooth;
} simpackHeader;

typedef struct {
    double *y, *z;
    int *line;
    size_t n, cap;
} pointList;

static int pushPoint(pointList *l, double y, double z, int line) {
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 256;
        double *ny = realloc(l->y, cap * sizeof *ny);
        if (!ny) return 0;
        l->y = ny;
        double *nz = realloc(l->z, cap * sizeof *nz);
        if (!nz) return 0;
        l->z = nz;
        int *nl = realloc(l->line, cap * sizeof *nl);
        if (!nl) return 0;
        l->line = nl;
        l->cap = cap;
    }
    l->y[l->n] = y;
    l->z[l->n] = z;
    l->line[l->n] = line;
    l->n++;
    return 1;
}

/* Cuts a comment starting with any char of `marks` outside single quotes; trims. */
static char *stripLine(char *s, const char *marks) {
    int quoted = 0;
    for (char *c = s; *c; c++) {
        if (*c == '\'')
            quoted = !quoted;
        else if (!quoted && strchr(marks, *c)) {
            *c = '\0';
            break;
        }
    }
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

/* Parses one finite number filling the whole token; 0 on failure. */
static int parseNumber(const char *tok, double *v) {
    char *end;
    errno = 0;
    *v = strtod(tok, &end);
    while (isspace((unsigned char)*end))
        end++;
    return end != tok && *end == '\0' && errno != ERANGE;
}

/* Reads "y z [...]" of a point line: 1 ok, 0 malformed, -1 non-finite. */
static int parsePointLine(char *s, double *y, double *z) {
    char *save = NULL;
    char *a = strtok_r(s, " \t,;", &save);
    char *b = a ? strtok_r(NULL, " \t,;", &save) : NULL;
    if (!a || !b) return 0;
    if (!parseNumber(a, y) || !parseNumber(b, z)) return 0;
    if (!isfinite(*y) || !isfinite(*z)) return -1;
    return 1;
}

static const char *baseName(const char *path) {
    const char *b = strrchr(path, '/');
    return b ? b + 1 : path;
}

wrStatus wrProfileLoad(const char *path, const wrProfileFileDef *def, wrProfile **out, char *err,
                       size_t errSize) {
    if (!path || !out) {
        wr_set_error(err, errSize, "wrProfileLoad: NULL argument");
        return WR_EINVAL;
    }
    *out = NULL;
    if (!wr_check_cookie(def ? &def->cookie : NULL, WR_PROFILE_FILE_DEF_MAGIC, "wrProfileFileDef",
                         "wrDefaultProfileFileDef", err, errSize))
        return WR_EINVAL;
    wrProfileFileDef d = *def;
    if (!wr_check_range("wrProfileFileDef.lengthScale", d.lengthScale, 0.0, WR_OPEN, INFINITY,
                        WR_OPEN, err, errSize))
        return WR_EINVAL;
    if (d.kind != WR_PROFILE_WHEEL && d.kind != WR_PROFILE_RAIL &&
        d.kind != WR_PROFILE_KIND_FROM_FILE) {
        wr_set_error(err, errSize,
                     "wrProfileFileDef.kind = %d, expected WR_PROFILE_WHEEL, WR_PROFILE_RAIL or "
                     "WR_PROFILE_KIND_FROM_FILE",
                     (int)d.kind);
        return WR_EINVAL;
    }
    if (!wr_profile_spline_def_check(&d.spline, "wrProfileFileDef.spline", err, errSize))
        return WR_EINVAL;
    if (!wr_check_range("wrProfileFileDef.railCant", d.railCant, -0.1, WR_CLOSED, 0.1, WR_CLOSED,
                        err, errSize))
        return WR_EINVAL;
    if (d.kind == WR_PROFILE_WHEEL && d.railCant != 0.0) {
        wr_set_error(err, errSize,
                     "wrProfileFileDef.railCant = %g applies to rail profiles only, expected 0 "
                     "for a wheel",
                     d.railCant);
        return WR_EINVAL;
    }
    FILE *f;
    wrStatus st = wr_open_text(path, "a profile file",
                               "a SIMPACK profile or lines 'y z' (wr_profile.h)", &f, err, errSize);
    if (st != WR_OK) return st;

    simpackHeader h = {-1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0.0, 1.0, 0.0, 0.0};
    pointList pts = {NULL, NULL, NULL, 0, 0};
    char buf[LINE_MAX_];
    int lineNo = 0, simpack = 0, inPoints = 0, pointsEnded = 0, inHeader = 0;
    int headerLine = 0, splineLine = 0, pointLine = 0; /* where an open block began, 0 = closed */
    double plainUnit = 0.0;
    int unitLine = 0, distMinLine = 0;
    while (fgets(buf, sizeof buf, f)) {
        lineNo++;
        if (!strchr(buf, '\n') && !feof(f)) {
            wr_set_error(err, errSize, "%s:%d: line longer than %d characters", path, lineNo,
                         LINE_MAX_ - 2);
            st = WR_EFORMAT;
            goto done;
        }
        /* a plain file's "# units: mm" line is a comment: look for it before stripping */
        if (!simpack) {
            const char *t = buf;
            while (isspace((unsigned char)*t))
                t++;
            if (*t == '#' || *t == '!') {
                int u = wr_units_comment(t, path, lineNo, &plainUnit, err, errSize);
                if (u < 0) {
                    st = WR_EFORMAT;
                    goto done;
                }
                if (u > 0) unitLine = lineNo;
            }
        }
        char *s = stripLine(buf, simpack || inPoints ? "!" : "!#");
        if (!*s) continue;
        if (strcmp(s, "header.begin") == 0) {
            simpack = 1;
            inHeader = 1;
            headerLine = lineNo;
            continue;
        }
        if (strcmp(s, "spline.begin") == 0) {
            simpack = 1;
            inHeader = 0;
            headerLine = 0;
            splineLine = lineNo;
            continue;
        }
        if (strcmp(s, "header.end") == 0) {
            inHeader = 0;
            headerLine = 0;
            continue;
        }
        if (strcmp(s, "spline.end") == 0) {
            splineLine = 0;
            continue;
        }
        if (strcmp(s, "point.begin") == 0) {
            simpack = 1;
            inPoints = 1;
            pointLine = lineNo;
            continue;
        }
        if (strcmp(s, "point.end") == 0) {
            inPoints = 0;
            pointsEnded = 1;
            pointLine = 0;
            continue;
        }
        if (simpack && !inPoints) {
            char *eq = strchr(s, '=');
            if (!eq) {
                if (pointsEnded) continue;
                wr_set_error(err, errSize,
                             "%s:%d: expected 'key = value' in the SIMPACK header, got '%s'", path,
                             lineNo, s);
                st = WR_EFORMAT;
                goto done;
            }
            *eq = '\0';
            char *key = stripLine(s, "");
            char *val = stripLine(eq + 1, "");
            double v = 0.0;
            int isNum = parseNumber(val, &v);
            struct {
                const char *k;
                double *dst;
            } dk[] = {{"shift.y", &h.shiftY},      {"shift.z", &h.shiftZ},
                      {"rotate", &h.rotate},       {"bound.y.min", &h.bYmin},
                      {"bound.y.max", &h.bYmax},   {"bound.z.min", &h.bZmin},
                      {"bound.z.max", &h.bZmax},   {"units.len.f", &h.lenF},
                      {"units.ang.f", &h.angF},    {"point.dist.min", &h.distMin},
                      {"approx.smooth", &h.smooth}};
            struct {
                const char *k;
                int *dst;
            } ik[] = {{"type", &h.type},
                      {"mirror.y", &h.mirrorY},
                      {"mirror.z", &h.mirrorZ},
                      {"inversion", &h.inversion}};
            int known = 0;
            for (size_t i = 0; i < sizeof dk / sizeof dk[0]; i++) {
                if (strcmp(key, dk[i].k) != 0) continue;
                known = 1;
                if (!isNum || !isfinite(v)) {
                    wr_set_error(err, errSize, "%s:%d: %s = '%s' is not a finite number", path,
                                 lineNo, key, val);
                    st = WR_EFORMAT;
                    goto done;
                }
                *dk[i].dst = v;
                if (dk[i].dst == &h.distMin) distMinLine = lineNo;
            }
            for (size_t i = 0; i < sizeof ik / sizeof ik[0]; i++) {
                if (strcmp(key, ik[i].k) != 0) continue;
                /* `type` of the header is wheel/rail; spline.type is the data file's type */
                if (i == 0 && !inHeader) {
                    known = 1;
                    continue;
                }
                known = 1;
                if (!isNum || (v != 0.0 && v != 1.0)) {
                    wr_set_error(err, errSize, "%s:%d: %s = '%s', expected 0 or 1", path, lineNo,
                                 key, val);
                    st = WR_EFORMAT;
                    goto done;
                }
                *ik[i].dst = (int)v;
            }
            if (!known && strcmp(key, "units.len") == 0) {
                char name[32] = "";
                sscanf(val, " '%31[^']'", name);
                double fct;
                if (!wr_length_unit(name, &fct)) {
                    wr_set_error(err, errSize,
                                 "%s:%d: units.len = %s is an unknown length unit, expected "
                                 "one of " WR_LENGTH_UNITS,
                                 path, lineNo, val);
                    st = WR_EFORMAT;
                    goto done;
                }
                if (h.lenF == 0.0) h.lenF = fct;
            }
            if (strcmp(key, "units.len.f") == 0 && !(v > 0.0)) {
                wr_set_error(
                    err, errSize,
                    "%s:%d: units.len.f = %s, expected a positive factor (file units per metre)",
                    path, lineNo, val);
                st = WR_EFORMAT;
                goto done;
            }
            continue; /* other keys (version, file, comment, ...) carry no geometry */
        }
        /* a point line (SIMPACK point block or plain file) */
        double y, z;
        int rc = parsePointLine(s, &y, &z);
        if (rc == 0) {
            wr_set_error(err, errSize, "%s:%d: expected two numbers 'y z', got '%s'", path, lineNo,
                         s);
            st = WR_EFORMAT;
            goto done;
        }
        if (rc < 0) {
            wr_set_error(err, errSize, "%s:%d: the point is not finite (NaN or infinity)", path,
                         lineNo);
            st = WR_EFORMAT;
            goto done;
        }
        if (!pushPoint(&pts, y, z, lineNo)) {
            wr_set_error(err, errSize, "%s: out of memory", path);
            st = WR_ENOMEM;
            goto done;
        }
    }
    if (ferror(f)) {
        wr_set_error(err, errSize, "%s: read error after line %d (%s)", path, lineNo,
                     strerror(errno));
        st = WR_EIO;
        goto done;
    }
    /* a SIMPACK file must close what it opens: a file cut short is not a partial profile */
    if (pointLine || splineLine || headerLine) {
        const char *block = pointLine ? "point" : splineLine ? "spline" : "header";
        wr_set_error(err, errSize,
                     "%s:%d: the file ends inside the %s block opened at line %d (no %s.end): "
                     "truncated?",
                     path, lineNo, block,
                     pointLine    ? pointLine
                     : splineLine ? splineLine
                                  : headerLine,
                     block);
        st = WR_EFORMAT;
        goto done;
    }
    if (pts.n == 0) {
        wr_set_error(err, errSize, "%s:%d: no profile points in the file", path, lineNo);
        st = WR_EFORMAT;
        goto done;
    }

    /* kind and units */
    wrProfileKind kind = d.kind;
    if (kind == WR_PROFILE_KIND_FROM_FILE) {
        if (!simpack || h.type < 0) {
            wr_set_error(err, errSize,
                         "%s: the file does not say whether it is a wheel or a rail (no SIMPACK "
                         "'type'): set wrProfileFileDef.kind",
                         path);
            st = WR_EINVAL;
            goto done;
        }
        kind = h.type == 1 ? WR_PROFILE_WHEEL : WR_PROFILE_RAIL;
    } else if (simpack && h.type >= 0 && (h.type == 1) != (kind == WR_PROFILE_WHEEL)) {
        wr_set_error(err, errSize,
                     "%s: the header says type = %d (%s profile), but a %s profile was asked for",
                     path, h.type, h.type == 1 ? "a wheel" : "a rail",
                     kind == WR_PROFILE_WHEEL ? "wheel" : "rail");
        st = WR_EFORMAT;
        goto done;
    }
    if (h.smooth != 0.0) {
        wr_set_error(err, errSize,
                     "%s: approx.smooth = %g: smoothing splines are not implemented, expected 0",
                     path, h.smooth);
        st = WR_EFORMAT;
        goto done;
    }
    if (!(h.angF > 0.0)) {
        wr_set_error(err, errSize, "%s: units.ang.f = %g, expected a positive factor", path,
                     h.angF);
        st = WR_EFORMAT;
        goto done;
    }
    if (kind == WR_PROFILE_WHEEL && d.railCant != 0.0) {
        wr_set_error(err, errSize,
                     "%s: wrProfileFileDef.railCant = %g applies to rail profiles only, and the "
                     "file's header says it is a wheel",
                     path, d.railCant);
        st = WR_EINVAL;
        goto done;
    }
    double cc = cos(d.railCant), sc = sin(d.railCant);
    double toM = d.lengthScale;
    if (simpack && h.lenF > 0.0) toM = 1.0 / h.lenF;
    if (!simpack && unitLine) toM = 1.0 / plainUnit;

    /* SIMPACK's transformations in their numbered order: shift, rotate, bounds, mirror */
    double ca = cos(h.rotate / h.angF), sa = sin(h.rotate / h.angF);
    size_t m = 0;
    for (size_t i = 0; i < pts.n; i++) {
        double y = pts.y[i] + h.shiftY, z = pts.z[i] + h.shiftZ;
        if (h.rotate != 0.0) {
            double yr = y * ca - z * sa, zr = y * sa + z * ca;
            y = yr;
            z = zr;
        }
        if (h.bYmin < h.bYmax && (y < h.bYmin || y > h.bYmax)) continue;
        if (h.bZmin < h.bZmax && (z < h.bZmin || z > h.bZmax)) continue;
        if (h.mirrorY) y = -y;
        if (h.mirrorZ) z = -z;
        if (d.mirrorY) y = -y;
        if (d.mirrorZ) z = -z;
        if (d.railCant != 0.0) { /* turned back by the cant already in the file */
            double yr = y * cc - z * sc, zr = y * sc + z * cc;
            y = yr;
            z = zr;
        }
        if (!isfinite(y * toM) || !isfinite(z * toM)) {
            wr_set_error(err, errSize,
                         "%s:%d: the point is not finite after the header's shift, rotation and "
                         "units (y = %g, z = %g m)",
                         path, pts.line[i], y * toM, z * toM);
            st = WR_EFORMAT;
            goto done;
        }
        pts.y[m] = y * toM;
        pts.z[m] = z * toM;
        pts.line[m] = pts.line[i];
        m++;
    }
    pts.n = m;
    /* the inversion flag only reverses the order; wrProfileCreateFromPoints accepts
       either direction, so only the monotonicity check below depends on it */
    if (pts.n < 4) {
        wr_set_error(err, errSize, "%s: %zu points inside the bounds, expected at least 4", path,
                     pts.n);
        st = WR_EFORMAT;
        goto done;
    }
    /* collapse runs of equal y to the point the other body sees */
    {
        size_t k = 0;
        for (size_t i = 0; i < pts.n; i++) {
            if (k > 0 && pts.y[i] == pts.y[k - 1]) {
                int better =
                    kind == WR_PROFILE_RAIL ? pts.z[i] < pts.z[k - 1] : pts.z[i] > pts.z[k - 1];
                if (better) {
                    pts.z[k - 1] = pts.z[i];
                    pts.line[k - 1] = pts.line[i];
                }
                continue;
            }
            pts.y[k] = pts.y[i];
            pts.z[k] = pts.z[i];
            pts.line[k] = pts.line[i];
            k++;
        }
        pts.n = k;
    }
    if (pts.n < 4) {
        wr_set_error(err, errSize, "%s: fewer than 4 distinct lateral positions", path);
        st = WR_EFORMAT;
        goto done;
    }
    /* plausibility of the size: a wrong length unit scales the profile by 10 .. 1000 */
    {
        double yLo = pts.y[0], yHi = pts.y[0], zLo = pts.z[0], zHi = pts.z[0];
        for (size_t i = 1; i < pts.n; i++) {
            yLo = fmin(yLo, pts.y[i]);
            yHi = fmax(yHi, pts.y[i]);
            zLo = fmin(zLo, pts.z[i]);
            zHi = fmax(zHi, pts.z[i]);
        }
        double hMax =
            kind == WR_PROFILE_WHEEL ? WR_PROFILE_WHEEL_HEIGHT_MAX : WR_PROFILE_RAIL_HEIGHT_MAX;
        double width = yHi - yLo, height = zHi - zLo;
        if (!(width >= WR_PROFILE_WIDTH_MIN && width <= WR_PROFILE_WIDTH_MAX) ||
            !(height <= hMax)) {
            wr_set_error(err, errSize,
                         "%s: implausible %s profile: %g m wide and %g m high, expected a width "
                         "in [%g, %g] m and a height of at most %g m (units? %g m per file unit "
                         "were used)",
                         path, kind == WR_PROFILE_WHEEL ? "wheel" : "rail", width, height,
                         WR_PROFILE_WIDTH_MIN, WR_PROFILE_WIDTH_MAX, hMax, toM);
            st = WR_EFORMAT;
            goto done;
        }
    }
    int dir = pts.y[1] > pts.y[0] ? 1 : -1;
    for (size_t i = 2; i < pts.n; i++) {
        if ((pts.y[i] - pts.y[i - 1]) * dir < 0.0) {
            wr_set_error(
                err, errSize,
                "%s:%d: the profile is not monotonic in y: y = %.6g after %.6g (file units) "
                "reverses the direction of the previous points",
                path, pts.line[i], pts.y[i] / toM, pts.y[i - 1] / toM);
            st = WR_EFORMAT;
            goto done;
        }
    }
    wrProfileSplineDef sd = d.spline;
    if (distMinLine && !(h.distMin * toM >= 0.0 && h.distMin * toM <= 1e-3)) {
        wr_set_error(err, errSize,
                     "%s:%d: point.dist.min = %g m is out of range, expected [0, 0.001] m (the "
                     "range of wrProfileSplineDef.minSpacing)",
                     path, distMinLine, h.distMin * toM);
        st = WR_EFORMAT;
        goto done;
    }
    if (h.distMin * toM > sd.minSpacing) sd.minSpacing = h.distMin * toM;
    /* the def is checked and the points come from the file: what the spline still refuses
       (too few points left after the minSpacing thinning) is the file's content */
    st = wr_profile_from_points(path, &sd, kind, pts.y, pts.z, pts.n, out, err, errSize);
    if (st == WR_EINVAL) st = WR_EFORMAT;
    if (st != WR_OK) goto done;
    wr_profile_set_name(*out, baseName(path));
    if (kind == WR_PROFILE_RAIL) {
        double tilt = wrProfileRailTilt(*out);
        if (tilt == tilt && fabs(tilt) > WR_PROFILE_TILT_MAX)
            wr_profile_add_warning(*out, WR_WARN_RAIL_TILTED);
    }

done:
    fclose(f);
    free(pts.y);
    free(pts.z);
    free(pts.line);
    return st;
}
