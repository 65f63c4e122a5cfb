//! Measured acceleration records read from text: data-logger exports and phone recordings, with
//! comma, semicolon, tab or whitespace between the values, a header line or named columns, a
//! time column in seconds, a column of the time since the previous sample in milliseconds, or a
//! stated rate. A record comes out as uniform samples in m/s² with each channel's mean removed,
//! ready for `runtime::signal`, the same analysis as a simulated record's.
//!
//! - **Separator**: tab if the first line holds one, else semicolon, else comma, else runs of
//!   whitespace. With a semicolon, tab or whitespace separator a decimal comma is read as a
//!   point (`0,125`). Empty lines and lines starting with `#` are skipped.
//! - **Irregular times** (phones, whose steps jitter) are resampled to a uniform rate: the rate
//!   asked, or else 1/median step rounded to the hertz. A record whose steps all lie within
//!   [`UNIFORM`] of their mean is taken as uniform, at 1/mean step, and not resampled. Resampling
//!   is the runtime's ([`runtime::resample`]): cubic Hermite interpolation with the slopes of
//!   the parabola through each sample and its neighbours (exact for parabolas on any spacing);
//!   where the new rate is below 0.99 × the mean rate, the record is first interpolated at its
//!   mean rate and low-passed there by a Hann-windowed sinc at 0.45 × the new rate, so that
//!   nothing above the new Nyquist frequency folds back.
//! - **Offsets**: gravity on a channel and any sensor offset are removed as the channel's mean
//!   over the record after `start`/`end`; the removed means are kept ([`Channel::offset`]). A
//!   slow drift is left to the weightings' 0.4 Hz high-pass and the Welch segments' own means.
//!
//! Nothing is dropped silently: a malformed number, a missing value, a NaN, time that does not
//! increase, all are errors naming the file and line, unless [`ReadSettings::skip_bad`] asks to
//! skip such rows, and then they are counted.

use std::fmt;
use std::str::FromStr;

use runtime::resample;

use crate::table::{Rows, Separator, number};

/// The largest spread of the steps, as a fraction of their mean, of a record taken as uniform:
/// the rounding of times printed to 4 significant digits of a step.
pub const UNIFORM: f64 = 1e-3;

/// How near a stated `--rate` must be to a uniform file's mean rate to be taken as its rate
/// (the times' rounding) rather than a rate to resample to: 10 ppm, far inside any rate a user
/// asks for on purpose (100.05 Hz for a 100 Hz file is 500 ppm).
pub const STATED: f64 = 1e-5;

/// The largest acceleration a record may hold, in the file's unit: far beyond any vehicle's
/// (10⁶ m/s² is 10⁵ g), and far below where its powers in the figures (a⁴ of the VDV) overflow.
pub const MAX_ACCELERATION: f64 = 1e6;

/// The unit of the acceleration columns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Units {
    #[default]
    MetresPerSecondSquared,
    /// Standard gravity, 9.806 65 m/s².
    G,
    MillimetresPerSecondSquared,
}

impl Units {
    /// m/s² per unit.
    pub fn factor(self) -> f64 {
        match self {
            Units::MetresPerSecondSquared => 1.0,
            Units::G => 9.806_65,
            Units::MillimetresPerSecondSquared => 1e-3,
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Units::MetresPerSecondSquared => "m/s2",
            Units::G => "g",
            Units::MillimetresPerSecondSquared => "mm/s2",
        }
    }
}

impl FromStr for Units {
    type Err = String;

    fn from_str(s: &str) -> Result<Units, String> {
        match s {
            "m/s2" | "m/s^2" | "m/s²" => Ok(Units::MetresPerSecondSquared),
            "g" => Ok(Units::G),
            "mm/s2" | "mm/s^2" | "mm/s²" => Ok(Units::MillimetresPerSecondSquared),
            _ => Err(format!("unknown unit `{s}`: m/s2, g or mm/s2")),
        }
    }
}

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What one column of a record holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Column {
    /// The time of the sample, s.
    Time,
    /// The time since the previous sample, ms.
    StepMs,
    /// An acceleration channel: `x` (longitudinal), `y` (lateral), `z` (vertical), or a model
    /// output's name.
    Channel(String),
    /// Not read.
    Ignored,
}

impl Column {
    /// The column a header or `--columns` name means, among the model outputs `outputs`:
    /// `time`, `t`, `time_s`; `dt_ms`; `x`, `ax`, `acc_x`, `a_x`, `accel_x`, `x_m_s2` (and the
    /// same for y and z); an output's name, also with the `_m_s2` of `railride simulate`'s
    /// CSV; `-`. `None` for any other name.
    pub fn named(name: &str, outputs: &[String]) -> Option<Column> {
        // Quotes, and a unit in parentheses or brackets that is the one the column is read in
        // (`time (s)`, `"z [m/s^2]"`), are part of many exports' headers.
        let name = name.trim().trim_matches(|c| c == '"' || c == '\'').trim();
        let (name, unit) = match name.find(['(', '[']) {
            Some(i) if name.ends_with([')', ']']) => {
                (name[..i].trim(), Some(name[i + 1..name.len() - 1].trim()))
            }
            _ => (name, None),
        };
        let column = Column::named_bare(name, outputs)?;
        let fits = match (&column, unit) {
            (_, None) | (Column::Ignored, _) => true,
            (Column::Time, Some(u)) => u == "s",
            (Column::StepMs, Some(u)) => u == "ms",
            (Column::Channel(_), Some(u)) => ["m/s^2", "m/s²", "m/s2", "m s^-2"].contains(&u),
        };
        fits.then_some(column)
    }

    /// [`Column::named`] of a name without quotes or unit.
    fn named_bare(name: &str, outputs: &[String]) -> Option<Column> {
        let lower = name.trim().to_ascii_lowercase();
        let bare = lower.strip_suffix("_m_s2").unwrap_or(&lower);
        match bare {
            "time" | "t" | "time_s" => return Some(Column::Time),
            "dt_ms" => return Some(Column::StepMs),
            "-" => return Some(Column::Ignored),
            _ => {}
        }
        for axis in ["x", "y", "z"] {
            let names = [
                axis.to_string(),
                format!("a{axis}"),
                format!("acc_{axis}"),
                format!("a_{axis}"),
                format!("accel_{axis}"),
            ];
            if names.iter().any(|n| n == bare) {
                return Some(Column::Channel(axis.to_string()));
            }
        }
        let trimmed = name.trim();
        let output = trimmed.strip_suffix("_m_s2").unwrap_or(trimmed);
        outputs
            .iter()
            .find(|o| o.as_str() == output)
            .map(|o| Column::Channel(o.clone()))
    }
}

/// How to read a record.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadSettings {
    /// The columns in order; `None` to read them from the header line.
    pub columns: Option<Vec<Column>>,
    /// The rate, Hz: required without a time column, the rate to resample to with one.
    pub rate: Option<f64>,
    pub units: Units,
    /// The part of the record kept, s, in the record's own times (from 0 without a time column).
    pub start: Option<f64>,
    pub end: Option<f64>,
    /// Skip the rows that would be errors, and count them.
    pub skip_bad: bool,
    /// The model outputs a header may name.
    pub outputs: Vec<String>,
}

/// One channel of a record: uniform samples in m/s², its mean removed.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// `x`, `y`, `z` or a model output's name.
    pub name: String,
    pub samples: Vec<f64>,
    /// The mean removed, m/s² (gravity on a vertical channel).
    pub offset: f64,
}

/// How a record with irregular steps was made uniform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resampling {
    /// The mean rate of the file, Hz, and the largest deviation of a step from the mean step,
    /// as a fraction of it.
    pub mean_rate: f64,
    pub jitter: f64,
    /// The longest step, s: a pause in a phone's record, bridged by the interpolation.
    pub longest_step: f64,
    /// Whether the record was low-passed first, the new rate being below its mean rate.
    pub anti_aliased: bool,
}

/// A gap in a record's times: no samples for `length` s after the one at `after` s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    pub after: f64,
    pub length: f64,
}

/// A step longer than this many median steps is a gap: the record is split there and nothing
/// is invented across it.
pub const GAP_STEPS: f64 = 5.0;

/// A record read from a file, uniform at `rate`.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub rate: f64,
    /// The time of the first kept sample, s.
    pub start: f64,
    pub channels: Vec<Channel>,
    /// The data rows read (after `start`/`end`).
    pub rows: usize,
    /// The lines of the rows skipped by [`ReadSettings::skip_bad`].
    pub skipped: Vec<usize>,
    /// The first row skipped because its time went back, and how many were: records written
    /// one after the other into one file start again at their own time zero.
    pub time_went_back: Option<TimeWentBack>,
    /// `None` where the file was uniform already.
    pub resampled: Option<Resampling>,
    /// The samples of each piece between gaps (one piece, all of them, without gaps), and the
    /// gaps.
    pub pieces: Vec<std::ops::Range<usize>>,
    pub gaps: Vec<Gap>,
    /// The file's encoding where it is not UTF-8 (see [`decode`]); the reader sets it.
    pub encoding: Option<&'static str>,
}

impl Record {
    /// The duration, s.
    pub fn duration(&self) -> f64 {
        self.channels
            .first()
            .map_or(0.0, |c| c.samples.len() as f64)
            / self.rate
    }

    /// The channel named `name`.
    pub fn channel(&self, name: &str) -> Option<&Channel> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// The samples of the longest piece between gaps.
    pub fn longest_piece(&self) -> usize {
        self.pieces.iter().map(|p| p.len()).max().unwrap_or(0)
    }
}

/// Rows that --skip-bad skipped because their time went back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeWentBack {
    /// The first such row's line, its time and the time of the row kept before it, s.
    pub line: usize,
    pub time: f64,
    pub previous: f64,
    /// How many rows were skipped for it, of how many read (kept and skipped).
    pub rows: usize,
    pub of_rows: usize,
}

impl TimeWentBack {
    /// Whether so many rows went back (a tenth of those read or more) that the file is more
    /// likely several records one after the other than one with a few bad times.
    pub fn looks_concatenated(&self) -> bool {
        10 * self.rows >= self.of_rows.max(1)
    }
}

/// The text of a record file's bytes, and the encoding it was read in where that is not UTF-8.
///
/// Loggers and spreadsheets on Windows write UTF-16 (with a byte-order mark, or without one,
/// recognised by the zero bytes of ASCII text), some tools UTF-32, and Latin-1 comments
/// (`# Köln`, `m/s²`); the numbers of a record are ASCII in all of them, so each is read rather
/// than refused, and named. A NUL byte left in the text (a binary file, or another encoding) is
/// an error naming its line.
pub fn decode(bytes: Vec<u8>) -> Result<(String, Option<&'static str>), String> {
    let (text, encoding) = decode_text(bytes)?;
    match text.lines().position(|line| line.contains('\0')) {
        Some(i) => Err(format!(
            "line {}: a NUL byte: the file is not text in UTF-8, UTF-16, UTF-32 or Latin-1{}",
            i + 1,
            encoding.map_or(String::new(), |e| format!(" (read as {e})"))
        )),
        None => Ok((text, encoding)),
    }
}

fn decode_text(bytes: Vec<u8>) -> Result<(String, Option<&'static str>), String> {
    let invalid = |name: &str| format!("the file starts as {name} but is not valid {name}");
    let utf16 = |big: bool, bytes: &[u8]| {
        let name = if big { "UTF-16BE" } else { "UTF-16LE" };
        let units: Vec<u16> = bytes
            .chunks(2)
            .map(|c| {
                let pair = [c[0], *c.get(1).unwrap_or(&0)];
                if big {
                    u16::from_be_bytes(pair)
                } else {
                    u16::from_le_bytes(pair)
                }
            })
            .collect();
        String::from_utf16(&units)
            .map(|text| (text, Some(name)))
            .map_err(|_| invalid(name))
    };
    let utf32 = |big: bool, bytes: &[u8]| {
        let name = if big { "UTF-32BE" } else { "UTF-32LE" };
        bytes
            .chunks(4)
            .map(|c| {
                let mut quad = [0; 4];
                quad[..c.len()].copy_from_slice(c);
                let unit = if big {
                    u32::from_be_bytes(quad)
                } else {
                    u32::from_le_bytes(quad)
                };
                char::from_u32(unit)
            })
            .collect::<Option<String>>()
            .map(|text| (text, Some(name)))
            .ok_or_else(|| invalid(name))
    };
    // A UTF-8 file, the usual case, becomes the text without a copy.
    let bytes = match String::from_utf8(bytes) {
        // NUL is valid UTF-8: UTF-16 and UTF-32 without a mark pass as UTF-8 but for their zero
        // bytes.
        Ok(text) if zero_bytes(text.as_bytes()).is_none() => return Ok((text, None)),
        Ok(text) => text.into_bytes(),
        Err(e) => e.into_bytes(),
    };
    // UTF-32LE's mark starts as UTF-16LE's.
    if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE, 0, 0]) {
        return utf32(false, rest);
    }
    if let Some(rest) = bytes.strip_prefix(&[0, 0, 0xFE, 0xFF]) {
        return utf32(true, rest);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE]) {
        return utf16(false, rest);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFE, 0xFF]) {
        return utf16(true, rest);
    }
    match zero_bytes(&bytes) {
        Some(Unmarked::Utf32 { big }) => utf32(big, &bytes),
        Some(Unmarked::Utf16 { big }) => utf16(big, &bytes),
        // Every byte is a Latin-1 character.
        None => Ok((bytes.iter().map(|&b| b as char).collect(), Some("Latin-1"))),
    }
}

/// An encoding of ASCII text without a byte-order mark, told by its zero bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Unmarked {
    Utf16 { big: bool },
    Utf32 { big: bool },
}

/// ASCII in UTF-32 or UTF-16 without a mark: three bytes of every four of the start zero (the
/// last three little-endian, the first three big-endian), or every other byte (the odd ones
/// little-endian, the even ones big-endian).
fn zero_bytes(bytes: &[u8]) -> Option<Unmarked> {
    let head = &bytes[..bytes.len().min(64) & !3];
    if head.len() < 8 {
        return None;
    }
    let zero = |offsets: &[usize]| {
        head.chunks(4)
            .all(|quad| offsets.iter().all(|&i| quad[i] == 0))
    };
    if zero(&[1, 2, 3]) {
        Some(Unmarked::Utf32 { big: false })
    } else if zero(&[0, 1, 2]) {
        Some(Unmarked::Utf32 { big: true })
    } else if zero(&[1, 3]) {
        Some(Unmarked::Utf16 { big: false })
    } else if zero(&[0, 2]) {
        Some(Unmarked::Utf16 { big: true })
    } else {
        None
    }
}

/// Why a record could not be read; every variant names the file, and the line where there is
/// one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RecordError {
    #[error("{file}: no data lines")]
    Empty { file: String },
    #[error(
        "{file}:{line}: column `{name}` is not known: name the columns time, t or time_s (in s; `time (s)` too); dt_ms (ms since the previous sample); x, y, z (or ax, acc_x, …, in m/s², or in g with --units g); a model output; or - to ignore one, in the header or with --columns"
    )]
    UnknownColumn {
        file: String,
        line: usize,
        name: String,
    },
    #[error(
        "{file}:{line}: the first line holds numbers, not column names: say what the columns are with --columns, e.g. --columns time,x,y,z (time s, dt_ms, x, y, z, a model output, -)"
    )]
    NoHeader { file: String, line: usize },
    #[error("{file}: {what}")]
    BadColumns { file: String, what: String },
    #[error("{file}:{line}: {found} values, but the columns name {expected}")]
    MissingColumn {
        file: String,
        line: usize,
        expected: usize,
        found: usize,
    },
    #[error("{file}:{line}: `{text}` in column {column} is not a number")]
    BadNumber {
        file: String,
        line: usize,
        column: String,
        text: String,
    },
    #[error("{file}:{line}: column {column} is {value}, not a finite value")]
    NotFinite {
        file: String,
        line: usize,
        column: String,
        value: f64,
    },
    #[error(
        "{file}:{line}: column {column} is {value:e}, beyond any acceleration of a ride record (at most {MAX_ACCELERATION:e} in the file's unit)"
    )]
    TooLarge {
        file: String,
        line: usize,
        column: String,
        value: f64,
    },
    #[error("{file}:{line}: the time {time} s does not follow {previous} s: time must increase")]
    TimeBackwards {
        file: String,
        line: usize,
        previous: f64,
        time: f64,
    },
    #[error(
        "{file}: the record has no time column (time or dt_ms): give its sampling rate with --rate"
    )]
    NoRate { file: String },
    #[error("{file}: the rate must be a positive number of hertz, not {rate}")]
    BadRate { file: String, rate: f64 },
    #[error("{file}: {rows} samples{within}: at least 8 are needed")]
    TooShort {
        file: String,
        rows: usize,
        /// Where they lie, or that the --start/--end window is empty.
        within: String,
    },
}

/// Reads the record `text` of the file `file` (named in errors), as `settings` say.
pub fn read(text: &str, file: &str, settings: &ReadSettings) -> Result<Record, RecordError> {
    let file_name = || file.to_string();
    // A byte-order mark (spreadsheet and phone exports) is not part of the first name.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .ok_or(RecordError::Empty { file: file_name() })?;
    let separator = Separator::of(first);
    let prepared = separator.prepare(text);
    let mut rows = Rows::new(&prepared, separator);
    let Some((first_line, count)) = rows.next() else {
        return Err(RecordError::Empty { file: file_name() });
    };
    let first: Vec<String> = (0..count).map(|j| rows.field(j).to_string()).collect();
    // Without --columns a line with a name in it is the header; with them, only a line of
    // names, so that a malformed first data row is reported, not dropped.
    let is_header = if settings.columns.is_some() {
        first.iter().all(|f| number(f).is_none())
    } else {
        first.iter().any(|f| number(f).is_none())
    };
    let columns = match (&settings.columns, is_header) {
        (Some(columns), _) => columns.clone(),
        (None, true) => first
            .iter()
            .map(|name| {
                Column::named(name, &settings.outputs).ok_or_else(|| RecordError::UnknownColumn {
                    file: file_name(),
                    line: first_line,
                    name: name.to_string(),
                })
            })
            .collect::<Result<_, _>>()?,
        (None, false) => {
            return Err(RecordError::NoHeader {
                file: file_name(),
                line: first_line,
            });
        }
    };
    let (time, step, names) = check_columns(&columns).map_err(|what| RecordError::BadColumns {
        file: file_name(),
        what,
    })?;
    if let Some(rate) = settings.rate
        && !(rate.is_finite() && rate > 0.0)
    {
        return Err(RecordError::BadRate {
            file: file_name(),
            rate,
        });
    }
    if time.is_none() && step.is_none() && settings.rate.is_none() {
        return Err(RecordError::NoRate { file: file_name() });
    }
    let factor = settings.units.factor();
    let label = |j: usize| match &columns[j] {
        Column::Time => "time".to_string(),
        Column::StepMs => "dt_ms".to_string(),
        Column::Channel(name) => name.clone(),
        Column::Ignored => format!("{}", j + 1),
    };
    let mut times: Vec<f64> = Vec::new();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut skipped = Vec::new();
    let mut time_went_back: Option<TimeWentBack> = None;
    let mut row = vec![0.0; columns.len()];
    let mut clock = 0.0;
    // Rows read without error, inside `start`/`end` or not.
    let mut accepted = 0usize;
    // The steps of dt_ms rows skipped since the last good row, s: their time still passed.
    let mut pending = 0.0;
    // `seen` counts the bad rows too: with a stated rate each row is one sample slot.
    let mut seen = 0usize;
    let mut current = (!is_header).then_some((first_line, count));
    while let Some((line, count)) = current.take().or_else(|| rows.next()) {
        let parsed = (|| {
            if count != columns.len() {
                return Err(RecordError::MissingColumn {
                    file: file_name(),
                    line,
                    expected: columns.len(),
                    found: count,
                });
            }
            for (j, column) in columns.iter().enumerate() {
                if *column == Column::Ignored {
                    continue;
                }
                let field = rows.field(j);
                let value = number(field).ok_or_else(|| RecordError::BadNumber {
                    file: file_name(),
                    line,
                    column: label(j),
                    text: field.to_string(),
                })?;
                if !value.is_finite() {
                    return Err(RecordError::NotFinite {
                        file: file_name(),
                        line,
                        column: label(j),
                        value,
                    });
                }
                if matches!(column, Column::Channel(_)) && value.abs() > MAX_ACCELERATION {
                    return Err(RecordError::TooLarge {
                        file: file_name(),
                        line,
                        column: label(j),
                        value,
                    });
                }
                row[j] = value;
            }
            let t = match (time, step) {
                (Some(j), _) => row[j],
                (None, Some(j)) if accepted > 0 => clock + pending + row[j] / 1000.0,
                (None, Some(_)) => 0.0,
                (None, None) => seen as f64 / settings.rate.unwrap_or(1.0),
            };
            // Both times are finite here, so this is "does not increase".
            if accepted > 0 && t <= clock {
                return Err(RecordError::TimeBackwards {
                    file: file_name(),
                    line,
                    previous: clock,
                    time: t,
                });
            }
            Ok(t)
        })();
        seen += 1;
        let t = match parsed {
            Ok(t) => t,
            Err(e) if settings.skip_bad => {
                skipped.push(line);
                if let RecordError::TimeBackwards { previous, time, .. } = e {
                    time_went_back
                        .get_or_insert(TimeWentBack {
                            line,
                            time,
                            previous,
                            rows: 0,
                            of_rows: 0,
                        })
                        .rows += 1;
                }
                // A bad row of a dt_ms record still took its step, where that can be read.
                if let Some(j) = step
                    && accepted > 0
                    && j < count
                    && let Some(dt) = number(rows.field(j))
                    && dt.is_finite()
                    && dt > 0.0
                {
                    pending += dt / 1000.0;
                }
                continue;
            }
            Err(e) => return Err(e),
        };
        clock = t;
        pending = 0.0;
        accepted += 1;
        if settings.start.is_some_and(|s| t < s) || settings.end.is_some_and(|e| t > e) {
            continue;
        }
        times.push(t);
        for (k, &j) in names.iter().enumerate() {
            values[k].push(row[j] * factor);
        }
    }
    let rows = times.len();
    if rows < 8 {
        let within = match (times.first(), times.last()) {
            (Some(a), Some(b)) => format!(" between {a} and {b} s"),
            _ if settings.start.is_some() || settings.end.is_some() => {
                " inside --start/--end".to_string()
            }
            _ => " after the header".to_string(),
        };
        return Err(RecordError::TooShort {
            file: file_name(),
            rows,
            within,
        });
    }
    let (rate, resampled, values, pieces, gaps) =
        uniform_pieces(&times, values, settings.rate, file)?;
    if values.first().is_none_or(|v| v.len() < 8) {
        return Err(RecordError::TooShort {
            file: file_name(),
            rows: values.first().map_or(0, Vec::len),
            within: format!(" at {rate} Hz"),
        });
    }
    let channels = names
        .iter()
        .zip(values)
        .map(|(&j, mut samples)| {
            // A running mean, which cannot overflow where the samples do not.
            let offset = samples
                .iter()
                .enumerate()
                .fold(0.0, |mean, (i, v)| mean + (v - mean) / (i + 1) as f64);
            samples.iter_mut().for_each(|v| *v -= offset);
            Channel {
                name: label(j),
                samples,
                offset,
            }
        })
        .collect();
    Ok(Record {
        rate,
        start: times[0],
        channels,
        rows,
        time_went_back: time_went_back.map(|t| TimeWentBack {
            of_rows: rows + skipped.len(),
            ..t
        }),
        skipped,
        resampled,
        pieces,
        gaps,
        encoding: None,
    })
}

/// A record made uniform piece by piece between its gaps: (rate, how, channels joined, the
/// pieces' sample ranges, the gaps).
type Pieces = (
    f64,
    Option<Resampling>,
    Vec<Vec<f64>>,
    Vec<std::ops::Range<usize>>,
    Vec<Gap>,
);

/// The channels on a uniform grid, each piece between gaps (steps over [`GAP_STEPS`] median
/// steps) on its own, at one rate: the rate asked, else 1/median step where the pieces are
/// uniform, else that rounded to the hertz; [`uniform`] where there is no gap.
fn uniform_pieces(
    times: &[f64],
    values: Vec<Vec<f64>>,
    asked: Option<f64>,
    file: &str,
) -> Result<Pieces, RecordError> {
    let median = median_step(times);
    let breaks: Vec<usize> = (1..times.len())
        .filter(|&i| times[i] - times[i - 1] > GAP_STEPS * median)
        .collect();
    if breaks.is_empty() || asked.is_none() && median > 0.5 {
        let n = times.len();
        let (rate, how, values) = uniform(times, values, asked, file)?;
        let len = values.first().map_or(n, Vec::len);
        return Ok((
            rate,
            how,
            values,
            std::iter::once(0..len).collect(),
            Vec::new(),
        ));
    }
    let gaps = breaks
        .iter()
        .map(|&i| Gap {
            after: times[i - 1],
            length: times[i] - times[i - 1],
        })
        .collect();
    let bounds: Vec<(usize, usize)> = std::iter::once(0)
        .chain(breaks.iter().copied())
        .zip(breaks.iter().copied().chain(std::iter::once(times.len())))
        .collect();
    let inner = |&(a, b): &(usize, usize)| (a + 1..b).map(move |i| times[i] - times[i - 1]);
    let even = bounds
        .iter()
        .flat_map(inner)
        .all(|step| (step / median - 1.0).abs() <= UNIFORM);
    let rate = asked.unwrap_or(if even {
        1.0 / median
    } else {
        (1.0 / median).round()
    });
    let mut joined = vec![Vec::new(); values.len()];
    let mut pieces = Vec::new();
    let mut how: Option<Resampling> = None;
    for &(a, b) in &bounds {
        // A lone sample between two gaps has no step to be uniform at.
        if b - a < 2 {
            continue;
        }
        let part: Vec<Vec<f64>> = values.iter().map(|v| v[a..b].to_vec()).collect();
        // Uniform pieces keep their samples (at the common rate, their steps' rounding aside).
        let asked_of_piece = if even && asked.is_none() {
            None
        } else {
            Some(rate)
        };
        let (_, resampled, part) = uniform(&times[a..b], part, asked_of_piece, file)?;
        let start = joined[0].len();
        for (all, v) in joined.iter_mut().zip(part) {
            all.extend(v);
        }
        pieces.push(start..joined[0].len());
        if let Some(r) = resampled {
            how = Some(match how {
                None => r,
                Some(h) => Resampling {
                    mean_rate: h.mean_rate.min(r.mean_rate),
                    jitter: h.jitter.max(r.jitter),
                    longest_step: h.longest_step.max(r.longest_step),
                    anti_aliased: h.anti_aliased || r.anti_aliased,
                },
            });
        }
    }
    Ok((rate, how, joined, pieces, gaps))
}

/// The median of the steps between successive times (of at least two), s.
fn median_step(times: &[f64]) -> f64 {
    let mut steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let middle = steps.len() / 2;
    *steps.select_nth_unstable_by(middle, f64::total_cmp).1
}

/// The indices of the time and step columns and of the channels; an error for a record with
/// both a time and a step column, two of either, the same channel twice, or no channel.
type ColumnRoles = (Option<usize>, Option<usize>, Vec<usize>);

fn check_columns(columns: &[Column]) -> Result<ColumnRoles, String> {
    let find = |c: &Column| -> Result<Option<usize>, String> {
        let all: Vec<usize> = (0..columns.len()).filter(|&j| columns[j] == *c).collect();
        match all.len() {
            0 => Ok(None),
            1 => Ok(Some(all[0])),
            _ => Err(format!("{} columns of the same kind", all.len())),
        }
    };
    let (time, step) = (find(&Column::Time)?, find(&Column::StepMs)?);
    if time.is_some() && step.is_some() {
        return Err("both a time and a dt_ms column: keep one (the other as -)".into());
    }
    let names: Vec<usize> = (0..columns.len())
        .filter(|&j| matches!(columns[j], Column::Channel(_)))
        .collect();
    for (a, &j) in names.iter().enumerate() {
        if names[a + 1..].iter().any(|&k| columns[k] == columns[j])
            && let Column::Channel(name) = &columns[j]
        {
            return Err(format!(
                "two columns are channel {name}: keep one (the other as -)"
            ));
        }
    }
    if names.is_empty() {
        return Err("no acceleration column (x, y, z or a model output)".into());
    }
    Ok((time, step, names))
}

/// A record made uniform: its rate, how (`None` where it was already), its channels.
type Uniform = (f64, Option<Resampling>, Vec<Vec<f64>>);

/// The channels on a uniform grid: as they are where the steps are uniform (and no other rate
/// is asked), else resampled (see the module documentation). Returns (rate, how, channels).
fn uniform(
    times: &[f64],
    values: Vec<Vec<f64>>,
    asked: Option<f64>,
    file: &str,
) -> Result<Uniform, RecordError> {
    let n = times.len();
    let mean_step = (times[n - 1] - times[0]) / (n - 1) as f64;
    let jitter = times
        .windows(2)
        .map(|w| ((w[1] - w[0]) - mean_step).abs() / mean_step)
        .fold(0.0, f64::max);
    let mean_rate = 1.0 / mean_step;
    let longest_step = times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    let median = median_step(times);
    if asked.is_none() && median > 0.5 {
        return Err(RecordError::BadColumns {
            file: file.to_string(),
            what: format!(
                "the median step is {median} s, not a ride record's: are the times in ms or ns? Name a ms step column dt_ms, or give --rate"
            ),
        });
    }
    if jitter <= UNIFORM && asked.is_none_or(|a| (a / mean_rate - 1.0).abs() <= STATED) {
        // Uniform: at the rate stated, where one is, not its rounding.
        return Ok((asked.unwrap_or(mean_rate), None, values));
    }
    let target = asked.unwrap_or((1.0 / median).round());
    // A grid that would hold far more samples than the file: a rate or a time unit mistaken.
    let count = (times[n - 1] - times[0]) * target;
    // `count` is finite here: the times are, and the rate was checked.
    if count >= 16.0 * n as f64 + 1000.0 {
        return Err(RecordError::BadColumns {
            file: file.to_string(),
            what: format!(
                "{} s at {target} Hz would be {count:.0} samples from {n}: is the time column in seconds, and the rate meant?",
                times[n - 1] - times[0]
            ),
        });
    }
    let anti_aliased = target < resample::DOWNSAMPLING * mean_rate;
    let resampled = values
        .iter()
        .map(|v| resample::resample(times, v, target, mean_rate).0)
        .collect();
    Ok((
        target,
        Some(Resampling {
            mean_rate,
            jitter,
            longest_step,
            anti_aliased,
        }),
        resampled,
    ))
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;

    fn settings() -> ReadSettings {
        ReadSettings::default()
    }

    fn error(text: &str, settings: &ReadSettings) -> String {
        read(text, "rec.txt", settings).unwrap_err().to_string()
    }

    /// `rows` rows of a time column and a 2 Hz sine on z at 100 Hz, with `sep` between them.
    fn table(rows: usize, sep: &str) -> String {
        let mut text = format!("time{sep}z\n");
        for n in 0..rows {
            let t = n as f64 / 100.0;
            text += &format!("{t}{sep}{}\n", (2.0 * PI * 2.0 * t).sin());
        }
        text
    }

    #[test]
    fn every_separator_and_header_reads_the_same_record() {
        let reference = read(&table(500, ","), "a", &settings()).unwrap();
        assert_eq!(reference.rate, 100.0);
        assert!(reference.resampled.is_none());
        assert_eq!(reference.channels[0].name, "z");
        for sep in [";", "\t", " ", "   "] {
            let record = read(&table(500, sep), "a", &settings()).unwrap();
            assert_eq!(record.channels, reference.channels, "separator {sep:?}");
        }
        // A decimal comma with semicolons, a comment, a blank line and a trailing separator.
        let text = table(500, ";")
            .replace('.', ",")
            .replace("time;z\n", "# logger\n\nt;acc_z;\n");
        let record = read(&format!("\u{feff}{text}"), "a", &settings()).unwrap();
        assert_eq!(record.channels[0].name, "z");
        let worst = record.channels[0]
            .samples
            .iter()
            .zip(&reference.channels[0].samples)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-12);
    }

    #[test]
    fn columns_rate_units_offsets_and_window() {
        // No header: the columns named, no time column: the rate given; values in g about 1 g.
        let text: String = (0..400)
            .map(|n| format!("{} 7 {}\n", 1.0 + 0.01 * (n % 4) as f64, n))
            .collect();
        let columns = Some(vec![
            Column::Channel("z".into()),
            Column::Ignored,
            Column::Channel("y".into()),
        ]);
        let s = ReadSettings {
            columns: columns.clone(),
            rate: Some(50.0),
            units: Units::G,
            start: Some(1.0),
            end: Some(5.0),
            ..settings()
        };
        let record = read(&text, "a", &s).unwrap();
        assert_eq!(record.rate, 50.0);
        assert_eq!(record.start, 1.0);
        assert_eq!(record.rows, 201);
        let z = record.channel("z").unwrap();
        assert!((z.offset - 1.015 * 9.806_65).abs() < 1e-3, "{}", z.offset);
        assert!(z.samples.iter().sum::<f64>().abs() < 1e-9);
        assert!(record.channel("y").is_some());
        // A phone's dt_ms column, and simulate's own CSV header with output names.
        let text = "x y z dt_ms\n0 0 9.81 0\n1 2 9.91 5\n0 1 9.71 5\n1 0 9.81 5\n2 1 9.8 5\n0 0 9.8 5\n1 1 9.8 5\n0 1 9.8 5\n";
        let record = read(text, "a", &settings()).unwrap();
        assert_eq!(record.rate, 200.0);
        assert_eq!(record.channels.len(), 3);
        assert_eq!(
            Column::named("body_vertical_m_s2", &["body_vertical".to_string()]),
            Some(Column::Channel("body_vertical".into()))
        );
        assert_eq!(
            Column::named("Acc_X", &[]),
            Some(Column::Channel("x".into()))
        );
        assert_eq!(Column::named("speed", &[]), None);
    }

    #[test]
    fn every_error_names_the_file_and_line() {
        let good = table(20, ",");
        let bad_number = good.replacen("0.05,", "0.05x,", 1);
        assert!(
            error(&bad_number, &settings()).starts_with("rec.txt:7: `0.05x` in column time"),
            "{}",
            error(&bad_number, &settings())
        );
        let backwards = good.replacen("0.05,", "0.01,", 1);
        let e = error(&backwards, &settings());
        assert!(
            e.starts_with("rec.txt:7: the time 0.01 s does not follow 0.04 s"),
            "{e}"
        );
        let missing = good.replacen("0.05,", "0.05\n#", 1);
        let e = error(&missing, &settings());
        assert!(
            e.starts_with("rec.txt:7: 1 values, but the columns name 2"),
            "{e}"
        );
        let nan = good.replacen("0.05,", "0.05,NaN\n#", 1);
        let e = error(&nan, &settings());
        assert!(e.starts_with("rec.txt:7: column z is NaN"), "{e}");
        let unknown = good.replacen("time,z", "time,speed", 1);
        let e = error(&unknown, &settings());
        assert!(
            e.starts_with("rec.txt:1: column `speed` is not known"),
            "{e}"
        );
        let headless = good.replacen("time,z\n", "", 1);
        let e = error(&headless, &settings());
        assert!(e.contains("rec.txt:1: the first line holds numbers"), "{e}");
        // With --columns, a malformed first data row is reported, not taken for a header.
        let s = ReadSettings {
            columns: Some(vec![Column::Time, Column::Channel("z".into())]),
            ..settings()
        };
        let e = error("0.0,9.8x\n0.01,2\n", &s);
        assert!(
            e.starts_with("rec.txt:1: `9.8x` in column z is not a number"),
            "{e}"
        );
        let no_rate = "z\n1\n2\n3\n";
        assert!(error(no_rate, &settings()).contains("give its sampling rate with --rate"));
        assert!(error("# nothing\n\n", &settings()).contains("no data lines"));
        // Skipped rows are counted, and only with --skip-bad.
        let s = ReadSettings {
            skip_bad: true,
            ..settings()
        };
        let both = bad_number.replacen("0.1,", "0.1,nan\n#", 1);
        let record = read(&both, "rec.txt", &s).unwrap();
        assert_eq!(record.skipped, vec![7, 12]);
        assert_eq!(record.rows, 18);
    }

    #[test]
    fn jittered_steps_are_resampled_exactly_for_cubics_and_band_limited_signals() {
        // A parabola in time at jittered steps (5 ms ± 1 ms): the slopes of the parabola through
        // each sample and its neighbours are exact for it, and cubic Hermite interpolation with
        // exact slopes reproduces it to the rounding of the printed values.
        let mut t = 0.0;
        let mut text = String::from("t,z\n");
        let mut state = 12345u64;
        for _ in 0..2000 {
            text += &format!("{t:.9},{:.12}\n", 3.0 + 2.0 * t - 0.5 * t * t);
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let jitter = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            t += 0.005 + 0.002 * jitter;
        }
        let record = read(&text, "a", &settings()).unwrap();
        assert_eq!(record.rate, 200.0);
        let how = record.resampled.unwrap();
        assert!(how.jitter > 0.1 && !how.anti_aliased);
        let z = record.channel("z").unwrap();
        for (k, v) in z.samples.iter().enumerate() {
            let t = k as f64 / 200.0;
            let exact = 3.0 + 2.0 * t - 0.5 * t * t - z.offset;
            // The times are printed to 1 ns, where the parabola's slope is about 3/s.
            assert!((v - exact).abs() < 2e-8, "{k}: {v} vs {exact}");
        }
        // Down to 50 Hz from a 1 kHz sine sum: the 5 Hz part stays, the 40 Hz part (above the
        // new 25 Hz Nyquist) is removed rather than folded to 10 Hz.
        let mut text = String::from("time;z\n");
        for n in 0..20_000 {
            let t = n as f64 / 1000.0;
            let z = (2.0 * PI * 5.0 * t).sin() + (2.0 * PI * 40.0 * t).sin();
            text += &format!("{t};{z}\n");
        }
        let s = ReadSettings {
            rate: Some(50.0),
            ..settings()
        };
        let record = read(&text, "a", &s).unwrap();
        assert!(record.resampled.unwrap().anti_aliased);
        let z = &record.channel("z").unwrap().samples;
        let inner = &z[100..z.len() - 100];
        let ms = inner.iter().map(|v| v * v).sum::<f64>() / inner.len() as f64;
        assert!(
            (ms - 0.5).abs() < 0.01,
            "mean square {ms}, 0.5 for the 5 Hz part alone"
        );
    }

    #[test]
    fn mistaken_time_units_and_skipped_steps() {
        // Times in ns read as seconds, and a rate a million times the file's: errors, not a
        // grid of 1e11 samples.
        let ns: String = std::iter::once("time,z\n".to_string())
            .chain((0..100).map(|n| format!("{},{}\n", n as u64 * 5_000_000, n % 3)))
            .collect();
        let e = error(&ns, &settings());
        assert!(e.contains("are the times in ms or ns"), "{e}");
        let s = ReadSettings {
            rate: Some(1e9),
            ..settings()
        };
        let e = error(&table(100, ","), &s);
        assert!(e.contains("would be"), "{e}");
        // A skipped dt_ms row still took its 5 ms: the record stays uniform at 200 Hz, with
        // its gap filled, not compressed.
        let mut text = String::from("z dt_ms\n");
        for n in 0..100 {
            let dt = if n == 0 { 0 } else { 5 };
            let z = if n == 40 {
                "bad".to_string()
            } else {
                format!("{}", n % 4)
            };
            text += &format!("{z} {dt}\n");
        }
        let s = ReadSettings {
            skip_bad: true,
            ..settings()
        };
        let record = read(&text, "a", &s).unwrap();
        assert_eq!(record.skipped, vec![42]);
        assert_eq!(record.rate, 200.0);
        // 99 rows over 0.495 s: 100 samples on the grid, the skipped one interpolated.
        assert_eq!(record.channels[0].samples.len(), 100);
    }
}
