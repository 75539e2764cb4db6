#!/usr/bin/env bash
# ctest with its timings: runs `ctest ARGS...` (its output as usual), then prints the wall
# time of the run and its ten slowest tests. Exits with ctest's status.
#
#   scripts/ctest.sh ARGS...        (the scripts call it with --test-dir DIR ...)
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
t=$SECONDS
ctest "$@" | tee "$log"
status=${PIPESTATUS[0]}
echo "== ctest ($*): $((SECONDS - t)) s; the ten slowest:"
# "  12/230 Test  #40: MeshTest.Foo .........   Passed    1.23 sec"
sed -nE 's/^ *[0-9]+\/[0-9]+ +Test +#[0-9]+: ([^ ]+) .* ([0-9]+\.[0-9]+) sec$/\2 \1/p' "$log" |
  sort -rn | head -10 | awk '{ printf "  %8.2f s  %s\n", $1, $2 }'
exit "$status"
