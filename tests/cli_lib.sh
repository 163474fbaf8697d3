# Shared by the CLI test scripts (sourced): `cli` the tool under test (the script's first argument), `dir` a
# scratch folder removed on exit, fail MESSAGE to count a failure, finish SUMMARY to end with the status,
# expect NAME PREFIX -- COMMAND... for a command that must reject bad input.
set -u
cli=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL $1"; failures=$((failures+1)); }
finish() {
  if [ "$failures" -ne 0 ]; then echo "$failures failures"; exit 1; fi
  echo "$1"
}

# expect NAME EXPECTED_PREFIX -- command...: exit status 2, exactly one line on stderr containing the prefix,
# nothing on stdout, no output file (out.csv*) left in $dir.
expect() {
  local name=$1 prefix=$2
  shift 3
  rm -f "$dir/out.csv"
  "$@" > "$dir/stdout" 2> "$dir/stderr"
  local rc=$? lines
  lines=$(wc -l < "$dir/stderr")
  if [ "$rc" -ne 2 ]; then fail "$name: exit status $rc, expected 2"; return; fi
  if [ "$lines" -ne 1 ]; then fail "$name: $lines error lines"; cat "$dir/stderr"; return; fi
  if ! grep -q -F -- "$prefix" "$dir/stderr"; then fail "$name: error '$(cat "$dir/stderr")' lacks '$prefix'"; return; fi
  if [ -s "$dir/stdout" ]; then fail "$name: partial output on stdout"; return; fi
  if ls "$dir"/out.csv* > /dev/null 2>&1; then fail "$name: output file left behind"; return; fi
  echo "ok   $name: $(cat "$dir/stderr")"
}
