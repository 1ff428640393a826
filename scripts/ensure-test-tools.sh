#!/bin/sh
# The outside programs the avatar tests drive (tests/test_avatar_consumers.py, tests/test_viewer.py): Blender with
# the numpy its glTF importer needs, Chromium, and the Khronos glTF validator (npm, pinned) in .tools/.
# Installs what is missing: Debian packages with apt-get when run as root, the validator with npm (no root needed).
# Where it cannot install, it prints the one command to run and exits 0: the tests that need a missing tool skip
# and say why, rather than the whole set-up failing. Quiet when everything is there.
set -eu
cd "$(dirname "$0")/.."
VALIDATOR_VERSION=2.0.0-dev.3.10
VALIDATOR_DIR=.tools/gltf-validator

missing=""
command -v blender >/dev/null 2>&1 || missing="$missing blender"
# Blender runs on the system's Python 3; its glTF importer imports numpy from there.
dpkg -s python3-numpy >/dev/null 2>&1 || missing="$missing python3-numpy"
command -v chromium >/dev/null 2>&1 || missing="$missing chromium"
command -v npm >/dev/null 2>&1 || missing="$missing nodejs npm"
if [ -n "$missing" ]; then
    if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
        echo "Installing test tools:$missing"
        # Another apt-get on the machine holds the lock for a while: wait for it instead of failing.
        apt-get -o DPkg::Lock::Timeout=600 update -qq >/dev/null
        DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -qq \
            $missing >/dev/null
    else
        echo "Missing test tools:$missing (their tests will skip)"
        echo "Install them with:  sudo apt-get install -y$missing"
    fi
fi

if ! grep -qs "\"version\": \"$VALIDATOR_VERSION\"" "$VALIDATOR_DIR/node_modules/gltf-validator/package.json"; then
    if command -v npm >/dev/null 2>&1; then
        echo "Installing gltf-validator $VALIDATOR_VERSION into $VALIDATOR_DIR"
        if ! { mkdir -p "$VALIDATOR_DIR" &&
               npm install --prefix "$VALIDATOR_DIR" --no-audit --no-fund --silent "gltf-validator@$VALIDATOR_VERSION"; }
        then
            echo "Could not install gltf-validator (its tests will skip); try:" \
                 "npm install --prefix $VALIDATOR_DIR gltf-validator@$VALIDATOR_VERSION"
        fi
    else
        echo "Missing gltf-validator (its tests will skip); once npm is there:" \
             "npm install --prefix $VALIDATOR_DIR gltf-validator@$VALIDATOR_VERSION"
    fi
fi
