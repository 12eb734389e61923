#!/usr/bin/env bash
# The C++ sources follow the house style of .clang-format: fails when clang-format would change any
# tracked (or untracked, not ignored) *.cpp or *.hpp file, naming them and showing the first
# diagnostics. Fix with: clang-format -i FILE... CLANG_FORMAT picks another executable.
# Usage: format_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "clang-format not found: install the Debian package clang-format (tools/debian-packages.txt)"
  exit 1
fi
if [[ ! -f .clang-format ]]; then
  echo "no .clang-format in $PWD"
  exit 1
fi
version=$("$clang_format" --version | grep -oE '[0-9]+(\.[0-9]+)+' | head -n 1)

files=()
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  while IFS= read -r -d '' f; do
    [[ -f "$f" ]] && files+=("$f")  # a tracked file deleted in the work tree is skipped
  done < <(git ls-files -z --cached --others --exclude-standard -- '*.cpp' '*.hpp' | sort -zu)
else
  while IFS= read -r -d '' f; do
    files+=("$f")
  done < <(find src include tests -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
fi
if [[ ${#files[@]} -eq 0 ]]; then
  echo "no C++ files found in $PWD"
  exit 1
fi

status=0
diagnostics=$(printf '%s\0' "${files[@]}" |
              xargs -0 "$clang_format" --style=file --dry-run -Werror 2>&1) || status=$?
if [[ $status -ne 0 ]]; then
  mapfile -t offending < <(grep -oE '^[^:]+:[0-9]+:[0-9]+: error: code should be clang-formatted' \
                             <<<"$diagnostics" | sed -E 's/:[0-9]+:[0-9]+: error: .*//' | sort -u)
  if [[ ${#offending[@]} -eq 0 ]]; then
    echo "clang-format $version failed:"
  else
    echo "not formatted: ${#offending[@]} of ${#files[@]} files (clang-format $version; fix with" \
         "clang-format -i FILE...):"
    printf '  %s\n' "${offending[@]}"
    echo "first diagnostics:"
  fi
  head -n 20 <<<"$diagnostics"
  exit 1
fi
echo "formatted: ${#files[@]} files, clang-format $version"
