//! Comfort along the car: the figures of the outputs a model places along the vehicle
//! (`output NAME DIRECTION at X = …`), one station per place, front first, as a table, as JSON
//! (`along_car`) and as charts against the position (`along_car_wz.svg`, `along_car_aw.svg`,
//! `along_car_nmv.svg`). `ride`, `simulate` and `report` show the same stations, each with its
//! own figures: the PSD's in `ride`, the record's in `simulate`.
//!
//! A station is a place whose outputs have a position (a place is one point, which the model
//! language checks), or an output with a position that belongs to no place. Positions are
//! expressions of the parameters, evaluated at the run's values ([`Model::places`]): a longer
//! car body moves its end stations.
//!
//! [`Model::places`]: railride::runtime::Model::places

use std::fmt;

use railride::runtime::{Direction, ModelInfo, Places};
use serde::Serialize;

use crate::charts::{self, Series, Style};
use crate::deliver::File;
use crate::failure::Failure;

/// One output's figures at a station.
#[derive(Clone, Debug, Serialize)]
pub struct Reading {
    pub output: &'static str,
    pub sperling_wz: f64,
    /// ISO 2631-1 frequency-weighted rms acceleration, m/s².
    pub iso2631_weighted_rms: f64,
}

/// One point along the car and its figures.
#[derive(Clone, Debug, Serialize)]
pub struct Station {
    /// Forward along the vehicle, m.
    pub x_m: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub place: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vertical: Option<Reading>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lateral: Option<Reading>,
    /// EN 12299 N_MV of the place (`ride`: its estimate from the PSD).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub n_mv: Option<f64>,
    /// The longest body the model file places over the station (the car body, not the bogie
    /// under a pivot): the charts join stations of one body and leave the gap between two
    /// coaches open. `None` where no sized body covers it.
    #[serde(skip)]
    pub body: Option<&'static str>,
}

/// The stations of `info`, front first, where `places` puts them. `figures(output)` gives an
/// output's Sperling Wz and ISO 2631 a_w (m/s²), `None` for an output without figures (one the
/// track does not reach); `n_mv(place)` the place's N_MV.
pub fn stations(
    info: &ModelInfo,
    places: &Places,
    figures: impl Fn(usize) -> Option<(f64, f64)>,
    n_mv: impl Fn(&str) -> Option<f64>,
) -> Vec<Station> {
    let reading = |o: usize| {
        figures(o).map(|(wz, aw)| Reading {
            output: info.outputs[o].name,
            sperling_wz: wz,
            iso2631_weighted_rms: aw,
        })
    };
    // The longest sized body whose length covers x.
    let body = |x: f64| {
        places
            .bodies
            .iter()
            .filter_map(|b| Some((b.body, b.size?[0], b.centre[0])))
            .filter(|&(_, length, centre)| (x - centre).abs() <= 0.5 * length + 1e-9)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(name, _, _)| name)
    };
    let mut stations = Vec::new();
    let mut placed = vec![false; info.outputs.len()];
    for p in info.declarations.places {
        let Some(x) = p.outputs.iter().find_map(|&o| places.outputs[o]) else {
            continue;
        };
        let mut station = Station {
            x_m: x,
            place: Some(p.name),
            vertical: None,
            lateral: None,
            n_mv: n_mv(p.name),
            body: body(x),
        };
        for &o in p.outputs {
            placed[o] = true;
            match info.outputs[o].direction {
                Direction::Vertical => station.vertical = reading(o),
                Direction::Lateral => station.lateral = reading(o),
            }
        }
        stations.push(station);
    }
    for (o, output) in info.outputs.iter().enumerate() {
        let Some(x) = places.outputs[o].filter(|_| !placed[o]) else {
            continue;
        };
        let (vertical, lateral) = match output.direction {
            Direction::Vertical => (reading(o), None),
            Direction::Lateral => (None, reading(o)),
        };
        stations.push(Station {
            x_m: x,
            place: None,
            vertical,
            lateral,
            n_mv: None,
            body: body(x),
        });
    }
    stations.sort_by(|a, b| b.x_m.total_cmp(&a.x_m));
    stations
}

/// The table of `stations` under `heading`; nothing where there are no stations.
pub fn write_table(
    f: &mut fmt::Formatter<'_>,
    heading: &str,
    n_mv: &str,
    stations: &[Station],
) -> fmt::Result {
    if stations.is_empty() {
        return Ok(());
    }
    writeln!(
        f,
        "\n{heading} (x forward, m; Wz Sperling, a_w ISO 2631-1 m/s²):"
    )?;
    let width = stations
        .iter()
        .map(|s| s.place.map_or(1, str::len))
        .max()
        .unwrap_or(1)
        .max("place".len());
    writeln!(
        f,
        "  {:>7}  {:<width$}  {:>11}  {:>10}  {:>10}  {:>11}  {:>6}",
        "x, m", "place", "vertical Wz", "a_w", "lateral Wz", "a_w", n_mv
    )?;
    let cell = |r: &Option<Reading>| match r {
        Some(r) => (
            format!("{:.2}", r.sperling_wz),
            format!("{:.4}", r.iso2631_weighted_rms),
        ),
        None => ("—".to_string(), "—".to_string()),
    };
    for s in stations {
        let (vw, va) = cell(&s.vertical);
        let (lw, la) = cell(&s.lateral);
        let n = s.n_mv.map_or("—".to_string(), |n| format!("{n:.2}"));
        writeln!(
            f,
            "  {:>7.2}  {:<width$}  {vw:>11}  {va:>10}  {lw:>10}  {la:>11}  {n:>6}",
            s.x_m,
            s.place.unwrap_or("—"),
        )?;
    }
    Ok(())
}

/// The charts of `stations` against the position: Wz, a_w and N_MV, each direction one
/// series, each chart only where its points have two positions at least (a station without a
/// figure, such as one the track does not reach, has no point). `title` marks an unstable
/// run's titles.
pub fn charts(
    stations: &[Station],
    title: &dyn Fn(String) -> String,
) -> Result<Vec<File>, Failure> {
    let spread = |series: &[Series]| {
        let mut x = series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0).filter(|x| x.is_finite()));
        x.next().is_some_and(|first| x.any(|x| x != first))
    };
    // The points of `stations`' figures (rear first), a break (NaN) between two stations on
    // different bodies: no line across the gap between two coaches.
    let along = |figure: &dyn Fn(&Station) -> Option<f64>| -> Vec<(f64, f64)> {
        let mut points = Vec::new();
        let mut last: Option<Option<&str>> = None;
        for s in stations.iter().rev() {
            let Some(y) = figure(s) else { continue };
            if last.is_some_and(|body| body.is_some() && s.body.is_some() && body != s.body) {
                points.push((f64::NAN, f64::NAN));
            }
            last = Some(s.body);
            points.push((s.x_m, y));
        }
        points
    };
    let series = |pick: fn(&Reading) -> f64| -> Vec<Series> {
        [
            (
                "vertical",
                (|s: &Station| s.vertical.as_ref()) as fn(&Station) -> Option<&Reading>,
            ),
            ("lateral", |s: &Station| s.lateral.as_ref()),
        ]
        .into_iter()
        .map(|(label, reading)| Series {
            label: label.to_string(),
            points: along(&|s| reading(s).map(pick)),
            style: Style::LineMarkers,
        })
        .filter(|s| !s.points.is_empty())
        .collect()
    };
    let x_label = "position along the car, x forward (m)";
    let mut files = Vec::new();
    for (name, what, y_label, pick) in [
        (
            "along_car_wz.svg",
            "Sperling ride index Wz",
            "Wz (dimensionless)",
            (|r: &Reading| r.sperling_wz) as fn(&Reading) -> f64,
        ),
        (
            "along_car_aw.svg",
            "ISO 2631-1 weighted rms acceleration",
            "a_w (m/s²)",
            |r: &Reading| r.iso2631_weighted_rms,
        ),
    ] {
        let series = series(pick);
        if !spread(&series) {
            continue;
        }
        let chart = charts::linear(
            &title(format!("{what} along the car")),
            x_label,
            y_label,
            &series,
        )?;
        files.push(File::new(name, chart));
    }
    let series = [Series {
        label: "N_MV".to_string(),
        points: along(&|s| s.n_mv),
        style: Style::LineMarkers,
    }];
    if spread(&series) {
        let chart = charts::linear(
            &title("EN 12299 mean comfort N_MV along the car".to_string()),
            x_label,
            "N_MV (dimensionless)",
            &series,
        )?;
        files.push(File::new("along_car_nmv.svg", chart));
    }
    Ok(files)
}
