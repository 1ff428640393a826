#!/bin/sh
# Rebuilds the committed bundle smplicit_fit/avatar/viewer_assets/viewer.bundle.js from entry.js and the versions
# pinned in package-lock.json (three, esbuild): one minified IIFE that viewer.py inlines in a classic <script>.
# Run from anywhere: sh web/viewer/build.sh (needs node and npm; writes web/viewer/node_modules).
set -eu
cd "$(dirname "$0")"
bundle=../../smplicit_fit/avatar/viewer_assets/viewer.bundle.js
npm ci --no-audit --no-fund
# --legal-comments=eof keeps three.js's MIT notice in the bundle; the default charset (ASCII) and esbuild's
# escaping of "</script" make the output safe to inline in HTML.
./node_modules/.bin/esbuild entry.js --bundle --minify --format=iife --target=es2020 --legal-comments=eof \
    --log-level=warning --outfile="$bundle"
echo "$(wc -c < "$bundle") bytes, sha256 $(sha256sum "$bundle" | cut -d' ' -f1): $bundle"
