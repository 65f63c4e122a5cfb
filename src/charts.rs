//! SVG charts of the analyses, drawn with plotters' SVG backend, which writes text as SVG text
//! elements, so no font files are needed: spectra and band values on log–log axes, time
//! histories on linear axes, and tornado charts of a parameter study.

use anyhow::{Context, anyhow};
use plotters::prelude::*;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    /// A reference curve, such as a comfort boundary or a study's base case.
    Dashed,
    /// One marker per point, such as band values.
    Markers,
    /// A line with a marker at each point: a few computed places, such as the stations along
    /// the car, between which the line only guides the eye.
    LineMarkers,
}

/// One labelled series of (x, y) points. A point that is not finite breaks a line there (the
/// gap between two coaches of a train), and is not drawn.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

/// One bar of a tornado chart: the change at the lowest and at the highest step.
#[derive(Clone, Debug)]
pub struct Bar {
    pub label: String,
    pub low: f64,
    pub high: f64,
}

const SIZE: (u32, u32) = (900, 560);

fn color(i: usize) -> RGBColor {
    let c = Palette99::pick(i).to_rgba();
    RGBColor(c.0, c.1, c.2)
}

/// The smallest and largest of `values` that are positive and finite, widened by `margin` on a
/// log scale; `None` when there are none.
fn log_range(values: impl Iterator<Item = f64>, margin: f64) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if hi == 0.0 {
        return None;
    }
    let hi = if hi > lo { hi } else { lo * 10.0 };
    Some((lo / margin, hi * margin))
}

/// Draws `series` on `chart` (lines `width` pixels wide), keeping the points that pass `shown`;
/// a point that is not finite breaks a line.
fn draw<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    series: &[Series],
    width: u32,
    shown: impl Fn(&(f64, f64)) -> bool + Copy,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    for (i, s) in series.iter().enumerate() {
        let colour = color(i);
        let runs = s
            .points
            .split(|p| !(p.0.is_finite() && p.1.is_finite()))
            .map(|run| run.iter().copied().filter(shown).collect::<Vec<_>>());
        for run in runs {
            match s.style {
                Style::Line | Style::LineMarkers => chart
                    .draw_series(LineSeries::new(run.clone(), colour.stroke_width(width)))
                    .map(|_| ()),
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(
                        run.clone(),
                        8,
                        5,
                        colour.stroke_width(2),
                    ))
                    .map(|_| ()),
                Style::Markers => Ok(()),
            }
            .map_err(|e| anyhow!("{e}"))?;
            if matches!(s.style, Style::Markers | Style::LineMarkers) {
                chart
                    .draw_series(run.into_iter().map(|p| Circle::new(p, 4, colour.filled())))
                    .map_err(|e| anyhow!("{e}"))?;
            }
        }
    }
    Ok(())
}

/// The width of a series' entry in the legend, px: its sample, its label in a 14-px sans-serif
/// font (about 7.5 px a character) and the gap after it.
fn legend_entry_width(series: &Series) -> f64 {
    LEGEND_SAMPLE + 7.5 * series.label.chars().count() as f64 + LEGEND_GAP
}

/// Rows of the legend below a chart `SIZE.0` wide: the series' indices in each row.
fn legend_rows(series: &[Series]) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut used = 0.0;
    for (i, s) in series.iter().enumerate() {
        let width = legend_entry_width(s);
        match rows.last_mut() {
            Some(row) if used + width <= f64::from(SIZE.0) - 2.0 * LEGEND_INDENT => row.push(i),
            _ => {
                rows.push(vec![i]);
                used = 0.0;
            }
        }
        used += width;
    }
    rows
}

/// The sample line's length and the gap after an entry of the legend, px.
const LEGEND_SAMPLE: f64 = 34.0;
const LEGEND_GAP: f64 = 24.0;
const LEGEND_INDENT: f64 = 90.0;
const LEGEND_ROW: u32 = 22;

/// The height of the legend of `series` below its chart, px.
fn legend_height(series: &[Series]) -> u32 {
    LEGEND_ROW * legend_rows(series).len() as u32 + 8
}

/// The legend of `series` on `area`, a strip below the chart, so that it never hides data:
/// each series' sample (its colour and style) and label, in rows.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    series: &[Series],
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", 14).into_font();
    for (r, row) in legend_rows(series).iter().enumerate() {
        let y = (LEGEND_ROW * r as u32 + LEGEND_ROW / 2) as i32;
        let mut x = LEGEND_INDENT;
        for &i in row {
            let s = &series[i];
            let colour = color(i);
            let (x0, x1) = (x as i32, (x + LEGEND_SAMPLE - 8.0) as i32);
            let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e}");
            match s.style {
                Style::Dashed => {
                    let middle = (x0 + x1) / 2;
                    for (a, b) in [(x0, middle - 2), (middle + 2, x1)] {
                        area.draw(&PathElement::new(
                            vec![(a, y), (b, y)],
                            colour.stroke_width(2),
                        ))
                        .map_err(err)?;
                    }
                }
                Style::Markers => {}
                Style::Line | Style::LineMarkers => area
                    .draw(&PathElement::new(
                        vec![(x0, y), (x1, y)],
                        colour.stroke_width(2),
                    ))
                    .map_err(err)?,
            }
            if matches!(s.style, Style::Markers | Style::LineMarkers) {
                area.draw(&Circle::new(((x0 + x1) / 2, y), 4, colour.filled()))
                    .map_err(err)?;
            }
            area.draw(&Text::new(
                s.label.clone(),
                (x as i32 + LEGEND_SAMPLE as i32, y - 7),
                font.clone(),
            ))
            .map_err(err)?;
            x += legend_entry_width(s);
        }
    }
    Ok(())
}

/// The grid of a logarithmic axis from `lo` to `hi`: the bold lines and labels at the decades
/// 10ᵏ (and at 2 and 5 × 10ᵏ where the axis spans fewer than two decades, so that it has a few
/// labels), the light ones at the other 2…9 × 10ᵏ, so that a reader reads a value off it.
fn log_grid(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut bold, mut light) = (Vec::new(), Vec::new());
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return (bold, light);
    }
    let few = hi / lo < 100.0;
    for k in lo.log10().floor() as i32..=hi.log10().ceil() as i32 {
        for m in 1..=9 {
            // m/10⁻ᵏ rather than m·10ᵏ for k < 0: the nearest double to 0.3, not 0.30000000000000004.
            let v = if k >= 0 {
                f64::from(m) * 10f64.powi(k)
            } else {
                f64::from(m) / 10f64.powi(-k)
            };
            if v < lo || v > hi {
                continue;
            }
            if m == 1 || (few && (m == 2 || m == 5)) {
                bold.push(v);
            } else {
                light.push(v);
            }
        }
    }
    (bold, light)
}

/// A value of a logarithmic axis as its label: `0.5`, `20`, `1e-3`.
fn log_label(v: &f64) -> String {
    if (1e-3..1e5).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:.0e}")
    }
}

/// A chart of `series` on log–log axes; points with a non-positive coordinate are left out,
/// since a logarithmic axis cannot show them.
pub fn log_log(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> anyhow::Result<String> {
    let points = || series.iter().flat_map(|s| s.points.iter());
    let x = log_range(points().map(|p| p.0), 1.0).context("nothing to plot: no positive x")?;
    let y = log_range(points().map(|p| p.1), 1.5).context("nothing to plot: no positive y")?;
    let (x_bold, x_light) = log_grid(x.0, x.1);
    let (y_bold, y_light) = log_grid(y.0, y.1);
    let mut svg = String::new();
    {
        let size = (SIZE.0, SIZE.1 + legend_height(series));
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let (plot, below) = root.split_vertically(SIZE.1);
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(
                (x.0..x.1)
                    .log_scale()
                    .with_key_points(x_bold)
                    .with_light_points(x_light),
                (y.0..y.1)
                    .log_scale()
                    .with_key_points(y_bold)
                    .with_light_points(y_light),
            )
            .map_err(|e| anyhow!("{e}"))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&log_label)
            .y_label_formatter(&log_label)
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        // A logarithmic axis cannot show a point with a non-positive coordinate.
        draw(&mut chart, series, 2, |&(a, b)| a > 0.0 && b > 0.0)?;
        legend(&below, series)?;
        root.present().map_err(|e| anyhow!("{e}"))?;
    }
    Ok(svg)
}

/// A chart of `series` against time on linear axes (accelerations, cc(t)).
pub fn linear(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> anyhow::Result<String> {
    let points = || {
        series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let (x0, x1) = points().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.0), b.max(p.0))
    });
    let (y0, y1) = points().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.1), b.max(p.1))
    });
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        return Err(anyhow!("nothing to plot: fewer than two times"));
    }
    let pad = ((y1 - y0) * 0.05).max(1e-12);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let mut svg = String::new();
    {
        let size = (SIZE.0, SIZE.1 + legend_height(series));
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let (plot, below) = root.split_vertically(SIZE.1);
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| anyhow!("{e}"))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        draw(&mut chart, series, 1, |_| true)?;
        legend(&below, series)?;
        root.present().map_err(|e| anyhow!("{e}"))?;
    }
    Ok(svg)
}

/// A tornado chart: one horizontal bar per entry from 0 to its `low` (blue) and to its `high`
/// (orange) change, the first entry at the top.
pub fn tornado(title: &str, x_label: &str, bars: &[Bar]) -> anyhow::Result<String> {
    let extent = bars
        .iter()
        .flat_map(|b| [b.low.abs(), b.high.abs()])
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.1;
    let n = bars.len().max(1);
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (SIZE.0, 120 + 28 * n as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let labels: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(110)
            .build_cartesian_2d(-extent..extent, 0.0..n as f64)
            .map_err(|e| anyhow!("{e}"))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_labels(2 * n + 1)
            .y_label_formatter(&|y| {
                // Labels sit at the bar centres, n − i − 0.5 for bar i.
                let slot = n as f64 - y - 0.5;
                let i = slot.round();
                if (slot - i).abs() < 1e-6 && i >= 0.0 {
                    labels.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .disable_y_mesh()
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        let (blue, orange) = (RGBColor(0x1f, 0x77, 0xb4), RGBColor(0xff, 0x7f, 0x0e));
        for (i, b) in bars.iter().enumerate() {
            let top = (n - i) as f64 - 0.15;
            let bottom = (n - i) as f64 - 0.85;
            for (value, colour) in [(b.low, blue), (b.high, orange)] {
                if value.is_finite() {
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(0.0, bottom), (value, top)],
                            colour.mix(0.8).filled(),
                        )))
                        .map_err(|e| anyhow!("{e}"))?;
                }
            }
        }
        root.present().map_err(|e| anyhow!("{e}"))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charts_hold_their_titles_labels_and_series() {
        let series = [
            Series {
                label: "body".into(),
                points: vec![(1.0, 1e-3), (10.0, 1e-4), (20.0, 0.0)],
                style: Style::Line,
            },
            Series {
                label: "limit".into(),
                points: vec![(1.0, 2e-3), (10.0, 2e-4)],
                style: Style::Dashed,
            },
        ];
        let svg = log_log("vertical PSD", "frequency (Hz)", "PSD", &series).unwrap();
        assert!(svg.starts_with("<svg"));
        for text in ["vertical PSD", "frequency (Hz)", "body", "limit"] {
            assert!(svg.contains(text), "no {text}");
        }
        let empty = Series {
            label: "zero".into(),
            points: vec![(1.0, 0.0)],
            style: Style::Markers,
        };
        assert!(log_log("t", "x", "y", &[empty]).is_err());
        let bars = [
            Bar {
                label: "m_c".into(),
                low: 3.0,
                high: -2.0,
            },
            Bar {
                label: "x46".into(),
                low: -0.5,
                high: 1.0,
            },
        ];
        let svg = tornado("ride", "change (%)", &bars).unwrap();
        assert!(svg.contains("m_c") && svg.contains("x46") && svg.contains("<rect"));
    }

    #[test]
    fn a_logarithmic_axis_has_its_light_lines_at_two_to_nine_of_each_decade() {
        let (bold, light) = log_grid(0.5, 100.0);
        assert_eq!(bold, [1.0, 10.0, 100.0]);
        let expected: Vec<f64> = [0.5, 0.6, 0.7, 0.8, 0.9]
            .into_iter()
            .chain((2..=9).map(f64::from))
            .chain((2..=9).map(|m| f64::from(m) * 10.0))
            .collect();
        assert_eq!(light, expected);
        // Fewer than two decades: labels at 1, 2 and 5 of each, the light lines between.
        let (bold, light) = log_grid(1.0, 80.0);
        assert_eq!(bold, [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
        assert_eq!(light.len(), 6 + 5);
        assert_eq!(log_label(&0.3), "0.3");
        assert_eq!(log_label(&1e-6), "1e-6");
    }

    #[test]
    fn the_legend_stands_below_the_data_and_a_line_breaks_where_a_point_is_missing() {
        let line = |points: Vec<(f64, f64)>| Series {
            label: "vertical".into(),
            points,
            style: Style::LineMarkers,
        };
        let joined = line(vec![(0.0, 1.0), (1.0, 2.0), (2.0, 1.5), (3.0, 2.5)]);
        let broken = line(vec![
            (0.0, 1.0),
            (1.0, 2.0),
            (f64::NAN, f64::NAN),
            (2.0, 1.5),
            (3.0, 2.5),
        ]);
        let polylines = |s: &Series| {
            let svg = linear("along", "x (m)", "Wz", std::slice::from_ref(s)).unwrap();
            (
                svg.matches("<polyline").count(),
                svg.matches("<circle").count(),
                svg,
            )
        };
        let (one, markers, svg) = polylines(&joined);
        let (two, _, _) = polylines(&broken);
        assert_eq!(two, one + 1, "the break adds a line");
        // A marker at each point, and one in the legend's sample.
        assert_eq!(markers, 4 + 1);
        // The legend's label is below the chart's own area, off the data.
        let label = svg
            .split("<text")
            .find(|t| t.contains("vertical"))
            .expect("a legend label");
        let y: f64 = label
            .split("y=\"")
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .and_then(|y| y.parse().ok())
            .unwrap();
        assert!(y > f64::from(SIZE.1), "legend at y = {y}");
    }

    #[test]
    fn time_charts_hold_their_series_and_refuse_a_single_time() {
        let series = [Series {
            label: "body_vertical".into(),
            points: (0..100)
                .map(|n| (n as f64 * 0.01, (n as f64).sin()))
                .collect(),
            style: Style::Line,
        }];
        let svg = linear("acceleration", "time (s)", "acceleration (m/s²)", &series).unwrap();
        for text in ["acceleration", "time (s)", "body_vertical"] {
            assert!(svg.contains(text), "no {text}");
        }
        let single = [Series {
            label: "x".into(),
            points: vec![(1.0, 1.0)],
            style: Style::Line,
        }];
        assert!(linear("t", "x", "y", &single).is_err());
    }
}
