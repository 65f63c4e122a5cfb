//! The dimension of a quantity: its powers of mass, length and time (radians count as a pure
//! number). It tells a stiffness from a mass, so that a value written with a unit can be checked
//! against the parameter it sets without reading the parameter's unit again.

/// The powers of mass, length and time of a quantity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Dimension {
    pub mass: i32,
    pub length: i32,
    pub time: i32,
}

/// The dimensions a vehicle model's parameters have, by name.
const NAMES: &[(Dimension, &str)] = &[
    (Dimension::new(0, 0, 0), "pure number"),
    (Dimension::new(1, 0, 0), "mass"),
    (Dimension::new(0, 1, 0), "length"),
    (Dimension::new(0, 0, 1), "time"),
    (Dimension::new(0, 1, -1), "speed"),
    (Dimension::new(0, 1, -2), "acceleration"),
    (Dimension::new(0, 0, -1), "frequency"),
    (Dimension::new(1, 1, -2), "force"),
    (Dimension::new(1, 0, -2), "stiffness"),
    (Dimension::new(1, 0, -1), "damping coefficient"),
    (Dimension::new(1, 2, 0), "moment of inertia"),
    (Dimension::new(1, 2, -2), "torque or rotational stiffness"),
    (Dimension::new(1, 2, -1), "rotational damping"),
    (Dimension::new(1, 3, -2), "force times area"),
    (Dimension::new(1, -1, -2), "pressure"),
    (Dimension::new(0, 2, 0), "area"),
];

impl Dimension {
    /// A pure number.
    pub const NONE: Dimension = Dimension::new(0, 0, 0);
    /// A speed, m/s.
    pub const SPEED: Dimension = Dimension::new(0, 1, -1);

    pub const fn new(mass: i32, length: i32, time: i32) -> Dimension {
        Dimension { mass, length, time }
    }

    /// "stiffness", "length": the name of a dimension a vehicle model uses, if it is one.
    pub fn name(self) -> Option<&'static str> {
        NAMES
            .iter()
            .find(|(d, _)| *d == self)
            .map(|(_, name)| *name)
    }

    /// "stiffness (kg·s^-2)", "length (m)", or the powers for a dimension without a name.
    pub fn describe(self) -> String {
        let mut powers = Vec::new();
        for (symbol, power) in [("kg", self.mass), ("m", self.length), ("s", self.time)] {
            match power {
                0 => {}
                1 => powers.push(symbol.to_string()),
                p => powers.push(format!("{symbol}^{p}")),
            }
        }
        let base = if powers.is_empty() {
            "1".to_string()
        } else {
            powers.join("·")
        };
        match self.name() {
            Some(name) => format!("{name} ({base})"),
            None => format!("quantity in {base}"),
        }
    }

    /// The dimension of this quantity times `other` to the power `power`.
    pub fn times(self, other: Dimension, power: i32) -> Dimension {
        Dimension::new(
            self.mass + power * other.mass,
            self.length + power * other.length,
            self.time + power * other.time,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dimensions_have_names_and_powers() {
        let stiffness = Dimension::new(1, 0, -2);
        assert_eq!(stiffness.describe(), "stiffness (kg·s^-2)");
        assert_eq!(Dimension::SPEED.describe(), "speed (m·s^-1)");
        assert_eq!(Dimension::NONE.describe(), "pure number (1)");
        assert_eq!(Dimension::new(2, 0, 0).describe(), "quantity in kg^2");
        let force = Dimension::new(1, 1, -2);
        assert_eq!(force.times(Dimension::new(0, 1, 0), -1), stiffness);
    }
}
