#!/usr/bin/env bash
# Fails when a tracked .cc or .h file is not formatted as the committed
# .clang-format says (clang-format --dry-run --Werror), listing the files.
# clang-format is Debian 12's (clang-format 14; scripts/setup installs it):
# another version may format differently. Fix with the command printed.
# Usage: check_format.sh [SOURCE_DIR] [CLANG_FORMAT]   (a ctest test)
set -euo pipefail
src=${1:-$(dirname "$0")/../..}
clang_format=${2:-clang-format}
cd "$src"
if ! command -v "$clang_format" >/dev/null; then
  echo "check_format: $clang_format is missing (scripts/setup installs Debian's clang-format)" >&2
  exit 1
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "check_format: $src is not a git checkout; no tracked files to check (skipped)"
  exit 77
fi
files=()
while IFS= read -r -d '' f; do
  [ -f "$f" ] && files+=("$f")  # not a file deleted in the working tree
done < <(git ls-files -z -- '*.cc' '*.h')
out=$(mktemp)
trap 'rm -f "$out"' EXIT
if "$clang_format" --dry-run --Werror "${files[@]}" >"$out" 2>&1; then
  echo "check_format: ${#files[@]} files formatted as .clang-format says ($("$clang_format" --version))"
  exit 0
fi
bad=$(grep -oE '^[^:]+\.(cc|h):[0-9]+:[0-9]+: error' "$out" | cut -d: -f1 | sort -u)
if [ -z "$bad" ]; then  # clang-format failed otherwise (a bad .clang-format?)
  cat "$out"
  exit 1
fi
echo "check_format: not formatted as .clang-format says ($("$clang_format" --version)):"
echo "$bad" | sed 's/^/  /'
echo "fix: clang-format -i $(echo "$bad" | tr '\n' ' ')"
echo "first differences:"
head -n 30 "$out"
exit 1
