//! The FMI 2.0 Co-Simulation state machine as bit masks: one bit per state, one
//! allowed-state mask per function (FMI 2.0 section 4.2.4; NOTES section 2).

/// An instance's state. `StartAndEnd` is the absence of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 1 << 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1 << 1,
    /// Ready for `fmi2DoStep`.
    StepComplete = 1 << 2,
    /// A step returned `fmi2Discard`.
    StepFailed = 1 << 3,
    /// After `fmi2Terminate`.
    Terminated = 1 << 4,
    /// A step failed with `fmi2Error` or the layer caught an internal error: only
    /// `fmi2Get*`, `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance` remain.
    Error = 1 << 5,
}

impl State {
    /// The state's name as used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::Terminated => "Terminated",
            State::Error => "Error",
        }
    }

    /// Decodes a state byte written by [`State::bits`].
    pub fn from_bits(bits: u8) -> Option<State> {
        ALL_STATES.into_iter().find(|s| s.bits() == bits)
    }

    /// The state's bit.
    #[inline]
    pub fn bits(self) -> u8 {
        self as u8
    }
}

const ALL_STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];

const I: u8 = State::Instantiated as u8;
const INIT: u8 = State::InitializationMode as u8;
const SC: u8 = State::StepComplete as u8;
const SF: u8 = State::StepFailed as u8;
const T: u8 = State::Terminated as u8;
const E: u8 = State::Error as u8;
const ALL: u8 = I | INIT | SC | SF | T | E;

macro_rules! functions {
    ($($variant:ident = $name:literal, $mask:expr;)*) => {
        /// Every FMI 2.0 CS function that takes an instance.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Function {
            $(
                #[doc = concat!("`", $name, "`")]
                $variant,
            )*
        }

        impl Function {
            /// The function's C name.
            pub fn name(self) -> &'static str {
                match self {
                    $(Function::$variant => $name,)*
                }
            }

            /// The states in which the function may be called.
            #[inline]
            pub fn allowed_mask(self) -> u8 {
                match self {
                    $(Function::$variant => $mask,)*
                }
            }
        }
    };
}

functions! {
    SetDebugLogging = "fmi2SetDebugLogging", ALL;
    FreeInstance = "fmi2FreeInstance", ALL;
    SetupExperiment = "fmi2SetupExperiment", I;
    EnterInitializationMode = "fmi2EnterInitializationMode", I;
    ExitInitializationMode = "fmi2ExitInitializationMode", INIT;
    Terminate = "fmi2Terminate", SC | SF;
    Reset = "fmi2Reset", ALL;
    GetReal = "fmi2GetReal", INIT | SC | SF | T | E;
    GetInteger = "fmi2GetInteger", INIT | SC | SF | T | E;
    GetBoolean = "fmi2GetBoolean", INIT | SC | SF | T | E;
    GetString = "fmi2GetString", INIT | SC | SF | T | E;
    SetReal = "fmi2SetReal", I | INIT | SC;
    SetInteger = "fmi2SetInteger", I | INIT | SC;
    SetBoolean = "fmi2SetBoolean", I | INIT | SC;
    SetString = "fmi2SetString", I | INIT | SC;
    // The FMU-state functions in every state (FMI 2.0 section 4.2.4's table:
    // instantiated, initialization mode, stepComplete, stepFailed,
    // terminated and error alike).
    GetFmuState = "fmi2GetFMUstate", ALL;
    SetFmuState = "fmi2SetFMUstate", ALL;
    FreeFmuState = "fmi2FreeFMUstate", ALL;
    SerializedFmuStateSize = "fmi2SerializedFMUstateSize", ALL;
    SerializeFmuState = "fmi2SerializeFMUstate", ALL;
    DeSerializeFmuState = "fmi2DeSerializeFMUstate", ALL;
    GetDirectionalDerivative = "fmi2GetDirectionalDerivative", INIT | SC | SF | T | E;
    SetRealInputDerivatives = "fmi2SetRealInputDerivatives", I | INIT | SC;
    GetRealOutputDerivatives = "fmi2GetRealOutputDerivatives", SC | SF | T | E;
    DoStep = "fmi2DoStep", SC;
    CancelStep = "fmi2CancelStep", 0;
    GetStatus = "fmi2GetStatus", SC | SF | T;
    GetRealStatus = "fmi2GetRealStatus", SC | SF | T;
    GetIntegerStatus = "fmi2GetIntegerStatus", SC | SF | T;
    GetBooleanStatus = "fmi2GetBooleanStatus", SC | SF | T;
    GetStringStatus = "fmi2GetStringStatus", SC | SF | T;
}

impl Function {
    /// Whether the function may be called in `state` (inlined: it is the
    /// first check of every call, and out of line it cost a call per call).
    #[inline]
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed_mask() & state.bits() != 0
    }

    /// The names of the states in which the function may be called.
    pub fn allowed_states(self) -> String {
        let names: Vec<&str> = ALL_STATES
            .into_iter()
            .filter(|s| self.allowed_in(*s))
            .map(State::name)
            .collect();
        if names.is_empty() {
            "none: this FMU never returns fmi2Pending".to_owned()
        } else {
            names.join(", ")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The allowed states below are those of NOTES section 2 (FMI 2.0 CS state machine).
    #[test]
    fn do_step_only_in_step_complete() {
        for s in ALL_STATES {
            assert_eq!(Function::DoStep.allowed_in(s), s == State::StepComplete);
        }
    }

    #[test]
    fn getters_not_before_initialization() {
        assert!(!Function::GetReal.allowed_in(State::Instantiated));
        assert!(Function::GetReal.allowed_in(State::InitializationMode));
        assert!(Function::GetReal.allowed_in(State::Terminated));
    }

    #[test]
    fn state_bits_round_trip() {
        for s in ALL_STATES {
            assert_eq!(State::from_bits(s.bits()), Some(s));
        }
        assert_eq!(State::from_bits(0), None);
        assert_eq!(State::from_bits(3), None);
    }

    #[test]
    fn cancel_step_is_never_allowed() {
        assert!(
            ALL_STATES
                .iter()
                .all(|s| !Function::CancelStep.allowed_in(*s))
        );
        assert!(Function::CancelStep.allowed_states().contains("never"));
    }
}
