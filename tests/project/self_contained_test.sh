#!/usr/bin/env bash
# The project documents itself: code, tests, tools and docs cite README.md, urdf/README.md or the
# paper's equation numbers, never material a user's clone does not have (design notes, reference
# notes, the folder they came from) or issue numbers. Prints every offending line; exit 1 if any.
# Usage: self_contained_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
# Built from pieces so that this file does not match itself.
design='DESIGN''(\.md)?( ?§|\b)'
notes='(REFER''ENCE|ACTU''ATORS)(\.md| ?§)'
folder='\.\./''shared|shared/(nao|paper|hooks)'
issue='\b[Ii]ssues? #?''[0-9]+'
pattern="$design|$notes|$folder|$issue"
files() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard -- "$@"
  else
    find "$@" -type f
  fi
}
checked=$(files src include tests tools lcmtypes urdf CMakeLists.txt README.md .ci | wc -l)
if hits=$(files src include tests tools lcmtypes urdf CMakeLists.txt README.md .ci |
          grep -v -x -F "tests/project/self_contained_test.sh" | xargs grep -n -E "$pattern" --); then
  echo "references to material outside the project (cite README.md, urdf/README.md or the paper):"
  echo "$hits"
  exit 1
fi
echo "self-contained: no references outside the project in $checked files"
