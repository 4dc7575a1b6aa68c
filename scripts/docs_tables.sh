#!/usr/bin/env bash
# The tables of the docs, regenerated from the shipped sweeps: every block
#
#   <!-- hunt stats SWEEP [ARGS...] -->
#   ...
#   <!-- end hunt stats -->
#
# in README.md and docs/*.md is the output of `hunt stats DIR ARGS --table md`, where DIR is
# a fresh `hunt batch SWEEP --reproducible` run (each sweep is run once, however many blocks
# name it). So every number in those tables comes from the experiment the figures draw.
#
#   scripts/docs_tables.sh --check [--hunt PATH] [--jobs N] [--keep DIR]   differ → exit 1
#   scripts/docs_tables.sh --write [--hunt PATH] [--jobs N] [--keep DIR]   rewrite the blocks
#
# --keep DIR runs the sweeps into DIR/<sweep file stem>/ and leaves them there.
set -euo pipefail
cd "$(dirname "$0")/.."

mode="" hunt=./build/release/hunt jobs=() keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check|--write) mode="${1#--}"; shift ;;
    --hunt) hunt="$2"; shift 2 ;;
    --jobs) jobs=(--jobs "$2"); shift 2 ;;  # without it hunt batch takes every core
    --keep) keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "docs_tables: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$mode" ] || { echo "docs_tables: say --check or --write" >&2; exit 2; }
[ -x "$hunt" ] || { echo "docs_tables: no hunt binary at $hunt (build first, or --hunt PATH)" >&2; exit 2; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
runs="${keep:-$tmp/runs}"
mkdir -p "$runs"

docs=(README.md docs/*.md)
open_re='^<!-- hunt stats ([^ ]+)( (.*))? -->$'
close_line='<!-- end hunt stats -->'

# Every sweep named by a block, run once.
declare -A done_sweep=()
for f in "${docs[@]}"; do
  while IFS= read -r line; do
    [[ "$line" =~ $open_re ]] || continue
    sweep="${BASH_REMATCH[1]}"
    [ -n "${done_sweep[$sweep]:-}" ] && continue
    [ -f "$sweep" ] || { echo "docs_tables: $f: no sweep file $sweep" >&2; exit 2; }
    stem="$(basename "$sweep" .yaml)"
    rm -rf "${runs:?}/$stem"
    echo "docs_tables: hunt batch $sweep" >&2
    "$hunt" batch "$sweep" --out "$runs/$stem" --reproducible --quiet "${jobs[@]}" 2>"$tmp/batch.err" ||
      { cat "$tmp/batch.err" >&2; exit 1; }
    done_sweep[$sweep]=1
  done <"$f"
done

status=0
for f in "${docs[@]}"; do
  out="$tmp/$(basename "$f")"
  : >"$out"
  inside=0
  while IFS= read -r line; do
    if [ "$inside" = 1 ]; then
      [ "$line" = "$close_line" ] || continue
      inside=0
    fi
    printf '%s\n' "$line" >>"$out"
    if [[ "$line" =~ $open_re ]]; then
      sweep="${BASH_REMATCH[1]}"
      read -r -a args <<<"${BASH_REMATCH[3]:-}"
      table=(--table md)
      [[ " ${args[*]} " == *" --table "* ]] && table=()  # the block chose its own table
      "$hunt" stats "$runs/$(basename "$sweep" .yaml)" "${args[@]}" "${table[@]}" -q >>"$out"
      inside=1
    fi
  done <"$f"
  [ "$inside" = 0 ] || { echo "docs_tables: $f: a block is not closed by '$close_line'" >&2; exit 2; }
  if ! cmp -s "$f" "$out"; then
    if [ "$mode" = write ]; then
      cp "$out" "$f"
      echo "docs_tables: rewrote $f" >&2
    else
      echo "docs_tables: $f differs from its sweeps' tables:" >&2
      diff -u "$f" "$out" >&2 || true
      status=1
    fi
  fi
done
exit "$status"
