#!/usr/bin/env bash
# scripts/docs_tables.sh hands `hunt batch` a --jobs only when it is given one: without it the
# batch takes every core (it once passed `--jobs 0`, which hunt batch refuses: "Value 0 not in
# range"). A stand-in hunt records its arguments and fails the first batch, so the script stops
# there with status 1 having run nothing.
#
#   tests/docs/docs_tables_options_test.sh SOURCE_DIR
set -euo pipefail
src="${1:?usage: docs_tables_options_test.sh SOURCE_DIR}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "docs_tables_options: $*" >&2; exit 1; }

cat >"$tmp/hunt" <<'EOF'
#!/usr/bin/env bash
printf '%s\n' "$*" >>"$HUNT_ARGS"
[ "$1" = batch ] && { echo "stand-in hunt: no batch here" >&2; exit 3; }
exit 0
EOF
chmod +x "$tmp/hunt"
export HUNT_ARGS="$tmp/args"

run() {
  : >"$HUNT_ARGS"
  local status=0
  bash "$src/scripts/docs_tables.sh" --check --hunt "$tmp/hunt" "$@" >"$tmp/log" 2>&1 || status=$?
  [ "$status" = 1 ] || { cat "$tmp/log" >&2; fail "exit $status with $*, not 1 (the failed batch)"; }
  grep -q "stand-in hunt: no batch here" "$tmp/log" || { cat "$tmp/log" >&2; fail "the batch's error is not shown"; }
  [ "$(wc -l <"$HUNT_ARGS")" = 1 ] || fail "ran $(wc -l <"$HUNT_ARGS") commands, not the one batch"
}

run
grep -q '^batch ' "$HUNT_ARGS" || fail "no batch was run: $(cat "$HUNT_ARGS")"
if grep -q -- '--jobs' "$HUNT_ARGS"; then fail "without --jobs it passed one: $(cat "$HUNT_ARGS")"; fi
run --jobs 3
grep -q -- '--jobs 3\( \|$\)' "$HUNT_ARGS" || fail "--jobs 3 did not reach hunt batch: $(cat "$HUNT_ARGS")"
echo "docs_tables_options: OK"
