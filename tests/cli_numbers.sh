#!/usr/bin/env bash
# Numbers in and out of the tool (docs/file-formats.md, "Numbers"): exact input is decimal (no octal reading
# of "0.25" or "010"), every t written is a finite decimal (also beyond the double range), and the
# square-root kernel's '~' columns carry 40 significant digits.
source "$(dirname "$0")/cli_lib.sh"

# Exact input: 0.25 is 1/4 (not 21/100), 0.9 reads at all, 010/1 is 10.
printf 'xmin,ymin,xmax,ymax\n0.25,0,0.75,1\n' > "$dir/s.csv"
printf 'ox,oy,dx,dy\n0,0.5,1,0\n' > "$dir/r.csv"
"$cli" trace "$dir/s.csv" --rays "$dir/r.csv" --kernel exact --exact-input --out "$dir/h.csv" || fail "exact input run"
grep -q '^0,0,left,0.25,0.25,0.5,1/4$' "$dir/h.csv" || fail "0.25 under --exact-input: $(tail -1 "$dir/h.csv")"
printf 'xmin,ymin,xmax,ymax\n0.9,0,010/1,1\n' > "$dir/s9.csv"
"$cli" trace "$dir/s9.csv" --rays "$dir/r.csv" --kernel epeck --exact-input --out "$dir/h9.csv" 2> "$dir/err" || fail "0.9 and 010/1 rejected: $(cat "$dir/err")"
grep -q ',9/10$' "$dir/h9.csv" || fail "0.9 under --exact-input: $(tail -1 "$dir/h9.csv")"
printf 'ox,oy,dx,dy\n20,0.5,-1,0\n' > "$dir/back.csv"
"$cli" trace "$dir/s9.csv" --rays "$dir/back.csv" --kernel exact --exact-input --out "$dir/h10.csv" || fail "010/1 run"
grep -q '^0,0,right,10,10,0.5,10$' "$dir/h10.csv" || fail "010/1 is not 10: $(tail -1 "$dir/h10.csv")"

# A t beyond the double range is written as a finite decimal under every kernel (here about 1e310).
printf 'xmin,ymin,xmax,ymax\n0,0,1,1\n' > "$dir/unit.csv"
printf 'ox,oy,dx,dy\n2,0.5,-1e-310,0\n' > "$dir/tiny.csv"
for kernel in double epick epeck exact; do
  "$cli" trace "$dir/unit.csv" --rays "$dir/tiny.csv" --kernel $kernel --out "$dir/t.csv" || fail "tiny direction under $kernel"
  row=$(tail -1 "$dir/t.csv")
  t=$(echo "$row" | cut -d, -f4)
  case "$t" in
    *inf*|*nan*|"") fail "t under $kernel is not a finite decimal: $row" ;;
    1e+310|1.0000000000000*e+310|9.999999999999*e+309) ;;
    *) fail "t under $kernel is not about 1e310: $row" ;;
  esac
done

# The square-root kernel's decimals: 40 significant digits ('~4.001' followed by 36 zeros).
printf '{"box": [0,0,10,10], "rectangles": [{"box": [4.001,0,5,10], "material": "glass"}],\n "emitters": [{"type": "ray", "origin": [0,5], "direction": [1,0]}]}\n' > "$dir/glass.json"
"$cli" simulate "$dir/glass.json" --kernel exact --exact-input --out "$dir/paths.csv" > /dev/null || fail "simulate under the square-root kernel"
grep -q ',~4.001000000000000000000000000000000000000,' "$dir/paths.csv" || fail "40 digits: $(sed -n 2p "$dir/paths.csv")"

finish "numbers: exact input in base 10, finite t, 40-digit decimals"
