#!/usr/bin/env bash
# The side-by-side comparison with Pinocchio (C++) of benches/README.md, in one session:
# installs Pinocchio from PyPI (`pin`, which ships its headers) into a virtual environment and
# Debian's Eigen 3.4, builds benches/peers/pinocchio_bench.cpp (-O3 -march=native), and
# alternates ROUNDS rounds of Pinocchio and kinestat (`cargo bench -p kinestat-peers --bench peers`) on the same
# arms, checking the results agree each round. Not part of `cargo test` or `.ci/run`.
#
#   benches/peers/run.sh                  # kinestat in the default build
#   KINESTAT_CPU=native benches/peers/run.sh   # kinestat with -C target-cpu=native
#   KINESTAT_CPU=x86-64-v3 benches/peers/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
# Absolute paths (cargo runs the benchmark in its own package's directory).
. benches/peers/pinocchio_env.sh
rounds="${ROUNDS:-3}"
build_pinocchio benches/peers/pinocchio_bench.cpp "$work/pinocchio_bench"

cpu="${KINESTAT_CPU:-}"
if [ -n "$cpu" ]; then
    export RUSTFLAGS="-C target-cpu=$cpu"
    export CARGO_TARGET_DIR="target/peers/$cpu"
fi
cargo bench --quiet -p kinestat-peers --bench peers --no-run
cargo bench --quiet -p kinestat-peers --bench peers -- --export "$work/arms.txt"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "kinestat build: ${cpu:-default}; Pinocchio: g++ $(g++ -dumpversion) -O3 -march=native, Eigen 3.4"
rm -f "$work"/pinocchio_*.json "$work"/kinestat_*.json
for round in $(seq "$rounds"); do
    # Alternated: Pinocchio first in odd rounds, kinestat first in even ones (kinestat's side
    # needs Pinocchio's results of a round to check its own, so an even round checks against
    # the previous round's Pinocchio run and then times Pinocchio again).
    if [ $((round % 2)) -eq 1 ] || [ ! -f "$work/pinocchio.json" ]; then
        "$work/pinocchio_bench" "$work/arms.txt" > "$work/pinocchio.json"
        cp "$work/pinocchio.json" "$work/pinocchio_$round.json"
        echo; echo "round $round"
        cargo bench --quiet -p kinestat-peers --bench peers -- --compare "$work/pinocchio.json" --times "$work/kinestat_$round.json"
    else
        echo; echo "round $round"
        cargo bench --quiet -p kinestat-peers --bench peers -- --compare "$work/pinocchio.json" --times "$work/kinestat_$round.json"
        "$work/pinocchio_bench" "$work/arms.txt" > "$work/pinocchio.json"
        cp "$work/pinocchio.json" "$work/pinocchio_$round.json"
    fi
done
echo
cargo bench --quiet -p kinestat-peers --bench peers -- --summarise "$work"
