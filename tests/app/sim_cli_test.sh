#!/usr/bin/env bash
# End-to-end check of `naowalk info` and `naowalk stand`: summaries, stand.json, exit codes and
# error messages. Run from the repository root (urdf/nao.urdf). Usage: sim_cli_test.sh NAOWALK
set -euo pipefail
naowalk="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$naowalk" info >"$tmp/info.txt"
grep -q "25 degrees of freedom" "$tmp/info.txt" || fail "info: no 25 DoF line"
grep -q "total mass 5.3053" "$tmp/info.txt" || fail "info: mass line"
grep -q "^RHipYawPitch .* mimic .*/ LHipYawPitch" "$tmp/info.txt" || fail "info: mimic row"
dh="$(grep "URDF vs DH" "$tmp/info.txt")" || fail "info: no DH line"
awk '{ m = $(NF-3); r = $(NF-1); exit !(m + 0 < 1e-9 && r + 0 < 1e-9) }' <<<"$dh" ||
  fail "info: $dh"

"$naowalk" stand --duration 0.5 --out "$tmp/out" >"$tmp/stand.txt"
grep -q "^fell: no" "$tmp/stand.txt" || fail "stand: $(cat "$tmp/stand.txt")"
grep -q '"fell": false' "$tmp/out/stand.json" || fail "stand.json: fell"
grep -q '"duration_s": 0.5,' "$tmp/out/stand.json" || fail "stand.json: duration"

# What draws nothing loads no OSMesa (nor the LLVM it brings): the loader's list of files.
LD_DEBUG=files "$naowalk" stand --duration 0.2 --out "$tmp/loaded" >/dev/null 2>"$tmp/loaded.txt"
grep -q "file=libBulletDynamics" "$tmp/loaded.txt" || fail "LD_DEBUG=files lists no Bullet"
if grep -q "libOSMesa" "$tmp/loaded.txt"; then fail "stand loads libOSMesa"; fi

"$naowalk" stand --duration 0.5 --solver bullet --solver-iterations 30 --friction 0.5 --dt 0.0005 \
  --out "$tmp/bullet" >"$tmp/bullet.txt"
grep -q "^stand: 0.500 s simulated, 0.5 ms steps, bullet solver, 30 iterations, friction 0.5$" \
  "$tmp/bullet.txt" || fail "stand --solver bullet: $(head -1 "$tmp/bullet.txt")"
grep -q "^fell: no" "$tmp/bullet.txt" || fail "stand --solver bullet: $(cat "$tmp/bullet.txt")"
grep -q '"solver": "bullet",' "$tmp/bullet/stand.json" || fail "stand.json: solver"
grep -q '"self_collision": true,' "$tmp/bullet/stand.json" || fail "stand.json: self_collision"
grep -q '"samples": 801' "$tmp/bullet/stand.json" || fail "stand.json: 0.5 ms steps"

expect_error() {
  local message="$1"
  shift
  local code=0
  "$naowalk" "$@" >/dev/null 2>"$tmp/stderr" || code=$?
  [[ "$code" == 2 ]] || fail "$* exited $code, expected 2"
  grep -qF -- "$message" "$tmp/stderr" || fail "$*: stderr '$(cat "$tmp/stderr")' lacks '$message'"
}
expect_error "naowalk: URDF file '$tmp/none.urdf' does not exist" info --urdf "$tmp/none.urdf"
expect_error "naowalk: --duration must be > 0.1 s, got 0" stand --duration 0 --out "$tmp/out"
expect_error "naowalk: --solver must be naowalk or bullet, got 'ode'" stand --solver ode
expect_error "naowalk: --friction must be in [0, 5], got -1" stand --friction -1
expect_error "naowalk: --dt must be in [0.0001, 0.005] s, got 0.01" stand --dt 0.01
echo "sim_cli_test: ok"
