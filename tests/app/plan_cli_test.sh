#!/usr/bin/env bash
# End-to-end check of `naowalk plan`: CSV rows, file output, exit codes and error messages.
# Usage: plan_cli_test.sh PATH_TO_NAOWALK
set -euo pipefail
naowalk="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 3 steps at the default timing last 1.5 + 2.25 + 1.5 = 5.25 s: at 10 Hz the rows are
# t = 0, 0.1, ..., 5.2 (53 rows) plus the end t = 5.25; the walk ends in pose B at x = 4 sx.
"$naowalk" plan --steps 3 --rate 10 --csv - >"$tmp/stdout.csv"
header="$(head -n 1 "$tmp/stdout.csv")"
[[ "$header" == t,step,phase,support,torso_x,torso_y,torso_z,swing_x,swing_y,swing_z,* ]] ||
  fail "header: $header"
rows=$(($(wc -l <"$tmp/stdout.csv") - 1))
[[ "$rows" == 54 ]] || fail "expected 54 rows, got $rows"
last="$(tail -n 1 "$tmp/stdout.csv")"
awk -F, '{ exit !($1 == 5.25 && $2 == 2 && $3 == "single" && $4 == "left" &&
                  $5 == 0.14 && $6 == 0 && $7 == 0.3 && $8 == 0.14 && $9 == -0.05 && $10 == 0) }' \
  <<<"$last" || fail "last row: $last"

"$naowalk" plan --steps 3 --rate 10 --csv "$tmp/plan.csv"
cmp -s "$tmp/plan.csv" "$tmp/stdout.csv" || fail "--csv FILE differs from --csv -"

# Bad input: exit 2 and one line naming the problem.
expect_error() {
  local message="$1"
  shift
  local code=0
  "$naowalk" "$@" >/dev/null 2>"$tmp/stderr" || code=$?
  [[ "$code" == 2 ]] || fail "$* exited $code, expected 2"
  grep -qF -- "$message" "$tmp/stderr" || fail "$*: stderr '$(cat "$tmp/stderr")' lacks '$message'"
}
expect_error "naowalk: ts must be in [0.05, 300] s, got -1" plan --ts -1 --csv -
expect_error "naowalk: steps must be in [2, 1000], got 1" plan --steps 1 --csv -
expect_error "naowalk: rate must be in (0, 10000] Hz, got 0" plan --rate 0 --csv -
expect_error "--csv is required" plan
expect_error "--csv: cannot open '$tmp/missing/plan.csv' for writing" plan --csv "$tmp/missing/plan.csv"

# Help lists every flag with its unit and default.
"$naowalk" plan --help >"$tmp/help"
for flag in "--sx FLOAT=0.035" "--sy FLOAT=0.05" "--ts FLOAT=1.5" "--td FLOAT=0.75" \
  "--zc FLOAT=0.3" "--zm FLOAT=0.05" "--y-off FLOAT=0.016" "--g FLOAT=9.81" "--steps INT=8" \
  "--rate FLOAT=50" "--csv FILE|-"; do
  grep -qF -- "$flag" "$tmp/help" || fail "plan --help lacks '$flag'"
done
grep -qF "[m/s^2]" "$tmp/help" || fail "plan --help lacks units"
"$naowalk" --help | grep -q "plan" || fail "naowalk --help does not list plan"
echo "plan CLI: ok"
