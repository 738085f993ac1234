/* cli.h - what every program in demos/ shares: option parsing on glibc's getopt_long with
 * errors that name the option, number parsing that refuses what is not a finite number in
 * range, the exit-code convention, a monotonic clock and a median timer.
 *
 * A program lists its options once (cliOption), then loops over cliParserNext:
 *
 *     enum { O_SPEED, O_OUT, O_COUNT };
 *     static const cliOption kOptions[O_COUNT] = {{"speed", 1}, {"out", 1}};
 *     cliParser p;
 *     cliParserInit(&p, "catenary", usage, kOptions, O_COUNT, argc, argv);
 *     for (int o; (o = cliParserNext(&p, &val)) != CLI_END;) {
 *         if (o < 0) return cliExitCode(o); // after --help (0) or a bad option (2)
 *         ...
 *     }
 *
 * cliParserNext refuses, with a message on stderr that names the option: an unknown option
 * (abbreviations of long names included), an option without its value (the next argument
 * is never taken as the value when it is an option: `--out --static-only`), an empty value,
 * a value given to a switch, an option given twice (unless CLI_VALUE_REPEATED), and a
 * positional argument.  A value that starts with '-' is a value only when it starts as a
 * number (`--xi -1e-3`).
 * -h and --help are added to every program's list: they print the program's usage text
 * followed by the exit codes (cliPrintExitCodes) on stdout.  Messages have the form
 *     PROGRAM: WHAT IS WRONG (see PROGRAM --help)
 */
#ifndef RAILODE_DEMOS_CLI_H
#define RAILODE_DEMOS_CLI_H

#include <getopt.h>
#include <stdio.h>
#include <sys/types.h>

/* Exit codes of every program (printed by cliPrintExitCodes). */
typedef enum cliExit {
    CLI_EXIT_OK = 0,     /* success */
    CLI_EXIT_FAILED = 1, /* the computation failed: a solver or model error, or writing */
    CLI_EXIT_USAGE = 2   /* bad usage or bad input: options, files */
} cliExit;

/* One option of a program. */
typedef struct cliOption {
    const char *name; /* long name without the leading "--" */
    int hasValue;     /* 1: takes a value (--name VALUE or --name=VALUE); 0: a switch;
                         CLI_VALUE_REPEATED: takes a value and may be given more than once */
} cliOption;
#define CLI_VALUE_REPEATED 2

/* What cliParserNext returns besides an option's index. */
enum { CLI_END = -1, CLI_HELP = -2, CLI_ERROR = -3 };

#define CLI_MAX_OPTIONS 40

typedef struct cliParser {
    const char *program;
    void (*usage)(FILE *f);
    const cliOption *options;
    int count;
    int argc;
    char **argv;
    struct option longopts[CLI_MAX_OPTIONS + 2];
    int given[CLI_MAX_OPTIONS];
} cliParser;

/* Prepares parsing of argv for the count options (count <= CLI_MAX_OPTIONS; borrowed: the
 * options and argv must outlive the parser); usage prints the program's help text.  Resets
 * getopt's state. */
void cliParserInit(cliParser *p, const char *program, void (*usage)(FILE *f),
                   const cliOption *options, int count, int argc, char **argv);

/* The next option: its index in the options (>= 0) with *value its text (NULL for a
 * switch), CLI_END after the last, CLI_HELP after printing the help (-h/--help), or
 * CLI_ERROR after printing why the arguments are bad. */
int cliParserNext(cliParser *p, const char **value);

/* The exit code after CLI_HELP (CLI_EXIT_OK) or CLI_ERROR (CLI_EXIT_USAGE). */
int cliExitCode(int next);

/* 1 when the option was given. */
int cliGiven(const cliParser *p, int option);

/* Prints "PROGRAM: message (see PROGRAM --help)" on stderr; returns CLI_EXIT_USAGE. */
int cliUsageError(const cliParser *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* When options a and b were both given: prints "--a and --b cannot be used together: why"
 * and returns 1; otherwise 0. */
int cliConflicts(const cliParser *p, int a, int b, const char *why);

/* When option a was given without option b: prints "--a needs --b: why" and returns 1. */
int cliRequires(const cliParser *p, int a, int b, const char *why);

/* Ends of a range: closed [lo, hi] or open at either end. */
typedef enum cliBounds {
    CLI_CLOSED = 0,
    CLI_OPEN_LO = 1, /* (lo, hi] */
    CLI_OPEN_HI = 2, /* [lo, hi) */
    CLI_OPEN = 3     /* (lo, hi) */
} cliBounds;

/* The value of an option as a number in its range; 1 on success.  Refuses, naming the
 * option and the range: text that is not entirely a number (trailing characters, leading
 * blanks, empty), inf and nan, a value that overflows or underflows (1e-400 is not 0), and
 * a value out of range. */
int cliParseNumber(const cliParser *p, int option, const char *text, double lo, double hi,
                   cliBounds bounds, double *out);

/* A whole number (decimal digits with an optional sign) in [lo, hi]; 1 on success. */
int cliParseInt(const cliParser *p, int option, const char *text, int lo, int hi, int *out);

/* The index of text among the n choices; 1 on success, else the message lists them. */
int cliParseChoice(const cliParser *p, int option, const char *text, const char *const *choices,
                   int n, int *out);

/* The exit-code paragraph every --help ends with. */
void cliPrintExitCodes(FILE *f);

/* The end of a program's output on stdout: flushes stdout and checks that every write to it
 * succeeded (not so on a full disk: `> /dev/full`).  When one failed, prints
 * "PROGRAM: writing the results to stdout failed: REASON" on stderr and returns
 * CLI_EXIT_FAILED; otherwise returns rc.  Every program ends with
 * `return cliFinishOutput("PROGRAM", rc);`. */
int cliFinishOutput(const char *program, int rc);

/* Partial output removed on SIGINT, SIGTERM and SIGHUP.  A program registers the files and
 * folders it is writing (in the order they are to be removed: a folder's files before the
 * folder) and, when it writes through a child process, that child; the first registration
 * installs the handler on each of the signals that was not ignored (a signal ignored at the
 * start, as under nohup or in a shell's background job, stays ignored: it neither removes
 * the output nor ends the program).  On one of the signals the handler ends the child
 * (SIGTERM, then waits for it), removes the registered paths (unlink, a folder by rmdir),
 * writes the message on stderr and ends the program by that signal (exit status 128 + n).
 * The handler calls only async-signal-safe functions: paths and message are copied here,
 * beforehand, with the signals held.  A program creates a path and registers it with the
 * signals held (cliSignalsHold), so that no signal falls between the two.  The child is
 * cleared (cliCleanupChild(0)) before it is reaped, with the signals held, so that the
 * handler never signals a pid that may have been reused: wait for its end without reaping
 * it (waitid with WNOWAIT), hold, clear, reap, release. */
#define CLI_CLEANUP_MAX 32    /* registered paths (en50318: 3 files per speed, 8 speeds) */
#define CLI_CLEANUP_PATH 4240 /* bytes of a path, with its terminating 0 */

/* Registers a file (folder 0) or an empty-once-its-files-are-gone folder (folder 1) for
 * removal; 1 on success, 0 when the path is too long or the list full (printed as
 * "PROGRAM: ..." on stderr).  Holds the signals while it stores the entry and installs the
 * handler; the mask is then as it was. */
int cliCleanupAdd(const char *program, const char *path, int folder);

/* The child process to end before the paths are removed (0: none). */
void cliCleanupChild(pid_t child);

/* The message written on stderr when a signal removed the partial output (copied,
 * truncated to 8 KiB). */
void cliCleanupMessage(const char *message);

/* Removes the registered paths now (a failed run), forgets them and the child, and restores
 * the dispositions the handler replaced. */
void cliCleanupNow(void);

/* Waits for the end of child `pid` (registered with cliCleanupChild) and reaps it, *status
 * its wait status (status may be NULL); 1 when reaped.  It stays registered until it has
 * ended and is cleared before it is reaped, with the signals held: a signal in between must
 * not make the handler kill a pid that was reaped and may be reused.  Waiting without
 * reaping (waitid WNOWAIT) keeps the ended child's pid its own until then. */
int cliReapChild(pid_t pid, int *status);

/* Runs gnuplot on `script` (a file name inside folder dir) with dir as its working folder
 * and its stdout on /dev/null (stdout is the program's report), registered as the child to
 * end on a signal (cliCleanupChild) and reaped with cliReapChild; 1 when it exited with
 * status 0. */
int cliRunGnuplot(const char *dir, const char *script);

/* Forgets the registered paths and the child (the output is complete, or renamed into
 * place) and restores the dispositions the handler replaced (a forked child calls it to
 * get back, for the program it executes, the dispositions this program inherited). */
void cliCleanupForget(void);

/* Holds (hold 1) or releases (hold 0) SIGINT, SIGTERM and SIGHUP: a signal that arrives
 * while held is delivered on release.  For steps that must not be cut in half, such as
 * renaming the complete output into place. */
void cliSignalsHold(int hold);

/* A run's output folder, shared by the programs that write one (catenary, en50318): the
 * files go into DIR.PID.partial next to DIR (registered for removal on a signal), which is
 * renamed to DIR when the run is complete.  An existing DIR stops the run before it starts
 * unless --force, and then only a folder that holds nothing but the program's own files
 * (isRunFile) is replaced, after the new run completed.  Without --out, DIR is a fresh
 * out/PROGRAM-YYYYmmdd-HHMMSS (-2, -3 .. appended when that exists).  Messages start with
 * "PROGRAM: ". */
#define CLI_PATH_SIZE 4096
#define CLI_RUN_FILES_MAX 24
#define CLI_RUN_NAME_SIZE 64
typedef struct cliRunFolder {
    const char *program;
    int (*isRunFile)(const char *name); /* 1 for a name the program writes */
    char dir[CLI_PATH_SIZE];            /* the final folder */
    char tmp[CLI_PATH_SIZE];            /* the partial one */
    int fileCount;
    char name[CLI_RUN_FILES_MAX][CLI_RUN_NAME_SIZE];                     /* file names */
    char path[CLI_RUN_FILES_MAX][CLI_PATH_SIZE + CLI_RUN_NAME_SIZE + 1]; /* in tmp */
} cliRunFolder;

/* Chooses DIR (out, or NULL for the fresh default name), checks it, creates its parents and
 * the partial folder, registers the count files names[] (at most CLI_RUN_FILES_MAX) and the
 * folder for removal.  Returns -1 to go on, else the exit code (CLI_EXIT_USAGE for an
 * existing DIR, CLI_EXIT_FAILED when a folder cannot be made). */
int cliRunFolderPrepare(cliRunFolder *f, const char *program, const char *out, int force,
                        const char *const *names, int count, int (*isRunFile)(const char *));
/* Opens file i of the partial folder for writing (NULL with the message printed). */
FILE *cliRunFolderOpen(const cliRunFolder *f, int i);
/* Closes it; 0 (printed) when writing or closing failed.  NULL fp: 1. */
int cliRunFolderClose(const cliRunFolder *f, FILE *fp, int i);
/* The run is complete: the partial folder becomes DIR (replacing an earlier run's folder
 * with force).  Signals wait until this is done.  0 on failure (printed; the results then
 * stay in the partial folder, which signals no longer remove). */
int cliRunFolderCommit(const cliRunFolder *f, int force);

/* The first control character (below 0x20, or 0x7f) of s, or -1 when none (or s NULL):
 * what a program refuses in a name it passes on (a folder, a profile name in a plot). */
int cliControlCharacter(const char *s);

/* 1 when an executable named prog is in a folder of $PATH (gnuplot, before a plot). */
int cliOnPath(const char *prog);

/* Seconds on CLOCK_MONOTONIC (for differences only). */
double cliNow(void);

/* qsort comparison of doubles, ascending. */
int cliCompareDouble(const void *a, const void *b);

/* Median cost of one call of fn(ctx) in microseconds over `samples` batches, after a
 * warm-up of `warmup` seconds; each batch is sized to last >= 0.2 ms.  -1 when fn fails
 * (returns nonzero) during the warm-up, or when memory is short. */
double cliMedianMicros(int (*fn)(void *ctx), void *ctx, int samples, double warmup);

#endif
