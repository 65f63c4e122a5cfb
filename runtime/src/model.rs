//! The model interface of the analyses. Each generated model module provides one static
//! [`Definition`]: its metadata (coordinates, inputs, outputs, parameters with their ranges,
//! study groups, output places, report frequencies, the symbolic entries) and the functions that
//! assemble `M q̈ + C q̇ + K q = Ku u + Cu u̇` and its parameter derivatives. [`Model`] is the one
//! model type of the runtime: a definition with parameter values, every value checked against
//! its parameter's range.

use nalgebra::{DMatrix, DVector};

pub use model_dsl::vocabulary::{Axis, Direction, Interval, MatrixKind, Motion};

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
    pub direction: Direction,
}

/// An output: a linear combination of coordinates whose acceleration is judged.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub direction: Direction,
}

/// A model parameter as written in the model file.
#[derive(Clone, Debug, PartialEq)]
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

/// Everything about a model that does not depend on its parameter values.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub name: &'static str,
    pub description: &'static str,
    pub coordinates: &'static [CoordinateInfo],
    pub inputs: &'static [InputInfo],
    pub outputs: &'static [OutputInfo],
    pub parameters: &'static [ParameterInfo],
    /// Index into [`ModelInfo::parameters`] of the running speed (m/s), if the model has one.
    pub running_speed: Option<usize>,
    pub groups: &'static [GroupInfo],
    pub places: &'static [PlaceInfo],
    pub reports: &'static [ReportInfo],
    /// The non-zero entries of every matrix, symbolically, as the generator derived them.
    pub symbolic: &'static [SymbolicEntry],
}

impl ModelInfo {
    /// Index of the named parameter.
    pub fn parameter_index(&self, name: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.name == name)
    }

    /// The named study group.
    pub fn group(&self, name: &str) -> Option<&'static GroupInfo> {
        self.groups.iter().find(|g| g.name == name)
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

/// What a generated model module provides: metadata and the assembly of its matrices.
#[derive(Debug)]
pub struct Definition {
    pub info: ModelInfo,
    /// The matrices at parameter values in SI units, in the order of
    /// [`ModelInfo::parameters`]; [`Model`] always passes exactly that many values.
    pub matrices: fn(&[f64]) -> Matrices,
    /// The derivatives of the matrices with respect to the parameter of the given index, at the
    /// given values; zero for an index out of range.
    pub derivatives: fn(&[f64], usize) -> Derivatives,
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

impl Matrices {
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
        let values = definition
            .info
            .parameters
            .iter()
            .map(|p| p.default)
            .collect();
        Model { definition, values }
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

    /// The running speed, m/s, if the model has one.
    pub fn speed(&self) -> Option<f64> {
        self.info().running_speed.map(|i| self.values[i])
    }

    /// Sets the running speed, m/s.
    pub fn set_speed(&mut self, speed: f64) -> Result<(), ParameterError> {
        match self.info().running_speed {
            Some(index) => self.set_index(index, speed),
            None => Err(ParameterError::NoRunningSpeed {
                model: self.info().name,
            }),
        }
    }

    /// Assembles the matrices at the current values.
    pub fn matrices(&self) -> Matrices {
        (self.definition.matrices)(&self.values)
    }

    /// The derivatives of the matrices with respect to parameter `index` at the current values.
    pub fn derivatives(&self, index: usize) -> Derivatives {
        (self.definition.derivatives)(&self.values, index)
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
                direction: Direction::Vertical,
            }],
            outputs: &[OutputInfo {
                name: "mass",
                description: "mass displacement",
                direction: Direction::Vertical,
            }],
            parameters: &[
                ParameterInfo {
                    name: "m",
                    default: 2.0,
                    unit: "kg",
                    written: "2 kg",
                    range: Interval::new(0.0, false, f64::INFINITY, false),
                    description: "mass",
                    source: "test",
                },
                ParameterInfo {
                    name: "k",
                    default: 8.0,
                    unit: "N/m",
                    written: "8 N/m",
                    range: Interval::new(0.0, true, f64::INFINITY, false),
                    description: "stiffness",
                    source: "test",
                },
                ParameterInfo {
                    name: "v",
                    default: 10.0,
                    unit: "m/s",
                    written: "10 m/s",
                    range: Interval::new(0.0, false, f64::INFINITY, false),
                    description: "speed",
                    source: "test",
                },
            ],
            running_speed: Some(2),
            groups: &[],
            places: &[],
            reports: &[],
            symbolic: &[],
        },
        matrices: |p| {
            let mut out = Matrices::zeros(1, 1, 1);
            out.m[(0, 0)] = p[0];
            out.k[(0, 0)] = p[1];
            out.ku[(0, 0)] = p[1];
            out.co[(0, 0)] = 1.0;
            out
        },
        derivatives: |_, index| {
            let mut d = Derivatives::zeros(1, 1, 1);
            match index {
                0 => d.m[(0, 0)] = 1.0,
                1 => (d.k[(0, 0)], d.ku[(0, 0)]) = (1.0, 1.0),
                _ => {}
            }
            d
        },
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
        assert_eq!(model.matrices().k[(0, 0)], 5.0);
        assert_eq!(model.derivatives(1).ku[(0, 0)], 1.0);
    }
}
