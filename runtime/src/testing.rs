//! Assertions the unit tests of several modules share.

/// Asserts |a − b| ≤ rel·|b|.
pub fn assert_rel(a: f64, b: f64, rel: f64) {
    assert!(
        (a - b).abs() <= rel * b.abs(),
        "{a:e} differs from {b:e} by more than {rel} relative"
    );
}

/// Asserts that `actual` rounds to `printed` in its last printed digit: |actual − printed| is at
/// most half a unit there (with a hair of slack for the decimal-to-binary conversion).
pub fn assert_printed(actual: f64, printed: &str) {
    let expected: f64 = printed.parse().unwrap();
    let (mantissa, exponent) = match printed.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (printed, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len() as i32);
    let tolerance = 0.5 * 10f64.powi(exponent - decimals) + 1e-12 * expected.abs();
    assert!(
        (actual - expected).abs() <= tolerance,
        "{actual:e} does not round to {printed}"
    );
}
