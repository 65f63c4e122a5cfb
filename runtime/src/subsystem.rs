//! The partition of a model into the subsystems that its mass, damping and stiffness matrices
//! couple: coordinates that no entry of M, C or K links (a symmetric vehicle's vertical and
//! lateral motions) move independently, so each subsystem is decomposed and solved on its own,
//! which is exact and, the cost growing as the cube of the size, much cheaper.

use nalgebra::DVector;

use crate::model::Matrices;
use crate::partition::DisjointSets;

/// A set of coordinates that M, C and K couple, with the inputs that drive it and the outputs
/// that see it: the model's matrices restricted to its rows and columns (all inputs and outputs
/// kept, so indices stay the model's).
#[derive(Clone, Debug, PartialEq)]
pub struct Subsystem {
    /// The model's coordinates in the subsystem, ascending.
    pub coordinates: Vec<usize>,
    /// The inputs with a non-zero entry of Ku or Cu in its rows.
    pub inputs: Vec<usize>,
    /// The outputs with a non-zero entry of Co in its columns.
    pub outputs: Vec<usize>,
    pub matrices: Matrices,
}

impl Subsystem {
    /// Whether an input drives it and an output sees it, so that it adds to the responses.
    pub fn is_driven(&self) -> bool {
        !self.inputs.is_empty() && !self.outputs.is_empty()
    }
}

/// Every subsystem of a model (of checked `matrices`), driven or not, in the order of its
/// smallest coordinate; the responses of the driven ones add up to the model's, and the modes of
/// all of them are the model's.
pub fn subsystems(matrices: &Matrices) -> Vec<Subsystem> {
    let (r, o) = (matrices.ku.ncols(), matrices.co.nrows());
    coupled_sets(matrices)
        .into_iter()
        .map(|coords| {
            let inputs = (0..r)
                .filter(|&k| {
                    coords
                        .iter()
                        .any(|&i| matrices.ku[(i, k)] != 0.0 || matrices.cu[(i, k)] != 0.0)
                })
                .collect();
            let outputs = (0..o)
                .filter(|&y| coords.iter().any(|&i| matrices.co[(y, i)] != 0.0))
                .collect();
            Subsystem {
                inputs,
                outputs,
                matrices: Matrices {
                    m: matrices.m.select_rows(&coords).select_columns(&coords),
                    c: matrices.c.select_rows(&coords).select_columns(&coords),
                    k: matrices.k.select_rows(&coords).select_columns(&coords),
                    ku: matrices.ku.select_rows(&coords),
                    cu: matrices.cu.select_rows(&coords),
                    static_load: DVector::zeros(coords.len()),
                    co: matrices.co.select_columns(&coords),
                    input_positions: matrices.input_positions.clone(),
                },
                coordinates: coords,
            }
        })
        .collect()
}

/// The sets of coordinates that M, C and K couple (connected components of their sparsity
/// pattern), each sorted, in order of their smallest coordinate.
fn coupled_sets(matrices: &Matrices) -> Vec<Vec<usize>> {
    let n = matrices.m.nrows();
    let mut sets = DisjointSets::new(n);
    for j in 0..n {
        for i in 0..n {
            let coupled = [&matrices.m, &matrices.c, &matrices.k]
                .iter()
                .any(|a| a[(i, j)] != 0.0);
            if i != j && coupled {
                sets.join(i, j);
            }
        }
    }
    sets.sets()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn uncoupled_coordinates_are_separate_subsystems() {
        // Coordinates 0 and 2 coupled by K, 1 on its own and not driven; one input into 2.
        let mut m = Matrices::zeros(3, 1, 1);
        m.m = DMatrix::identity(3, 3);
        m.k = DMatrix::from_row_slice(3, 3, &[2.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 2.0]);
        m.ku[(2, 0)] = 1.0;
        m.co[(0, 0)] = 1.0;
        let parts = subsystems(&m);
        assert_eq!(parts.len(), 2);
        assert_eq!(
            (parts[0].coordinates.clone(), parts[1].coordinates.clone()),
            (vec![0, 2], vec![1])
        );
        assert!(parts[0].is_driven() && !parts[1].is_driven());
        assert_eq!(parts[0].matrices.k[(0, 1)], -1.0);
        assert_eq!(parts[0].matrices.ku[(1, 0)], 1.0);
    }
}
