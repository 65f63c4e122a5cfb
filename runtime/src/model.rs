//! The one model type of the runtime: [`Model`], a generated [`Definition`] with parameter
//! values, every value checked against its parameter's range, and the running speed, which
//! every model has (a model file that declares none runs at [`DEFAULT_RUNNING_SPEED`], which no
//! matrix reads). It assembles the generated entries into [`Matrices`] of
//! `M q̈ + C q̇ + K q = Ku u + Cu u̇` and their parameter derivatives into sparse [`Derivatives`].

use nalgebra::{DMatrix, DVector};

pub use model_abi::{
    Axis, BodyPlace, Component, CoordinateInfo, Declarations, Definition, DerivativeEntry,
    DerivativeValue, Dimension, Direction, Entry, GroupInfo, InputInfo, Interval, MatrixKind,
    ModelInfo, Motion, OutputInfo, ParameterDerivatives, ParameterInfo, PlaceInfo, ReportInfo,
    Target, TrackInput,
};

/// The running speed of a model whose file declares none, m/s (130 km/h, the paper's): the
/// speed its track is seen at. No matrix of such a model reads it.
pub const DEFAULT_RUNNING_SPEED: f64 = crate::units::from_kmh(130.0);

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

    /// Sets the entry at `target` (column 0 of the static load; an input position); the places
    /// of outputs and bodies are not the matrices' (see [`Model::places`]).
    pub fn set(&mut self, target: Target, value: f64) {
        match target {
            Target::Matrix(MatrixKind::StaticLoad, i, _) => self.static_load[i] = value,
            Target::Matrix(kind, i, j) => {
                let matrix = match kind {
                    MatrixKind::M => &mut self.m,
                    MatrixKind::C => &mut self.c,
                    MatrixKind::K => &mut self.k,
                    MatrixKind::Ku => &mut self.ku,
                    MatrixKind::Cu => &mut self.cu,
                    MatrixKind::Co | MatrixKind::StaticLoad => &mut self.co,
                };
                matrix[(i, j)] = value;
            }
            Target::InputPosition(k) => self.input_positions[k] = value,
            Target::OutputPosition(_) | Target::BodyCentre(..) | Target::BodySize(..) => {}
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

/// Where the outputs and the bodies of a model are at its parameter values.
#[derive(Clone, Debug, PartialEq)]
pub struct Places {
    /// The position of each output along the vehicle, x forward, m; `None` for an output the
    /// model file does not place.
    pub outputs: Vec<Option<f64>>,
    /// Every body the model file places, in the order of [`Declarations::bodies`].
    pub bodies: Vec<BodyGeometry>,
}

/// A body's place and size, m, x forward, y left, z up.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyGeometry {
    /// The body's description, as [`CoordinateInfo::body`] names it.
    pub body: &'static str,
    pub centre: [f64; 3],
    /// Length, width and height; `None` where the file gives no size.
    pub size: Option<[f64; 3]>,
}

/// A place that leaves what a flexible body's equations describe: its bending shapes are beam
/// shapes between the body's ends, so a station, a pivot or a wheelset beyond them reads the
/// shapes where they mean nothing (a car body shorter than its bogie spacing, say).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "{what} at x = {x:.3} m lies beyond the ends of the {body}, {half:.3} m either side of its centre, where its bending shapes describe it; the lengths set put it there (the body's length, the bogie or the station spacing)"
)]
pub struct OutsideBody {
    /// What lies outside: "output `front_end_vertical`", "front bogie frame".
    pub what: String,
    /// m, forward.
    pub x: f64,
    pub body: &'static str,
    /// Half the body's length, m.
    pub half: f64,
}

/// The derivatives of a linear model with respect to one parameter p, sparse: the non-zero
/// entries of ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂x_k/∂p of the input positions,
/// derived symbolically by the generator (the static load has none).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Derivatives {
    entries: Vec<(Target, f64)>,
}

impl Derivatives {
    /// Every non-zero entry.
    pub fn entries(&self) -> &[(Target, f64)] {
        &self.entries
    }

    /// The non-zero entries (row, column, value) of the derivative of one kind of matrix.
    pub fn matrix(&self, kind: MatrixKind) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        self.entries
            .iter()
            .filter_map(move |&(target, value)| match target {
                Target::Matrix(k, i, j) if k == kind => Some((i, j, value)),
                _ => None,
            })
    }

    /// The non-zero derivatives (input, value) of the input positions, m per unit of p.
    pub fn input_positions(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.entries
            .iter()
            .filter_map(|&(target, value)| match target {
                Target::InputPosition(k) => Some((k, value)),
                _ => None,
            })
    }

    /// The derivative of every input position (0 where it does not move), m per unit of p.
    pub fn input_position_vector(&self, inputs: usize) -> Vec<f64> {
        let mut out = vec![0.0; inputs];
        for (k, value) in self.input_positions() {
            out[k] = value;
        }
        out
    }

    /// Whether nothing depends on the parameter.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The derivatives as dense matrices of the shapes of `zeros` (the static load stays 0).
    pub fn dense(&self, mut zeros: Matrices) -> Matrices {
        for &(target, value) in &self.entries {
            zeros.set(target, value);
        }
        zeros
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
}

/// A model with parameter values: a [`Definition`], one admissible value per parameter and the
/// running speed.
#[derive(Clone, Debug)]
pub struct Model {
    definition: &'static Definition,
    values: Vec<f64>,
    /// The running speed, m/s, of a model that declares no running-speed parameter.
    undeclared_speed: f64,
}

impl Model {
    /// The model with the values of its model file.
    pub fn new(definition: &'static Definition) -> Model {
        let values = definition
            .info
            .parameters
            .iter()
            .map(|p| p.default)
            .collect();
        Model {
            definition,
            values,
            undeclared_speed: DEFAULT_RUNNING_SPEED,
        }
    }

    /// The model with the given values (SI, in the order of [`ModelInfo::parameters`]), each
    /// checked against its range.
    pub fn with_values(
        definition: &'static Definition,
        values: &[f64],
    ) -> Result<Model, ParameterError> {
        let info = &definition.info;
        if values.len() != info.parameters.len() {
            return Err(ParameterError::Count {
                model: info.name,
                expected: info.parameters.len(),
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

    /// The generated definition: metadata, entries and their derivatives.
    pub fn definition(&self) -> &'static Definition {
        self.definition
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
        let p = &self.info().parameters[index];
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

    /// The running speed V, m/s: the value of the model's running-speed parameter, or, for a
    /// model that declares none, [`DEFAULT_RUNNING_SPEED`] until it is set.
    pub fn speed(&self) -> f64 {
        match self.info().running_speed() {
            Some(index) => self.values[index],
            None => self.undeclared_speed,
        }
    }

    /// Sets the running speed, m/s, after checking it against the range of the running-speed
    /// parameter (a model that declares none takes any positive finite speed).
    pub fn set_speed(&mut self, speed: f64) -> Result<(), ParameterError> {
        match self.info().running_speed() {
            Some(index) => self.set_index(index, speed),
            None if Interval::POSITIVE.contains(speed) => {
                self.undeclared_speed = speed;
                Ok(())
            }
            None => Err(ParameterError::OutOfRange {
                name: "running speed",
                value: speed,
                unit: "m/s",
                range: Interval::POSITIVE,
            }),
        }
    }

    /// The model with every damper parameter (a dimension of N·s/m or N·m·s) at 0, and the
    /// dampers' names: the undamped system whose natural frequencies a modal survey starts from.
    /// A damper's range says what a damper of a running vehicle may be (`c_pad > 0`), not what
    /// the undamped analysis may set it to, so it does not apply here; the creep coefficients of
    /// a wheel–rail contact are not dampers and stay as they are.
    pub fn undamped(&self) -> (Model, Vec<&'static str>) {
        let damping = [Dimension::new(1, 0, -1), Dimension::new(1, 2, -1)];
        let mut model = self.clone();
        let mut dampers = Vec::new();
        for (i, p) in self.info().parameters.iter().enumerate() {
            if damping.contains(&p.dimension) {
                model.values[i] = 0.0;
                dampers.push(p.name);
            }
        }
        (model, dampers)
    }

    /// Assembles the matrices at the current values.
    pub fn matrices(&self) -> Matrices {
        let info = self.info();
        let mut out = Matrices::zeros(
            info.coordinates.len(),
            info.inputs.len(),
            info.outputs.len(),
        );
        let entries = self.definition.entries;
        let mut values = vec![0.0; entries.len()];
        (self.definition.assemble)(&self.values, &mut values);
        for (entry, &value) in entries.iter().zip(&values) {
            out.set(entry.target, value);
        }
        out
    }

    /// Checks that every placed output and every other body lies between the ends of each body
    /// that bends (a bending coordinate's, with its length given), where its shapes hold.
    pub fn check_places(&self) -> Result<(), OutsideBody> {
        let info = self.info();
        let bending: Vec<&str> = info
            .coordinates
            .iter()
            .filter(|c| !c.bending_shape.is_empty())
            .map(|c| c.body)
            .collect();
        if bending.is_empty() {
            return Ok(());
        }
        let places = self.places();
        for flexible in places.bodies.iter().filter(|b| bending.contains(&b.body)) {
            let Some(size) = flexible.size else { continue };
            let half = 0.5 * size[0];
            // Rounding of the lengths' sums is not a place beyond the end.
            let beyond = |x: f64| (x - flexible.centre[0]).abs() > half * (1.0 + 1e-9);
            let outputs = info.outputs.iter().zip(&places.outputs);
            let stations =
                outputs.filter_map(|(o, x)| Some((format!("output `{}`", o.name), (*x)?)));
            let others = places
                .bodies
                .iter()
                .filter(|b| b.body != flexible.body)
                .map(|b| (format!("the {}", b.body), b.centre[0]));
            if let Some((what, x)) = stations.chain(others).find(|&(_, x)| beyond(x)) {
                return Err(OutsideBody {
                    what,
                    x,
                    body: flexible.body,
                    half,
                });
            }
        }
        Ok(())
    }

    /// Where the outputs and the bodies are at the current values, m: the stations along the
    /// car and the drawings' geometry follow the parameters they are written in.
    pub fn places(&self) -> Places {
        let info = self.info();
        let mut places = Places {
            outputs: info
                .outputs
                .iter()
                .map(|o| o.placed.then_some(0.0))
                .collect(),
            bodies: info
                .declarations
                .bodies
                .iter()
                .map(|b| BodyGeometry {
                    body: b.body,
                    centre: [0.0; 3],
                    size: b.sized.then_some([0.0; 3]),
                })
                .collect(),
        };
        let entries = self.definition.entries;
        // The places come after the matrices' entries: only the tail is of interest, but the
        // generated function computes every value at once.
        if !entries.iter().any(|e| e.target.is_place()) {
            return places;
        }
        let mut values = vec![0.0; entries.len()];
        (self.definition.assemble)(&self.values, &mut values);
        for (entry, &value) in entries.iter().zip(&values) {
            match entry.target {
                Target::OutputPosition(k) => places.outputs[k] = Some(value),
                Target::BodyCentre(b, axis) => places.bodies[b].centre[axis] = value,
                Target::BodySize(b, axis) => {
                    if let Some(size) = &mut places.bodies[b].size {
                        size[axis] = value;
                    }
                }
                _ => {}
            }
        }
        places
    }

    /// The derivatives of the matrices with respect to parameter `index` at the current values;
    /// empty for a parameter that no entry depends on or an index out of range.
    pub fn derivatives(&self, index: usize) -> Derivatives {
        let Some(d) = self.definition.derivatives.get(index) else {
            return Derivatives::default();
        };
        let slots = d
            .entries
            .iter()
            .filter_map(|e| match e.value {
                DerivativeValue::Computed(slot) => Some(slot + 1),
                DerivativeValue::Constant(_) => None,
            })
            .max()
            .unwrap_or(0);
        let mut computed = vec![0.0; slots];
        if let Some(compute) = d.compute {
            compute(&self.values, &mut computed);
        }
        let entries = d
            .entries
            .iter()
            .map(|e| {
                let value = match e.value {
                    DerivativeValue::Constant(v) => v,
                    DerivativeValue::Computed(slot) => computed[slot],
                };
                (e.target, value)
            })
            .collect();
        Derivatives { entries }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    const MASS: Target = Target::Matrix(MatrixKind::M, 0, 0);
    const STIFFNESS: Target = Target::Matrix(MatrixKind::K, 0, 0);
    const INPUT_STIFFNESS: Target = Target::Matrix(MatrixKind::Ku, 0, 0);
    const OUTPUT: Target = Target::Matrix(MatrixKind::Co, 0, 0);

    /// A parameter of the test models: SI unit and range.
    const fn parameter(
        name: &'static str,
        default: f64,
        unit: &'static str,
        dimension: Dimension,
        range: Interval,
    ) -> ParameterInfo {
        ParameterInfo {
            name,
            default,
            unit,
            dimension,
            written: "",
            written_unit: unit,
            range,
            description: name,
            source: "test",
        }
    }

    /// A mass m on a spring k to the ground with an input u through the spring, written by
    /// hand: parameters m ∈ (0, ∞), k ∈ [0, ∞) and a running speed v.
    pub(crate) static ONE_MASS: Definition = Definition {
        info: ModelInfo {
            name: "one_mass",
            description: "a mass on a spring",
            coordinates: &[CoordinateInfo {
                name: "z",
                description: "mass displacement",
                body: "mass",
                motion: Motion::Vertical,
                bending_shape: &[],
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
                placed: false,
            }],
            declarations: Declarations {
                running_speed: Some(2),
                ..Declarations::NONE
            },
            parameters: &[
                parameter("m", 2.0, "kg", Dimension::new(1, 0, 0), Interval::POSITIVE),
                parameter(
                    "k",
                    8.0,
                    "N/m",
                    Dimension::new(1, 0, -2),
                    Interval::NON_NEGATIVE,
                ),
                parameter("v", 10.0, "m/s", Dimension::SPEED, Interval::POSITIVE),
            ],
        },
        entries: &[
            Entry {
                target: MASS,
                symbolic: "m",
            },
            Entry {
                target: STIFFNESS,
                symbolic: "k",
            },
            Entry {
                target: INPUT_STIFFNESS,
                symbolic: "k",
            },
            Entry {
                target: OUTPUT,
                symbolic: "1",
            },
        ],
        assemble: |p, values| {
            values[0] = p[0];
            values[1] = p[1];
            values[2] = p[1];
            values[3] = 1.0;
        },
        derivatives: &[
            ParameterDerivatives {
                entries: &[DerivativeEntry {
                    target: MASS,
                    value: DerivativeValue::Constant(1.0),
                }],
                compute: None,
            },
            ParameterDerivatives {
                entries: &[
                    DerivativeEntry {
                        target: STIFFNESS,
                        value: DerivativeValue::Constant(1.0),
                    },
                    DerivativeEntry {
                        target: INPUT_STIFFNESS,
                        value: DerivativeValue::Computed(0),
                    },
                ],
                // A computed slot, as the generator writes for entries that depend on values.
                compute: Some(|_, values| values[0] = 1.0),
            },
            ParameterDerivatives::NONE,
        ],
        source_sha256: "",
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
        assert_eq!(model.speed(), 20.0);
        assert_eq!(model.info().parameters[1].name, "k");
        let matrices = model.matrices();
        assert_eq!(
            (matrices.m[(0, 0)], matrices.k[(0, 0)], matrices.ku[(0, 0)]),
            (3.0, 5.0, 5.0)
        );
        assert_eq!(matrices.co[(0, 0)], 1.0);
        let d = model.derivatives(1);
        assert_eq!(d.entries(), &[(STIFFNESS, 1.0), (INPUT_STIFFNESS, 1.0)]);
        assert_eq!(d.matrix(MatrixKind::Ku).collect::<Vec<_>>(), [(0, 0, 1.0)]);
        assert!(model.derivatives(2).is_empty() && model.derivatives(7).is_empty());
    }

    #[test]
    fn a_model_without_a_running_speed_has_the_default_one() {
        static NO_SPEED: Definition = Definition {
            info: ModelInfo {
                declarations: Declarations::NONE,
                ..ONE_MASS.info
            },
            entries: ONE_MASS.entries,
            assemble: ONE_MASS.assemble,
            derivatives: ONE_MASS.derivatives,
            source_sha256: "",
        };
        let mut model = Model::new(&NO_SPEED);
        assert_eq!(model.speed(), DEFAULT_RUNNING_SPEED);
        assert_eq!(model.values()[2], 10.0, "no parameter is the speed");
        model.set_speed(44.0).unwrap();
        assert_eq!((model.speed(), model.values()[2]), (44.0, 10.0));
        assert!(model.set_speed(0.0).is_err() && model.set_speed(f64::NAN).is_err());
        let mut declared = Model::new(&ONE_MASS);
        declared.set_speed(12.0).unwrap();
        assert_eq!(declared.values()[2], 12.0);
    }
}
