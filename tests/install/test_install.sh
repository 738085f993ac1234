#!/usr/bin/env bash
# tests/install/test_install.sh - railode as another ODE program uses it:
#   test_install.sh BUILD SOURCE LIBDIR INCLUDEDIR CMAKE CC PKG_CONFIG SANITIZE
# installs the build tree BUILD into a temporary prefix (cmake --install BUILD --prefix),
# checks what lies where (GNUInstallDirs: LIBDIR, INCLUDEDIR/railode), that every installed
# header compiles on its own from the installed tree, no internal header is installed and
# every other header of ancf/, contact/ and plugin/ is,
# then builds SOURCE/demos/embed three ways against the prefix:
#   cmake: find_package(railode CONFIG) (CMAKE_PREFIX_PATH = the prefix)
#   pc-cmake: the same CMakeLists.txt with -DEMBED_WITH_PKG_CONFIG=ON (railode.pc)
#   pc-cc: CC embed.c $(pkg-config --static --cflags --libs railode), no CMake at all
# and runs each over two spans (embed --spans 2).  The checks on its output:
#   - the car body (the user's own body on the user's own slider joint) runs at 250 km/h:
#     v = 69.4444 m/s to 1e-3, x = v t to 1 cm (ODE's motor holds the joint's speed);
#   - the mean contact force Fm within 10 N of the static force F0 = 120 N: the pantograph's
#     vertical momentum balance gives Fm = F0 - k2 <dz> - c2 dz(T)/T - dp/T (frame-to-roof
#     spring k2 = 50 N/m and damper c2 = 90 N s/m of the default pantograph, dz the frame's
#     displacement from its static height, dp the levels' momentum change over the
#     stretch, T = 1.73 s): 10 N takes the frame 0.2 m off its static height on average, or
#     the 22.2 kg of the levels 0.8 m/s of speed, where the wire's uplift is some 5 cm
#     (EN 50318: 48-55 mm at a support);
#   - the standard deviation sigma within [13, 46.5] N, half to 1.5 times EN 50318's
#     26-31 N at 250 km/h (for spans 5 and 6 of a line with extra spans; here the first
#     two spans, from the anchored end): a wire whose stiffness varies along the span must
#     vary the force, a rigid or unloaded one would not;
#   - every figure finite, and the three builds print the same figures (the numerics are in
#     the installed libraries).
# SANITIZE = 1 (the sanitizer build): the example is compiled and linked with the same
# -fsanitize flags as the libraries.
set -u
build=$1 source=$2 libdir=$3 includedir=$4 cmake=$5 cc=$6 pkgconfig=$7 sanitize=$8
scratch=$(mktemp -d "${TMPDIR:-/tmp}/railode_install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
# run LOG CMD...: runs CMD with its output in LOG; on failure prints the log and stops
run() {
    local log=$1
    shift
    if ! "$@" >"$log" 2>&1; then
        cat "$log" >&2
        echo "FAIL: $* (log above)" >&2
        exit 1
    fi
}
flags=()
cflags=""
if [ "$sanitize" = 1 ]; then
    cflags="-fsanitize=address,undefined -fno-omit-frame-pointer"
    flags=(-DCMAKE_C_FLAGS="$cflags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined")
fi

# 1. install, and what lies where
run "$scratch/install.log" "$cmake" --install "$build" --prefix "$prefix"
echo "installed into $prefix: $(grep -c Installing "$scratch/install.log") files"
for f in "$libdir/libancf.a" "$libdir/libwrcontact.a" "$libdir/librailode.a" \
         "$libdir/pkgconfig/railode.pc" "$libdir/cmake/railode/railodeConfig.cmake" \
         "$libdir/cmake/railode/railodeConfigVersion.cmake" "$includedir/railode/railode.h"; do
    [ -f "$prefix/$f" ] || fail "$f is not installed"
done
headers=("$prefix/$includedir"/railode/*.h)
echo "headers in $includedir/railode: ${#headers[@]}"
export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
pcflags=$("$pkgconfig" --cflags railode) || fail "pkg-config --cflags railode failed"
for h in "${headers[@]}"; do
    name=$(basename "$h")
    case "$name" in
    *internal* | ancf_element.h | ancf_gauss.h) fail "internal header $name is installed" ;;
    esac
    # shellcheck disable=SC2086
    echo "#include \"$name\"" | "$cc" -std=c11 -Wall -Wextra -Werror -fsyntax-only $pcflags -x c - ||
        fail "$name does not compile on its own from the installed tree"
done
# and every public header of the sources is installed (the internal ones, CONTRIBUTING.md
# "Headers": *_internal.h, ancf_element.h, ancf_gauss.h), so a new one is not forgotten
for h in "$source"/ancf/*.h "$source"/contact/*.h "$source"/plugin/*.h; do
    name=$(basename "$h")
    case "$name" in
    *internal* | ancf_element.h | ancf_gauss.h) ;;
    *) [ -f "$prefix/$includedir/railode/$name" ] || fail "public header $name is not installed" ;;
    esac
done

# 2. the three builds of demos/embed, outside the source tree
run "$scratch/cmake-configure.log" "$cmake" -S "$source/demos/embed" -B "$scratch/cmake" \
    -DCMAKE_C_COMPILER="$cc" -DCMAKE_PREFIX_PATH="$prefix" ${flags[@]+"${flags[@]}"}
found=$(grep '^railode_DIR:' "$scratch/cmake/CMakeCache.txt" | cut -d= -f2)
[ "$found" = "$prefix/$libdir/cmake/railode" ] || fail "find_package found railode in '$found', not the prefix"
run "$scratch/cmake-build.log" "$cmake" --build "$scratch/cmake"
run "$scratch/pc-cmake-configure.log" "$cmake" -S "$source/demos/embed" -B "$scratch/pc-cmake" \
    -DCMAKE_C_COMPILER="$cc" -DEMBED_WITH_PKG_CONFIG=ON ${flags[@]+"${flags[@]}"}
run "$scratch/pc-cmake-build.log" "$cmake" --build "$scratch/pc-cmake"
mkdir -p "$scratch/pc-cc"
# shellcheck disable=SC2046,SC2086
run "$scratch/pc-cc.log" "$cc" -std=c11 -O2 $cflags "$source/demos/embed/embed.c" -o "$scratch/pc-cc/embed" \
    $("$pkgconfig" --static --cflags --libs railode)
echo "pkg-config --static --libs railode: $("$pkgconfig" --static --libs railode)"

# 3. each runs two spans; the figures
reference=""
for variant in cmake pc-cmake pc-cc; do
    out=$scratch/$variant.out
    if ! timeout 300 "$scratch/$variant/embed" --spans 2 >"$out" 2>"$scratch/$variant.err"; then
        cat "$out" "$scratch/$variant.err" >&2
        fail "$variant: embed --spans 2 failed"
        continue
    fi
    echo "$variant:"
    sed 's/^/  /' "$out"
    # awk: the checks above, one message per failed check
    awk -v variant="$variant" '
        function finite(v) { return v == v + 0 && v - v == 0 }
        /car body at/ { x = $7; v = $9; t = $12; f0 = $16 }
        /mean contact force/ { n = substr($8, 2); fm = $13; sd = $17 }
        END {
            bad = ""
            if (!finite(x) || !finite(v) || !finite(t) || !finite(f0) || !finite(fm) || !finite(sd))
                bad = bad " a figure is missing or not finite;"
            if (n < 1000) bad = bad " " n " samples, expected > 1000;"
            if (v - 69.4444 > 1e-3 || 69.4444 - v > 1e-3) bad = bad " car speed " v " m/s;"
            if (x - v * t > 0.01 || v * t - x > 0.01) bad = bad " car at " x " m, v t = " v * t " m;"
            if (f0 - 120 > 1e-6 || 120 - f0 > 1e-6) bad = bad " static force " f0 " N, expected 120 N;"
            if (fm - f0 > 10 || f0 - fm > 10) bad = bad " Fm = " fm " N, expected within 10 N of F0;"
            if (sd < 13 || sd > 46.5) bad = bad " sigma = " sd " N, expected [13, 46.5] N;"
            if (bad != "") { print variant ":" bad; exit 1 }
            printf "  checked: v %.4f m/s, Fm - F0 = %+.3f N (limit 10 N), sigma %.3f N in [13, 46.5]\n", v, fm - f0, sd
        }' "$out" || fail "$variant: the figures are not plausible (above)"
    figures=$(grep -v '^embed: railode' "$out")
    if [ -z "$reference" ]; then
        reference=$figures
    elif [ "$figures" != "$reference" ]; then
        fail "$variant prints other figures than the cmake build"
    fi
done
if [ "$failures" -gt 0 ]; then
    echo "$failures check(s) failed" >&2
    exit 1
fi
echo "all checks passed"
