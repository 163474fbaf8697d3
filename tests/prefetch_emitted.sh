#!/usr/bin/env bash
# The partition's prefetch requests reach the machine code. GCC counts __builtin_prefetch as free of side
# effects, so a function made only of prefetches can be found pure and every call to it deleted (sessions 4
# and 5 shipped exactly that: the batches' prefetches were never emitted). Compiles a call of each request
# function at -O2 and looks for a prefetch instruction in it (x86-64 with objdump; skipped elsewhere).
#   prefetch_emitted.sh CXX SOURCE_DIR
set -euo pipefail
cxx=$1 src=$2
case "$(uname -m)" in x86_64) ;; *) echo "skipped: not x86-64"; exit 0 ;; esac
command -v objdump > /dev/null || { echo "skipped: no objdump"; exit 0; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/include/staircast"
for d in kernel partition trace validate; do cp -r "$src/$d" "$work/include/staircast/"; done
status=0
for call in "p.prefetch_positions(a, b)" "p.prefetch_positions(a, a + 20)" "p.prefetch_first_probe_below(a)" "p.prefetch_pieces(a)" "p.prefetch_around(a)"; do
  cat > "$work/t.cpp" << CPP
#include <staircast/partition/Staircase_partition_2.h>
void request(const staircast::Staircase_partition_2<double>& p, int a, int b) { (void)b; $call; }
CPP
  "$cxx" -std=c++17 -O2 -DNDEBUG -I "$work/include" -c "$work/t.cpp" -o "$work/t.o"
  if objdump -d --no-show-raw-insn "$work/t.o" | awk '/<_Z7request/ {on = 1} on && /^$/ {exit} on' | grep -q prefetch; then
    echo "ok: $call emits a prefetch"
  else
    echo "FAILED: $call compiles to no prefetch instruction"
    status=1
  fi
done
exit $status
