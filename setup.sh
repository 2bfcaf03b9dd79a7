#!/usr/bin/env bash
# trussmorph set-up: installs what is missing (Debian packages), builds, and runs.
#   ./setup.sh main   — Release build, then the main job: the default sweep into results/ (runs.csv,
#                       plots), Table I beside the paper, makespan by robots, and a 3D replay page
#                       results/replay-G1-G3.html (its path printed)
#   ./setup.sh test   — Release and sanitizer (clang) builds, the whole test suite on both (the
#                       sanitizer suite also runs each libFuzzer target for 5 s, docs/reliability.md),
#                       the quick bench
#                       and its scaling plot
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake git
          libeigen3-dev libboost-program-options-dev libboost-dev
          libspdlog-dev nlohmann-json3-dev catch2
          python3 python3-matplotlib python3-pandas
          chromium libjs-three
          slurm-wlm munge
          clang-14 libclang-rt-14-dev)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup: installing ${missing[*]}" >&2
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
  fi
}

# A 3D replay page of SOURCE -> TARGET with 4 robots (the default policy) in DIR; prints its path.
replay() {
  local t=./build/release/experiments/trussmorph name="$1-$2"
  mkdir -p "$3"
  "$t" plan "$1" "$2" -o "$3/plan-$name.json" >&2 || return
  "$t" simulate "$3/plan-$name.json" --robots 4 --trace "$3/trace-$name-K4.csv" >&2 || return
  "$t" view "$3/plan-$name.json" --trace "$3/trace-$name-K4.csv" -o "$3/replay-$name.html"
}

build() {
  cmake --preset "$1" >&2
  cmake --build --preset "$1" >&2
}

case "${1:-}" in
  main)
    install_missing
    build release
    status=0
    ./build/release/experiments/trussmorph demo --out results || status=$?
    replay G1 G3 results || status=$?
    /usr/bin/python3 experiments/plot.py results/runs.csv --out results/plots >&2
    exit "$status"
    ;;
  test)
    install_missing
    build release
    ctest --preset release
    build sanitize
    ctest --preset sanitize
    ./build/release/bench/trussmorph-bench --quick --out build/release/bench-quick
    /usr/bin/python3 bench/plot_scaling.py build/release/bench-quick/planner.csv \
      -o build/release/bench-quick/planner-scaling.png
    ;;
  *)
    echo "usage: $0 main|test" >&2
    exit 64
    ;;
esac
