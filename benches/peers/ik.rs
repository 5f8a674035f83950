//! Inverse kinematics on TRAC-IK's protocol, side by side (`benches/peers/ik.sh`): kinestat's
//! `ik::solve`, the `k` crate's `JacobianIkSolver`, and Pinocchio's CLIK in C++
//! (`pinocchio_ik.cpp`, as Pinocchio's documentation writes it).
//!
//! For each arm — the Panda, UR5 and iiwa 14 URDFs of `tests/data` and the PUMA 560 of the
//! catalogue — `N` configurations uniform within the joint limits (revolute joints without
//! limits in ±π) are drawn from a fixed generator, and their tool poses, by `k`'s forward
//! kinematics (another parser and another composition than kinestat's), are the targets. Each
//! solver starts from the middle of the ranges and has 5 ms; success is a position within
//! 1e-5 m and an orientation within 1e-5 rad of the target, both checked again by `k`'s forward
//! kinematics, and within the limits.
//!
//! - `cargo bench -p kinestat-peers --bench ik -- --export FILE` writes the arms (joint frames
//!   at zero, axes, tool, limits) and the targets for `pinocchio_ik.cpp`;
//! - `cargo bench -p kinestat-peers --bench ik -- [--targets N] [--rounds K] [--compare FILE]`
//!   runs kinestat and `k` in alternated rounds, reads what Pinocchio wrote (its joint
//!   positions and times per target) and checks its answers the same way, and prints the
//!   table: success, mean, median and worst time per solve (failures included), the best
//!   round's mean beside the median round's, iterations, and limit violations (`--without-k`
//!   leaves `k` out).
//!
//! Without flags (as `cargo test --all-targets` runs it) it solves 20 targets per arm with
//! kinestat and checks them.

use k::nalgebra as kna;
use kinestat::catalogue::{self, Panda, Puma560, Ur5};
use kinestat::dynamics::Kinematics;
use kinestat::ik::{IkOptions, Target};
use kinestat::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use kinestat::robot::{JointPositions, Robot, Tool};
use kinestat::urdf::UrdfChain;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

#[path = "k_chain.rs"]
mod k_chain;

kinestat::robot!(Iiwa14: kinestat::joint::R7);

const BUDGET: Duration = Duration::from_millis(5);
const TOLERANCE: f64 = 1e-5;

/// The test's own generator (not any solver's).
struct Lcg(u64);
impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Joint frames at zero in the base with their axes, and the tool in the last joint frame.
type Placements = (Vec<(Isometry3<f64>, Vector3<f64>)>, Isometry3<f64>);

/// The four arms.
struct Arms {
    panda: Arm<Panda, UrdfChain<Panda>>,
    ur5: Arm<Ur5, UrdfChain<Ur5>>,
    iiwa: Arm<Iiwa14, UrdfChain<Iiwa14>>,
    iiwa_datasheet: Arm<Iiwa14, UrdfChain<Iiwa14>>,
    puma: Arm<Puma560, kinestat::chain::SerialChain<Puma560>>,
}

/// One arm: kinestat's chain, `k`'s, the limits and the targets.
struct Arm<R: Robot, K> {
    name: &'static str,
    chain: K,
    k: k::SerialChain<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    middle: Vec<f64>,
    targets: Vec<Isometry3<f64>>,
    /// Joint frames at zero in the base, axes in them, and the tool in the last joint frame.
    frames: Vec<(Isometry3<f64>, Vector3<f64>)>,
    tool: Isometry3<f64>,
    robot: std::marker::PhantomData<R>,
}

fn to_k(x: &Isometry3<f64>) -> kna::Isometry3<f64> {
    let t = x.translation.vector;
    let q = x.rotation.coords;
    kna::Isometry3::from_parts(
        kna::Translation3::new(t.x, t.y, t.z),
        kna::UnitQuaternion::new_unchecked(kna::Quaternion::new(q.w, q.x, q.y, q.z)),
    )
}

fn from_k(x: &kna::Isometry3<f64>) -> Isometry3<f64> {
    let t = x.translation.vector;
    let q = x.rotation.coords;
    Isometry3::from_parts(
        Translation3::new(t.x, t.y, t.z),
        UnitQuaternion::new_unchecked(kinestat::nalgebra::Quaternion::new(q.w, q.x, q.y, q.z)),
    )
}

/// `k`'s forward kinematics of the tool: the independent check.
fn k_pose(k: &k::SerialChain<f64>, q: &[f64]) -> Isometry3<f64> {
    k.set_joint_positions_unchecked(q);
    k.update_transforms();
    from_k(&k.end_transform())
}

fn errors(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

impl<R: Robot, K: Kinematics<R>> Arm<R, K> {
    fn new(
        name: &'static str,
        chain: K,
        k: k::SerialChain<f64>,
        limits: &kinestat::limits::JointLimits<R>,
        (frames, tool): Placements,
        count: usize,
        kinestat_pose: impl Fn(&K, &JointPositions<R>) -> Isometry3<f64>,
    ) -> Self {
        let clip = |v: &[f64], bound: f64| -> Vec<f64> {
            v.iter()
                .map(|x| x.clamp(-bound.abs(), bound.abs()))
                .collect()
        };
        let lower = clip(limits.lower().as_si_slice(), std::f64::consts::PI);
        let upper = clip(limits.upper().as_si_slice(), std::f64::consts::PI);
        // `k` clamps to the same limits (its URDF reader's, or the DH chain's).
        for (joint, (l, u)) in k.iter_joints().zip(
            limits
                .lower()
                .as_si_slice()
                .iter()
                .zip(limits.upper().as_si_slice()),
        ) {
            if let Some(range) = &joint.limits {
                assert!(
                    (range.min - l).abs() < 1e-12 && (range.max - u).abs() < 1e-12,
                    "{name}: k's limits differ"
                );
            }
        }
        let mut random = Lcg(0x1995 + count as u64 + name.len() as u64);
        let targets: Vec<_> = (0..count)
            .map(|_| {
                let q: Vec<f64> = lower
                    .iter()
                    .zip(&upper)
                    .map(|(l, u)| l + (u - l) * random.unit())
                    .collect();
                let target = k_pose(&k, &q);
                // The two models agree before anything is timed.
                let mine = kinestat_pose(&chain, &JointPositions::from_si_fn(|i| q[i]));
                let (dp, da) = errors(&mine, &target);
                assert!(
                    dp < 1e-9 && da < 1e-9,
                    "{name}: kinestat and k differ by {dp} m, {da} rad"
                );
                target
            })
            .collect();
        Arm {
            name,
            chain,
            k,
            lower: limits.lower().as_si_slice().to_vec(),
            upper: limits.upper().as_si_slice().to_vec(),
            middle: limits.middle().as_si_slice().to_vec(),
            targets,
            frames,
            tool,
            robot: std::marker::PhantomData,
        }
    }

    /// The seed of every solver: the middle of the ranges, as kinestat's limits give it.
    fn middle(&self) -> Vec<f64> {
        self.middle.clone()
    }

    /// Whether joint positions reach a target (checked by `k`) within the limits.
    fn check(&self, q: &[f64], target: &Isometry3<f64>) -> (bool, bool) {
        let (dp, da) = errors(&k_pose(&self.k, q), target);
        let within = q
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .all(|(x, (l, u))| l <= x && x <= u);
        (dp <= TOLERANCE && da <= TOLERANCE && within, !within)
    }

    /// kinestat's solver with its defaults: the 5 ms budget, or (`timed` false: a debug build in
    /// `cargo test`) 400 attempts.
    fn kinestat(&self, timed: bool) -> Run {
        let seed = JointPositions::<R>::from_si_fn(|i| self.middle[i]);
        let options = match timed {
            true => IkOptions::<R>::default().budget(Some(BUDGET)),
            false => IkOptions::<R>::default().budget(None).attempts(400),
        };
        let mut run = Run::new("kinestat");
        for target in &self.targets {
            let start = Instant::now();
            let result = kinestat::ik::solve(
                &self.chain,
                &Target::<Tool<R>>::pose(target),
                &seed,
                &options,
            );
            let time = start.elapsed();
            match result {
                Ok(s) => {
                    let (ok, violated) = self.check(s.joints.as_si_slice(), target);
                    run.add(time, ok, violated, Some(s.iterations));
                }
                Err(_) => run.add(time, false, false, None),
            }
        }
        run
    }

    /// `k`'s solver with its own step (`jacobian_multiplier` 0.5, its default) and 100 tries,
    /// restarted from random positions within the limits until the budget is spent, as a user
    /// would wrap it for TRAC-IK's protocol.
    fn k(&self) -> Run {
        let solver = k::JacobianIkSolver::new(TOLERANCE, TOLERANCE, 0.5, 100);
        let mut run = Run::new("k 0.32 JacobianIkSolver");
        let mut random = Lcg(42);
        let middle = self.middle();
        for target in &self.targets {
            let goal = to_k(target);
            let start = Instant::now();
            let mut seed = middle.clone();
            let mut answer = None;
            while start.elapsed() < BUDGET {
                self.k.set_joint_positions_clamped(&seed);
                self.k.update_transforms();
                if k::InverseKinematicsSolver::solve(&solver, &self.k, &goal).is_ok() {
                    answer = Some(self.k.joint_positions());
                    break;
                }
                for (s, (l, u)) in seed.iter_mut().zip(self.lower.iter().zip(&self.upper)) {
                    let (l, u) = (l.max(-std::f64::consts::PI), u.min(std::f64::consts::PI));
                    *s = l + (u - l) * random.unit();
                }
            }
            let time = start.elapsed();
            match answer {
                Some(q) => {
                    let (ok, violated) = self.check(&q, target);
                    run.add(time, ok, violated, None);
                }
                None => run.add(time, false, false, None),
            }
        }
        run
    }

    fn export(&self, out: &mut String) {
        let iso = |x: &Isometry3<f64>| {
            let r = x.rotation.to_rotation_matrix();
            let t = x.translation.vector;
            let m = r.matrix();
            format!(
                "{:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                m[(0, 0)],
                m[(0, 1)],
                m[(0, 2)],
                m[(1, 0)],
                m[(1, 1)],
                m[(1, 2)],
                m[(2, 0)],
                m[(2, 1)],
                m[(2, 2)],
                t.x,
                t.y,
                t.z
            )
        };
        let _ = writeln!(
            out,
            "arm {} {} {}",
            self.name,
            self.frames.len(),
            self.targets.len()
        );
        for (k, (frame, axis)) in self.frames.iter().enumerate() {
            let _ = writeln!(
                out,
                "joint {} {:e} {:e} {:e} {:e} {:e}",
                iso(frame),
                axis.x,
                axis.y,
                axis.z,
                self.lower[k],
                self.upper[k]
            );
        }
        let _ = writeln!(out, "tool {}", iso(&self.tool));
        let _ = writeln!(out, "seed {}", join(&self.middle()));
        for t in &self.targets {
            let _ = writeln!(out, "target {}", iso(t));
        }
    }

    /// Pinocchio's answers, one line per target: `ok|fail time_ns iterations q…`.
    fn pinocchio(&self, lines: &[&str]) -> Run {
        let mut run = Run::new("Pinocchio 4.1 CLIK (C++)");
        for (line, target) in lines.iter().zip(&self.targets) {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let time = Duration::from_nanos(fields[1].parse::<f64>().unwrap() as u64);
            let iterations: u32 = fields[2].parse().unwrap();
            let q: Vec<f64> = fields[3..].iter().map(|x| x.parse().unwrap()).collect();
            if fields[0] == "ok" {
                let (ok, violated) = self.check(&q, target);
                run.add(time, ok, violated, Some(iterations));
            } else {
                run.add(time, false, false, Some(iterations));
            }
        }
        run
    }
}

fn join(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:e}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// One solver's results on one arm.
struct Run {
    solver: &'static str,
    times: Vec<f64>,
    solved: usize,
    violations: usize,
    iterations: Vec<u32>,
}

impl Run {
    fn new(solver: &'static str) -> Self {
        Run {
            solver,
            times: Vec::new(),
            solved: 0,
            violations: 0,
            iterations: Vec::new(),
        }
    }
    fn add(&mut self, time: Duration, ok: bool, violated: bool, iterations: Option<u32>) {
        self.times.push(time.as_secs_f64() * 1e6);
        self.solved += usize::from(ok);
        self.violations += usize::from(violated);
        if let (true, Some(i)) = (ok, iterations) {
            self.iterations.push(i);
        }
    }
    fn mean(&self) -> f64 {
        self.times.iter().sum::<f64>() / self.times.len().max(1) as f64
    }
    /// The row of the best round, with the means of all rounds, the fewest targets solved in
    /// a round and the limit violations of all rounds.
    fn row(&self, rounds: &[f64], lowest: usize, violations: usize) -> String {
        let mut sorted = self.times.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN);
        let worst = sorted.last().copied().unwrap_or(f64::NAN);
        let mut means = rounds.to_vec();
        means.sort_by(f64::total_cmp);
        let iterations = if self.iterations.is_empty() {
            "—".to_string()
        } else {
            format!(
                "{:.1}",
                self.iterations.iter().map(|&i| f64::from(i)).sum::<f64>()
                    / self.iterations.len() as f64
            )
        };
        format!(
            "| {} | {:.2} % (lowest round {:.2} %) | {:.1} µs (median round {:.1}) | {:.1} µs | {:.0} µs | {} | {} |",
            self.solver,
            100.0 * self.solved as f64 / self.times.len().max(1) as f64,
            100.0 * lowest as f64 / self.times.len().max(1) as f64,
            means.first().copied().unwrap_or(f64::NAN),
            means.get(means.len() / 2).copied().unwrap_or(f64::NAN),
            median,
            worst,
            iterations,
            violations
        )
    }
}

fn arms(count: usize) -> Arms {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/");
    fn urdf<R: Robot>(
        name: &'static str,
        text: &str,
        base: &str,
        tip: &str,
        count: usize,
    ) -> Arm<R, UrdfChain<R>> {
        let chain = UrdfChain::<R>::from_urdf_str(text, base, tip).unwrap();
        // k reads the same text from a file of its own.
        let path =
            std::env::temp_dir().join(format!("kinestat-ik-{name}-{}.urdf", std::process::id()));
        std::fs::write(&path, text).unwrap();
        let tree = k::Chain::<f64>::from_urdf_file(&path).unwrap();
        let _ = std::fs::remove_file(&path);
        let k = k::SerialChain::from_end(tree.find_link(tip).unwrap());
        let frames = chain.arm().joint_frames();
        let last = frames.last().unwrap().0;
        let tool = last.inverse() * chain.arm().tip_at_zero();
        let limits = *chain.limits();
        Arm::new(name, chain, k, &limits, (frames, tool), count, |c, q| {
            c.tool_pose(q).unwrap()
        })
    }
    let read = |file: &str| std::fs::read_to_string(format!("{data}{file}")).unwrap();
    let panda = urdf::<Panda>(
        "panda",
        &read("panda.urdf"),
        "panda_link0",
        "panda_link8",
        count,
    );
    let ur5 = urdf::<Ur5>("ur5", &read("ur5.urdf"), "base_link", "tool0", count);
    // tests/data/iiwa14.urdf gives every joint ±6.28 rad; KUKA's data sheet for the LBR iiwa 14
    // R820 (the arm of TRAC-IK's table) gives ±170°, ±120°, ±170°, ±120°, ±170°, ±120°, ±175°.
    let mut datasheet = read("iiwa14.urdf");
    for degrees in [170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0] {
        let limit = f64::to_radians(degrees);
        datasheet = datasheet.replacen(
            r#"lower="-6.28" upper="6.28""#,
            &format!(r#"lower="{}" upper="{limit}""#, -limit),
            1,
        );
    }
    let iiwa_datasheet = urdf::<Iiwa14>(
        "iiwa14-datasheet-limits",
        &datasheet,
        "base_link",
        "flange",
        count,
    );
    let iiwa = urdf::<Iiwa14>("iiwa14", &read("iiwa14.urdf"), "base_link", "flange", count);
    let puma = catalogue::puma560();
    let k = k_chain::k_chain(&puma);
    // Standard DH: joint k turns about z of frame k − 1.
    let zero = JointPositions::<Puma560>::zeros();
    let frames = (0..6)
        .map(|k| (puma.link_pose(k, &zero).unwrap(), Vector3::z()))
        .collect::<Vec<_>>();
    let tool = frames[5].0.inverse() * puma.tool_pose(&zero).unwrap();
    let limits = *puma.limits();
    let puma = Arm::new(
        "puma560",
        puma,
        k,
        &limits,
        (frames, tool),
        count,
        |c, q| c.tool_pose(q).unwrap(),
    );
    Arms {
        panda,
        ur5,
        iiwa,
        iiwa_datasheet,
        puma,
    }
}

/// One solver's rounds on one arm: the best round (by mean) is printed, with the median
/// round's mean beside it.
fn report(runs: Vec<Run>) -> Option<String> {
    let means: Vec<f64> = runs.iter().map(Run::mean).collect();
    let lowest = runs.iter().map(|r| r.solved).min()?;
    let violations: usize = runs.iter().map(|r| r.violations).sum();
    let best = runs
        .into_iter()
        .min_by(|a, b| a.mean().total_cmp(&b.mean()))?;
    Some(best.row(&means, lowest, violations))
}

/// Pinocchio's output split by arm: `arm NAME` then a line per target.
fn pinocchio_blocks(text: &str) -> std::collections::HashMap<String, Vec<String>> {
    let mut blocks = std::collections::HashMap::new();
    let mut current: Option<String> = None;
    for line in text.lines() {
        if let Some(name) = line.strip_prefix("arm ") {
            current = Some(name.to_string());
            blocks.insert(name.to_string(), Vec::new());
        } else if let Some(name) = &current {
            if let Some(block) = blocks.get_mut(name) {
                block.push(line.to_string());
            }
        }
    }
    blocks
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let benchmark = args.iter().any(|a| a == "--bench");
    let count: usize = flag("--targets")
        .map(|n| n.parse().unwrap())
        .unwrap_or(if benchmark { 10_000 } else { 20 });
    let Arms {
        panda,
        ur5,
        iiwa,
        iiwa_datasheet,
        puma,
    } = arms(count);
    let export = |path: &str| {
        let mut out = String::new();
        panda.export(&mut out);
        ur5.export(&mut out);
        iiwa.export(&mut out);
        iiwa_datasheet.export(&mut out);
        puma.export(&mut out);
        std::fs::write(path, out).unwrap();
    };
    if let Some(path) = flag("--export") {
        export(&path);
        return;
    }
    if !benchmark {
        // As a test: kinestat solves every target, checked by k.
        for run in [
            panda.kinestat(false),
            ur5.kinestat(false),
            iiwa.kinestat(false),
            iiwa_datasheet.kinestat(false),
            puma.kinestat(false),
        ] {
            assert_eq!(run.solved, count, "{}", run.solver);
            assert_eq!(run.violations, 0);
        }
        return;
    }
    let rounds: usize = flag("--rounds").map(|n| n.parse().unwrap()).unwrap_or(3);
    // Pinocchio's CLIK, a separate program given the exported arms and targets, runs in the
    // same rounds, between kinestat's and k's.
    let pinocchio = flag("--pinocchio");
    // `--without-k`: kinestat (and Pinocchio if given) alone, for quick reruns.
    let with_k = !args.iter().any(|a| a == "--without-k");
    let arms_file =
        std::env::temp_dir().join(format!("kinestat-ik-arms-{}.txt", std::process::id()));
    if pinocchio.is_some() {
        export(arms_file.to_str().unwrap());
    }
    println!(
        "TRAC-IK's protocol: {count} random reachable targets per arm (k's forward kinematics of configurations uniform within the limits, revolute joints within ±π), seed mid-range, 5 ms, success = 1e-5 m and 1e-5 rad checked by k's forward kinematics and within the limits; {rounds} alternated rounds (kinestat, k, Pinocchio), the best round's mean first"
    );
    println!(
        "machine: {} cores, {}; load {}",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        std::fs::read_to_string("/proc/cpuinfo")
            .unwrap_or_default()
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split(':').nth(1))
            .unwrap_or("")
            .trim(),
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
    let names = [
        panda.name,
        ur5.name,
        iiwa.name,
        iiwa_datasheet.name,
        puma.name,
    ];
    let mut results: Vec<[Vec<Run>; 3]> = (0..5)
        .map(|_| [Vec::new(), Vec::new(), Vec::new()])
        .collect();
    for _ in 0..rounds {
        results[0][0].push(panda.kinestat(true));
        results[1][0].push(ur5.kinestat(true));
        results[2][0].push(iiwa.kinestat(true));
        results[3][0].push(iiwa_datasheet.kinestat(true));
        results[4][0].push(puma.kinestat(true));
        if with_k {
            results[0][1].push(panda.k());
            results[1][1].push(ur5.k());
            results[2][1].push(iiwa.k());
            results[3][1].push(iiwa_datasheet.k());
            results[4][1].push(puma.k());
        }
        if let Some(program) = &pinocchio {
            let output = std::process::Command::new(program)
                .arg(&arms_file)
                .output()
                .expect("the Pinocchio program runs");
            assert!(
                output.status.success(),
                "{}",
                String::from_utf8_lossy(&output.stderr)
            );
            let blocks = pinocchio_blocks(&String::from_utf8_lossy(&output.stdout));
            let lines = |name: &str| -> Vec<&str> {
                blocks
                    .get(name)
                    .map(|b| b.iter().map(String::as_str).collect())
                    .unwrap_or_default()
            };
            results[0][2].push(panda.pinocchio(&lines(panda.name)));
            results[1][2].push(ur5.pinocchio(&lines(ur5.name)));
            results[2][2].push(iiwa.pinocchio(&lines(iiwa.name)));
            results[3][2].push(iiwa_datasheet.pinocchio(&lines(iiwa_datasheet.name)));
            results[4][2].push(puma.pinocchio(&lines(puma.name)));
        }
    }
    let _ = std::fs::remove_file(&arms_file);
    for (name, runs) in names.iter().zip(results) {
        println!();
        println!("{name}");
        println!("| solver | success | mean | median | worst | iterations | limit violations |");
        println!("|---|---|---|---|---|---|---|");
        for solver in runs {
            if let Some(row) = report(solver) {
                println!("{row}");
            }
        }
    }
    println!();
    println!("Published anchors (TRAC-IK README, v1.4.6, same protocol, its own machine): Franka Panda TRAC-IK 99.70 % at 0.38 ms, KDL 61.77 %; KUKA LBR iiwa 14 R820 TRAC-IK 99.84 % at 0.31 ms, KDL 37.64 %.");
}
