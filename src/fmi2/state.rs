//! The FMI 2.0 Co-Simulation state machine as data: which call is legal in which state
//! (one bitmask per function, as the standard's table; checklist section 3).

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

    pub fn from_u8(v: u8) -> Option<State> {
        State::ALL.get(v as usize).copied()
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
}

const I: u16 = State::Instantiated.bit();
const IM: u16 = State::InitializationMode.bit();
const SC: u16 = State::StepComplete.bit();
const SP: u16 = State::StepInProgress.bit();
const SF: u16 = State::StepFailed.bit();
const SX: u16 = State::StepCanceled.bit();
const T: u16 = State::Terminated.bit();
const E: u16 = State::Error.bit();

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
    }
}

pub fn is_legal(f: Func, s: State) -> bool {
    legal_states(f) & s.bit() != 0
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
}
