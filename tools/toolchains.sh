#!/usr/bin/env bash
# Installs what the FMUs' other platforms need (Windows x86_64, Linux aarch64) on Debian:
#
#   bash tools/toolchains.sh build   the linkers (mingw-w64's gcc, gcc-aarch64-linux-gnu with
#                                    libc6-dev-arm64-cross) and the std of both targets
#   bash tools/toolchains.sh test    the same, and what runs their programs here: wine64 and
#                                    qemu-user-static
#
# Packages come from apt-get, which needs root. The std of a target is rustup's where
# `rustup target list --installed` has it (on a machine with the internet, `rustup target add
# x86_64-pc-windows-gnu aarch64-unknown-linux-gnu` is all it takes); else tools/cross.sh builds
# std from its source (-Zbuild-std), and this script fetches that source for exactly this rustc:
# Debian's package rust-src of the same upstream version as `rustc --version`, from the Debian
# mirror that the machine's apt is configured with (read from apt, never written here), through
# a private apt state (the system's sources and lists stay as they are). It is unpacked into
# ~/.cache/flexible-joint-fmu and linked where cargo looks for it,
# $(rustc --print sysroot)/lib/rustlib/src/rust.
#
# Quiet when everything is there. Otherwise it installs what it can and, for what it could not,
# prints one line (what and why; the details are in target/toolchains.log) and exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
purpose="${1:-build}"
case "$purpose" in
    build | test) ;;
    *)
        echo "usage: bash tools/toolchains.sh build|test" >&2
        exit 2
        ;;
esac
mkdir -p target
log=target/toolchains.log
: >"$log"
problems=()

# --- Debian packages -----------------------------------------------------------------------
packages=(gcc-mingw-w64-x86-64-win32 gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
if [ "$purpose" = test ]; then
    packages+=(wine64 qemu-user-static)
fi
installed() { [ "$(dpkg-query -W -f='${db:Status-Status}' "$1" 2>/dev/null)" = installed ]; }
missing=()
if command -v dpkg-query >/dev/null; then
    for p in "${packages[@]}"; do
        installed "$p" || missing+=("$p")
    done
else
    problems+=("not a Debian system: install the equivalents of ${packages[*]} yourself")
fi
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" != 0 ]; then
        problems+=("${missing[*]} not installed (apt-get needs root)")
    elif ! {
        apt-get update -qq &&
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
    } >>"$log" 2>&1; then
        problems+=("apt-get could not install ${missing[*]}")
    fi
fi

# --- The std of the cross targets ----------------------------------------------------------
targets=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu)
version=$(rustc --version | awk '{print $2}')
sysroot=$(rustc --print sysroot)
src="$sysroot/lib/rustlib/src/rust"
std_needed=no
for t in "${targets[@]}"; do
    if ! { command -v rustup >/dev/null && rustup target list --installed 2>/dev/null | grep -qx "$t"; }; then
        std_needed=yes
    fi
done
# The source is there when rustup's rust-src component is installed, or when the linked
# Debian source is of this version (its src/version).
have_source() {
    { command -v rustup >/dev/null && rustup component list --installed 2>/dev/null | grep -q '^rust-src'; } ||
        { [ -f "$src/library/Cargo.lock" ] && [ "$(cat "$src/src/version" 2>/dev/null)" = "$version" ]; }
}

# Fetches Debian's rust-src of this rustc's version into $1 (a directory); prints why not.
fetch_rust_src() {
    local dest="$1" state="$1/apt" mirror suite found=""
    . /etc/os-release
    mirror=$(apt-get indextargets --format '$(SITE)' "Release: ${VERSION_CODENAME:-}" \
        "Identifier: Packages" "Component: main" 2>/dev/null | head -n 1)
    if [ -z "$mirror" ]; then
        echo "no Debian mirror for '${VERSION_CODENAME:-?}' main in the apt configuration"
        return 1
    fi
    mkdir -p "$state/lists/partial" "$state/cache/archives/partial"
    local opts=(-o "Dir::Etc::SourceList=$state/sources.list" -o Dir::Etc::SourceParts=/dev/null
        -o "Dir::State::Lists=$state/lists" -o "Dir::Cache=$state/cache"
        -o Dir::State::status=/dev/null -o APT::Sandbox::User=root -o Debug::NoLocking=1)
    # The suites that carry rust-src of recent rustc versions, the likeliest first.
    for suite in trixie-backports trixie testing unstable; do
        echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $mirror $suite main" \
            >"$state/sources.list"
        rm -rf "$state/lists"/*Packages* "$state/lists"/*Release*
        apt-get "${opts[@]}" -qq update >>"$log" 2>&1 || continue
        found=$(apt-cache "${opts[@]}" madison rust-src 2>>"$log" |
            awk -F'|' -v v="$version" '{gsub(/ /, "", $2)} index($2, v "+") == 1 {print $2; exit}')
        [ -n "$found" ] && break
    done
    if [ -z "$found" ]; then
        echo "no rust-src $version in Debian's trixie-backports, trixie, testing or unstable"
        return 1
    fi
    if ! (cd "$dest" && apt-get "${opts[@]}" -qq download "rust-src=$found") >>"$log" 2>&1; then
        echo "apt-get could not download rust-src=$found"
        return 1
    fi
    # Only library/ (std's crates and their Cargo.lock) and src/version are kept.
    rm -rf "$dest/unpacked" "$dest/rust"
    dpkg-deb -x "$dest"/rust-src_*.deb "$dest/unpacked"
    local unpacked="$dest/unpacked/usr/src/rustc-$version"
    if [ "$(cat "$unpacked/src/version" 2>/dev/null)" != "$version" ]; then
        echo "rust-src=$found does not hold the library of rustc $version"
        return 1
    fi
    mkdir -p "$dest/rust/src"
    mv "$unpacked/library" "$dest/rust/library"
    cp "$unpacked/src/version" "$dest/rust/src/version"
    rm -rf "$dest/unpacked" "$dest"/rust-src_*.deb "$state"
}

if [ "$std_needed" = yes ] && ! have_source; then
    cache="${XDG_CACHE_HOME:-$HOME/.cache}/flexible-joint-fmu/rust-src-$version"
    library="$cache/rust"
    why=""
    if [ ! -f "$library/library/Cargo.lock" ]; then
        mkdir -p "$cache"
        why=$(fetch_rust_src "$cache") || true
    fi
    if [ -z "$why" ]; then
        mkdir -p "$(dirname "$src")"
        if [ -L "$src" ] || [ ! -e "$src" ]; then
            ln -sfn "$library" "$src" 2>>"$log" || why="cannot link it into $sysroot"
        else
            why="$src exists and is not the source of rustc $version"
        fi
    fi
    if [ -n "$why" ]; then
        problems+=("no std for ${targets[*]}: $why")
    elif ! have_source; then
        problems+=("no std for ${targets[*]}: the source linked at $src is not of rustc $version")
    fi
fi

if [ ${#problems[@]} -gt 0 ]; then
    msg=$(printf '%s; ' "${problems[@]}")
    echo "toolchains: ${msg%; }" | tee -a "$log" >&2
    exit 1
fi
