#!/usr/bin/env bash
# Checks a `staircast report` folder: every section and figure is there, every figure is a non-empty SVG,
# and no number in the report is NaN or infinite.  Usage: check_report.sh DIR
set -euo pipefail
dir="$1"
md="$dir/report.md"
fail() { echo "check_report: $*" >&2; exit 1; }
[ -s "$md" ] || fail "$md missing or empty"
for section in "## 1. The paper's Fig. 5" "## 2. Fig. 6" "## 3. Fig. 7" "## 4. Formula verification" \
               "### The paper's claims" "## 5. What accuracy costs" "## 6. Peers" "### Targets" "## 7. Pictures" "## 8. Accuracy over many bounces"; do
  grep -qF "$section" "$md" || fail "section '$section' missing"
done
figures="fig5.svg fig6.svg fig7.svg chains.svg accuracy.svg peers_W1.svg peers_W2.svg partition_paper.svg partition_grid.svg"
for f in $figures; do grep -qF "]($f)" "$md" || fail "figure $f not shown in the report"; done
for f in $figures; do
  [ -s "$dir/$f" ] || fail "figure $f missing or empty"
  grep -q "<svg" "$dir/$f" || fail "figure $f is not SVG"
  grep -qiE '\b(nan|inf)\b' "$dir/$f" && fail "figure $f contains nan or inf"
done
for csv in fig5 fig6 fig7 chains accuracy peers bounces; do
  [ -s "$dir/$csv.csv" ] || fail "raw data $csv.csv missing"
done
if grep -nE '(^|[^A-Za-z])(nan|-?inf|infinity)([^A-Za-z]|$)' "$md" | grep -viE 'infinit(e|y) (numbers|values)|non-finite' ; then
  fail "non-finite number in the report"
fi
grep -q "formula = partition = arrangement in" "$md" || fail "formula claim missing"
grep -q '\*\*NO\*\*' "$md" && fail "an inconsistent partition in the formula verification"
echo "check_report: $md complete ($(echo $figures | wc -w) figures)"
