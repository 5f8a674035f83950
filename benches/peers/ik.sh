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
. benches/peers/pinocchio_env.sh
build_pinocchio benches/peers/pinocchio_ik.cpp "$work/pinocchio_ik"
cargo bench --quiet -p kinestat-peers --bench ik --no-run
cargo bench --quiet -p kinestat-peers --bench ik -- \
    --targets "${TARGETS:-10000}" --rounds "${ROUNDS:-3}" --pinocchio "$work/pinocchio_ik"
