//! One FMU instance as safe Rust, for either standard and either interface: the state
//! machine, argument and value checks, logging through the importer's callback, status
//! escalation and FMU-state snapshots. The C functions of `fmi2` and `fmi3` convert pointers
//! and call these methods through `fmi::ffi::guard`, which records the name of the C call
//! every message starts with.

use super::fmu_state::{Experiment, Snapshot};
use super::model::{FmuModel, StepOutcome};
use super::state::{is_legal_fmi3, is_legal_for, Func, State};
use super::status::Status;
use super::vars::{BaseType, Causality, VarInfo};
use fmi_sys::fmi2::{ComponentEnvironment, Logger};
use std::collections::HashSet;
use std::ffi::CString;

/// Communication points closer than this (relative to max(1, |t|)) are the same point.
pub const TIME_TOLERANCE: f64 = 1e-8;

/// What fmi2NewDiscreteStates reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// A Rust closure receiving (status, category, message).
pub type RustLogger = Box<dyn FnMut(Status, &str, &str)>;

/// Receives log messages; the C logger in production, a closure in tests.
pub enum LogSink {
    C {
        logger: Logger,
        env: ComponentEnvironment,
    },
    Rust(RustLogger),
    /// A non-variadic C logger (environment, status, category, message): FMI 3.0's.
    Plain {
        logger: unsafe extern "C" fn(
            *mut std::ffi::c_void,
            i32,
            *const std::ffi::c_char,
            *const std::ffi::c_char,
        ),
        env: *mut std::ffi::c_void,
    },
}

pub struct Instance<S: FmuModel> {
    pub name: CString,
    sink: LogSink,
    enabled: Vec<bool>,
    pub state: State,
    pub model: S,
    pub experiment: Experiment,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// Addresses of the live snapshots handed to the importer; freed with the instance.
    snapshots: HashSet<usize>,
    /// Keeps returned strings alive until the next call.
    pub string_cache: Vec<CString>,
    pub resource_path: Option<std::path::PathBuf>,
    /// Instantiated for Model Exchange (the importer integrates) rather than Co-Simulation.
    pub model_exchange: bool,
    /// Instantiated through FMI 3.0: its state machine and value references are FMI 3.0's.
    pub fmi3: bool,
    /// The C function being called (set by `guard`): every message of the call starts with it.
    pub call: &'static str,
}

fn category_for(status: Status) -> &'static str {
    match status {
        Status::Ok | Status::Pending => "logEvents",
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
    }
}

impl<S: FmuModel> Instance<S> {
    pub fn new(name: CString, sink: LogSink, logging_on: bool) -> Self {
        let mut inst = Instance {
            name,
            sink,
            enabled: Vec::new(),
            state: State::Instantiated,
            model: S::new(),
            experiment: Experiment {
                start_time: 0.0,
                stop_time: None,
                done: false,
            },
            last_successful_time: 0.0,
            terminated: false,
            snapshots: HashSet::new(),
            string_cache: Vec::new(),
            resource_path: None,
            model_exchange: false,
            fmi3: false,
            call: "",
        };
        inst.enabled = S::LOG_CATEGORIES
            .iter()
            .map(|c| logging_on || Self::on_by_default(c))
            .collect();
        inst
    }

    /// Makes this a Model Exchange instance (right after instantiation).
    pub fn set_model_exchange(&mut self) {
        self.model_exchange = true;
        self.model.set_model_exchange(true);
    }

    /// The value reference the importer knows a variable by: the model's own (per base type)
    /// in FMI 2.0, its position in the variable table in FMI 3.0.
    pub fn shown_vr(&self, base: BaseType, vr: u32) -> u32 {
        if !self.fmi3 {
            return vr;
        }
        S::VARIABLES
            .iter()
            .position(|v| v.base == base && v.vr == vr)
            .map_or(vr, |k| k as u32)
    }

    fn on_by_default(category: &str) -> bool {
        matches!(
            category,
            "logStatusWarning" | "logStatusDiscard" | "logStatusError" | "logStatusFatal"
        )
    }

    fn category_enabled(&self, category: &str) -> bool {
        if matches!(category, "logStatusError" | "logStatusFatal") {
            return true;
        }
        let on = |name: &str| {
            S::LOG_CATEGORIES
                .iter()
                .position(|c| *c == name)
                .is_some_and(|k| self.enabled[k])
        };
        on(category) || on("logAll")
    }

    /// Sends a message to the importer if its category is enabled. `#` is escaped as `##`
    /// (a single `#` would start a variable reference) and the text is passed through "%s".
    pub fn log(&mut self, status: Status, message: &str) {
        let category = category_for(status);
        if !self.category_enabled(category) {
            return;
        }
        let text = message.replace('\0', " ").replace('#', "##");
        match &mut self.sink {
            LogSink::C { logger, env } => {
                let text = CString::new(text).unwrap_or_default();
                let cat = CString::new(category).unwrap_or_default();
                // SAFETY: the logger was supplied by the importer and stays valid while the
                // instance lives; every pointer passed is a live NUL-terminated string.
                unsafe {
                    logger(
                        *env,
                        self.name.as_ptr(),
                        status as i32,
                        cat.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    )
                };
            }
            LogSink::Rust(f) => f(status, category, &text),
            LogSink::Plain { logger, env } => {
                // FMI 3.0 has no `#` references: the text goes as it is.
                let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
                let cat = CString::new(category).unwrap_or_default();
                // SAFETY: the importer's callback, valid while the instance lives, with live
                // NUL-terminated strings.
                unsafe { logger(*env, status as i32, cat.as_ptr(), text.as_ptr()) };
            }
        }
    }

    /// Applies the state transition of a returned status.
    pub fn finish(&mut self, status: Status) -> Status {
        match status {
            Status::Error => self.state = State::Error,
            Status::Fatal => self.state = State::Fatal,
            _ => {}
        }
        status
    }

    pub fn error(&mut self, message: &str) -> Status {
        self.log(Status::Error, message);
        self.finish(Status::Error)
    }

    /// Checks that `func` is legal in the current state: the one place the state table is
    /// consulted (`fmi::ffi::guard` calls it before any method below, which therefore
    /// assume a legal call).
    pub fn check(&mut self, func: Func, fname: &str) -> Result<(), Status> {
        let legal = if self.fmi3 {
            is_legal_fmi3(self.model_exchange, func, self.state)
        } else {
            is_legal_for(self.model_exchange, func, self.state)
        };
        if legal {
            Ok(())
        } else {
            let msg = format!(
                "{fname}: illegal call sequence (not allowed in state {:?})",
                self.state
            );
            Err(self.error(&msg))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Status::Ok;
        }
        for c in categories {
            match S::LOG_CATEGORIES.iter().position(|k| k == c) {
                Some(k) => self.enabled[k] = on,
                None => {
                    let msg = format!(
                        "{}: unknown log category \"{c}\" (declared: {})",
                        self.call,
                        S::LOG_CATEGORIES.join(", ")
                    );
                    return self.error(&msg);
                }
            }
        }
        Status::Ok
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() {
            return self.error(&format!("{}: startTime = {start} is not finite", self.call));
        }
        if let Some(t) = stop {
            if !t.is_finite() || t < start {
                return self.error(&format!(
                    "{}: stopTime = {t} must be finite and not before startTime = {start}",
                    self.call
                ));
            }
        }
        self.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            done: true,
        };
        self.model.setup_experiment(start, stop);
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if !self.experiment.done {
            let msg = format!(
                "{}: the experiment was not set up; starting at t = 0 without a stop time",
                self.call
            );
            self.log(Status::Ok, &msg);
            self.experiment = Experiment {
                start_time: 0.0,
                stop_time: None,
                done: true,
            };
            self.model.setup_experiment(0.0, None);
        }
        self.state = State::InitializationMode;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(msg) = self.model.compute_initial_values() {
            return self.error(&format!("{}: {msg}", self.call));
        }
        for note in self.model.take_notes() {
            self.log(Status::Ok, &note);
        }
        self.state = if self.model_exchange {
            State::EventMode
        } else {
            State::StepComplete
        };
        self.last_successful_time = self.model.time();
        self.log(
            Status::Ok,
            &format!("initialised at t = {}", self.model.time()),
        );
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        let stats = self.model.statistics();
        self.log(
            Status::Ok,
            &format!("terminated at t = {}; {stats}", self.model.time()),
        );
        self.state = State::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        self.model = S::new();
        self.model.set_resource_location(self.resource_path.clone());
        self.model.set_model_exchange(self.model_exchange);
        self.state = State::Instantiated;
        self.experiment = Experiment {
            start_time: 0.0,
            stop_time: None,
            done: false,
        };
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.string_cache.clear();
        self.log(Status::Ok, "reset to the freshly instantiated state");
        Status::Ok
    }

    fn lookup(&mut self, base: BaseType, vr: u32, fname: &str) -> Result<&'static VarInfo, Status> {
        match S::info(base, vr) {
            Some(v) => Ok(v),
            None => Err(self.error(&format!(
                "{fname}: unknown value reference {vr} for type {base:?}"
            ))),
        }
    }

    /// Common part of the getters: state check and initial values in initialization mode.
    fn begin_get(&mut self, fname: &str) -> Result<(), Status> {
        if self.state == State::InitializationMode {
            if let Err(msg) = self.model.compute_initial_values() {
                return Err(self.error(&format!(
                    "{fname}: initial values cannot be computed: {msg}"
                )));
            }
        }
        if self.model_exchange {
            if let Err(msg) = self.model.prepare_outputs() {
                return Err(self.error(&format!(
                    "{fname}: the model cannot be evaluated at t = {}: {msg}",
                    self.model.time()
                )));
            }
        }
        Ok(())
    }

    /// Reads variables of one base type through `read`.
    pub fn get_values<T>(
        &mut self,
        base: BaseType,
        vrs: &[u32],
        out: &mut [T],
        fname: &str,
        read: impl Fn(&S, u32) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.begin_get(fname) {
            return s;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.lookup(base, vr, fname) {
                return s;
            }
            match read(&self.model, vr) {
                Some(v) => out[k] = v,
                None => {
                    let shown = self.shown_vr(base, vr);
                    return self.error(&format!("{fname}: value reference {shown} cannot be read"));
                }
            }
        }
        Status::Ok
    }

    /// Whether the variable may be set in the current state (conditions 1, 3, 6).
    fn settable_now(&self, v: &VarInfo) -> bool {
        match self.state {
            State::Instantiated => v.settable_in_instantiated(),
            State::InitializationMode => v.settable_in_initialization(),
            State::StepComplete | State::EventMode => v.settable_in_step(),
            // Only continuous Real inputs change in Continuous-Time Mode.
            State::ContinuousTimeMode => {
                v.causality == Causality::Input
                    && v.base == BaseType::Real
                    && v.variability == super::vars::Variability::Continuous
            }
            _ => false,
        }
    }

    /// Sets variables of one base type; `as_f64` gives the value for the range check.
    pub fn set_values<T: Copy + std::fmt::Display>(
        &mut self,
        base: BaseType,
        vrs: &[u32],
        values: &[T],
        fname: &str,
        as_f64: impl Fn(T) -> f64,
        mut write: impl FnMut(&mut S, u32, T) -> bool,
    ) -> Status {
        let mut status = Status::Ok;
        for (k, &vr) in vrs.iter().enumerate() {
            let info = match self.lookup(base, vr, fname) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if !self.settable_now(info) {
                let why = match info.causality {
                    Causality::Output | Causality::CalculatedParameter | Causality::Local => {
                        "it is computed by the model".to_string()
                    }
                    Causality::Independent => "it is the independent variable".to_string(),
                    _ => format!(
                        "a {:?} {:?} variable cannot be set in state {:?}",
                        info.variability, info.causality, self.state
                    ),
                };
                return self.error(&format!(
                    "{fname}: variable \"{}\" (vr {}) cannot be set: {why}",
                    info.name,
                    self.shown_vr(base, vr)
                ));
            }
            let value = values[k];
            let x = as_f64(value);
            if !x.is_finite() || x < info.min || x > info.max {
                let msg = format!(
                    "{fname}: value {value} for \"{}\" rejected (allowed range [{}, {}] {}); the previous value is kept",
                    info.name, info.min, info.max, info.unit
                );
                self.log(Status::Discard, &msg);
                status = status.max(Status::Discard);
                continue;
            }
            if base == BaseType::Integer {
                if let Err(why) = self.model.check_integer(vr, x as i32) {
                    let msg = format!(
                        "{fname}: value {value} for \"{}\" rejected: {why}; the previous value is kept",
                        info.name
                    );
                    self.log(Status::Discard, &msg);
                    status = status.max(Status::Discard);
                    continue;
                }
            }
            if !write(&mut self.model, vr, value) {
                return self.error(&format!(
                    "{fname}: variable \"{}\" (vr {}) is not settable",
                    info.name,
                    self.shown_vr(base, vr)
                ));
            }
        }
        status
    }

    /// Reads String variables; the returned pointers stay valid until the next call.
    pub fn get_strings(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> Status {
        let fname = self.call;
        if let Err(s) = self.begin_get(fname) {
            return s;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.lookup(BaseType::String, vr, fname) {
                return s;
            }
            match self.model.get_string(vr) {
                Some(v) => {
                    let c = CString::new(v.replace('\0', " ")).unwrap_or_default();
                    out[k] = c.as_ptr();
                    self.string_cache.push(c);
                }
                None => {
                    let shown = self.shown_vr(BaseType::String, vr);
                    return self.error(&format!("{fname}: value reference {shown} cannot be read"));
                }
            }
        }
        Status::Ok
    }

    /// Sets String variables (`None`: a NULL pointer, refused).
    pub fn set_strings(&mut self, vrs: &[u32], values: &[Option<String>]) -> Status {
        let fname = self.call;
        for (&vr, value) in vrs.iter().zip(values) {
            let info = match self.lookup(BaseType::String, vr, fname) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if !self.settable_now(info) {
                return self.error(&format!(
                    "{fname}: variable \"{}\" (vr {}) cannot be set in state {:?}",
                    info.name,
                    self.shown_vr(BaseType::String, vr),
                    self.state
                ));
            }
            let Some(v) = value else {
                return self.error(&format!("{fname}: the value for \"{}\" is NULL", info.name));
            };
            if !self.model.set_string(vr, v) {
                return self.error(&format!(
                    "{fname}: variable \"{}\" (vr {}) is not settable",
                    info.name,
                    self.shown_vr(BaseType::String, vr)
                ));
            }
        }
        Status::Ok
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        if h.is_nan() || h <= 0.0 || !h.is_finite() || !tc.is_finite() {
            return self.error(&format!("{}: communicationStepSize = {h} must be positive and finite (currentCommunicationPoint = {tc})", self.call));
        }
        let t = self.model.time();
        if (tc - t).abs() > TIME_TOLERANCE * t.abs().max(1.0) {
            return self.error(&format!(
                "{}: currentCommunicationPoint = {tc} does not match the FMU's time {t}",
                self.call
            ));
        }
        let target = tc + h;
        if let Some(stop) = self.experiment.stop_time {
            if target > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.error(&format!(
                    "{}: the step to {target} would pass the stop time {stop}",
                    self.call
                ));
            }
        }
        let outcome = match self.model.do_step(target) {
            StepOutcome::Completed => match self.model.first_non_finite_output() {
                Some(name) => StepOutcome::Failed {
                    t_reached: self.model.time(),
                    message: format!("output {name} became non-finite"),
                },
                None => StepOutcome::Completed,
            },
            failed => failed,
        };
        match outcome {
            StepOutcome::Completed => {
                self.last_successful_time = target;
                Status::Ok
            }
            StepOutcome::Failed { t_reached, message } => {
                self.last_successful_time = t_reached;
                self.terminated = true;
                self.state = State::StepFailed;
                self.log(
                    Status::Discard,
                    &format!(
                        "{}: {message}; the model stands at t = {t_reached}",
                        self.call
                    ),
                );
                Status::Discard
            }
        }
    }

    pub fn enter_event_mode(&mut self) -> Status {
        self.state = State::EventMode;
        Status::Ok
    }

    pub fn new_discrete_states(&mut self, info: &mut EventInfo) -> Status {
        match self.model.event_update() {
            Ok(next) => {
                *info = EventInfo {
                    next_event_time: next,
                    ..EventInfo::default()
                };
                Status::Ok
            }
            Err(msg) => self.error(&format!(
                "{}: the model cannot be evaluated at t = {}: {msg}",
                self.call,
                self.model.time()
            )),
        }
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        self.state = State::ContinuousTimeMode;
        Status::Ok
    }

    /// fmi2CompletedIntegratorStep: no step events here (the model needs no call at all,
    /// `completedIntegratorStepNotNeeded`); reports (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> (Status, bool, bool) {
        self.last_successful_time = self.model.time();
        (Status::Ok, false, false)
    }

    pub fn set_time(&mut self, t: f64) -> Status {
        if !t.is_finite() || t.abs() > 1e9 {
            return self.error(&format!(
                "{}: time = {t} must be finite (|t| <= 1e9)",
                self.call
            ));
        }
        self.model.set_time(t);
        Status::Ok
    }

    /// Checks an array length of a Model Exchange call.
    fn check_len(
        &mut self,
        fname: &str,
        what: &str,
        n: usize,
        expected: usize,
    ) -> Result<(), Status> {
        if n == expected {
            Ok(())
        } else {
            Err(self.error(&format!(
                "{fname}: {what} = {n}, but the model has {expected}"
            )))
        }
    }

    /// `nx`, the length of a state vector the importer passes, is the model's.
    fn check_nx(&mut self, nx: usize) -> Result<(), Status> {
        self.check_len(self.call, "nx", nx, S::N_STATES)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        if let Err(s) = self.check_nx(x.len()) {
            return s;
        }
        let fname = self.call;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let msg = format!(
                "{fname}: state {k} = {} is not finite; the previous states are kept",
                x[k]
            );
            return self.error(&msg);
        }
        self.model.set_continuous_states(x);
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        if let Err(s) = self.check_nx(x.len()) {
            return s;
        }
        let fname = self.call;
        if self.state == State::InitializationMode {
            if let Err(msg) = self.model.compute_initial_values() {
                return self.error(&format!(
                    "{fname}: initial values cannot be computed: {msg}"
                ));
            }
        }
        self.model.continuous_states(x);
        Status::Ok
    }

    pub fn get_nominals(&mut self, x: &mut [f64]) -> Status {
        self.check_nx(x.len()).map_or_else(
            |s| s,
            |()| {
                x.fill(1.0);
                Status::Ok
            },
        )
    }

    /// Derivatives or event indicators: a model that cannot be evaluated at the importer's
    /// states gives fmi2Discard (the standard's advice: retry with a smaller step).
    fn model_values(
        &mut self,
        fname: &str,
        what: &str,
        out: &mut [f64],
        expected: usize,
        eval: impl FnOnce(&mut S, &mut [f64]) -> Result<(), String>,
    ) -> Status {
        if let Err(s) = self.check_len(fname, what, out.len(), expected) {
            return s;
        }
        if self.state == State::InitializationMode {
            if let Err(msg) = self.model.compute_initial_values() {
                return self.error(&format!(
                    "{fname}: initial values cannot be computed: {msg}"
                ));
            }
        }
        match eval(&mut self.model, out) {
            Ok(()) if out.iter().all(|v| v.is_finite()) => Status::Ok,
            Ok(()) => {
                let t = self.model.time();
                self.log(
                    Status::Discard,
                    &format!("{fname}: a value is not finite at t = {t}"),
                );
                Status::Discard
            }
            Err(msg) => {
                let t = self.model.time();
                self.log(Status::Discard, &format!("{fname}: at t = {t}: {msg}"));
                Status::Discard
            }
        }
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        self.model_values(self.call, "nx", dx, S::N_STATES, |s, o| s.derivatives(o))
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Status {
        self.model_values(self.call, "ni", z, S::N_EVENT_INDICATORS, |s, o| {
            s.event_indicators(o)
        })
    }

    pub fn take_snapshot(&self) -> Snapshot<S> {
        Snapshot {
            state: self.state,
            experiment: self.experiment,
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
            model_exchange: self.model_exchange,
            model: self.model.clone(),
        }
    }

    pub fn restore(&mut self, s: &Snapshot<S>) {
        debug_assert_eq!(s.model_exchange, self.model_exchange);
        self.state = s.state;
        self.experiment = s.experiment;
        self.last_successful_time = s.last_successful_time;
        self.terminated = s.terminated;
        self.model = s.model.clone();
        self.model.set_resource_location(self.resource_path.clone());
        self.model.set_model_exchange(self.model_exchange);
    }

    /// Registers a snapshot handed out to the importer.
    pub fn track(&mut self, p: *mut Snapshot<S>) {
        self.snapshots.insert(p as usize);
    }

    pub fn owns(&self, p: *mut Snapshot<S>) -> bool {
        self.snapshots.contains(&(p as usize))
    }

    pub fn untrack(&mut self, p: *mut Snapshot<S>) -> bool {
        self.snapshots.remove(&(p as usize))
    }

    /// The live snapshots (freed together with the instance).
    pub fn live_snapshots(&mut self) -> Vec<*mut Snapshot<S>> {
        self.snapshots
            .drain()
            .map(|a| a as *mut Snapshot<S>)
            .collect()
    }
}
