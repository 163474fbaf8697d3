#!/usr/bin/env bash
# Every kind of bad input gets exactly one error line "FILE:LINE: problem" (or "FILE: problem" for a whole
# file), exit status 2, and no output file left behind.
source "$(dirname "$0")/cli_lib.sh"
printf 'ox,oy,dx,dy\n0,0,1,-1\n' > "$dir/rays.csv"
printf 'xmin,ymin,xmax,ymax\n0,0,1,1\n' > "$dir/scene.csv"

scene_case() {  # NAME CONTENT EXPECTED
  printf "$2" > "$dir/$1"
  expect "$1" "$dir/$1:$3" -- "$cli" trace "$dir/$1" --rays "$dir/rays.csv" --out "$dir/out.csv"
}
scene_case malformed.csv 'xmin,ymin,xmax,ymax\n0,0,1,1\n0,0,1x,1\n' '3: column xmax: malformed number'
scene_case columns.csv '0,0,1,1\n0,0,1\n' '2: expected 4 columns, found 3'
scene_case nan.csv '0,0,1,1\n0,nan,1,1\n' '2: column ymin: not a number'
scene_case inf.csv '0,0,1,1\n0,0,inf,1\n' '2: column xmax: infinite number'
scene_case inverted.csv '0,0,1,1\n2,0,1,1\n' '2: rectangle has xmin > xmax'
scene_case syntax.json '{"rectangles": [\n [0,0,1,1],\n [0,0,1,1\n]}\n' '4: JSON'
scene_case outside.json '{"box": [0,0,1,1],\n "rectangles": [\n [0,0,2,1]]}\n' '3: rectangle 0 is not inside the box'
printf '' > "$dir/empty.csv"
expect empty.csv "$dir/empty.csv: the scene has no rectangles" -- "$cli" trace "$dir/empty.csv" --rays "$dir/rays.csv" --out "$dir/out.csv"
expect unreadable "$dir/missing.csv: cannot open file for reading" -- "$cli" trace "$dir/missing.csv" --rays "$dir/rays.csv" --out "$dir/out.csv"

printf 'ox,oy,dx,dy\n0,0,1,1\n0,0,0,0\n' > "$dir/zero.csv"
expect zero_direction "$dir/zero.csv:3: zero direction" -- "$cli" trace "$dir/scene.csv" --rays "$dir/zero.csv" --out "$dir/out.csv"
printf '0,0,1,1\n0,0,1e999,1\n' > "$dir/big.csv"
expect out_of_range "$dir/big.csv:2: column dx: number out of double range" -- "$cli" trace "$dir/scene.csv" --rays "$dir/big.csv" --out "$dir/out.csv"
printf '0,0,1,-1\n' > "$dir/fine.csv"
expect exact_input_double "exact input needs an exact kernel" -- "$cli" trace "$dir/scene.csv" --rays "$dir/fine.csv" --kernel epick --exact-input --out "$dir/out.csv"
expect unknown_kernel "--kernel" -- "$cli" trace "$dir/scene.csv" --rays "$dir/fine.csv" --kernel float --out "$dir/out.csv"
# The bad file is the rays file; the error is written before anything else, to stdout nothing.
expect bad_rays_stdout "$dir/zero.csv:3" -- "$cli" trace "$dir/scene.csv" --rays "$dir/zero.csv"

# A repeated JSON key is an error at the repetition, not a silent choice of one of them.
scene_case duplicate_key.json '{"rectangles": [[0,0,1,1]],\n "rectangles": [[5,5,6,6]]}\n' "2: duplicate key 'rectangles'"
# Oversized input: a number longer than any literal is rejected, quoting a short prefix only; so is a line
# longer than any valid one (before it is split into fields).
head -c 200000 /dev/zero | tr '\0' '7' > "$dir/long_number"
{ printf 'xmin,ymin,xmax,ymax\n0,0,'; cat "$dir/long_number"; printf ',1\n'; } > "$dir/long_number.csv"
expect long_number "$dir/long_number.csv:2: line longer than 8192 bytes" -- "$cli" trace "$dir/long_number.csv" --rays "$dir/rays.csv" --out "$dir/out.csv"
{ printf '0,0,'; head -c 2000 /dev/zero | tr '\0' '7'; printf ',1\n'; } > "$dir/long_field.csv"
expect long_field "$dir/long_field.csv:1: column xmax: number literal longer than 1024 characters: '7777777777777777777777777777777777777777...' (2000 characters)" -- "$cli" trace "$dir/long_field.csv" --rays "$dir/rays.csv" --out "$dir/out.csv"
{ printf '0'; for i in $(seq 1 3000); do printf ',0'; done; printf '\n'; } > "$dir/many_columns.csv"
expect many_columns "$dir/many_columns.csv:1: expected 4 columns, found 3001" -- "$cli" trace "$dir/many_columns.csv" --rays "$dir/rays.csv" --out "$dir/out.csv"
{ printf '{"rectangles": [[0,0,1,0.'; head -c 2000 /dev/zero | tr '\0' '0'; printf '1]]}\n'; } > "$dir/long_number.json"
expect long_number_json "$dir/long_number.json:1: rectangle 0: number literal longer than 1024 characters" -- "$cli" trace "$dir/long_number.json" --rays "$dir/rays.csv" --out "$dir/out.csv"
{ printf '{"rectangles": [[0,0,1,'; head -c 2000 /dev/zero | tr '\0' '9'; printf ']]}\n'; } > "$dir/huge_number.json"
expect huge_number_json "$dir/huge_number.json:1: JSON number out of double range" -- "$cli" trace "$dir/huge_number.json" --rays "$dir/rays.csv" --out "$dir/out.csv"
# More threads than the tool allows: one usage error, not an abort.
expect threads "--threads" -- "$cli" trace "$dir/scene.csv" --rays "$dir/fine.csv" --threads 40000 --out "$dir/out.csv"

# Scenes with materials (staircast simulate, docs/simulate.md).
sim_case() {  # NAME CONTENT EXPECTED
  printf "$2" > "$dir/$1"
  expect "sim_$1" "$dir/$1:$3" -- "$cli" simulate "$dir/$1" --out "$dir/out.csv"
}
sim_case material.json '{"rectangles": [\n {"box": [0,0,1,1], "material": "gold"}]}\n' "2: rectangle 0: unknown material 'gold'"
sim_case type.json '{"rectangles": [[0,0,1,1]],\n "materials": {"m": {\n "type": "metal"}}}\n' "3: material 'm': unknown type 'metal'"
sim_case ior.json '{"rectangles": [[0,0,1,1]],\n "materials": {"g": {"type": "glass",\n "ior": -1}}}\n' "3: material 'g': 'ior' must be a finite number > 0"
sim_case no_ior.json '{"rectangles": [[0,0,1,1]],\n "materials": {"g": {"type": "glass"}}}\n' "2: material 'g': glass needs 'ior'"
sim_case mirror_ior.json '{"rectangles": [[0,0,1,1]],\n "materials": {"g": {"type": "mirror", "ior": 2}}}\n' "2: material 'g': 'ior' is for glass only"
sim_case emitter_key.json '{"rectangles": [[0,0,1,1]],\n "emitters": [{"type": "ray", "origin": [2,2], "direction": [1,0],\n "colour": 1}]}\n' "3: emitter 0: unknown key 'colour'"
sim_case emitter_zero.json '{"rectangles": [[0,0,1,1]],\n "emitters": [{"type": "ray", "origin": [2,2],\n "direction": [0,0]}]}\n' "3: emitter 0: zero direction"
sim_case fan_count.json '{"rectangles": [[0,0,1,1]],\n "emitters": [{"type": "fan", "origin": [2,2], "count": 0}]}\n' "2: emitter 0: count must be an integer between 1 and 10^7"
sim_case depth.json '{"rectangles": [[0,0,1,1]],\n "max_depth": 1.5}\n' "2: 'max_depth' must be an integer between 0 and 10^8"
sim_case depth_huge.json '{"rectangles": [[0,0,1,1]],\n "max_depth": 1e16}\n' "2: 'max_depth' must be an integer between 0 and 10^8"
sim_case light_key.json '{"rectangles": [[0,0,1,1]],\n "lights": [{"position": [2,2], "power": 3}]}\n' "2: light 0: unknown key 'power'"
sim_case rect_key.json '{"rectangles": [\n {"box": [0,0,1,1], "matrial": "mirror"}]}\n' "2: rectangle 0: unknown key 'matrial'"

# A good run does produce the file, and no temporary is left.
"$cli" trace "$dir/scene.csv" --rays "$dir/fine.csv" --out "$dir/good.csv" || { echo "FAIL good run"; failures=$((failures+1)); }
[ -s "$dir/good.csv" ] || { echo "FAIL good run wrote nothing"; failures=$((failures+1)); }
if ls "$dir"/good.csv.tmp* > /dev/null 2>&1; then echo "FAIL temporary left"; failures=$((failures+1)); fi

# Running out of memory is bad input too. A mesh of 1500 + 1500 thin bars (2.25 million crossings per
# direction): its structures, estimated before they are built, exceed a budget of 0.1 GiB.
awk 'BEGIN { print "xmin,ymin,xmax,ymax"; for (i = 0; i < 1500; i++) { print 0 "," i ",1500," i + 0.25; print i ",0," i + 0.25 ",1500" } }' \
  > "$dir/mesh.csv"
expect memory_budget "$dir/mesh.csv: the staircase structures (up to " -- \
  "$cli" trace "$dir/mesh.csv" --rays "$dir/rays.csv" --out "$dir/out.csv" --method tr1 --memory-budget 0.1
# The grid lists each bar in the cells of its row or column only: --method auto takes it within the same
# budget, and answers as TR2 does. The grid alone, under a budget below its lists, is refused the same way.
awk 'BEGIN { print "ox,oy,dx,dy"; for (i = 0; i < 200; i++) dx = (i % 7) - 3; dy = (i % 5) - 2; if (dx == 0 && dy == 0) dy = 1; print (i * 37) % 1500 + 0.125 "," (i * 91) % 1500 "," dx "," dy }' \
  > "$dir/mesh_rays.csv"
"$cli" trace "$dir/mesh.csv" --rays "$dir/mesh_rays.csv" --out "$dir/auto.csv" --memory-budget 0.1 \
  && "$cli" trace "$dir/mesh.csv" --rays "$dir/mesh_rays.csv" --out "$dir/tr2.csv" --method tr2 \
  && cmp -s "$dir/auto.csv" "$dir/tr2.csv" || { echo "FAIL auto on the mesh within the budget"; failures=$((failures+1)); }
expect grid_budget "$dir/mesh.csv: the grid's cell lists would need about" -- \
  "$cli" trace "$dir/mesh.csv" --rays "$dir/rays.csv" --out "$dir/out.csv" --method grid --memory-budget 0.0001
expect bvh_budget "$dir/mesh.csv: the bounding-box hierarchy would need about" -- \
  "$cli" trace "$dir/mesh.csv" --rays "$dir/rays.csv" --out "$dir/out.csv" --method bvh --memory-budget 0.0001
# Sizes in the unit that reads best: 0.0001 GiB is 107,374 bytes.
expect budget_unit "beyond the memory budget of 104.9 KiB: use" -- \
  "$cli" trace "$dir/mesh.csv" --rays "$dir/rays.csv" --out "$dir/out.csv" --method bvh --memory-budget 0.0001
# An allocation that fails anyway (an address-space limit below the estimate's reach) gets one line too, from
# any thread. Not under AddressSanitizer, which reserves more address space than any such limit.
if ! ldd "$cli" 2> /dev/null | grep -q libasan; then
  expect out_of_memory "staircast: out of memory" -- \
    bash -c 'ulimit -v 600000 && exec "$0" trace "$1" --rays "$2" --out "$3" --method tr1 --memory-budget 100' "$cli" "$dir/mesh.csv" "$dir/rays.csv" "$dir/out.csv"
fi

finish "all bad-input cases rejected cleanly"
