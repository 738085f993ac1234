/* wr_common.c - status and warning names, the error-message and range-check helpers and
 * the cookie check of the wheel-rail library (wr_internal.h). */
#include "wr_common.h"
#include "wr_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

const char *wrStatusName(wrStatus s) {
    switch (s) {
    case WR_OK:
        return "WR_OK";
    case WR_EINVAL:
        return "WR_EINVAL";
    case WR_ENOMEM:
        return "WR_ENOMEM";
    case WR_EIO:
        return "WR_EIO";
    case WR_EFORMAT:
        return "WR_EFORMAT";
    case WR_ENOCONV:
        return "WR_ENOCONV";
    case WR_ENAN:
        return "WR_ENAN";
    case WR_ENOCONTACT:
        return "WR_ENOCONTACT";
    }
    return "WR_UNKNOWN";
}

const char *wrWarningName(wrWarning w) {
    switch (w) {
    case WR_WARN_ZONES_DROPPED:
        return "WR_WARN_ZONES_DROPPED";
    case WR_WARN_YAW_BEYOND_SECOND_ORDER:
        return "WR_WARN_YAW_BEYOND_SECOND_ORDER";
    case WR_WARN_CREEP_BEYOND_FRICTION:
        return "WR_WARN_CREEP_BEYOND_FRICTION";
    case WR_WARN_RAIL_TILTED:
        return "WR_WARN_RAIL_TILTED";
    case WR_WARN_COUNT:
        break;
    }
    return "WR_WARN_UNKNOWN";
}

void wr_set_error(char *err, size_t errSize, const char *fmt, ...) {
    if (!err || errSize == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errSize, fmt, ap);
    va_end(ap);
}

/* wr_check_range's out-of-line part: the same tests, and the message of the failed one. */
int wr_range_error(const char *name, double v, double lo, int loEnd, double hi, int hiEnd,
                   char *err, size_t errSize) {
    if (!isfinite(v)) {
        wr_set_error(err, errSize, "%s = %g is not a finite number", name, v);
        return 0;
    }
    int okLo = loEnd == WR_OPEN ? v > lo : v >= lo;
    int okHi = hiEnd == WR_OPEN ? v < hi : v <= hi;
    if (okLo && okHi) return 1;
    wr_set_error(err, errSize, "%s = %g is out of range, expected %s%g, %g%s", name, v,
                 loEnd == WR_OPEN ? "(" : "[", lo, hi, hiEnd == WR_OPEN ? ")" : "]");
    return 0;
}

int wr_check_int(const char *name, int v, int lo, int hi, char *err, size_t errSize) {
    if (v >= lo && v <= hi) return 1;
    wr_set_error(err, errSize, "%s = %d is out of range, expected [%d, %d]", name, v, lo, hi);
    return 0;
}

int wr_check_cookie(const int *cookie, int magic, const char *typeName, const char *defaultName,
                    char *err, size_t errSize) {
    if (cookie && *cookie == magic) return 1;
    if (!cookie)
        wr_set_error(err, errSize, "%s is NULL, expected one made by %s()", typeName, defaultName);
    else
        wr_set_error(err, errSize, "%s was not made by %s()", typeName, defaultName);
    return 0;
}

/* The first byte that no text file holds (a control character other than tab, line feed,
 * carriage return, vertical tab and form feed; NUL included) and its line; 0 when none.
 * *bytes: how many bytes were read (all of them when none is binary).  Leaves f rewound. */
static int findBinary(FILE *f, int *line, int *byte, size_t *bytes) {
    unsigned char chunk[4096];
    size_t got;
    int ln = 1, found = 0;
    *bytes = 0;
    while (!found && (got = fread(chunk, 1, sizeof chunk, f)) > 0) {
        *bytes += got;
        for (size_t i = 0; i < got; i++) {
            unsigned c = chunk[i];
            if (c == '\n') {
                ln++;
            } else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') ||
                       c == 0x7f) {
                *line = ln;
                *byte = (int)c;
                found = 1;
                break;
            }
        }
    }
    rewind(f);
    return found;
}

wrStatus wr_open_text(const char *path, const char *what, const char *form, FILE **f, char *err,
                      size_t errSize) {
    *f = NULL;
    struct stat sb;
    if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) {
        wr_set_error(err, errSize, "%s: is a directory, expected %s", path, what);
        return WR_EIO;
    }
    FILE *in = fopen(path, "r");
    if (!in) {
        wr_set_error(err, errSize, "%s: cannot open (%s)", path, strerror(errno));
        return WR_EIO;
    }
    int line = 0, byte = 0;
    size_t bytes = 0;
    if (findBinary(in, &line, &byte, &bytes)) {
        wr_set_error(err, errSize,
                     "%s:%d: not %s: it holds binary data (byte 0x%02x), expected text", path, line,
                     what, byte);
        fclose(in);
        return WR_EFORMAT;
    }
    if (bytes == 0) {
        wr_set_error(err, errSize, "%s: empty file, expected %s", path, form);
        fclose(in);
        return WR_EFORMAT;
    }
    *f = in;
    return WR_OK;
}

int wr_length_unit(const char *name, double *perMetre) {
    static const struct {
        const char *name;
        double perMetre;
    } unit[] = {{"mm", 1000.0}, {"cm", 100.0}, {"dm", 10.0}, {"m", 1.0}, {"in", 1.0 / 0.0254}};
    for (size_t i = 0; i < sizeof unit / sizeof unit[0]; i++)
        if (strcmp(name, unit[i].name) == 0) {
            *perMetre = unit[i].perMetre;
            return 1;
        }
    return 0;
}

int wr_units_comment(const char *comment, const char *path, int line, double *perMetre, char *err,
                     size_t errSize) {
    const char *p = comment;
    while (*p == '#' || *p == '!' || *p == ' ' || *p == '\t')
        p++;
    if (strncmp(p, "units", 5) != 0) return 0;
    p += 5;
    while (*p == ' ' || *p == '\t')
        p++;
    if (*p != ':' && *p != '=') return 0;
    p++;
    while (*p == ' ' || *p == '\t')
        p++;
    char name[32];
    size_t n = 0;
    while (p[n] && !isspace((unsigned char)p[n]) && n < sizeof name - 1) {
        name[n] = p[n];
        n++;
    }
    name[n] = '\0';
    if (wr_length_unit(name, perMetre)) return 1;
    wr_set_error(err, errSize,
                 "%s:%d: unknown length unit '%s' in the units line, expected " WR_LENGTH_UNITS,
                 path, line, name);
    return -1;
}
