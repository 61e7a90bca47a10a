//! A check the FMU crates run in their tests on their binding of a model to its variables.

/// Checks every binding of a model against its generated variable table: each variable is
/// bound, starts at its XML start value, and each input and parameter reads back what was set
/// (a value inside its min/max).
pub fn check_bindings<M: crate::instance::FmuModel>() {
    use crate::description::{BaseType, Causality};
    use crate::logger::Category;
    let description = M::description();
    for c in Category::ALL {
        assert!(
            description.log_categories.contains(&c.name()),
            "{}",
            c.name()
        );
    }
    let mut m = M::new();
    for v in description.variables {
        let value = match v.base {
            BaseType::Real => m.get_real(v.vr),
            BaseType::Integer => m.get_integer(v.vr).map(f64::from),
            BaseType::Boolean => m.get_boolean(v.vr).map(|b| b as i32 as f64),
        };
        let value = value.unwrap_or_else(|| panic!("variable {} is not bound", v.name));
        if let Some(start) = v.start {
            assert_eq!(value, start, "start value of {}", v.name);
        }
    }
    for v in description.variables {
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        match v.base {
            BaseType::Real => {
                let x = v.start.unwrap() + 0.125;
                assert!(m.set_real(v.vr, x), "{}", v.name);
                assert_eq!(m.get_real(v.vr), Some(x), "{}", v.name);
            }
            BaseType::Integer => {
                let x = v.max.unwrap_or(3.0) as i32;
                assert!(m.set_integer(v.vr, x), "{}", v.name);
                assert_eq!(m.get_integer(v.vr), Some(x), "{}", v.name);
            }
            BaseType::Boolean => {
                let x = v.start != Some(1.0);
                assert!(m.set_boolean(v.vr, x), "{}", v.name);
                assert_eq!(m.get_boolean(v.vr), Some(x), "{}", v.name);
            }
        }
    }
}
