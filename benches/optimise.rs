//! Benchmark of `railride optimise` as a whole process on rajdhani37: six parameters (the
//! secondary suspension and the primary lateral stiffness and damping, ±20 %), the car body's
//! lateral Wz, a critical speed of at least 180 km/h; beside it in the same run its baseline,
//! the same optimisation with every gradient by central differences of the values
//! (`--gradients differences`). Then the improvement it finds for each of the paper's
//! suspension groups. Run with `cargo bench --bench optimise` (the release binary).

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

#[path = "../tests/integration/support/cli.rs"]
mod cli;

const SIX: [&str; 8] = [
    "optimise",
    "--params",
    "k_bbf_z,c_bbf_z,k_bbf_y,c_bbf_y,k_bfwa_y,c_bfwa_y",
    "--objective",
    "wz:body_lateral",
    "--min-critical-speed",
    "180",
    "--json",
];

fn run(extra: &[&str]) -> serde_json::Value {
    let mut args = SIX.to_vec();
    args.extend(extra);
    cli::json(&args)
}

fn main() {
    let mut exact = serde_json::Value::Null;
    let mut differences = serde_json::Value::Null;
    let (fast, fast_median) = time(3, || exact = run(&[]));
    let (slow, slow_median) = time(3, || differences = run(&["--gradients", "differences"]));
    let objective = |r: &serde_json::Value| r["objective"]["optimum"].as_f64().unwrap();
    let evaluations = |r: &serde_json::Value| {
        r["evaluations"].as_u64().unwrap() + r["feasibility_evaluations"].as_u64().unwrap()
    };
    println!("rajdhani37, six parameters, critical speed ≥ 180 km/h, whole processes:");
    println!(
        "exact gradients:              min {:.0} ms, median {:.0} ms, {} evaluations, Wz {:.6} → {:.6}",
        ms(fast),
        ms(fast_median),
        evaluations(&exact),
        exact["objective"]["start"].as_f64().unwrap(),
        objective(&exact)
    );
    println!(
        "baseline, central differences: min {:.0} ms, median {:.0} ms, {} evaluations, Wz {:.6}",
        ms(slow),
        ms(slow_median),
        evaluations(&differences),
        objective(&differences)
    );
    println!("speed-up {:.1}×", slow.as_secs_f64() / fast.as_secs_f64());
    println!();
    println!("the paper's groups (±20 %), Wz vertical + lateral, critical speed ≥ 160 km/h:");
    for group in ["secondary", "primary"] {
        let params = match group {
            "secondary" => "k_bbf_z,c_bbf_z,k_bbf_y,c_bbf_y",
            _ => "k_bfwa_z,c_bfwa_z,k_bfwa_y,c_bfwa_y",
        };
        let r = cli::json(&[
            "optimise",
            "--params",
            params,
            "--objective",
            "wz:body_vertical+wz:body_lateral",
            "--min-critical-speed",
            "160",
            "--json",
        ]);
        let changes: Vec<String> = r["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                format!(
                    "{} {:+.1} %",
                    p["name"].as_str().unwrap(),
                    p["change_percent"].as_f64().unwrap()
                )
            })
            .collect();
        println!(
            "{group:<10} {:.4} → {:.4} ({:+.2} %), critical speed {:.1} km/h; {}",
            r["objective"]["start"].as_f64().unwrap(),
            objective(&r),
            r["objective"]["change_percent"].as_f64().unwrap(),
            r["constraints"][0]["value"].as_f64().unwrap(),
            changes.join(", ")
        );
    }
}
