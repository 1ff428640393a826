#!/bin/sh
# System libraries the Python packages load at import time (open3d needs libusb and GL/EGL stubs).
# Installs what is missing with apt-get when run as root; otherwise prints the one command to run.
set -eu
missing=""
check() {  # $1 = shared object, $2 = Debian package
    if ! ldconfig -p 2>/dev/null | grep -q "$1"; then missing="$missing $2"; fi
}
check libusb-1.0.so.0 libusb-1.0-0
check libgomp.so.1 libgomp1
check libGL.so.1 libgl1
check libEGL.so.1 libegl1
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
    echo "Installing system libraries:$missing"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing >/dev/null
else
    echo "Missing system libraries:$missing"
    echo "Install them first:  sudo apt-get install -y$missing"
    exit 1
fi
