#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# CI: the README stays a front door. Fails, with one line saying why, if
# README.md has 250 lines or more, or if a picture it shows (![...](FILE) or
# <img src="FILE">, a path in the repository) does not exist. Results, tables
# and long discussions belong in doc/ and benchmarks/results/.
set -euo pipefail
cd "$(dirname "$0")/.."

readme=README.md
limit=250

if [ ! -f "$readme" ]; then
  echo "check-readme: $readme is missing" >&2
  exit 1
fi

lines=$(wc -l < "$readme")
if [ "$lines" -ge "$limit" ]; then
  echo "check-readme: $readme has $lines lines, the limit is under $limit (move results and details to doc/)" >&2
  exit 1
fi

# The images the README links to: Markdown ![alt](path "title") and HTML <img src="path">.
images=$(
  {
    grep -o '!\[[^]]*\]([^)]*)' "$readme" | sed -E 's/^!\[[^]]*\]\(([^ )]*).*$/\1/' || true
    grep -oiE '<img[^>]*src="[^"]*"' "$readme" | sed -E 's/.*src="([^"]*)".*/\1/I' || true
  } | sed -E 's/[#?].*$//'
)

missing=()
count=0
while IFS= read -r image; do
  [ -n "$image" ] || continue
  case "$image" in
    http://* | https://* | data:*) continue ;;
  esac
  count=$((count + 1))
  [ -f "$image" ] || missing+=("$image")
done <<< "$images"

if [ ${#missing[@]} -gt 0 ]; then
  echo "check-readme: $readme shows images that do not exist: ${missing[*]}" >&2
  exit 1
fi

echo "check-readme: $readme has $lines lines (limit: under $limit) and $count images, all present"
