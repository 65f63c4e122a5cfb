//! `railride optimise` checked without the optimiser: at its optimum of rajdhani37's secondary
//! suspension under a critical speed of 180 km/h, no ±1 % step of a parameter that stays within
//! the bounds and the limit lowers the objective, as `ride --set` computes it, and `modes
//! --speeds` finds the limit kept; on a mass over a moving base the optimal damping is the
//! closed form's; an infeasible problem says so with its least infeasible point.

use serde_json::Value;

use crate::support::cli::{json, railride, run_error, scratch_dir, usage_error};

/// The four secondary parameters, with bounds wide enough that the limit, not a bound, stops the
/// lateral damping, and the objective: the car body's lateral rms over 0.5–1.5 Hz, the band of
/// its sway and yaw modes, which more lateral damping lowers and the critical speed does not
/// allow.
const PROBLEM: [&str; 11] = [
    "--params",
    "k_bbf_z,c_bbf_z,k_bbf_y,c_bbf_y",
    "--bounds",
    "k_bbf_y=30e3:600e3",
    "--bounds",
    "c_bbf_y=0.5e6:3e6",
    "--objective",
    "rms:body_lateral:0.5:1.5",
    "--min-critical-speed",
    "180",
    "--json",
];

/// The rms of `output` over `lo`–`hi` Hz from `ride`'s JSON: the trapezoid rule over its PSD,
/// the band's edges interpolated linearly.
fn band_rms(ride: &Value, output: &str, lo: f64, hi: f64) -> f64 {
    let f: Vec<f64> = serde_json::from_value(ride["frequencies_hz"].clone()).unwrap();
    let g: Vec<f64> = serde_json::from_value(ride["outputs"][output]["psd"].clone()).unwrap();
    let at = |x: f64| {
        let i = f.partition_point(|&v| v <= x).clamp(1, f.len() - 1);
        g[i - 1] + (g[i] - g[i - 1]) * (x - f[i - 1]) / (f[i] - f[i - 1])
    };
    let mut points: Vec<(f64, f64)> = vec![(lo, at(lo))];
    points.extend(
        f.iter()
            .zip(&g)
            .filter(|(x, _)| **x > lo && **x < hi)
            .map(|(x, y)| (*x, *y)),
    );
    points.push((hi, at(hi)));
    points
        .windows(2)
        .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
        .sum::<f64>()
        .sqrt()
}

/// `--set NAME=VALUE` for each parameter.
fn settings(values: &[(String, f64)]) -> Vec<String> {
    values
        .iter()
        .flat_map(|(name, v)| ["--set".to_string(), format!("{name}={v:e}")])
        .collect()
}

fn with(command: &[&str], values: &[(String, f64)]) -> Value {
    let mut args: Vec<String> = command.iter().map(|s| s.to_string()).collect();
    args.extend(settings(values));
    args.push("--json".into());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&args)
}

/// The bracket of the critical speed that `modes --speeds 10:270:10` finds, km/h: the highest
/// speed seen stable and the lowest seen unstable, 0.1 km/h apart; `None` when stable
/// throughout.
fn critical_speed(values: &[(String, f64)]) -> Option<(f64, f64)> {
    let r = with(&["modes", "--speeds", "10:270:10"], values);
    r["found"].as_bool().unwrap().then(|| {
        (
            r["stable_below_kmh"].as_f64().unwrap(),
            r["critical_speed_kmh"].as_f64().unwrap(),
        )
    })
}

/// Whether `modes --speeds` finds the critical speed at least 180 km/h: over 10–270 km/h, and
/// scanned every 0.005 km/h around the limit, because the bisection's 0.1 km/h would let a step
/// that hunts at 179.97 km/h pass, and so lower the objective by what 0.03 km/h is worth.
fn keeps_the_limit(values: &[(String, f64)]) -> bool {
    let coarse = critical_speed(values).is_none_or(|(_, unstable)| unstable >= 180.0);
    let fine = with(&["modes", "--speeds", "179.8:180.4:0.005"], values);
    coarse
        && (fine["found"] == false
            || fine["critical_speed_kmh"].as_f64().unwrap() >= 180.0
                && fine.get("stable_below_kmh").is_some())
}

#[test]
fn no_step_of_one_percent_within_the_limits_improves_the_optimum() {
    let mut args = vec!["optimise"];
    args.extend(PROBLEM);
    let report = json(&args);
    assert_eq!(report["feasible"], true, "{report}");
    assert_eq!(report["converged"], true, "{report}");
    let parameters = report["parameters"].as_array().unwrap();
    let optimum: Vec<(String, f64)> = parameters
        .iter()
        .map(|p| {
            (
                p["name"].as_str().unwrap().to_string(),
                p["optimum"].as_f64().unwrap(),
            )
        })
        .collect();
    // The limit is what stops the lateral damping: active, with a positive price.
    let limit = &report["constraints"][0];
    assert_eq!(limit["name"], "critical_speed");
    assert_eq!(limit["active"], true, "{limit}");
    let price = limit["multiplier"].as_f64().unwrap();
    assert!(price > 0.0, "{limit}");
    // As `modes --speeds` finds it (to its bisection's 0.1 km/h, from above).
    let (_, found) = critical_speed(&optimum).expect("a critical speed");
    assert!(
        (180.0..180.1).contains(&found),
        "critical speed {found} km/h"
    );

    let objective =
        |values: &[(String, f64)]| band_rms(&with(&["ride"], values), "body_lateral", 0.5, 1.5);
    let best = objective(&optimum);
    let reported = report["objective"]["optimum"].as_f64().unwrap();
    assert!(
        (best / reported - 1.0).abs() < 1e-3,
        "ride's PSD gives {best}, optimise {reported}"
    );
    // optimise's figures are ride's at the optimum.
    let ride = with(&["ride"], &optimum);
    assert_eq!(report["figures"]["outputs"], ride["outputs"]);

    let (mut checked, mut over_the_limit) = (0, 0);
    for (j, p) in parameters.iter().enumerate() {
        let (lower, upper) = (p["lower"].as_f64().unwrap(), p["upper"].as_f64().unwrap());
        for step in [-0.01, 0.01] {
            let mut values = optimum.clone();
            values[j].1 *= 1.0 + step;
            if values[j].1 < lower || values[j].1 > upper {
                continue;
            }
            if !keeps_the_limit(&values) {
                over_the_limit += 1;
                continue;
            }
            let f = objective(&values);
            println!(
                "{} {:+}%: {f:.9} against {best:.9}",
                values[j].0,
                100.0 * step
            );
            assert!(
                f >= best * (1.0 - 1e-4),
                "{} {step}: {f} < {best}",
                values[j].0
            );
            checked += 1;
        }
    }
    println!("{checked} steps checked, {over_the_limit} break the limit; price {price:e} per km/h");
    assert!(
        checked >= 2 && over_the_limit >= 2,
        "{checked} {over_the_limit}"
    );
}

/// For a mass m on a spring k and a damper c over a base whose acceleration is white noise
/// (`--track power:CSP:4`: a displacement spectrum ∝ Ω⁻⁴), the mass's acceleration is
/// H(s)·a_base with H = (cs + k)/(ms² + cs + k), and its mean square is ∝ ∫|H|²dω =
/// π·(c/m + k/c)/2 by the standard integral I₂ of a second-order system (James, Nichols and
/// Phillips 1947; Newland, An Introduction to Random Vibrations, 3rd ed., 1993, Appendix 1):
/// least at c = √(km), a damping ratio of 1/2, whatever k and m.
#[test]
fn the_damping_of_least_acceleration_over_a_white_noise_base_is_half_critical() {
    let base = [
        "optimise",
        "--model",
        "one_dof",
        "--params",
        "c",
        "--bounds",
        "c=100:10000",
        "--objective",
        "rms:mass_vertical",
        "--track",
        "power:1e-6:4",
        // Wide enough that the band's tails move the optimum by 2e-5 (the high tail of
        // |H|² ≈ (2ζω_n/ω)² shifts it by about 0.64·f_n/f_max).
        "--fmin",
        "0.001",
        "--fmax",
        "1e5",
        "--points",
        "20000",
        "--json",
    ];
    let report = json(&base);
    let (m, k): (f64, f64) = (100.0, 10e3);
    let c = report["parameters"][0]["optimum"].as_f64().unwrap();
    let closed_form = (k * m).sqrt();
    println!("c* = {c} N·s/m, closed form {closed_form}");
    assert!(
        (c / closed_form - 1.0).abs() <= 1e-4,
        "{c} vs {closed_form}"
    );
    assert_eq!(report["converged"], true);

    // A minimum damping ratio of 0.6 is then the active limit, at c = 0.6·2√(km), with a
    // positive price.
    let mut limited = base.to_vec();
    limited.extend(["--min-damping", "0.6"]);
    let report = json(&limited);
    let c = report["parameters"][0]["optimum"].as_f64().unwrap();
    assert!((c / (1.2 * closed_form) - 1.0).abs() <= 1e-6, "{c}");
    let limit = &report["constraints"][0];
    assert_eq!(limit["name"], "min_damping");
    assert_eq!(limit["active"], true);
    assert!(limit["multiplier"].as_f64().unwrap() > 0.0, "{limit}");
}

#[test]
fn a_pareto_front_trades_one_band_against_another() {
    let dir = scratch_dir("optimise-pareto");
    let out = dir.to_str().unwrap();
    let report = json(&[
        "optimise",
        "--model",
        "one_dof",
        "--params",
        "c,k",
        "--bounds",
        "c=100:10000",
        "--bounds",
        "k=5000:20000",
        "--objective",
        "rms:mass_vertical:0.5:3",
        "--against",
        "rms:mass_vertical:5:50",
        "--pareto",
        "5",
        "--out",
        out,
        "--json",
    ]);
    let points = report["pareto"]["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    let pairs: Vec<(f64, f64)> = points
        .iter()
        .map(|p| {
            (
                p["against"].as_f64().unwrap(),
                p["objective"].as_f64().unwrap(),
            )
        })
        .collect();
    // Less of the resonance band costs more of the high band: along the front one rises as the
    // other falls, from the second objective's optimum to the first's.
    for w in pairs.windows(2) {
        assert!(w[1].0 > w[0].0 && w[1].1 < w[0].1, "{pairs:?}");
    }
    let optimum = report["objective"]["optimum"].as_f64().unwrap();
    assert!((pairs[4].1 / optimum - 1.0).abs() < 1e-12, "{pairs:?}");
    for p in points {
        if let Some(slope) = p.get("slope") {
            assert!(slope.as_f64().unwrap() <= 0.0, "{p}");
        }
    }
    let csv = std::fs::read_to_string(dir.join("pareto.csv")).unwrap();
    assert_eq!(csv.lines().count(), 6, "{csv}");
    for svg in ["pareto.svg", "history.svg"] {
        let text = std::fs::read_to_string(dir.join(svg)).unwrap();
        roxmltree::Document::parse(&text).unwrap();
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_infeasible_problem_shows_its_least_infeasible_point_and_exits_1() {
    // Within ±20 % of the secondary suspension the critical speed reaches about 173 km/h.
    let out = railride(&[
        "optimise",
        "--params",
        "k_bbf_z,c_bbf_z,k_bbf_y,c_bbf_y",
        "--objective",
        "wz:body_lateral",
        "--min-critical-speed",
        "180",
        "--json",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("no point within the bounds meets every limit"),
        "{err}"
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["feasible"], false);
    let limit = &report["constraints"][0];
    let reached = limit["value"].as_f64().unwrap();
    assert!(
        reached < 180.0 && limit.get("multiplier").is_none() && limit["broken"] == true,
        "{limit}"
    );
    // Missed, the limit is not one that modes cross at, nor one with a price.
    assert!(limit.get("modes_at_limit").is_none(), "{limit}");
    // The least infeasible point stiffens and undamps the secondary lateral suspension to its
    // bounds, which raises the critical speed, and `modes --speeds` finds what it reached.
    let parameters = report["parameters"].as_array().unwrap();
    assert_eq!(parameters[2]["bound"], "upper");
    assert_eq!(parameters[3]["bound"], "lower");
    let values: Vec<(String, f64)> = parameters
        .iter()
        .map(|p| {
            (
                p["name"].as_str().unwrap().to_string(),
                p["optimum"].as_f64().unwrap(),
            )
        })
        .collect();
    let (stable, unstable) = critical_speed(&values).unwrap();
    assert!(
        stable <= reached && reached <= unstable,
        "{stable}–{unstable} vs {reached}"
    );
}

/// Six suspension parameters under a critical speed of `limit` km/h, whose optimum is where two
/// modes, the car body's yaw at 3.30 Hz and its roll and lateral at 3.62 Hz, both cross at the
/// limit, within 1e-9 km/h of each other: the report of `optimise --json`.
fn two_crossings_at(limit: &str) -> Value {
    json(&[
        "optimise",
        "--params",
        "k_bbf_y,c_bbf_y,k_bfwa_y,c_bfwa_y,k_bbf_z,c_bbf_z",
        "--bounds",
        "k_bfwa_y=2MN/m:15MN/m",
        "--bounds",
        "c_bfwa_y=0.1MN*s/m:1MN*s/m",
        "--objective",
        "wz:body_lateral",
        "--min-critical-speed",
        limit,
        // The crossings lie between 170 and 210 km/h over the bounds; a scan of 11 speeds
        // rather than the default 30 keeps the test fast.
        "--critical-range",
        "150:250",
        "--json",
    ])
}

/// Where two modes cross at the limit, the critical speed has a kink: SLSQP sees both
/// crossings, converges well within its evaluation limit (it stopped at 300 unconverged when
/// it saw the lowest alone), the point is stationary, and the limit's multiplier is the sum of
/// both: the derivative of the optimal objective with respect to the limit, as the optima at
/// 199.5 and 200.5 km/h give it by central difference.
#[test]
fn an_optimum_where_two_modes_cross_at_the_limit_converges_with_both_priced() {
    let report = two_crossings_at("200");
    assert_eq!(report["converged"], true, "{report}");
    let evaluations = report["evaluations"].as_u64().unwrap();
    assert!(evaluations < 100, "{evaluations} evaluations");
    assert!(report["stationarity"].as_f64().unwrap() < 1e-6, "{report}");
    let limit = &report["constraints"][0];
    assert_eq!(limit["name"], "critical_speed");
    assert_eq!(limit["active"], true, "{limit}");
    assert_eq!(limit["modes_at_limit"], 2, "{limit}");
    let speed = limit["value"].as_f64().unwrap();
    assert!((speed - 200.0).abs() < 1e-5 * 200.0, "{limit}");
    let optimum = |r: &Value| r["objective"]["optimum"].as_f64().unwrap();
    let slope = optimum(&two_crossings_at("200.5")) - optimum(&two_crossings_at("199.5"));
    let multiplier = limit["multiplier"].as_f64().unwrap();
    assert!(
        (multiplier - slope).abs() <= 0.02 * slope,
        "multiplier {multiplier} per km/h, central difference {slope}"
    );
}

/// `--max-evaluations` bounds the work of a start, the descent of an infeasible start to the
/// limits and the optimisation after it together: from the model's values (critical speed
/// 169.7 km/h) to a limit of 172 km/h that the secondary lateral suspension can meet.
#[test]
fn max_evaluations_bound_the_descent_and_the_optimisation_together() {
    for limit in [4, 12] {
        let max = limit.to_string();
        let out = railride(&[
            "optimise",
            "--params",
            "k_bbf_y,c_bbf_y",
            "--objective",
            "wz:body_lateral",
            "--min-critical-speed",
            "172",
            "--max-evaluations",
            &max,
            "--json",
        ]);
        let report: Value = serde_json::from_slice(&out.stdout)
            .unwrap_or_else(|_| panic!("{}", String::from_utf8_lossy(&out.stderr)));
        let count = |key: &str| report[key].as_u64().unwrap();
        let (descent, optimisation) = (count("feasibility_evaluations"), count("evaluations"));
        assert!(descent > 0, "{report}");
        assert!(
            descent + optimisation <= limit,
            "{descent} + {optimisation} > {limit}"
        );
    }
}

#[test]
fn bad_optimisation_options_are_usage_errors() {
    let base = ["optimise", "--objective", "wz:body_vertical"];
    for (extra, expected) in [
        (&["--params", "speed"][..], "running speed"),
        (&["--params", "k_nope"][..], "unknown parameter"),
        (
            &["--params", "k_bbf_y", "--bounds", "k_bbf_y=5e5:1e5"][..],
            "not below",
        ),
        (
            &["--params", "k_bbf_y", "--bounds", "c_bbf_y=1:2"][..],
            "not one of --params",
        ),
        (
            &["--params", "k_bbf_y", "--bounds", "k_bbf_y=1kg:2kg"][..],
            "is a mass",
        ),
        (
            &["--params", "k_bbf_y", "--min-damping", "2"][..],
            "between 0 and 1",
        ),
        (&["--params", "k_bbf_y", "--pareto", "3"][..], "--against"),
        (
            &["--params", "k_bbf_y", "--critical-range", "100:200"][..],
            "--min-critical-speed",
        ),
        // Refused before any work: a parameter twice, an output the track components that
        // enter do not reach, a band outside the analysed frequencies.
        (
            &["--params", "k_bbf_y,c_bbf_z,k_bbf_y"][..],
            "`k_bbf_y` is given twice",
        ),
        (
            &["--params", "k_bbf_y", "--components", "alignment"][..],
            "Wz of body_vertical is 0 (its output does not respond to the track)",
        ),
    ] {
        let mut args = base.to_vec();
        args.extend(extra);
        let message = usage_error(&args);
        assert!(message.contains(expected), "{extra:?}: {message}");
    }
    let message = usage_error(&[
        "optimise",
        "--params",
        "k_bbf_y",
        "--objective",
        "wz:nowhere",
    ]);
    assert!(message.contains("not an output"), "{message}");
    let message = usage_error(&[
        "optimise",
        "--params",
        "k_bbf_y",
        "--objective",
        "rms:body_vertical:0.1:0.3",
    ]);
    assert!(
        message.contains("the band 0.1–0.3 Hz is not inside the analysed 0.5–100 Hz"),
        "{message}"
    );
    // Above the critical speed (169.7 km/h) the start has no ride to improve: the mode, the
    // speed and what to do, as a failed analysis.
    let message = run_error(&[
        "optimise",
        "--params",
        "k_bbf_y",
        "--objective",
        "wz:body_vertical",
        "--speed",
        "200",
    ]);
    assert!(
        message.contains("the start: the vehicle is unstable: at 200.0 km/h, mode `car body yaw`")
            && message.contains("start from a stable design"),
        "{message}"
    );
    // The coach's vertical ride does not depend on a lateral stiffness: said, not optimised.
    let independent = [
        "optimise",
        "--params",
        "k_bbf_y,c_bbf_z",
        "--objective",
        "wz:body_vertical",
        "--max-evaluations",
        "20",
    ];
    let text = crate::support::cli::stdout(&independent);
    assert!(
        text.contains("note: the objective does not depend on k_bbf_y (its derivative at the start is zero to rounding)"),
        "{text}"
    );
    let v = crate::support::cli::json(&[&independent[..], &["--json"]].concat());
    let flags: Vec<bool> = v["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["objective_independent"].as_bool().unwrap_or(false))
        .collect();
    assert_eq!(flags, [true, false], "{v}");
}
