#!/usr/bin/env bash
# `cmake --install` of a build into a temporary prefix, then the installed naowalk run from a
# temporary folder outside the checkout: it finds its robot files in the prefix, walks, and
# --urdf / --robot-file still override them. Also checks the installed LCM types and Python tools.
# Usage: install_test.sh BUILD_DIR
set -euo pipefail
build="$1"
prefix="$(mktemp -d)"
work="$(mktemp -d)"
trap 'rm -rf "$prefix" "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install into $prefix"; }
for file in bin/naowalk share/naowalk/urdf/nao.urdf share/naowalk/urdf/nao-robot.toml \
    include/naowalk/walk_state_t.hpp share/naowalk/python/naowalk/walk_state_t.py \
    share/naowalk/python/naowalk_tools/sweep.py share/naowalk/python-requirements.txt \
    share/java/naowalk_lcmtypes.jar share/naowalk/lcmtypes/walk_state_t.lcm; do
  [[ -f "$prefix/$file" ]] || fail "not installed: $file"
done

cd "$work"
"$prefix/bin/naowalk" walk --quiet --steps 2 --timing off >walk.out 2>walk.err ||
  { cat walk.err >&2; fail "the installed naowalk walk from $work"; }
[[ -s out/walk.lcmlog && -s out/summary.json ]] || fail "no log or summary in $work/out"
grep -q '"steps_planned": 2' out/summary.json || fail "summary.json: not a 2-step walk"
"$prefix/bin/naowalk" info >info.out 2>&1 || { cat info.out >&2; fail "naowalk info"; }

# The flags still win over the installed files.
set +e
"$prefix/bin/naowalk" walk --quiet --steps 2 --urdf missing.urdf 2>urdf.err
urdf_status=$?
"$prefix/bin/naowalk" walk --quiet --steps 2 --robot-file missing.toml 2>robot.err
robot_status=$?
set -e
[[ $urdf_status == 2 ]] && grep -q "missing.urdf" urdf.err || fail "--urdf missing.urdf: $(cat urdf.err)"
[[ $robot_status == 2 ]] && grep -q "missing.toml" robot.err ||
  fail "--robot-file missing.toml: $(cat robot.err)"

# The Python LCM types import from the prefix (they need no other package).
PYTHONPATH="$prefix/share/naowalk/python" python3 -c \
  'import naowalk; assert naowalk.walk_state_t.__name__ == "walk_state_t"' ||
  fail "import naowalk from $prefix/share/naowalk/python"
echo "installed into $prefix and walked from $work"
