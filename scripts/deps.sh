#!/usr/bin/env bash
# Installs the Debian packages knot needs, only those that are missing.
# Usage: scripts/deps.sh [extra packages...]   (sourced by scripts/test and scripts/demo)
set -euo pipefail

knot_packages=(cmake g++ ninja-build libsdl2-dev libglm-dev libstb-dev doctest-dev libcli11-dev zlib1g-dev libexpat1-dev)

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

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    knot_install_missing "${knot_packages[@]}" "$@"
fi
