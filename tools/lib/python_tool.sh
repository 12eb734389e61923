# Sourced by tools/plot, tools/sweep and tools/reproduce: runs a module of tools/naowalk_tools with
# build/venv's python, after preparing the venv (tools/lib/venv.sh) and generating the Python LCM
# types (build/python/naowalk) if they are missing.
#   naowalk_python_tool MODULE [--needs-naowalk] ARGS...
#   --needs-naowalk: also build build/naowalk if it is missing (unless NAOWALK_BIN is set).
# Build output goes to build/tools-build.log; stdout stays the tool's own.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

naowalk_python_tool() {
  local module="$1" root build
  shift
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  build="${NAOWALK_BUILD:-$root/build}"
  local targets=()
  [[ -f "$build/python/naowalk/__init__.py" ]] || targets+=(naowalk_lcmtypes_python)
  if [[ "${1:-}" == "--needs-naowalk" ]]; then
    shift
    [[ -n "${NAOWALK_BIN:-}" || -x "$build/naowalk" ]] || targets+=(naowalk)
  fi
  naowalk_venv "$build" >&2
  if [[ ${#targets[@]} -gt 0 ]]; then
    local log="$build/tools-build.log"
    echo "naowalk: building ${targets[*]}" >&2
    if ! { [[ -f "$build/CMakeCache.txt" ]] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release; } \
        >"$log" 2>&1 || ! cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >>"$log" 2>&1; then
      tail -n 30 "$log" >&2
      echo "naowalk: building ${targets[*]} failed (full log: $log)" >&2
      exit 1
    fi
  fi
  export NAOWALK_BUILD="$build"
  export PYTHONPATH="$root/tools:$build/python${PYTHONPATH:+:$PYTHONPATH}"
  exec "$NAOWALK_PYTHON" -m "naowalk_tools.$module" "$@"
}
