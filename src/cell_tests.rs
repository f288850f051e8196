//! Walks every cell of the FMI 2.0 Co-Simulation and Model Exchange state tables through the
//! real exported functions: each instance is brought into the state (by legal calls where
//! the state is reachable), one function is called, and the result is checked against the
//! table.

use crate::fmi::ffi::resource_path_from_uri;
use crate::fmi::instance::{Instance, LogSink};
use crate::fmi::state::{is_legal, is_legal_for, Func, State};
use crate::fmi2::types::*;
use crate::orca::fmi2_exports::*;
use crate::orca::Orca;
use crate::variables;
use std::cell::RefCell;
use std::ffi::CString;
use std::ptr;
use std::rc::Rc;

type Log = Rc<RefCell<Vec<String>>>;

fn instance(log: &Log) -> Fmi2Component {
    let sink = log.clone();
    let inst: Instance<Orca> = Instance::new(
        CString::new("cells").unwrap(),
        LogSink::Rust(Box::new(move |_, _, m| {
            sink.borrow_mut().push(m.to_string())
        })),
        true,
    );
    Box::into_raw(Box::new(inst)) as Fmi2Component
}

fn inst(c: Fmi2Component) -> &'static mut Instance<Orca> {
    unsafe { &mut *(c as *mut Instance<Orca>) }
}

/// The call returned fmi2Error and logged a message that says `says`.
fn refused(status: i32, log: &Log, says: &str) {
    assert_eq!(status, Status::Error as i32, "{says}");
    assert!(
        log.borrow().iter().any(|m| m.contains(says)),
        "{says} not logged"
    );
}

fn vr(name: &str) -> u32 {
    variables::by_name(name).unwrap().vr
}

/// Takes a new instance through initialization, stopping early (true) when `state` is
/// Instantiated or Initialization Mode.
unsafe fn stops_before_leaving_initialization(c: Fmi2Component, state: State) -> bool {
    if state == State::Instantiated {
        return true;
    }
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.6), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        if state == State::InitializationMode {
            return true;
        }
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
    false
}

/// Brings a new instance into `state`.
fn reach(state: State, log: &Log) -> Fmi2Component {
    let c = instance(log);
    unsafe {
        if state == State::StepFailed {
            // A step-size floor the hopa impact cannot meet ends a step in fmi2Discard.
            assert_eq!(fmi2SetReal(c, &vr("solver.h_min"), 1, &1e-3), 0);
        }
        if stops_before_leaving_initialization(c, state) {
            return c;
        }
        match state {
            State::StepComplete => {}
            State::StepInProgress | State::StepCanceled | State::Fatal => inst(c).state = state,
            State::StepFailed => {
                let mut t = 0.0;
                loop {
                    let s = fmi2DoStep(c, t, 0.01, 1);
                    if s == Status::Discard as i32 {
                        break;
                    }
                    assert_eq!(s, 0);
                    t += 0.01;
                    assert!(t < 1.6, "no discard");
                }
            }
            State::Terminated => assert_eq!(fmi2Terminate(c), 0),
            State::Error => assert_eq!(fmi2ExitInitializationMode(c), Status::Error as i32),
            _ => unreachable!(),
        }
        assert_eq!(inst(c).state, state);
        c
    }
}

/// Calls one function of the row `f` with valid arguments.
fn call(f: Func, c: Fmi2Component) -> Option<i32> {
    unsafe {
        let mut x = [0.0];
        let mut snap: Fmi2FmuState = ptr::null_mut();
        Some(match f {
            Func::SetDebugLogging => fmi2SetDebugLogging(c, 1, 0, ptr::null()),
            Func::FreeInstance => {
                fmi2FreeInstance(c);
                return None;
            }
            Func::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.6),
            Func::EnterInitializationMode => fmi2EnterInitializationMode(c),
            Func::ExitInitializationMode => fmi2ExitInitializationMode(c),
            Func::Terminate => fmi2Terminate(c),
            Func::Reset => fmi2Reset(c),
            Func::Get => fmi2GetReal(c, &vr("body.x"), 1, x.as_mut_ptr()),
            Func::Set => fmi2SetReal(c, &vr("driver.torque_front"), 1, &10.0),
            Func::GetFmuState => fmi2GetFMUstate(c, &mut snap),
            Func::FmuStateOther => fmi2FreeFMUstate(c, &mut snap),
            Func::GetDirectionalDerivative => fmi2GetDirectionalDerivative(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut(),
            ),
            Func::SetRealInputDerivatives => {
                fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null())
            }
            Func::GetRealOutputDerivatives => {
                fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut())
            }
            Func::DoStep => {
                let t = inst(c).last_successful_time;
                fmi2DoStep(c, t, 1e-3, 1)
            }
            Func::CancelStep => fmi2CancelStep(c),
            Func::GetStatus => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, x.as_mut_ptr()),
            Func::EnterEventMode => fmi2EnterEventMode(c),
            Func::NewDiscreteStates => {
                let mut e = EventInfoC::default();
                fmi2NewDiscreteStates(c, &mut e)
            }
            Func::EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c),
            Func::CompletedIntegratorStep => {
                let (mut event, mut stop) = (7, 7);
                fmi2CompletedIntegratorStep(c, 1, &mut event, &mut stop)
            }
            Func::SetTime => fmi2SetTime(c, 0.0),
            Func::SetContinuousStates => {
                let x = match &inst(c).model.sim {
                    Some(sim) => sim.y,
                    None => [0.0; 16],
                };
                fmi2SetContinuousStates(c, x.as_ptr(), 16)
            }
            Func::GetEventIndicators => {
                let mut z = [0.0; variables::N_EVENT_INDICATORS];
                fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len())
            }
            Func::GetDerivatives => {
                let mut d = [0.0; 16];
                fmi2GetDerivatives(c, d.as_mut_ptr(), 16)
            }
            Func::GetNominalsOfContinuousStates => {
                let mut d = [0.0; 16];
                fmi2GetNominalsOfContinuousStates(c, d.as_mut_ptr(), 16)
            }
            Func::GetNumberOf => unreachable!("an FMI 3.0 function"),
        })
    }
}

/// Calls every function of `funcs` in every state of `states` (reached by `reach`) and
/// checks legal calls pass the table and illegal ones are refused, logged and move the
/// instance to Error; returns the number of cells.
fn walk(
    funcs: &[Func],
    states: &[State],
    reach: fn(State, &Log) -> Fmi2Component,
    legal: impl Fn(Func, State) -> bool,
) -> usize {
    let mut cells = 0;
    for &f in funcs {
        for &s in states {
            let log: Log = Rc::new(RefCell::new(Vec::new()));
            let c = reach(s, &log);
            log.borrow_mut().clear();
            let status = call(f, c);
            let illegal_logged = log
                .borrow()
                .iter()
                .any(|m| m.contains("illegal call sequence"));
            if legal(f, s) {
                assert!(
                    !illegal_logged,
                    "{f:?} in {s:?} is legal but was refused: {:?}",
                    log.borrow()
                );
            } else {
                assert!(
                    illegal_logged,
                    "{f:?} in {s:?} is illegal but logged {:?}",
                    log.borrow()
                );
                if let Some(st) = status {
                    assert_eq!(st, Status::Error as i32, "{f:?} in {s:?}");
                }
                if s != State::Fatal && f != Func::FreeInstance {
                    assert_eq!(
                        inst(c).state,
                        State::Error,
                        "an illegal call moves {s:?} to Error"
                    );
                }
            }
            if f != Func::FreeInstance {
                unsafe { fmi2FreeInstance(c) };
            }
            cells += 1;
        }
    }
    cells
}

#[test]
fn every_cell_of_the_state_table() {
    assert_eq!(walk(&Func::ALL, &State::ALL, reach, is_legal), 17 * 9);
}

/// Brings a new Model Exchange instance into `state`.
fn reach_me(state: State, log: &Log) -> Fmi2Component {
    let c = instance(log);
    inst(c).set_model_exchange();
    unsafe {
        if stops_before_leaving_initialization(c, state) {
            return c;
        }
        match state {
            State::EventMode => {}
            State::ContinuousTimeMode => assert_eq!(fmi2EnterContinuousTimeMode(c), 0),
            State::Terminated => assert_eq!(fmi2Terminate(c), 0),
            State::Error => assert_eq!(fmi2ExitInitializationMode(c), Status::Error as i32),
            State::Fatal => inst(c).state = state,
            _ => unreachable!(),
        }
        assert_eq!(inst(c).state, state);
        c
    }
}

#[test]
fn every_cell_of_the_model_exchange_state_table() {
    let cells = walk(
        &Func::MODEL_EXCHANGE,
        &State::MODEL_EXCHANGE,
        reach_me,
        |f, s| is_legal_for(true, f, s),
    );
    assert_eq!(cells, 26 * 7);
}

/// Model Exchange's own calls: states, derivatives against the model's right-hand side,
/// event indicators, time events on the 1 kHz grid, array lengths and bad values refused.
#[test]
fn model_exchange_calls_report_the_model() {
    use crate::solver::dopri5::OdeSystem;
    let log: Log = Rc::new(RefCell::new(Vec::new()));
    let c = reach_me(State::EventMode, &log);
    unsafe {
        let mut e = EventInfoC::default();
        assert_eq!(fmi2NewDiscreteStates(c, &mut e), 0);
        assert_eq!(e.next_event_time_defined, FMI2_TRUE);
        assert!(
            (e.next_event_time - 1e-3).abs() < 1e-15,
            "{}",
            e.next_event_time
        );
        assert_eq!(fmi2EnterContinuousTimeMode(c), 0);
        let mut x = [0.0; 16];
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 16), 0);
        let sim = inst(c).model.sim.clone().unwrap();
        assert_eq!(x, sim.y, "the states are the static equilibrium");
        // Derivatives at a moved state equal the model's right-hand side there.
        x[7] += 0.5;
        x[12] -= 0.3;
        assert_eq!(fmi2SetTime(c, 2e-4), 0);
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 16), 0);
        let mut dx = [0.0; 16];
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 16), 0);
        let mut expect = [0.0; 16];
        sim.vehicle.rhs(2e-4, &x, &mut expect).unwrap();
        assert_eq!(dx, expect);
        let mut z = [0.0; variables::N_EVENT_INDICATORS];
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len()), 0);
        assert_eq!(z, sim.vehicle.event_indicators(2e-4, &x).unwrap());
        // The outputs follow the states set.
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(c, &vr("body.vx"), 1, &mut v), 0);
        assert_eq!(v, x[7]);
        assert_eq!(fmi2GetReal(c, &vr("der(state.body_x)"), 1, &mut v), 0);
        assert_eq!(v, x[7]);
        // Wrong lengths and non-finite states are refused, nothing changes.
        let status = fmi2GetDerivatives(c, dx.as_mut_ptr(), 15);
        refused(status, &log, "nx = 15, but the model has 16");
        let c = reach_me(State::ContinuousTimeMode, &log);
        let mut bad = x;
        bad[3] = f64::NAN;
        let status = fmi2SetContinuousStates(c, bad.as_ptr(), 16);
        refused(status, &log, "state 3 = NaN is not finite");
        fmi2FreeInstance(c);
        // A state the model cannot evaluate (the arm past its singular position) is a
        // fmi2Discard of the derivatives, as the standard advises, and the instance goes on.
        let c = reach_me(State::ContinuousTimeMode, &log);
        let mut x = inst(c).model.sim.as_ref().unwrap().y;
        x[5] = -5.0;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 16), 0);
        assert_eq!(
            fmi2GetDerivatives(c, dx.as_mut_ptr(), 16),
            Status::Discard as i32
        );
        assert_eq!(inst(c).state, State::ContinuousTimeMode);
        fmi2FreeInstance(c);
    }
    // An importer that jumps far past the time events is refused, not answered with a
    // million samples of one state.
    let c = reach_me(State::EventMode, &log);
    unsafe {
        assert_eq!(fmi2SetTime(c, 5e3), 0);
        let mut e = EventInfoC::default();
        refused(
            fmi2NewDiscreteStates(c, &mut e),
            &log,
            "passed the time events",
        );
        fmi2FreeInstance(c);
    }
}

#[test]
fn legal_calls_move_through_the_states() {
    let log: Log = Rc::new(RefCell::new(Vec::new()));
    let c = reach(State::StepComplete, &log);
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), 0);
        assert_eq!(inst(c).state, State::StepComplete);
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t), 0);
        assert_eq!(t, 0.5);
        let mut b = 7;
        assert_eq!(fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut b), 0);
        assert_eq!(b, FMI2_FALSE);
        let mut st = 0;
        assert_eq!(
            fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut st),
            Status::Discard as i32
        );
        assert_eq!(fmi2Terminate(c), 0);
        assert_eq!(inst(c).state, State::Terminated);
        assert_eq!(fmi2Reset(c), 0);
        assert_eq!(inst(c).state, State::Instantiated);
        fmi2FreeInstance(c);
    }
    // A failed step: Discard, LastSuccessfulTime, Terminated, finite outputs.
    let c = reach(State::StepFailed, &log);
    unsafe {
        let mut t = -1.0;
        assert_eq!(fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t), 0);
        assert!(t > 0.0 && t < 1.6);
        let mut b = 0;
        assert_eq!(fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut b), 0);
        assert_eq!(b, FMI2_TRUE);
        let vrs: Vec<u32> = variables::VARIABLES
            .iter()
            .filter(|v| v.base == crate::fmi::vars::BaseType::Real)
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()), 0);
        assert!(out.iter().all(|v| v.is_finite()), "no NaN after a discard");
        assert_eq!(out[0], t, "time is the last successful time");
        assert_eq!(
            fmi2DoStep(c, t, 0.01, 1),
            Status::Error as i32,
            "no DoStep after a failed step"
        );
        fmi2FreeInstance(c);
    }
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.contains("fell below the floor")));
}

#[test]
fn resource_uris_in_all_three_spellings() {
    use std::path::PathBuf;
    let p = |s: &str| resource_path_from_uri(s);
    assert_eq!(
        p("file:///tmp/a%20b/resources"),
        Some(PathBuf::from("/tmp/a b/resources"))
    );
    assert_eq!(
        p("file:/tmp/a%20b/resources"),
        Some(PathBuf::from("/tmp/a b/resources"))
    );
    assert_eq!(
        p("file://localhost/tmp/r%C3%A9s"),
        Some(PathBuf::from("/tmp/rés"))
    );
    assert_eq!(
        p("file://otherhost/tmp"),
        None,
        "a remote authority is not a local file"
    );
    assert_eq!(p("http://example.invalid/x"), None);
    assert_eq!(p("file:relative/path"), None);
}
