//! The drawing of one mode for the report: each body of the model a rectangle in side view
//! (x, z: bounce and pitch), plan view (x, y: lateral and yaw) and end view (y, z: roll),
//! displaced by the mode's shape at the phase of its largest motion, beside its place at rest.
//!
//! The drawing is generic: the bodies and what each coordinate moves come from the model's
//! coordinates (their body and motion). The bodies are laid out side by side, one slot each, in
//! the order the model declares them: a plain diagram of what moves how, not a scale drawing.

use maud::{Markup, html};
use railride::runtime::modes::Mode;
use railride::runtime::nalgebra::{Complex, DVector};
use railride::runtime::{ModelInfo, Motion};

type Complex64 = Complex<f64>;

/// A body's slot in the diagram, and its box at rest, in drawing units.
const SLOT: f64 = 40.0;
const LENGTH: f64 = 30.0;
const THICKNESS: f64 = 10.0;

/// The largest motion of a mode, drawn as this displacement (drawing units) of a box's end.
const AMPLITUDE: f64 = 9.0;

/// One body and the coordinates that move it, by motion.
struct Body {
    name: &'static str,
    coordinates: Vec<(usize, Motion)>,
}

/// The bodies of `info`, in the order of their first coordinate.
fn bodies(info: &ModelInfo) -> Vec<Body> {
    let mut bodies: Vec<Body> = Vec::new();
    for (i, c) in info.coordinates.iter().enumerate() {
        match bodies.iter_mut().find(|b| b.name == c.body) {
            Some(b) => b.coordinates.push((i, c.motion)),
            None => bodies.push(Body {
                name: c.body,
                coordinates: vec![(i, c.motion)],
            }),
        }
    }
    bodies
}

/// A body's displacement in a mode: translations along x, y, z and rotations about them, in
/// drawing units and radians.
#[derive(Clone, Copy, Default)]
struct Displacement {
    x: f64,
    y: f64,
    z: f64,
    roll: f64,
    pitch: f64,
    yaw: f64,
}

/// The SVG drawing of mode `mode` of the model `info`.
pub fn mode(info: &ModelInfo, mode: &Mode) -> Markup {
    let bodies = bodies(info);
    let shape = in_phase(&mode.shape);
    // A rotation counts by the motion of a box's end, half a length from its centre.
    let half = LENGTH / 2.0;
    let largest = bodies
        .iter()
        .flat_map(|b| b.coordinates.iter())
        .map(|&(i, motion)| match motion {
            Motion::Roll | Motion::Pitch | Motion::Yaw => shape[i].abs() * half,
            _ => shape[i].abs(),
        })
        .fold(0.0, f64::max);
    let scale = if largest > 0.0 {
        AMPLITUDE / largest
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
                    // A rotation moves the box's end by v·half: the angle whose tangent is v.
                    Motion::Roll => d.roll += v.atan(),
                    Motion::Pitch => d.pitch += v.atan(),
                    Motion::Yaw => d.yaw += v.atan(),
                    _ => {}
                }
            }
            d
        })
        .collect();
    let width = SLOT * bodies.len().max(1) as f64;
    let row = 2.6 * SLOT / 2.0;
    let height = 3.0 * row;
    // Each view: (title, the box's centre offset (horizontal, vertical) and angle, degrees
    // counter-clockwise, from a body's displacement).
    type View = fn(&Displacement) -> (f64, f64, f64);
    let views: [(&str, View); 3] = [
        ("side: bounce, pitch", |d| (d.x, d.z, d.pitch.to_degrees())),
        ("plan: lateral, yaw", |d| (d.x, d.y, d.yaw.to_degrees())),
        ("end: lateral, bounce, roll", |d| {
            (-d.y, d.z, d.roll.to_degrees())
        }),
    ];
    html! {
        svg xmlns="http://www.w3.org/2000/svg" viewBox={ "0 0 " (width) " " (height) }
            role="img" aria-label="mode shape drawing" font-family="sans-serif" font-size="5" {
            @for (v, (title, view)) in views.iter().enumerate() {
                @let top = v as f64 * row;
                @let axis = top + row / 2.0 + 3.0;
                text x="2" y=(top + 7.0) fill="#555" { (title) }
                @for (b, (body, d)) in bodies.iter().zip(&displaced).enumerate() {
                    @let centre = (b as f64 + 0.5) * SLOT;
                    @let (dx, dy, angle) = view(d);
                    // End view: a body seen end on is as wide as thick boxes are long.
                    @let (w, h) = if v == 2 { (THICKNESS * 2.0, THICKNESS) } else { (LENGTH, THICKNESS) };
                    rect x=(centre - w / 2.0) y=(axis - h / 2.0) width=(w) height=(h)
                        fill="none" stroke="#bbb" stroke-dasharray="2 1" stroke-width="0.6" {}
                    // SVG's y runs down: an upward displacement is a negative offset, and a
                    // counter-clockwise angle a negative rotation.
                    g transform={ "translate(" (centre + dx) " " (axis - dy) ") rotate(" (-angle) ")" } {
                        rect x=(-w / 2.0) y=(-h / 2.0) width=(w) height=(h)
                            fill="#9cc3e6" fill-opacity="0.7" stroke="#246" stroke-width="0.8" {
                            title { (body.name) }
                        }
                    }
                    @if v == 0 {
                        text x=(centre) y=(top + row - 2.0) text-anchor="middle" fill="#333" font-size="4" { (short(body.name)) }
                    }
                }
            }
        }
    }
}

/// The shape at the phase where its largest component is real and positive, real parts only:
/// the displacement at that instant of the motion.
fn in_phase(shape: &DVector<Complex64>) -> Vec<f64> {
    let largest = shape
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or_default();
    let turn = if largest.norm() > 0.0 {
        largest.conj() / largest.norm()
    } else {
        Complex64::new(1.0, 0.0)
    };
    shape.iter().map(|c| (c * turn).re).collect()
}

/// A body's name short enough for its slot: its last two words ("front bogie frame" → "bogie
/// frame" would lose the "front", so the first letter of the others is kept: "f. bogie frame").
fn short(name: &str) -> String {
    let words: Vec<&str> = name.split_whitespace().collect();
    if name.len() <= 12 || words.len() < 2 {
        return name.to_string();
    }
    let (first, last) = words.split_at(words.len() - 1);
    let initials: Vec<String> = first
        .iter()
        .map(|w| format!("{}.", w.chars().next().unwrap_or(' ')))
        .collect();
    format!("{} {}", initials.join(""), last[0])
}
