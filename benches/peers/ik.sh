#!/usr/bin/env bash
# Inverse kinematics on TRAC-IK's protocol, side by side (benches/README.md): kinestat, the `k`
# crate's JacobianIkSolver and Pinocchio's CLIK in C++, on the Panda, UR5 and iiwa 14 URDFs of
# tests/data and the PUMA 560, in alternated rounds of one run. Installs Pinocchio from PyPI
# (`pin`, which ships its headers) and Debian's Eigen 3.4 as run.sh does, builds
# benches/peers/pinocchio_ik.cpp (-O3 -march=native), and runs `cargo bench --bench ik`, which
# calls the Pinocchio program between its own rounds. Not part of `cargo test` or `.ci/run`.
#
#   benches/peers/ik.sh                       # 10 000 targets per arm, 3 rounds
#   TARGETS=2000 ROUNDS=5 benches/peers/ik.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
work="$PWD/target/peers"
mkdir -p "$work"
if [ ! -x "$work/venv/bin/python" ]; then
    python3 -m venv "$work/venv"
    "$work/venv/bin/pip" install --quiet "pin==4.1.0"
fi
prefix="$("$work/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
if [ ! -d /usr/include/eigen3 ]; then
    (apt-get install -y libeigen3-dev || (apt-get update && apt-get install -y libeigen3-dev)) > "$work/apt.log"
fi
if [ ! -x "$work/pinocchio_ik" ] || [ benches/peers/pinocchio_ik.cpp -nt "$work/pinocchio_ik" ]; then
    echo "building the Pinocchio CLIK (about 2 minutes)" >&2
    g++ -std=c++17 -O3 -march=native -DNDEBUG \
        -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
        -I"$prefix/include" -I/usr/include/eigen3 \
        benches/peers/pinocchio_ik.cpp -o "$work/pinocchio_ik"
fi
cargo bench --quiet -p kinestat-peers --bench ik --no-run
cargo bench --quiet -p kinestat-peers --bench ik -- \
    --targets "${TARGETS:-10000}" --rounds "${ROUNDS:-3}" --pinocchio "$work/pinocchio_ik"
