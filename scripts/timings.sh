#!/usr/bin/env bash
# Times what the docs say takes time and writes docs/timings.md (one table, plus the machine
# it ran on), so no duration in the docs is typed by hand:
#
#   scripts/timings.sh [--quick] [--tests] [--hunt PATH]
#
# Rows: a release build from scratch (what scripts/main.sh builds on a fresh clone); every
# shipped world (`hunt run`); every shipped sweep (`hunt batch`); `hunt figures` on a fresh
# output directory (it runs the Fig. 7 sweeps itself) and again with their results present;
# scripts/main.sh's work (the build, the worlds and the fresh figures rows added); with
# --tests, the README's test command `scripts/test.sh --sanitize` (as root or with sudo).
# A full run also rewrites every `<!-- timings: ID -->…<!-- /timings -->` span of README.md
# and docs/*.md with that row's time. Run it on a quiet machine: other load makes every row slow.
#
# --quick proves the script works in about a minute: no build row, each sweep as its shard
# 0/50, three figures only, spans left alone; docs/timings.md then says it is a quick run.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0 tests=0 hunt=build/release/hunt
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --tests) tests=1; shift ;;
    --hunt) hunt="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "timings: unknown option $1" >&2; exit 2 ;;
  esac
done
# A full run builds a fresh tree first, and uses it when there is no other hunt (a fresh clone).
if [ "$quick" = 1 ] || [ -x "$hunt" ]; then
  [ -x "$hunt" ] || { echo "timings: no hunt binary at $hunt (build first, or --hunt PATH)" >&2; exit 2; }
  hunt="$(cd "$(dirname "$hunt")" && pwd)/$(basename "$hunt")"
else
  hunt=""
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
rows="$tmp/rows"   # id|what|size|seconds|peak memory in KiB
: >"$rows"

# timed ID WHAT SIZE COMMAND...: runs COMMAND (its output to $tmp/log) under GNU time, appends
# a row with its wall time and peak resident memory.
timed() {
  local id="$1" what="$2" size="$3"; shift 3
  if ! /usr/bin/time -f '%e|%M' -o "$tmp/time" "$@" >"$tmp/log" 2>&1; then
    cat "$tmp/log" >&2
    echo "timings: failed: $*" >&2
    exit 1
  fi
  echo "$id|$what|$size|$(cat "$tmp/time")" >>"$rows"
  echo "timings: $what: $(cut -d'|' -f1 "$tmp/time") s" >&2
}
# Replaces the size field of the last row.
set_size() { sed -i "\$s#^\([^|]*|[^|]*\)|[^|]*|#\1|$1|#" "$rows"; }
row_secs() { awk -F'|' -v id="$1" '$1 == id { print $4 }' "$rows"; }

if [ "$quick" = 0 ]; then
  # A fresh tree, no compiler cache: a clone's first build.
  timed build "release build from scratch (\`scripts/build.sh release\` on a fresh clone, -j $(nproc))" "" \
    bash -c "cmake -S . -B '$tmp/build' -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null &&
             CCACHE_DISABLE=1 cmake --build '$tmp/build' -j $(nproc)"
fi
[ -n "$hunt" ] || hunt="$tmp/build/hunt"

for w in worlds/*.yaml; do
  stem="$(basename "$w" .yaml)"
  timed "run-$stem" "\`hunt run $w\`" "" "$hunt" run "$w" --out "$tmp/runs/$stem" -q
  set_size "$(sed -n 's/^  "steps": \([0-9]*\),$/\1/p' "$tmp/runs/$stem/summary.json") steps"
done

for s in sweeps/*.yaml; do
  stem="$(basename "$s" .yaml)"
  shard=()
  [ "$quick" = 1 ] && shard=(--shard 0/50)
  timed "batch-$stem" "\`hunt batch $s\`" "" "$hunt" batch "$s" --out "$tmp/batch/$stem" -q "${shard[@]}"
  total="$(sed -n 's/^ *"episodes": \([0-9]*\),*$/\1/p' "$tmp/batch/$stem/sweep.json")"
  ran=$(($(wc -l <"$tmp/batch/$stem/results.csv") - 1))
  if [ "$quick" = 1 ]; then set_size "$ran of $total episodes (shard 0/50)"; else set_size "$total episodes"; fi
done

# The viewer pages of docs/viewer.md: a 4001-step bcsla_sim1 run with sensor readings, and
# the longest DDR run.
"$hunt" run worlds/bcsla_sim1.yaml --set evader.max_step=0.15 --trace-sensors --out "$tmp/view-bcsla" -q
mb() { awk -v b="$(stat -c %s "$1")" 'BEGIN { printf "%.1f MB page", b / 1e6 }'; }
timed view-default "\`hunt view\` of bcsla_sim1 (\`--set evader.max_step=0.15 --trace-sensors\`, 4001 steps), default overlays" "" \
  "$hunt" view "$tmp/view-bcsla" --out "$tmp/view-default.html" --quiet
set_size "$(mb "$tmp/view-default.html")"
timed view-light "the same with \`--overlay trails,leader,ideal,rod\`" "" \
  "$hunt" view "$tmp/view-bcsla" --overlay trails,leader,ideal,rod --out "$tmp/view-light.html" --quiet
set_size "$(mb "$tmp/view-light.html")"
timed view-ddr "\`hunt view\` of ddr_decrease" "" \
  "$hunt" view "$tmp/runs/ddr_decrease" --out "$tmp/view-ddr.html" --quiet
set_size "$(mb "$tmp/view-ddr.html")"

if [ "$quick" = 1 ]; then
  only=(--only bcsla-fig5a,lilcs-fig2,ddr-fig8)
  timed figures-fresh "\`hunt figures --only bcsla-fig5a,lilcs-fig2,ddr-fig8\`" "3 figures" \
    "$hunt" figures --out "$tmp/figures" -q "${only[@]}"
else
  n="$("$hunt" figures --list | wc -l)"
  timed figures-fresh "\`hunt figures\` into a fresh directory (runs the two Fig. 7 sweeps first)" "$n figures" \
    "$hunt" figures --out "$tmp/figures" -q
  timed figures-cached "\`hunt figures\` again, the Fig. 7 results present" "$n figures" \
    "$hunt" figures --out "$tmp/figures" -q
  main="$(awk -v a="$(row_secs build)" -v c="$(row_secs figures-fresh)" -v w="$(awk -F'|' '$1 ~ /^run-/ { s += $4 } END { print s }' "$rows")" \
          'BEGIN { printf "%.2f", a + w + c }')"
  echo "main|\`scripts/main.sh\` on a fresh clone, packages installed: the build, every world and the fresh figures rows added||$main|" >>"$rows"
fi

# docs/snapshots.md: an episode's snapshot at the middle of its run and its restore into a fresh
# episode, through the Python module (the same Episode calls as C++), best of three.
snapshots="$tmp/snapshots"
if PYTHONPATH="$(dirname "$hunt")/python" /usr/bin/python3 -c 'import hunt' 2>/dev/null; then
  PYTHONPATH="$(dirname "$hunt")/python" /usr/bin/python3 - worlds/{bcsla_sim2_env1,ddr_increase,greedy_open,lilcs_sim2}.yaml >"$snapshots" <<'PY'
import sys, time, hunt
for path in sys.argv[1:]:
    world = hunt.load_world(path)
    best = [float("inf")] * 3
    for _ in range(3):
        t = time.perf_counter(); sim = hunt.Simulation(world); sim.run(); whole = time.perf_counter() - t
        ticks = sim.tick
        half = hunt.Simulation(world); half.step(ticks // 2)
        t = time.perf_counter(); snap = half.snapshot(); taken = time.perf_counter() - t
        fresh = hunt.Simulation(world)
        t = time.perf_counter(); fresh.restore(snap); restored = time.perf_counter() - t
        best = [min(a, b) for a, b in zip(best, (whole, taken, restored))]
    name = path.split("/")[-1].removesuffix(".yaml")
    print(f"| <a id=\"snapshot-{name}\"></a>{name} | {ticks} | " + " | ".join(f"{1e3 * s:.1f} ms" for s in best) + " |")
PY
else
  echo "The Python module is not built in $(dirname "$hunt")/python, so the snapshot table is missing." >"$snapshots"
fi

if [ "$tests" = 1 ]; then
  timed tests "\`scripts/test.sh --sanitize\` (the README's test command; builds release and debug, runs every test)" "" \
    ./scripts/test.sh --sanitize
fi

# Minutes for the long rows, seconds otherwise.
human() { awk -v s="$1" 'BEGIN { if (s >= 120) printf "%.1f min", s / 60; else if (s >= 10) printf "%.0f s", s; else printf "%.2f s", s }'; }

out=docs/timings.md
{
  echo "# Timings"
  echo
  echo "Written by \`scripts/timings.sh$([ "$quick" = 1 ] && echo " --quick")$([ "$tests" = 1 ] && echo " --tests")\`; do not edit by hand. Wall time of each"
  echo "command, one after the other on an otherwise idle machine, release build, every core."
  if [ "$quick" = 1 ]; then
    echo
    echo "**This is a quick run** (\`--quick\`: sweeps cut to one shard of 50, three figures, no"
    echo "build): it shows the script works, not how long the full commands take."
  fi
  echo
  echo "- cores (\`nproc\`): $(nproc)"
  echo "- CPU: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
  echo "- memory: $(awk '/^MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
  echo "- date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "- commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD 2>/dev/null || echo " with uncommitted changes")"
  echo
  echo "| what | size | time | peak memory |"
  echo "| --- | --- | ---: | ---: |"
  while IFS='|' read -r id what size s kib; do
    mem=""
    [ -n "$kib" ] && mem="$(awk -v k="$kib" 'BEGIN { printf "%.0f MB", k * 1024 / 1e6 }')"
    echo "| <a id=\"$id\"></a>$what | $size | $(human "$s") | $mem |"
  done <"$rows"
  echo
  echo "## Snapshots"
  echo
  echo "\`snapshot()\` at the middle of the run and \`restore\` into a fresh episode (Python module,"
  echo "best of three; the whole run for scale):"
  echo
  echo "| world | ticks | whole run | snapshot | restore |"
  echo "| --- | ---: | ---: | ---: | ---: |"
  cat "$snapshots"
} >"$out.tmp"
mv "$out.tmp" "$out"
echo "timings: wrote $out" >&2

if [ "$quick" = 0 ]; then
  # The docs' inline durations: <!-- timings: ID -->TEXT<!-- /timings -->.
  for f in README.md docs/*.md; do
    while IFS='|' read -r id _ _ s _; do
      t="$(human "$s")"
      sed -i "s|<!-- timings: $id -->[^<]*<!-- /timings -->|<!-- timings: $id -->$t<!-- /timings -->|g" "$f"
    done <"$rows"
  done
fi
