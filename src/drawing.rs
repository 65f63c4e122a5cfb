//! The drawing of one mode, for the report and `modes --out`: each body of the model a rectangle in side view
//! (x, z: bounce and pitch), plan view (x, y: lateral and yaw) and end view (y, z: lateral,
//! bounce and roll), displaced by the mode's shape at the phase of its largest motion, over its
//! outline at rest.
//!
//! The drawing is generic: what each coordinate moves comes from its body and motion, and where
//! the bodies are and how large from their `at (x, y, z) size (l, w, h)` in the model file,
//! evaluated at the run's values (so a longer car body is drawn longer). A body's `bending`
//! coordinates bend it in the side view by the beam shape each declares (`shape free_beam(n)`,
//! dsl.md §4.6), which the generator records as samples along the body from its rear end; a
//! bending coordinate without a shape does not bend the drawing. The
//! end view is drawn twice, for the bodies of the front half and of the rear half, which would
//! otherwise cover each other. A model that places no body gets a plain diagram: its bodies side
//! by side in the order the file declares them, every view a row of equal boxes.

use maud::{Markup, html};
use railride::runtime::modes::Mode;
use railride::runtime::nalgebra::{Complex, DVector};
use railride::runtime::{ModelInfo, Motion, Places};

/// How many of the lowest modes are drawn.
pub const LOWEST: usize = 12;

/// The indices of the modes worth drawing: the lowest [`LOWEST`] and, beyond them, each mode
/// that is mostly a body's bending.
pub fn drawn(info: &ModelInfo, modes: &[Mode]) -> Vec<usize> {
    let bending = |m: &Mode| {
        m.dominant
            .first()
            .is_some_and(|d| info.coordinates[d.coordinate].motion == Motion::Bending)
    };
    (0..modes.len())
        .filter(|&i| i < LOWEST || bending(&modes[i]))
        .collect()
}

/// The side view's axes: x to the right, z up.
const SIDE: [(usize, f64); 2] = [(0, 1.0), (2, 1.0)];

/// The drawing's width, in its own units (the SVG scales to its column).
const WIDTH: f64 = 300.0;

/// The largest motion of a mode is drawn as this fraction of the vehicle's largest extent.
const AMPLITUDE: f64 = 0.06;

/// One body as drawn: its centre and size, m (or slots, for a plain diagram), and the
/// coordinates that move it.
struct Body {
    name: &'static str,
    centre: [f64; 3],
    size: [f64; 3],
    coordinates: Vec<(usize, Motion)>,
}

/// The bodies of `info`, in the order of their first coordinate, at their `places` or, where
/// the model declares none, side by side; and whether they are placed.
fn bodies(info: &ModelInfo, places: &Places) -> (Vec<Body>, bool) {
    let mut bodies: Vec<Body> = Vec::new();
    for (i, c) in info.coordinates.iter().enumerate() {
        match bodies.iter_mut().find(|b| b.name == c.body) {
            Some(b) => b.coordinates.push((i, c.motion)),
            None => bodies.push(Body {
                name: c.body,
                centre: [0.0; 3],
                size: [0.0; 3],
                coordinates: vec![(i, c.motion)],
            }),
        }
    }
    let places = &places.bodies;
    let placed = !places.is_empty();
    let count = bodies.len();
    for (k, b) in bodies.iter_mut().enumerate() {
        match places.iter().find(|p| p.body == b.name) {
            Some(p) => {
                b.centre = p.centre;
                // A body without a size: a small box, a tenth of a metre.
                b.size = p.size.unwrap_or([0.1; 3]);
            }
            None => {
                // Side by side, first on the left: x runs to the right.
                b.centre = [k as f64 - (count as f64 - 1.0) / 2.0, 0.0, 0.0];
                b.size = [0.75, 0.75, 0.3];
            }
        }
    }
    (bodies, placed)
}

/// A body's displacement in a mode: translations along x, y, z (the drawing's units) and the
/// angles of roll, pitch and yaw (rad).
#[derive(Clone, Default)]
struct Displacement {
    x: f64,
    y: f64,
    z: f64,
    roll: f64,
    pitch: f64,
    yaw: f64,
    /// The amplitudes of the body's bending shapes (the drawing's units) and the shapes, as
    /// samples along the body from its rear end.
    bending: Vec<(f64, &'static [f64])>,
}

/// Points along a bent body's outline in the side view.
const BENDING_POINTS: usize = 32;

/// One view: its title, which two axes it shows (0 x, 1 y, 2 z; horizontal, then vertical, each
/// with the sign that puts it right and up on the page), the rotation it shows (counter-
/// clockwise on the page), and which bodies.
struct View {
    title: &'static str,
    axes: [(usize, f64); 2],
    angle: fn(&Displacement) -> f64,
    /// Which bodies the view shows, given the vehicle's middle along x.
    shows: fn(&Body, f64) -> bool,
}

/// The SVG drawing of mode `mode` of the model `info`, its bodies at `places`.
pub fn mode(info: &ModelInfo, places: &Places, mode: &Mode) -> Markup {
    let (bodies, placed) = bodies(info, places);
    let shape = in_phase(&mode.shape);
    // The extents of the vehicle at rest.
    let low = |axis: usize| {
        bodies
            .iter()
            .map(|b| b.centre[axis] - b.size[axis] / 2.0)
            .fold(f64::INFINITY, f64::min)
    };
    let high = |axis: usize| {
        bodies
            .iter()
            .map(|b| b.centre[axis] + b.size[axis] / 2.0)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let extent = (0..3).map(|a| high(a) - low(a)).fold(0.0, f64::max);
    // A rotation counts by the motion of the body's end, half its length along the axis the
    // rotation tilts; a bending by its shape's largest deflection.
    let arm = |b: &Body, i: usize, motion: Motion| match motion {
        Motion::Roll => b.size[1] / 2.0,
        Motion::Pitch | Motion::Yaw => b.size[0] / 2.0,
        Motion::Bending => info.coordinates[i]
            .bending_shape
            .iter()
            .fold(0.0, |m: f64, v| m.max(v.abs())),
        _ => 1.0,
    };
    let shape = &shape;
    let largest = bodies
        .iter()
        .flat_map(|b| {
            b.coordinates
                .iter()
                .map(move |&(i, m)| shape[i].abs() * arm(b, i, m))
        })
        .fold(0.0, f64::max);
    let scale = if largest > 0.0 {
        AMPLITUDE * extent / largest
    } else {
        0.0
    };
    let displaced: Vec<Displacement> = bodies
        .iter()
        .map(|b| {
            let mut d = Displacement::default();
            for &(i, motion) in &b.coordinates {
                let v = shape[i] * scale;
                match motion {
                    Motion::Longitudinal => d.x += v,
                    Motion::Lateral => d.y += v,
                    Motion::Vertical => d.z += v,
                    // Scaled as its end's motion: the angle's tangent is that over the arm.
                    Motion::Roll => d.roll += v.atan(),
                    Motion::Pitch => d.pitch += v.atan(),
                    Motion::Yaw => d.yaw += v.atan(),
                    Motion::Bending if !info.coordinates[i].bending_shape.is_empty() => {
                        d.bending.push((v, info.coordinates[i].bending_shape));
                    }
                    _ => {}
                }
            }
            d
        })
        .collect();
    // Seen from the right-hand side (x to the right, z up), from above (x right, y up) and
    // from ahead (the vehicle's left, +y, on the picture's right, z up). A positive pitch
    // (about y, to the left) lowers the front: clockwise as seen from the right, so its drawn
    // angle is −pitch. A view is drawn where some coordinate moves in it: a quarter car has
    // only the side view.
    let moves = |motions: &[Motion]| {
        bodies
            .iter()
            .any(|b| b.coordinates.iter().any(|(_, m)| motions.contains(m)))
    };
    let (side, plan, end) = (
        moves(&[
            Motion::Vertical,
            Motion::Pitch,
            Motion::Longitudinal,
            Motion::Bending,
        ]),
        moves(&[Motion::Lateral, Motion::Yaw, Motion::Longitudinal]),
        moves(&[Motion::Lateral, Motion::Roll]),
    );
    let mut views = Vec::new();
    if side {
        views.push(View {
            title: if moves(&[Motion::Bending]) {
                "side: bounce, pitch, bending"
            } else {
                "side: bounce, pitch"
            },
            axes: SIDE,
            angle: |d| -d.pitch,
            shows: |_, _| true,
        });
    }
    if plan {
        views.push(View {
            title: "plan: lateral, yaw",
            axes: [(0, 1.0), (1, 1.0)],
            angle: |d| d.yaw,
            shows: |_, _| true,
        });
    }
    if end && placed {
        views.push(View {
            title: "front half, from ahead: roll",
            axes: [(1, 1.0), (2, 1.0)],
            angle: |d| d.roll,
            shows: |b, middle| b.centre[0] >= middle - 1e-9,
        });
        views.push(View {
            title: "rear half, from ahead",
            axes: [(1, 1.0), (2, 1.0)],
            angle: |d| d.roll,
            shows: |b, middle| b.centre[0] <= middle + 1e-9,
        });
    } else if end {
        views.push(View {
            title: "end: lateral, bounce, roll",
            axes: [(0, 1.0), (2, 1.0)],
            angle: |d| d.roll,
            shows: |_, _| true,
        });
    }
    // The views in rows: the two end views side by side, each in half the width. Each view is
    // scaled to fit its panel, with room around it for the motion and its title.
    let span = |axis: usize| high(axis) - low(axis);
    let margin = 1.5 * AMPLITUDE * extent;
    let title = 9.0;
    let mut panels = Vec::new();
    let mut top = 0.0;
    let mut k = 0;
    while k < views.len() {
        let pair = placed && k + 1 < views.len() && views[k].axes == views[k + 1].axes;
        let row: Vec<&View> = views[k..k + if pair { 2 } else { 1 }].iter().collect();
        let width = WIDTH / row.len() as f64;
        let units: Vec<f64> = row
            .iter()
            .map(|v| width / (span(v.axes[0].0) + 2.0 * margin))
            .collect();
        let height = row
            .iter()
            .zip(&units)
            .map(|(v, u)| (span(v.axes[1].0) + 2.0 * margin) * u + title)
            .fold(0.0, f64::max);
        for (c, (view, unit)) in row.iter().zip(units).enumerate() {
            let left = c as f64 * width;
            panels.push((*view, left, top, width, height, unit));
        }
        top += height;
        k += row.len();
    }
    let middle = |axis: usize| (low(axis) + high(axis)) / 2.0;
    html! {
        svg xmlns="http://www.w3.org/2000/svg" viewBox={ "0 0 " (WIDTH) " " (top.ceil()) }
            role="img" aria-label="mode shape drawing" font-family="sans-serif" font-size="7" {
            @for &(view, left, top, width, height, unit) in &panels {
                @let [(ha, hs), (va, vs)] = view.axes;
                // The view's centre, on the page.
                @let (cx, cy) = (left + width / 2.0, top + title + (height - title) / 2.0);
                @let page = |h_m: f64, v_m: f64| (
                    cx + hs * (h_m - middle(ha)) * unit,
                    cy - vs * (v_m - middle(va)) * unit,
                );
                text x=(left + 2.0) y=(top + 8.0) fill="#555" { (view.title) }
                @for (body, d) in bodies.iter().zip(&displaced).filter(|(b, _)| (view.shows)(b, middle(0))) {
                    @let (w, hgt) = (body.size[ha] * unit, body.size[va] * unit);
                    @let (x0, y0) = page(body.centre[ha], body.centre[va]);
                    @let moved = [d.x, d.y, d.z];
                    @let (x1, y1) = page(body.centre[ha] + moved[ha], body.centre[va] + moved[va]);
                    @let angle = (view.angle)(d).to_degrees() * hs * vs;
                    rect x=(x0 - w / 2.0) y=(y0 - hgt / 2.0) width=(w) height=(hgt)
                        fill="none" stroke="#aaa" stroke-dasharray="2 1" stroke-width="0.5" {}
                    // SVG's angles run clockwise on the page, where y runs down.
                    g transform={ "translate(" (x1) " " (y1) ") rotate(" (-angle) ")" } {
                        @if view.axes == SIDE && !d.bending.is_empty() {
                            polygon points=(bent_outline(w, hgt, &d.bending, unit))
                                fill="#9cc3e6" fill-opacity="0.6" stroke="#246" stroke-width="0.7" {
                                title { (body.name) }
                            }
                        } @else {
                            rect x=(-w / 2.0) y=(-hgt / 2.0) width=(w) height=(hgt)
                                fill="#9cc3e6" fill-opacity="0.6" stroke="#246" stroke-width="0.7" {
                                title { (body.name) }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The outline, on the page around its centre, of a body `width` long and `height` high bent
/// by `shapes` (each an amplitude, m of the drawing, × `unit` on the page, and the shape's
/// samples at even steps from the rear end): its top edge from the rear end (left) to the
/// front, then its bottom edge back.
fn bent_outline(width: f64, height: f64, shapes: &[(f64, &[f64])], unit: f64) -> String {
    // A shape between its samples, linearly.
    let at = |samples: &[f64], s: f64| -> f64 {
        let steps = samples.len().saturating_sub(1).max(1);
        let x = s.clamp(0.0, 1.0) * steps as f64;
        let k = (x.floor() as usize).min(steps - 1);
        let t = x - k as f64;
        let next = samples.get(k + 1).copied().unwrap_or(samples[k]);
        samples[k] * (1.0 - t) + next * t
    };
    let deflection = |s: f64| -> f64 {
        shapes
            .iter()
            .map(|(a, samples)| a * at(samples, s))
            .sum::<f64>()
            * unit
    };
    let point = |j: usize, edge: f64| {
        let s = j as f64 / BENDING_POINTS as f64;
        // Up on the page is −y.
        format!("{:.2},{:.2}", (s - 0.5) * width, edge - deflection(s))
    };
    let top = (0..=BENDING_POINTS).map(|j| point(j, -height / 2.0));
    let bottom = (0..=BENDING_POINTS).rev().map(|j| point(j, height / 2.0));
    top.chain(bottom).collect::<Vec<_>>().join(" ")
}

/// The shape at the phase where its largest component is real and positive, real parts only:
/// the displacement at that instant of the motion.
fn in_phase(shape: &DVector<Complex<f64>>) -> Vec<f64> {
    let largest = shape
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or_default();
    let turn = if largest.norm() > 0.0 {
        largest.conj() / largest.norm()
    } else {
        Complex::new(1.0, 0.0)
    };
    shape.iter().map(|c| (c * turn).re).collect()
}
