//! The controller's two configurations: the default (the FMU's start values: the paper's
//! architecture with the deviations of docs/paper-notes.md) and Section IV as printed.

use crate::adaptation::AdaptationParams;
use crate::backstepping::{BacksteppingParams, CrossTerm, DerivativeMode};
use crate::baseline::PdGains;
use crate::hodnn::HodnnParams;
use crate::identifier::Identifier;
use crate::observer::{ObserverMode, ObserverParams};
use crate::reference::{ReferenceParams, ReferenceSource};
use crate::sampled::{ControlLaw, ControllerParams};

impl HodnnParams {
    /// Section IV exactly (derivatives of the virtual controls: exact along the model flow,
    /// the paper does not say how they are formed).
    pub fn paper() -> Self {
        HodnnParams {
            identifier: Identifier {
                a: [[15.0; 2]; 4],
                kappa: [1.0; 4],
                theta_h1: [0.0; 2],
                theta_h3: [0.0; 2],
                theta_h2: [[0.0; 9]; 2],
                theta_h4: [[0.5; 4]; 2],
                theta_g: [
                    [[0.0, 0.0], [0.0, 0.0]],
                    [[6.0, -5.0], [2.0, 20.0]],
                    [[0.0, 0.0], [0.0, 0.0]],
                    [[60.0, 0.0], [0.0, 70.0]],
                ],
                f2_motor_rate_terms: true,
            },
            observer: ObserverParams {
                mode: ObserverMode::Continuous,
                l: [113.0, 3332.0, 9220.0, 6000.0],
                eta: 0.1,
                poles: [100.0; 4],
                jacobian_step: 0.0,
                jacobian_period: 1,
                init_from_y: false,
            },
            backstepping: BacksteppingParams {
                c: [50.0; 4],
                mu: [0.1; 4],
                g_upper: [
                    [[1.0, 0.0], [0.0, 1.0]],
                    [[4.0, 8.0], [8.0, 30.0]],
                    [[1.0, 0.0], [0.0, 1.0]],
                ],
                cross_term: CrossTerm::PaperBound,
                derivative_mode: DerivativeMode::ModelFlowPrevU,
                vsc_enabled: true,
                reference_jerk_tau: 0.0,
            },
            adaptation: AdaptationParams {
                gamma_k: 10.0,
                sigma_k: 1.0,
                gamma_h: 10.0,
                sigma_h: 1.0,
                gamma_g: 0.01,
                sigma_g: 0.0,
                leak_to_initial: false,
                kinematic_rows: true,
                vsc_k_max: 0.0,
                g_projection: false,
                g_projection_fraction: 0.5,
                g_projection_det_ratio: 0.25,
                deadband: 0.0,
            },
            u_filter_tau: 0.0,
        }
    }

    /// The configuration recommended by the study: Section IV values except the named
    /// deviations, each marked `DEV` below. The identifier numbers come from the offline fit
    /// (least squares on the nominal plant with M, V scaled by 1.3; θh(0) left at the paper's 0).
    pub fn recommended() -> Self {
        let mut p = HodnnParams::paper();
        let id = &mut p.identifier;
        // DEV kinematic rows: the plant has ẋ1 = x2, ẋ3 = x4 exactly.
        id.a[0] = [0.0; 2];
        id.a[2] = [0.0; 2];
        id.theta_g[0] = [[1.0, 0.0], [0.0, 1.0]];
        id.theta_g[2] = [[1.0, 0.0], [0.0, 1.0]];
        p.adaptation.kinematic_rows = false;
        // DEV a_io of rows 2, 4 and θg2(0), θg4(0) fitted (paper: 15; [[6,−5],[2,20]]; diag(60,70)).
        id.a[1] = [0.2093469148119581, 1.4348993723301808];
        id.a[3] = [3.452623238694103, 4.286702584535317];
        id.theta_g[1] = [
            [3.1920168970337897, -5.3750290658283335],
            [-5.482289863578892, 28.095748300213284],
        ];
        id.theta_g[3] = [[58.8235294117647, 0.0], [0.0, 71.42857142857143]];
        id.theta_h4 = [[0.0; 4]; 2];
        // DEV logistic input scale (paper 1).
        id.kappa = [2.0, 2.0, 4.0, 4.0];
        // DEV sampled observer with pole placement of the output-derivative chain.
        p.observer.mode = ObserverMode::Sampled;
        p.observer.poles = [150.0, 180.0, 210.0, 240.0];
        // DEV backstepping gains per step (paper 50 each).
        p.backstepping.c = [12.0, 6.0, 12.0, 4.0];
        // DEV smooth VSC off (paper on, K unbounded).
        p.backstepping.vsc_enabled = false;
        // DEV σg from the paper's own rule σ ≥ min(2c_i)/Γ = 8/0.01, leaking toward θ(0).
        p.adaptation.sigma_g = 800.0;
        p.adaptation.leak_to_initial = true;
        // DEV reference jerk feed-forward smoothed (paper: not specified).
        p.backstepping.reference_jerk_tau = 0.02;
        // DEV the observer starts at the first measurement (paper: x̂(0) = 0).
        p.observer.init_from_y = true;
        p
    }
}

impl ControllerParams {
    /// The FMU's start values: the paper's architecture with the deviations of
    /// docs/paper-notes.md ([`HodnnParams::recommended`]).
    pub fn default_configuration() -> Self {
        Self::with_hodnn(HodnnParams::recommended())
    }

    /// Section IV exactly as printed.
    pub fn paper_literal() -> Self {
        Self::with_hodnn(HodnnParams::paper())
    }

    fn with_hodnn(hodnn: HodnnParams) -> Self {
        ControllerParams {
            law: ControlLaw::Hodnn,
            sample_period: 0.001,
            u_max: 15.0,
            error_threshold: 1.0,
            reference: ReferenceParams {
                source: ReferenceSource::SquareWave,
                amplitude: 10.0,
                period: 20.0,
                pole: 2.0,
            },
            hodnn,
            pd: PdGains::DEFAULT,
        }
    }
}
