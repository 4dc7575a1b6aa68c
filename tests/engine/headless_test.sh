#!/usr/bin/env bash
# The engine library is headless: its dynamic dependencies (ldd, the whole closure) hold no
# OSMesa, LLVM, GL, libpng, FreeType or yaml-cpp — and do hold Box2D, so ldd did read it.
#   tests/engine/headless_test.sh LIBHUNT_ENGINE [LIBHUNT_GL [LIBHUNT_RENDER]]
# With the GL module as second argument, also checks that it is the one that needs OSMesa
# (the check would pass vacuously if ldd found nothing); with the render library as third,
# that it does not (OSMesa and LLVM are loaded with the module, on the first GL draw).
set -euo pipefail
engine=$1
deps=$(ldd "$engine")
grep -q 'libbox2d' <<<"$deps" || { echo "headless_test: ldd of $engine shows no Box2D:"$'\n'"$deps" >&2; exit 1; }
bad=$(grep -iE 'osmesa|llvm|libGL|libpng|freetype|yaml-cpp' <<<"$deps" || true)
if [ -n "$bad" ]; then
  echo "headless_test: $engine needs what only rendering or YAML needs:"$'\n'"$bad" >&2
  exit 1
fi
# ldd's output is read whole first: grep -q stops at its first match, and ldd's SIGPIPE would
# fail the pipeline under pipefail.
if [ $# -ge 2 ]; then
  gl=$(ldd "$2")
  grep -qi 'osmesa' <<<"$gl" || { echo "headless_test: $2 does not need OSMesa (is ldd reading it?)" >&2; exit 1; }
fi
if [ $# -ge 3 ]; then
  render=$(ldd "$3")
  if grep -qiE 'osmesa|llvm' <<<"$render"; then
    echo "headless_test: $3 needs OSMesa or LLVM itself (they belong to the GL module)" >&2
    exit 1
  fi
fi
echo "headless_test: ok ($(wc -l <<<"$deps") libraries, none for rendering or YAML)"
