//! The channels of an acceleration record, simulated or measured, and what a ride engineer reads
//! from them: the direction each is judged in (x and y horizontal, z vertical, a model output's
//! name its own), the model output each one is (by its name, or y and z as the lateral and
//! vertical outputs of an output place), every channel's figures, and the EN 12299 mean comfort
//! of the x, y and z channels and of each output place whose outputs are channels.

use std::ops::Range;

use crate::comfort::Weighting;
use crate::model::{Direction, ModelInfo, PlaceInfo};
use crate::signal::{self, ChannelFigures, ComfortBlock, SignalError};

/// One channel of a record: its name (`x`, `y`, `z` or a model output's) and uniform samples,
/// m/s².
#[derive(Clone, Copy, Debug)]
pub struct Channel<'a> {
    pub name: &'a str,
    pub samples: &'a [f64],
}

/// The direction whose figures a channel takes: x and y horizontal (ISO 2631-1 Wd, Sperling's
/// and the 8-hour boundary's lateral curves), z vertical, an output of `info` its own, any other
/// name vertical.
pub fn direction(name: &str, info: &ModelInfo) -> Direction {
    match name {
        "z" => Direction::Vertical,
        "x" | "y" => Direction::Lateral,
        _ => info
            .output_index(name)
            .map_or(Direction::Vertical, |o| info.outputs[o].direction),
    }
}

/// The output of `info` that a channel is: the output of its name, or for `y` and `z` the
/// lateral and vertical output of `place`; `x` is none (the models have no longitudinal
/// output).
pub fn output_of(name: &str, info: &ModelInfo, place: Option<&PlaceInfo>) -> Option<usize> {
    match name {
        "y" => place.and_then(|p| info.place_output(p, Direction::Lateral)),
        "z" => place.and_then(|p| info.place_output(p, Direction::Vertical)),
        "x" => None,
        name => info.output_index(name),
    }
}

/// Whether a channel's samples move: not all zero, nor all equal to the rounding of the
/// largest (a sensor not connected, a constant column, has no spectrum and no figures).
pub fn moves(samples: &[f64]) -> bool {
    let scale = samples.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let first = samples.first().copied().unwrap_or(0.0);
    scale > 0.0 && samples.iter().any(|v| ((v - first) / scale).abs() > 1e-12)
}

/// A record's figures: each channel's, and the EN 12299 mean comfort of its x, y, z channels and
/// of the output places of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordFigures {
    /// (name, direction, figures) of each channel, in the record's order.
    pub channels: Vec<(String, Direction, ChannelFigures)>,
    /// The channels that do not move (every sample equal), left out.
    pub dead: Vec<String>,
    /// `None` without both a y and a z channel, or for a record shorter than one 5-s value.
    pub comfort: Option<Vec<ComfortBlock>>,
    /// The mean comfort of each output place of the model whose lateral and vertical outputs
    /// are both channels of the record (a record of `simulate`'s, or named so).
    pub places: Vec<(&'static str, Vec<ComfortBlock>)>,
}

/// The figures of the `channels` of a record at `rate` Hz, whose names may be outputs of
/// `info`, with Welch segments of `segment` samples, over the `pieces` of the samples between
/// the record's gaps (one piece, the whole, for a record without).
pub fn analyse(
    channels: &[Channel],
    pieces: &[Range<usize>],
    rate: f64,
    info: &ModelInfo,
    segment: usize,
) -> Result<RecordFigures, SignalError> {
    // A channel that does not move (a sensor not connected, a constant column) has no
    // figures; it is named, and the others are analysed.
    let (channels, dead): (Vec<Channel>, Vec<Channel>) =
        channels.iter().partition(|c| moves(c.samples));
    if channels.is_empty() {
        return Err(SignalError::Dead {
            channels: dead.iter().map(|c| c.name.to_string()).collect(),
        });
    }
    let figures = channels
        .iter()
        .map(|c| {
            let d = direction(c.name, info);
            signal::channel_figures(c.samples, pieces, rate, d, segment)
                .map(|f| (c.name.to_string(), d, f))
        })
        .collect::<Result<_, _>>()?;
    let find = |name: &str| channels.iter().find(|c| c.name == name);
    let weighted = |name: &str, weighting: Weighting| {
        find(name)
            .map(|c| signal::weighted_pieces(c.samples, pieces, rate, weighting))
            .transpose()
    };
    // A record shorter than one 5-s value has no mean comfort; the other figures stand.
    let short = |r: Result<Vec<ComfortBlock>, SignalError>| match r {
        Err(SignalError::TooShort { .. }) => Ok(None),
        r => r.map(Some),
    };
    let comfort = match (weighted("y", Weighting::Wd)?, weighted("z", Weighting::Wb)?) {
        (Some(y), Some(z)) => {
            let x = weighted("x", Weighting::Wd)?;
            short(signal::mean_comfort(x.as_deref(), &y, &z, rate))?
        }
        _ => None,
    };
    let mut places = Vec::new();
    for place in info.declarations.places {
        let of = |direction| {
            info.place_output(place, direction)
                .and_then(|o| find(info.outputs[o].name))
        };
        if let (Some(y), Some(z)) = (of(Direction::Lateral), of(Direction::Vertical)) {
            let y = signal::weighted_pieces(y.samples, pieces, rate, Weighting::Wd)?;
            let z = signal::weighted_pieces(z.samples, pieces, rate, Weighting::Wb)?;
            if let Some(blocks) = short(signal::mean_comfort(None, &y, &z, rate))? {
                places.push((place.name, blocks));
            }
        }
    }
    Ok(RecordFigures {
        channels: figures,
        dead: dead.iter().map(|c| c.name.to_string()).collect(),
        comfort,
        places,
    })
}
