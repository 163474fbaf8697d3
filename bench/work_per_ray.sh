#!/usr/bin/env bash
# TR1's work per ray on the paper workload, counted by callgrind (bench/work_per_ray.cpp): instructions and
# simulated data-cache misses (48 KiB first level, 1 MiB second: callgrind simulates two levels, and this
# machine's VM reports a 508 MiB third) per ray, with the growth of instructions from one n to the next
# against sqrt(n)'s and the least-squares exponent over all n. Counts, not times: they do not drift with the
# machine's load. (No branch column: callgrind's predictor has no global history, so its mispredictions
# do not follow the machine's.)
#   bench/work_per_ray.sh BUILD_DIR VARIANT N...     (VARIANT: default or walk, see work_per_ray.cpp)
#   bench/work_per_ray.sh build-rel default 100 1000 10000 100000 1000000
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 BUILD_DIR default|walk N..." >&2
  exit 2
fi
build=$1 variant=$2
shift 2
binary="$build/bench/work_per_ray"
[ -x "$binary" ] || { echo "$0: $binary is not built (cmake -DSTAIRCAST_BUILD_BENCHMARKS=ON)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "$0: valgrind is not installed" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for n in "$@"; do
  valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no --cache-sim=yes --D1=49152,12,64 --LL=1048576,8,64 \
    --callgrind-out-file="$out/cg.$n" "$binary" "$n" "$variant" >"$out/stdout.$n" 2>"$out/stderr.$n" ||
    { cat "$out/stderr.$n" >&2; exit 1; }
  # The program's line, then callgrind's event names and totals.
  { cat "$out/stdout.$n"; grep -E '^(events|totals):' "$out/cg.$n"; } >"$out/row.$n"
done
for n in "$@"; do cat "$out/row.$n"; done | awk -v variant="$variant" '
  /^n / { n = $2; rays = $4; regions = $6; next }
  /^events:/ { for (i = 2; i <= NF; ++i) col[$i] = i; next }
  /^totals:/ {
    k = ++rows
    N[k] = n; R[k] = regions
    ir[k] = $(col["Ir"]) / rays
    d1[k] = ($(col["D1mr"]) + $(col["D1mw"])) / rays
    ll[k] = ($(col["DLmr"]) + $(col["DLmw"])) / rays
  }
  END {
    printf "paper rays (45 x 45, x+y-), epick, %s, per ray (one pass, caches warmed by another)\n", variant
    printf "%9s %8s %10s %9s %9s %9s %8s %8s\n", "n", "regions", "instr", "instr/reg", "D1 miss", "L2 miss", "g instr", "g sqrt"
    for (k = 1; k <= rows; ++k) {
      g = k > 1 ? sprintf("%8.2f %8.2f", ir[k] / ir[k-1], sqrt(N[k] / N[k-1])) : sprintf("%8s %8s", "", "")
      printf "%9d %8.1f %10.0f %9.0f %9.1f %9.1f %s\n", N[k], R[k], ir[k], ir[k] / R[k], d1[k], ll[k], g
      x = log(N[k]); sx += x; sxx += x * x; si += log(ir[k]); sxi += x * log(ir[k]); sr += log(R[k]); sxr += x * log(R[k])
    }
    if (rows > 1) {
      d = rows * sxx - sx * sx
      printf "least squares over n: instructions n^%.3f, regions n^%.3f\n", (rows * sxi - sx * si) / d, (rows * sxr - sx * sr) / d
    }
  }'
