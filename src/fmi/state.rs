//! The co-simulation state machine: one bit per state (FMI 2.0's names), one mask per
//! function of FMI 2.0 and FMI 3.0.

use super::status::{Failure, Status};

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

    /// The refusal of a call this state does not allow.
    pub fn illegal_call(self) -> Failure {
        Failure::error(format!(
            "illegal call sequence (not allowed in state {self:?})"
        ))
    }
}

/// The standard an instance was made by: its Instantiate export, and where FMI 2.0 and
/// FMI 3.0 differ (logging, FMU states).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    pub fn instantiate(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2Instantiate",
            Standard::Fmi3 => "fmi3InstantiateCoSimulation",
        }
    }
}

/// What a call does to the state machine (FMI 2.0 section 4.2.4, FMI 3.0 section 4.2.1, and
/// the policy below).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rule {
    /// The states in which the function may be called, one bit per state.
    pub allowed: u32,
    /// The state after OK or Warning; None keeps the state the body left (Reset and
    /// SetFMUState take the state of what they restore).
    pub after_success: Option<MachineState>,
    /// The state after Discard; None keeps the state.
    pub after_discard: Option<MachineState>,
}

/// The status-to-state policy of both standards (`now` is the state the body left), applied
/// by the export guard and nowhere else:
/// - an illegal call sequence is refused before the function runs: Error, no change at all;
/// - OK / Warning: the function's `after_success`;
/// - Discard: `after_discard`; only fmi2DoStep moves (to StepFailed, with the time at the
///   last completed step; fmi3DoStep stays in Step Mode), a refused Set* value or an
///   unavailable status keeps the state;
/// - Error: the error state; the data are as before the call, so SetFMUState or Reset
///   continue from there;
/// - Fatal (a caught panic): the fatal state, which only FreeInstance leaves.
pub fn after(rule: &Rule, now: MachineState, status: Status) -> MachineState {
    match status {
        Status::Ok | Status::Warning => rule.after_success.unwrap_or(now),
        Status::Discard => rule.after_discard.unwrap_or(now),
        Status::Error => MachineState::Error,
        Status::Fatal => MachineState::Fatal,
    }
}

/// One [`Rule`] per export; the macro of the FFI layer finds it by the export's name.
#[allow(non_upper_case_globals)]
pub mod rules {
    use super::MachineState::{self, *};
    use super::Rule;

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
    const GETS: u32 = INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
    const SETS: u32 = INSTANTIATED | INIT | STEP_COMPLETE;
    const STATUS: u32 = STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED;

    /// A call that leaves the state where it is when it succeeds.
    const fn stays(allowed: u32) -> Rule {
        Rule {
            allowed,
            after_success: None,
            after_discard: None,
        }
    }

    const fn enters(allowed: u32, state: MachineState) -> Rule {
        Rule {
            allowed,
            after_success: Some(state),
            after_discard: None,
        }
    }

    pub const fmi2SetDebugLogging: Rule = stays(ANY);
    pub const fmi2SetupExperiment: Rule = stays(INSTANTIATED);
    pub const fmi2EnterInitializationMode: Rule = enters(INSTANTIATED, InitializationMode);
    pub const fmi2ExitInitializationMode: Rule = enters(INIT, StepComplete);
    pub const fmi2Terminate: Rule = enters(STEP_COMPLETE | STEP_FAILED, Terminated);
    pub const fmi2Reset: Rule = enters(ANY, Instantiated);
    pub const fmi2GetReal: Rule = stays(GETS);
    pub const fmi2GetInteger: Rule = stays(GETS);
    pub const fmi2GetBoolean: Rule = stays(GETS);
    pub const fmi2GetString: Rule = stays(GETS);
    pub const fmi2SetReal: Rule = stays(SETS);
    pub const fmi2SetInteger: Rule = stays(SETS);
    pub const fmi2SetBoolean: Rule = stays(SETS);
    pub const fmi2SetString: Rule = stays(SETS);
    pub const fmi2GetFMUstate: Rule = stays(ANY);
    /// The state restored is the snapshot's.
    pub const fmi2SetFMUstate: Rule = stays(ANY);
    pub const fmi2FreeFMUstate: Rule = stays(ANY);
    pub const fmi2SerializedFMUstateSize: Rule = stays(ANY);
    pub const fmi2SerializeFMUstate: Rule = stays(ANY);
    pub const fmi2DeSerializeFMUstate: Rule = stays(ANY);
    pub const fmi2GetDirectionalDerivative: Rule = stays(GETS);
    pub const fmi2SetRealInputDerivatives: Rule = stays(SETS);
    pub const fmi2GetRealOutputDerivatives: Rule =
        stays(STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR);
    /// A step that could not be completed is rolled back and discarded: StepFailed.
    pub const fmi2DoStep: Rule = Rule {
        allowed: STEP_COMPLETE,
        after_success: Some(StepComplete),
        after_discard: Some(StepFailed),
    };
    /// Legal only while a step is pending, and none ever is (canRunAsynchronuously is false):
    /// an illegal call in every state, so StepCanceled is never entered.
    pub const fmi2CancelStep: Rule = stays(0);
    pub const fmi2GetStatus: Rule = stays(STATUS);
    pub const fmi2GetRealStatus: Rule = stays(STATUS);
    pub const fmi2GetIntegerStatus: Rule = stays(STATUS);
    pub const fmi2GetBooleanStatus: Rule = stays(STATUS);
    pub const fmi2GetStringStatus: Rule = stays(STATUS);

    // FMI 3.0, on the same states: StepComplete is FMI 3.0's Step Mode, and the error state
    // plays its Terminated after an fmi3Error (Get, Reset, FMU states and FreeInstance only).
    // Where the two standards agree, the FMI 3.0 rule is the FMI 2.0 one.
    pub const fmi3SetDebugLogging: Rule = fmi2SetDebugLogging;
    /// Takes tolerance, start and stop: fmi2SetupExperiment and fmi2EnterInitializationMode.
    pub const fmi3EnterInitializationMode: Rule = fmi2EnterInitializationMode;
    pub const fmi3ExitInitializationMode: Rule = fmi2ExitInitializationMode;
    pub const fmi3Terminate: Rule = fmi2Terminate;
    pub const fmi3Reset: Rule = fmi2Reset;
    /// FMI 3.0 also allows Get in Instantiated (start values; outputs from them).
    pub const FMI3_GET: Rule = stays(INSTANTIATED | GETS);
    pub const FMI3_SET: Rule = fmi2SetReal;
    pub const fmi3GetFMUState: Rule = fmi2GetFMUstate;
    pub const fmi3SetFMUState: Rule = fmi2SetFMUstate;
    pub const fmi3FreeFMUState: Rule = fmi2FreeFMUstate;
    pub const fmi3SerializedFMUStateSize: Rule = fmi2SerializedFMUstateSize;
    pub const fmi3SerializeFMUState: Rule = fmi2SerializeFMUstate;
    pub const fmi3DeserializeFMUState: Rule = fmi2DeSerializeFMUstate;
    /// FMI 3.0: a Discard leaves the instance as it was before the call, in Step Mode, and the
    /// importer may step again (FMI 2.0 enters StepFailed).
    pub const fmi3DoStep: Rule = Rule {
        allowed: STEP_COMPLETE,
        after_success: Some(StepComplete),
        after_discard: None,
    };
    /// The functions for capabilities the unit does not have (events, clocks, Model
    /// Exchange, …): they run in every state but fatal and log why they fail.
    pub const UNSUPPORTED: Rule = stays(ANY);
}
