#!/usr/bin/env bash
# tests/demos/test_cli.sh - the programs' command lines under bad input, one class per run:
#   test_cli.sh BINDIR CLASS
# BINDIR holds the six programs (build/demos); CLASS is one of the functions below
# (help unknown missing_value repeated conflicts range underflow non_numeric out_exists
# out_force out_default out_interrupt plot_file plot_quoting plot_interrupt write_fail
# warnings profiles).  Every check asserts the exit
# code AND that stderr names the option (or, for the output folder, what is on disk
# afterwards).  The programs
# run in a scratch folder, each under a time limit, so that a check that wrongly lets a
# program run cannot write into the tree or hang the suite.
set -u
bin=$(cd "$1" && pwd)
class=$2
data=$(cd "$(dirname "${BASH_SOURCE[0]}")/../data" && pwd) # the profile files of the tests
scratch=$(mktemp -d "${TMPDIR:-/tmp}/railode_cli.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
failures=0
checks=0

fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}

# expect CODE NEEDLE PROGRAM ARGS...: PROGRAM exits with CODE and its stderr contains NEEDLE.
expect() {
    local code=$1 needle=$2 prog=$3
    shift 3
    local err rc
    checks=$((checks + 1))
    err=$(timeout 60 "$bin/$prog" "$@" 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" -ne "$code" ]; then
        fail "$prog $*: exit $rc, expected $code (stderr: $err)"
    elif [[ "$err" != *"$needle"* ]]; then
        fail "$prog $*: stderr does not contain '$needle': $err"
    fi
}

# expect_quiet CODE NEEDLE PROGRAM ARGS...: as expect, and nothing at all on stdout.
expect_quiet() {
    local code=$1 needle=$2 prog=$3
    shift 3
    local out
    expect "$code" "$needle" "$prog" "$@"
    out=$(timeout 60 "$bin/$prog" "$@" 2>/dev/null)
    [ -z "$out" ] || fail "$prog $*: printed output before failing: $(head -c 200 <<<"$out")"
}

# expect_full CODE NEEDLE PROGRAM ARGS...: as expect, with stdout on /dev/full (every write
# to it fails with ENOSPC).
expect_full() {
    local code=$1 needle=$2 prog=$3
    shift 3
    local err rc
    checks=$((checks + 1))
    err=$(timeout 60 "$bin/$prog" "$@" 2>&1 >/dev/full)
    rc=$?
    if [ "$rc" -ne "$code" ]; then
        fail "$prog $* >/dev/full: exit $rc, expected $code (stderr: $err)"
    elif [[ "$err" != *"$needle"* ]]; then
        fail "$prog $* >/dev/full: stderr does not contain '$needle': $err"
    fi
}

programs=(catenary bench_catenary creep conicity bench_contact wheelset)

# en50318 and bench_pantograph share the loops over the programs (help, unknown); their other
# checks are the en50318_CLASS functions at the end, run with CLASS.
programs+=(en50318 bench_pantograph)
# bench_vehicle likewise: its own checks are the vehicle_CLASS functions at the end.
programs+=(bench_vehicle)

help() {
    for p in "${programs[@]}"; do
        for h in -h --help; do
            checks=$((checks + 1))
            local out rc
            out=$(timeout 60 "$bin/$p" "$h" 2>&1)
            rc=$?
            [ "$rc" -eq 0 ] || fail "$p $h: exit $rc"
            [[ "$out" == *usage:* ]] || fail "$p $h: no usage line"
            [[ "$out" == *"Exit status: 0 success; 1 the computation failed"* ]] ||
                fail "$p $h: the exit codes are not documented"
            [[ "$out" == *"2 bad usage or bad input"* ]] || fail "$p $h: exit code 2 missing"
        done
        expect 2 "option --help takes no value" "$p" --help=yes
    done
}

unknown() {
    for p in "${programs[@]}"; do
        expect 2 "unknown option --bogus" "$p" --bogus
        expect 2 "unknown option --bogus" "$p" --bogus 3
        expect 2 "unknown option --bogus" "$p" --bogus word
        expect 2 "unknown option -x" "$p" -x
        expect 2 "unexpected argument 'stray'" "$p" stray
    done
    # abbreviations of real options are unknown options, with the full name suggested
    expect 2 "unknown option --spe (did you mean --speed-kmh?)" catenary --spe 300
    expect 2 "unknown option --x (did you mean --xi?)" creep --x 1e-3
    expect 2 "unknown option --x (did you mean --xi?)" creep --x
    # the names the tools had before the conventions
    expect 2 "unknown option --time" creep --time
    expect 2 "unknown option --no-timing" conicity --no-timing
    expect 2 "unknown option --no-plot" conicity --no-plot
    expect 2 "unknown option --gauge (did you mean --gauge-mm?)" conicity --gauge 1435
    expect 2 "unknown option --amplitude (did you mean --amplitude-mm?)" conicity --amplitude 3
    # a switch followed by a word
    expect 2 "unexpected argument '3' (--quick takes no value)" bench_contact --quick 3
    expect 2 "unexpected argument '200' (--force takes no value)" catenary --out x --force 200
    expect 2 "unknown option --shift (did you mean --shift-mm?)" wheelset --shift 3
    expect 2 "unknown option --yaw (did you mean --yaw-mrad?)" wheelset --yaw 2
    expect 2 "unknown option --speed (did you mean --speed-kmh?)" wheelset --speed 100
    expect 2 "unexpected argument '1' (--timing takes no value)" wheelset --timing 1
}

missing_value() {
    expect 2 "option --out needs a value (got the option '--static-only')" catenary --out \
        --static-only
    [ ! -e ./--static-only ] || fail "catenary made a folder named --static-only"
    [ ! -e out ] || fail "catenary ran although --out had no value"
    expect 2 "option --speed-kmh needs a value" catenary --speed-kmh
    expect 2 "option --out needs a value, got ''" catenary --out ""
    expect 2 "option --steps needs a value (got the option '--refactor')" bench_catenary \
        --steps --refactor every-step
    expect 2 "option --a needs a value (got the option '--b')" creep --a --b 3e-3
    expect 2 "option --method needs a value" creep --method
    expect 2 "option --a needs a value, got ''" creep --a=
    expect 2 "option --wheel needs a value (got the option '--timing')" conicity --wheel \
        --timing
    expect 2 "option --static-only takes no value" catenary --static-only=1
    expect 2 "option --map takes no value" creep --map=yes
    expect 2 "option --shift-mm needs a value (got the option '--timing')" wheelset --shift-mm \
        --timing
    expect 2 "option --method needs a value" wheelset --method
    expect 2 "option --load needs a value, got ''" wheelset --load=
    expect 2 "option --timing takes no value" wheelset --timing=1
    # a negative number is a value, not an option
    expect 0 "" wheelset --shift-mm -2 --yaw-mrad -.5
    # a negative number is a value, not an option
    expect 0 "" creep --xi -1e-3 --eta -.5e-3
}

repeated() {
    expect 2 "option --spans is given twice" catenary --spans 1 --spans 2 --static-only
    expect 2 "option --static-only is given twice" catenary --static-only --static-only
    expect 2 "option --steps is given twice" bench_catenary --steps 1 --steps 2
    expect 2 "option --a is given twice" creep --a 5e-3 --a 6e-3
    expect 2 "option --a is given twice" creep --a=5e-3 --a 5e-3
    expect 2 "option --timing is given twice" conicity --timing --timing
    expect 2 "option --gauge-mm is given twice" conicity --gauge-mm 1435 --gauge-mm 1435
    expect 2 "option --quick is given twice" bench_contact --quick --quick
    expect 2 "option --shift-mm is given twice" wheelset --shift-mm 1 --shift-mm 2
    expect 2 "option --timing is given twice" wheelset --timing --timing
}

conflicts() {
    expect 2 "--a and --A cannot be used together" creep --a 6e-3 --A 1 --B 1
    expect 2 "--b and --A cannot be used together" creep --b 4e-3 --A 1 --B 1
    expect 2 "--A needs --B" creep --A 1
    expect 2 "--B needs --A" creep --B 1
    expect 2 "--E needs --A" creep --E 1e11
    expect 2 "--map and --method polach cannot be used together" creep --map --method polach
    expect 2 "--nx and --method linear cannot be used together" creep --nx 10 --method linear
    expect 2 "--bound and --method she cannot be used together" creep --bound elliptic \
        --method she
    expect 2 "--ka and --method fastsim cannot be used together" creep --ka 0.5 --method fastsim
    expect 2 "--ka and the default --method fastsim cannot be used together" creep --ka 0.5
    expect 2 "--ks and the default --method fastsim cannot be used together" creep --ks 0.5
    expect 2 "--from needs --sweep" creep --from 0
    expect 2 "--to needs --sweep" creep --to 1e-3
    expect 2 "--steps needs --sweep" creep --steps 10
    expect 2 "--xi and --sweep xi cannot be used together" creep --sweep xi --xi 1e-3
    expect 2 "--map and --sweep cannot be used together" creep --sweep eta --map
    expect 2 "--timing and --sweep cannot be used together" creep --sweep eta --timing
    expect 2 "--nu 0.5 with --A/--B" creep --A 1 --B 1 --nu 0.5
    expect 2 "--a 0.01 and --b 0.0005: a/b = 20 is out of range" creep --a 0.01 --b 0.0005
    expect 2 "--A 1 --B 1000 --N 100000: the Hertz ellipse" creep --A 1 --B 1000
    # a Hertz ellipse above the ranges of --a and --b (a = b = 1.55 m)
    expect_quiet 2 "--A 1 --B 1 --N 1e+07: the Hertz ellipse a = 1.55362 m, b = 1.55362 m (with \
--E 2e+06, --nu 0) is outside the ranges of --a and --b, expected a, b in [1e-06, 1] m" creep \
        --A 1 --B 1 --E 2e6 --nu 0 --N 1e7
    expect_quiet 2 "--spans 1000 and --extra-spans 100: the line has spans + 2 extra-spans = \
1200 spans, expected at most 1000" catenary --spans 1000 --extra-spans 100
    expect_quiet 2 "--spans 801 and --extra-spans 100: the line has spans + 2 extra-spans = 1001" \
        catenary --spans 801 --extra-spans 100 --static-only
    expect 2 "--slow-iterations and --refactor every-step cannot be used together" \
        bench_catenary --refactor every-step --slow-iterations 3
    expect 2 "--slow-iterations and --refactor every-iteration cannot be used together" \
        bench_catenary --slow-iterations 3 --refactor every-iteration
    expect 2 "--force needs --plot" conicity --force
    expect_quiet 2 "--flange-back-mm 1360 does not fit --gauge-mm 1000" conicity --gauge-mm 1000
    expect_quiet 2 "--flange-back-mm 1450 does not fit --gauge-mm 1435" conicity \
        --flange-back-mm 1450
    expect_quiet 2 "--amplitude-mm 10 is not below the table's last shift 10 mm" conicity \
        --amplitude-mm 10
    expect_quiet 2 "--amplitude-mm 3 is not below the table's last shift 2.8 mm" conicity \
        --ymax-mm 3 --step-mm 0.7
    # a wheel whose profile lies beside the rail: no contact of the centred wheelset
    printf -- '-70 0\n-65 0\n-60 0\n-55 0\n-50 0\n' >beside.txt
    expect_quiet 2 "--wheel $scratch/beside.txt, --rail 60e1, --gauge-mm 1435 and \
--flange-back-mm 1360 do not fit each other: the centred wheelset (y = 0)" conicity \
        --wheel "$scratch/beside.txt"
    # a wheelset wider than the track's flangeways (S1002's flange-face distance 1440 mm on
    # 1435 mm), and one so narrow that the wheels stand on their field-side edges
    expect_quiet 2 "the centred wheelset (y = 0) touches both rails with its flanges, jammed" \
        conicity --flange-back-mm 1375
    expect_quiet 2 "mm from the wheel's field-side edge, less than --ymax-mm 10" conicity \
        --gauge-mm 1700 --flange-back-mm 1460
    expect 2 "--force needs --out" catenary --force --static-only
    expect 2 "--speed-kmh and --static-only cannot be used together" catenary --static-only \
        --speed-kmh 300
    expect 2 "--load and --static-only cannot be used together" catenary --load 100 --static-only
    expect 2 "--dt and --static-only cannot be used together" catenary --dt 1e-4 --static-only
    [ ! -e out ] || fail "a refused catenary run wrote out/"
    expect_quiet 2 "--height-mm needs --roll-mrad: a given pose needs its height and its roll" \
        wheelset --height-mm -0.2
    expect_quiet 2 "--roll-mrad needs --height-mm" wheelset --roll-mrad 0
    expect_quiet 2 "--load and --height-mm cannot be used together" wheelset --load 8e4 \
        --height-mm -0.2 --roll-mrad 0
    expect_quiet 2 "--flange-back-mm 1360 does not fit --gauge-mm 1000" wheelset --gauge-mm 1000
    expect_quiet 2 "--wheel $scratch/beside.txt, --rail 60e1, --gauge-mm 1435 and \
--flange-back-mm 1360 do not fit each other: the centred wheelset has no contact equilibrium" \
        wheelset --wheel "$scratch/beside.txt"
    # failures of the computation (exit 1), before any output: an ellipse beyond Kalker's
    # table at flange contact, a load no pose carries where the contact point jumps
    expect_quiet 1 "wrKalkerCoefficients: a/b = " wheelset --shift-mm 8
    expect_quiet 1 "the wheel loads did not converge to --load 100000 N" wheelset --shift-mm 5
    # a given pose that lifts the wheelset off the rails: no force, no failure
    expect 0 "" wheelset --height-mm 1 --roll-mrad 0
}

range() {
    expect 2 "--G 1e308 is out of range, expected [1e+06, 1e+13]" creep --G 1e308
    expect 2 "--mu 1e308 is out of range, expected [0, 10]" creep --mu 1e308
    expect 2 "--N 1e308 is out of range, expected [0, 1e+07]" creep --N 1e308
    expect 2 "--xi 1e308 is out of range, expected [-1, 1]" creep --xi 1e308
    expect 2 "--phi -1e3 is out of range, expected [-100, 100]" creep --phi -1e3
    expect 2 "--a 1e400 is out of range" creep --a 1e400
    expect 2 "--a 1e-7 is out of range, expected [1e-06, 1]" creep --a 1e-7
    expect 2 "--E 1e308 is out of range" creep --A 1 --B 1 --E 1e308
    expect 2 "--nx 1001 is out of range, expected a whole number in [1, 1000]" creep --nx 1001
    expect 2 "--steps 99999999999 is out of range" creep --sweep xi --steps 99999999999
    expect 2 "--to 200 is out of range, expected [-100, 100]" creep --sweep phi --to 200
    expect 2 "--ka 0 is out of range, expected (0, 1]" creep --ka 0 --method polach
    expect 2 "--speed-kmh 0 is out of range, expected (0, 1000]" catenary --speed-kmh 0
    expect 2 "--load -1 is out of range, expected [0, 10000]" catenary --load -1
    expect 2 "--spans 0 is out of range, expected a whole number in [1, 1000]" catenary --spans 0
    expect 2 "--extra-spans 101 is out of range" catenary --extra-spans 101
    expect 2 "--dt 1 is out of range, expected [1e-05, 0.01]" catenary --dt 1
    expect 2 "--speed-kmh 1e-06 --dt 1e-05" catenary --speed-kmh 1e-6 --dt 1e-5
    expect 2 "--element-length 0.01 over 60000.0 m" catenary --static-only --element-length 0.01 \
        --spans 1000
    # below 0.01 m, form finding fails on round-off (ANCF_ESINGULAR at 0.0001 m)
    expect_quiet 2 "--element-length 0.0001 is out of range, expected [0.01, 10]" catenary \
        --element-length 0.0001 --spans 1
    expect 2 "--element-length 0.009 is out of range, expected [0.01, 10]" catenary \
        --element-length 0.009 --static-only
    expect 2 "--steps 0 is out of range" bench_catenary --steps 0
    expect 2 "--tol-residual 0 is out of range, expected (0, 1000]" bench_catenary \
        --tol-residual 0
    expect 2 "--tol-displacement 1 is out of range, expected [0, 0.01]" bench_catenary \
        --tol-displacement 1
    expect 2 "--slow-iterations 101 is out of range" bench_catenary --slow-iterations 101
    expect 2 "--gauge-mm 999 is out of range, expected [1000, 1700]" conicity --gauge-mm 999
    expect 2 "--radius-mm 1e308 is out of range, expected [200, 800]" conicity --radius-mm 1e308
    expect 2 "--inclination 5 is out of range, expected 0 (none) or [10, 1e+06]" conicity \
        --inclination 5
    expect 2 "--step-mm 2 is out of range" conicity --step-mm 2
    expect 2 "--shift-mm 13 is out of range, expected [-12, 12]" wheelset --shift-mm 13
    expect 2 "--yaw-mrad -101 is out of range, expected [-100, 100]" wheelset --yaw-mrad -101
    expect 2 "--roll-mrad 200 is out of range, expected [-100, 100]" wheelset --roll-mrad 200 \
        --height-mm 0
    expect 2 "--height-mm 50 is out of range, expected (-50, 50)" wheelset --height-mm 50 \
        --roll-mrad 0
    expect 2 "--load 0 is out of range, expected (0, 1e+06]" wheelset --load 0
    expect 2 "--speed-kmh 0.5 is out of range, expected [1, 600]" wheelset --speed-kmh 0.5
    expect 2 "--mu 0 is out of range, expected (0, 10]" wheelset --mu 0
    expect 2 "--inclination 5 is out of range, expected 0 (none) or [10, 1e+06]" wheelset \
        --inclination 5
    expect 2 "--gauge-mm 1800 is out of range, expected [1000, 1700]" wheelset --gauge-mm 1800
}

underflow() {
    expect 2 "--a '1e-400' underflows" creep --a 1e-400
    expect 2 "--xi '-1e-400' underflows" creep --xi -1e-400
    expect 2 "--eta '4e-320' underflows" creep --eta 4e-320
    expect 2 "--dt '1e-400' underflows" catenary --dt 1e-400
    expect 2 "--tol-displacement '1e-400' underflows" bench_catenary --tol-displacement 1e-400
    expect 2 "--band-mm '1e-400' underflows" conicity --band-mm 1e-400
    expect 2 "--shift-mm '1e-400' underflows" wheelset --shift-mm 1e-400
    expect 2 "--yaw-mrad '-4e-320' underflows" wheelset --yaw-mrad -4e-320
}

non_numeric() {
    expect 2 "--a 'abc' is not a number, expected a number in [1e-06, 1]" creep --a abc
    expect 2 "--a '3x' is not a number" creep --a 3x
    expect 2 "--a ' 5e-3' is not a number" creep --a " 5e-3"
    expect 2 "--a 'inf' is not a finite number" creep --a inf
    expect 2 "--a 'nan' is not a finite number" creep --a nan
    expect 2 "--xi '-inf' is not a finite number" creep --xi -inf
    expect 2 "--method 'foo' is not one of linear, fastsim, polach, she, all" creep --method foo
    expect 2 "--sweep 'mu' is not one of xi, eta, phi" creep --sweep mu
    expect 2 "--spans '2.5' is not a whole number" catenary --spans 2.5
    expect 2 "--spans '1e1' is not a whole number" catenary --spans 1e1
    expect 2 "--steps 'ten' is not a whole number" bench_catenary --steps ten
    expect 2 "--refactor 'never' is not one of every-iteration, every-step, when-slow" \
        bench_catenary --refactor never
    expect 2 "--gauge-mm '1435mm' is not a number" conicity --gauge-mm 1435mm
    expect 2 "--load '80kN' is not a number" wheelset --load 80kN
    expect 2 "--mu 'nan' is not a finite number" wheelset --mu nan
    expect 2 "--method 'kalker' is not one of fastsim, linear, polach, she" wheelset \
        --method kalker
    expect_quiet 2 "--wheel $scratch/none.prw: " wheelset --wheel "$scratch/none.prw"
    expect_quiet 2 "--rail /dev/null: /dev/null" wheelset --rail /dev/null
    expect_quiet 2 "--wheel: the name holds the control character 0x0a" wheelset --wheel \
        $'w\nx.prw'
    # a file that is not there is bad input too, named by its option
    expect_quiet 2 "--wheel $scratch/none.prw: " conicity --wheel "$scratch/none.prw"
    expect_quiet 2 "--rail $scratch/none.prr: " conicity --rail "$scratch/none.prr"
    # an empty file: the library's message, passed through after the option
    expect_quiet 2 "--wheel /dev/null: /dev/null" conicity --wheel /dev/null
    # names with control characters cannot be shown in the output (nor put into a script)
    expect_quiet 2 "--plot: the name holds the control character 0x0a" conicity --plot \
        $'a\nb.png'
    expect_quiet 2 "--wheel: the name holds the control character 0x09" conicity --wheel \
        $'w\tx.prw'
    expect_quiet 2 "--rail: the name holds the control character 0x0d" conicity --rail \
        $'r\rx.prr'
}

# the droppers.csv of a --static-only run in folder $1 (exit code checked)
static_run() {
    checks=$((checks + 1))
    timeout 60 "$bin/catenary" --static-only --out "$@" >/dev/null 2>"$scratch/err"
    local rc=$?
    [ "$rc" -eq 0 ] || fail "catenary --static-only --out $*: exit $rc: $(cat "$scratch/err")"
}

no_leftovers() {
    local left
    left=$(find "$scratch" -maxdepth 1 \( -name "*.partial" -o -name "*.old" \) | head -5)
    [ -z "$left" ] || fail "left behind: $left"
}

out_exists() {
    mkdir run1
    echo "an earlier result" >run1/droppers.csv
    expect 2 "--out $scratch/run1 exists" catenary --static-only --out "$scratch/run1"
    expect 2 "--out $scratch/run1 exists" catenary --static-only --out "$scratch/run1/"
    [ "$(cat run1/droppers.csv)" = "an earlier result" ] || fail "run1/droppers.csv was changed"
    [ "$(ls run1)" = "droppers.csv" ] || fail "run1 holds more than before: $(ls run1)"
    echo "notes" >run1/notes.txt
    expect 2 "holds 'notes.txt', which catenary does not write" catenary --static-only \
        --out "$scratch/run1" --force
    [ -e run1/notes.txt ] || fail "--force removed a folder with a foreign file"
    touch plainfile
    expect 2 "--out $scratch/plainfile --force: cannot replace it: it is not a folder" \
        catenary --static-only --out "$scratch/plainfile" --force
    mkdir linked
    ln -s linked link
    expect 2 "--out $scratch/link --force: cannot replace it: it is not a folder" catenary \
        --static-only --out "$scratch/link" --force
    [ -L link ] || fail "--force replaced a symbolic link"
    no_leftovers
}

out_force() {
    static_run "$scratch/a"
    [ -s a/droppers.csv ] || fail "the first run wrote no a/droppers.csv"
    cp a/droppers.csv fresh.csv
    echo "marker of the earlier run" >>a/droppers.csv
    static_run "$scratch/a" --force
    cmp -s a/droppers.csv fresh.csv || fail "--force did not replace a/droppers.csv by the new one"
    [ "$(ls a)" = "droppers.csv" ] || fail "a holds more than one run's files: $(ls a)"
    no_leftovers
}

out_default() {
    # the default: a new folder per run, never the same one
    checks=$((checks + 2))
    timeout 60 "$bin/catenary" --static-only >/dev/null 2>&1 || fail "default run 1 failed"
    timeout 60 "$bin/catenary" --static-only >/dev/null 2>&1 || fail "default run 2 failed"
    local n
    n=$(find out -mindepth 1 -maxdepth 1 -type d -name "catenary-*" | wc -l)
    [ "$n" -eq 2 ] || fail "two default runs made $n folders under out/: $(ls out)"
    for d in out/catenary-*; do
        [ -s "$d/droppers.csv" ] || fail "$d has no droppers.csv"
    done
    no_leftovers
}

# interrupt SIGNAL STATUS DIR ARGS...: starts a full run into DIR, sends SIGNAL once the
# dynamics are under way, and checks the exit status, the message and that no partial
# folder is left.  A background job of a shell without job control starts with SIGINT
# ignored, which the programs leave ignored: the run gets SIGINT back first.
interrupt() {
    local sig=$1 status=$2 dir=$3
    shift 3
    checks=$((checks + 1))
    (
        trap - INT
        exec "$bin/catenary" --out "$dir" "$@"
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$! _
    for _ in $(seq 1 400); do # up to 20 s for the moving load to start writing
        compgen -G "$dir.*.partial/uplift.csv" >/dev/null && break
        sleep 0.05
    done
    compgen -G "$dir.*.partial/uplift.csv" >/dev/null || fail "the run never started writing"
    kill "-$sig" "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq "$status" ] || fail "catenary killed by SIG$sig: exit $rc, expected $status"
    grep -q "interrupted: removed the unfinished $dir" "$scratch/int.err" ||
        fail "no message of the interruption: $(cat "$scratch/int.err")"
    no_leftovers
}

# survive SIGNAL DIR: a run into DIR that started with SIGNAL ignored (nohup, a background
# job) gets SIGNAL once the dynamics are under way, leaves it ignored and completes DIR.
survive() {
    local sig=$1 dir=$2 _
    checks=$((checks + 1))
    (
        trap '' "$sig"
        exec "$bin/catenary" --out "$dir" --spans 4
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$!
    for _ in $(seq 1 400); do
        compgen -G "$dir.*.partial/uplift.csv" >/dev/null && break
        sleep 0.05
    done
    compgen -G "$dir.*.partial/uplift.csv" >/dev/null || fail "the run never started writing"
    kill "-$sig" "$pid" || fail "the run into $dir ended before SIG$sig came"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 0 ] || fail "catenary with SIG$sig ignored got SIG$sig: exit $rc, expected 0 ($(
        cat "$scratch/int.err"))"
    ! grep -q "interrupted" "$scratch/int.err" ||
        fail "a run with SIG$sig ignored was interrupted: $(cat "$scratch/int.err")"
    for f in parameters.json droppers.csv uplift.csv; do
        [ -s "$dir/$f" ] || fail "the run with SIG$sig ignored did not complete $dir/$f"
    done
    no_leftovers
}

out_interrupt() {
    survive HUP "$scratch/h"
    survive INT "$scratch/n"
    interrupt INT 130 "$scratch/i"
    [ ! -e i ] || fail "an interrupted run left $scratch/i"
    # a folder that never existed is not said to be "as it was"
    ! grep -q "is as it was" "$scratch/int.err" ||
        fail "the message speaks of an earlier $scratch/i: $(cat "$scratch/int.err")"
    interrupt TERM 143 "$scratch/t"
    [ ! -e t ] || fail "an interrupted run left $scratch/t"
    # an earlier run with --force: interrupted, the earlier folder stays as it was
    static_run "$scratch/e"
    cp e/droppers.csv before.csv
    interrupt INT 130 "$scratch/e" --force
    grep -q "; $scratch/e is as it was" "$scratch/int.err" ||
        fail "the message does not say that $scratch/e is as it was: $(cat "$scratch/int.err")"
    cmp -s e/droppers.csv before.csv || fail "the interrupted --force run changed e/droppers.csv"
    [ "$(ls e)" = "droppers.csv" ] || fail "the interrupted --force run changed e: $(ls e)"
}

# conicity --plot: written under a temporary name, never over an existing file without
# --force.  A stand-in gnuplot (it writes "PNG" into the file of `set output`, or fails)
# makes the check independent of gnuplot being installed.
plot_file() {
    mkdir fakebin failbin
    cat >fakebin/gnuplot <<'END'
#!/bin/sh
out=$(sed -n "s/^set output '\(.*\)'$/\1/p")
echo PNG >"$out"
END
    cat >failbin/gnuplot <<'END'
#!/bin/sh
cat >/dev/null
exit 1
END
    chmod +x fakebin/gnuplot failbin/gnuplot
    PATH="$scratch/fakebin:$PATH" expect 0 "" conicity --plot p.png
    [ "$(cat p.png 2>/dev/null)" = "PNG" ] || fail "conicity --plot p.png wrote no p.png"
    PATH="$scratch/fakebin:$PATH" expect_quiet 2 "--plot p.png exists" conicity --plot p.png
    echo "earlier" >p.png
    PATH="$scratch/fakebin:$PATH" expect 0 "" conicity --plot p.png --force
    [ "$(cat p.png)" = "PNG" ] || fail "conicity --plot p.png --force did not replace p.png"
    PATH="$scratch/failbin:$PATH" expect 1 "--plot q.png: gnuplot did not write the plot" \
        conicity --plot q.png
    [ ! -e q.png ] || fail "a failed plot left q.png"
    PATH="$scratch/fakebin:$PATH" expect_quiet 2 "--plot $scratch exists: it is not a file" \
        conicity --plot "$scratch" --force
    if ! PATH=/usr/bin:/bin command -v gnuplot >/dev/null; then
        PATH=/usr/bin:/bin expect_quiet 2 "--plot r.png: gnuplot is not on PATH" conicity \
            --plot r.png
    fi
    no_leftovers
}

# results that cannot be written (stdout on a full disk) are a failure, exit 1
write_fail() {
    local full="writing the results to stdout failed: No space left on device"
    expect_full 1 "creep: $full" creep
    expect_full 1 "creep: $full" creep --sweep xi
    expect_full 1 "conicity: $full" conicity
    expect_full 1 "catenary: $full" catenary --static-only --out "$scratch/w"
    expect_full 1 "bench_contact: $full" bench_contact --quick
    expect_full 1 "bench_catenary: $full" bench_catenary --steps 5
    expect_full 1 "wheelset: $full" wheelset
}

# conicity --plot with names that hold quotes: gnuplot gets them escaped ('' in its
# single-quoted strings), so a name cannot end the string and add commands.  The stand-in
# gnuplot keeps the script and writes "PNG" into the unescaped name of `set output`.
plot_quoting() {
    mkdir keepbin
    cat >keepbin/gnuplot <<'END'
#!/bin/sh
tee script.gp | sed -n "s/^set output '\(.*\)'$/\1/p" | sed "s/''/'/g" | while read -r out; do
    echo PNG >"$out"
done
END
    chmod +x keepbin/gnuplot
    local wheel="x'; print 'INJECTED"
    cp "$data/MBench_S1002_v3.prw" "$wheel"
    PATH="$scratch/keepbin:$PATH" expect 0 "" conicity --wheel "$scratch/$wheel" --plot "it's.png"
    [ "$(cat "it's.png" 2>/dev/null)" = "PNG" ] || fail "conicity --plot \"it's.png\" wrote no plot"
    checks=$((checks + 3))
    grep -qF "set output 'it''s.png." script.gp || fail "the output name is not escaped: $(
        grep output script.gp)"
    grep -qF "set title 'x''; print ''INJECTED on 60E1:" script.gp ||
        fail "the profile name is not escaped in the title: $(grep title script.gp)"
    ! grep -qF "x'; print 'INJECTED" script.gp || fail "the wheel name injected a command"
    no_leftovers
}

# plot_interrupt SIGNAL STATUS: a signal while gnuplot runs removes FILE.png.PID.partial and
# the data file, ends gnuplot, and ends conicity by the signal.
plot_signal() {
    local sig=$1 status=$2 _
    checks=$((checks + 1))
    rm -rf tmp
    mkdir tmp
    (
        trap - INT # as in interrupt: a background job starts with SIGINT ignored
        TMPDIR="$scratch/tmp" PATH="$scratch/slowbin:$PATH" exec "$bin/conicity" --plot s.png
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$!
    for _ in $(seq 1 400); do
        compgen -G "s.png.*.partial" >/dev/null && break
        sleep 0.05
    done
    compgen -G "s.png.*.partial" >/dev/null || fail "the stand-in gnuplot never started writing"
    kill "-$sig" "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq "$status" ] || fail "conicity --plot killed by SIG$sig: exit $rc, expected $status"
    grep -q "conicity: interrupted: removed the unfinished s.png.$pid.partial" int.err ||
        fail "no message of the interruption: $(cat int.err)"
    [ ! -e s.png ] || fail "an interrupted plot left s.png"
    [ -z "$(ls tmp)" ] || fail "an interrupted plot left its data file: $(ls tmp)"
    [ ! -e gnuplot.pid ] || ! kill -0 "$(cat gnuplot.pid)" 2>/dev/null ||
        fail "the stand-in gnuplot still runs"
    rm -f gnuplot.pid
    no_leftovers
}

# plot_survive SIGNAL: conicity --plot started with SIGNAL ignored gets SIGNAL while gnuplot
# runs, and so does gnuplot, which inherits the ignored SIGNAL: the plot completes.
plot_survive() {
    local sig=$1 _
    checks=$((checks + 1))
    rm -rf tmp go gnuplot.pid
    mkdir tmp
    (
        trap '' "$sig"
        TMPDIR="$scratch/tmp" PATH="$scratch/waitbin:$PATH" exec "$bin/conicity" --plot w.png
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$!
    for _ in $(seq 1 400); do
        [ -s gnuplot.pid ] && compgen -G "w.png.*.partial" >/dev/null && break
        sleep 0.05
    done
    [ -s gnuplot.pid ] || fail "the stand-in gnuplot never started"
    local gp
    gp=$(cat gnuplot.pid)
    kill "-$sig" "$gp" 2>/dev/null || fail "the stand-in gnuplot ended before SIG$sig came"
    sleep 0.2
    kill -0 "$gp" 2>/dev/null || fail "the stand-in gnuplot did not inherit the ignored SIG$sig"
    kill "-$sig" "$pid" || fail "conicity --plot ended before SIG$sig came"
    sleep 0.2
    touch go
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 0 ] || fail "conicity --plot with SIG$sig ignored got SIG$sig: exit $rc, expected 0 ($(
        cat int.err))"
    [ "$(cat w.png 2>/dev/null)" = "PNG" ] || fail "conicity --plot with SIG$sig ignored wrote no w.png"
    [ -z "$(ls tmp)" ] || fail "the plot left its data file: $(ls tmp)"
    rm -f w.png go gnuplot.pid
    no_leftovers
}

plot_interrupt() {
    mkdir waitbin
    cat >waitbin/gnuplot <<'END'
#!/bin/sh
out=$(sed -n "s/^set output '\(.*\)'$/\1/p")
echo PNG >"$out"
echo $$ >gnuplot.pid
i=0
while [ ! -e go ] && [ $i -lt 600 ]; do
    sleep 0.05
    i=$((i + 1))
done
END
    chmod +x waitbin/gnuplot
    plot_survive HUP
    plot_survive INT
    mkdir slowbin
    cat >slowbin/gnuplot <<'END'
#!/bin/sh
out=$(sed -n "s/^set output '\(.*\)'$/\1/p")
echo $$ >gnuplot.pid
echo PNG >"$out"
exec sleep 30
END
    chmod +x slowbin/gnuplot
    plot_signal TERM 143
    plot_signal INT 130
    plot_signal HUP 129
}

# warnings are shown: creep's on stderr, conicity's and catenary's as output lines
warnings() {
    expect 0 "creep: warning WR_WARN_CREEP_BEYOND_FRICTION (linear)" creep --xi 0.1 --method linear
    expect 0 "creep: warning WR_WARN_CREEP_BEYOND_FRICTION (linear, 39 of 41 rows)" creep \
        --sweep xi --to 0.1 --method all
    checks=$((checks + 4))
    local err out
    err=$(timeout 60 "$bin/creep" --xi 1e-3 --method linear 2>&1 >/dev/null)
    [ -z "$err" ] || fail "creep below saturation printed: $err"
    out=$(timeout 60 "$bin/conicity")
    grep -qx "# warnings none -" <<<"$out" || fail "conicity printed no '# warnings none -' line"
    out=$(timeout 60 "$bin/conicity" --ymax-mm 12 --step-mm 1 --amplitude-mm 3)
    grep -q "^# warnings " <<<"$out" || fail "conicity printed no '# warnings' line"
    out=$(timeout 120 "$bin/catenary" --spans 1 --out "$scratch/wn" 2>/dev/null)
    grep -qE "^warnings: (none|ANCF_WARN_[A-Z_]+ x [0-9]+(, ANCF_WARN_[A-Z_]+ x [0-9]+)*)$" \
        <<<"$out" || fail "catenary printed no warnings line: $(tail -3 <<<"$out")"
    checks=$((checks + 2))
    out=$(timeout 60 "$bin/wheelset")
    grep -qx "# warnings none -" <<<"$out" || fail "wheelset printed no '# warnings none -' line"
    out=$(timeout 60 "$bin/wheelset" --yaw-mrad 30)
    grep -q "^# warnings WR_WARN_YAW_BEYOND_SECOND_ORDER=[0-9]* -$" <<<"$out" ||
        fail "wheelset at 30 mrad did not list WR_WARN_YAW_BEYOND_SECOND_ORDER: $(
            grep '^# warnings' <<<"$out")"
}

# Profile files in other conventions: a rail file already canted (MBench_UIC60_v3.prr, whose
# own comment says 1:40) is refused unless --rail-cant says what to do with it, and then
# gives an equivalent conicity in the plausible range; the profile-file options need a file.
profiles() {
    local rail="$data/MBench_UIC60_v3.prr" out
    expect 2 "--rail $rail: the rail's head is tilted" conicity --rail "$rail"
    expect 2 "give --rail-cant N" conicity --rail "$rail"
    expect 2 "--rail-cant 5 is out of range" conicity --rail "$rail" --rail-cant 5
    expect 2 "--rail-cant applies to a profile file" conicity --rail-cant 40
    expect 2 "--wheel-mirror-y applies to a profile file" conicity --wheel-mirror-y
    expect 2 "--rail-mirror-z applies to a profile file" conicity --rail-mirror-z
    checks=$((checks + 2))
    out=$(timeout 60 "$bin/conicity" --rail "$rail" --rail-cant 40 2>/dev/null)
    local e
    e=$(sed -n 's/^# equivalent_conicity \([0-9.]*\) -$/\1/p' <<<"$out")
    awk -v e="$e" 'BEGIN { exit !(e >= 0.15 && e <= 0.25) }' ||
        fail "conicity on the turned-back MBench rail: equivalent conicity '$e', expected 0.15-0.25"
    out=$(timeout 60 "$bin/conicity" --rail "$rail" --rail-cant 0 2>/dev/null)
    grep -q "^# warnings .*WR_WARN_RAIL_TILTED=1" <<<"$out" ||
        fail "conicity --rail-cant 0 did not list WR_WARN_RAIL_TILTED: $(grep '^# warnings' <<<"$out")"
    expect_quiet 2 "--rail $rail: the rail's head is tilted" wheelset --rail "$rail"
    expect 2 "--rail-cant applies to a profile file" wheelset --rail-cant 40
    expect 2 "--wheel-mirror-z applies to a profile file" wheelset --wheel-mirror-z
    # the Manchester benchmark's own files (S1002, UIC60 canted 1:40) against the analytic
    # profiles of the same standards: the centred wheel's contact within 0.5 mm on the wheel
    # (the files are sampled, the flat central gap makes the point sensitive) and the same
    # load
    checks=$((checks + 1))
    local ref file
    ref=$(timeout 60 "$bin/wheelset" 2>/dev/null | awk -F, '$1 == "L" { print $3 }')
    file=$(timeout 60 "$bin/wheelset" --wheel "$data/MBench_S1002_v3.prw" --rail "$rail" \
        --rail-cant 40 2>/dev/null | awk -F, '$1 == "L" { print $3 }')
    awk -v a="$ref" -v b="$file" 'BEGIN { d = a - b; exit !(a != "" && b != "" && d * d < 0.25) }' ||
        fail "wheelset on the MBench files: wheelS '$file' mm, analytic '$ref' mm"
}

# --- en50318 (and bench_pantograph): the checks of each class ---------------------------
# A SHORT run: 2 spans without extra spans (the analysis section is then the middle two
# spans, i.e. the whole line), one speed: about a second.  en50318 prints its report whether
# the cells pass or fail (exit 0); its folder holds parameters.json, statistics.csv and per
# speed force_<V>kmh.csv (plot_<V>kmh.png with gnuplot).
en_base=(--spans 2 --extra-spans 0)
en_short=("${en_base[@]}" --speed-kmh 300)

# en_run DIR ARGS...: a short en50318 run into DIR, exit code 0 checked.
en_run() {
    local dir=$1
    shift
    checks=$((checks + 1))
    timeout 60 "$bin/en50318" "${en_short[@]}" --out "$dir" "$@" >"$scratch/en.out" 2>"$scratch/en.err"
    local rc=$?
    [ "$rc" -eq 0 ] || fail "en50318 ${en_short[*]} --out $dir $*: exit $rc: $(cat "$scratch/en.err")"
}

en50318_unknown() {
    expect 2 "unknown option --spe (did you mean --speed-kmh?)" en50318 --spe 300
    expect 2 "unexpected argument '200' (--force takes no value)" en50318 --out x --force 200
    expect 2 "unexpected argument '3' (--progress takes no value)" en50318 --progress 3
}

en50318_missing_value() {
    expect_quiet 2 "option --out needs a value (got the option '--force')" en50318 --out --force
    expect 2 "option --speed-kmh needs a value" en50318 --speed-kmh
    expect 2 "option --contact-mode needs a value (got the option '--timing')" en50318 \
        --contact-mode --timing
    expect 2 "option --timing takes no value" en50318 --timing=1
    expect 2 "option --steps needs a value" bench_pantograph --steps
    [ ! -e out ] || fail "en50318 ran although an option had no value"
}

en50318_repeated() {
    expect 2 "option --spans is given twice" en50318 --spans 2 --spans 4
    expect 2 "option --speed-kmh is given twice" en50318 --speed-kmh 250 --speed-kmh 300
    expect 2 "option --steps is given twice" bench_pantograph --steps 1 --steps 2
}

en50318_conflicts() {
    expect_quiet 2 "--force needs --out" en50318 --force
    expect_quiet 2 "--spans 1000 and --extra-spans 3: the line has spans + 2 extra-spans = \
1006 spans, expected at most 1000" en50318 --spans 1000
    expect_quiet 2 "--spans 3 is odd: the analysis section is the middle two spans" en50318 \
        --spans 3
    # the filter's cut-off must be in [fs/200, fs/2) at the sample rate 1/macro-step
    expect_quiet 2 "--cutoff-hz 20 with --macro-step 0.0001: the filter takes a cut-off in \
[50, 5000) Hz" en50318 --macro-step 1e-4
    expect_quiet 2 "--cutoff-hz 600 with --macro-step 0.001: the filter takes a cut-off in" \
        en50318 --cutoff-hz 600
    expect_quiet 2 "--speed-kmh 1 --macro-step 1e-05 over 600.0 m (--spans 10): 2.16e+08 macro \
steps, expected 2 .. 2000000" en50318 --speed-kmh 1 --macro-step 1e-5 --cutoff-hz 500
    expect_quiet 2 "--element-length 0.01 over 60000.0 m" en50318 --spans 994 --element-length \
        0.01
    [ ! -e out ] || fail "a refused en50318 run wrote out/"
}

en50318_range() {
    expect 2 "--speed-kmh 0 is out of range, expected (0, 900]" en50318 --speed-kmh 0
    expect 2 "--speed-kmh 901 is out of range, expected (0, 900]" en50318 --speed-kmh 250,901
    expect 2 "--speed-kmh '250,,300': expected speeds separated by single commas" en50318 \
        --speed-kmh 250,,300
    expect 2 "--speed-kmh '250,': expected speeds separated by single commas" en50318 \
        --speed-kmh 250,
    expect 2 "--speed-kmh '250,300,250' lists 250 twice" en50318 --speed-kmh 250,300,250
    expect 2 "--speed-kmh '1,2,3,4,5,6,7,8,9': more than 8 speeds" en50318 \
        --speed-kmh 1,2,3,4,5,6,7,8,9
    expect 2 "--macro-step 1 is out of range, expected [1e-05, 0.01]" en50318 --macro-step 1
    expect 2 "--sub-steps 0 is out of range, expected a whole number in [1, 10000]" en50318 \
        --sub-steps 0
    expect 2 "--element-length 0.009 is out of range, expected [0.01, 10]" en50318 \
        --element-length 0.009
    expect 2 "--spans 1 is out of range, expected a whole number in [2, 1000]" en50318 --spans 1
    expect 2 "--extra-spans 101 is out of range" en50318 --extra-spans 101
    expect 2 "--steady-arm-stiffness -1 is out of range, expected [0, 1e+10]" en50318 \
        --steady-arm-stiffness -1
    expect 2 "--steady-arm-mass 101 is out of range, expected [0, 100]" en50318 \
        --steady-arm-mass 101
    expect 2 "--rayleigh-alpha 1001 is out of range" en50318 --rayleigh-alpha 1001
    expect 2 "--rayleigh-beta 2 is out of range, expected [0, 1]" en50318 --rayleigh-beta 2
    expect 2 "--uplift-force 1e5 is out of range, expected [0, 10000]" en50318 --uplift-force 1e5
    expect 2 "--contact-stiffness 0 is out of range, expected (0, 1e+09]" en50318 \
        --contact-stiffness 0
    expect 2 "--contact-damping -1 is out of range, expected [0, 1e+06]" en50318 \
        --contact-damping -1
    expect 2 "--filter-order 11 is out of range, expected a whole number in [1, 10]" en50318 \
        --filter-order 11
    expect 2 "--cutoff-hz 0 is out of range, expected (0, 1000]" en50318 --cutoff-hz 0
    expect 2 "--stagger 2 is out of range, expected [0, 1]" en50318 --stagger 2
    expect 2 "--working-width 1.6 is out of range, expected [0.01, 1.59]" en50318 \
        --working-width 1.6
    expect 2 "--steps 0 is out of range, expected a whole number in [1, 100000]" \
        bench_pantograph --steps 0
    [ ! -e out ] || fail "a refused en50318 run wrote out/"
}

en50318_underflow() {
    expect 2 "--macro-step '1e-400' underflows" en50318 --macro-step 1e-400
    expect 2 "--contact-damping '1e-400' underflows" en50318 --contact-damping 1e-400
    expect 2 "--speed-kmh '1e-400' underflows" en50318 --speed-kmh 250,1e-400
}

en50318_non_numeric() {
    expect 2 "--speed-kmh 'fast' is not a number" en50318 --speed-kmh fast
    expect 2 "--speed-kmh 'inf' is not a finite number" en50318 --speed-kmh 250,inf
    expect 2 "--contact-mode 'hertz' is not one of penalty, joint, bilateral" en50318 \
        --contact-mode hertz
    expect 2 "--scheme 'slow' is not one of reference, fast" en50318 --scheme slow
    expect 2 "--prediction 'guess' is not one of extrapolate, hold" en50318 --prediction guess
    expect 2 "--dropper-set 'other' is not one of standard, alternative" en50318 \
        --dropper-set other
    expect 2 "--messenger-support 'none' is not one of fixed, spring" en50318 \
        --messenger-support none
    expect 2 "--wire-ends 'free' is not one of weight, fixed" en50318 --wire-ends free
    expect 2 "--contact-geometry 'round' is not one of strip, planar" en50318 \
        --contact-geometry round
    expect 2 "--spans '2.5' is not a whole number" en50318 --spans 2.5
    expect 2 "--steps 'ten' is not a whole number" bench_pantograph --steps ten
    expect_quiet 2 "--out: the name holds the control character 0x0a" en50318 --out $'a\nb'
}

en50318_out_exists() {
    mkdir en1
    echo "an earlier result" >en1/statistics.csv
    expect_quiet 2 "--out $scratch/en1 exists" en50318 "${en_short[@]}" --out "$scratch/en1"
    expect_quiet 2 "--out $scratch/en1 exists" en50318 "${en_short[@]}" --out "$scratch/en1/"
    [ "$(cat en1/statistics.csv)" = "an earlier result" ] || fail "en1/statistics.csv was changed"
    echo "notes" >en1/notes.txt
    expect_quiet 2 "holds 'notes.txt', which en50318 does not write" en50318 "${en_short[@]}" \
        --out "$scratch/en1" --force
    [ -e en1/notes.txt ] || fail "--force removed a folder with a foreign file"
    touch enfile
    expect_quiet 2 "--out $scratch/enfile --force: cannot replace it: it is not a folder" \
        en50318 "${en_short[@]}" --out "$scratch/enfile" --force
    no_leftovers
}

en50318_out_force() {
    en_run "$scratch/ena"
    checks=$((checks + 1))
    local f
    for f in parameters.json statistics.csv force_300kmh.csv; do
        [ -s "ena/$f" ] || fail "the short run wrote no ena/$f"
    done
    grep -q "^t_s,head_x_m,force_raw_N,force_filtered_N,head_displacement_m,uplift_support0_x0m_m,\
uplift_support1_x60m_m,uplift_support2_x120m_m$" ena/force_300kmh.csv ||
        fail "force_300kmh.csv has another header: $(head -1 ena/force_300kmh.csv)"
    grep -q '"railode": "' ena/parameters.json || fail "parameters.json names no version"
    cp ena/statistics.csv fresh.csv
    echo "marker of the earlier run" >>ena/statistics.csv
    touch ena/force_250kmh.csv # a file of an earlier run at another speed
    en_run "$scratch/ena" --force
    cmp -s ena/statistics.csv fresh.csv || fail "--force did not replace ena/statistics.csv"
    [ ! -e ena/force_250kmh.csv ] || fail "--force kept a file of the earlier run"
    no_leftovers
}

en50318_out_default() {
    checks=$((checks + 2))
    timeout 60 "$bin/en50318" "${en_short[@]}" >/dev/null 2>&1 || fail "default en50318 run 1 failed"
    timeout 60 "$bin/en50318" "${en_short[@]}" >/dev/null 2>&1 || fail "default en50318 run 2 failed"
    local n
    n=$(find out -mindepth 1 -maxdepth 1 -type d -name "en50318-*" | wc -l)
    [ "$n" -eq 2 ] || fail "two default en50318 runs made $n folders under out/: $(ls out)"
    no_leftovers
}

# en_interrupt SIGNAL STATUS DIR ARGS...: a run of 4 spans into DIR gets SIGNAL once its
# parameters are written (the run is then under way for seconds).
en_interrupt() {
    local sig=$1 status=$2 dir=$3 _
    shift 3
    checks=$((checks + 1))
    (
        trap - INT
        exec "$bin/en50318" --spans 4 --extra-spans 0 --out "$dir" "$@"
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$!
    for _ in $(seq 1 400); do
        compgen -G "$dir.*.partial/parameters.json" >/dev/null && break
        sleep 0.05
    done
    compgen -G "$dir.*.partial/parameters.json" >/dev/null || fail "en50318 never started writing"
    kill "-$sig" "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq "$status" ] || fail "en50318 killed by SIG$sig: exit $rc, expected $status"
    grep -q "en50318: interrupted: removed the unfinished $dir" "$scratch/int.err" ||
        fail "no message of the interruption: $(cat "$scratch/int.err")"
    no_leftovers
}

en50318_out_interrupt() {
    en_interrupt INT 130 "$scratch/eni"
    [ ! -e eni ] || fail "an interrupted en50318 run left $scratch/eni"
    en_interrupt TERM 143 "$scratch/ent"
    [ ! -e ent ] || fail "an interrupted en50318 run left $scratch/ent"
    en_run "$scratch/ene"
    cp ene/statistics.csv before.csv
    en_interrupt HUP 129 "$scratch/ene" --force
    grep -q "; $scratch/ene is as it was" "$scratch/int.err" ||
        fail "the message does not say that $scratch/ene is as it was: $(cat "$scratch/int.err")"
    cmp -s ene/statistics.csv before.csv || fail "the interrupted --force run changed ene"
    # started with SIGHUP ignored (nohup): the signal neither removes nor ends the run
    checks=$((checks + 1))
    (
        trap '' HUP
        exec "$bin/en50318" "${en_short[@]}" --out "$scratch/enh"
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$! _
    for _ in $(seq 1 400); do
        compgen -G "$scratch/enh.*.partial/parameters.json" >/dev/null && break
        sleep 0.05
    done
    kill -HUP "$pid" 2>/dev/null
    wait "$pid" || fail "en50318 with SIGHUP ignored: exit $? ($(cat "$scratch/int.err"))"
    [ -s enh/statistics.csv ] || fail "en50318 with SIGHUP ignored did not complete enh"
    no_leftovers
}

# plots: a stand-in gnuplot (fakebin/failbin of plot_file) writes the PNG into the folder
en50318_plot_file() {
    mkdir -p enfake enfail
    cat >enfake/gnuplot <<'END'
#!/bin/sh
out=$(sed -n "s/^set output '\(.*\)'$/\1/p")
echo PNG >"$out"
END
    printf '#!/bin/sh\ncat >/dev/null\nexit 1\n' >enfail/gnuplot
    chmod +x enfake/gnuplot enfail/gnuplot
    checks=$((checks + 3))
    PATH="$scratch/enfake:$PATH" timeout 60 "$bin/en50318" "${en_base[@]}" --out "$scratch/enp" \
        >/dev/null 2>&1 || fail "en50318 with a stand-in gnuplot failed"
    [ "$(cat enp/plot_250kmh.png 2>/dev/null)" = "PNG" ] || fail "en50318 wrote no plot_250kmh.png"
    [ "$(cat enp/plot_300kmh.png 2>/dev/null)" = "PNG" ] || fail "en50318 wrote no plot_300kmh.png"
    PATH="$scratch/enfail:$PATH" expect 0 "en50318: gnuplot did not write plot_300kmh.png: no \
plot for 300 km/h" en50318 "${en_short[@]}" --out "$scratch/enq"
    [ ! -e enq/plot_300kmh.png ] || fail "a failed plot left enq/plot_300kmh.png"
    [ -s enq/statistics.csv ] || fail "a failed plot stopped the run"
    if ! PATH=/usr/bin:/bin command -v gnuplot >/dev/null; then
        local err
        err=$(PATH=/usr/bin:/bin timeout 60 "$bin/en50318" "${en_base[@]}" --out "$scratch/enr" \
            2>&1 >/dev/null)
        [ "$(grep -c "gnuplot is not on PATH" <<<"$err")" -eq 1 ] ||
            fail "en50318 without gnuplot did not say so once: $err"
        [ -s enr/force_250kmh.csv ] && [ -s enr/force_300kmh.csv ] ||
            fail "en50318 without gnuplot did not go on"
    fi
    no_leftovers
}

# a folder name with a quote reaches gnuplot escaped ('' in its single-quoted strings)
en50318_plot_quoting() {
    mkdir -p enkeep
    cat >enkeep/gnuplot <<'END'
#!/bin/sh
tee -a script.gp | sed -n "s/^set output '\(.*\)'$/\1/p" | sed "s/''/'/g" | while read -r out; do
    echo PNG >"$out"
done
END
    chmod +x enkeep/gnuplot
    PATH="$scratch/enkeep:$PATH" en_run "$scratch/it's; print 'x"
    checks=$((checks + 2))
    [ "$(cat "it's; print 'x/plot_300kmh.png" 2>/dev/null)" = "PNG" ] ||
        fail "en50318 --out \"it's..\" wrote no plot"
    grep -qF "set output '$scratch/it''s; print ''x." script.gp ||
        fail "the output name is not escaped: $(grep output script.gp)"
    no_leftovers
}

# a signal while gnuplot runs ends gnuplot and removes the partial folder
en50318_plot_interrupt() {
    mkdir -p enslow
    cat >enslow/gnuplot <<'END'
#!/bin/sh
echo $$ >gnuplot.pid
exec sleep 30
END
    chmod +x enslow/gnuplot
    checks=$((checks + 1))
    rm -f gnuplot.pid
    (
        trap - INT
        PATH="$scratch/enslow:$PATH" exec "$bin/en50318" "${en_short[@]}" --out "$scratch/ens"
    ) >/dev/null 2>"$scratch/int.err" &
    local pid=$! _
    for _ in $(seq 1 400); do
        [ -s gnuplot.pid ] && break
        sleep 0.05
    done
    [ -s gnuplot.pid ] || fail "the stand-in gnuplot never started"
    kill -TERM "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 143 ] || fail "en50318 killed by SIGTERM while plotting: exit $rc, expected 143"
    [ ! -e ens ] || fail "an interrupted en50318 plot left $scratch/ens"
    sleep 0.2
    ! kill -0 "$(cat gnuplot.pid)" 2>/dev/null || fail "the stand-in gnuplot still runs"
    rm -f gnuplot.pid
    no_leftovers
}

en50318_write_fail() {
    expect_full 1 "en50318: writing the results to stdout failed: No space left on device" \
        en50318 "${en_short[@]}" --out "$scratch/enw"
    expect_full 1 "bench_pantograph: writing the results to stdout failed" bench_pantograph \
        --steps 5
    # a model that fails (a contact far too stiff for one ODE step per macro step) is exit 1
    # too, and leaves no folder
    expect 1 "en50318: 300 km/h: RO_" en50318 "${en_short[@]}" --contact-stiffness 1e9 \
        --sub-steps 1 --out "$scratch/enbad"
    [ ! -e enbad ] || fail "a failed en50318 run left $scratch/enbad"
    no_leftovers
}

en50318_warnings() {
    checks=$((checks + 2))
    local out
    out=$(timeout 60 "$bin/en50318" "${en_short[@]}" --out "$scratch/enwn" 2>/dev/null)
    grep -qE "^  warnings: (none|RO_WARN_[A-Z_]+ x [0-9]+(, RO_WARN_[A-Z_]+ x [0-9]+)*)$" \
        <<<"$out" || fail "en50318 printed no warnings line: $(tail -3 <<<"$out")"
    grep -qE "^summary: [0-9]+ of 8 cells within the EN 50318 ranges" <<<"$out" ||
        fail "en50318 printed no summary line: $(tail -3 <<<"$out")"
}

if declare -F "en50318_$class" >/dev/null; then "en50318_$class"; fi

# --- bench_vehicle: the checks of each class ----------------------------------------------
vehicle_missing_value() {
    expect 2 "option --preset needs a value" bench_vehicle --preset
}
vehicle_repeated() {
    expect 2 "option --speed-kmh is given twice" bench_vehicle --speed-kmh 1 --speed-kmh 2
}
vehicle_conflicts() {
    expect 2 "--critical-speed and --speed-kmh cannot be used together" bench_vehicle \
        --critical-speed --speed-kmh 200
    expect 2 "--from-kmh needs --critical-speed" bench_vehicle --from-kmh 100
    expect 2 "--rate-kmh-s belongs to --method falling" bench_vehicle --critical-speed \
        --rate-kmh-s 2
    expect 2 "belong to --method sweep" bench_vehicle --critical-speed --method falling \
        --duration 5
    expect 2 "--method 'bisect' is not one of sweep, falling" bench_vehicle --critical-speed \
        --method bisect
}
vehicle_range() {
    expect 2 "--speed-kmh 0 is out of range, expected (0, 500]" bench_vehicle --speed-kmh 0
    expect 2 "--primary-half-spacing 1.3 is out of range" bench_vehicle --primary-half-spacing 1.3
    expect 2 "--duration 2 is out of range, expected [3, 60]" bench_vehicle --critical-speed \
        --duration 2
    expect 2 "--preset 'tgv'" bench_vehicle --preset tgv
}
vehicle_non_numeric() {
    expect 2 "--sub-steps 'ten' is not a whole number" bench_vehicle --sub-steps ten
}
vehicle_write_fail() {
    expect_full 1 "bench_vehicle: writing the results to stdout failed" bench_vehicle \
        --length 1 --compare-steps 0
    # a model that fails is exit 1 with the cause: the seed preset rolls over (railode.h)
    expect 1 "the car body has rolled" bench_vehicle --preset seed --compare-steps 0
}
if declare -F "vehicle_$class" >/dev/null; then "vehicle_$class"; fi

case "$class" in
help | unknown | missing_value | repeated | conflicts | range | underflow | non_numeric | \
    out_exists | out_force | out_default | out_interrupt | plot_file | plot_quoting | \
    plot_interrupt | write_fail | warnings | profiles) "$class" ;;
*)
    echo "test_cli.sh: unknown class '$class'" >&2
    exit 2
    ;;
esac
if [ "$failures" -gt 0 ]; then
    echo "$class: $failures failures in $checks checks" >&2
    exit 1
fi
echo "$class: $checks checks passed"
