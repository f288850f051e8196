//! The ORCA car as an FMI slave: joins the generated variable table and the plain-Rust
//! simulation to the generic FMI layer through the `Slave` trait, and encodes the model's
//! state for FMU snapshots.

use crate::fmi2::slave::{Slave, StepOutcome};
use crate::fmi2::snapshot::{Reader, SnapshotError, Writer};
use crate::fmi2::vars::{BaseType, Causality, VarInfo};
use crate::model::objectives::{Criteria, Objectives, Welford};
use crate::model::simulation::{tolerances, Simulation, MAX_TIME};
use crate::model::vehicle::Vehicle;
use crate::solver::dopri5::Dopri5;
use crate::variables::{self, Variables};

#[derive(Clone, Debug, PartialEq)]
pub struct Orca {
    pub vars: Variables,
    pub sim: Option<Simulation>,
    start_time: f64,
    stop_time: Option<f64>,
    /// Parameters changed since the simulation was started.
    dirty: bool,
}

impl Orca {
    fn sync_outputs(&mut self) {
        if let Some(sim) = &self.sim {
            self.vars.outputs = sim.outputs;
            self.vars.time = sim.t;
        }
    }

    fn after_set(&mut self, base: BaseType, vr: u32) {
        match variables::info(base, vr).map(|i| i.causality) {
            Some(Causality::Input) => {
                if let Some(sim) = &mut self.sim {
                    sim.set_torque_input(self.vars.inputs.torque);
                }
            }
            _ => self.dirty = true,
        }
    }
}

fn encode_welford(w: &mut Writer, x: &Welford) {
    w.u64(x.n);
    w.f64(x.mean);
    w.f64(x.m2);
}

fn decode_criteria(r: &mut Reader) -> Result<Criteria, SnapshotError> {
    let mut v = [0.0; 17];
    for x in v.iter_mut() {
        *x = r.f64()?;
    }
    let flags = v[16];
    if !(flags == 0.0 || flags == 1.0 || flags == 2.0 || flags == 3.0) {
        return Err(SnapshotError::Invalid(
            "the stored jump-criteria flags are invalid".into(),
        ));
    }
    Ok(Criteria {
        max_compression: [v[0], v[1]],
        max_coil_force: [v[2], v[3]],
        peak_ax: v[4],
        v_first: v[5],
        v_min: v[6],
        z_first: v[7],
        flight_t0: v[8],
        flight_x0: v[9],
        flight_zmax: v[10],
        jump_duration: v[11],
        jump_length: v[12],
        jump_height: v[13],
        landing_t: v[14],
        last_unsettled: v[15],
        in_flight: flags == 1.0 || flags == 3.0,
        landed: flags >= 2.0,
    })
}

fn decode_welford(r: &mut Reader) -> Result<Welford, SnapshotError> {
    Ok(Welford {
        n: r.u64()?,
        mean: r.f64()?,
        m2: r.f64()?,
    })
}

fn settable() -> impl Iterator<Item = &'static VarInfo> {
    variables::VARIABLES.iter().filter(|v| v.is_settable_kind())
}

impl Slave for Orca {
    const GUID: &'static str = variables::GUID;
    const LOG_CATEGORIES: &'static [&'static str] = variables::LOG_CATEGORIES;
    const VARIABLES: &'static [VarInfo] = variables::VARIABLES;

    fn new() -> Self {
        Orca {
            vars: Variables::start_values(),
            sim: None,
            start_time: 0.0,
            stop_time: None,
            dirty: true,
        }
    }

    fn info(base: BaseType, vr: u32) -> Option<&'static VarInfo> {
        variables::info(base, vr)
    }

    fn get_real(&self, vr: u32) -> Option<f64> {
        variables::get_real(&self.vars, vr)
    }
    fn get_integer(&self, vr: u32) -> Option<i32> {
        variables::get_integer(&self.vars, vr)
    }
    fn get_boolean(&self, vr: u32) -> Option<bool> {
        variables::get_boolean(&self.vars, vr)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> bool {
        let ok = variables::set_real(&mut self.vars, vr, value);
        if ok {
            self.after_set(BaseType::Real, vr);
        }
        ok
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> bool {
        let ok = variables::set_integer(&mut self.vars, vr, value);
        if ok {
            self.after_set(BaseType::Integer, vr);
        }
        ok
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> bool {
        let ok = variables::set_boolean(&mut self.vars, vr, value);
        if ok {
            self.after_set(BaseType::Boolean, vr);
        }
        ok
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) {
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.vars.time = start_time;
        self.dirty = true;
    }

    fn compute_initial_values(&mut self) -> Result<(), String> {
        if self.sim.is_none() || self.dirty {
            let sim = Simulation::start(
                &self.vars.params,
                self.vars.inputs.torque,
                self.start_time,
                self.stop_time,
            )
            .map_err(|e| e.to_string())?;
            self.sim = Some(sim);
            self.dirty = false;
            self.sync_outputs();
        }
        Ok(())
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, |s| s.t)
    }

    fn do_step(&mut self, t_target: f64) -> StepOutcome {
        let Some(sim) = &mut self.sim else {
            return StepOutcome::Failed {
                t_reached: self.start_time,
                message: "the model was not initialised".into(),
            };
        };
        let result = sim.advance_to(t_target);
        self.sync_outputs();
        match result {
            Ok(()) => StepOutcome::Completed,
            Err(e) => {
                let t_reached = self.time();
                StepOutcome::Failed {
                    t_reached,
                    message: e.to_string(),
                }
            }
        }
    }

    fn statistics(&self) -> String {
        match &self.sim {
            Some(s) => format!(
                "{} right-hand-side evaluations, {} accepted and {} rejected steps, {} objective samples",
                s.solver.rhs_evals, s.solver.accepted, s.solver.rejected, s.objectives.samples
            ),
            None => "not initialised".into(),
        }
    }

    fn encode(&self, w: &mut Writer) {
        for v in settable() {
            let x = match v.base {
                BaseType::Real => self.get_real(v.vr).unwrap_or(0.0),
                BaseType::Integer => f64::from(self.get_integer(v.vr).unwrap_or(0)),
                BaseType::Boolean => f64::from(u8::from(self.get_boolean(v.vr).unwrap_or(false))),
            };
            w.f64(x);
        }
        w.f64(self.start_time);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.bool(self.dirty);
        w.f64(self.vars.time);
        let Some(s) = &self.sim else {
            w.bool(false);
            return;
        };
        w.bool(true);
        w.f64(s.t_start);
        w.f64(s.t);
        w.f64s(&s.y);
        w.f64(s.t_bound);
        w.u64(s.next_sample);
        w.bool(s.inputs_changed);
        let o = &s.objectives;
        w.u64(o.samples);
        w.f64(o.peak_pitch);
        w.f64(o.peak_az);
        encode_welford(w, &o.az);
        encode_welford(w, &o.fz_front);
        encode_welford(w, &o.fz_rear);
        for v in o.criteria.values() {
            w.f64(v);
        }
        let d = &s.solver;
        w.f64(d.t);
        w.f64s(&d.y);
        w.f64s(&d.f);
        w.f64(d.h_abs);
        w.f64(d.t_old);
        w.f64s(&d.y_old);
        for k in &d.k {
            w.f64s(k);
        }
        w.u64(d.rhs_evals);
        w.u64(d.accepted);
        w.u64(d.rejected);
    }

    fn decode(r: &mut Reader) -> Result<Self, SnapshotError> {
        let mut m = Orca::new();
        for v in settable() {
            let x = r.f64()?;
            if !x.is_finite() || x < v.min || x > v.max {
                return Err(SnapshotError::Invalid(format!(
                    "{} = {x} is out of range",
                    v.name
                )));
            }
            let ok = match v.base {
                BaseType::Real => variables::set_real(&mut m.vars, v.vr, x),
                BaseType::Integer => variables::set_integer(&mut m.vars, v.vr, x as i32),
                BaseType::Boolean => variables::set_boolean(&mut m.vars, v.vr, x != 0.0),
            };
            if !ok {
                return Err(SnapshotError::Invalid(format!(
                    "{} cannot be restored",
                    v.name
                )));
            }
        }
        m.start_time = r.f64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        m.stop_time = has_stop.then_some(stop);
        m.dirty = r.bool()?;
        m.vars.time = r.f64()?;
        let times_ok = [m.start_time, m.vars.time, stop]
            .iter()
            .all(|t| t.is_finite() && t.abs() <= MAX_TIME);
        if !times_ok || (has_stop && stop < m.start_time) {
            return Err(SnapshotError::Invalid(
                "the stored experiment times are invalid".into(),
            ));
        }
        if !r.bool()? {
            return Ok(m);
        }
        let params = &m.vars.params;
        let mut vehicle =
            Vehicle::new(params).map_err(|e| SnapshotError::Invalid(e.to_string()))?;
        vehicle.torque_input = m.vars.inputs.torque;
        let t_start = r.f64()?;
        let t = r.f64()?;
        let y = r.f64s()?;
        let t_bound = r.f64()?;
        let next_sample = r.u64()?;
        let inputs_changed = r.bool()?;
        let objectives = Objectives {
            samples: r.u64()?,
            peak_pitch: r.f64()?,
            peak_az: r.f64()?,
            az: decode_welford(r)?,
            fz_front: decode_welford(r)?,
            fz_rear: decode_welford(r)?,
            criteria: decode_criteria(r)?,
        };
        let solver = Dopri5 {
            tol: tolerances(params),
            t: r.f64()?,
            y: r.f64s()?,
            f: r.f64s()?,
            h_abs: r.f64()?,
            t_old: r.f64()?,
            y_old: r.f64s()?,
            k: {
                let mut k = [[0.0; 16]; 7];
                for row in k.iter_mut() {
                    *row = r.f64s()?;
                }
                k
            },
            rhs_evals: r.u64()?,
            accepted: r.u64()?,
            rejected: r.u64()?,
        };
        let mut sim = Simulation {
            vehicle,
            solver,
            objectives,
            t_start,
            t,
            y,
            t_bound,
            next_sample,
            outputs: Default::default(),
            inputs_changed,
            last_sample: None,
        };
        sim.check_consistent().map_err(SnapshotError::Invalid)?;
        // Outputs are a function of (t, y); a state that cannot be evaluated is refused.
        if sim.update_outputs().is_err() {
            return Err(SnapshotError::Invalid(
                "the stored state cannot be evaluated".into(),
            ));
        }
        m.sim = Some(sim);
        m.sync_outputs();
        Ok(m)
    }
}
