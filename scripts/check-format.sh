#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says (clang-format
# --dry-run -Werror); prints the files that are not, and the command that formats them.
# Exit 0 when all are clean, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${CLANG_FORMAT:-clang-format}"
command -v "$clang_format" >/dev/null || { echo "check-format: $clang_format not found (apt-get install clang-format)" >&2; exit 2; }
[ -f .clang-format ] || { echo "check-format: no .clang-format at the top of the tree" >&2; exit 2; }
mapfile -t files < <(git ls-files -- '*.cpp' '*.cc' '*.h' '*.hpp')
unclean=()
for f in "${files[@]}"; do
  "$clang_format" --style=file --dry-run -Werror "$f" >/dev/null 2>&1 || unclean+=("$f")
done
if [ ${#unclean[@]} -eq 0 ]; then
  echo "check-format: all ${#files[@]} C++ files clean ($("$clang_format" --version))"
  exit 0
fi
echo "check-format: ${#unclean[@]} of ${#files[@]} C++ files not clean:"
printf '  %s\n' "${unclean[@]}"
echo "format them with: $clang_format -i ${unclean[*]}"
exit 1
