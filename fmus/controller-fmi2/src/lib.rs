//! The FMI 2.0 library of the FlexibleJointController FMU: the FMI 2.0 functions for [`controller_fmu::ControllerFmu`].

pub use controller_fmu::ControllerFmu;

flexible_joint_fmu::export_fmi2!(ControllerFmu);
