//! What the engine computes: the complex responses of every output to a unit profile of each
//! excitation at a list of frequencies, and the one-sided PSDs of the outputs they give.

use std::f64::consts::PI;

use num_complex::Complex64;

use crate::model::Component;

/// The complex responses y_oe(f) of every output o to a unit-PSD profile of each excitation e
/// (see [`InputGeometry::excitations`]), at a list of frequencies, so that
/// S_o(f) = Σ_e S_c(e)(f)·|y_oe(f)|². The responses of decoupled subsystems add before the
/// magnitude is taken, since the same profiles drive them all.
///
/// A subsystem's responses hold only the rows (excitation, output) it reaches, the others being
/// zero: a coach's vertical subsystem never sees the alignment nor moves a lateral output, and
/// storing (and adding) the empty rows cost a sixth of a modal sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Responses {
    frequencies: usize,
    outputs: usize,
    /// The component of each excitation.
    components: Vec<Component>,
    /// For each (e·outputs + o), the index of its stored row; `None` for a zero row.
    rows: Vec<Option<usize>>,
    /// Re and Im of y, indexed [row·frequencies + i].
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Responses {
    /// Zero responses with every row stored.
    pub(crate) fn zeros(
        components: Vec<Component>,
        frequencies: usize,
        outputs: usize,
    ) -> Responses {
        let all = components.len() * outputs;
        Responses::with_rows(
            components,
            frequencies,
            outputs,
            (0..all).map(Some).collect(),
        )
    }

    /// Zero responses that store only the rows `reached` (excitation, output), the others
    /// zero for good.
    pub(crate) fn reaching(
        components: Vec<Component>,
        frequencies: usize,
        outputs: usize,
        reached: impl IntoIterator<Item = (usize, usize)>,
    ) -> Responses {
        let mut rows = vec![None; components.len() * outputs];
        let mut count = 0;
        for (e, o) in reached {
            let row = &mut rows[e * outputs + o];
            if row.is_none() {
                *row = Some(count);
                count += 1;
            }
        }
        Responses::with_rows(components, frequencies, outputs, rows)
    }

    fn with_rows(
        components: Vec<Component>,
        frequencies: usize,
        outputs: usize,
        rows: Vec<Option<usize>>,
    ) -> Responses {
        let len = rows.iter().flatten().count() * frequencies;
        Responses {
            frequencies,
            outputs,
            components,
            rows,
            re: vec![0.0; len],
            im: vec![0.0; len],
        }
    }

    /// The responses of `chunks`, each of the same rows at consecutive frequencies, one after
    /// the other.
    pub(crate) fn stitched(chunks: &[Responses]) -> Responses {
        let Some(first) = chunks.first() else {
            return Responses::with_rows(Vec::new(), 0, 0, Vec::new());
        };
        let frequencies: usize = chunks.iter().map(|c| c.frequencies).sum();
        let mut out = Responses::with_rows(
            first.components.clone(),
            frequencies,
            first.outputs,
            first.rows.clone(),
        );
        let stored = first.rows.iter().flatten().count();
        let mut at = 0;
        for chunk in chunks {
            for row in 0..stored {
                let (from, to) = (row * chunk.frequencies, row * frequencies + at);
                let len = chunk.frequencies;
                out.re[to..to + len].copy_from_slice(&chunk.re[from..from + len]);
                out.im[to..to + len].copy_from_slice(&chunk.im[from..from + len]);
            }
            at += chunk.frequencies;
        }
        out
    }

    /// The stored row of (excitation, output), as a range of `re` and `im`.
    #[inline]
    fn row(&self, excitation: usize, output: usize) -> Option<std::ops::Range<usize>> {
        let row = self.rows[excitation * self.outputs + output]?;
        Some(row * self.frequencies..(row + 1) * self.frequencies)
    }

    /// Adds re + i·im to y_oe of excitation e and output o at frequency index i.
    #[inline]
    pub(crate) fn add_at(
        &mut self,
        excitation: usize,
        output: usize,
        frequency: usize,
        re: f64,
        im: f64,
    ) {
        let row = self
            .row(excitation, output)
            .expect("a response is added only where it is stored");
        self.re[row.start + frequency] += re;
        self.im[row.start + frequency] += im;
    }

    /// Adds `other`'s stored rows to these, which store every row `other` does.
    pub(crate) fn add(&mut self, other: &Responses) {
        for e in 0..self.components.len() {
            for o in 0..self.outputs {
                let Some(from) = other.row(e, o) else {
                    continue;
                };
                let to = self.row(e, o).expect("the sum stores every row");
                for (a, b) in self.re[to.clone()].iter_mut().zip(&other.re[from.clone()]) {
                    *a += b;
                }
                for (a, b) in self.im[to].iter_mut().zip(&other.im[from]) {
                    *a += b;
                }
            }
        }
    }

    /// The number of frequencies.
    pub fn frequencies(&self) -> usize {
        self.frequencies
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The component of each excitation, in excitation order.
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// y_oe of excitation e and output o at frequency index i.
    #[inline]
    pub fn value(&self, excitation: usize, output: usize, frequency: usize) -> Complex64 {
        match self.row(excitation, output) {
            Some(row) => Complex64::new(
                self.re[row.start + frequency],
                self.im[row.start + frequency],
            ),
            None => Complex64::new(0.0, 0.0),
        }
    }
}

/// Σ_e S_e(f_i)·|Σ_p y_oe,p(f_i)|² of every output, indexed [o·frequencies + i]: the PSDs of
/// the outputs from the responses `parts` of decoupled subsystems (added before the magnitude
/// is taken) and the PSD levels S_e of each excitation at the frequencies (`levels[e][i]`).
/// Row by row through one scratch row, since the responses of one excitation and output are
/// contiguous: no total of the parts is stored.
pub(crate) fn output_power(
    parts: &[&Responses],
    levels: &[Vec<f64>],
    outputs: usize,
    frequencies: usize,
) -> Vec<f64> {
    let mut power = vec![0.0; outputs * frequencies];
    let (mut re, mut im) = (vec![0.0; frequencies], vec![0.0; frequencies]);
    for (e, level) in levels.iter().enumerate() {
        for (o, total) in power.chunks_exact_mut(frequencies).enumerate() {
            // An output that no part moves under this excitation gets nothing from it.
            if parts.iter().all(|part| part.row(e, o).is_none()) {
                continue;
            }
            re.fill(0.0);
            im.fill(0.0);
            for part in parts {
                let Some(row) = part.row(e, o) else {
                    continue;
                };
                for (sum, y) in re.iter_mut().zip(&part.re[row.clone()]) {
                    *sum += y;
                }
                for (sum, y) in im.iter_mut().zip(&part.im[row]) {
                    *sum += y;
                }
            }
            let y = re.iter().zip(&im);
            for ((total, &s), (re, im)) in total.iter_mut().zip(level).zip(y) {
                *total += s * (re * re + im * im);
            }
        }
    }
    power
}

/// One-sided PSDs of the outputs at a list of frequencies, output by output.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectra {
    /// The frequencies, Hz.
    pub frequencies: Vec<f64>,
    outputs: usize,
    /// values[o·frequencies + i]: output o at frequency i.
    values: Vec<f64>,
}

impl Spectra {
    /// The spectra with `values[o·frequencies + i]` of output o at frequency i.
    pub(crate) fn new(frequencies: Vec<f64>, outputs: usize, values: Vec<f64>) -> Spectra {
        debug_assert_eq!(values.len(), outputs * frequencies.len());
        Spectra {
            frequencies,
            outputs,
            values,
        }
    }

    /// The PSD of output `o` at every frequency (m²/Hz for displacement, (m/s²)²/Hz for
    /// acceleration).
    pub fn output(&self, o: usize) -> &[f64] {
        let nf = self.frequencies.len();
        &self.values[o * nf..(o + 1) * nf]
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The acceleration PSD (2πf)⁴·S of a displacement PSD S.
    pub fn acceleration(&self) -> Spectra {
        let nf = self.frequencies.len();
        let mut values = self.values.clone();
        for chunk in values.chunks_mut(nf.max(1)) {
            for (v, &f) in chunk.iter_mut().zip(&self.frequencies) {
                *v *= acceleration_factor(f);
            }
        }
        Spectra {
            frequencies: self.frequencies.clone(),
            outputs: self.outputs,
            values,
        }
    }

    /// The spectra at the frequencies of indices `range`.
    pub fn select(&self, range: std::ops::Range<usize>) -> Spectra {
        let nf = self.frequencies.len();
        let values = (0..self.outputs)
            .flat_map(|o| {
                self.values[o * nf + range.start..o * nf + range.end]
                    .iter()
                    .copied()
            })
            .collect();
        Spectra {
            frequencies: self.frequencies[range].to_vec(),
            outputs: self.outputs,
            values,
        }
    }
}

/// (2πf)⁴, the factor from a displacement PSD to an acceleration PSD.
pub fn acceleration_factor(frequency: f64) -> f64 {
    (2.0 * PI * frequency).powi(4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A part that stores only the rows it reaches adds to another that stores them all as the
    /// same responses stored densely would: S_o = Σ_e S_e·|Σ_parts y_oe|², a row a part lacks
    /// counting as zero.
    #[test]
    fn parts_that_store_some_rows_add_as_dense_ones() {
        let components = vec![Component::Vertical, Component::Alignment];
        let (frequencies, outputs) = (3, 2);
        let mut dense = Responses::zeros(components.clone(), frequencies, outputs);
        let mut sparse = Responses::reaching(components.clone(), frequencies, outputs, [(1, 0)]);
        let mut sparse_as_dense = Responses::zeros(components.clone(), frequencies, outputs);
        for i in 0..frequencies {
            for e in 0..2 {
                for o in 0..2 {
                    let y = (1 + e + 2 * o + 4 * i) as f64;
                    dense.add_at(e, o, i, y, -0.5 * y);
                }
            }
            sparse.add_at(1, 0, i, 0.25 * i as f64, 1.0);
            sparse_as_dense.add_at(1, 0, i, 0.25 * i as f64, 1.0);
        }
        assert_eq!(sparse.value(0, 1, 2), Complex64::new(0.0, 0.0));
        let levels = vec![vec![1.0, 2.0, 3.0], vec![0.5, 0.25, 4.0]];
        let mixed = output_power(&[&dense, &sparse], &levels, outputs, frequencies);
        let reference = output_power(&[&dense, &sparse_as_dense], &levels, outputs, frequencies);
        assert_eq!(mixed, reference);
        // By hand at output 0, frequency 2: |y_00|² S_0 + |y_10 + y'_10|² S_1.
        let (y00, y10) = (Complex64::new(9.0, -4.5), Complex64::new(10.0, -5.0));
        let expected = y00.norm_sqr() * 3.0 + (y10 + Complex64::new(0.5, 1.0)).norm_sqr() * 4.0;
        assert!((mixed[2] - expected).abs() <= 1e-12 * expected);
        // And the sum of the parts holds both.
        let mut total = Responses::zeros(components, frequencies, outputs);
        total.add(&dense);
        total.add(&sparse);
        assert_eq!(total.value(1, 0, 2), Complex64::new(10.5, -4.0));
    }
}
