//! The controller's initial identifier weights from the offline fit to the plant of eq. (1)
//! (crates/closed-loop/src/fit.rs, `default_fit`): prints them with the fit's residuals and,
//! with `--write`, writes them as the start values of modelDescription/FlexibleJointController.xml
//! (the one declaration of the controller's parameters; rebuild and repack afterwards). The test
//! `the_default_weights_are_the_fit_bit_for_bit` checks that the committed start values are
//! what this writes.
//!
//! cargo run --release --example fit_weights [-- --write]

use flexible_joint_controller::ControllerParams;
use flexible_joint_loop::fit::default_fit;

/// The start values of each fitted parameter as the declaration writes them: row-major, each
/// number in Rust's shortest form that reads back to the same bits.
fn fitted_start_values(p: &ControllerParams) -> Vec<(&'static str, String)> {
    let id = &p.hodnn.identifier;
    let join = |values: Vec<f64>| {
        values
            .iter()
            .map(|v| format!("{v}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let matrix = |m: &[[f64; 2]; 2]| join(m.iter().flatten().copied().collect());
    vec![
        (
            "identifier.a",
            join(id.a.iter().flatten().copied().collect()),
        ),
        (
            "identifier.theta_h2",
            join(id.theta_h2.iter().flatten().copied().collect()),
        ),
        (
            "identifier.theta_h4",
            join(id.theta_h4.iter().flatten().copied().collect()),
        ),
        ("identifier.theta_g2", matrix(&id.theta_g[1])),
        ("identifier.theta_g4", matrix(&id.theta_g[3])),
        ("identifier.theta_g2c", matrix(&id.theta_g2c)),
        ("identifier.theta_g2cc", matrix(&id.theta_g2cc)),
        ("identifier.beta2", join(id.beta2.to_vec())),
        ("identifier.gamma2", join(id.gamma2.to_vec())),
        ("identifier.b4", join(id.b4.to_vec())),
        (
            "identifier.theta_v",
            join(id.theta_v.iter().flatten().copied().collect()),
        ),
        ("identifier.k4", join(id.k4.to_vec())),
    ]
}

/// `xml` with the `start` attribute of the element declaring `name` set to `value`; a list of
/// zeros stays written as one 0.
fn set_start(xml: &str, name: &str, value: &str) -> String {
    let key = format!("name=\"{name}\"");
    let at = xml
        .find(&key)
        .unwrap_or_else(|| panic!("{name} is not declared"));
    let end_of_element = at + xml[at..].find("/>").expect("the element ends");
    let start = at
        + xml[at..end_of_element]
            .find("start=\"")
            .unwrap_or_else(|| panic!("{name} has no start value"))
        + "start=\"".len();
    let stop = start + xml[start..].find('"').expect("the attribute ends");
    let value = if value.split(' ').all(|v| v == "0") {
        "0"
    } else {
        value
    };
    format!("{}{value}{}", &xml[..start], &xml[stop..])
}

fn main() {
    let mut p = ControllerParams::default_configuration();
    let report = default_fit(&mut p.hodnn);
    println!(
        "relative residuals of rows 2 (joint 1, 2) and 4 (joint 1, 2): {:?}",
        report.relative_residual
    );
    let values = fitted_start_values(&p);
    for (name, value) in &values {
        println!("{name}: {value}");
    }
    if std::env::args().any(|a| a == "--write") {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/FlexibleJointController.xml"
        );
        let mut xml = std::fs::read_to_string(path).expect("the declaration");
        for (name, value) in &values {
            xml = set_start(&xml, name, value);
        }
        std::fs::write(path, xml).expect("written");
        println!("wrote modelDescription/FlexibleJointController.xml");
    }
}
