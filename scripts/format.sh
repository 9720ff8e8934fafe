#!/usr/bin/env bash
# Checks (or with --fix, applies) .clang-format on the C and C++ lines changed since the commit
# named in .clang-format-base: the tree is not reformatted wholesale (that would bury its
# history), but every change from that commit on must be formatted. Uses Debian's
# clang-format-14 through git clang-format, which formats only changed lines.
#
#   scripts/format.sh          exit 1 and print the diff if a changed line is not formatted
#   scripts/format.sh --fix    format the changed lines in the work tree
set -euo pipefail
cd "$(dirname "$0")/.."

base="$(tr -d '[:space:]' < .clang-format-base)"
if ! git rev-parse -q --verify "$base^{commit}" >/dev/null; then
  echo "format: the base commit $base is not in this clone's history (shallow clone?); nothing to compare"
  exit 100
fi
paths=(include src cli tests bench)
args=(--binary clang-format-14 --extensions c,h,cc,cpp --style file)
if [[ "${1:-}" == "--fix" ]]; then
  git clang-format-14 "${args[@]}" --force "$base" -- "${paths[@]}" || true
  exit 0
fi
out="$(git clang-format-14 "${args[@]}" --diff "$base" -- "${paths[@]}" || true)"
if [[ -z "$out" || "$out" == "no modified files to format" || "$out" == *"did not modify any files"* ]]; then
  echo "format: every C/C++ line changed since ${base:0:12} follows .clang-format"
  exit 0
fi
printf '%s\n' "$out"
echo "format: the lines above are not formatted; run scripts/format.sh --fix" >&2
exit 1
