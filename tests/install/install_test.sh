#!/usr/bin/env bash
# tests/install/install_test.sh BUILD_DIR: installs BUILD_DIR into a temporary prefix and uses it
# as an outside project would: every installed header compiles on its own against hunt::hunt and
# includes no private dependency; examples/custom_strategy configures with only
# CMAKE_PREFIX_PATH=PREFIX, builds, runs, and writes summary.json and trace.csv; the installed
# `hunt` runs. BUILD_DIR must be built (everything it installs). Exits non-zero at the first failure.
set -euo pipefail

if [ $# -ne 1 ] || [ ! -d "$1" ]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi

fail() {
  echo "install_test: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for f in include/hunt/hunt.h include/hunt/episode.h include/hunt/check_world.h include/hunt/problem.h lib/cmake/hunt/hunt-config.cmake bin/hunt; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
for lib in engine output io recording experiments render; do
  ls "$prefix"/lib*/libhunt_$lib.so* >/dev/null 2>&1 || fail "libhunt_$lib.so not installed"
done

# The link interface names Eigen and nothing else of the engine's dependencies (the libraries'
# own private dependencies may be listed as IMPORTED_LINK_DEPENDENT_LIBRARIES, which only tells
# the linker where to look: a project without them builds, as the example below shows).
targets=$(grep -h 'INTERFACE_LINK_LIBRARIES\|INTERFACE_INCLUDE' "$prefix"/lib*/cmake/hunt/hunt-targets*.cmake)
for dep in box2d yaml-cpp OSMesa CLI11 nlohmann hunt_viewer hunt_figures hunt_cli; do
  if grep -q "$dep" <<<"$targets"; then fail "the exported targets name $dep"; fi
done

# No installed header includes a private dependency or an in-tree header.
bad=$(grep -nE '^\s*#\s*include\s*[<"](yaml-cpp|box2d|GL/|CLI/|nlohmann|engine/|io/|output/|recording/|experiments/|physics/|strategies/|render/|viewer/|figures/|apps/)' \
        "$prefix"/include/hunt/*.h || true)
[ -z "$bad" ] || fail "installed headers include private headers:"$'\n'"$bad"

# Each installed header compiles alone, through hunt::hunt's usage requirements only.
hdr=$work/headers
mkdir -p "$hdr"
{
  echo 'cmake_minimum_required(VERSION 3.25)'
  echo 'project(hunt_headers LANGUAGES CXX)'
  echo 'set(CMAKE_CXX_STANDARD 20)'
  echo 'find_package(hunt CONFIG REQUIRED)'
  echo 'add_library(headers OBJECT)'
  echo 'target_link_libraries(headers PRIVATE hunt::hunt)'
} >"$hdr/CMakeLists.txt"
for h in "$prefix"/include/hunt/*.h; do
  n=$(basename "$h" .h)
  printf '#include <hunt/%s.h>\n' "$n" >"$hdr/$n.cpp"
  echo "target_sources(headers PRIVATE $n.cpp)" >>"$hdr/CMakeLists.txt"
done
cmake -S "$hdr" -B "$hdr/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" >"$work/hdr.log" 2>&1 ||
  { cat "$work/hdr.log"; fail "configuring the header check failed"; }
cmake --build "$hdr/build" -j2 >>"$work/hdr.log" 2>&1 || { cat "$work/hdr.log"; fail "a header does not compile alone"; }

# The example, found through the prefix only.
ex=$work/example
cmake -S "$src/examples/custom_strategy" -B "$ex" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "configuring the example failed"; }
cmake --build "$ex" >>"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "building the example failed"; }
"$ex/custom" "$src/examples/custom_strategy/world.yaml" "$work/out" >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; fail "the example's run failed"; }
[ -s "$work/out/summary.json" ] || fail "no summary.json"
grep -q '"strategy": "chase"' "$work/out/summary.json" || fail "summary.json does not name the strategy chase"
grep -q '"outcome": "captured"' "$work/out/summary.json" || { cat "$work/out/summary.json"; fail "the example did not capture"; }
rows=$(($(wc -l <"$work/out/trace.csv") - 1))
[ "$rows" -gt 1 ] || fail "trace.csv has $rows rows"
[ -s "$work/out/world.yaml" ] || fail "no world.yaml"
# A bad world is refused at its place, exit 2, nothing written.
sed 's/^  strategy: chase$/  strategy: chase\n  params: {leed: 1}/' "$src/examples/custom_strategy/world.yaml" >"$work/bad.yaml"
grep -q leed "$work/bad.yaml" || fail "could not write the bad world"
set +e
"$ex/custom" "$work/bad.yaml" "$work/bad_out" >"$work/bad.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] || { cat "$work/bad.log"; fail "a bad world exited $status, not 2"; }
grep -q "$work/bad.yaml:[0-9]*:[0-9]*:" "$work/bad.log" || { cat "$work/bad.log"; fail "no file:line:col in the error"; }
[ ! -e "$work/bad_out" ] || fail "a refused world left $work/bad_out"

# The README's smallest project (its ```cmake and ```cpp blocks under "As a C++ library"),
# built as written and run on a shipped world.
first=$work/first
mkdir -p "$first"
awk -v dir="$first" '
  /^## As a C\+\+ library/ { on = 1; next }
  /^## / { on = 0 }
  on && /^```cmake$/ { out = dir "/CMakeLists.txt"; next }
  on && /^```cpp$/ { out = dir "/first.cpp"; next }
  on && /^```$/ { out = ""; next }
  out != "" { print > out }
' "$src/README.md"
[ -s "$first/CMakeLists.txt" ] && [ -s "$first/first.cpp" ] || fail "no cmake and cpp blocks in the README's C++ section"
cmake -S "$first" -B "$first/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" >"$work/first.log" 2>&1 ||
  { cat "$work/first.log"; fail "configuring the README's project failed"; }
cmake --build "$first/build" >>"$work/first.log" 2>&1 || { cat "$work/first.log"; fail "building the README's project failed"; }
"$first/build/first" "$src/worlds/bcsla_sim1.yaml" >"$work/first.out" 2>&1 || { cat "$work/first.out"; fail "the README's program failed"; }
grep -qE '^captured at tick [0-9]+$' "$work/first.out" || { cat "$work/first.out"; fail "the README's program printed: $(cat "$work/first.out")"; }

# The installed binary runs from the prefix (its RPATH finds the libraries).
"$prefix/bin/hunt" run "$src/worlds/greedy_open.yaml" --set max_steps=20 --quiet --out "$work/cli" ||
  fail "the installed hunt does not run"
[ -s "$work/cli/summary.json" ] || fail "the installed hunt wrote no summary.json"

echo "install_test: ok ($rows trace rows; $(ls "$prefix"/include/hunt/*.h | wc -l) headers compile alone)"
