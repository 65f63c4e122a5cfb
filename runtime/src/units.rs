//! The units railride's results are read in besides SI: the running speed in km/h, as railway
//! engineers give it. Every conversion between km/h and m/s goes through these two functions,
//! so the factor is written once (the tidy test holds every other file to that).

/// km/h in one m/s.
const KMH_PER_M_S: f64 = 3.6;

/// A speed in m/s, given in km/h.
pub const fn from_kmh(kmh: f64) -> f64 {
    kmh / KMH_PER_M_S
}

/// A speed in km/h, given in m/s.
pub const fn kmh(speed: f64) -> f64 {
    speed * KMH_PER_M_S
}

/// A run's speed in km/h, given in m/s, to 12 significant digits, as a report states the speed
/// it was given: 130 km/h set as 130/3.6 m/s comes back as 130, not as the 130.00000000000003
/// of the product's rounding (a relative change of at most 5e-12). Speeds that were found, not
/// given (a critical speed), keep every digit: [`kmh`].
pub fn kmh_stated(speed: f64) -> f64 {
    let kmh = kmh(speed);
    format!("{kmh:.11e}").parse().unwrap_or(kmh)
}

#[cfg(test)]
mod tests {
    #[test]
    fn one_hundred_and_eight_km_per_hour_are_thirty_metres_a_second() {
        assert_eq!(super::from_kmh(108.0), 30.0);
        assert_eq!(super::kmh(30.0), 108.0);
        assert_eq!(super::kmh(super::from_kmh(160.0)), 160.0);
        assert_eq!(super::kmh_stated(super::from_kmh(130.0)), 130.0);
        assert_eq!(super::kmh_stated(36.11111), 129.999996);
        assert_eq!(super::kmh_stated(super::from_kmh(1e-300)), 1e-300);
    }
}
