use kinestat::catalogue::{self, Panda, Puma560, Ur5};
use kinestat::chain::SerialChain;
use kinestat::ik::{IkOptions, Target};
use kinestat::robot::{JointPositions, Robot, Tool};
use std::time::Instant;

fn run<R: Robot>(name: &str, chain: &SerialChain<R>, n: usize, opts: &IkOptions<R>) {
    let limits = *chain.limits();
    let mut state = 12345u64;
    let mut rnd = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64) / (1u64 << 53) as f64
    };
    let (mut ok, mut total, mut worst, mut iters) = (0, 0.0f64, 0.0f64, 0u64);
    let mut viol = 0;
    let mut hist = [0usize; 10];
    for _ in 0..n {
        let lo: Vec<f64> = limits.lower().as_si_slice().to_vec();
        let hi: Vec<f64> = limits.upper().as_si_slice().to_vec();
        let q = JointPositions::<R>::from_si_fn(|i| lo[i] + (hi[i] - lo[i]) * rnd());
        let goal = chain.tool_pose(&q).unwrap();
        let t = Instant::now();
        let r = chain.inverse_kinematics(&Target::<Tool<R>>::pose(&goal), &limits.middle(), opts);
        let dt = t.elapsed().as_secs_f64();
        total += dt;
        worst = worst.max(dt);
        if let Err(kinestat::ik::IkError::NotReached(b)) = &r {
            if std::env::var("SHOW").is_ok() {
                println!(
                    "fail q={:?} best ep={} eo={} att={} it={}",
                    q.as_si_slice(),
                    b.position_error,
                    b.orientation_error,
                    b.attempts,
                    b.iterations
                );
            }
        }
        if let Ok(s) = r {
            let p = chain.tool_pose(&s.joints).unwrap();
            let ep = (p.translation.vector - goal.translation.vector).norm();
            let eo = (p.rotation.inverse() * goal.rotation).angle();
            if ep <= 1e-5 && eo <= 1e-5 {
                ok += 1;
            }
            if !limits.contains(&s.joints) {
                viol += 1;
            }
            iters += s.iterations as u64;
            if std::env::var("HIST").is_ok() {
                hist[(s.attempts as usize).min(9)] += 1;
            }
        }
    }
    if std::env::var("HIST").is_ok() {
        println!("attempts histogram {:?}", hist);
    }
    println!(
        "{name}: {:.2}% mean {:.1} µs worst {:.0} µs iters/ok {:.1} viol {viol}",
        100.0 * ok as f64 / n as f64,
        1e6 * total / n as f64,
        1e6 * worst,
        iters as f64 / ok.max(1) as f64
    );
}

fn main() {
    let n: usize = std::env::args().nth(1).map_or(2000, |s| s.parse().unwrap());
    let it: u32 = std::env::var("ITERS")
        .ok()
        .map_or(60, |v| v.parse().unwrap());
    run::<Panda>(
        "panda",
        &catalogue::panda(),
        n,
        &IkOptions::default().iterations(it),
    );
    if std::env::var("ONLY").is_ok() {
        return;
    }
    run::<Ur5>(
        "ur5",
        &catalogue::ur5(),
        n,
        &IkOptions::default().iterations(it),
    );
    run::<Puma560>(
        "puma",
        &catalogue::puma560(),
        n,
        &IkOptions::default().iterations(it),
    );
}
