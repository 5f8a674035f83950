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
# Absolute: cargo runs the benchmark in its own package's directory.
work="$PWD/target/peers"
mkdir -p "$work"
rounds="${ROUNDS:-3}"

if [ ! -x "$work/venv/bin/python" ]; then
    python3 -m venv "$work/venv"
    "$work/venv/bin/pip" install --quiet "pin==4.1.0"
fi
prefix="$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
if [ ! -d /usr/include/eigen3 ]; then
    (apt-get install -y libeigen3-dev || (apt-get update && apt-get install -y libeigen3-dev)) > "$work/apt.log"
fi
if [ ! -x "$work/pinocchio_bench" ] || [ benches/peers/pinocchio_bench.cpp -nt "$work/pinocchio_bench" ]; then
    echo "building the Pinocchio benchmark (about 2 minutes)" >&2
    # The definitions are those of Pinocchio's CMake config (boost::variant of 25 joint
    # types); no PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the algorithms are compiled here
    # with these flags rather than taken from the wheel's library.
    g++ -std=c++17 -O3 -march=native -DNDEBUG \
        -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
        -I"$prefix/include" -I/usr/include/eigen3 \
        benches/peers/pinocchio_bench.cpp -o "$work/pinocchio_bench"
fi

cpu="${KINESTAT_CPU:-}"
if [ -n "$cpu" ]; then
    export RUSTFLAGS="-C target-cpu=$cpu"
    export CARGO_TARGET_DIR="target/peers/$cpu"
fi
cargo bench --quiet -p kinestat-peers --bench peers --no-run
cargo bench --quiet -p kinestat-peers --bench peers -- --export "$work/arms.txt"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "kinestat build: ${cpu:-default}; Pinocchio: g++ $(g++ -dumpversion) -O3 -march=native, Eigen 3.4"
for round in $(seq "$rounds"); do
    "$work/pinocchio_bench" "$work/arms.txt" > "$work/pinocchio.json"
    echo
    echo "round $round"
    cargo bench --quiet -p kinestat-peers --bench peers -- --compare "$work/pinocchio.json"
done
