//! The state machines of both standards as data: which call is legal in which state, one
//! bitmask per function for Co-Simulation (the standard's table; checklist section 3) and
//! one for Model Exchange (the standard's section 3.2.3), and FMI 3.0's.

/// Instance states (start/end have no instance).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepInProgress = 3,
    StepFailed = 4,
    StepCanceled = 5,
    Terminated = 6,
    Error = 7,
    Fatal = 8,
    /// Model Exchange only.
    EventMode = 9,
    ContinuousTimeMode = 10,
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    const fn bit(self) -> u16 {
        1 << (self as u8)
    }

    /// The states of a Model Exchange instance (start/end excluded).
    pub const MODEL_EXCHANGE: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    pub fn from_u8(v: u8) -> Option<State> {
        match v {
            9 => Some(State::EventMode),
            10 => Some(State::ContinuousTimeMode),
            _ => State::ALL.get(v as usize).copied(),
        }
    }
}

/// Groups of functions that share a row of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    /// SetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate, DeSerializeFMUstate.
    FmuStateOther,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    /// Model Exchange only.
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi2GetEventIndicators and fmi2GetContinuousStates.
    GetEventIndicators,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    /// FMI 3.0 only: fmi3GetNumberOfEventIndicators, fmi3GetNumberOfContinuousStates.
    GetNumberOf,
}

impl Func {
    pub const ALL: [Func; 17] = [
        Func::SetDebugLogging,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::Get,
        Func::Set,
        Func::GetFmuState,
        Func::FmuStateOther,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
    ];

    /// Every group a Model Exchange instance is asked about (the Co-Simulation-only
    /// functions included: they are illegal in every state there).
    pub const MODEL_EXCHANGE: [Func; 26] = {
        let only = [
            Func::EnterEventMode,
            Func::NewDiscreteStates,
            Func::EnterContinuousTimeMode,
            Func::CompletedIntegratorStep,
            Func::SetTime,
            Func::SetContinuousStates,
            Func::GetEventIndicators,
            Func::GetDerivatives,
            Func::GetNominalsOfContinuousStates,
        ];
        // ALL, then Model Exchange's own.
        let mut out = [Func::SetDebugLogging; 26];
        let mut k = 0;
        while k < out.len() {
            out[k] = if k < Func::ALL.len() {
                Func::ALL[k]
            } else {
                only[k - Func::ALL.len()]
            };
            k += 1;
        }
        out
    };
}

const I: u16 = State::Instantiated.bit();
const IM: u16 = State::InitializationMode.bit();
const SC: u16 = State::StepComplete.bit();
const SP: u16 = State::StepInProgress.bit();
const SF: u16 = State::StepFailed.bit();
const SX: u16 = State::StepCanceled.bit();
const T: u16 = State::Terminated.bit();
const E: u16 = State::Error.bit();
const EM: u16 = State::EventMode.bit();
const CT: u16 = State::ContinuousTimeMode.bit();

/// The legal states of each function (the digits of the standard's table are checked per
/// variable by the caller).
pub const fn legal_states(f: Func) -> u16 {
    match f {
        Func::SetDebugLogging => I | IM | SC | SP | SF | SX | T | E,
        Func::FreeInstance => I | IM | SC | SF | SX | T | E,
        Func::SetupExperiment | Func::EnterInitializationMode => I,
        Func::ExitInitializationMode => IM,
        Func::Terminate => SC | SF,
        Func::Reset => I | IM | SC | SF | SX | T | E,
        Func::Get => IM | SC | SF | SX | T | E,
        Func::Set => I | IM | SC,
        Func::GetFmuState => I | IM | SC | SF | SX | T | E,
        Func::FmuStateOther => I | IM | SC | SF | SX | T | E,
        Func::GetDirectionalDerivative => IM | SC | SF | SX | T | E,
        Func::SetRealInputDerivatives => I | IM | SC,
        Func::GetRealOutputDerivatives => SC | SF | SX | T | E,
        Func::DoStep => SC,
        Func::CancelStep => SP,
        Func::GetStatus => SC | SP | SF | T,
        _ => 0,
    }
}

/// The legal states of each function in Model Exchange. `Set` covers all four setters;
/// that a Real set in Continuous-Time Mode must be a continuous input, and that no other
/// type may be set there, is checked per variable by the caller.
pub const fn legal_states_me(f: Func) -> u16 {
    match f {
        Func::SetDebugLogging | Func::FreeInstance | Func::Reset => I | IM | EM | CT | T | E,
        Func::SetupExperiment | Func::EnterInitializationMode => I,
        Func::ExitInitializationMode => IM,
        Func::Terminate => EM | CT,
        Func::Get | Func::GetDirectionalDerivative => IM | EM | CT | T | E,
        Func::Set => I | IM | EM | CT,
        Func::GetFmuState | Func::FmuStateOther => I | IM | EM | CT | T | E,
        Func::EnterEventMode | Func::SetTime => EM | CT,
        Func::NewDiscreteStates | Func::EnterContinuousTimeMode => EM,
        Func::CompletedIntegratorStep | Func::SetContinuousStates => CT,
        Func::GetEventIndicators => IM | EM | CT | T | E,
        Func::GetDerivatives => EM | CT | T | E,
        Func::GetNominalsOfContinuousStates => I | EM | CT | T | E,
        Func::GetNumberOf => I | IM | EM | CT | T | E,
        Func::SetRealInputDerivatives
        | Func::GetRealOutputDerivatives
        | Func::DoStep
        | Func::CancelStep
        | Func::GetStatus => 0,
    }
}

pub fn is_legal(f: Func, s: State) -> bool {
    legal_states(f) & s.bit() != 0
}

/// The FMI 3.0 state machines over the same states (FMI 3.0 sections 2.3, 3.2 and 4.2,
/// "Allowed Function Calls" and the transitions): StepComplete is Step Mode, StepFailed a
/// discarded step, and Error is Terminated (FMI 3.0: a function returning fmi3Error in the
/// super state FMU State Settable leaves the FMU in Terminated). Unlike FMI 2.0, the typed
/// getters are allowed in Instantiated, the setters not in Terminated, fmi3EnterEventMode
/// only from Continuous-Time Mode, and the state derivatives and nominals in Initialization
/// Mode but the nominals not in Instantiated.
///
/// ```
/// use orca_rally_car::fmi::state::{is_legal_fmi3, is_legal_for, Func, State};
/// // fmi3GetFloat64 in Instantiated: allowed in FMI 3.0, not in FMI 2.0.
/// assert!(is_legal_fmi3(false, Func::Get, State::Instantiated));
/// assert!(!is_legal_for(false, Func::Get, State::Instantiated));
/// assert!(!is_legal_fmi3(true, Func::EnterEventMode, State::EventMode));
/// ```
pub fn is_legal_fmi3(me: bool, f: Func, s: State) -> bool {
    use State::*;
    let bits = |states: &[State]| states.iter().fold(0u16, |m, s| m | s.bit());
    let any = if me {
        bits(&[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ])
    } else {
        bits(&[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ])
    };
    // The functions of both interfaces, in the states each interface has.
    let both = match f {
        Func::SetDebugLogging
        | Func::FreeInstance
        | Func::Reset
        | Func::GetFmuState
        | Func::FmuStateOther
        | Func::Get => any,
        Func::SetupExperiment | Func::EnterInitializationMode => bits(&[Instantiated]),
        Func::ExitInitializationMode => bits(&[InitializationMode]),
        _ => 0,
    };
    let own = if me {
        match f {
            Func::GetNumberOf => any,
            Func::Terminate => bits(&[EventMode, ContinuousTimeMode]),
            Func::Set => bits(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ]),
            Func::EnterEventMode | Func::CompletedIntegratorStep | Func::SetContinuousStates => {
                bits(&[ContinuousTimeMode])
            }
            Func::SetTime => bits(&[EventMode, ContinuousTimeMode]),
            Func::NewDiscreteStates | Func::EnterContinuousTimeMode => bits(&[EventMode]),
            Func::GetEventIndicators
            | Func::GetDerivatives
            | Func::GetNominalsOfContinuousStates => bits(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
            _ => 0,
        }
    } else {
        match f {
            Func::Terminate => bits(&[StepComplete, StepFailed]),
            Func::Set => bits(&[Instantiated, InitializationMode, StepComplete]),
            Func::DoStep => bits(&[StepComplete]),
            _ => 0,
        }
    };
    let mask = both | own;
    mask & s.bit() != 0
}

/// Legality by interface: Model Exchange (`me`) or Co-Simulation.
pub fn is_legal_for(me: bool, f: Func, s: State) -> bool {
    let mask = if me {
        legal_states_me(f)
    } else {
        legal_states(f)
    };
    mask & s.bit() != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standard's table, transcribed independently as rows of x/. for
    /// I IM SC SP SF SX T E F.
    const TABLE: [(Func, &str); 17] = [
        (Func::SetDebugLogging, "xxxxxxxx."),
        (Func::FreeInstance, "xxx.xxxx."),
        (Func::SetupExperiment, "x........"),
        (Func::EnterInitializationMode, "x........"),
        (Func::ExitInitializationMode, ".x......."),
        (Func::Terminate, "..x.x...."),
        (Func::Reset, "xxx.xxxx."),
        (Func::Get, ".xx.xxxx."),
        (Func::Set, "xxx......"),
        (Func::GetFmuState, "xxx.xxxx."),
        (Func::FmuStateOther, "xxx.xxxx."),
        (Func::GetDirectionalDerivative, ".xx.xxxx."),
        (Func::SetRealInputDerivatives, "xxx......"),
        (Func::GetRealOutputDerivatives, "..x.xxxx."),
        (Func::DoStep, "..x......"),
        (Func::CancelStep, "...x....."),
        (Func::GetStatus, "..xxx.x.."),
    ];

    #[test]
    fn bitmasks_match_the_standard_table_in_every_cell() {
        let mut cells = 0;
        for (f, row) in TABLE {
            for (k, ch) in row.chars().enumerate() {
                assert_eq!(
                    is_legal(f, State::ALL[k]),
                    ch == 'x',
                    "{f:?} in {:?}",
                    State::ALL[k]
                );
                cells += 1;
            }
        }
        assert_eq!(cells, 17 * 9);
    }

    /// The Model Exchange table of the FMI 2.0 standard (section 3.2.3), transcribed as rows
    /// of x/. for I IM EM CT T E F, with the Co-Simulation-only functions illegal throughout.
    const ME_TABLE: [(Func, &str); 26] = [
        (Func::SetDebugLogging, "xxxxxx."),
        (Func::FreeInstance, "xxxxxx."),
        (Func::SetupExperiment, "x......"),
        (Func::EnterInitializationMode, "x......"),
        (Func::ExitInitializationMode, ".x....."),
        (Func::Terminate, "..xx..."),
        (Func::Reset, "xxxxxx."),
        (Func::Get, ".xxxxx."),
        (Func::Set, "xxxx..."),
        (Func::GetFmuState, "xxxxxx."),
        (Func::FmuStateOther, "xxxxxx."),
        (Func::GetDirectionalDerivative, ".xxxxx."),
        (Func::SetRealInputDerivatives, "......."),
        (Func::GetRealOutputDerivatives, "......."),
        (Func::DoStep, "......."),
        (Func::CancelStep, "......."),
        (Func::GetStatus, "......."),
        (Func::EnterEventMode, "..xx..."),
        (Func::NewDiscreteStates, "..x...."),
        (Func::EnterContinuousTimeMode, "..x...."),
        (Func::CompletedIntegratorStep, "...x..."),
        (Func::SetTime, "..xx..."),
        (Func::SetContinuousStates, "...x..."),
        (Func::GetEventIndicators, ".xxxxx."),
        (Func::GetDerivatives, "..xxxx."),
        (Func::GetNominalsOfContinuousStates, "x.xxxx."),
    ];

    #[test]
    fn model_exchange_bitmasks_match_the_standard_table_in_every_cell() {
        let mut cells = 0;
        for (f, row) in ME_TABLE {
            for (k, ch) in row.chars().enumerate() {
                let s = State::MODEL_EXCHANGE[k];
                assert_eq!(is_legal_for(true, f, s), ch == 'x', "{f:?} in {s:?}");
                cells += 1;
            }
        }
        assert_eq!(cells, 26 * 7);
        // No Model Exchange function is legal in a Co-Simulation instance.
        for f in &Func::MODEL_EXCHANGE[17..] {
            for s in State::ALL {
                assert!(!is_legal_for(false, *f, s), "{f:?} in {s:?}");
            }
        }
    }
}
