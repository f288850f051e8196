//! The FMI 2.0 C ABI types under the names this FMU's code uses, all taken from `fmi-sys`
//! (the one copy shared with the importer, the tests and the benches).

pub use crate::fmi::status::Status;
pub use fmi_sys::fmi2::{
    AllocateMemory, Boolean as Fmi2Boolean, Byte as Fmi2Byte, CallbackFunctions,
    Component as Fmi2Component, ComponentEnvironment as Fmi2ComponentEnvironment,
    EventInfo as EventInfoC, FmuState as Fmi2FmuState, FreeMemory, Integer as Fmi2Integer, Logger,
    Real as Fmi2Real, Status as Fmi2Status, StepFinished, String as Fmi2String,
    ValueReference as Fmi2ValueReference, CO_SIMULATION as FMI2_CO_SIMULATION,
    DO_STEP_STATUS as FMI2_DO_STEP_STATUS, FALSE as FMI2_FALSE,
    LAST_SUCCESSFUL_TIME as FMI2_LAST_SUCCESSFUL_TIME, MODEL_EXCHANGE as FMI2_MODEL_EXCHANGE,
    PENDING_STATUS as FMI2_PENDING_STATUS, TERMINATED as FMI2_TERMINATED, TRUE as FMI2_TRUE,
};
