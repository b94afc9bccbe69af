#!/usr/bin/env bash
# Set up (tools/setup.sh), configure and compile one build directory.
# usage: tools/build.sh DIR [meson setup options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$1; shift
"$root/tools/setup.sh"
if [[ ! -f "$root/$dir/build.ninja" ]]; then
  meson setup "$root/$dir" "$root" "$@" >/dev/null
fi
# Quiet when it builds; the compiler's messages when it does not.
if ! out=$(meson compile -C "$root/$dir" 2>&1); then
  printf '%s\n' "$out" >&2
  exit 1
fi
