#!/usr/bin/env bash
# Checks a `staircast report` folder: every section and figure is there, every figure is a non-empty SVG,
# and no number in the report is NaN or infinite.  Usage: check_report.sh DIR
set -euo pipefail
dir="$1"
md="$dir/report.md"
fail() { echo "check_report: $*" >&2; exit 1; }
[ -s "$md" ] || fail "$md missing or empty"
for section in "## 1. The paper's Fig. 5" "## 2. Fig. 6" "## 3. Fig. 7" "## 4. Formula verification" \
               "### The paper's claims" "## 5. What accuracy costs" "## 6. Peers" "### Targets" "### The float methods' failure map" "## 7. Pictures" "## 8. Accuracy over many bounces"; do
  grep -qF "$section" "$md" || fail "section '$section' missing"
done
figures="fig5.svg fig6.svg fig7.svg chains.svg accuracy.svg peers_W1.svg peers_W2.svg partition_paper.svg partition_grid.svg"
for f in $figures; do grep -qF "]($f)" "$md" || fail "figure $f not shown in the report"; done
for f in $figures; do
  [ -s "$dir/$f" ] || fail "figure $f missing or empty"
  grep -q "<svg" "$dir/$f" || fail "figure $f is not SVG"
  grep -qiE '\b(nan|inf)\b' "$dir/$f" && fail "figure $f contains nan or inf"
done
for csv in fig5 fig6 fig7 chains accuracy peers bounces failure_map; do
  [ -s "$dir/$csv.csv" ] || fail "raw data $csv.csv missing"
done
if grep -nE '(^|[^A-Za-z])(nan|-?inf|infinity)([^A-Za-z]|$)' "$md" | grep -viE 'infinit(e|y) (numbers|values)|non-finite' ; then
  fail "non-finite number in the report"
fi
grep -q "formula = partition = CGAL arrangement in" "$md" || fail "formula claim missing"
grep -q '\*\*NO\*\*' "$md" && fail "an inconsistent partition in the formula verification"
# claims.csv: every id of docs/report.md, each verdict recomputed from its value and bounds, and some values
# recomputed from the data files beside it (the report's rules, written again here).
claims="$dir/claims.csv"
[ -s "$claims" ] || fail "claims.csv missing"
awk -v fig5="$dir/fig5.csv" -v fig6="$dir/fig6.csv" -v peers="$dir/peers.csv" '
  function split_csv(line, f,    n, i, c, q, field) {  # RFC 4180 fields of one line into f[1..n]
    n = 0; field = ""; q = 0
    for (i = 1; i <= length(line); i++) {
      c = substr(line, i, 1)
      if (q) { if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { field = field c; i++ } else q = 0 } else field = field c }
      else if (c == "\"") q = 1
      else if (c == ",") { f[++n] = field; field = "" }
      else field = field c
    }
    f[++n] = field
    return n
  }
  function exponent(xs, ys, k,    i, sx, sy, sxx, sxy, lx, ly) {  # least squares of log y on log x
    sx = sy = sxx = sxy = 0
    for (i = 1; i <= k; i++) { lx = log(xs[i]); ly = log(ys[i]); sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly }
    return (k * sxy - sx * sy) / (k * sxx - sx * sx)
  }
  function near(a, b) { return (a - b) <= 1e-6 * (1 + (a < 0 ? -a : a)) && (b - a) <= 1e-6 * (1 + (a < 0 ? -a : a)) }
  BEGIN {
    # fig5.csv: n,tr1_ms,tr2_ms,tr3_ms,scenes,tr1_double_ms,tr2_double_ms,tr3_double_ms,rng_ms,...
    getline header < fig5; k5 = 0
    while ((getline line < fig5) > 0) { split(line, v, ","); k5++; n5[k5] = v[1]; t1[k5] = v[6] + v[9]; t2[k5] = v[7] + v[9]; tr2[k5] = v[7] }
    # fig6.csv: n,sqrt_n,tr1_ns,locate_ns,...
    getline header < fig6; k6 = 0
    while ((getline line < fig6) > 0) { split(line, v, ","); k6++; n6[k6] = v[1]; loc[k6] = v[4] }
    expected["tr2_linear"] = exponent(n5, tr2, k5)
    expected["location_time_constant"] = loc[k6] / loc[1]
    cross = 1e308  # TR1 against TR2 under double, the generation of the rays in both
    for (i = 1; i <= k5; i++) if (t1[i] < t2[i]) {
      if (i == 1) { cross = n5[1]; break }
      r0 = log(t1[i - 1] / t2[i - 1]); r = log(t1[i] / t2[i]); fr = r0 / (r0 - r)
      cross = exp(log(n5[i - 1]) + fr * (log(n5[i]) - log(n5[i - 1]))); break
    }
    expected["crossover_tr1_tr2"] = cross
    # peers.csv: workload,n,method,ns_per_ray,...: the hybrid against the faster of the grid and TR1 on the
    # last W4 row where the hybrid was built (the heaviest overlap it is measured on)
    getline header < peers
    while ((getline line < peers) > 0) {
      split(line, v, ",")
      if (substr(v[1], 1, 2) != "W4") continue
      if (v[1] != w4) { w4 = v[1]; h = g = t = "" }  # the hybrid is not built on the last row: the last row with it counts
      if (v[3] == "hybrid-epick") h = v[4]; if (v[3] == "grid-epick") g = v[4]; if (v[3] == "tr1-epick") t = v[4]
      if (h != "" && g != "" && t != "") expected["partition_in_subdivision_pays"] = h / (g < t ? g : t)
    }
  }
  NR == 1 { next }
  {
    n = split_csv($0, f)
    if (n != 12) { print "claims.csv line " NR ": " n " fields"; bad = 1; next }
    id = f[1]; seen[id] = 1; verdict = f[5]
    if (f[8] == "") want = "not tested"
    else if (f[8] + 0 >= f[9] + 0 && f[8] + 0 <= f[10] + 0) want = "confirmed"
    else if (f[8] + 0 >= f[11] + 0 && f[8] + 0 <= f[12] + 0) want = "differs"
    else want = "refuted"
    if (verdict != want) { print "claim " id ": verdict " verdict ", its rule gives " want; bad = 1 }
    if (id in expected && !near(f[8] + 0, expected[id])) { print "claim " id ": value " f[8] ", the data files give " expected[id]; bad = 1 }
  }
  END {
    split("formulas regions_sqrt_2n regions_crossed_sqrt_n location_time_constant tr1_tracing_time_sqrt_n tr1_tracing_work_sqrt_n " \
          "tr2_linear tr3_fewer_rectangles tr3_log_term crossover_tr1_tr2 crossover_tr1_tr3 free_path_constant narrowing_below_log " \
          "al1_quadratic al2_linear location_preprocessing_linear few_intersection_tests separate_data_per_direction effective_method " \
          "partition_in_subdivision_pays", ids, " ")
    for (i in ids) if (!(ids[i] in seen)) { print "claim " ids[i] " missing"; bad = 1 }
    exit bad
  }' "$claims" || fail "claims.csv does not follow from its rules and data"

echo "check_report: $md complete ($(echo $figures | wc -w) figures)"
