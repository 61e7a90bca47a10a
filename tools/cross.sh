#!/usr/bin/env bash
# The build and run environment of the FMUs' other platforms, in one place: fmu-pack builds with
# it, tools/test.sh tests with it, tools/platforms.py runs the closed loop with it.
#
#   bash tools/cross.sh check TARGET           exit 0 if TARGET can be built here, else print why
#   bash tools/cross.sh cargo TARGET ARGS...   cargo ARGS --target TARGET, with the target's linker
#                                              and C compiler (mingw-w64, aarch64-linux-gnu-gcc),
#                                              its std (rustup's, or built from the rust-src of
#                                              this rustc: -Zbuild-std) and, for cargo test and
#                                              cargo run, `cross.sh run TARGET` as the runner
#   bash tools/cross.sh can-run TARGET         exit 0 if programs of TARGET run here, else print why
#   bash tools/cross.sh run TARGET PROGRAM ARGS...
#                                              runs PROGRAM, built for TARGET: under wine (a test-only
#                                              prefix in target/wine) or under qemu-user
#   bash tools/cross.sh test                   the C-ABI tests of both FMI versions
#                                              (tests/c_api.rs, tests/c_api_fmi3.rs) built for every
#                                              TARGET and run under wine and qemu, and fmu-cosim
#                                              built for every TARGET (for tools/platforms.py)
#
# TARGET: x86_64-pc-windows-gnu or aarch64-unknown-linux-gnu. tools/toolchains.sh installs what
# this needs. Where a toolchain or a runner is missing, `test` says so in one line and goes on,
# and fails under CI=true.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
TARGETS=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu)

die() {
    echo "cross.sh: $*" >&2
    exit 2
}

# The GNU tool prefix of a target.
prefix() {
    case "$1" in
        x86_64-pc-windows-gnu) echo x86_64-w64-mingw32 ;;
        aarch64-unknown-linux-gnu) echo aarch64-linux-gnu ;;
        *) die "unknown target '$1' (${TARGETS[*]})" ;;
    esac
}

rustup_has() {
    command -v rustup >/dev/null && rustup target list --installed 2>/dev/null | grep -qx "$1"
}

source_of_std() {
    local src
    src="$(rustc --print sysroot)/lib/rustlib/src/rust/library"
    [ -f "$src/Cargo.lock" ]
}

# Why TARGET cannot be built here (nothing when it can).
why_not_build() {
    local gcc
    gcc="$(prefix "$1")-gcc"
    if ! command -v "$gcc" >/dev/null; then
        echo "no $gcc"
    elif ! rustup_has "$1" && ! source_of_std; then
        echo "no std for $1 (neither rustup's target nor the rust-src of $(rustc --version | awk '{print $1, $2}'))"
    fi
}

wine_program() {
    command -v wine64 || command -v wine || {
        # Debian's wine64 without its recommends has no wine64 on PATH.
        [ -x /usr/lib/wine/wine64 ] && echo /usr/lib/wine/wine64
    }
}

qemu_program() {
    command -v qemu-aarch64-static || command -v qemu-aarch64
}

# The root of the aarch64 libraries (Debian: libc6-arm64-cross), for qemu's loader.
aarch64_root() {
    local libc
    libc=$(aarch64-linux-gnu-gcc -print-file-name=libc.so.6 2>/dev/null || true)
    if [ -n "$libc" ] && [ -f "$libc" ]; then
        dirname "$(dirname "$(realpath "$libc")")"
    else
        echo /usr/aarch64-linux-gnu
    fi
}

# Why programs of TARGET cannot run here (nothing when they can).
why_not_run() {
    case "$1" in
        x86_64-pc-windows-gnu)
            if ! wine_program >/dev/null; then
                echo "no wine64 (Debian: wine64)"
            elif ! command -v x86_64-w64-mingw32-gcc >/dev/null; then
                echo "no x86_64-w64-mingw32-gcc (for wine's bcryptprimitives.dll stand-in)"
            fi
            ;;
        aarch64-unknown-linux-gnu)
            if ! qemu_program >/dev/null; then
                echo "no qemu-aarch64-static (Debian: qemu-user-static)"
            elif [ ! -e "$(aarch64_root)/lib/ld-linux-aarch64.so.1" ]; then
                echo "no aarch64 C library (Debian: libc6-arm64-cross)"
            fi
            ;;
        *) prefix "$1" >/dev/null ;;
    esac
}

# A wine prefix for the tests (target/wine), made once. Wine 8.0 has no bcryptprimitives.dll,
# which Rust's std imports (ProcessPrng) since 1.78, so any Rust DLL or program fails to load
# (error 126): a stand-in built from tools/wine/bcryptprimitives.c goes into the prefix's
# system32. It is for running the tests here only; the FMUs never carry it (Windows 10 and later
# have the real one).
wine_prefix() {
    export WINEPREFIX="$repo/target/wine" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
    local wine system32 stand_in source="$repo/tools/wine/bcryptprimitives.c"
    wine=$(wine_program)
    system32="$WINEPREFIX/drive_c/windows/system32"
    stand_in="$system32/bcryptprimitives.dll"
    mkdir -p "$repo/target"
    (
        flock 9
        if [ ! -f "$WINEPREFIX/system.reg" ]; then
            "$wine" wineboot --init >/dev/null 2>&1
            "$(dirname "$wine")/wineserver" -w 2>/dev/null || true
        fi
        if [ ! -f "$stand_in" ] || [ "$source" -nt "$stand_in" ]; then
            x86_64-w64-mingw32-gcc -shared -O2 -s -o "$stand_in" "$source" -ladvapi32
        fi
    ) 9>"$repo/target/wine.lock"
}

run() {
    local target="$1" why
    shift
    why=$(why_not_run "$target")
    [ -z "$why" ] || {
        echo "cross.sh: cannot run $target programs here: $why" >&2
        exit 1
    }
    case "$target" in
        x86_64-pc-windows-gnu)
            wine_prefix
            exec "$(wine_program)" "$@"
            ;;
        aarch64-unknown-linux-gnu)
            QEMU_LD_PREFIX="$(aarch64_root)" exec "$(qemu_program)" "$@"
            ;;
    esac
}

cargo_for() {
    local target="$1" sub="$2" gnu upper lower why
    shift 2
    why=$(why_not_build "$target")
    [ -z "$why" ] || {
        echo "cross.sh: cannot build for $target here: $why" >&2
        exit 1
    }
    gnu=$(prefix "$target")
    upper=$(echo "$target" | tr 'a-z-' 'A-Z_')
    lower=${target//-/_}
    export "CARGO_TARGET_${upper}_LINKER=$gnu-gcc" "CC_${lower}=$gnu-gcc" "AR_${lower}=$gnu-ar"
    export "CARGO_TARGET_${upper}_RUNNER=bash $repo/tools/cross.sh run $target"
    local std=()
    if ! rustup_has "$target"; then
        # std from its source (tools/toolchains.sh put it where cargo looks).
        export RUSTC_BOOTSTRAP=1
        std=(-Zbuild-std)
    fi
    exec "${CARGO:-cargo}" "$sub" "${std[@]}" --target "$target" "$@"
}

# The C-ABI tests: the exports of both FMI versions driven through the C ABI, with the other side
# of the loop as a plain-Rust model (tests/c_api.rs, tests/c_api_fmi3.rs), in the `fmu` profile
# (the one the FMUs are built with, so std is built once per target).
test_all() {
    local target why failed=0
    for target in "${TARGETS[@]}"; do
        why=$(why_not_build "$target")
        [ -n "$why" ] || why=$(why_not_run "$target")
        if [ -n "$why" ]; then
            echo "cross.sh: the C-ABI tests for $target did not run: $why"
            [ "${CI:-}" = true ] && failed=1
            continue
        fi
        echo "-- the C-ABI tests built for $target, run under $(case $target in *windows*) echo wine ;; *) echo qemu-user ;; esac)"
        (cd "$repo" && nice -n 10 bash tools/cross.sh cargo "$target" test -q --profile fmu \
            --test c_api --test c_api_fmi3) || failed=1
        # The master for the closed loop from the packed FMUs (python-tests/test_platforms.py).
        (cd "$repo" && nice -n 10 bash tools/cross.sh cargo "$target" build -q --profile fmu \
            -p fmu-cosim) || failed=1
    done
    return $failed
}

[ $# -ge 1 ] || die "usage: bash tools/cross.sh check|cargo|can-run|run|test ..."
command="$1"
shift
case "$command" in
    check)
        [ $# -eq 1 ] || die "usage: bash tools/cross.sh check TARGET"
        why=$(why_not_build "$1")
        [ -z "$why" ] || {
            echo "$why"
            exit 1
        }
        ;;
    can-run)
        [ $# -eq 1 ] || die "usage: bash tools/cross.sh can-run TARGET"
        why=$(why_not_run "$1")
        [ -z "$why" ] || {
            echo "$why"
            exit 1
        }
        ;;
    cargo)
        [ $# -ge 2 ] || die "usage: bash tools/cross.sh cargo TARGET SUBCOMMAND [ARGS...]"
        cargo_for "$@"
        ;;
    run)
        [ $# -ge 2 ] || die "usage: bash tools/cross.sh run TARGET PROGRAM [ARGS...]"
        run "$@"
        ;;
    test)
        test_all
        ;;
    *) die "unknown command '$command' (check, cargo, can-run, run, test)" ;;
esac
