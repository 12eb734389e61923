# The tools' Python virtual environment: build/venv with tools/python-requirements.txt from PyPI
# (the Debian python3 has no lcm module). Idempotent: reinstalls only when the requirements change.
#   sourced:  naowalk_venv [BUILD_DIR]   then "$NAOWALK_PYTHON" is the venv's python
#             naowalk_venv_extra REQUIREMENTS [BUILD_DIR]   the same, plus a further pinned file
#             (e.g. tools/bench-requirements.txt) installed into the same venv when it changes
#   run:      bash tools/lib/venv.sh [BUILD_DIR]
set -euo pipefail

# pip install -r REQUIREMENTS into the venv of $NAOWALK_PYTHON, quietly (output in LOG, its tail
# on failure); on success REQUIREMENTS is copied to STAMP.
naowalk_pip_install() {
  local requirements="$1" log="$2" stamp="$3"
  if ! "$NAOWALK_PYTHON" -m pip install --disable-pip-version-check --no-input -q \
      -r "$requirements" >"$log" 2>&1; then
    tail -n 20 "$log" >&2
    echo "naowalk: pip install -r $requirements failed (full log: $log)" >&2
    return 1
  fi
  cp "$requirements" "$stamp"
}

naowalk_venv() {
  local root build venv requirements stamp
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  build="${1:-${NAOWALK_BUILD:-$root/build}}"
  venv="$build/venv"
  requirements="$root/tools/python-requirements.txt"
  stamp="$venv/.naowalk-requirements"
  NAOWALK_PYTHON="$venv/bin/python"
  if [[ -x "$NAOWALK_PYTHON" && -f "$stamp" ]] && cmp -s "$requirements" "$stamp"; then
    return 0
  fi
  echo "naowalk: preparing the Python environment $venv" >&2
  mkdir -p "$build"
  python3 -m venv "$venv"
  naowalk_pip_install "$requirements" "$venv/pip.log" "$stamp"
}

naowalk_venv_extra() {
  local requirements="$1" root build venv stamp
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  build="${2:-${NAOWALK_BUILD:-$root/build}}"
  naowalk_venv "$build"
  venv="$build/venv"
  stamp="$venv/.naowalk-$(basename "$requirements")"
  if [[ -f "$stamp" ]] && cmp -s "$requirements" "$stamp"; then
    return 0
  fi
  echo "naowalk: installing $(basename "$requirements") into $venv" >&2
  naowalk_pip_install "$requirements" "$venv/pip-$(basename "$requirements" .txt).log" "$stamp"
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  naowalk_venv "$@"
fi
