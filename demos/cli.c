/* cli.c - the shared option parsing, number parsing, clock and timer of the programs in
 * demos/ (see cli.h).  Built on glibc's getopt_long in its "+:" mode: parsing stops at the
 * first positional argument (none of the programs takes one, so it is an error), and a
 * missing value is reported as ':' rather than printed by getopt itself (opterr = 0: every
 * message is ours, in one form). */
#include "cli.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* getopt_long returns CLI_VAL_BASE + index for the option of that index. */
#define CLI_VAL_BASE 256

void cliParserInit(cliParser *p, const char *program, void (*usage)(FILE *f),
                   const cliOption *options, int count, int argc, char **argv) {
    memset(p, 0, sizeof *p);
    p->program = program;
    p->usage = usage;
    p->options = options;
    p->count = count < CLI_MAX_OPTIONS ? count : CLI_MAX_OPTIONS;
    p->argc = argc;
    p->argv = argv;
    for (int i = 0; i < p->count; i++) {
        p->longopts[i].name = options[i].name;
        p->longopts[i].has_arg = options[i].hasValue ? required_argument : no_argument;
        p->longopts[i].flag = NULL;
        p->longopts[i].val = CLI_VAL_BASE + i;
    }
    p->longopts[p->count].name = "help";
    p->longopts[p->count].has_arg = no_argument;
    p->longopts[p->count].val = 'h';
    /* the terminating zero entry is longopts[count + 1], cleared by the memset */
    optind = 1;
    opterr = 0;
}

static void vmessage(const cliParser *p, const char *fmt, va_list ap) {
    fprintf(stderr, "%s: ", p->program);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, " (see %s --help)\n", p->program);
}

static int parserError(const cliParser *p, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

static int parserError(const cliParser *p, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vmessage(p, fmt, ap);
    va_end(ap);
    return CLI_ERROR;
}

int cliUsageError(const cliParser *p, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vmessage(p, fmt, ap);
    va_end(ap);
    return CLI_EXIT_USAGE;
}

/* The name written in an argument "--name" or "--name=value", as length and start. */
static const char *writtenName(const char *arg, int *len) {
    const char *s = arg + 2, *eq = strchr(s, '=');
    *len = eq ? (int)(eq - s) : (int)strlen(s);
    return s;
}

/* 1 when text starts as a number (so "-1e-3" is a value, "--out" and "-x" are not). */
static int startsAsNumber(const char *text) {
    char *end = NULL;
    (void)strtod(text, &end);
    return end != text;
}

int cliParserNext(cliParser *p, const char **value) {
    *value = NULL;
    int before = optind, index = -1;
    int c = getopt_long(p->argc, p->argv, "+:h", p->longopts, &index);
    if (c == -1) {
        if (optind >= p->argc) return CLI_END;
        const char *prev = optind > 1 ? p->argv[optind - 1] : "";
        for (int i = 0; i < p->count; i++)
            if (!p->options[i].hasValue && !strncmp(prev, "--", 2) &&
                !strcmp(prev + 2, p->options[i].name))
                return parserError(p, "unexpected argument '%s' (--%s takes no value)",
                                   p->argv[optind], p->options[i].name);
        return parserError(p, "unexpected argument '%s' (the program takes options only)",
                           p->argv[optind]);
    }
    const char *arg = before < p->argc ? p->argv[before] : "";
    int isLong = !strncmp(arg, "--", 2), len = 0;
    const char *name = isLong ? writtenName(arg, &len) : arg;
    /* the option getopt_long recognised (also when it then found a value missing or extra) */
    int known = c == '?' || c == ':' ? optopt : c;
    const char *full = known == 'h'            ? "help"
                       : known >= CLI_VAL_BASE ? p->options[known - CLI_VAL_BASE].name
                                               : NULL;
    /* getopt_long accepts unique abbreviations; a program's options are written in full */
    if (isLong && (!full || (int)strlen(full) != len || strncmp(full, name, (size_t)len))) {
        if (full)
            return parserError(p, "unknown option --%.*s (did you mean --%s?)", len, name, full);
        return parserError(p, "unknown option --%.*s", len, name);
    }
    if (!full) return parserError(p, "unknown option -%c", optopt);
    if (c == '?') return parserError(p, "option --%s takes no value", full);
    if (c == ':') return parserError(p, "option --%s needs a value", full);
    if (c == 'h') {
        p->usage(stdout);
        cliPrintExitCodes(stdout);
        return CLI_HELP;
    }
    int i = c - CLI_VAL_BASE;
    if (p->options[i].hasValue) {
        if (!*optarg) return parserError(p, "option --%s needs a value, got ''", full);
        if (optarg[0] == '-' && !startsAsNumber(optarg))
            return parserError(p, "option --%s needs a value (got the option '%s')", full, optarg);
    }
    if (p->given[i] && p->options[i].hasValue != CLI_VALUE_REPEATED)
        return parserError(p, "option --%s is given twice", full);
    p->given[i] = 1;
    *value = optarg;
    return i;
}

int cliExitCode(int next) { return next == CLI_HELP ? CLI_EXIT_OK : CLI_EXIT_USAGE; }

int cliGiven(const cliParser *p, int option) {
    return option >= 0 && option < p->count && p->given[option];
}

int cliConflicts(const cliParser *p, int a, int b, const char *why) {
    if (!cliGiven(p, a) || !cliGiven(p, b)) return 0;
    cliUsageError(p, "--%s and --%s cannot be used together: %s", p->options[a].name,
                  p->options[b].name, why);
    return 1;
}

int cliRequires(const cliParser *p, int a, int b, const char *why) {
    if (!cliGiven(p, a) || cliGiven(p, b)) return 0;
    cliUsageError(p, "--%s needs --%s: %s", p->options[a].name, p->options[b].name, why);
    return 1;
}

/* "[lo, hi]" with the brackets of the bounds. */
static void rangeText(char *buf, size_t size, double lo, double hi, cliBounds b) {
    snprintf(buf, size, "%s%g, %g%s", (b & CLI_OPEN_LO) ? "(" : "[", lo, hi,
             (b & CLI_OPEN_HI) ? ")" : "]");
}

int cliParseNumber(const cliParser *p, int option, const char *text, double lo, double hi,
                   cliBounds bounds, double *out) {
    const char *name = p->options[option].name;
    char range[96];
    rangeText(range, sizeof range, lo, hi, bounds);
    if (!text || !*text || isspace((unsigned char)text[0])) {
        cliUsageError(p, "--%s '%s' is not a number, expected a number in %s", name,
                      text ? text : "", range);
        return 0;
    }
    char *end = NULL;
    errno = 0;
    double x = strtod(text, &end);
    int rangeErr = errno == ERANGE;
    if (end == text || *end) {
        cliUsageError(p, "--%s '%s' is not a number, expected a number in %s", name, text, range);
        return 0;
    }
    if (!isfinite(x) && !rangeErr) {
        cliUsageError(p, "--%s '%s' is not a finite number, expected a number in %s", name, text,
                      range);
        return 0;
    }
    if (rangeErr && fabs(x) < 1.0) { /* underflow: to 0 or to a subnormal */
        cliUsageError(p,
                      "--%s '%s' underflows (below the smallest normal double), expected a "
                      "number in %s",
                      name, text, range);
        return 0;
    }
    int loOk = (bounds & CLI_OPEN_LO) ? x > lo : x >= lo;
    int hiOk = (bounds & CLI_OPEN_HI) ? x < hi : x <= hi;
    if (rangeErr || !loOk || !hiOk) {
        cliUsageError(p, "--%s %s is out of range, expected %s", name, text, range);
        return 0;
    }
    *out = x;
    return 1;
}

int cliParseInt(const cliParser *p, int option, const char *text, int lo, int hi, int *out) {
    const char *name = p->options[option].name;
    const char *s = text ? text : "";
    int digits = *s != 0;
    for (const char *c = (*s == '-' || *s == '+') ? s + 1 : s; digits && *c; c++)
        digits = isdigit((unsigned char)*c) != 0;
    if (!digits || ((*s == '-' || *s == '+') && !s[1])) {
        cliUsageError(p, "--%s '%s' is not a whole number, expected a whole number in [%d, %d]",
                      name, s, lo, hi);
        return 0;
    }
    errno = 0;
    long x = strtol(s, NULL, 10);
    if (errno == ERANGE || x < lo || x > hi) {
        cliUsageError(p, "--%s %s is out of range, expected a whole number in [%d, %d]", name, s,
                      lo, hi);
        return 0;
    }
    *out = (int)x;
    return 1;
}

int cliParseChoice(const cliParser *p, int option, const char *text, const char *const *choices,
                   int n, int *out) {
    for (int i = 0; i < n; i++)
        if (text && !strcmp(text, choices[i])) {
            *out = i;
            return 1;
        }
    char list[512] = "";
    size_t used = 0;
    for (int i = 0; i < n && used < sizeof list; i++)
        used +=
            (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", choices[i]);
    cliUsageError(p, "--%s '%s' is not one of %s", p->options[option].name, text ? text : "", list);
    return 0;
}

void cliPrintExitCodes(FILE *f) {
    fprintf(f, "Exit status: 0 success; 1 the computation failed (a solver or model error, or\n"
               "writing the results); 2 bad usage or bad input (options, files): the message on\n"
               "stderr names the option.  Options are written in full; each may be given once.\n");
}

int cliFinishOutput(const char *program, int rc) {
    int flushed = fflush(stdout) == 0, why = errno;
    if (flushed && !ferror(stdout)) return rc;
    if (flushed) /* an earlier write failed; its errno is gone */
        fprintf(stderr, "%s: writing the results to stdout failed\n", program);
    else
        fprintf(stderr, "%s: writing the results to stdout failed: %s\n", program, strerror(why));
    return CLI_EXIT_FAILED;
}

/* ---- partial output removed on a signal ---- */

static const int kCleanupSignals[3] = {SIGINT, SIGTERM, SIGHUP};
static char gCleanupPath[CLI_CLEANUP_MAX][CLI_CLEANUP_PATH];
static volatile sig_atomic_t gCleanupFolder[CLI_CLEANUP_MAX];
static volatile sig_atomic_t gCleanupCount; /* an entry is complete before it is counted */
static volatile sig_atomic_t gCleanupChild; /* a pid_t */
static char gCleanupText[8192];
static volatile sig_atomic_t gCleanupTextLength;
/* The dispositions the handler replaced, restored when the paths are forgotten: a signal
 * ignored at the start (nohup, a shell's background job) is left ignored, and a forked
 * child that calls cliCleanupForget passes the inherited dispositions on to what it runs. */
static struct sigaction gCleanupBefore[3];
static int gCleanupInstalled[3];

_Static_assert(sizeof(pid_t) <= sizeof(sig_atomic_t), "a pid fits in a sig_atomic_t");
_Static_assert(sizeof gCleanupText <= SIG_ATOMIC_MAX, "the message length fits");

/* Blocks the three signals, keeping the earlier mask in *old (restored with SIG_SETMASK). */
static void holdSignals(int how, sigset_t *old) {
    sigset_t s;
    sigemptyset(&s);
    for (int i = 0; i < 3; i++)
        sigaddset(&s, kCleanupSignals[i]);
    sigprocmask(how, &s, old);
}

void cliSignalsHold(int hold) { holdSignals(hold ? SIG_BLOCK : SIG_UNBLOCK, NULL); }

static void removeRegistered(void) {
    pid_t child = (pid_t)gCleanupChild;
    if (child > 0) {
        kill(child, SIGTERM);
        while (waitpid(child, NULL, 0) < 0 && errno == EINTR)
            ;
    }
    for (int i = 0; i < gCleanupCount; i++) {
        if (gCleanupFolder[i])
            rmdir(gCleanupPath[i]);
        else
            unlink(gCleanupPath[i]);
    }
}

/* Installs the handler on each of the signals that is not ignored, keeping the earlier
 * dispositions.  Called with the signals held. */
static void installCleanupHandler(void (*handler)(int)) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; i++)
        sigaddset(&sa.sa_mask, kCleanupSignals[i]);
    for (int i = 0; i < 3; i++) {
        struct sigaction before;
        if (gCleanupInstalled[i] || sigaction(kCleanupSignals[i], NULL, &before) != 0) continue;
        if (!(before.sa_flags & SA_SIGINFO) && before.sa_handler == SIG_IGN) continue;
        if (sigaction(kCleanupSignals[i], &sa, &gCleanupBefore[i]) == 0) gCleanupInstalled[i] = 1;
    }
}

/* Puts back the dispositions installCleanupHandler replaced.  Called with the signals held. */
static void restoreDispositions(void) {
    for (int i = 0; i < 3; i++) {
        if (!gCleanupInstalled[i]) continue;
        sigaction(kCleanupSignals[i], &gCleanupBefore[i], NULL);
        gCleanupInstalled[i] = 0;
    }
}

static void onCleanupSignal(int sig) {
    int saved = errno;
    removeRegistered();
    ssize_t w = write(STDERR_FILENO, gCleanupText, (size_t)gCleanupTextLength);
    (void)w;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = SIG_DFL;
    sigaction(sig, &sa, NULL);
    errno = saved;
    raise(sig); /* delivered when the handler returns: ends the program by the signal */
}

int cliCleanupAdd(const char *program, const char *path, int folder) {
    size_t length = strlen(path);
    sigset_t old;
    holdSignals(SIG_BLOCK, &old); /* the entry, its count and the handler go in at once */
    int n = gCleanupCount;
    int ok = n < CLI_CLEANUP_MAX && length < CLI_CLEANUP_PATH;
    if (ok) {
        memcpy(gCleanupPath[n], path, length + 1);
        gCleanupFolder[n] = folder != 0;
        gCleanupCount = n + 1;
        installCleanupHandler(onCleanupSignal);
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (!ok)
        fprintf(stderr, "%s: cannot register %s for removal on a signal: %s\n", program, path,
                n >= CLI_CLEANUP_MAX ? "too many partial files" : "the name is too long");
    return ok;
}

void cliCleanupChild(pid_t child) { gCleanupChild = (sig_atomic_t)child; }

void cliCleanupMessage(const char *message) {
    sigset_t old;
    holdSignals(SIG_BLOCK, &old);
    snprintf(gCleanupText, sizeof gCleanupText, "%s", message);
    gCleanupTextLength = (sig_atomic_t)strlen(gCleanupText);
    sigprocmask(SIG_SETMASK, &old, NULL);
}

void cliCleanupForget(void) {
    sigset_t old;
    holdSignals(SIG_BLOCK, &old);
    gCleanupCount = 0;
    gCleanupChild = 0;
    restoreDispositions();
    sigprocmask(SIG_SETMASK, &old, NULL);
}

void cliCleanupNow(void) {
    sigset_t old;
    holdSignals(SIG_BLOCK, &old);
    removeRegistered();
    gCleanupCount = 0;
    gCleanupChild = 0;
    restoreDispositions();
    sigprocmask(SIG_SETMASK, &old, NULL);
}

double cliNow(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int cliCompareDouble(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double cliMedianMicros(int (*fn)(void *ctx), void *ctx, int samples, double warmup) {
    /* warm-up, then batch calibration: a batch must last >= 0.2 ms */
    long batch = 1;
    double t0 = cliNow();
    do {
        if (fn(ctx)) return -1.0;
    } while (cliNow() - t0 < warmup);
    for (;;) {
        double t = cliNow();
        for (long i = 0; i < batch; i++)
            fn(ctx);
        if (cliNow() - t >= 2e-4 || batch > (1L << 24)) break;
        batch *= 2;
    }
    double *s = malloc(sizeof(double) * (size_t)samples);
    if (!s) return -1.0;
    for (int k = 0; k < samples; k++) {
        double t = cliNow();
        for (long i = 0; i < batch; i++)
            fn(ctx);
        s[k] = (cliNow() - t) / (double)batch * 1e6;
    }
    qsort(s, (size_t)samples, sizeof(double), cliCompareDouble);
    double med = s[samples / 2];
    free(s);
    return med;
}

/* --- a run's output folder ------------------------------------------------------------- */

/* mkdir -p */
static int makeDirs(const char *path) {
    char buf[CLI_PATH_SIZE];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) return -1;
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    return 0;
}

/* 1 when path is a folder holding nothing but the program's files, so that --force may
 * replace it; else 0 with the reason in why. */
static int isRunFolder(const cliRunFolder *f, const char *path, char *why, size_t whySize) {
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISDIR(st.st_mode)) { /* a link is not replaced either */
        snprintf(why, whySize, "it is not a folder");
        return 0;
    }
    DIR *d = opendir(path);
    if (!d) {
        snprintf(why, whySize, "it is not a readable folder (%s)", strerror(errno));
        return 0;
    }
    int ok = 1;
    for (struct dirent *e; ok && (e = readdir(d)) != NULL;) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (!f->isRunFile(e->d_name)) {
            snprintf(why, whySize, "it holds '%s', which %s does not write", e->d_name, f->program);
            ok = 0;
        }
    }
    closedir(d);
    return ok;
}

int cliRunFolderPrepare(cliRunFolder *f, const char *program, const char *out, int force,
                        const char *const *names, int count, int (*isRunFile)(const char *)) {
    struct stat st;
    int existed = 0; /* an earlier DIR (with --force), which a signal leaves as it was */
    char *dir = f->dir;
    f->program = program;
    f->isRunFile = isRunFile;
    if (count > CLI_RUN_FILES_MAX) count = CLI_RUN_FILES_MAX;
    f->fileCount = count;
    for (int i = 0; i < count; i++)
        snprintf(f->name[i], CLI_RUN_NAME_SIZE, "%s", names[i]);
    if (out) {
        /* room for the partial folder's ".PID-K.partial" */
        if (snprintf(dir, CLI_PATH_SIZE, "%s", out) >= CLI_PATH_SIZE - 64) {
            fprintf(stderr, "%s: --out: the folder name is too long\n", program);
            return CLI_EXIT_USAGE;
        }
        size_t n = strlen(dir);
        while (n > 1 && dir[n - 1] == '/') /* "DIR/" names DIR: the partial folder goes next */
            dir[--n] = 0;
        if (lstat(dir, &st) == 0) {
            char why[CLI_PATH_SIZE + 80];
            existed = 1;
            if (!force) {
                fprintf(stderr,
                        "%s: --out %s exists: a run never overwrites an earlier one; give "
                        "a new folder, or --force to replace it after the new run completed\n",
                        program, dir);
                return CLI_EXIT_USAGE;
            }
            if (!isRunFolder(f, dir, why, sizeof why)) {
                fprintf(stderr, "%s: --out %s --force: cannot replace it: %s\n", program, dir, why);
                return CLI_EXIT_USAGE;
            }
        }
    } else { /* a fresh name: out/PROGRAM-YYYYmmdd-HHMMSS, then -2, -3 .. */
        time_t now = time(NULL);
        char stamp[32];
        strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", localtime(&now));
        snprintf(dir, CLI_PATH_SIZE, "out/%s-%s", program, stamp);
        for (int k = 2; lstat(dir, &st) == 0 && k < 1000; k++)
            snprintf(dir, CLI_PATH_SIZE, "out/%s-%s-%d", program, stamp, k);
    }
    char parent[CLI_PATH_SIZE];
    snprintf(parent, sizeof parent, "%s", dir);
    char *slash = strrchr(parent, '/');
    if (slash && slash != parent) {
        *slash = 0;
        if (makeDirs(parent) != 0) {
            fprintf(stderr, "%s: cannot create the folder %s: %s\n", program, parent,
                    strerror(errno));
            return CLI_EXIT_FAILED;
        }
    }
    int made = 0;
    cliSignalsHold(1); /* from the mkdir through the last registration: no signal between */
    for (int k = 0; !made && k < 100; k++) {
        if (k == 0)
            snprintf(f->tmp, sizeof f->tmp, "%s.%ld.partial", dir, (long)getpid());
        else
            snprintf(f->tmp, sizeof f->tmp, "%s.%ld-%d.partial", dir, (long)getpid(), k);
        made = mkdir(f->tmp, 0777) == 0;
        if (!made && errno != EEXIST) break;
    }
    if (!made) {
        int e = errno;
        cliSignalsHold(0);
        fprintf(stderr, "%s: cannot create the folder %s: %s\n", program, f->tmp, strerror(e));
        return CLI_EXIT_FAILED;
    }
    char message[8192]; /* what cliCleanupMessage keeps */
    snprintf(message, sizeof message, "\n%s: interrupted: removed the unfinished %s%s%s%s\n",
             program, f->tmp, existed ? "; " : "", existed ? dir : "",
             existed ? " is as it was" : "");
    cliCleanupMessage(message);
    int registered = 1;
    for (int i = 0; i < count; i++) {
        snprintf(f->path[i], sizeof f->path[i], "%s/%s", f->tmp, f->name[i]);
        registered = registered && cliCleanupAdd(program, f->path[i], 0);
    }
    if (!registered || !cliCleanupAdd(program, f->tmp, 1)) {
        cliCleanupNow();
        rmdir(f->tmp);
        cliSignalsHold(0);
        return CLI_EXIT_FAILED;
    }
    cliSignalsHold(0);
    return -1;
}

FILE *cliRunFolderOpen(const cliRunFolder *f, int i) {
    FILE *fp = fopen(f->path[i], "w");
    if (!fp) fprintf(stderr, "%s: cannot write %s: %s\n", f->program, f->path[i], strerror(errno));
    return fp;
}

int cliRunFolderClose(const cliRunFolder *f, FILE *fp, int i) {
    if (!fp) return 1;
    int bad = ferror(fp), closed = fclose(fp) == 0;
    if (bad || !closed) {
        fprintf(stderr, "%s: writing %s failed: %s\n", f->program, f->path[i], strerror(errno));
        return 0;
    }
    return 1;
}

int cliRunFolderCommit(const cliRunFolder *f, int force) {
    char old[CLI_PATH_SIZE + 32], why[CLI_PATH_SIZE + 80];
    const char *dir = f->dir, *program = f->program;
    struct stat st;
    int ok = 1, replaced = 0;
    cliSignalsHold(1);
    if (lstat(dir, &st) == 0) {
        if (!force || !isRunFolder(f, dir, why, sizeof why)) {
            fprintf(stderr, "%s: %s appeared during the run%s%s; the results stay in %s\n", program,
                    dir, force ? ": " : "", force ? why : "", f->tmp);
            cliCleanupForget(); /* the results stay: a signal must not remove them */
            cliSignalsHold(0);
            return 0;
        }
        snprintf(old, sizeof old, "%s.%ld.old", dir, (long)getpid());
        if (rename(dir, old) != 0) {
            fprintf(stderr, "%s: cannot move %s aside: %s; the results stay in %s\n", program, dir,
                    strerror(errno), f->tmp);
            cliCleanupForget(); /* the results stay: a signal must not remove them */
            cliSignalsHold(0);
            return 0;
        }
        replaced = 1;
    }
    if (rename(f->tmp, dir) != 0) {
        fprintf(stderr, "%s: cannot rename %s to %s: %s; the results stay in %s\n", program, f->tmp,
                dir, strerror(errno), f->tmp);
        if (replaced) rename(old, dir);
        ok = 0;
    } else if (replaced) { /* the earlier run's files (all the program's: checked), its folder */
        DIR *d = opendir(old);
        for (struct dirent *e; d && (e = readdir(d)) != NULL;) {
            if (!f->isRunFile(e->d_name)) continue;
            char path[sizeof old + 300];
            snprintf(path, sizeof path, "%s/%s", old, e->d_name);
            unlink(path);
        }
        if (d) closedir(d);
        if (rmdir(old) != 0)
            fprintf(stderr, "%s: could not remove the replaced run's folder %s: %s\n", program, old,
                    strerror(errno));
    }
    cliCleanupForget(); /* renamed into place, or staying where the message says */
    cliSignalsHold(0);
    return ok;
}

int cliControlCharacter(const char *s) {
    for (; s && *s; s++)
        if ((unsigned char)*s < 0x20 || (unsigned char)*s == 0x7f) return (unsigned char)*s;
    return -1;
}

int cliOnPath(const char *prog) {
    const char *path = getenv("PATH");
    char buf[4096];
    while (path && *path) {
        const char *c = strchr(path, ':');
        size_t n = c ? (size_t)(c - path) : strlen(path);
        snprintf(buf, sizeof buf, "%.*s/%s", (int)n, path, prog);
        if (access(buf, X_OK) == 0) return 1;
        path = c ? c + 1 : NULL;
    }
    return 0;
}

int cliReapChild(pid_t pid, int *status) {
    siginfo_t si;
    int waited, st = 0;
    while ((waited = waitid(P_PID, (id_t)pid, &si, WEXITED | WNOWAIT)) < 0 && errno == EINTR)
        ;
    cliSignalsHold(1);
    cliCleanupChild(0);
    pid_t w = -1;
    if (waited == 0)
        while ((w = waitpid(pid, &st, 0)) < 0 && errno == EINTR)
            ;
    cliSignalsHold(0);
    if (status) *status = st;
    return w == pid;
}

int cliRunGnuplot(const char *dir, const char *script) {
    cliSignalsHold(1);
    pid_t pid = fork();
    if (pid == 0) { /* the child: our signal handling is not gnuplot's */
        cliCleanupForget();
        cliSignalsHold(0);
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO);
        if (chdir(dir) != 0) _exit(127);
        execlp("gnuplot", "gnuplot", script, (char *)NULL);
        _exit(127);
    }
    if (pid > 0) cliCleanupChild(pid);
    cliSignalsHold(0);
    int status = 0;
    return pid > 0 && cliReapChild(pid, &status) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
