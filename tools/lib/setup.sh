# Sourced by tools/walk, tools/test and tools/bench: install missing Debian packages, configure and
# build (naowalk_build [TARGET ...]: only those targets and what they need; default everything).
# NAOWALK_CMAKE_ARGS: extra configure arguments (tools/test turns warnings into errors with them);
# NAOWALK_BUILD_TYPE: the CMake build type (Release; tools/test --sanitize: RelWithDebInfo).
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

NAOWALK_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
NAOWALK_BUILD="${NAOWALK_BUILD:-$NAOWALK_ROOT/build}"

# naowalk_missing_packages [LIST]: the packages of LIST (default tools/debian-packages.txt) not
# installed.
naowalk_missing_packages() {
  local list="${1:-$NAOWALK_ROOT/tools/debian-packages.txt}" pkg missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done < "$list"
  echo "${missing[@]:-}"
}

# naowalk_install_packages [LIST]: installs what naowalk_missing_packages LIST names.
naowalk_install_packages() {
  local missing
  missing="$(naowalk_missing_packages "$@")"
  [[ -z "$missing" ]] && return 0
  if [[ "$(id -u)" != 0 ]]; then
    echo "naowalk: missing Debian packages; run this, then try again:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends $missing" >&2
    exit 2
  fi
  echo "naowalk: installing $missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

naowalk_build() {
  mkdir -p "$NAOWALK_BUILD"
  local log="$NAOWALK_BUILD/build.log" targets=()
  if [[ $# -gt 0 ]]; then targets=(--target "$@"); fi
  if ! { cmake -S "$NAOWALK_ROOT" -B "$NAOWALK_BUILD" -DCMAKE_BUILD_TYPE="${NAOWALK_BUILD_TYPE:-Release}" \
           ${NAOWALK_CMAKE_ARGS:-} &&
         cmake --build "$NAOWALK_BUILD" -j "$(nproc)" "${targets[@]}"; } >"$log" 2>&1; then
    grep -v -E '^\[ *[0-9]+%\]' "$log" | tail -n 60 >&2
    echo "naowalk: build failed (full log: $log)" >&2
    exit 1
  fi
}
