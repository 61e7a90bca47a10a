//! The FMI 2.0 library of the FlexibleJointPlant FMU: the FMI 2.0 functions of Co-Simulation and
//! Model Exchange for [`plant_fmu::PlantFmu`].

pub use plant_fmu::PlantFmu;

flexible_joint_fmu::export_fmi2!(PlantFmu, model_exchange);
