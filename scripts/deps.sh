#!/usr/bin/env bash
# Installs the Debian packages knot needs, only those that are missing.
# Usage: scripts/deps.sh [extra packages...]   (sourced by scripts/test and scripts/demo)
set -euo pipefail

knot_packages=(cmake g++ ninja-build libsdl2-dev libglm-dev libstb-dev doctest-dev libcli11-dev zlib1g-dev libexpat1-dev libxmp-dev pkg-config)
# Not needed to build or test knot, only run by it: ffmpeg for `knot render
# --video` (its tests say they skipped without it). CI installs these too
# (.ci/run), so its run of the README test command includes those tests.
knot_optional_packages=(ffmpeg)

knot_install_missing() {
    local missing=()
    local p
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "knot: installing missing Debian packages: ${missing[*]}" >&2
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null || { echo "knot: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
        sudo=(sudo)
    fi
    "${sudo[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

# One configuration for scripts/demo and scripts/test, so neither throws away
# the other's CMake cache (a rebuild of everything): g++, no sanitizers.
#   knot_configure BUILD_DIR [cmake flags...]
knot_configure() {
    local build="$1"
    shift
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="${KNOT_CXX:-g++}" "$@" >/dev/null
}

# Builds quietly: the compiler's lines go to BUILD_DIR/build.log; one summary
# line, or the errors and the end of the log when the build fails.
# KNOT_VERBOSE=1 shows every line instead.
#   knot_build BUILD_DIR [cmake --build flags...]
knot_build() {
    local build="$1"
    shift
    if [ "${KNOT_VERBOSE:-0}" = 1 ]; then
        cmake --build "$build" -j"$(nproc)" "$@"
        return
    fi
    local log="$build/build.log" start=$SECONDS
    if cmake --build "$build" -j"$(nproc)" "$@" >"$log" 2>&1; then
        local steps
        # Not ninja's "[0/2] Re-checking globbed directories...": no work.
        steps=$(grep -c '^\[[1-9][0-9]*/[0-9]*\]' "$log" || true)
        if [ "$steps" -eq 0 ]; then
            echo "knot: build up to date ($build)" >&2
        else
            echo "knot: built $steps step(s) in $build in $((SECONDS - start)) s (log: $log)" >&2
        fi
    else
        grep -E 'error|FAILED' "$log" | head -n 20 >&2 || true
        echo "..." >&2
        tail -n 20 "$log" >&2
        echo "knot: the build failed; the whole log is $log" >&2
        return 1
    fi
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    for arg in "$@"; do
        case "$arg" in
            -h | --help) echo "Usage: scripts/deps.sh [extra Debian packages...]: installs what knot needs and they name, if missing"
                exit 0 ;;
            -*) echo "scripts/deps.sh: unknown option '$arg' (Usage: scripts/deps.sh [extra Debian packages...])" >&2
                exit 2 ;;
        esac
    done
    knot_install_missing "${knot_packages[@]}" "$@"
fi
