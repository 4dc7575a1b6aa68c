#!/usr/bin/env bash
# tests/install/install_test.sh BUILD_DIR: installs BUILD_DIR into a temporary prefix and uses it
# as an outside project would: every installed header compiles on its own against hunt::hunt and
# includes no private dependency; examples/custom_strategy configures with only
# CMAKE_PREFIX_PATH=PREFIX and builds its program (a world run, and a sweep through the library's
# sweep API) and its plugin, libchase.so. The installed `hunt` then loads the plugin in run,
# batch (a grid over bcsla and chase: killed and resumed, in shards and merged), stats, view
# (headless Chromium, tests/browser: the page shows chase's states) and render; every bad plugin
# (missing, not a shared library, no entry point, another plugin API, a throwing registration, a
# built-in's name) is exit 2 with its reason and nothing written; the plugin rebuilt with another
# behaviour is refused by --resume; view and render of the plugin's run need no plugin. The
# installed worlds and sweeps are found by `hunt figures` from an unrelated directory. BUILD_DIR
# must be built (everything it installs). Exits non-zero at the first failure.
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

# The example's override on a shipped world: bcsla's parameters chase does not declare are left
# out, said once on stderr, and summary.json records chase's own.
"$ex/custom" "$prefix/share/hunt/worlds/bcsla_sim1.yaml" "$work/swapped" >"$work/swap.log" 2>&1 ||
  { cat "$work/swap.log"; fail "the example's override on bcsla_sim1 failed"; }
[ "$(grep -c "^hunt: note: team.strategy=chase: team strategy 'chase' does not declare tau_deg, r_s" "$work/swap.log")" -eq 1 ] ||
  { cat "$work/swap.log"; fail "the override did not say once which parameters it left out"; }
grep -A2 '"team_params"' "$work/swapped/summary.json" | tr -d ' \n' | grep -q '"team_params":{"lead":0}' ||
  { cat "$work/swapped/summary.json"; fail "the swapped run does not record exactly chase's parameters"; }

hunt=$prefix/bin/hunt
plugin=$ex/libchase.so
[ -f "$plugin" ] || fail "the example built no libchase.so"
# What follows runs from an unrelated directory that holds a decoy worlds/.
decoy=$work/decoy
mkdir -p "$decoy/worlds"
echo "not a world" >"$decoy/worlds/ddr_decrease.yaml"
cd "$decoy"

# The installed worlds and sweeps, found by `hunt figures` beside the installed binary.
for f in worlds/bcsla_sim1.yaml worlds/ddr_decrease.yaml sweeps/bcsla_fig7_env1.yaml; do
  [ -f "$prefix/share/hunt/$f" ] || fail "not installed: share/hunt/$f"
done
"$hunt" batch "$prefix/share/hunt/sweeps/ddr_sim1.yaml" --dry-run >"$work/dry.log" 2>&1 ||
  { cat "$work/dry.log"; fail "an installed sweep does not find its installed world"; }
env -u HUNT_WORLDS "$hunt" figures --only ddr-fig10 --out "$work/figs" >"$work/figs.log" 2>&1 ||
  { cat "$work/figs.log"; fail "hunt figures did not find the installed worlds (or took the decoy)"; }
[ -s "$work/figs/ddr-fig10.png" ] || fail "hunt figures drew no ddr-fig10.png"

# run, check, view and render: the plugin's strategy, and a run directory that needs no plugin.
"$hunt" --plugin "$plugin" run "$src/examples/custom_strategy/world.yaml" --quiet --out "$work/prun" ||
  fail "the installed hunt did not run the plugin's strategy"
grep -q '"strategy": "chase"' "$work/prun/summary.json" || fail "the plugin run's summary does not name chase"
grep -q "\"file\": \"$(readlink -f "$plugin")\"" "$work/prun/summary.json" ||
  { cat "$work/prun/summary.json"; fail "summary.json does not name the plugin's file"; }
set +e
"$hunt" check "$work/prun/world.yaml" >"$work/check.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] && grep -q "came from the plugin chase 1.0" "$work/check.log" ||
  { cat "$work/check.log"; fail "hunt check without the plugin did not name the plugin needed"; }
"$hunt" view "$work/prun" --quiet || fail "hunt view of the plugin's run (no plugin loaded) failed"
"$hunt" render "$work/prun" --every 50 --size 300x300 --quiet || fail "hunt render of the plugin's run failed"
ls "$work/prun/frames/"frame_*.png >/dev/null 2>&1 || fail "hunt render wrote no frames"
node "$src/tests/browser/states_test.mjs" --page "$work/prun/view.html" --states chase >"$work/browser.log" 2>&1 ||
  { cat "$work/browser.log"; fail "the page of the plugin's run does not show its states (Chromium)"; }

# batch: chase beside bcsla, the plugin from HUNT_PLUGINS. The whole sweep, the sweep killed and
# resumed, and its two shards merged give the same results.csv. 80 episodes: enough that the
# kill lands before a fast machine finishes the sweep (12 did not).
cat >"$work/sweep.yaml" <<EOF
name: chase-against-bcsla
world: $prefix/share/hunt/worlds/bcsla_sim1.yaml
set: [max_steps=1500]
grid:
  team.strategy: [bcsla, chase]
seeds: {from: 1, count: 40}
EOF
export HUNT_PLUGINS=$plugin
"$hunt" batch "$work/sweep.yaml" --reproducible --quiet -j 2 --out "$work/whole" 2>"$work/batch.log" ||
  { cat "$work/batch.log"; fail "the sweep over bcsla and chase failed"; }
[ "$(($(wc -l <"$work/whole/results.csv") - 1))" -eq 80 ] || fail "the sweep wrote $(wc -l <"$work/whole/results.csv") lines"
"$hunt" batch "$work/sweep.yaml" --reproducible --quiet -j 1 --out "$work/killed" 2>/dev/null &
pid=$!
for _ in $(seq 600); do
  [ -f "$work/killed/results.csv" ] && [ "$(wc -l <"$work/killed/results.csv")" -ge 3 ] && break
  sleep 0.1
done
kill -TERM "$pid"
set +e
wait "$pid"
status=$?
set -e
[ "$status" -eq 130 ] || fail "the killed batch exited $status, not 130"
kept=$(($(wc -l <"$work/killed/results.csv") - 1))
[ "$kept" -lt 80 ] || fail "the batch finished before it was killed"
"$hunt" batch "$work/sweep.yaml" --reproducible --quiet -j 2 --resume --out "$work/killed" ||
  fail "--resume after the kill failed"
cmp -s "$work/whole/results.csv" "$work/killed/results.csv" || fail "killed ($kept done) and resumed != the whole sweep"
for i in 0 1; do
  "$hunt" batch "$work/sweep.yaml" --reproducible --quiet -j 2 --shard "$i/2" --out "$work/shard$i" ||
    fail "shard $i/2 failed"
done
"$hunt" batch --merge "$work/shard0" "$work/shard1" --out "$work/merged" --quiet || fail "--merge failed"
cmp -s "$work/whole/results.csv" "$work/merged/results.csv" || fail "the merged shards != the whole sweep"
"$hunt" stats "$work/whole" --table md --quiet >"$work/stats.md" || fail "hunt stats failed"
grep -q '^| bcsla |' "$work/stats.md" && grep -q '^| chase |' "$work/stats.md" ||
  { cat "$work/stats.md"; fail "the stats table lacks a row for bcsla or chase"; }
unset HUNT_PLUGINS

# The plugin rebuilt with another behaviour (the same name and version): --resume refuses.
cp -r "$src/examples/custom_strategy" "$work/chase2"
sed -i 's/"wander"/"roam"/' "$work/chase2/chase.cpp"
grep -q '"roam"' "$work/chase2/chase.cpp" || fail "could not change the plugin"
{ cmake -S "$work/chase2" -B "$work/chase2/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" &&
  cmake --build "$work/chase2/build" --target chase; } >"$work/chase2.log" 2>&1 ||
  { cat "$work/chase2.log"; fail "rebuilding the plugin failed"; }
set +e
"$hunt" --plugin "$work/chase2/build/libchase.so" batch "$work/sweep.yaml" --resume --out "$work/whole" >"$work/rebuilt.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] && grep -q "the plugins of its strategies differ" "$work/rebuilt.log" ||
  { cat "$work/rebuilt.log"; fail "--resume with the rebuilt plugin exited $status without naming the plugin"; }
cmp -s "$work/whole/results.csv" "$work/merged/results.csv" || fail "the refused --resume changed results.csv"

# Every bad plugin: exit 2, its reason, nothing written (on the command line, and in a world
# file's and a sweep file's plugins:).
bad=$work/bad-plugins
mkdir -p "$bad"
{
  echo 'cmake_minimum_required(VERSION 3.25)'
  echo 'project(bad_plugins LANGUAGES CXX)'
  echo 'set(CMAKE_CXX_STANDARD 20)'
  echo 'find_package(hunt CONFIG REQUIRED)'
  for p in no_entry other_api throws builtin_name; do
    echo "add_library($p MODULE $src/tests/plugins/$p.cpp)"
    echo "target_link_libraries($p PRIVATE hunt::hunt)"
  done
} >"$bad/CMakeLists.txt"
{ cmake -S "$bad" -B "$bad/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" &&
  cmake --build "$bad/build"; } >"$work/bad-plugins.log" 2>&1 ||
  { cat "$work/bad-plugins.log"; fail "building the bad plugins failed"; }
echo "text, not a library" >"$bad/libtext.so"
# `hunt ARGS... --out DIR` must exit 2 with an error matching WANT (a grep pattern) and write nothing.
refused_by() {  # WANT ARGS...
  local want=$1
  shift
  set +e
  "$hunt" "$@" --out "$work/refused" >"$work/refused.log" 2>&1
  local st=$?
  set -e
  [ "$st" -eq 2 ] && grep -q -- "$want" "$work/refused.log" ||
    { cat "$work/refused.log"; fail "hunt $*: exit $st, or the error lacks '$want'"; }
  [ ! -e "$work/refused" ] || fail "hunt $* was refused but wrote $work/refused"
}
refused() {  # PLUGIN REASON
  refused_by "$2" --plugin "$1" run "$src/examples/custom_strategy/world.yaml"
}
refused "$bad/absent.so" "no such file"
refused "$bad/libtext.so" "not a loadable shared library"
refused "$bad/build/libno_entry.so" "not a hunt plugin"
refused "$bad/build/libother_api.so" "built against hunt plugin API 0\.0"
refused "$bad/build/libthrows.so" "its registration failed: the test plugin's registration gives up"
refused "$bad/build/libbuiltin_name.so" "the name is taken by a built-in strategy"
sed 's#^team:$#plugins: [bad-plugins/build/libthrows.so]\nteam:#' "$src/examples/custom_strategy/world.yaml" >"$work/bad-world.yaml"
refused_by "$work/bad-world.yaml:[0-9]*:[0-9]*: plugins\[0\]: its registration failed" run "$work/bad-world.yaml"
printf 'name: bad\nplugins: [bad-plugins/libtext.so]\nworld: %s\nseeds: [1]\n' "$src/examples/custom_strategy/world.yaml" >"$work/bad-sweep.yaml"
refused_by "bad-sweep.yaml:2:11: plugins\[0\]: not a loadable shared library" batch "$work/bad-sweep.yaml"

# The example program's sweep, through the library's sweep API: hunt batch's episodes.
"$ex/custom" --sweep "$work/sweep.yaml" "$work/api" >"$work/api.log" 2>&1 || { cat "$work/api.log"; fail "the example's sweep failed"; }
grep -q '^team.strategy=chase: [0-9]* of 40 captured' "$work/api.log" || { cat "$work/api.log"; fail "the example's sweep printed no chase line"; }
cmp -s <(cut -d, -f1-8 "$work/whole/results.csv") <(cut -d, -f1-8 "$work/api/results.csv") ||
  fail "the sweep API's results differ from hunt batch's"
cd "$work"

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

echo "install_test: ok ($rows trace rows; $(ls "$prefix"/include/hunt/*.h | wc -l) headers compile alone; the plugin in run, batch, stats, view, render; $kept of 80 episodes kept by the kill)"
