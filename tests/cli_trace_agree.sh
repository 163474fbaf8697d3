#!/usr/bin/env bash
# `staircast trace` with tr1, tr2, tr3, the grid and the bvh gives identical files (rectangle, feature, t, point,
# exact t) for every exact-predicates kernel on generated degenerate grid scenes, and the three kernels agree on
# rect and feature; auto equals tr2 on a paper scene, where it picks the bvh.
set -eu
cli=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for seed in 1 2 3 4 5; do
  "$cli" generate grid --n 60 --size 10 --seed $seed --out "$dir/scene.csv"
  "$cli" generate grid-rays --size 10 --count 400 --seed $seed --out "$dir/rays.csv"
  for kernel in epick epeck exact; do
    for mode in closed exclude-origin; do
      "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --kernel $kernel --method tr2 --mode $mode --out "$dir/tr2.csv"
      "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --kernel $kernel --method tr3 --mode $mode --out "$dir/tr3.csv"
      "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --kernel $kernel --method tr1 --mode $mode --out "$dir/tr1.csv"
      "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --kernel $kernel --method grid --mode $mode --out "$dir/grid.csv"
      "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --kernel $kernel --method bvh --mode $mode --out "$dir/bvh.csv"
      cmp -s "$dir/tr2.csv" "$dir/tr3.csv" || { echo "tr2 and tr3 differ: seed $seed kernel $kernel mode $mode"; diff "$dir/tr2.csv" "$dir/tr3.csv" | head; exit 1; }
      cmp -s "$dir/tr2.csv" "$dir/tr1.csv" || { echo "tr2 and tr1 differ: seed $seed kernel $kernel mode $mode"; diff "$dir/tr2.csv" "$dir/tr1.csv" | head; exit 1; }
      cmp -s "$dir/tr2.csv" "$dir/grid.csv" || { echo "tr2 and grid differ: seed $seed kernel $kernel mode $mode"; diff "$dir/tr2.csv" "$dir/grid.csv" | head; exit 1; }
      cmp -s "$dir/tr2.csv" "$dir/bvh.csv" || { echo "tr2 and bvh differ: seed $seed kernel $kernel mode $mode"; diff "$dir/tr2.csv" "$dir/bvh.csv" | head; exit 1; }
      cut -d, -f1-3 "$dir/tr2.csv" > "$dir/answers.$kernel.$mode"
    done
  done
  for mode in closed exclude-origin; do
    cmp -s "$dir/answers.epick.$mode" "$dir/answers.exact.$mode" || { echo "epick and exact differ (seed $seed, $mode)"; exit 1; }
    cmp -s "$dir/answers.epeck.$mode" "$dir/answers.exact.$mode" || { echo "epeck and exact differ (seed $seed, $mode)"; exit 1; }
  done
  lines=$(wc -l < "$dir/tr2.csv")
  [ "$lines" -eq 401 ] || { echo "expected 401 lines, got $lines"; exit 1; }
done
# The descriptive method names are the paper's.
for alias in staircase:tr1 brute-force:tr2 sorted-lists:tr3 uniform-grid:grid box-tree:bvh; do
  "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --method "${alias%%:*}" --out "$dir/alias.csv"
  "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --method "${alias##*:}" --out "$dir/paper.csv"
  cmp -s "$dir/alias.csv" "$dir/paper.csv" || { echo "--method ${alias%%:*} differs from ${alias##*:}"; exit 1; }
done
# The paper's sparse scene: auto (the bvh there: docs/manual.md, "Choosing a method") answers as tr2.
"$cli" generate paper --n 3000 --seed 7 --out "$dir/paper.csv"
"$cli" generate rays --scene "$dir/paper.csv" --grid 30 --seed 8 --quadrant all --out "$dir/paper_rays.csv"
"$cli" trace "$dir/paper.csv" --rays "$dir/paper_rays.csv" --out "$dir/auto.csv"
"$cli" trace "$dir/paper.csv" --rays "$dir/paper_rays.csv" --method tr2 --out "$dir/paper_tr2.csv"
cmp -s "$dir/auto.csv" "$dir/paper_tr2.csv" || { echo "auto differs from tr2 on the paper scene"; diff "$dir/auto.csv" "$dir/paper_tr2.csv" | head; exit 1; }
# --explain: the same answers, and one line on standard error saying what auto chose there and from what.
"$cli" trace "$dir/paper.csv" --rays "$dir/paper_rays.csv" --out "$dir/explained.csv" --explain 2> "$dir/explain.txt"
cmp -s "$dir/auto.csv" "$dir/explained.csv" || { echo "--explain changed the answers"; exit 1; }
[ "$(wc -l < "$dir/explain.txt")" -eq 1 ] || { echo "--explain: expected one line, got:"; cat "$dir/explain.txt"; exit 1; }
grep -q "^method auto chose bvh: K = .* (the hierarchy from 1.50), builds: hierarchy .* budget " "$dir/explain.txt" \
  || { echo "--explain: unexpected line: $(cat "$dir/explain.txt")"; exit 1; }
"$cli" trace "$dir/paper.csv" --rays "$dir/paper_rays.csv" --out "$dir/explained.csv" --method staircase --explain 2> "$dir/explain.txt"
[ "$(cat "$dir/explain.txt")" = "method tr1, as named by --method" ] || { echo "--explain with --method: $(cat "$dir/explain.txt")"; exit 1; }
echo "tr1 == tr2 == tr3 == grid == bvh for epick, epeck, exact on 5 grid scenes x 400 rays x 2 modes; auto == tr2 on a paper scene, --explain names its choice; the method names agree"
