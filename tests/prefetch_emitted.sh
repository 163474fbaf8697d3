#!/usr/bin/env bash
# TR1's requests for the partition's records reach the machine code. GCC counts __builtin_prefetch as free
# of side effects, so a function made only of prefetches can be found pure and every call to it deleted
# (internal::prefetch keeps them with an empty volatile asm). Compiles a call of each request function at
# -O2 and looks for a prefetch instruction in it (x86-64 with objdump; skipped elsewhere).
#   prefetch_emitted.sh CXX SOURCE_DIR
set -euo pipefail
cxx=$1 src=$2
case "$(uname -m)" in x86_64) ;; *) echo "skipped: not x86-64"; exit 0 ;; esac
command -v objdump > /dev/null || { echo "skipped: no objdump"; exit 0; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/include/staircast"
for d in kernel partition trace; do cp -r "$src/$d" "$work/include/staircast/"; done
status=0
for call in "prefetch_search(p, a, b)" "prefetch_search(p, a, a + 20)" "prefetch_first_probe_below(p, a)" "prefetch_pieces(p, a)" "prefetch_around(p, a)"; do
  cat > "$work/t.cpp" << CPP
#include <staircast/trace/internal/Partition_prefetch.h>
using namespace staircast::internal;
void request(const staircast::Staircase_partition_2<double>& p, int a, int b) { (void)b; $call; }
CPP
  "$cxx" -std=c++17 -O2 -DNDEBUG -I "$work/include" -c "$work/t.cpp" -o "$work/t.o"
  # Through files, not a pipeline: with pipefail, a reader that stops early (awk's exit, grep -q) fails the
  # pipeline whenever its writer is still writing (SIGPIPE), a failure that depends on the machine's load.
  objdump -d --no-show-raw-insn "$work/t.o" > "$work/t.s"
  awk '/<_Z7request/ {on = 1} on && /^$/ {exit} on' "$work/t.s" > "$work/request.s"
  if grep -q prefetch "$work/request.s"; then
    echo "ok: $call emits a prefetch"
  else
    echo "FAILED: $call compiles to no prefetch instruction"
    status=1
  fi
done
exit $status
