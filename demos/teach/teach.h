/* teach.h - what the teaching demos (demos/teach/teach_*.c) share besides cli.h: their run
 * folder (--out DIR, --force: cli.h's cliRunFolder, a new folder that never overwrites an
 * earlier one) holding a CSV per table, a gnuplot script and the figures it draws, and the
 * run of gnuplot on that script when gnuplot is on PATH.
 *
 * The script names its files relative to the folder (gnuplot runs inside it), so a reader
 * can redraw a figure with `cd DIR && gnuplot NAME.gp` after editing the script. */
#ifndef RAILODE_DEMOS_TEACH_H
#define RAILODE_DEMOS_TEACH_H

#include <stdio.h>

#include "cli.h"

/* The usage lines of the two output options every teaching demo has. */
#define TEACH_OUTPUT_HELP                                                                          \
    "Output:\n"                                                                                    \
    "  --out DIR      the run folder (default out/PROGRAM-YYYYmmdd-HHMMSS); it must not\n"         \
    "                 exist unless --force, which replaces an earlier run of the program\n"        \
    "                 once the new one is complete\n"                                              \
    "  --force        see --out\n"

/* The two output options of every demo (its O_OUT and O_FORCE): 1 when option k is one of
 * them, with --out's value in *out (refused, *ok 0 and the message printed, when it holds a
 * control character) or *force set; 0 for any other option. */
int teachOutputOption(const cliParser *p, int k, int outOption, int forceOption, const char *value,
                      const char **out, int *force, int *ok);

/* The run folder: cli.h's, with the names the program writes (files written with gnuplot
 * last: a figure that gnuplot did not make is removed, the run still succeeds). */
typedef struct teachOutput {
    cliRunFolder run;
    int plots; /* 1 when gnuplot is on PATH */
} teachOutput;

/* Prepares the folder (cliRunFolderPrepare) for the count names; -1 to go on, else the exit
 * code.  Says on stderr when gnuplot is not on PATH (the CSV files are written anyway). */
int teachOutputPrepare(teachOutput *o, const char *program, const char *out, int force,
                       const char *const *names, int count);

/* Opens file i for writing; NULL with the message printed. */
FILE *teachOpen(const teachOutput *o, int i);

/* Closes file i; 0 (printed) when writing failed. */
int teachClose(const teachOutput *o, FILE *f, int i);

/* Runs gnuplot on the script (file index script) inside the partial folder, when gnuplot is
 * on PATH.  The figures (file indices first .. first + count - 1) must then exist and be
 * non-empty; otherwise they are removed and a message printed.  1 when the figures were
 * made, 0 otherwise (a figure is optional: the run goes on). */
int teachPlot(const teachOutput *o, int script, int first, int count);

/* The run is complete: the partial folder becomes DIR; 0 on failure (printed). */
int teachCommit(const teachOutput *o, int force);

/* The end of every demo's output: when ok, the plot (teachPlot of script and its count
 * figures from first) and the commit, with "results in DIR" printed; otherwise the partial
 * folder removed.  Returns ok after the commit. */
int teachFinish(const teachOutput *o, int ok, int force, int script, int first, int count);

#endif
