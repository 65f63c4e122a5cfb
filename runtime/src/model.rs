//! The model interface of the analyses. Each generated model module provides one static
//! [`Definition`]: its metadata (coordinates, inputs, outputs, parameters with their ranges,
//! study groups, output places, report frequencies, the symbolic entries) and the functions that
//! assemble `M q̈ + C q̇ + K q = Ku u + Cu u̇` and its parameter derivatives. [`Model`] is the one
//! model type of the runtime: a definition with parameter values, every value checked against
//! its parameter's range.

use nalgebra::{DMatrix, DVector};

pub use model_dsl::vocabulary::{
    Axis, Component, Direction, Interval, MatrixKind, Motion, TrackInput,
};

/// A generalised coordinate: one row and column of M, C and K.
#[derive(Clone, Debug, PartialEq)]
pub struct CoordinateInfo {
    pub name: &'static str,
    pub description: &'static str,
    /// The description of the body the coordinate belongs to ("car body", "front bogie frame").
    pub body: &'static str,
    pub motion: Motion,
}

/// A prescribed input (a track irregularity): one column of Ku and Cu.
#[derive(Clone, Debug, PartialEq)]
pub struct InputInfo {
    pub name: &'static str,
    pub description: &'static str,
    /// A rail's displacement or a track component.
    pub kind: TrackInput,
}

/// An output: a linear combination of coordinates whose acceleration is judged.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub direction: Direction,
}

/// A model parameter as generated code lists it, compactly: (source, (index, name),
/// (default in SI, SI unit), range, (value as written, description)). [`ModelInfo::parameter`]
/// gives it as a [`ParameterInfo`].
pub type ParameterData = (
    &'static str,
    (usize, &'static str),
    (f64, &'static str),
    Interval,
    (&'static str, &'static str),
);

/// A model parameter as written in the model file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterInfo {
    pub name: &'static str,
    /// The value converted to SI units.
    pub default: f64,
    /// The SI unit of the value, e.g. `N/m`, `kg*m^2`, or empty for a pure number.
    pub unit: &'static str,
    /// The value and unit as written in the model file, e.g. `0.4571 MN/m`.
    pub written: &'static str,
    /// The values the parameter may take, SI.
    pub range: Interval,
    pub description: &'static str,
    /// Where the value comes from (a table of a paper, or an assumption and its reason).
    pub source: &'static str,
}

/// Parameters that a study varies together (`group` in the model file).
#[derive(Clone, Debug, PartialEq)]
pub struct GroupInfo {
    pub name: &'static str,
    pub description: &'static str,
    /// Indices into [`ModelInfo::parameters`].
    pub parameters: &'static [usize],
}

/// Outputs at one point of the vehicle, at most one per direction (`place`).
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceInfo {
    pub name: &'static str,
    pub description: &'static str,
    /// Indices into [`ModelInfo::outputs`].
    pub outputs: &'static [usize],
}

/// Frequencies at which the analyses print an output's spectrum (`report`).
#[derive(Clone, Debug, PartialEq)]
pub struct ReportInfo {
    /// Index into [`ModelInfo::outputs`].
    pub output: usize,
    /// Hz.
    pub frequencies: &'static [f64],
    pub description: &'static str,
}

impl ParameterInfo {
    fn of(data: &ParameterData) -> ParameterInfo {
        let &(source, (_, name), (default, unit), range, (written, description)) = data;
        ParameterInfo {
            name,
            default,
            unit,
            written,
            range,
            description,
            source,
        }
    }
}

/// What a model file declares for the analyses besides its physics: the running speed, study
/// groups, output places and report frequencies; each may be absent.
#[derive(Clone, Debug, PartialEq)]
pub struct Declarations {
    /// Index of the running-speed parameter (m/s), if the model has one.
    pub running_speed: Option<usize>,
    pub groups: &'static [GroupInfo],
    pub places: &'static [PlaceInfo],
    pub reports: &'static [ReportInfo],
}

impl Declarations {
    /// A model that declares none of them.
    pub const NONE: Declarations = Declarations {
        running_speed: None,
        groups: &[],
        places: &[],
        reports: &[],
    };
}

/// One non-zero entry of a generated matrix as a symbolic expression of the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SymbolicEntry {
    pub matrix: MatrixKind,
    pub row: usize,
    /// 0 for the static load.
    pub col: usize,
    /// The entry in the parameters' names, e.g. `2*k_bbf_z*t_b^2`.
    pub expression: &'static str,
}

impl SymbolicEntry {
    /// Reads an entry as generated code lists it, `MATRIX ROW COL EXPRESSION` (`K 0 1 -k_s`).
    fn parse(text: &'static str) -> Option<SymbolicEntry> {
        let mut parts = text.splitn(4, ' ');
        let symbol = parts.next()?;
        let matrix = MatrixKind::ALL.into_iter().find(|k| k.symbol() == symbol)?;
        let row = parts.next()?.parse().ok()?;
        let col = parts.next()?.parse().ok()?;
        let expression = parts.next()?;
        Some(SymbolicEntry {
            matrix,
            row,
            col,
            expression,
        })
    }
}

/// Everything about a model that does not depend on its parameter values.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub declarations: Declarations,
    pub coordinates: &'static [CoordinateInfo],
    pub inputs: &'static [InputInfo],
    pub outputs: &'static [OutputInfo],
    /// The non-zero entries of every matrix, symbolically, as the generator derived them, one
    /// `MATRIX ROW COL EXPRESSION` text each; [`ModelInfo::symbolic`] reads them.
    pub symbolic_text: &'static [&'static str],
    /// The parameters in the model's order; [`ModelInfo::parameters`] reads them.
    pub parameter_data: &'static [ParameterData],
}

impl ModelInfo {
    /// The number of parameters.
    pub fn parameter_count(&self) -> usize {
        self.parameter_data.len()
    }

    /// Parameter `index`.
    ///
    /// # Panics
    /// If `index` is not the index of a parameter.
    pub fn parameter(&self, index: usize) -> ParameterInfo {
        ParameterInfo::of(&self.parameter_data[index])
    }

    /// The parameters in the model's order.
    pub fn parameters(&self) -> impl ExactSizeIterator<Item = ParameterInfo> + '_ {
        self.parameter_data.iter().map(ParameterInfo::of)
    }

    /// Index of the named parameter.
    pub fn parameter_index(&self, name: &str) -> Option<usize> {
        self.parameter_data.iter().position(|p| p.1.1 == name)
    }

    /// The index of the running-speed parameter, if any.
    pub fn running_speed(&self) -> Option<usize> {
        self.declarations.running_speed
    }

    /// The non-zero symbolic entries of every matrix.
    pub fn symbolic(&self) -> impl Iterator<Item = SymbolicEntry> + '_ {
        self.symbolic_text
            .iter()
            .filter_map(|text| SymbolicEntry::parse(text))
    }

    /// The named study group.
    pub fn group(&self, name: &str) -> Option<&'static GroupInfo> {
        self.declarations.groups.iter().find(|g| g.name == name)
    }

    /// The names of the rows or columns of a matrix along `axis`.
    pub fn axis_names(&self, axis: Axis) -> Vec<&'static str> {
        match axis {
            Axis::Coordinates => self.coordinates.iter().map(|c| c.name).collect(),
            Axis::Inputs => self.inputs.iter().map(|i| i.name).collect(),
            Axis::Outputs => self.outputs.iter().map(|o| o.name).collect(),
            Axis::One => vec!["value"],
        }
    }
}

/// Sets the entries of the derivatives with respect to one parameter that depend on the
/// parameter values (the first argument, SI, in the model's order).
pub type DerivativeFunction = fn(&[f64], &mut Derivatives);

/// What a generated model module provides: metadata, the assembly of its matrices and their
/// derivatives with respect to each parameter.
#[derive(Debug)]
pub struct Definition {
    pub info: ModelInfo,
    /// For each parameter, the constant entries of the derivatives with respect to it, as text:
    /// `KIND ROW COL VALUE` separated by `; ` (`x` for an input position, column 0).
    pub derivative_constants: &'static [&'static str],
    /// For each parameter, the function that sets the entries of the derivatives with respect to
    /// it that depend on the parameters, at the given values; `None`, or an empty table, when
    /// all are constant.
    pub derivative_functions: &'static [Option<DerivativeFunction>],
    /// Sets the non-zero entries of the matrices at parameter values in SI units (in the order
    /// of [`ModelInfo::parameters`]; [`Model`] always passes exactly that many) in zeroed
    /// [`Matrices`].
    pub matrices: fn(&[f64], &mut Matrices),
}

/// The linear model at one set of parameter values:
/// `M q̈ + C q̇ + K q = Ku u + Cu u̇`, outputs `y = Co q`.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    /// Mass matrix, n × n.
    pub m: DMatrix<f64>,
    /// Damping matrix, n × n (gyroscopic and creep terms make it non-symmetric).
    pub c: DMatrix<f64>,
    /// Stiffness matrix, n × n (creep makes it non-symmetric).
    pub k: DMatrix<f64>,
    /// Input stiffness matrix, n × r.
    pub ku: DMatrix<f64>,
    /// Input damping matrix, n × r.
    pub cu: DMatrix<f64>,
    /// Generalised forces at rest (gravity), n; they shift the equilibrium only.
    pub static_load: DVector<f64>,
    /// Output matrix, o × n.
    pub co: DMatrix<f64>,
    /// Longitudinal position of each input along the vehicle, m, positive forward.
    pub input_positions: Vec<f64>,
}

/// Why a set of matrices cannot be analysed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MatrixError {
    /// A matrix has the wrong shape.
    #[error("{name} is {rows}×{cols}, expected {expected_rows}×{expected_cols}")]
    Shape {
        name: &'static str,
        rows: usize,
        cols: usize,
        expected_rows: usize,
        expected_cols: usize,
    },
    /// A matrix holds NaN or an infinity (row and column indices of the matrix; the column is
    /// 0 for the static load).
    #[error("{name}[{row}][{col}] is {value}, not a finite number")]
    NotFinite {
        name: &'static str,
        row: usize,
        col: usize,
        value: f64,
    },
}

impl MatrixError {
    /// The message with the rows and columns named from `info`: "C\[y\]\[y\] is inf, …".
    pub fn describe(&self, info: &ModelInfo) -> String {
        match self {
            MatrixError::NotFinite {
                name,
                row,
                col,
                value,
            } => {
                let kind = MatrixKind::ALL.into_iter().find(|k| k.symbol() == *name);
                let at = match kind.map(MatrixKind::axes) {
                    Some((rows, Axis::One)) => {
                        let names = info.axis_names(rows);
                        names.get(*row).map(|r| r.to_string())
                    }
                    Some((rows, cols)) => {
                        let (r, c) = (info.axis_names(rows), info.axis_names(cols));
                        r.get(*row)
                            .zip(c.get(*col))
                            .map(|(r, c)| format!("{r}][{c}"))
                    }
                    None => None,
                };
                match at {
                    Some(at) => format!("{name}[{at}] is {value}, not a finite number"),
                    None => self.to_string(),
                }
            }
            other => other.to_string(),
        }
    }
}

impl Matrices {
    /// Checks that the shapes agree and every entry is finite; returns (n, r, o): coordinates,
    /// inputs, outputs.
    pub fn check(&self) -> Result<(usize, usize, usize), MatrixError> {
        let (n, r, o) = (self.m.nrows(), self.ku.ncols(), self.co.nrows());
        for (name, matrix, rows, cols) in [
            ("M", &self.m, n, n),
            ("C", &self.c, n, n),
            ("K", &self.k, n, n),
            ("Ku", &self.ku, n, r),
            ("Cu", &self.cu, n, r),
            ("Co", &self.co, o, n),
        ] {
            if matrix.shape() != (rows, cols) {
                return Err(MatrixError::Shape {
                    name,
                    rows: matrix.nrows(),
                    cols: matrix.ncols(),
                    expected_rows: rows,
                    expected_cols: cols,
                });
            }
            // nalgebra stores by column, so position k is row k % rows of column k / rows.
            if let Some((k, &value)) = matrix.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(MatrixError::NotFinite {
                    name,
                    row: k % rows.max(1),
                    col: k / rows.max(1),
                    value,
                });
            }
        }
        if let Some((row, &value)) = self
            .static_load
            .iter()
            .enumerate()
            .find(|(_, x)| !x.is_finite())
        {
            return Err(MatrixError::NotFinite {
                name: "static_load",
                row,
                col: 0,
                value,
            });
        }
        Ok((n, r, o))
    }

    /// All zero, for n coordinates, r inputs and o outputs.
    pub fn zeros(n: usize, r: usize, o: usize) -> Matrices {
        Matrices {
            m: DMatrix::zeros(n, n),
            c: DMatrix::zeros(n, n),
            k: DMatrix::zeros(n, n),
            ku: DMatrix::zeros(n, r),
            cu: DMatrix::zeros(n, r),
            static_load: DVector::zeros(n),
            co: DMatrix::zeros(o, n),
            input_positions: vec![0.0; r],
        }
    }

    /// The entry (i, j) of the matrix of the given kind (j = 0 for the static load).
    pub fn entry(&self, kind: MatrixKind, i: usize, j: usize) -> f64 {
        match kind {
            MatrixKind::M => self.m[(i, j)],
            MatrixKind::C => self.c[(i, j)],
            MatrixKind::K => self.k[(i, j)],
            MatrixKind::Ku => self.ku[(i, j)],
            MatrixKind::Cu => self.cu[(i, j)],
            MatrixKind::StaticLoad => self.static_load[i],
            MatrixKind::Co => self.co[(i, j)],
        }
    }
}

/// The derivatives of a linear model with respect to one parameter p: ∂M/∂p, ∂C/∂p, ∂K/∂p,
/// ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂x_k/∂p of the input positions, derived symbolically.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivatives {
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub k: DMatrix<f64>,
    pub ku: DMatrix<f64>,
    pub cu: DMatrix<f64>,
    pub co: DMatrix<f64>,
    pub input_positions: Vec<f64>,
}

impl Derivatives {
    /// Sets the entries (kind, row, column, value): a generated model lists each parameter's
    /// derivatives this way.
    pub fn set(&mut self, entries: &[(MatrixKind, usize, usize, f64)]) {
        for &(kind, i, j, value) in entries {
            let matrix = match kind {
                MatrixKind::M => &mut self.m,
                MatrixKind::C => &mut self.c,
                MatrixKind::K => &mut self.k,
                MatrixKind::Ku => &mut self.ku,
                MatrixKind::Cu => &mut self.cu,
                MatrixKind::Co => &mut self.co,
                // The static load has no parameter derivatives.
                MatrixKind::StaticLoad => continue,
            };
            matrix[(i, j)] = value;
        }
    }

    /// Sets one entry written as `KIND ROW COL VALUE` (`x` for an input position); text that
    /// does not read so is left out, which the tests of every generated model rule out.
    fn set_text(&mut self, entry: &str) {
        let mut parts = entry.split(' ');
        let (Some(symbol), Some(i), Some(j), Some(value)) =
            (parts.next(), parts.next(), parts.next(), parts.next())
        else {
            return;
        };
        let (Ok(i), Ok(j), Ok(value)) = (i.parse(), j.parse(), value.parse()) else {
            return;
        };
        match MatrixKind::ALL.into_iter().find(|k| k.symbol() == symbol) {
            Some(kind) => self.set(&[(kind, i, j, value)]),
            None if symbol == "x" => self.set_positions(&[(i, value)]),
            None => {}
        }
    }

    /// Sets the derivatives (input, value) of input positions.
    pub fn set_positions(&mut self, entries: &[(usize, f64)]) {
        for &(k, value) in entries {
            self.input_positions[k] = value;
        }
    }

    /// All zero, for n coordinates, r inputs and o outputs.
    pub fn zeros(n: usize, r: usize, o: usize) -> Derivatives {
        Derivatives {
            m: DMatrix::zeros(n, n),
            c: DMatrix::zeros(n, n),
            k: DMatrix::zeros(n, n),
            ku: DMatrix::zeros(n, r),
            cu: DMatrix::zeros(n, r),
            co: DMatrix::zeros(o, n),
            input_positions: vec![0.0; r],
        }
    }
}

/// Why parameter values were refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ParameterError {
    /// No parameter of that name in the model.
    #[error("unknown parameter `{name}` of model {model}")]
    Unknown { model: &'static str, name: String },
    /// The value is outside the parameter's range (NaN and infinities always are).
    #[error("parameter `{name}` must be {}, not {value} {unit}", range.describe(unit))]
    OutOfRange {
        name: &'static str,
        value: f64,
        unit: &'static str,
        range: Interval,
    },
    /// A list of values does not have one value per parameter.
    #[error("model {model} has {expected} parameters, but {found} values were given")]
    Count {
        model: &'static str,
        expected: usize,
        found: usize,
    },
    /// The model declares no `running_speed`.
    #[error("model {model} has no running speed parameter")]
    NoRunningSpeed { model: &'static str },
}

/// A model with parameter values: a [`Definition`] and one admissible value per parameter.
#[derive(Clone, Debug)]
pub struct Model {
    definition: &'static Definition,
    values: Vec<f64>,
}

impl Model {
    /// The model with the values of its model file.
    pub fn new(definition: &'static Definition) -> Model {
        let values = definition.info.parameters().map(|p| p.default).collect();
        Model { definition, values }
    }

    /// The model with the given values (SI, in the order of [`ModelInfo::parameters`]), each
    /// checked against its range.
    pub fn with_values(
        definition: &'static Definition,
        values: &[f64],
    ) -> Result<Model, ParameterError> {
        let info = &definition.info;
        if values.len() != info.parameter_count() {
            return Err(ParameterError::Count {
                model: info.name,
                expected: info.parameter_count(),
                found: values.len(),
            });
        }
        let mut model = Model::new(definition);
        for (index, &value) in values.iter().enumerate() {
            model.set_index(index, value)?;
        }
        Ok(model)
    }

    pub fn info(&self) -> &'static ModelInfo {
        &self.definition.info
    }

    /// The parameter values, SI, in the order of [`ModelInfo::parameters`].
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The value of the named parameter, SI.
    pub fn value(&self, name: &str) -> Option<f64> {
        Some(self.values[self.info().parameter_index(name)?])
    }

    /// Sets the named parameter (SI) after checking it against its range.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        let info = self.info();
        let index = info
            .parameter_index(name)
            .ok_or_else(|| ParameterError::Unknown {
                model: info.name,
                name: name.to_string(),
            })?;
        self.set_index(index, value)
    }

    /// Sets parameter `index` (SI) after checking it against its range.
    ///
    /// # Panics
    /// If `index` is not the index of a parameter.
    pub fn set_index(&mut self, index: usize, value: f64) -> Result<(), ParameterError> {
        let p = self.info().parameter(index);
        if !p.range.contains(value) {
            return Err(ParameterError::OutOfRange {
                name: p.name,
                value,
                unit: p.unit,
                range: p.range,
            });
        }
        self.values[index] = value;
        Ok(())
    }

    /// The running speed, m/s, if the model has one.
    pub fn speed(&self) -> Option<f64> {
        self.info().running_speed().map(|i| self.values[i])
    }

    /// Sets the running speed, m/s.
    pub fn set_speed(&mut self, speed: f64) -> Result<(), ParameterError> {
        match self.info().running_speed() {
            Some(index) => self.set_index(index, speed),
            None => Err(ParameterError::NoRunningSpeed {
                model: self.info().name,
            }),
        }
    }

    /// Assembles the matrices at the current values.
    pub fn matrices(&self) -> Matrices {
        let info = self.info();
        let mut out = Matrices::zeros(
            info.coordinates.len(),
            info.inputs.len(),
            info.outputs.len(),
        );
        (self.definition.matrices)(&self.values, &mut out);
        out
    }

    /// The derivatives of the matrices with respect to parameter `index` at the current values;
    /// zero for a parameter that no entry depends on or an index out of range.
    pub fn derivatives(&self, index: usize) -> Derivatives {
        let info = self.info();
        let mut d = Derivatives::zeros(
            info.coordinates.len(),
            info.inputs.len(),
            info.outputs.len(),
        );
        let constants = self.definition.derivative_constants.get(index).copied();
        for entry in constants
            .unwrap_or("")
            .split("; ")
            .filter(|e| !e.is_empty())
        {
            d.set_text(entry);
        }
        if let Some(Some(set)) = self.definition.derivative_functions.get(index) {
            set(&self.values, &mut d);
        }
        d
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A mass m on a spring k to the ground with an input u through the spring, written by
    /// hand: parameters m ∈ (0, ∞), k ∈ [0, ∞) and a speed.
    pub(crate) static ONE_MASS: Definition = Definition {
        info: ModelInfo {
            name: "one_mass",
            description: "a mass on a spring",
            coordinates: &[CoordinateInfo {
                name: "z",
                description: "mass displacement",
                body: "mass",
                motion: Motion::Vertical,
            }],
            inputs: &[InputInfo {
                name: "u",
                description: "base",
                kind: TrackInput::Vertical,
            }],
            outputs: &[OutputInfo {
                name: "mass",
                description: "mass displacement",
                direction: Direction::Vertical,
            }],
            declarations: Declarations {
                running_speed: Some(2),
                ..Declarations::NONE
            },
            symbolic_text: &["M 0 0 m", "K 0 0 k", "Ku 0 0 k", "Co 0 0 1"],
            parameter_data: &[
                (
                    "test",
                    (0, "m"),
                    (2.0, "kg"),
                    Interval::POSITIVE,
                    ("2 kg", "mass"),
                ),
                (
                    "test",
                    (1, "k"),
                    (8.0, "N/m"),
                    Interval::NON_NEGATIVE,
                    ("8 N/m", "stiffness"),
                ),
                (
                    "test",
                    (2, "v"),
                    (10.0, "m/s"),
                    Interval::POSITIVE,
                    ("10 m/s", "speed"),
                ),
            ],
        },
        matrices: |p, out| {
            out.m[(0, 0)] = p[0];
            out.k[(0, 0)] = p[1];
            out.ku[(0, 0)] = p[1];
            out.co[(0, 0)] = 1.0;
        },
        derivative_constants: &["M 0 0 1", "K 0 0 1; Ku 0 0 1", ""],
        derivative_functions: &[],
    };

    #[test]
    fn values_are_checked_against_their_ranges() {
        let mut model = Model::new(&ONE_MASS);
        assert_eq!(model.values(), &[2.0, 8.0, 10.0]);
        assert!(model.set("k", 0.0).is_ok());
        let refused = model.set("m", 0.0).unwrap_err();
        assert_eq!(
            refused.to_string(),
            "parameter `m` must be > 0 kg, not 0 kg"
        );
        assert!(matches!(
            model.set("m", f64::NAN),
            Err(ParameterError::OutOfRange { .. })
        ));
        assert!(matches!(
            model.set("x", 1.0),
            Err(ParameterError::Unknown { .. })
        ));
        assert_eq!(
            model.value("m"),
            Some(2.0),
            "a refused value changes nothing"
        );
        assert_eq!(
            Model::with_values(&ONE_MASS, &[1.0, 2.0]).unwrap_err(),
            ParameterError::Count {
                model: "one_mass",
                expected: 3,
                found: 2
            }
        );
        assert!(Model::with_values(&ONE_MASS, &[1.0, -2.0, 1.0]).is_err());
        let model = Model::with_values(&ONE_MASS, &[3.0, 5.0, 20.0]).unwrap();
        assert_eq!(model.speed(), Some(20.0));
        let info = model.info();
        assert_eq!(info.parameter(1).description, "stiffness");
        let entries: Vec<SymbolicEntry> = info.symbolic().collect();
        assert_eq!(entries.len(), 4);
        assert_eq!(
            entries[2],
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 0,
                col: 0,
                expression: "k"
            }
        );
        assert_eq!(model.matrices().k[(0, 0)], 5.0);
        assert_eq!(model.derivatives(1).ku[(0, 0)], 1.0);
    }
}
