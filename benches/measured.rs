//! Benchmark of reading a measured record: one hour at 200 Hz with four columns (time, x, y, z;
//! 720 000 rows, 26 MB of text) from a file into uniform channels, the means removed, beside the
//! baseline in the same run: the same file read into four f64 columns by the `csv` crate (no
//! checks, no channels). Run with `cargo bench --bench measured`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

use railride::record::{ReadSettings, read};

fn main() {
    let rows = 720_000;
    let mut text = String::with_capacity(rows * 48);
    text.push_str("time,x,y,z\n");
    for n in 0..rows {
        let t = n as f64 / 200.0;
        text.push_str(&format!(
            "{t:.3},{:.6},{:.6},{:.6}\n",
            0.05 * (1.3 * t).sin(),
            0.3 * (7.1 * t).sin(),
            9.81 + 0.2 * (31.0 * t).sin()
        ));
    }
    let file = std::env::temp_dir().join(format!("railride-bench-{}.csv", std::process::id()));
    std::fs::write(&file, &text).unwrap();
    let (reading, median) = time(5, || {
        let text = std::fs::read_to_string(&file).unwrap();
        let record = read(&text, "bench.csv", &ReadSettings::default()).unwrap();
        assert_eq!(record.channels[0].samples.len(), rows);
        black_box(record);
    });
    let (baseline, _) = time(5, || {
        let mut reader = csv::Reader::from_path(&file).unwrap();
        let mut columns: Vec<Vec<f64>> = (0..4).map(|_| Vec::with_capacity(rows)).collect();
        for row in reader.records() {
            let row = row.unwrap();
            for (column, field) in columns.iter_mut().zip(row.iter()) {
                column.push(field.parse::<f64>().unwrap());
            }
        }
        black_box(columns);
    });
    std::fs::remove_file(&file).unwrap();
    println!(
        "one hour at 200 Hz, 4 columns ({rows} rows, {:.1} MB):",
        text.len() as f64 / 1e6
    );
    println!(
        "railride's reader (file, checks, channels, means removed): min {:.1} ms, median {:.1} ms",
        ms(reading),
        ms(median)
    );
    println!(
        "baseline, the csv crate into four f64 columns:             min {:.1} ms",
        ms(baseline)
    );
}
