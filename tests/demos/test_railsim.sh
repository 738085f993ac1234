#!/usr/bin/env bash
# tests/demos/test_railsim.sh - the integrated program as a user runs it:
#   test_railsim.sh RAILSIM CHECKER CASE
# RAILSIM the program, CHECKER railsim_folder_check.  Cases:
#   short      a shortened copy of the default (4 spans, the section spans 2 and 3, a 230 m
#              run): completes, every output finite, the folder complete and readable back
#              (railsim_folder_check), Fm of the flexible run inside EN 50318's 110..120 N
#   determinism the same short run twice: identical time series, statistics and settle CSV
#   compare    the short run under the three catenary models: three different sigmas, the
#              rigid wire's farthest from the flexible one
#   default    the embedded default, whole (label long): Fm inside 110..120 N, the folder
#              read back; run twice, identical CSV files
#   badinput   bad options, a missing scenario file, a bad --set, an existing --out: exit 2
#              with the culprit named, no folder made
#   scenarios  every ready scenario file of demos/scenarios/ reads to its preset: the
#              resolved dump of the file equals that of --preset NAME, byte for byte
#   interrupt  SIGTERM mid-run (the default run): exit 143, what was computed kept in DIR-partial, marked
#              partial in its scenario.json
set -u
railsim=$1
check=$2
case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
# 4 spans after the 3 extra ones (x = 180 m): the section spans 2 and 3 of the four
short=(--set catenary.span_count=4 --set statistics.section_start=240
       --set statistics.section_end=360 --set run.length=230 --quiet)
sigma() { # sigma of catenary model $2 in statistics.csv $1
    awk -F, -v m="$2" 'NR > 1 && $1 == m && $2 == 0 { print $6 }' "$1"
}
case $case in
short)
    "$railsim" "${short[@]}" --out "$work/a" || fail "short run: exit $?"
    "$check" "$work/a" 110 120 || fail "the short run's folder"
    ;;
determinism)
    "$railsim" "${short[@]}" --out "$work/a" >/dev/null || fail "run 1: exit $?"
    "$railsim" "${short[@]}" --out "$work/b" >/dev/null || fail "run 2: exit $?"
    for f in timeseries.csv statistics.csv settle.csv scenario.ini; do
        if cmp -s "$work/a/$f" "$work/b/$f"; then echo "  $f identical"
        else fail "$f differs between two identical runs"; fi
    done
    ;;
compare)
    "$railsim" "${short[@]}" --compare --out "$work/c" || fail "compare: exit $?"
    "$check" "$work/c" || fail "the compare run's folder"
    f=$(sigma "$work/c/statistics.csv" flexible)
    r=$(sigma "$work/c/statistics.csv" rigid)
    l=$(sigma "$work/c/statistics.csv" lumped)
    echo "  sigma: flexible $f N, rigid $r N, lumped $l N"
    awk -v f="$f" -v r="$r" -v l="$l" 'function a(x) { return x < 0 ? -x : x }
        BEGIN { exit !(f != "" && r != "" && l != "" && f != r && f != l && r != l &&
                       a(r - f) > a(l - f)) }' ||
        fail "the three sigmas are not all different with the rigid one farthest from the flexible"
    ;;
default)
    "$railsim" --quiet --out "$work/d" || fail "default run: exit $?"
    "$check" "$work/d" 110 120 || fail "the default run's folder"
    "$railsim" --quiet --out "$work/e" >/dev/null || fail "default run 2: exit $?"
    for f in timeseries.csv statistics.csv settle.csv; do
        if cmp -s "$work/d/$f" "$work/e/$f"; then echo "  $f identical in two default runs"
        else fail "$f differs between two default runs"; fi
    done
    ;;
badinput)
    expect() { # expect NAME WANTED-TEXT ARGS...: exit 2, stderr naming WANTED-TEXT, no folder
        local name=$1 want=$2
        shift 2
        local err rc
        err=$("$railsim" "$@" --out "$work/bad" 2>&1 >/dev/null)
        rc=$?
        if [ $rc -ne 2 ]; then fail "$name: exit $rc, expected 2 ($err)"
        elif ! grep -qF -- "$want" <<<"$err"; then fail "$name: message without '$want': $err"
        else echo "  $name: $err"; fi
        [ -e "$work/bad" ] && fail "$name: a folder was made"
        rm -rf "$work/bad"
    }
    expect "unknown option" "--bogus" --bogus
    expect "repeated option" "--out" --out x
    expect "missing scenario file" "$work/none.ini" "$work/none.ini"
    expect "unknown preset" "nosuch" --preset nosuch
    expect "--set without =" "nokey" --set nokey
    expect "run longer than the wire" "[run] length" --set run.length=5000
    expect "section beyond the run" "[statistics] section_start" --set run.length=100
    expect "lumped with the joint contact" "[pantograph] contact_mode" --compare \
        --set pantograph.contact_mode=ode_joint
    mkdir -p "$work/exists"
    err=$("$railsim" "${short[@]}" --out "$work/exists" 2>&1 >/dev/null)
    rc=$?
    [ $rc -eq 2 ] && grep -qF "exists" <<<"$err" && echo "  existing --out: $err" ||
        fail "existing --out: exit $rc: $err"
    ;;
interrupt)
    # the whole default run without its settling phase: the folder DIR.PID.partial appears
    # when the run starts; two seconds later it is midway (the run takes > 7 s of wall time)
    "$railsim" --quiet --set run.settle_time=0 --out "$work/i" >/dev/null 2>"$work/i.err" &
    pid=$!
    for _ in $(seq 1 600); do
        compgen -G "$work/i.*.partial" >/dev/null && break
        sleep 0.1
    done
    sleep 2
    kill -TERM $pid
    wait $pid
    rc=$?
    echo "  exit $rc after SIGTERM: $(tail -1 "$work/i.err")"
    [ $rc -eq 143 ] || fail "exit $rc after SIGTERM, expected 143"
    [ -e "$work/i" ] && fail "the interrupted run was committed as a complete folder"
    grep -q '"status":[[:space:]]*"partial"' "$work/i-partial/scenario.json" 2>/dev/null ||
        fail "no $work/i-partial/scenario.json marked partial"
    [ -s "$work/i-partial/timeseries.csv" ] || fail "no time series kept"
    ;;
scenarios)
    dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../demos/scenarios" && pwd)
    n=0
    for f in "$dir"/*.ini; do
        name=$(basename "$f" .ini)
        "$railsim" "$f" --dump-default >"$work/file.ini" 2>"$work/err" || fail "$name.ini: $(cat "$work/err")"
        "$railsim" --preset "$name" --dump-default >"$work/preset.ini" || fail "--preset $name"
        if cmp -s "$work/file.ini" "$work/preset.ini"; then echo "  $name.ini = --preset $name"
        else fail "$name.ini does not read to --preset $name: $(diff "$work/file.ini" "$work/preset.ini" | head -5)"; fi
        n=$((n + 1))
    done
    [ $n -ge 6 ] || fail "only $n scenario files"
    ;;
*) fail "unknown case $case" ;;
esac
[ $failures -eq 0 ] && echo ok || echo "$failures failure(s)"
exit $((failures > 0))
