#!/usr/bin/env bash
# Same-process A/B of TR1's time per ray (or, with --build, of building its four quadrant structures on two
# threads) between two revisions or a revision and the working tree: both versions' headers compiled into
# one binary under two namespace names, their passes alternated.
#   bench/ab/ab_trace.sh [--build] REV_A REV_B [PASSES] [N...]   (REV: a git revision, "." the working tree)
#   bench/ab/ab_trace.sh 284038c . 15 1000 100000 1000000
#   bench/ab/ab_trace.sh --build 284038c . 7 1000000
# Run each order once (A/B, then B/A): the first of the pair can gain or lose a few percent. AB_RAYS=all:
# the paper's origins with directions in all four quadrants (default: one quadrant). AB_KERNEL=epeck: TR1
# under Epeck (default: Epick). AB_METHOD=batch: the rays as one trace_batch on one thread.
set -euo pipefail
repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
mode=()
if [ "${1:-}" = "--build" ]; then mode=(--build); shift; fi
rev_a=$1 rev_b=$2
passes=${3:-15}
shift $(( $# < 3 ? $# : 3 ))
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(100 1000 10000 100000 1000000)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
layers="kernel partition trace simulate io validate"
headers() {  # $1 revision, $2 destination: the header tree staircast/... of that revision (its layer folders)
  mkdir -p "$2/staircast"
  if [ "$1" = "." ]; then
    for d in $layers; do [ -d "$repo/$d" ] && cp -r "$repo/$d" "$2/staircast/"; done
  else
    local present=()
    for d in $layers; do git -C "$repo" cat-file -e "$1:$d" 2> /dev/null && present+=("$d"); done
    git -C "$repo" archive "$1" "${present[@]}" | tar -x -C "$2/staircast"
  fi
}
headers "$rev_a" "$work/a"
headers "$rev_b" "$work/b"
flags=(-O3 -DNDEBUG -std=c++17 -frounding-math)
[ "${AB_KERNEL:-epick}" = epeck ] && flags+=(-DAB_KERNEL_EPECK)
g++ "${flags[@]}" -I "$work/a" -Dstaircast=staircast_ab_a -DAB_VARIANT=ab_variant_a -DAB_BUILD=ab_build_a -c "$repo/bench/ab/ab_variant.cpp" -o "$work/a.o" &
pid_a=$!
g++ "${flags[@]}" -I "$work/b" -Dstaircast=staircast_ab_b -DAB_VARIANT=ab_variant_b -DAB_BUILD=ab_build_b -c "$repo/bench/ab/ab_variant.cpp" -o "$work/b.o" &
pid_b=$!
wait $pid_a
wait $pid_b
g++ "${flags[@]}" "$repo/bench/ab/ab_main.cpp" "$work/a.o" "$work/b.o" -o "$work/ab_trace" -lgmp -lmpfr -pthread
echo "A = $rev_a, B = $rev_b, median of $passes alternated passes (epick, paper workload${mode:+, build_quadrants(true)}${AB_RAYS:+, rays: $AB_RAYS}${AB_KERNEL:+, kernel: $AB_KERNEL}${AB_METHOD:+, method: $AB_METHOD})"
"$work/ab_trace" "${mode[@]}" "$passes" "${sizes[@]}"
