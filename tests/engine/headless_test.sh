#!/usr/bin/env bash
# The engine library is headless: its dynamic dependencies (ldd, the whole closure) hold no
# OSMesa, LLVM, GL, libpng, FreeType or yaml-cpp — and do hold Box2D, so ldd did read it.
#   tests/engine/headless_test.sh LIBHUNT_ENGINE [LIBHUNT_RENDER]
# With the render library as second argument, also checks that it is the one that needs OSMesa
# (the check would pass vacuously if ldd found nothing).
set -euo pipefail
engine=$1
deps=$(ldd "$engine")
grep -q 'libbox2d' <<<"$deps" || { echo "headless_test: ldd of $engine shows no Box2D:"$'\n'"$deps" >&2; exit 1; }
bad=$(grep -iE 'osmesa|llvm|libGL|libpng|freetype|yaml-cpp' <<<"$deps" || true)
if [ -n "$bad" ]; then
  echo "headless_test: $engine needs what only rendering or YAML needs:"$'\n'"$bad" >&2
  exit 1
fi
if [ $# -ge 2 ]; then
  ldd "$2" | grep -qi 'osmesa' || { echo "headless_test: $2 does not need OSMesa (is ldd reading it?)" >&2; exit 1; }
fi
echo "headless_test: ok ($(wc -l <<<"$deps") libraries, none for rendering or YAML)"
