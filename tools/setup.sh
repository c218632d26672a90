#!/usr/bin/env bash
# One-command set-up on a fresh Debian 12 machine (see README.md):
#   bash tools/setup.sh demo   install, build, solve a bundled example (solution + SVG + HTML in out/)
#   bash tools/setup.sh test   install, build, run the whole test suite (the Python module's pytest too)
# Other modes: deps (install only), build (install + build), example (install + build, then
# `cmake --install` into a fresh temporary prefix, check the installed headers, and build and run
# tools/examples/consumer against that prefix, as another project would use the library).
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), JOBS (default nproc),
# EXTRA_PACKAGES (more packages to install, e.g. CI's clang-14).
set -euo pipefail
mode=${1:-test}
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build_dir=${BUILD_DIR:-build}
build_type=${BUILD_TYPE:-Release}
jobs=${JOBS:-$(nproc)}

# libompl-dev: OMPL's Dubins and Reeds-Shepp curves, private to cecbs_free_space (cars' steering).
# libyaml-dev: libyaml's event parser, private to cecbs_formats (reads solutions, checks YAML before yaml-cpp).
# libcairo2-dev draws the frames of `--video`, ffmpeg encodes them (and its ffprobe checks them in the tests).
# The third line is the Python module (tools/python) and its tests; python3-distributed (Dask) is
# the cluster executor cecbs.batch's tests run a batch on (a LocalCluster of two worker processes).
packages=(build-essential cmake git pkg-config libfcl-dev libccd-dev libeigen3-dev libyaml-cpp-dev libyaml-dev libompl-dev catch2
          libnanoflann-dev libcli11-dev libtinyxml2-dev libcairo2-dev ffmpeg
          pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest python3-distributed)
read -r -a extra_packages <<<"${EXTRA_PACKAGES:-}"
packages+=("${extra_packages[@]}")

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" ${CMAKE_ARGS:-}
  cmake --build "$build_dir" -j "$jobs"
}

# Every header under the installed include/ may include only installed cecbs headers, the
# standard library, and the packages cecbsConfig.cmake finds (Eigen, FCL, yaml-cpp, CLI11,
# nanoflann): a private src/ header or another package would break consumers.
check_installed_headers() {
  local inc=$1/include bad=0 file name
  while IFS=$'\t' read -r file name; do
    if [[ $name == \"*\" ]]; then
      name=${name:1:-1}
      [[ -f $inc/$name || -f $(dirname "$file")/$name ]] && continue
    else
      name=${name:1:-1}
      [[ $name =~ ^[a-z_0-9]+$ || $name =~ ^(Eigen|fcl|yaml-cpp|CLI)/ || $name == nanoflann.hpp ]] && continue
    fi
    echo "installed header ${file#"$inc"/} includes $name, which the package does not provide" >&2
    bad=1
  done < <(find "$inc" -name '*.hpp' -exec awk '/^[ \t]*#[ \t]*include/ {
             match($0, /[<"][^>"]*[>"]/); print FILENAME "\t" substr($0, RSTART, RLENGTH) }' {} +)
  [ -f "$inc/cecbs/cecbs.hpp" ] || { echo "cecbs/cecbs.hpp is not installed" >&2; bad=1; }
  return $bad
}

example() {
  example_prefix=$(mktemp -d)
  trap 'rm -rf "$example_prefix"' EXIT
  local consumer_build="$build_dir/examples/consumer"
  cmake --install "$build_dir" --prefix "$example_prefix"
  check_installed_headers "$example_prefix"
  rm -rf "$consumer_build"
  cmake -S tools/examples/consumer -B "$consumer_build" -DCMAKE_BUILD_TYPE="$build_type" \
        -DCMAKE_PREFIX_PATH="$example_prefix"
  cmake --build "$consumer_build" -j "$jobs"
  # It also writes its plan as YAML, SVG and HTML, as the cecbs program would.
  "$consumer_build/cecbs_consumer" "$consumer_build"
  for f in plan.yaml plan.svg plan.html; do [ -s "$consumer_build/$f" ]; done
}

case "$mode" in
  deps) install_deps ;;
  build) install_deps; build ;;
  test)
    install_deps
    build
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
    ;;
  demo)
    install_deps
    build
    mkdir -p out
    "$build_dir/bin/cecbs" solve data/star3.yaml -o out/star3_solution.yaml --svg out/star3.svg --html out/star3.html
    "$build_dir/bin/cecbs" validate data/star3.yaml out/star3_solution.yaml
    ;;
  example)
    install_deps
    build
    example
    ;;
  *) echo "usage: bash tools/setup.sh [demo|test|deps|build|example]" >&2; exit 2 ;;
esac
