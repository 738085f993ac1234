#!/usr/bin/env bash
# tests/demos/test_teach.sh - the teaching demos (demos/teach/) run into a temporary folder and
# their printed figures checked against references computed here, independently of the demo:
#   test_teach.sh BINDIR DEMO        DEMO: cantilever | wave | creep_curves | klingel | rigid_wire
#   cantilever   Euler-Bernoulli P L^3 / (3 E I) and q L^4 / (8 E I) from the demo's default
#                beam (L 2 m, E 2.07e11 Pa, square 0.1 m) and the printed load: within 1 % at
#                32 elements (the cubic element is exact at the nodes: measured 1e-7); the
#                large load P L^2 / EI = 3 against the elastica's tip drop 0.60325 L (Bisshopp &
#                Drucker 1945, inextensible) within 0.3 % (the axial stretch of the extensible
#                beam: 0.06 %), and the linear theory more than 50 % above it;
#   wave         the front speed against c = sqrt(T / (rho A)) = sqrt(20000 / 1.35) within 2 %
#                (bending: +0.25 % at the pulse's wavenumber; the front's timing at 0.5 ms
#                steps over 0.49 s: 0.1 %);
#   creep_curves a circular patch (a = b = 5 mm) at nu = 0.25, a node of Kalker's table
#                (tests/data/kalker_coefficients.csv, Kalker 1990 Table E.3, C11 = 4.12): the
#                slopes of FASTSIM and Polach at small creepage within 1 % of G a b C11, the
#                forces at 10 xi_c within 1 % of mu N = 0.3 x 1e5 N;
#   klingel      the wavelength against 2 pi sqrt(r0 e0 / lambda), lambda = 0.1 and the printed
#                r0, e0 (r0 within 3 mm of the nominal 0.46 m, e0 within 0.70 .. 0.78 m, half
#                the contact spacing of a 1435 mm track) within 3 % (the wheelset's roll and
#                inertia: measured -0.5 %);
#   rigid_wire   both means within 10 % of the static uplift force 120 N (the mean contact
#                force carries the uplift), and the two sigmas apart by more than a factor 2.
# Every demo: the folder holds its CSV (a header naming units) and, with gnuplot on PATH, its
# PNG; a second run into the same folder is refused (exit 2) and leaves it as it was.
set -u
bin=$(cd "$1" && pwd)
demo=$2
data=$(cd "$(dirname "${BASH_SOURCE[0]}")/../data" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_teach.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
# check NAME GOT WANT RELTOL: |GOT / WANT - 1| <= RELTOL (printed either way)
check() {
    if awk -v g="$2" -v w="$3" -v t="$4" 'BEGIN { if (g == "" || w == 0) exit 1; d = g / w - 1;
            if (d < 0) d = -d; exit !(d <= t) }'; then
        printf '  %-46s %14.8g (reference %14.8g, tolerance %g) ok\n' "$1" "$2" "$3" "$4"
    else
        printf '  %-46s %14s (reference %14s, tolerance %s) FAILED\n' "$1" "$2" "$3" "$4"
        fail "$1: $2, expected $3 within $4"
    fi
}
# truth NAME EXPR: an awk condition that must hold
truth() {
    if awk "BEGIN { exit !($2) }"; then echo "  $1 ok"; else
        echo "  $1 FAILED"
        fail "$1 ($2)"
    fi
}
calc() { awk "BEGIN { printf \"%.12g\", $1 }"; }
# field TEXT PATTERN: the first number after PATTERN (a sed regular expression) in TEXT
field() { sed -n "s/.*$2 *\([-+0-9.eE]*\).*/\1/p" <<<"$1" | head -1; }

run() {
    local out rc
    out=$(timeout 120 "$bin/teach_$demo" --out "$tmp/run" "$@")
    rc=$?
    [ $rc -eq 0 ] || fail "teach_$demo $*: exit $rc"
    echo "$out"
}

case "$demo" in
cantilever)
    out=$(run)
    echo "$out"
    EI=$(calc "2.07e11 * 0.1^4 / 12")
    line=$(grep '^tip load' <<<"$out")
    P=$(field "$line" 'P =')
    check "tip load: deflection / (P L^3 / (3 E I))" "$(field "$line" 'tip deflection')" \
        "$(calc "$P * 8 / (3 * $EI)")" 0.01
    line=$(grep '^uniform load' <<<"$out")
    q=$(field "$line" 'q =')
    check "own weight: deflection / (q L^4 / (8 E I))" "$(field "$line" 'tip deflection')" \
        "$(calc "$q * 16 / (8 * $EI)")" 0.01
    line=$(grep '^large tip load' <<<"$out")
    drop=$(field "$line" 'tip drop')
    check "P L^2 / EI = 3: tip drop / L against the elastica" "$drop" 0.60325 0.003
    truth "linear theory more than 50 % above the drop" "$(field "$line" 'linear theory') > 1.5 * $drop"
    csv=convergence.csv png=cantilever.png
    ;;
wave)
    out=$(run)
    echo "$out"
    check "front speed / sqrt(T / (rho A))" "$(field "$out" 'front speed')" "$(calc "sqrt(20000 / 1.35)")" 0.02
    csv=stations.csv png=wave.png
    ;;
creep_curves)
    out=$(run --a 5e-3 --b 5e-3 --nu 0.25)
    echo "$out"
    c11=$(awk -F, '$1 == "a=b" { print $5 }' "$data/kalker_coefficients.csv")
    slope=$(calc "82e9 * 5e-3 * 5e-3 * $c11")
    line=$(grep '^slope at' <<<"$out")
    check "FASTSIM slope / (G a b C11), C11 = $c11" "$(field "$line" 'FASTSIM')" "$slope" 0.01
    check "Polach slope / (G a b C11)" "$(field "$line" 'Polach')" "$slope" 0.01
    line=$(grep '^saturation at' <<<"$out")
    check "FASTSIM force at 10 xi_c / (mu N)" "$(field "$line" 'FASTSIM')" 30000 0.01
    check "Polach force at 10 xi_c / (mu N)" "$(field "$line" 'Polach')" 30000 0.01
    csv=creep_curves.csv png=creep_curves.png
    ;;
klingel)
    out=$(run)
    echo "$out"
    r0=$(field "$out" 'r0 =')
    e0=$(field "$out" 'e0 =')
    check "r0 against the nominal 0.46 m" "$r0" 0.46 0.0065
    truth "e0 = $e0 m within 0.70 .. 0.78 m" "$e0 >= 0.70 && $e0 <= 0.78"
    check "wavelength / (2 pi sqrt(r0 e0 / lambda))" "$(field "$out" 'wavelength')" \
        "$(calc "2 * 3.14159265358979 * sqrt($r0 * $e0 / 0.1)")" 0.03
    csv=klingel.csv png=klingel.png
    ;;
rigid_wire)
    out=$(run)
    echo "$out"
    ff=$(field "$(grep '^flexible' <<<"$out")" 'Fm')
    sf=$(field "$(grep '^flexible' <<<"$out")" 'sigma')
    fr=$(field "$(grep '^rigid' <<<"$out")" 'Fm')
    sr=$(field "$(grep '^rigid' <<<"$out")" 'sigma')
    check "flexible catenary: Fm / F0" "$ff" 120 0.10
    check "rigid wire: Fm / F0" "$fr" 120 0.10
    truth "sigma rigid $sr N and flexible $sf N apart by more than 2x" \
        "$sf > 0 && $sr > 0 && ($sr > 2 * $sf || $sf > 2 * $sr)"
    csv=force.csv png=rigid_wire.png
    ;;
*)
    echo "test_teach.sh: unknown demo $demo" >&2
    exit 2
    ;;
esac

# the folder: the CSV's header names units (an underscore-unit suffix), the PNG with gnuplot
head -1 "$tmp/run/$csv" | grep -q '_[a-zA-Z/]*[,]' || fail "$csv: no header with units"
if command -v gnuplot >/dev/null 2>&1; then
    [ -s "$tmp/run/$png" ] || fail "$png missing although gnuplot is on PATH"
fi
# never overwriting an earlier run
before=$(ls -l --time-style=+%s.%N "$tmp/run" | md5sum)
"$bin/teach_$demo" --out "$tmp/run" >/dev/null 2>"$tmp/err"
rc=$?
[ $rc -eq 2 ] || fail "a second run into the same folder: exit $rc, expected 2"
[ "$before" = "$(ls -l --time-style=+%s.%N "$tmp/run" | md5sum)" ] || fail "the earlier run was changed"
echo "  second run into the folder refused: $(head -1 "$tmp/err")"
if [ $failures -gt 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "all checks passed"
