//! The `railride` command line as a user runs it: outputs of `models`, `matrices` and `modes`,
//! `simulate`, `measured`, and exit code 2 with a one-line message for bad input.

use crate::support::cli::{json, run_error, scratch_dir, stdout, usage_error};

#[test]
fn matrices_json_has_the_documented_shape() {
    let v = json(&["matrices", "--model", "rajdhani37", "--format", "json"]);
    assert_eq!(v["model"], "rajdhani37");
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 37);
    assert_eq!(v["coordinates"][0], "y1");
    // A rail input under each wheel, then one alignment input per axle.
    assert_eq!(v["inputs"][0], "zr1_left");
    assert_eq!(v["inputs"][1], "zr1_right");
    assert_eq!(v["inputs"][8], "yr1");
    for name in ["M", "C", "K"] {
        let rows = v[name].as_array().unwrap();
        assert_eq!(rows.len(), 37, "{name}");
        assert!(
            rows.iter().all(|r| r.as_array().unwrap().len() == 37),
            "{name}"
        );
    }
    for name in ["Ku", "Cu"] {
        let rows = v[name].as_array().unwrap();
        assert!(
            rows.len() == 37 && rows.iter().all(|r| r.as_array().unwrap().len() == 12),
            "{name}"
        );
    }
    assert_eq!(v["static_load"].as_array().unwrap().len(), 37);
    assert_eq!(v["M"][0][0], 33740.0);
    assert_eq!(v["parameters"]["m_c"], 33740.0);
}

#[test]
fn set_changes_the_matrices_and_takes_units() {
    let v = json(&[
        "matrices",
        "--model",
        "quarter_car",
        "--format",
        "json",
        "--set",
        "k_s=25kN/m",
    ]);
    assert_eq!(v["K"][0][0], 25000.0);
    assert_eq!(v["parameters"]["k_s"], 25000.0);
}

#[test]
fn symbolic_entries_name_the_parameters() {
    let text = stdout(&["matrices", "--model", "quarter_car", "--symbolic"]);
    assert!(text.contains("K[z_u, z_u] = k_s + k_t"), "{text}");
    let v = json(&[
        "matrices",
        "--model",
        "wheelset",
        "--symbolic",
        "--format",
        "json",
    ]);
    assert_eq!(v["C"][2][3], "-i_wy*speed/r0");
}

#[test]
fn csv_has_named_rows_and_columns() {
    let text = stdout(&["matrices", "--model", "quarter_car", "--format", "csv"]);
    assert!(
        text.starts_with("# M\nM,z_s,z_u\nz_s,400,0\nz_u,0,40\n"),
        "{text}"
    );
}

#[test]
fn models_lists_parameters_with_units_and_sources() {
    let text = stdout(&["models", "--model", "rajdhani37"]);
    assert!(text.contains("k_bbf_z"), "{text}");
    assert!(text.contains("0.4571 MN/m"), "{text}");
    assert!(text.contains("Table 1"), "{text}");
    let v = json(&["models", "--json"]);
    assert!(v.as_array().unwrap().len() >= 5);
}

#[test]
fn an_undamped_mode_is_marginal_never_stable() {
    // The pendulum without pivot damping: Re λ = 0 exactly.
    let text = stdout(&["modes", "--model", "pendulum", "--set", "c=0"]);
    assert!(text.contains("MARGINAL: 1 mode neither decays"), "{text}");
    assert!(!text.contains("stable: every mode decays"), "{text}");
    let v = json(&["modes", "--model", "pendulum", "--set", "c=0", "--json"]);
    assert_eq!(v["modes"][0]["stability"], "marginal");
    assert_eq!(v["modes"][0]["stable"], false);
    // At 1e-300 km/h the creep damping ∝ 1/V makes |λ| reach 1e304 1/s, and rounding beside
    // it hides the wheelset's own modes' growth rates: no verdict, stable or otherwise, but
    // the cause.
    let e = run_error(&["modes", "--model", "wheelset", "--speed", "1e-300"]);
    assert!(
        e.contains("cannot be resolved beside the stiffest mode"),
        "{e}"
    );
}

#[test]
fn modes_at_130_kmh_are_stable_with_body_bounce_near_1_2_hz() {
    let text = stdout(&["modes", "--speed", "130"]);
    assert!(text.contains("stable: every mode decays"), "{text}");
    let v = json(&["modes", "--json"]);
    assert_eq!(v["speed_kmh"].as_f64().unwrap().round(), 130.0);
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.iter().all(|m| m["stable"] == true));
    let bounce = modes
        .iter()
        .find(|m| m["name"] == "car body bounce")
        .expect("a car body bounce mode");
    let f = bounce["frequency_hz"].as_f64().unwrap();
    assert!((1.0..1.4).contains(&f), "bounce at {f} Hz");
    let frequencies: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(
        frequencies.windows(2).all(|w| w[0] <= w[1]),
        "sorted by frequency"
    );
}

#[test]
fn a_value_in_a_unit_of_another_dimension_is_refused() {
    for (model, setting, written, expected) in [
        ("quarter_car", "m_s=5m", "a length (m)", "a mass (kg)"),
        ("rajdhani37", "speed=50m", "a length (m)", "a speed (m/s)"),
        (
            "rajdhani37",
            "k_cb_z=5kg",
            "a mass (kg)",
            "a stiffness (N/m)",
        ),
        (
            "rajdhani37",
            "c_bbf_y=3kN/m",
            "a stiffness",
            "a damping coefficient (N*s/m)",
        ),
    ] {
        let error = usage_error(&["matrices", "--model", model, "--set", setting]);
        assert!(
            error.contains(written) && error.contains(expected),
            "{setting}: {error}"
        );
    }
    // The same dimension in other units, or a bare SI number, is taken.
    let v = json(&[
        "matrices",
        "--model",
        "quarter_car",
        "--set",
        "m_s=0.3t",
        "--format",
        "json",
    ]);
    assert_eq!(v["parameters"]["m_s"], 300.0);
    let v = json(&["matrices", "--set", "speed=100km/h", "--format", "json"]);
    assert!((v["parameters"]["speed"].as_f64().unwrap() - 100.0 / 3.6).abs() < 1e-12);
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    for args in [
        vec!["matrices", "--model", "nonesuch"],
        vec!["matrices", "--model", "quarter_car", "--set", "nonesuch=1"],
        vec!["matrices", "--model", "quarter_car", "--set", "k_s=fast"],
        vec!["matrices", "--model", "quarter_car", "--format", "xml"],
        vec!["modes", "--speed", "-5"],
        vec!["modes", "--speeds", "100:50:10"],
        vec!["modes", "--speeds", "a:b"],
        vec!["frobnicate"],
    ] {
        usage_error(&args);
    }
}

#[test]
fn every_command_refuses_a_value_outside_the_parameters_range() {
    for command in ["matrices", "modes", "ride", "sensitivity"] {
        for value in ["m_c=0", "m_c=-1", "m_c=-1t"] {
            let err = usage_error(&[command, "--model", "rajdhani37", "--set", value]);
            assert!(
                err.contains("`m_c` must be > 0 kg"),
                "{command} {value}: {err}"
            );
        }
        let err = usage_error(&[command, "--model", "rajdhani37", "--set", "k_bbf_z=-5"]);
        assert!(err.contains("≥ 0 N/m"), "{command}: {err}");
    }
}

#[test]
fn springs_and_dampers_can_be_removed() {
    // Zero is inside the range of a stiffness or a damping.
    let v = json(&[
        "matrices",
        "--model",
        "rajdhani37",
        "--set",
        "k_bbf_z=0",
        "--format",
        "json",
    ]);
    assert_eq!(v["parameters"]["k_bbf_z"], 0.0);
    let with = json(&["matrices", "--model", "rajdhani37", "--format", "json"]);
    assert_ne!(v["K"], with["K"]);
    let text = stdout(&[
        "matrices", "--model", "wheelset", "--set", "k_y=0", "--set", "k_x=0",
    ]);
    assert!(text.contains("K (4 × 4)"), "{text}");
}

#[test]
fn models_lists_ranges_groups_places_and_reports() {
    let v = json(&["models", "--model", "rajdhani37", "--json"]);
    let model = &v[0];
    assert_eq!(model["running_speed"], "speed");
    let m_c = &model["parameters"][0];
    assert_eq!(
        (m_c["name"].as_str(), m_c["range"].as_str()),
        (Some("m_c"), Some("> 0 kg"))
    );
    let groups: Vec<&str> = model["groups"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["name"].as_str().unwrap())
        .collect();
    assert_eq!(groups, ["car_body", "secondary", "primary", "wheelbase"]);
    assert_eq!(
        model["places"][0]["members"],
        serde_json::json!(["body_lateral", "body_vertical"])
    );
    assert_eq!(
        model["reports"][1]["frequencies_hz"],
        serde_json::json!([2.5, 4.0, 7.0, 10.0, 15.0])
    );
    let text = stdout(&["models", "--model", "quarter_car"]);
    assert!(
        text.contains("> 0 kg") && text.contains("≥ 0 N/m"),
        "{text}"
    );
}

#[test]
fn simulate_reports_the_record_beside_the_psd_and_repeats_with_its_seed() {
    // A short, coarse run, for the speed of the test build.
    let args = ["simulate", "--duration", "20", "--rate", "50", "--json"];
    let v = json(&args);
    assert_eq!(v["model"], "rajdhani37");
    assert_eq!(v["seed"], 1);
    assert_eq!(v["band_hz"][1].as_f64(), Some(25.0));
    assert!(v["warm_up_s"].as_f64().unwrap() > 10.0);
    for (name, o) in v["outputs"].as_object().unwrap() {
        for key in [
            "rms",
            "rms_from_psd",
            "a_w",
            "mtvv",
            "vdv",
            "crest_factor",
            "sperling_wz",
        ] {
            let x = o[key].as_f64().unwrap();
            assert!(x > 0.0 && x.is_finite(), "{name}.{key} = {x}");
        }
    }
    // The record's Welch PSD (10-s segments: 0.1 Hz apart) and its bands: inside the record's
    // 0.5–25 Hz, the bands' mean squares add up to at most the record's.
    for (name, o) in v["outputs"].as_object().unwrap() {
        let f = o["psd"]["frequencies_hz"].as_array().unwrap();
        assert!((f[1].as_f64().unwrap() - f[0].as_f64().unwrap() - 0.1).abs() < 1e-12);
        let bands = o["bands"].as_array().unwrap();
        assert_eq!(bands.len(), 20);
        let sum: f64 = bands
            .iter()
            .filter_map(|b| b["rms"].as_f64())
            .map(|r| r * r)
            .sum();
        let rms = o["rms"].as_f64().unwrap();
        assert!(
            sum > 0.3 * rms * rms && sum <= rms * rms,
            "{name}: {sum} of {}",
            rms * rms
        );
        assert!(
            bands.iter().any(|b| b["in_range"] == false),
            "{name}: 25 Hz and above"
        );
    }
    // 20 s at 50 Hz in Welch segments of SEGMENT s.
    let segmented = |segment: &'static str| {
        [
            "simulate",
            "--duration",
            "20",
            "--rate",
            "50",
            "--segment",
            segment,
        ]
    };
    let mut coarse_args = segmented("4").to_vec();
    coarse_args.push("--json");
    let coarse = json(&coarse_args);
    let f = coarse["outputs"]["body_vertical"]["psd"]["frequencies_hz"]
        .as_array()
        .unwrap();
    assert_eq!(f[0].as_f64(), Some(0.25));
    assert_eq!(coarse["welch_segment_s"].as_f64(), Some(4.0));
    // A segment longer than the record is the record, and said so.
    let long = segmented("60");
    let mut as_json = long.to_vec();
    as_json.push("--json");
    assert_eq!(json(&as_json)["welch_segment_s"].as_f64(), Some(20.0));
    assert!(
        stdout(&long)
            .contains("Welch segment 20 s, the whole record (--segment 60 s is longer than it)")
    );
    let body = &v["en12299"]["body"];
    assert_eq!(body["complete"], false);
    assert!(body["n_mv"][0].as_f64().unwrap() > 0.0);
    assert_eq!(json(&args), v, "the same seed gives the same run");
    let other = json(&[
        "simulate",
        "--duration",
        "20",
        "--rate",
        "50",
        "--seed",
        "2",
        "--json",
    ]);
    assert_ne!(other["outputs"], v["outputs"]);
    let text = stdout(&["simulate", "--duration", "20", "--rate", "50"]);
    assert!(text.contains("EN 12299 mean comfort N_MV"), "{text}");
    assert!(text.contains("not the standard's figure"), "{text}");
    for bad in [
        &["simulate", "--duration", "0"][..],
        &["simulate", "--duration", "-3"],
        &["simulate", "--rate", "1"],
        &["simulate", "--seed", "x"],
        &["simulate", "--segment", "0"],
    ] {
        usage_error(bad);
    }
    let refused = run_error(&[
        "simulate",
        "--speed",
        "300",
        "--duration",
        "5",
        "--rate",
        "20",
    ]);
    assert!(refused.contains("unstable"), "{refused}");
}

#[test]
fn measured_reads_simulates_own_csv_and_a_phone_file_and_names_each_bad_line() {
    let dir = scratch_dir("measured");
    let out = dir.join("run");
    let out_text = out.to_str().unwrap();
    // simulate's CSV read back: the same rms as the run's.
    let run = json(&[
        "simulate",
        "--duration",
        "20",
        "--rate",
        "50",
        "--out",
        out_text,
        "--json",
    ]);
    let csv = out.join("acceleration.csv");
    let v = json(&["measured", csv.to_str().unwrap(), "--json"]);
    assert_eq!(v["rate_hz"].as_f64(), Some(50.0));
    assert_eq!(v["resampled"], false);
    for (name, c) in v["channels"].as_object().unwrap() {
        let expected = run["outputs"][name]["rms"].as_f64().unwrap();
        let rms = c["rms"].as_f64().unwrap();
        // The record's mean is removed on reading; a simulated one has nearly none.
        assert!(
            (rms / expected - 1.0).abs() < 1e-3,
            "{name}: {rms} vs {expected}"
        );
        assert_eq!(c["bands"].as_array().unwrap().len(), 20);
    }
    assert!(v.get("en12299").is_none(), "no x, y, z channels");
    // simulate's outputs are a place's: the same N_MV as the run's.
    for place in ["body", "front_pivot", "rear_pivot"] {
        let read = v["en12299_places"][place]["n_mv"][0].as_f64().unwrap();
        let simulated = run["en12299"][place]["n_mv"][0].as_f64().unwrap();
        assert!(
            (read / simulated - 1.0).abs() < 1e-3,
            "{place}: {read} vs {simulated}"
        );
    }
    // A phone-style file: whitespace, x y z dt_ms, gravity on z, irregular steps.
    let mut phone = String::from("x y z dt_ms\n");
    let mut t = 0.0;
    for n in 0..4000 {
        let dt = if n == 0 {
            0.0
        } else {
            5.0 + (n % 3) as f64 - 1.0
        };
        t += dt / 1000.0;
        let w = 2.0 * std::f64::consts::PI;
        phone += &format!(
            "{:.5} {:.5} {:.5} {dt}\n",
            0.01 * (w * 0.7 * t).sin(),
            0.1 * (w * 1.3 * t).sin(),
            9.81 + 0.2 * (w * 5.0 * t).sin()
        );
    }
    let file = dir.join("phone.txt");
    std::fs::write(&file, &phone).unwrap();
    let path = file.to_str().unwrap();
    let v = json(&[
        "measured",
        path,
        "--json",
        "--out",
        dir.join("phone").to_str().unwrap(),
    ]);
    assert_eq!(v["rate_hz"].as_f64(), Some(200.0));
    assert_eq!(v["resampled"], true);
    assert!((v["channels"]["z"]["offset"].as_f64().unwrap() - 9.81).abs() < 1e-3);
    let z_rms = v["channels"]["z"]["rms"].as_f64().unwrap();
    assert!((z_rms / (0.2 / 2f64.sqrt()) - 1.0).abs() < 0.01, "{z_rms}");
    assert_eq!(v["en12299"]["complete"], false);
    assert!(v["en12299"]["n_mv"][0].as_f64().unwrap() > 0.0);
    assert!(dir.join("phone").join("cc.svg").exists());
    let text = stdout(&["measured", path]);
    assert!(text.contains("Hz from irregular steps"), "{text}");
    assert!(!text.contains("warning"), "{text}");
    // A pause of 2 s in the phone's record is a gap: nothing is filled in, and it is said.
    let paused: Vec<String> = phone
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 2000 {
                l.rsplit_once(' ')
                    .map_or(l.to_string(), |(a, _)| format!("{a} 2000"))
            } else {
                l.to_string()
            }
        })
        .collect();
    let gap = dir.join("gap.txt");
    std::fs::write(&gap, paused.join("\n")).unwrap();
    let text = stdout(&["measured", gap.to_str().unwrap()]);
    assert!(
        text.contains("the record has 1 gap(s) (the longest 2.000 s): nothing is filled in"),
        "{text}"
    );
    // Every bad file is a one-line error naming the file and line, exit code 2.
    let write = |name: &str, text: &str| {
        let file = dir.join(name);
        std::fs::write(&file, text).unwrap();
        file.to_str().unwrap().to_string()
    };
    let lines: Vec<&str> = phone.lines().collect();
    let with = |line: usize, replacement: &str| {
        let mut copy = lines.clone();
        copy[line - 1] = replacement;
        copy.join("\n")
    };
    for (name, text, expected) in [
        (
            "number.txt",
            with(5, "0.1 0.2 9.8x 5"),
            ":5: `9.8x` in column z is not a number",
        ),
        (
            "short.txt",
            with(6, "0.1 0.2 9.8"),
            ":6: 3 values, but the columns name 4",
        ),
        ("nan.txt", with(7, "0.1 NaN 9.8 5"), ":7: column y is NaN"),
        (
            "unknown.txt",
            with(1, "x y speed dt_ms"),
            ":1: column `speed` is not known",
        ),
        ("back.txt", with(8, "0.1 0.2 9.8 -5"), ":8: the time"),
    ] {
        let file = write(name, &text);
        let e = usage_error(&["measured", &file]);
        assert!(e.contains(&format!("{file}{expected}")), "{name}: {e}");
    }
    let headless = write("headless.txt", &lines[1..].join("\n"));
    let e = usage_error(&["measured", &headless]);
    assert!(e.contains("--columns"), "{e}");
    let e = usage_error(&["measured", &headless, "--columns", "x,y,z", "--rate", "200"]);
    assert!(e.contains("4 values, but the columns name 3"), "{e}");
    let no_rate = write("rate.txt", "z\n1\n2\n3\n4\n5\n6\n7\n8\n9\n");
    let e = usage_error(&["measured", &no_rate]);
    assert!(e.contains("give its sampling rate with --rate"), "{e}");
    let v = json(&[
        "measured",
        &no_rate,
        "--rate",
        "4",
        "--json",
        "--segment",
        "2",
    ]);
    assert_eq!(v["samples"], 9);
    // --skip-bad skips and counts.
    let bad = write("bad.txt", &with(5, "0.1 0.2 9.8x 5"));
    let v = json(&["measured", &bad, "--skip-bad", "--json"]);
    assert_eq!(v["skipped_rows"], 1);
    assert_eq!(v["skipped_lines"][0], 5);
    for args in [
        &["measured", "/nonexistent/file.txt"][..],
        &["measured", path, "--units", "furlongs"],
        &["measured", path, "--columns", "x,y,speed,dt_ms"],
        &["measured", path, "--start", "5", "--end", "2"],
        &["measured", path, "--rate", "0"],
    ] {
        usage_error(args);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_track_components_and_the_axle_coherence_are_options_recorded_in_the_report() {
    let args = [
        "ride",
        "--track",
        "fra:5",
        "--components",
        "vertical,alignment",
        "--axle-coherence",
        "in-phase",
        "--points",
        "100",
        "--json",
    ];
    let v = json(&args);
    assert_eq!(v["track"], "fra:5");
    assert_eq!(
        v["components"],
        serde_json::json!(["vertical", "alignment"])
    );
    assert_eq!(v["axle_coherence"], "in-phase");
    let line = stdout(&args[..args.len() - 1]);
    let first = line.lines().next().unwrap();
    assert!(
        first.contains("vertical profile and alignment") && first.contains("(in-phase)"),
        "{first}"
    );
    // By default every component the spectrum defines, and full coherence.
    let v = json(&["ride", "--track", "erri:high", "--points", "100", "--json"]);
    assert_eq!(
        v["components"],
        serde_json::json!(["vertical", "alignment", "cross-level", "gauge"])
    );
    assert_eq!(v["axle_coherence"], "full");
    let v = json(&["ride", "--points", "100", "--json"]);
    assert_eq!(
        v["components"],
        serde_json::json!(["vertical", "alignment"])
    );
    // A power law with a cross-level law of its own.
    let v = json(&[
        "ride",
        "--track",
        "power:8.475e-7:2:3e-7:2",
        "--points",
        "100",
        "--json",
    ]);
    assert_eq!(
        v["components"],
        serde_json::json!(["vertical", "alignment", "cross-level"])
    );
    // The cross-level alone reaches no vertical output, and the report says so.
    let cross_level = [
        "ride",
        "--track",
        "fra:5",
        "--components",
        "cross-level",
        "--points",
        "100",
        "--json",
    ];
    let v = json(&cross_level);
    assert_eq!(
        v["no_response"],
        serde_json::json!([
            "body_vertical",
            "front_pivot_vertical",
            "rear_pivot_vertical"
        ])
    );
    let text = stdout(&cross_level[..cross_level.len() - 1]);
    assert!(
        text.contains("do not respond to the track components that enter"),
        "{text}"
    );
    // A run records the outputs that the chosen components reach and names the others, as
    // ride does; the cross-level alone rolls the car body, which the lateral outputs feel.
    let run = json(&[
        "simulate",
        "--track",
        "fra:5",
        "--components",
        "cross-level",
        "--duration",
        "20",
        "--rate",
        "100",
        "--json",
    ]);
    assert_eq!(run["no_response"], v["no_response"]);
    let recorded: Vec<&String> = run["outputs"].as_object().unwrap().keys().collect();
    assert_eq!(
        recorded,
        ["body_lateral", "front_pivot_lateral", "rear_pivot_lateral"]
    );
    for (name, o) in run["outputs"].as_object().unwrap() {
        let (rms, psd) = (
            o["rms"].as_f64().unwrap(),
            o["rms_from_psd"].as_f64().unwrap(),
        );
        assert!((rms / psd - 1.0).abs() < 0.25, "{name}: {rms} vs {psd}");
    }
    assert!(run["en12299"]["body"]["n_mv_mean"].as_f64().unwrap() > 0.0);
    // A run that reaches no output at all is refused.
    let error = usage_error(&[
        "simulate",
        "--model",
        "quarter_car",
        "--track",
        "fra:5",
        "--components",
        "alignment",
        "--duration",
        "20",
    ]);
    assert!(
        error.contains("(alignment) reach none of the outputs (body_vertical)"),
        "{error}"
    );
    // A component the spectrum does not define, or a word that is none, is a usage error.
    let error = usage_error(&["ride", "--components", "cross-level"]);
    assert!(
        error.contains("defines no cross-level") && error.contains("(the default track)"),
        "{error}"
    );
    let error = usage_error(&["ride", "--track", "fra:5", "--components", "vertical,roll"]);
    assert!(error.contains("unknown track component `roll`"), "{error}");
    let error = usage_error(&["simulate", "--axle-coherence", "partial"]);
    assert!(error.contains("full, in-phase or independent"), "{error}");
    usage_error(&["sensitivity", "--components", ""]);
    // The coherence reaches the other commands' JSON too.
    let v = json(&[
        "simulate",
        "--duration",
        "20",
        "--axle-coherence",
        "independent",
        "--json",
    ]);
    assert_eq!(v["axle_coherence"], "independent");
}

#[test]
fn models_lists_each_inputs_kind() {
    let v = json(&["models", "--json"]);
    let coach = v
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["model"] == "rajdhani37")
        .unwrap();
    assert_eq!(coach["inputs"][0]["kind"], "vertical left");
    assert_eq!(coach["inputs"][0]["direction"], "vertical");
    assert_eq!(coach["inputs"][8]["kind"], "lateral");
    assert!(stdout(&["models"]).contains("vertical right"));
}

#[test]
fn a_setting_given_twice_is_refused_not_last_wins() {
    let e = usage_error(&["ride", "--set", "c_bbf_z=1e4", "--set", "c_bbf_z=2e4"]);
    assert!(e.contains("given twice"), "{e}");
    let e = usage_error(&["ride", "--speed", "100", "--set", "speed=100km/h"]);
    assert!(e.contains("both give the running speed"), "{e}");
}

#[test]
fn a_vanishing_speed_is_refused_with_its_cause() {
    // At 0.001 km/h the creep damping f/V puts the fastest mode at 5.9 MHz; beside it rounding
    // hides the slowest modes' growth rates: no verdict ("marginal", with a damping ratio of 0
    // for a mode that decays, was one), but the cause.
    let e = run_error(&["ride", "--speed", "1e-3"]);
    assert!(
        e.contains("cannot be resolved beside the stiffest mode")
            && e.contains("vanishing running speed")
            && !e.contains("marginal"),
        "{e}"
    );
}

#[test]
fn undamped_modes_are_the_closed_form_of_the_quarter_car() {
    // Without c_s and c_t: det(K − ω²M) = 0 with M = diag(400, 40) kg and
    // K = [[k_s, −k_s], [−k_s, k_s + k_t]], k_s = 20 kN/m, k_t = 180 kN/m.
    let v = json(&["modes", "--model", "quarter_car", "--undamped", "--json"]);
    assert_eq!(v["dampers_zeroed"], serde_json::json!(["c_s", "c_t"]));
    let (m_s, m_u, k_s, k_t): (f64, f64, f64, f64) = (400.0, 40.0, 20e3, 180e3);
    let (a, b, c) = (
        m_s * m_u,
        -(m_s * (k_s + k_t) + m_u * k_s),
        k_s * (k_s + k_t) - k_s * k_s,
    );
    let root = (b * b - 4.0 * a * c).sqrt();
    let expected = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
        .map(|w2: f64| w2.sqrt() / (2.0 * std::f64::consts::PI));
    let modes = v["modes"].as_array().unwrap();
    for (m, f) in modes.iter().zip(expected) {
        let got = m["frequency_hz"].as_f64().unwrap();
        assert!((got / f - 1.0).abs() < 1e-9, "{got} vs {f}");
        assert!(m["damping_ratio"].as_f64().unwrap().abs() < 1e-9);
    }
    let text = stdout(&["modes", "--model", "quarter_car", "--undamped"]);
    assert!(
        text.contains("undamped: the dampers set to 0 (c_s, c_t)") && !text.contains("MARGINAL")
    );
}

#[test]
fn undamped_modes_of_a_model_whose_dampers_must_be_positive() {
    // rajdhani37's dampers are declared > 0 (c_pad among them): the undamped analysis sets them
    // to 0 all the same. The vertical modes then have no damping at all; the creep, which is
    // kept, still damps the wheelsets' lateral modes.
    let v = json(&["modes", "--undamped", "--json"]);
    let zeroed: Vec<&str> = v["dampers_zeroed"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    assert!(
        zeroed.contains(&"c_pad") && zeroed.contains(&"c_bbf_z"),
        "{zeroed:?}"
    );
    let modes = v["modes"].as_array().unwrap();
    let ratio = |m: &serde_json::Value| m["damping_ratio"].as_f64().unwrap();
    let named = |word: &'static str| {
        modes
            .iter()
            .filter(move |m| m["name"].as_str().unwrap().contains(word))
    };
    assert!(named("bounce").count() >= 5);
    for m in named("bounce").chain(named("pitch")) {
        assert!(ratio(m).abs() < 1e-9, "{m}");
    }
    assert!(
        named("wheel axle")
            .any(|m| m["name"].as_str().unwrap().contains("lateral") && ratio(m) > 0.5)
    );
}

#[test]
fn option_mistakes_are_usage_errors_that_say_what_is_wrong() {
    // A negative number is a value that its option's check names, not an unknown flag.
    let e = usage_error(&["ride", "--fmin", "-1"]);
    assert!(e.contains("must be a positive number, not -1"), "{e}");
    // So is a negative quantity with its unit, and an objective that starts with a sign.
    let e = usage_error(&["ride", "--speed", "-36m/s"]);
    assert!(e.contains("a speed must be positive, not `-36m/s`"), "{e}");
    let e = usage_error(&["modes", "--speeds", "-10:100:10"]);
    assert!(e.contains("a speed must be positive, not `-10`"), "{e}");
    let e = usage_error(&[
        "optimise",
        "--params",
        "k_bbf_y",
        "--objective",
        "-1*wz:body_lateral",
    ]);
    assert!(
        !e.contains("unexpected argument") && e.contains("-1*wz:body_lateral"),
        "{e}"
    );
    // A missing argument is named; a misspelt one gets clap's tip.
    let e = usage_error(&["fit", "--params", "c_bbf_z"]);
    assert!(e.contains("not provided: --measured <FILE>"), "{e}");
    let e = usage_error(&["ride", "--pointz", "100"]);
    assert!(
        e.contains("tip: a similar argument exists: '--points'"),
        "{e}"
    );
    // A number that is not one, in words, not the Rust parser's.
    let e = usage_error(&["ride", "--points", "12x"]);
    assert!(
        e.contains("'12x' for '--points <N>': not a whole number"),
        "{e}"
    );
    // Bare `railride` is a usage error that shows the usage.
    let out = crate::support::cli::railride(&[]);
    let help = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        help.contains("Usage: railride <COMMAND>") && help.contains("ride"),
        "{help}"
    );
    // A record too short for its figures is the command line's, not a failed analysis.
    let e = usage_error(&["simulate", "--duration", "0.5"]);
    assert!(
        e.contains("too short for the 1-s running rms; give a longer --duration"),
        "{e}"
    );
    let dir = scratch_dir("short_window");
    std::fs::create_dir_all(&dir).unwrap();
    let record = dir.join("record.csv");
    let rows: String = (0..2000)
        .map(|i| format!("{},{}\n", i as f64 / 100.0, (i as f64 * 0.3).sin()))
        .collect();
    std::fs::write(&record, format!("time,z\n{rows}")).unwrap();
    let file = record.to_str().unwrap();
    let e = usage_error(&["measured", file, "--start", "10", "--end", "10.5"]);
    assert!(
        e.contains("give a longer record or a wider --start/--end"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn matrix_entries_read_back_exactly_without_runs_of_zeros() {
    let text = stdout(&["matrices", "--model", "one_dof", "--set", "m=1e150"]);
    assert!(text.contains("M[z, z] = 1e150"), "{text}");
    assert!(text.contains("static_load[z] = 9.81e150"), "{text}");
    assert!(!text.contains("0000000000"), "{text}");
    let text = stdout(&["matrices", "--model", "one_dof", "--set", "k=12345.678"]);
    assert!(text.contains("K[z, z] = 12345.678"), "{text}");
}
