# Shared by the CLI test scripts (sourced): `cli` the tool under test (the script's first argument), `dir` a
# scratch folder removed on exit, fail MESSAGE to count a failure, finish SUMMARY to end with the status.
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
