//! Benchmark of `railride report` as a whole process on rajdhani37, beside its baseline in the
//! same run: `ride`, `modes` and `sensitivity --group secondary` run one after another, each a
//! process of its own; then the same with a 300-s measured record, beside the baseline and a
//! `compare` of that record. Run with `cargo bench --bench report` (the release binary).

use std::path::Path;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

#[path = "../tests/integration/support/cli.rs"]
mod cli;

/// Runs railride with `args`, which must succeed.
fn railride(args: &[&str]) {
    cli::stdout(args);
}

fn main() {
    let dir = std::env::temp_dir().join(format!("railride-bench-report-{}", std::process::id()));
    let (run, page) = (dir.join("run"), dir.join("page"));
    let page = page.to_str().unwrap();
    railride(&[
        "simulate",
        "--duration",
        "300",
        "--out",
        run.to_str().unwrap(),
    ]);
    let record = run.join("acceleration.csv");
    let record = record.to_str().unwrap();
    let baseline = || {
        railride(&["ride"]);
        railride(&["modes"]);
        railride(&["sensitivity", "--group", "secondary"]);
    };
    let (report, report_median) = time(5, || railride(&["report", "--out", page]));
    let size = std::fs::metadata(Path::new(page).join("index.html"))
        .unwrap()
        .len();
    let (three, _) = time(5, baseline);
    let (measured, measured_median) = time(5, || {
        railride(&["report", "--measured", record, "--out", page])
    });
    let measured_size = std::fs::metadata(Path::new(page).join("index.html"))
        .unwrap()
        .len();
    let (four, _) = time(5, || {
        baseline();
        railride(&["compare", "--measured", record]);
    });
    std::fs::remove_dir_all(&dir).unwrap();
    println!("rajdhani37, whole processes:");
    println!(
        "report:                                       min {:.0} ms, median {:.0} ms, {:.0} kB",
        ms(report),
        ms(report_median),
        size as f64 / 1e3
    );
    println!(
        "baseline, ride + modes + sensitivity --group secondary: min {:.0} ms",
        ms(three)
    );
    println!(
        "report --measured (300 s at 200 Hz):          min {:.0} ms, median {:.0} ms, {:.0} kB",
        ms(measured),
        ms(measured_median),
        measured_size as f64 / 1e3
    );
    println!(
        "baseline and compare --measured:              min {:.0} ms",
        ms(four)
    );
}
