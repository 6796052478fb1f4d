#!/usr/bin/env bash
# Checks that every C++ and GLSL file of the project is formatted with the project's
# .clang-format. With --fix, formats them in place instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mode=(--dry-run -Werror)
[ "${1:-}" = "--fix" ] && mode=(-i)
mapfile -t files < <(git ls-files --cached --others --exclude-standard \
  '*.cpp' '*.hpp' '*.h' '*.glsl' | while read -r f; do [ -f "$f" ] && echo "$f"; done)
[ ${#files[@]} -gt 0 ] || { echo "no source files found"; exit 1; }
clang-format "${mode[@]}" "${files[@]}"
echo "clang-format: ${#files[@]} files checked"
