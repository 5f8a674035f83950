#!/usr/bin/env python3
"""Compile time of kinestat and of a downstream crate of 20 arms (benches/README.md).

    python3 benches/compile_time.py [ROUNDS]

Writes a crate under target/compile-time/downstream that declares 20 robots of 3 to 7
revolute and prismatic joints and, per arm, builds its DH chain, its Jacobian, two metrics,
`J#`, products, metric norms and forward kinematics (413 lines); then, ROUNDS times (7 by
default), touches and checks kinestat (`cargo check -p kinestat`) and the downstream crate,
without incremental compilation, and prints the medians and ranges. Not part of `cargo test`.
"""
import os
import random
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "target", "compile-time", "downstream")


def write_crate():
    os.makedirs(os.path.join(WORK, "src"), exist_ok=True)
    with open(os.path.join(WORK, "Cargo.toml"), "w") as f:
        f.write('[package]\nname = "downstream"\nversion = "0.0.0"\nedition = "2021"\n\n'
                '[dependencies]\nkinestat = { path = "%s" }\n\n[workspace]\n' % ROOT)
    random.seed(7)
    out = ["use kinestat::chain::{Convention, DhRow, SerialChain};",
           "use kinestat::dimension::{Angle, Length, Mass, MomentOfInertia, Quantity};",
           "use kinestat::joint::{Prismatic, Revolute};",
           "use kinestat::robot::{Base, JointPositions, JointRates, Joints};",
           "use kinestat::screw::{Twist, TwistShape};",
           "use kinestat::Metric;",
           "",
           "fn l(v: f64) -> Quantity<Length> { Quantity::from_si(v) }",
           "fn a(v: f64) -> Quantity<Angle> { Quantity::from_si(v) }"]
    for i in range(20):
        n = random.randint(3, 7)
        joints = [random.choice("RRRP") for _ in range(n)]
        name = "Arm%d" % i
        out.append("kinestat::robot!(%s: (%s));" % (
            name, ", ".join("Revolute" if j == "R" else "Prismatic" for j in joints)))
        rows = ", ".join(
            ("DhRow::revolute(l(%.2f), l(%.2f), a(0.0), a(%.2f))" if j == "R"
             else "DhRow::prismatic(l(0.0), l(%.2f), a(%.2f), a(%.2f))")
            % (random.random(), random.random(), random.choice([0.0, 1.5708, -1.5708]))
            for j in joints)
        q = ", ".join("%.2f" % random.random() for _ in joints)
        diagonal = ", ".join("%.1f" % (1 + k) for k in range(n))
        out.append(f"""
fn arm{i}() -> Result<(), Box<dyn std::error::Error>> {{
    let chain = SerialChain::<{name}>::new(Convention::Standard, [{rows}])?;
    let q = JointPositions::<{name}>::from_si_array([{q}]);
    let j = chain.jacobian::<0>(&q)?;
    let mv = Metric::<Mass, TwistShape<Base<{name}>>>::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1])?;
    let mq = Metric::<MomentOfInertia, Joints<{name}>>::from_diagonal_si([{diagonal}])?;
    let v = Twist::<Base<{name}>>::from_si_array([0.1, 0.0, 0.2, 0.0, 0.3, 0.0]);
    let q_dot: JointRates<{name}> = j.weighted_inverse(&mv, &mq)? * v;
    let _error = mv.norm_squared(&(j * q_dot - v));
    let _kinetic = mq.norm_squared(&q_dot);
    let _pose = chain.forward_kinematics(&q);
    Ok(())
}}""")
    out.append("fn main() {\n" + "".join("    arm%d().unwrap();\n" % i for i in range(20)) + "}")
    with open(os.path.join(WORK, "src", "main.rs"), "w") as f:
        f.write("\n".join(out) + "\n")


def timed_check(directory, touch, package=None):
    os.utime(touch)
    command = ["cargo", "check", "-q"] + (["-p", package] if package else [])
    start = time.perf_counter()
    subprocess.run(command, cwd=directory, check=True,
                   env=dict(os.environ, CARGO_INCREMENTAL="0"))
    return time.perf_counter() - start


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    write_crate()
    subprocess.run(["cargo", "check", "-q"], cwd=WORK, check=True)  # build the dependencies once
    lib, downstream = [], []
    for _ in range(rounds):
        lib.append(timed_check(ROOT, os.path.join(ROOT, "src", "lib.rs"), "kinestat"))
        downstream.append(timed_check(WORK, os.path.join(WORK, "src", "main.rs")))
    for name, times in (("cargo check -p kinestat", lib), ("downstream check, 20 arms", downstream)):
        print("%-28s median %.2f s (%.2f–%.2f)" % (name, statistics.median(times), min(times), max(times)))


main()
