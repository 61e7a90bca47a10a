//! The FMI 3.0 library of the FlexibleJointPlant FMU: the FMI 3.0 functions for [`plant_fmu::PlantFmu`].

pub use plant_fmu::PlantFmu;

flexible_joint_fmu::export_fmi3!(PlantFmu);
