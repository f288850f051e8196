//! A running simulation of the car: the vehicle, the integrator that keeps going across
//! communication points (stepping past them and reading them off its dense output), the
//! objective accumulators on their fixed 1 kHz grid, and the outputs at the current time.

use super::equilibrium::{static_equilibrium, EquilibriumError};
pub use super::objectives::SAMPLE_DT;
use super::objectives::{Objectives, Sample};
use super::params::{ParamError, Params};
use super::vehicle::{ix, Evaluation, RhsError, State, Vehicle, N_STATES};
use crate::solver::dopri5::{Dopri5, StepError, Tolerances};
use std::fmt;

/// Largest start or stop time [s]: beyond it the 1 kHz sampling grid loses its resolution.
pub const MAX_TIME: f64 = 1e9;

/// Model Exchange: how many samples an event may find due at once (an importer that stops at
/// the time events finds one); more is refused rather than computed from one state.
pub const MAX_OVERDUE_SAMPLES: f64 = 1e5;

/// Values the model reports at the current time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub body_x: f64,
    pub body_z: f64,
    pub body_pitch: f64,
    pub body_vx: f64,
    pub body_vz: f64,
    pub body_pitch_rate: f64,
    pub seat_az: f64,
    pub seat_ax: f64,
    pub stroke: [f64; 2],
    pub stroke_rate: [f64; 2],
    pub tyre_fz: [f64; 2],
    pub tyre_fx: [f64; 2],
    pub tyre_deflection: [f64; 2],
    pub wheel_spin_rate: [f64; 2],
    pub damper_force: [f64; 2],
    pub spring_force: [f64; 2],
    pub gas_force: [f64; 2],
    pub bumpstop_force: [f64; 2],
    pub wheel_torque: [f64; 2],
    pub road_height: [f64; 2],
    pub objective_peak_pitch: f64,
    pub objective_peak_az: f64,
    pub objective_std_az: f64,
    pub objective_std_fz: [f64; 2],
    pub objective_max_std_fz: f64,
    /// The paper's other jump criteria (see `objectives::Criteria`).
    pub objective_max_compression: [f64; 2],
    pub objective_max_coil_force: [f64; 2],
    pub objective_peak_ax: f64,
    pub objective_speed_loss: f64,
    pub objective_settling_time: f64,
    pub objective_jump_length: f64,
    pub objective_jump_height: f64,
    /// ISO 2631-1 comfort: W_k-weighted r.m.s. of seat a_z and its vibration dose value.
    pub objective_az_wk_rms: f64,
    pub objective_vdv: f64,
    /// Spring preloads at s = 0 [N] (derived from the static loads).
    pub spring_preload: [f64; 2],
    /// The 16 continuous states and their time derivatives (Model Exchange's view).
    pub states: [f64; N_STATES],
    pub derivatives: [f64; N_STATES],
    pub objective_samples: i32,
    pub rhs_evaluations: i32,
    pub steps_accepted: i32,
    pub steps_rejected: i32,
}

/// Why the simulation could not continue.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    Param(ParamError),
    Equilibrium(EquilibriumError),
    /// The integration failed; the simulation stands at `t_reached`, the last good time.
    Step {
        t_reached: f64,
        reason: String,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Param(e) => write!(f, "invalid parameters: {e}"),
            SimError::Equilibrium(EquilibriumError::Rhs(e)) => write!(
                f,
                "static equilibrium: the model cannot be evaluated ({e:?})"
            ),
            SimError::Equilibrium(EquilibriumError::NoConvergence(r)) => {
                write!(f, "static equilibrium not found (residual {r:e}); check masses, springs and tyre stiffness")
            }
            SimError::Step { t_reached, reason } => {
                write!(f, "integration failed after t = {t_reached}: {reason}")
            }
        }
    }
}

/// A one-line description of why the model could not be evaluated.
pub fn describe(e: &RhsError) -> String {
    match e {
        RhsError::Contact(c) => format!(
            "tyre contact search failed near X = {:.3} m (road too sharp for the tyre)",
            c.x_wheel
        ),
        RhsError::Geometry => "suspension geometry became singular".into(),
        RhsError::NonFinite => "the state became non-finite".into(),
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    pub vehicle: Vehicle,
    pub solver: Dopri5<N_STATES>,
    pub objectives: Objectives,
    pub t_start: f64,
    /// Current (communication) time and the state there.
    pub t: f64,
    pub y: State,
    /// Integration bound (a defined stop time), infinity otherwise.
    pub t_bound: f64,
    /// Index k of the next objective sample at t_start + k * SAMPLE_DT.
    pub next_sample: u64,
    pub outputs: Outputs,
    /// Set when inputs changed after the solver stepped past `t`.
    pub inputs_changed: bool,
    /// Model Exchange: the importer integrates; the own solver stands still.
    pub external: bool,
    /// The last objective sample (time, state, evaluation): a communication point on the
    /// sampling grid reuses it instead of evaluating the model again.
    pub last_sample: Option<(f64, State, Evaluation)>,
}

pub fn tolerances(p: &Params) -> Tolerances<N_STATES> {
    let s = &p.solver;
    let mut atol = [s.atol_position; N_STATES];
    for a in atol.iter_mut().take(14).skip(7) {
        *a = s.atol_velocity;
    }
    atol[ix::FD_F] = s.atol_force;
    atol[ix::FD_R] = s.atol_force;
    Tolerances {
        rtol: s.rtol,
        atol,
        h_max: s.h_max,
        h_min: s.h_min,
    }
}

impl Simulation {
    /// Validates the parameters, finds the static equilibrium and starts at `t_start`.
    /// Checks that a state restored from outside (a snapshot) is one the simulation itself
    /// could have produced: finite, ordered times and states, consistent counters.
    pub fn check_consistent(&self) -> Result<(), String> {
        let s = &self.solver;
        let times = [self.t_start, self.t, s.t, s.t_old];
        if !times.iter().all(|t| t.is_finite() && t.abs() <= MAX_TIME) {
            return Err("a stored time is not finite or out of range".into());
        }
        if !(self.t_start <= self.t
            && s.t_old <= s.t
            && (self.external || self.t <= s.t + 1e-9 * s.t.abs().max(1.0)))
        {
            return Err("the stored times are out of order".into());
        }
        if self.t_bound.is_nan() || !(s.h_abs >= 0.0 && s.h_abs.is_finite()) {
            return Err("the stored step size or bound is invalid".into());
        }
        let arrays = self
            .y
            .iter()
            .chain(&s.y)
            .chain(&s.f)
            .chain(&s.y_old)
            .chain(s.k.iter().flatten());
        if !arrays.clone().all(|v| v.is_finite()) {
            return Err("the stored state is not finite".into());
        }
        let o = &self.objectives;
        let w = [o.az, o.fz_front, o.fz_rear];
        if o.samples != self.next_sample
            || w.iter().any(|w| {
                w.n != o.samples || !(w.m2 >= 0.0 && w.m2.is_finite()) || !w.mean.is_finite()
            })
        {
            return Err("the stored objective accumulators are inconsistent".into());
        }
        if !(o.peak_pitch >= 0.0
            && o.peak_pitch.is_finite()
            && o.peak_az >= 0.0
            && o.peak_az.is_finite())
        {
            return Err("the stored objective peaks are invalid".into());
        }
        let c = &o.criteria;
        if !c.values().iter().all(|v| v.is_finite() && v.abs() <= 1e12)
            || c.max_compression
                .iter()
                .chain(&c.max_coil_force)
                .any(|v| *v < 0.0)
            || c.peak_ax < 0.0
            || c.v_min > c.v_first
            || c.jump_duration < 0.0
        {
            return Err("the stored jump criteria are invalid".into());
        }
        let comfort = o.comfort.values();
        if !comfort.iter().all(|v| v.is_finite() && v.abs() <= 1e12)
            || comfort[8] < 0.0
            || comfort[9] < 0.0
        {
            return Err("the stored comfort filter is invalid".into());
        }
        let reached = if self.external { self.t } else { s.t };
        if (self.next_sample as f64 - 2.0) * SAMPLE_DT > reached - self.t_start {
            return Err("the stored sample count runs ahead of the time".into());
        }
        Ok(())
    }

    pub fn start(
        p: &Params,
        torque_input: [f64; 2],
        t_start: f64,
        t_stop: Option<f64>,
    ) -> Result<Simulation, SimError> {
        if !(t_start.is_finite() && t_start.abs() <= MAX_TIME)
            || t_stop.is_some_and(|t| !(t.is_finite() && t <= MAX_TIME))
        {
            return Err(SimError::Step {
                t_reached: t_start,
                reason: format!("start and stop times must be finite and at most {MAX_TIME:e} s"),
            });
        }
        let mut vehicle = Vehicle::new(p).map_err(SimError::Param)?;
        vehicle.torque_input = torque_input;
        let y0 = static_equilibrium(&vehicle).map_err(SimError::Equilibrium)?;
        let solver =
            Dopri5::new(&vehicle, t_start, y0, tolerances(p)).map_err(|e| SimError::Step {
                t_reached: t_start,
                reason: describe(&e),
            })?;
        let mut sim = Simulation {
            vehicle,
            solver,
            objectives: Objectives::default(),
            t_start,
            t: t_start,
            y: y0,
            t_bound: t_stop.unwrap_or(f64::INFINITY),
            next_sample: 0,
            outputs: Outputs::default(),
            inputs_changed: false,
            external: false,
            last_sample: None,
        };
        sim.take_samples(t_start).map_err(|e| SimError::Step {
            t_reached: t_start,
            reason: describe(&e),
        })?;
        sim.update_outputs().map_err(|e| SimError::Step {
            t_reached: t_start,
            reason: describe(&e),
        })?;
        Ok(sim)
    }

    /// Changes the wheel-torque inputs; takes effect from the current time on.
    pub fn set_torque_input(&mut self, torque: [f64; 2]) {
        if torque != self.vehicle.torque_input {
            self.vehicle.torque_input = torque;
            self.inputs_changed = true;
        }
    }

    fn sample_time(&self, k: u64) -> f64 {
        self.t_start + k as f64 * SAMPLE_DT
    }

    /// Accumulates every grid sample up to `until` from the last step's dense output.
    fn take_samples(&mut self, until: f64) -> Result<(), RhsError> {
        let limit = until.min(self.solver.t) + 1e-9;
        loop {
            let ts = self.sample_time(self.next_sample);
            if !(ts.is_finite() && limit.is_finite())
                || (self.next_sample > 0 && ts <= self.sample_time(self.next_sample - 1))
            {
                return Err(RhsError::NonFinite);
            }
            if ts > limit {
                return Ok(());
            }
            let ts = ts.min(self.solver.t);
            let y = self.solver.dense(ts);
            self.push_sample(ts, ts, y)?;
        }
    }

    /// Accumulates the sample of grid time `ts` from the state `y` at time `t`.
    fn push_sample(&mut self, ts: f64, t: f64, y: State) -> Result<(), RhsError> {
        // Evaluated in place into the stored sample (no copy of the evaluation).
        let slot = self
            .last_sample
            .get_or_insert_with(|| (t, y, Evaluation::default()));
        slot.0 = t;
        slot.1 = y;
        if let Err(e) = self.vehicle.evaluate_into(t, &y, &mut slot.2) {
            self.last_sample = None;
            return Err(e);
        }
        let ev = &slot.2;
        if !(ev.seat_az.is_finite() && y[ix::PHI].is_finite()) {
            self.last_sample = None;
            return Err(RhsError::NonFinite);
        }
        let first = self.objectives.samples == 0;
        self.objectives.push(
            y[ix::PHI],
            ev.seat_az,
            ev.tyre[0].normal_force,
            ev.tyre[1].normal_force,
        );
        let sample = Sample {
            t: ts,
            x: y[ix::X],
            z: y[ix::Z],
            vx: y[ix::VEL + ix::X],
            pitch_rate: y[ix::VEL + ix::PHI],
            seat_ax: ev.seat_ax,
            stroke: [y[ix::S_F], y[ix::S_R]],
            coil_force: ev.coil_force,
            tyre_fz: [ev.tyre[0].normal_force, ev.tyre[1].normal_force],
        };
        self.objectives.criteria.push(first, &sample);
        self.next_sample += 1;
        Ok(())
    }

    /// Model Exchange: the importer integrates, and sets the time and the states.
    pub fn set_external_time(&mut self, t: f64) {
        self.t = t;
    }

    pub fn set_external_states(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
    }

    /// Model Exchange, at an event: the samples of the grid due by the current time, each
    /// from the current states (the importer stops at every sample time, a time event);
    /// returns the next time event (the next sample, or a driver torque breakpoint).
    pub fn external_event(&mut self) -> Result<Option<f64>, String> {
        let eps = 1e-9 * self.t.abs().max(1.0);
        let due = ((self.t + eps - self.sample_time(self.next_sample)) / SAMPLE_DT).floor() + 1.0;
        if due > MAX_OVERDUE_SAMPLES {
            return Err(format!(
                "t = {} is {due:.0} samples past the last one: the importer passed the time events (every {SAMPLE_DT} s) instead of stopping at them",
                self.t
            ));
        }
        loop {
            let ts = self.sample_time(self.next_sample);
            if !ts.is_finite() {
                return Err(describe(&RhsError::NonFinite));
            }
            if ts > self.t + eps {
                break;
            }
            let (t, y) = (self.t, self.y);
            self.push_sample(ts, t, y).map_err(|e| describe(&e))?;
        }
        let next_sample = self.sample_time(self.next_sample);
        let next = self
            .vehicle
            .time_events()
            .into_iter()
            .filter(|&b| b > self.t + eps)
            .fold(next_sample, f64::min);
        Ok(Some(next))
    }

    /// Advances the simulation to `t_target`. On failure the simulation stands at the last
    /// good time, with outputs for that time.
    pub fn advance_to(&mut self, t_target: f64) -> Result<(), SimError> {
        let fail = |sim: &mut Simulation, reason: String| {
            let t_reached = sim.solver.t.min(t_target).max(sim.t);
            sim.t = t_reached;
            sim.y = sim.solver.dense(t_reached);
            let _ = sim.update_outputs();
            SimError::Step { t_reached, reason }
        };
        if self.inputs_changed {
            self.inputs_changed = false;
            if self.solver.t > self.t {
                let (t, y) = (self.t, self.y);
                if let Err(e) = self.solver.reseat(&self.vehicle, t, y) {
                    return Err(fail(self, describe(&e)));
                }
            }
        }
        let bound = self.t_bound.max(t_target);
        let eps = 1e-13 * t_target.abs().max(1.0);
        loop {
            if let Err(e) = self.take_samples(t_target) {
                return Err(fail(self, describe(&e)));
            }
            if self.solver.t >= t_target - eps {
                break;
            }
            match self.solver.step(&self.vehicle, bound) {
                Ok(()) => {}
                Err(StepError::StepTooSmall { t, h }) => {
                    return Err(fail(
                        self,
                        format!("step size {h:e} s fell below the floor at t = {t}"),
                    ));
                }
                Err(StepError::Rhs { error, .. }) => return Err(fail(self, describe(&error))),
            }
        }
        self.t = t_target;
        if let Some((_, y, ev)) = self.last_sample.filter(|s| s.0 == t_target) {
            self.y = y;
            return self.outputs_from(&ev).map_err(|e| fail(self, describe(&e)));
        }
        self.y = self.solver.dense(t_target);
        if let Err(e) = self.update_outputs() {
            return Err(fail(self, describe(&e)));
        }
        Ok(())
    }

    /// Recomputes the outputs at (t, y).
    pub fn update_outputs(&mut self) -> Result<(), RhsError> {
        let ev: Evaluation = self.vehicle.evaluate(self.t, &self.y)?;
        self.outputs_from(&ev)
    }

    /// Fills the outputs from an evaluation at (t, y).
    fn outputs_from(&mut self, ev: &Evaluation) -> Result<(), RhsError> {
        let seat_ax = ev.seat_ax;
        let y = &self.y;
        let o = &mut self.outputs;
        o.body_x = y[ix::X];
        o.body_z = y[ix::Z];
        o.body_pitch = y[ix::PHI];
        o.body_vx = y[ix::VEL + ix::X];
        o.body_vz = y[ix::VEL + ix::Z];
        o.body_pitch_rate = y[ix::VEL + ix::PHI];
        o.seat_az = ev.seat_az;
        o.seat_ax = seat_ax;
        for i in 0..2 {
            o.stroke[i] = y[ix::S_F + i];
            o.stroke_rate[i] = y[ix::VEL + ix::S_F + i];
            o.tyre_fz[i] = ev.tyre[i].normal_force;
            o.tyre_fx[i] = ev.tyre[i].long_force;
            o.tyre_deflection[i] = ev.tyre[i].deflection;
            o.wheel_spin_rate[i] = y[ix::VEL + ix::TH_F + i];
            o.damper_force[i] = ev.damper_force[i];
            o.spring_force[i] = ev.spring_force[i];
            o.gas_force[i] = ev.gas_force[i];
            o.bumpstop_force[i] = ev.stops[i].bump + ev.stops[i].metal + ev.stops[i].rebound;
            o.wheel_torque[i] = ev.torque[i];
            o.road_height[i] = self.vehicle.road.at(ev.wheel_centre[i][0]).r;
            o.spring_preload[i] = self.vehicle.springs[i].preload;
        }
        let ob = &self.objectives;
        o.objective_peak_pitch = ob.peak_pitch;
        o.objective_peak_az = ob.peak_az;
        o.objective_std_az = ob.az.std();
        o.objective_std_fz = [ob.fz_front.std(), ob.fz_rear.std()];
        o.objective_max_std_fz = ob.max_std_fz();
        let c = &ob.criteria;
        o.objective_max_compression = c.max_compression;
        o.objective_max_coil_force = c.max_coil_force;
        o.objective_peak_ax = c.peak_ax;
        o.objective_speed_loss = c.speed_loss();
        o.objective_settling_time = c.settling_time();
        let (length, height) = c.jump(self.t, y[ix::X]);
        o.objective_jump_length = length;
        o.objective_jump_height = height;
        o.states = *y;
        Vehicle::derivative(y, ev, &mut o.derivatives);
        o.objective_az_wk_rms = ob.comfort.rms(ob.samples);
        o.objective_vdv = ob.comfort.vdv();
        let clamp = |n: u64| n.min(i32::MAX as u64) as i32;
        o.objective_samples = clamp(ob.samples);
        o.rhs_evaluations = clamp(self.solver.rhs_evals);
        o.steps_accepted = clamp(self.solver.accepted);
        o.steps_rejected = clamp(self.solver.rejected);
        let finite =
            y.iter().all(|v| v.is_finite()) && ev.seat_az.is_finite() && seat_ax.is_finite();
        if finite {
            Ok(())
        } else {
            Err(RhsError::NonFinite)
        }
    }
}
