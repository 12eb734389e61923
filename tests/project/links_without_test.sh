#!/usr/bin/env bash
# Fails when any of the executables needs a shared library whose name contains WORD (ldd).
# Usage: links_without_test.sh WORD EXECUTABLE...
set -euo pipefail
word=$1
shift
status=0
for exe in "$@"; do
  if found=$(ldd "$exe" | grep -F "$word"); then
    echo "$(basename "$exe") links $word:"
    echo "$found"
    status=1
  else
    echo "$(basename "$exe"): no $word library among its $(ldd "$exe" | wc -l) shared libraries"
  fi
done
exit $status
