#!/usr/bin/env bash
# Output files (docs/file-formats.md, "Output files"): --out through a symbolic link writes the link's target
# and keeps the link; a dangling link creates its target; a FIFO is written in place, never replaced by a
# regular file; a command that fails leaves neither of its files behind (simulate with an SVG it cannot write).
source "$(dirname "$0")/cli_lib.sh"
printf 'xmin,ymin,xmax,ymax\n0,0,1,1\n' > "$dir/scene.csv"
printf 'ox,oy,dx,dy\n-1,0.5,1,0\n' > "$dir/rays.csv"

# A symbolic link to an existing file: the file gets the hits, the link stays a link.
printf 'old\n' > "$dir/target.csv"
ln -s target.csv "$dir/link.csv"
"$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --out "$dir/link.csv" || fail "trace through a link"
[ -L "$dir/link.csv" ] || fail "the link was replaced by a regular file"
grep -q '^0,0,left,1,' "$dir/target.csv" || fail "the link's target does not hold the hits"
ls "$dir" | grep -q tmp && fail "a temporary was left behind"

# A dangling link: its target is created.
ln -s made.csv "$dir/dangling.csv"
"$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --out "$dir/dangling.csv" || fail "trace through a dangling link"
[ -L "$dir/dangling.csv" ] || fail "the dangling link was replaced"
[ -f "$dir/made.csv" ] && grep -q '^0,0,left' "$dir/made.csv" || fail "the dangling link's target was not written"

# A FIFO: written in place (a reader on the other end gets the hits), still a FIFO afterwards.
mkfifo "$dir/fifo"
timeout 20 cat "$dir/fifo" > "$dir/from_fifo" &
reader=$!
timeout 20 "$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --out "$dir/fifo" || fail "trace into a FIFO"
[ -p "$dir/fifo" ] && { exec 3<> "$dir/fifo"; exec 3>&-; }  # a reader still waiting (nothing was written in place) ends; read-write does not block
wait $reader
[ -p "$dir/fifo" ] || fail "the FIFO was replaced"
grep -q '^0,0,left,1,' "$dir/from_fifo" || fail "the FIFO's reader did not get the hits"

# A directory is refused with one line.
mkdir "$dir/folder"
"$cli" trace "$dir/scene.csv" --rays "$dir/rays.csv" --out "$dir/folder" 2> "$dir/err" && fail "writing to a directory succeeded"
grep -q "is a directory" "$dir/err" || fail "no 'is a directory' error: $(cat "$dir/err")"

# simulate: an SVG that cannot be written leaves no paths file either.
printf '{"rectangles": [{"box": [0,0,5,1], "material": "mirror"}],\n "emitters": [{"type": "ray", "origin": [3,3], "direction": [1,-1]}]}\n' > "$dir/mirror.json"
"$cli" simulate "$dir/mirror.json" --out "$dir/paths.csv" --svg "$dir/nodir/p.svg" 2> "$dir/err"
[ $? -eq 2 ] || fail "simulate with an unwritable SVG: exit status not 2"
[ -e "$dir/paths.csv" ] && fail "simulate left its paths file behind when the SVG could not be written"
ls "$dir" | grep -q 'paths.csv.tmp' && fail "simulate left a temporary behind"

finish "output files: links followed, FIFOs written in place, nothing left behind on failure"
