//! Measured records against the same signal sampled uniformly: a phone-style record made here
//! (columns x y z dt_ms separated by spaces, gravity on z, steps of 5 ms jittered by ±1 ms,
//! values to 6 significant digits) from a simulated run of rajdhani37, read by
//! `runtime::measured` (resampled to 200 Hz, gravity removed), gives the EN 12299 N_MV and the
//! rms of the uniform 200 Hz record of the same run within 2 %.

use railride::models::rajdhani37;
use railride::record::{ReadSettings, read};
use railride::runtime::comfort::Weighting;
use railride::runtime::signal::{mean_comfort, weighted};
use railride::runtime::simulate::{RunSettings, simulated_ride};
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

/// The value at time `t` (s) of a record sampled at `rate` Hz, by cubic interpolation through
/// its four nearest samples (Catmull–Rom): the phone's sample between the simulation's.
fn at(record: &[f64], rate: f64, t: f64) -> f64 {
    let x = t * rate;
    let i = (x.floor() as usize).clamp(1, record.len() - 3);
    let s = x - i as f64;
    let (p0, p1, p2, p3) = (record[i - 1], record[i], record[i + 1], record[i + 2]);
    p1 + 0.5
        * s
        * (p2 - p0 + s * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + s * (3.0 * (p1 - p2) + p3 - p0)))
}

/// The N_MV of one block from uniform y and z records at `rate` Hz.
fn n_mv(y: &[f64], z: &[f64], rate: f64) -> f64 {
    let y = weighted(y, rate, Weighting::Wd).unwrap();
    let z = weighted(z, rate, Weighting::Wb).unwrap();
    mean_comfort(None, &y, &z, rate).unwrap()[0].n_mv
}

#[test]
fn a_phone_record_gives_the_n_mv_of_the_uniform_one() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let point = OperatingPoint::new(model.clone(), Track::default()).unwrap();
    // The car body at 1 kHz, so that the phone's samples between are interpolated closely.
    let fine = 1000.0;
    let settings = RunSettings {
        rate: fine,
        duration: 300.0,
        ..RunSettings::default()
    };
    let run = simulated_ride(&point, &settings, &mut |_| {}).unwrap();
    let name = |n: &str| {
        let o = model
            .info()
            .outputs
            .iter()
            .position(|o| o.name == n)
            .unwrap();
        &run.response.acceleration[o]
    };
    let (lateral, vertical) = (name("body_lateral"), name("body_vertical"));
    // The uniform record at 200 Hz: every fifth sample.
    let uniform = |r: &[f64]| r.iter().step_by(5).copied().collect::<Vec<f64>>();
    let (y, z) = (uniform(lateral), uniform(vertical));
    let reference = n_mv(&y, &z, 200.0);
    // The phone's record.
    let mut text = String::from("x y z dt_ms\n");
    let mut random = crate::support::random::Random::new(0x2545_f491_4f6c_dd1d);
    let (mut t, mut dt) = (0.0, 0.0);
    let last = (lateral.len() - 4) as f64 / fine;
    while t < last {
        text += &format!(
            "{:.6e} {:.6e} {:.6e} {:.3}\n",
            0.02 * (t * 7.0).sin(),
            at(lateral, fine, t),
            9.81 + at(vertical, fine, t),
            1000.0 * dt
        );
        dt = 0.005 + 0.002 * random.centred();
        t += dt;
    }
    let record = read(&text, "phone.txt", &ReadSettings::default()).unwrap();
    assert_eq!(record.rate, 200.0);
    assert!(record.resampled.unwrap().jitter > 0.15);
    let z_phone = record.channel("z").unwrap();
    assert!(
        (z_phone.offset - 9.81).abs() < 1e-3,
        "gravity {}",
        z_phone.offset
    );
    let y_phone = &record.channel("y").unwrap().samples;
    let phone = n_mv(y_phone, &z_phone.samples, record.rate);
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    println!(
        "N_MV phone {phone:.4}, uniform {reference:.4} ({:+.3} %); rms z {:.5} vs {:.5}, y {:.5} vs {:.5}",
        100.0 * (phone / reference - 1.0),
        rms(&z_phone.samples),
        rms(&z),
        rms(y_phone),
        rms(&y)
    );
    assert!((phone / reference - 1.0).abs() <= 0.02);
    assert!((rms(&z_phone.samples) / rms(&z) - 1.0).abs() <= 0.02);
    assert!((rms(y_phone) / rms(&y) - 1.0).abs() <= 0.02);
}

#[test]
fn a_gap_is_not_filled_in() {
    // 60 s of three sines and a slow wave at 200 Hz, the samples from 25 to 35 s missing: the
    // figures are of the 50 s that exist (the rms within 2 %), the gap is reported, and the
    // Welch segments stay inside the pieces.
    use crate::support::cli::{json, scratch_dir};
    let dir = scratch_dir("gap");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("gap.csv");
    let value = |t: f64| {
        let w = 2.0 * std::f64::consts::PI;
        0.3 * (w * 1.3 * t).sin() + 0.2 * (w * 6.1 * t).sin() + 0.1 * (w * 17.0 * t).cos()
    };
    let mut text = String::from("time,z\n");
    let (mut sum, mut count) = (0.0, 0);
    let mut kept = Vec::new();
    for i in 0..(60 * 200) {
        let t = i as f64 / 200.0;
        if (25.0..35.0).contains(&t) {
            continue;
        }
        text += &format!("{t},{}\n", value(t) + 9.81);
        kept.push(value(t));
        sum += value(t);
        count += 1;
    }
    std::fs::write(&path, text).unwrap();
    let mean = sum / count as f64;
    let rms = (kept.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / count as f64).sqrt();
    let v = json(&["measured", path.to_str().unwrap(), "--json"]);
    let gaps = v["gaps"].as_array().unwrap();
    assert_eq!(gaps.len(), 1, "{v}");
    assert!((gaps[0]["length_s"].as_f64().unwrap() - 10.005).abs() < 1e-9);
    assert!((v["duration_s"].as_f64().unwrap() - 50.0).abs() < 0.01);
    let measured = v["channels"]["z"]["rms"].as_f64().unwrap();
    assert!((measured / rms - 1.0).abs() < 0.02, "{measured} vs {rms}");
    assert!(v["resampled"] == false, "uniform pieces are not resampled");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_dead_channel_is_named_and_the_rest_analysed_and_no_input_is_overwritten() {
    // `measured`, `compare` and `fit` alike (`report`'s measured section shows compare's).
    use crate::support::cli::{json, scratch_dir, simulated_record, stdout, usage_error};
    let dir = scratch_dir("dead");
    std::fs::create_dir_all(&dir).unwrap();
    // x stuck at 0.5 m/s² (a sensor not connected), y and z moving.
    let mut text = String::from("time,x,y,z\n");
    for i in 0..(40 * 200) {
        let t = i as f64 / 200.0;
        let w = 2.0 * std::f64::consts::PI * t;
        text += &format!(
            "{t},0.5,{},{}\n",
            0.1 * (1.1 * w).sin() + 0.05 * (7.0 * w).sin(),
            9.81 + 0.2 * (2.3 * w).sin()
        );
    }
    let path = dir.join("psd.csv");
    std::fs::write(&path, text).unwrap();
    let file = path.to_str().unwrap();
    let v = json(&["measured", file, "--json"]);
    assert_eq!(v["dead_channels"], serde_json::json!(["x"]));
    assert!(v["channels"].get("x").is_none() && v["channels"].get("y").is_some());
    assert!(stdout(&["measured", file]).contains("channel(s) x do not move"));
    // `-` ignores a column.
    let v = json(&["measured", file, "--columns", "time,-,y,z", "--json"]);
    assert_eq!(v["dead_channels"], serde_json::json!([]));
    assert!(v["channels"].get("x").is_none());
    // The record is called psd.csv: writing the report's psd.csv beside it is refused, and
    // the record is left as it was.
    let before = std::fs::read(&path).unwrap();
    let e = usage_error(&["measured", file, "--out", dir.to_str().unwrap()]);
    assert!(e.contains("would overwrite the input"), "{e}");
    assert_eq!(std::fs::read(&path).unwrap(), before);
    // So is writing it over a hard link to the record, under another name.
    let other = dir.join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::hard_link(&path, other.join("psd.csv")).unwrap();
    let linked = other.join("record.csv");
    std::fs::hard_link(&path, &linked).unwrap();
    let e = usage_error(&[
        "measured",
        linked.to_str().unwrap(),
        "--out",
        other.to_str().unwrap(),
    ]);
    assert!(e.contains("would overwrite the input"), "{e}");
    assert_eq!(std::fs::read(&path).unwrap(), before);
    // compare and fit leave a dead output channel out too, name it, and judge the others as
    // a record without that column: here the coach's own record, body_lateral stuck at 0.
    let csv = std::fs::read_to_string(simulated_record(&dir)).unwrap();
    let (mut dead, mut without) = (String::new(), String::new());
    for (i, line) in csv.lines().enumerate() {
        let mut cells: Vec<&str> = line.split(',').collect();
        // Column 2 is body_lateral_m_s2.
        assert!(i > 0 || cells[2] == "body_lateral_m_s2", "{line}");
        if i > 0 {
            cells[2] = "0";
        }
        dead += &(cells.join(",") + "\n");
        cells.remove(2);
        without += &(cells.join(",") + "\n");
    }
    let (dead_file, without_file) = (dir.join("dead.csv"), dir.join("without.csv"));
    std::fs::write(&dead_file, dead).unwrap();
    std::fs::write(&without_file, without).unwrap();
    for command in [&["compare"][..], &["fit", "--params", "c_bbf_z"][..]] {
        let run = |file: &std::path::Path| {
            let mut args = command.to_vec();
            args.extend(["--measured", file.to_str().unwrap(), "--json"]);
            json(&args)
        };
        let (a, b) = (run(&dead_file), run(&without_file));
        assert_eq!(a["dead_channels"], serde_json::json!(["body_lateral"]));
        assert!(b.get("dead_channels").is_none());
        for key in ["outputs", "parameters", "misfit_after"] {
            assert_eq!(a.get(key), b.get(key), "{command:?} {key}");
        }
    }
    // A record too long to hold is refused before anything is allocated.
    let e = usage_error(&["simulate", "--duration", "1e9"]);
    assert!(e.contains("at most 4e7"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_resampled_record_reports_only_the_bands_it_keeps() {
    // Sines of 2, 30 and 40 Hz, sampled at steps of 5 ms jittered by ±1 ms (a phone): the
    // resampling keeps the PSD up to 0.2 × 200 Hz = 40 Hz; each band is either within 2 % of
    // the sine's rms or left out.
    use crate::support::cli::{json, scratch_dir};
    let dir = scratch_dir("resampled_bands");
    std::fs::create_dir_all(&dir).unwrap();
    let amplitudes = [(2.0, 0.3), (30.0, 0.1), (40.0, 0.1)];
    let mut text = String::from("time,z\n");
    let mut random = crate::support::random::Random::new(0x1234_5678_9abc_def1);
    let mut t = 0.0;
    while t < 60.0 {
        let w = 2.0 * std::f64::consts::PI * t;
        let z: f64 = amplitudes.iter().map(|&(f, a)| a * (f * w).sin()).sum();
        text += &format!("{t:.6},{z:.6}\n");
        t += 0.005 + 0.002 * random.centred();
    }
    let path = dir.join("phone.csv");
    std::fs::write(&path, text).unwrap();
    let v = json(&["measured", path.to_str().unwrap(), "--json"]);
    assert_eq!(v["resampled"], true);
    let kept = v["resampling"]["kept_up_to_hz"].as_f64().unwrap();
    let bands = v["channels"]["z"]["bands"].as_array().unwrap();
    for &(f, a) in &amplitudes {
        let band = bands
            .iter()
            .min_by(|x, y| {
                let d = |b: &serde_json::Value| (b["fc_hz"].as_f64().unwrap() / f).ln().abs();
                d(x).total_cmp(&d(y))
            })
            .unwrap();
        let upper = band["fc_hz"].as_f64().unwrap() * 10f64.powf(0.05);
        match band["rms"].as_f64() {
            Some(rms) => {
                assert!(upper <= kept, "{f} Hz reported above {kept} Hz");
                let expected = a / 2f64.sqrt();
                assert!(
                    (rms / expected - 1.0).abs() < 0.02,
                    "{f} Hz: {rms} vs {expected}"
                );
            }
            None => assert!(upper > kept && band["in_range"] == false, "{f} Hz: {band}"),
        }
    }
    // What the figures carry from above the kept band is said: here the 40-Hz sine, a tenth of
    // the mean square, straddles the kept band's edge, so some of it lies above.
    let above = &v["channels"]["z"]["above_kept_band"];
    let share = |key: &str| above[key].as_f64().unwrap();
    let total: f64 = amplitudes.iter().map(|&(_, a)| a * a / 2.0).sum();
    let forty = 0.1f64.powi(2) / 2.0 / total;
    assert!(
        share("mean_square") > 0.2 * forty && share("mean_square") < forty,
        "{above}"
    );
    // Both weightings fall above 20 Hz: less of the weighted figures lies above.
    assert!(share("weighted") < share("mean_square") && share("sperling") < share("mean_square"));
    let text = crate::support::cli::stdout(&["measured", path.to_str().unwrap()]);
    assert!(
        text.contains("above 40.0 Hz lie z ") && text.contains("not as measured"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn messages_name_channels_in_words() {
    use crate::support::cli::{scratch_dir, usage_error};
    let dir = scratch_dir("two_z");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("two_z.csv");
    std::fs::write(&path, "time,z,z\n0,1,2\n0.01,1,2\n").unwrap();
    let e = usage_error(&["measured", path.to_str().unwrap()]);
    assert!(
        e.contains("two columns are channel z:") && !e.contains("Channel("),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn headers_with_units_and_quotes_are_read_and_absurd_values_named() {
    use crate::support::cli::{json, scratch_dir, usage_error};
    let dir = scratch_dir("headers");
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = String::from("time (s),\"z [m/s^2]\"\n");
    let mut big = String::from("time,z\n");
    for i in 0..400 {
        let t = i as f64 / 100.0;
        let z = (2.0 * std::f64::consts::PI * 3.0 * t).sin();
        text += &format!("{t},{z}\n");
        big += &format!("{t},{}\n", if i == 100 { 1e200 } else { z });
    }
    let with_units = dir.join("units.csv");
    std::fs::write(&with_units, text).unwrap();
    let v = json(&["measured", with_units.to_str().unwrap(), "--json"]);
    assert_eq!(v["samples"], 400);
    let absurd = dir.join("big.csv");
    std::fs::write(&absurd, big).unwrap();
    // Line 102: the header, then the 101st row.
    let e = usage_error(&["measured", absurd.to_str().unwrap()]);
    assert!(e.contains("big.csv:102: column z is 1e200"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_rate_asked_on_purpose_is_resampled_to_not_relabelled() {
    use crate::support::cli::{json, scratch_dir};
    let dir = scratch_dir("rate_asked");
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = String::from("time,z\n");
    for i in 0..3000 {
        let t = i as f64 / 100.0;
        text += &format!("{t:.4},{}\n", (2.0 * std::f64::consts::PI * 3.0 * t).sin());
    }
    let path = dir.join("r100.csv");
    std::fs::write(&path, text).unwrap();
    let file = path.to_str().unwrap();
    // 100.05 Hz is 500 ppm from the file's 100 Hz: resampled, 30 s kept as 30 s.
    let v = json(&["measured", file, "--rate", "100.05", "--json"]);
    assert_eq!(v["resampled"], true);
    assert!(
        (v["duration_s"].as_f64().unwrap() - 29.99).abs() < 0.02,
        "{v}"
    );
    // The text says to what and from what: the file's steps are uniform, not irregular.
    let text = crate::support::cli::stdout(&["measured", file, "--rate", "100.05"]);
    assert!(
        text.contains("resampled to 100.05 Hz from its uniform 100 Hz by cubic interpolation"),
        "{text}"
    );
    // The file's own rate is taken as stated.
    let v = json(&["measured", file, "--rate", "100", "--json"]);
    assert_eq!(v["resampled"], false);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A Windows logger's UTF-16 (with and without its byte-order mark), UTF-32 and a Latin-1
/// comment are read, not refused, give the figures of the same record in UTF-8, and are named;
/// a NUL byte left in the text is an error naming its line.
#[test]
fn utf16_utf32_and_latin1_files_are_read_and_named() {
    use crate::support::cli::{json, scratch_dir};
    let dir = scratch_dir("encodings");
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = String::from("time,y,z\n");
    for i in 0..1000 {
        let t = i as f64 / 100.0;
        let y = (2.0 * std::f64::consts::PI * 1.3 * t).sin();
        let z = 9.81 + 0.5 * (2.0 * std::f64::consts::PI * 4.0 * t).cos();
        text += &format!("{t},{y:.6},{z:.6}\n");
    }
    let utf16 = |big: bool| -> Vec<u8> {
        text.encode_utf16()
            .flat_map(|u| {
                if big {
                    u.to_be_bytes()
                } else {
                    u.to_le_bytes()
                }
            })
            .collect()
    };
    let utf32 = |big: bool| -> Vec<u8> {
        text.chars()
            .flat_map(|c| {
                if big {
                    (c as u32).to_be_bytes()
                } else {
                    (c as u32).to_le_bytes()
                }
            })
            .collect()
    };
    let files: [(&str, Vec<u8>, Option<&str>); 8] = [
        ("utf8.csv", text.clone().into_bytes(), None),
        (
            "le32_bom.csv",
            [vec![0xFF, 0xFE, 0, 0], utf32(false)].concat(),
            Some("UTF-32LE"),
        ),
        ("le32.csv", utf32(false), Some("UTF-32LE")),
        ("be32.csv", utf32(true), Some("UTF-32BE")),
        (
            "le_bom.csv",
            [vec![0xFF, 0xFE], utf16(false)].concat(),
            Some("UTF-16LE"),
        ),
        (
            "be_bom.csv",
            [vec![0xFE, 0xFF], utf16(true)].concat(),
            Some("UTF-16BE"),
        ),
        ("le.csv", utf16(false), Some("UTF-16LE")),
        (
            "latin1.csv",
            [
                b"# Messfahrt K\xf6ln, m/s\xb2\n".to_vec(),
                text.clone().into_bytes(),
            ]
            .concat(),
            Some("Latin-1"),
        ),
    ];
    let mut reference = None;
    for (name, bytes, encoding) in files {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let v = json(&["measured", path.to_str().unwrap(), "--json"]);
        assert_eq!(v["encoding"].as_str(), encoding, "{name}");
        let figures = (
            v["channels"]["y"]["rms"].clone(),
            v["channels"]["z"]["rms"].clone(),
        );
        assert_eq!(*reference.get_or_insert(figures.clone()), figures, "{name}");
    }
    // A NUL in the middle of a UTF-8 record: exit 2, naming the file and the line.
    let path = dir.join("nul.csv");
    std::fs::write(&path, text.replacen("0.01,", "0.01\0,", 1)).unwrap();
    let error = crate::support::cli::usage_error(&["measured", path.to_str().unwrap()]);
    assert!(error.contains("nul.csv: line 3: a NUL byte"), "{error}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Two records written one after the other into one file: with --skip-bad, the second's rows
/// (whose time starts again at 0) are skipped, and `measured` says that the file looks
/// concatenated and that the figures are of the first only.
#[test]
fn a_concatenated_file_is_warned_of() {
    use crate::support::cli::{json, scratch_dir, stdout};
    let dir = scratch_dir("concatenated");
    std::fs::create_dir_all(&dir).unwrap();
    let mut one = String::from("time,y,z\n");
    for i in 0..1000 {
        let t = i as f64 / 100.0;
        one += &format!("{t},{:.6},{:.6}\n", (7.0 * t).sin(), (3.0 * t).cos());
    }
    let path = dir.join("two.csv");
    std::fs::write(&path, format!("{one}{one}")).unwrap();
    let file = path.to_str().unwrap();
    let v = json(&["measured", file, "--skip-bad", "--json"]);
    let back = &v["time_went_back"];
    assert_eq!(back["line"], 1003, "{v}");
    assert_eq!(back["rows"], 1000, "{v}");
    assert_eq!(back["looks_concatenated"], true, "{v}");
    let text = stdout(&["measured", file, "--skip-bad"]);
    assert!(
        text.contains("1000 of the 2001 rows read were skipped because their time goes back, from line 1003 on (0 s after 9.99 s)"),
        "{text}"
    );
    // A few rows out of order are bad rows, not another record.
    let shuffled = one.replacen("0.05,", "0.5,", 1);
    std::fs::write(&path, shuffled).unwrap();
    let text = stdout(&["measured", file, "--skip-bad"]);
    assert!(!text.contains("one after the other"), "{text}");
    std::fs::remove_dir_all(&dir).unwrap();
}
