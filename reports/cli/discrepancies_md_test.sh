#!/bin/sh
# SPDX-License-Identifier: MIT
# docs/discrepancies.md must be what `globalswarm discrepancies` writes from the current
# reports/discrepancies.toml, on stdout and with --out.
# Usage: discrepancies_md_test.sh GLOBALSWARM COMMITTED_MD SCRATCH_DIR
set -u
bin=$1 committed=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
"$bin" discrepancies > "$scratch/stdout.md" || { echo "globalswarm discrepancies failed" >&2; exit 1; }
"$bin" discrepancies --out "$scratch/out.md" || { echo "globalswarm discrepancies --out failed" >&2; exit 1; }
cmp -s "$scratch/stdout.md" "$scratch/out.md" || { echo "stdout and --out differ" >&2; exit 1; }
if ! cmp -s "$scratch/out.md" "$committed"; then
  echo "$committed is out of date; regenerate it with" >&2
  echo "  cmake --build build --target discrepancies_md   (or: globalswarm discrepancies --out docs/discrepancies.md)" >&2
  diff "$committed" "$scratch/out.md" >&2
  exit 1
fi
echo "docs/discrepancies.md matches reports/discrepancies.toml"
