#!/usr/bin/env bash
# bench/figures.py on a tree of its own: `check` passes when every quoted figure is the recorded
# one and fails naming the file, the line and both values when one differs or is unknown;
# `write` puts the record's values into every span and leaves the rest of the text as it was.
set -euo pipefail
figures="$1"
tree="$(mktemp -d)"
trap 'rm -rf "${tree}"' EXIT
mkdir -p "${tree}/docs"
cat >"${tree}/docs/figures.json" <<'JSON'
{"run": {"date": "d"}, "figures": {"a.max": "22.4 M", "t.table": "\n\n| x |\n|---|\n| 1 |\n\n"}}
JSON
printf 'max <!--f:a.max-->22.4 M<!--/f--> here\n' >"${tree}/README.md"
printf 'again <!--f:a.max-->22.4 M<!--/f-->\n<!--f:t.table-->\n\n| x |\n|---|\n| 1 |\n\n<!--/f-->\n' \
  >"${tree}/docs/one.md"
"${figures}" --root "${tree}" check

# A figure typed by hand that disagrees: the check names where and both values.
sed -i 's/again <!--f:a.max-->22.4 M/again <!--f:a.max-->22.3 M/' "${tree}/docs/one.md"
if out=$("${figures}" --root "${tree}" check 2>&1); then
  echo "figures_test: check passed a figure that disagrees" >&2; exit 1
fi
grep -q "docs/one.md:1: figure 'a.max' reads '22.3 M' here, '22.4 M' in docs/figures.json" <<<"${out}"

# write puts the record back; the text around the spans stays.
"${figures}" --root "${tree}" write "${tree}/docs/figures.json"
"${figures}" --root "${tree}" check
grep -qx 'again <!--f:a.max-->22.4 M<!--/f-->' "${tree}/docs/one.md"

# A span naming no recorded figure fails both, and write changes nothing then.
printf 'new <!--f:b.min-->1<!--/f-->\n' >>"${tree}/README.md"
before=$(cat "${tree}/README.md")
if "${figures}" --root "${tree}" check 2>/dev/null; then
  echo "figures_test: check passed an unknown figure" >&2; exit 1
fi
if "${figures}" --root "${tree}" write "${tree}/docs/figures.json" 2>/dev/null; then
  echo "figures_test: write took an unknown figure" >&2; exit 1
fi
[ "$(cat "${tree}/README.md")" = "${before}" ]
echo "figures_test: ok"
