#!/usr/bin/env bash
# Installs Chromium from the Debian packages for the headless-browser test of the 3-D view
# (tests/python/test_view.py). Idempotent: does nothing when a chromium binary is on PATH.
set -euo pipefail
if command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1; then
    echo "browser.sh: $(command -v chromium || command -v chromium-browser) already installed"
    exit 0
fi
if [ "$(id -u)" -eq 0 ]; then
    SUDO=()
elif command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
else
    echo "browser.sh: need root or sudo to apt-get install chromium" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq chromium
command -v chromium
