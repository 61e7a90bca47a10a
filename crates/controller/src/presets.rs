//! The controller's two configurations, written by build.rs from the declaration
//! modelDescription/FlexibleJointController.xml: the default (the FMU's start values: the
//! paper's architecture with the deviations of docs/paper-notes.md) and Section IV as printed
//! (the declaration's `paper` values).

use crate::adaptation::AdaptationParams;
use crate::backstepping::BacksteppingParams;
use crate::baseline::PdGains;
use crate::governor::GovernorParams;
use crate::hodnn::HodnnParams;
use crate::identifier::Identifier;
use crate::observer::ObserverParams;
use crate::reference::ReferenceParams;
use crate::sampled::{ControllerParams, EdgeParams};
use crate::supervisor::SupervisorParams;

impl ControllerParams {
    /// The FMU's start values: the paper's architecture with the deviations of
    /// docs/paper-notes.md.
    #[allow(clippy::unnecessary_fallible_conversions, clippy::useless_conversion)]
    pub fn default_configuration() -> Self {
        include!(concat!(env!("OUT_DIR"), "/default_configuration.rs"))
    }

    /// Section IV exactly as printed (every deviation reverted).
    #[allow(clippy::unnecessary_fallible_conversions, clippy::useless_conversion)]
    pub fn paper_literal() -> Self {
        include!(concat!(env!("OUT_DIR"), "/paper_literal.rs"))
    }
}

impl HodnnParams {
    /// The HODNN law of [`ControllerParams::default_configuration`].
    pub fn recommended() -> Self {
        ControllerParams::default_configuration().hodnn
    }

    /// The HODNN law of [`ControllerParams::paper_literal`].
    pub fn paper() -> Self {
        ControllerParams::paper_literal().hodnn
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observer::ObserverMode;
    use flexible_joint_common::rk4::Stepper;

    #[test]
    fn the_presets_carry_the_declared_values() {
        let d = ControllerParams::default_configuration();
        let p = ControllerParams::paper_literal();
        assert_eq!(d.hodnn.backstepping.c, [5.94, 21.2, 14.8, 4.03]);
        assert!(d.hodnn.identifier.spring_deflection && d.hodnn.identifier.periodic_regressors);
        assert!(!p.hodnn.identifier.spring_deflection && !p.hodnn.identifier.periodic_regressors);
        assert_eq!(p.hodnn.backstepping.c, [50.0; 4]);
        assert_eq!(d.hodnn.identifier.theta_g[3][1][1], 71.42857142857143);
        assert_eq!(p.hodnn.identifier.theta_g[1], [[6.0, -5.0], [2.0, 20.0]]);
        assert_eq!(p.hodnn.identifier.theta_h4, [[0.5; 4]; 2]);
        assert_eq!(d.hodnn.observer.mode, ObserverMode::Sampled);
        assert_eq!(p.hodnn.observer.mode, ObserverMode::Continuous);
        // What Section IV does not give stays at the default in both.
        assert_eq!(d.pd, p.pd);
        assert_eq!(
            (
                d.hodnn.observer.jacobian_period,
                p.hodnn.observer.jacobian_period
            ),
            (2, 1)
        );
        // The integrators of D29, D30 are the default's; the paper's (continuous in time) keeps
        // the classical RK4 of the earlier builds.
        assert_eq!(d.hodnn.identifier.integrator, Stepper::Heun);
        assert_eq!(d.hodnn.observer.predictor, Stepper::Heun);
        assert_eq!(p.hodnn.identifier.integrator, Stepper::Rk4);
        assert_eq!(p.hodnn.observer.predictor, Stepper::Rk4);
        // The answer to a payload edge (D26–D28) is the default's, not the paper's.
        assert!(d.edge.read && d.edge.rerun && d.edge.programme && !p.edge.read);
        assert_eq!(d.edge.programme_abort, 0.03);
    }
}
