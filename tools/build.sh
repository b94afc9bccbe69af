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
meson compile -C "$root/$dir" >/dev/null
