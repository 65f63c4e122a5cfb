//! The generator checked without Symbolica: every model of models/ is linearised a second way,
//! by evaluating its energies and forces from the parsed file with hyper-dual numbers
//! (`model_dsl::numeric`), at several random parameter points; the generated matrices must
//! agree entry by entry.

use railride::models;
use railride::runtime::Model;
use railride::runtime::nalgebra::DMatrix;

/// A small deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn compare(model: &str, name: &str, generated: &DMatrix<f64>, numeric: &[Vec<f64>]) {
    assert_eq!(generated.nrows(), numeric.len(), "{model} {name}: rows");
    let scale = numeric
        .iter()
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(generated.amax())
        .max(1e-300);
    for (i, row) in numeric.iter().enumerate() {
        assert_eq!(generated.ncols(), row.len(), "{model} {name}: columns");
        for (j, &n) in row.iter().enumerate() {
            let g = generated[(i, j)];
            assert!(
                (g - n).abs() <= 1e-10 * scale,
                "{model}: {name}[{i}][{j}] generated {g}, numeric {n}"
            );
        }
    }
}

#[test]
fn generated_matrices_equal_the_numeric_linearisation() {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    assert!(!models::ALL.is_empty());
    for definition in models::ALL {
        let info = &definition.info;
        let path = format!("{root}/models/{}.lag", info.name);
        let source = std::fs::read_to_string(&path).unwrap();
        let parsed = model_dsl::parse_model(&path, &source).unwrap();
        for point in 0..3 {
            // The defaults first, then each parameter scaled by a random factor in [0.5, 1.5].
            let values: Vec<f64> = info
                .parameters
                .iter()
                .map(|p| {
                    if point == 0 {
                        p.default
                    } else {
                        p.default * (0.5 + rng.uniform())
                    }
                })
                .collect();
            let g = Model::with_values(definition, &values).unwrap().matrices();
            let n = model_dsl::numeric::linearise(&parsed, &values);
            let m = info.name;
            compare(m, "M", &g.m, &n.m);
            compare(m, "C", &g.c, &n.c);
            compare(m, "K", &g.k, &n.k);
            compare(m, "Ku", &g.ku, &n.ku);
            compare(m, "Cu", &g.cu, &n.cu);
            compare(m, "Co", &g.co, &n.co);
            let load = DMatrix::from_column_slice(g.static_load.len(), 1, g.static_load.as_slice());
            let numeric_load: Vec<Vec<f64>> = n.static_load.iter().map(|&v| vec![v]).collect();
            compare(m, "static load", &load, &numeric_load);
            for (a, b) in g.input_positions.iter().zip(&n.input_positions) {
                assert!(
                    (a - b).abs() <= 1e-12 * a.abs().max(1.0),
                    "{m}: input position {a} vs {b}"
                );
            }
        }
    }
}
