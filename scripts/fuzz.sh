#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, configure preset `fuzz`: clang, ASan + UBSan with
# float-cast-overflow) if needed and runs each for SECONDS (default 60), one after another.
#
#   scripts/fuzz.sh [--build DIR] [SECONDS] [TARGET...]
#                                   TARGET: world_loader, set_overrides, sweep_parser,
#                                   trace_reader, simulation, results_table, view_page
#
# --build DIR uses the targets of another configured tree that has them (the `debug` preset
# builds them beside the sanitizer tests, so the test script compiles the project once for
# both), building them there if needed; default: build/fuzz with the `fuzz` preset.
#
# Each target starts from its seed corpus (fuzz/corpus/<target>/, plus worlds/ or sweeps/)
# and keeps what it learns in build/fuzz/corpus/<target>/; an input that crashes, aborts,
# trips a sanitizer, throws anything but the project's input error, or runs longer than
# HUNT_FUZZ_TIMEOUT seconds (default 10) is written to build/fuzz/findings/<target>/ with the
# log beside it. Prints per target the executions and findings; exits 1 on any finding.
#
# The timeout is wall-clock and the targets run niced: beside a build or a test run at normal
# priority a target can starve past it on an input that takes 0.4 s alone. Re-run such an input
# (`build/fuzz/fuzz/hunt_fuzz_<target> FILE`) before calling it a hang, or raise the timeout.
# Long runs (10^6 executions) go faster with cheaper ASan bookkeeping, at the cost of
# allocation stacks in reports (re-run a finding with the defaults to get them):
#   ASAN_OPTIONS=detect_leaks=1:leak_check_at_exit=0:malloc_context_size=0:quarantine_size_mb=8:max_malloc_fill_size=0
# (1.33x on set_overrides, whose inputs each parse a whole shipped world).
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/fuzz.sh [--build DIR] [SECONDS] [TARGET...]" >&2; exit 2; }
B=build/fuzz
own_tree=1
if [ "${1:-}" = "--build" ]; then
  [ -n "${2:-}" ] || usage
  B="${2%/}"
  own_tree=0
  shift 2
fi
SECONDS_EACH="${1:-60}"
shift || true
case "$SECONDS_EACH" in '' | *[!0-9]*) usage ;; esac
TIMEOUT="${HUNT_FUZZ_TIMEOUT:-10}"

if [ "$own_tree" -eq 1 ]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  mkdir -p "$B"
  if [ ! -f "$B/build.ninja" ]; then
    cmake --preset fuzz "${launcher[@]}" >"$B/configure.log" 2>&1 || { cat "$B/configure.log"; exit 2; }
  fi
elif [ ! -f "$B/build.ninja" ]; then
  echo "fuzz: $B is not a configured build tree (cmake --preset debug)" >&2
  exit 2
fi
mkdir -p "$B"
nice cmake --build "$B" --target hunt_fuzz -j "$(nproc)" >"$B/fuzz-build.log" 2>&1 || { tail -n 40 "$B/fuzz-build.log"; exit 2; }

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(world_loader set_overrides sweep_parser trace_reader simulation results_table view_page); fi

# The shipped inputs each target also starts from (read only: libFuzzer adds to the first
# corpus directory only).
shipped() {
  case "$1" in
    world_loader | simulation) echo worlds ;;
    sweep_parser) echo sweeps ;;
  esac
}

# The scratch files of the targets that read a path (fuzz/fuzz_support.h), removed at exit.
scratch_base=/dev/shm; [ -d "$scratch_base" ] && [ -w "$scratch_base" ] || scratch_base="${TMPDIR:-/tmp}"
HUNT_FUZZ_SCRATCH="$(mktemp -d "$scratch_base/hunt-fuzz.XXXXXX")"
export HUNT_FUZZ_SCRATCH
trap 'rm -rf "$HUNT_FUZZ_SCRATCH"' EXIT
# Leaks are findings too (libFuzzer checks after each input that allocates more than it
# frees); a sanitizer report aborts with its stack. No second leak check at exit. The default
# timeout is short so that a runaway input is stopped as a hang before it reaches the memory
# limit, where libFuzzer's heap profile of the gigabytes allocated takes minutes.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:leak_check_at_exit=0:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
total_findings=0
printf '%-14s %12s %10s %9s  %s\n' target executions exec/s findings status
for t in "${targets[@]}"; do
  exe="$B/fuzz/hunt_fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz: no target '$t' ($exe)" >&2; exit 2; }
  mkdir -p "$B/corpus/$t" "$B/findings/$t"
  log="$B/findings/$t/last-run.log"
  before="$(find "$B/findings/$t" -maxdepth 1 -type f ! -name '*.log' | wc -l)"
  dirs=("$B/corpus/$t" "fuzz/corpus/$t")
  s="$(shipped "$t")"
  if [ -n "$s" ]; then dirs+=("$s"); fi
  status=0
  # HUNT_FUZZ_ARGS: more libFuzzer flags, e.g. "-fork=1 -ignore_crashes=1" to go on past
  # a finding and collect several.
  # shellcheck disable=SC2086
  nice "$exe" -max_total_time="$SECONDS_EACH" -timeout="$TIMEOUT" -rss_limit_mb=2048 \
    -dict=fuzz/hunt.dict -artifact_prefix="$B/findings/$t/" -print_final_stats=1 \
    ${HUNT_FUZZ_ARGS:-} "${dirs[@]}" >"$log" 2>&1 || status=$?
  after="$(find "$B/findings/$t" -maxdepth 1 -type f ! -name '*.log' | wc -l)"
  found=$((after - before))
  if [ "$status" -ne 0 ] && [ "$found" -eq 0 ]; then found=1; fi
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  speed="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)"
  if [ -z "$execs" ]; then  # -fork=N prints progress lines "#EXECS: ... exec/s S ..." instead
    last="$(grep -E '^#[0-9]+: ' "$log" | tail -n 1)"
    execs="$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")"
    speed="$(sed -nE 's/.* exec\/s ([0-9]+) .*/\1/p' <<<"$last")"
  fi
  verdict="ok"
  if [ "$found" -gt 0 ]; then
    verdict="FINDING (exit $status; $log)"
    cp "$log" "$B/findings/$t/run-$(date +%Y%m%d-%H%M%S).log"
    grep -m 3 -E "^==[0-9]+==ERROR|runtime error|Assertion|terminate called|ALARM|Test unit written" "$log" | sed 's/^/    /' || true
  fi
  printf '%-14s %12s %10s %9s  %s\n' "$t" "${execs:-?}" "${speed:-?}" "$found" "$verdict"
  total_findings=$((total_findings + found))
done
if [ "$total_findings" -gt 0 ]; then
  echo "fuzz: $total_findings finding(s); inputs and logs in $B/findings/"
  exit 1
fi
echo "fuzz: no findings"
