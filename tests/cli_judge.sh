#!/usr/bin/env bash
# staircast judge from the command line: staircast's own answers (from trace) are all right; answers changed
# on purpose are named, exactly those rays; bad input gets one FILE:LINE line, exit 2 and no output file.
source "$(dirname "$0")/cli_lib.sh"

"$cli" generate grid --n 60 --size 12 --seed 3 --out "$dir/scene.json" || fail "generate scene"
"$cli" generate grid-rays --size 12 --count 400 --seed 4 --out "$dir/rays.csv" || fail "generate rays"
"$cli" trace "$dir/scene.json" --rays "$dir/rays.csv" --out "$dir/hits.csv" --kernel exact || fail "trace"
# trace writes ray,rect,feature,t,x,y,t_exact; the judge reads ray,rect,t (rect -1: no hit; an exit is no hit).
awk -F, 'NR == 1 { print "ray,rect,t"; next } { print $1 "," $2 "," ($2 == -1 ? 0 : $4) }' "$dir/hits.csv" > "$dir/theirs.csv"
"$cli" judge "$dir/scene.json" --rays "$dir/rays.csv" --hits "$dir/theirs.csv" --out "$dir/verdicts.csv" > "$dir/summary" \
  || { fail "staircast's own answers are not all right"; cat "$dir/summary"; }
[ "$(awk -F, 'NR > 1 && $2 != "right"' "$dir/verdicts.csv" | wc -l)" -eq 0 ] || fail "verdicts other than right"

# Rays 5, 17 and 123 changed: 5 and 17 claim no hit, 123 claims a far rectangle; the judge names those rays.
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } $1 == 5 || $1 == 17 { $2 = -1 } $1 == 123 { $2 = 59 } { print }' \
  "$dir/theirs.csv" > "$dir/changed.csv"
"$cli" judge "$dir/scene.json" --rays "$dir/rays.csv" --hits "$dir/changed.csv" --out "$dir/verdicts2.csv" > "$dir/summary2"
rc=$?
[ "$rc" -eq 1 ] || fail "changed answers: exit $rc, expected 1"
# Which rays are wrong: the changed ones whose new claim is not also right (a ray with no hit claimed -1 already).
named=$(awk -F, 'NR > 1 && $2 != "right" && $2 != "other-at-same-t" { printf "%s ", $1 }' "$dir/verdicts2.csv")
expected=$(awk -F, 'NR > 1 && (($1 == 5 || $1 == 17) && $2 != -1 || $1 == 123 && $2 != 59) { printf "%s ", $1 }' "$dir/theirs.csv")
[ "$named" = "$expected" ] || fail "the judge names '$named', the changed rays are '$expected'"
[ -n "$expected" ] || fail "the changes changed nothing (pick other rays)"

# generate hard: every family's expected answers are right by the judge (the unit tests check them against
# the independent slab oracle); changed on purpose in one family, exactly the changed rays are named.
"$cli" generate hard --out "$dir/hard" > /dev/null || fail "generate hard"
[ -s "$dir/hard/README.md" ] || fail "generate hard wrote no README.md"
families=0
for f in "$dir"/hard/*/; do
  families=$((families+1))
  awk -F, 'NR == 1 { print "ray,rect,t"; next } { print $1 "," $2 "," ($2 == -1 ? 0 : $5) }' "$f/expected.csv" > "$dir/exp.csv"
  "$cli" judge "$f/scene.csv" --rays "$f/rays.csv" --hits "$dir/exp.csv" --out "$dir/v.csv" > /dev/null \
    || fail "generate hard $(basename "$f"): its expected answers are not all right"
done
[ "$families" -ge 10 ] || fail "generate hard wrote $families families"
side="$dir/hard/side_lines"
awk -F, 'NR == 1 { print "ray,rect"; next } { r = $2; if ($1 % 50 == 7) r = (r == -1 ? 0 : -1); print $1 "," r }' "$side/expected.csv" > "$dir/exp2.csv"
"$cli" judge "$side/scene.csv" --rays "$side/rays.csv" --hits "$dir/exp2.csv" --out "$dir/v2.csv" > /dev/null
named=$(awk -F, 'NR > 1 && $2 != "right" { printf "%s ", $1 }' "$dir/v2.csv")
expected=$(awk -F, 'NR > 1 && $1 % 50 == 7 { printf "%s ", $1 }' "$side/expected.csv")
[ "$named" = "$expected" ] || fail "side_lines changed: the judge names '$named', the changed rays are '$expected'"

judge() { "$cli" judge "$dir/scene.json" --rays "$dir/rays.csv" --hits "$1" --out "$dir/out.csv"; }
printf 'ray,rect\n0,1\n0,2\n' > "$dir/twice.csv"
expect twice "$dir/twice.csv:3: ray 0 is answered twice (first on line 2)" -- judge "$dir/twice.csv"
printf 'ray,rect\n400,1\n' > "$dir/ray_range.csv"
expect ray_range "$dir/ray_range.csv:2: ray 400 is not one of the 400 rays" -- judge "$dir/ray_range.csv"
printf 'ray,rect\n0,60\n' > "$dir/rect_range.csv"
expect rect_range "$dir/rect_range.csv:2: rect 60 is not -1 (no hit) or one of the 60 rectangles" -- judge "$dir/rect_range.csv"
printf 'ray,rect\n0,1.5\n' > "$dir/fraction.csv"
expect fraction "$dir/fraction.csv:2: column rect: not an integer" -- judge "$dir/fraction.csv"
printf 'ray,rect\n0,1\n' > "$dir/short.csv"
expect missing_ray "$dir/short.csv: ray 1 has no answer" -- judge "$dir/short.csv"
printf 'ray,rect,t\n0,1\n' > "$dir/columns.csv"
expect columns "$dir/columns.csv:2: expected 3 columns, found 2" -- judge "$dir/columns.csv"

finish "judge: own answers right, changed answers named, bad input rejected"
