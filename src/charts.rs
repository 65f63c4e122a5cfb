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
}

/// One labelled series of (x, y) points.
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

/// Draws `series` on `chart` (lines `width` pixels wide) with their legend, keeping the points
/// that pass `shown`.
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
        let visible = s.points.iter().copied().filter(shown);
        let legend = move |(x, y): (i32, i32)| {
            PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
        };
        let drawn = match s.style {
            Style::Line => chart.draw_series(LineSeries::new(visible, colour.stroke_width(width))),
            Style::Dashed => {
                chart.draw_series(DashedLineSeries::new(visible, 8, 5, colour.stroke_width(2)))
            }
            Style::Markers => {
                chart.draw_series(visible.map(move |p| Circle::new(p, 4, colour.filled())))
            }
        }
        .map_err(|e| anyhow!("{e}"))?;
        drawn.label(s.label.as_str()).legend(legend);
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| anyhow!("{e}"))?;
    Ok(())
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
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d((x.0..x.1).log_scale(), (y.0..y.1).log_scale())
            .map_err(|e| anyhow!("{e}"))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        // A logarithmic axis cannot show a point with a non-positive coordinate.
        draw(&mut chart, series, 2, |&(a, b)| {
            a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite()
        })?;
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
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let mut chart = ChartBuilder::on(&root)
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
        draw(&mut chart, series, 1, |p| {
            p.0.is_finite() && p.1.is_finite()
        })?;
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
