#!/usr/bin/env bash
# `staircast simulate` simulates only the effects asked for (docs/simulate.md): the picture's lit sides cost
# shadow queries only when an SVG is written (here 3 squares, the light up-left of all: their left and top
# sides face it, 16 pieces each, 96 queries).
source "$(dirname "$0")/cli_lib.sh"
printf '{"box": [0,0,10,10], "rectangles": [[2,2,3,3], [5,5,6,6], [7,1,8,2]],\n "emitters": [{"type": "ray", "origin": [0,0], "direction": [1,1]}],\n "lights": [{"position": [1,9]}]}\n' > "$dir/lit.json"
"$cli" simulate "$dir/lit.json" --out "$dir/paths.csv" > "$dir/summary" || fail "simulate without --svg"
grep -q "1 shadow queries (0 more for the picture)" "$dir/summary" || fail "without --svg: $(head -1 "$dir/summary")"
"$cli" simulate "$dir/lit.json" --out "$dir/paths.csv" --svg "$dir/p.svg" > "$dir/summary" || fail "simulate with --svg"
grep -q "1 shadow queries (96 more for the picture)" "$dir/summary" || fail "with --svg: $(head -1 "$dir/summary")"
finish "simulate: the picture's shadow queries only with --svg"
