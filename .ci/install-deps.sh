#!/usr/bin/env bash
# Installs the Debian bookworm packages staircast needs to build, test and report. Idempotent.
set -euo pipefail
packages=(
  build-essential cmake        # compiler and build
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev  # CGAL 5.5 and its exact number types
  nlohmann-json3-dev           # scene files (SAX parser: line numbers and exact literals)
  libcli11-dev                 # command-line arguments
  catch2                       # the test suite
  gnuplot-nox                  # the report's figures (SVG)
  libembree-dev                # Intel Embree 3: a comparison peer in the report
)
# --fuzz: also clang-14 with its libFuzzer runtime (CI's fuzzing step); --docs: doxygen (the doc target).
for option in "$@"; do
  case "$option" in
    --fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
    --docs) packages+=(doxygen) ;;
    *) echo "install-deps.sh: unknown option $option" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
