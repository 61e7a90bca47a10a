//! The FMI 3.0 library of the FlexibleJointController FMU: the FMI 3.0 functions for [`controller_fmu::ControllerFmu`].

pub use controller_fmu::ControllerFmu;

flexible_joint_fmu::export_fmi3!(ControllerFmu);
