//! The FMI 2.0 co-simulation state machine: one bit per state, one mask per function.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    StepCanceled = 1 << 4,
    Terminated = 1 << 5,
    Error = 1 << 6,
    Fatal = 1 << 7,
}

impl MachineState {
    pub const fn bit(self) -> u32 {
        self as u32
    }

    /// The state whose bit this is, for states read back from a serialized FMU state.
    pub fn from_bit(bit: u32) -> Option<MachineState> {
        use MachineState::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .into_iter()
        .find(|s| s.bit() == bit)
    }

    pub fn allows(self, mask: u32) -> bool {
        self.bit() & mask != 0
    }
}

/// The states in which each function may be called (FMI 2.0, section 4.2.4).
#[allow(non_upper_case_globals)]
pub mod allowed {
    use super::MachineState::*;

    const INSTANTIATED: u32 = Instantiated.bit();
    const INIT: u32 = InitializationMode.bit();
    const STEP_COMPLETE: u32 = StepComplete.bit();
    const STEP_FAILED: u32 = StepFailed.bit();
    const STEP_CANCELED: u32 = StepCanceled.bit();
    const TERMINATED: u32 = Terminated.bit();
    const ERROR: u32 = Error.bit();
    /// Every state but fatal.
    const ANY: u32 =
        INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;

    pub const fmi2SetDebugLogging: u32 = ANY;
    pub const fmi2SetupExperiment: u32 = INSTANTIATED;
    pub const fmi2EnterInitializationMode: u32 = INSTANTIATED;
    pub const fmi2ExitInitializationMode: u32 = INIT;
    pub const fmi2Terminate: u32 = STEP_COMPLETE | STEP_FAILED;
    pub const fmi2Reset: u32 = ANY;
    pub const fmi2GetReal: u32 =
        INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
    pub const fmi2GetInteger: u32 = fmi2GetReal;
    pub const fmi2GetBoolean: u32 = fmi2GetReal;
    pub const fmi2GetString: u32 = fmi2GetReal;
    pub const fmi2SetReal: u32 = INSTANTIATED | INIT | STEP_COMPLETE;
    pub const fmi2SetInteger: u32 = fmi2SetReal;
    pub const fmi2SetBoolean: u32 = fmi2SetReal;
    pub const fmi2SetString: u32 = fmi2SetReal;
    pub const fmi2GetFMUstate: u32 = ANY;
    pub const fmi2SetFMUstate: u32 = ANY;
    pub const fmi2FreeFMUstate: u32 = ANY;
    pub const fmi2SerializedFMUstateSize: u32 = ANY;
    pub const fmi2SerializeFMUstate: u32 = ANY;
    pub const fmi2DeSerializeFMUstate: u32 = ANY;
    pub const fmi2GetDirectionalDerivative: u32 =
        INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
    pub const fmi2SetRealInputDerivatives: u32 = INSTANTIATED | INIT | STEP_COMPLETE;
    pub const fmi2GetRealOutputDerivatives: u32 =
        STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
    pub const fmi2DoStep: u32 = STEP_COMPLETE;
    pub const fmi2CancelStep: u32 = STEP_COMPLETE;
    pub const fmi2GetStatus: u32 = STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED;
    pub const fmi2GetRealStatus: u32 = fmi2GetStatus;
    pub const fmi2GetIntegerStatus: u32 = fmi2GetStatus;
    pub const fmi2GetBooleanStatus: u32 = fmi2GetStatus;
    pub const fmi2GetStringStatus: u32 = fmi2GetStatus;
}
