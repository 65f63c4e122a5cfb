//! The objectives of a suspension optimisation on rajdhani37: each value is `ride`'s figure,
//! and each exact gradient equals five-point central differences of the whole ride analysis
//! within 1e-5 relative, for the secondary suspension's four parameters.

use railride::models::rajdhani37;
use railride::runtime::bands::{SampledPsd, log_spaced};
use railride::runtime::objective::{Objective, evaluate};
use railride::runtime::response::IfUnstable;
use railride::runtime::ride;
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

use crate::support::derivative::five_point;

#[test]
fn the_objectives_gradients_are_central_differences_of_the_ride() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let info = coach.info();
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    let names = ["k_bbf_z", "c_bbf_z", "k_bbf_y", "c_bbf_y"];
    let parameters: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let point = |model: &Model| OperatingPoint::new(model.clone(), Track::default()).unwrap();
    let base = ride::analyse(&point(&coach), &frequencies, IfUnstable::Fail).unwrap();
    for text in [
        "wz:body_vertical+0.5*wz:body_lateral",
        "aw:body_lateral",
        "rms:body_vertical:1:20",
        "nmv:body",
    ] {
        let objective = Objective::parse(text, info).unwrap();
        let exact = evaluate(&point(&coach), &objective, &frequencies, &parameters).unwrap();
        // The value is ride's own figure.
        let o = |name: &str| base.outputs.iter().find(|o| o.name == name).unwrap();
        let expected = match text {
            "wz:body_vertical+0.5*wz:body_lateral" => {
                o("body_vertical").sperling_wz + 0.5 * o("body_lateral").sperling_wz
            }
            "aw:body_lateral" => o("body_lateral").weighted_rms,
            "nmv:body" => {
                base.places
                    .iter()
                    .find(|p| p.place == "body")
                    .unwrap()
                    .n_mv_estimate
            }
            // The rms over 1–20 Hz of ride's PSD.
            _ => SampledPsd::new(&frequencies, &o("body_vertical").psd)
                .unwrap()
                .integral(1.0, 20.0)
                .unwrap()
                .sqrt(),
        };
        assert!((exact.value - expected).abs() <= 1e-14 * expected, "{text}");
        for ((name, &p), &g) in names.iter().zip(&parameters).zip(&exact.gradient) {
            let value = coach.values()[p];
            let at = |v: f64| {
                let mut m = coach.clone();
                m.set_index(p, v).unwrap();
                evaluate(&point(&m), &objective, &frequencies, &[])
                    .unwrap()
                    .value
            };
            // Steps of 1 %: the five-point stencil's error is of h⁴, 1e-8, and the rounding of
            // the figures (about 1e-12 of them) costs less than 1e-7 of a weak derivative.
            let h = 1e-2 * value;
            let difference = five_point(at, value, h);
            // A vertical figure does not move with a lateral parameter at all: 0 against 0.
            let error = match (g, difference) {
                (0.0, 0.0) => 0.0,
                _ => (g - difference).abs() / g.abs().max(difference.abs()),
            };
            println!(
                "{text}, ∂/∂{name}: exact {g:.6e}, central difference {difference:.6e}, relative {error:.1e}"
            );
            assert!(error <= 1e-5, "{text} ∂/∂{name}: {g} vs {difference}");
        }
    }
}

#[test]
fn an_objective_names_what_it_cannot_read() {
    let info = rajdhani37::DEFINITION.info.clone();
    let error = |text: &str| Objective::parse(text, &info).unwrap_err().to_string();
    assert!(error("wz:nose").contains("`nose` is not an output of rajdhani37"));
    assert!(error("comfort:body").contains("none of wz:OUTPUT, aw:OUTPUT"));
    assert!(error("-1*wz:body_vertical").contains("a weight must be positive, not -1"));
    assert!(error("rms:body_vertical:20:1").contains("0 < LO < HI"));
    assert!(error("nmv:roof").contains("`roof` is not a place"));
}
