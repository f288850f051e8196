//! The ORCA car as an FMU model: joins the generated variable table and the plain-Rust
//! simulation to the FMI core through the `FmuModel` trait, and encodes the model's
//! state for FMU snapshots.

use crate::fmi::model::{FmuModel, StepOutcome};
use crate::fmi::snapshot::{Reader, SnapshotError, Writer};
use crate::fmi::vars::{BaseType, Causality, VarInfo};
use crate::model::objectives::{Comfort, Criteria, Objectives, Welford};
use crate::model::params::{Params, ROAD_FILE};
use crate::model::simulation::{tolerances, Simulation, MAX_TIME};
use crate::model::tables::{
    near_zero_rest_force, read_table, DamperCurve, Loaded, Profile, Table, ZERO_FORCE_FRACTION,
};
use crate::model::vehicle::Vehicle;
use crate::solver::dopri5::Dopri5;
use crate::solver::dopri5::OdeSystem;
use crate::variables::{self, Variables};
use orca_car_data::clicks::ClickMap;
use std::sync::Arc;

// The library's FMI 2.0 symbols, for this model.
#[cfg(feature = "fmi2-exports")]
crate::export_fmi2!(crate::orca::Orca);

#[derive(Clone, Debug, PartialEq)]
pub struct Orca {
    pub vars: Variables,
    pub sim: Option<Simulation>,
    start_time: f64,
    stop_time: Option<f64>,
    /// Parameters changed since the simulation was started.
    dirty: bool,
    /// The FMU's resources folder (relative table paths resolve against it).
    resources: Option<std::path::PathBuf>,
    /// Model Exchange: the importer integrates the states.
    model_exchange: bool,
    /// Model Exchange: the time, states or inputs changed since the outputs were computed.
    outputs_stale: bool,
    /// What the last initialisation read leniently, for the log.
    notes: Vec<String>,
    /// Click maps read so far, by file (a cache, not part of the instance's state).
    maps: MapCache,
}

/// The click maps an instance has read, by resolved path and modification time, so that
/// the setters can check click settings against a map and initialisation need not parse
/// it again. It is a cache: two instances are equal whatever their caches hold.
#[derive(Clone, Debug, Default)]
struct MapCache(
    Vec<(
        std::path::PathBuf,
        Option<std::time::SystemTime>,
        Arc<ClickMap>,
    )>,
);

impl PartialEq for MapCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl MapCache {
    /// The map at `path` (against `resources`), read once per file version.
    fn get(
        &mut self,
        path: &str,
        resources: Option<&std::path::Path>,
    ) -> Result<Arc<ClickMap>, String> {
        let full = orca_car_data::resolve(path, resources);
        let modified = std::fs::metadata(&full).and_then(|m| m.modified()).ok();
        if let Some((_, _, m)) = self.0.iter().find(|(p, t, _)| *p == full && *t == modified) {
            return Ok(m.clone());
        }
        let map = Arc::new(ClickMap::read(path, resources).map_err(|e| e.to_string())?);
        self.0.retain(|(p, _, _)| *p != full);
        self.0.push((full, modified, map.clone()));
        Ok(map)
    }
}

/// The names of the click parameters per axle: the map, then lsc, hsc, lsr, hsr.
const CLICK_NAMES: [[&str; 5]; 2] = [
    [
        "damper.front.clicks",
        "damper.front.lsc",
        "damper.front.hsc",
        "damper.front.lsr",
        "damper.front.hsr",
    ],
    [
        "damper.rear.clicks",
        "damper.rear.lsc",
        "damper.rear.hsc",
        "damper.rear.lsr",
        "damper.rear.hsr",
    ],
];

/// The axle's click setting with -1 read as the map's reference.
fn setting_of(click: [i32; 4], map: &ClickMap) -> [i32; 4] {
    let mut s = click;
    for a in 0..4 {
        if s[a] == -1 {
            s[a] = map.reference[a];
        }
    }
    s
}

impl Orca {
    fn model_exchange_flag_to_sim(&mut self) {
        if let Some(sim) = &mut self.sim {
            sim.external = self.model_exchange;
        }
    }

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
                    self.outputs_stale = self.model_exchange;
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

/// Reads the files the parameters name: a damper table or a click map per axle (when set)
/// and the road profile (with road.profile = 4); errors name the variable, the file and the
/// line. A click map gives the table of the curve at the axle's click setting.
fn load_tables(
    p: &Params,
    resources: Option<&std::path::Path>,
    maps: &mut MapCache,
) -> Result<Loaded, String> {
    let read = |name: &str, path: &str| -> Result<Option<Arc<Table>>, String> {
        if path.is_empty() {
            return Ok(None);
        }
        read_table(path, resources)
            .map(|t| Some(Arc::new(t)))
            .map_err(|e| format!("{name}: {e}"))
    };
    let mut damper = [None, None];
    for (k, (a, table)) in [
        (&p.damper.front, "damper.front.table"),
        (&p.damper.rear, "damper.rear.table"),
    ]
    .into_iter()
    .enumerate()
    {
        let names = CLICK_NAMES[k];
        if !a.clicks.is_empty() {
            if !a.table.is_empty() {
                return Err(format!(
                    "{table} and {} are both set: a measured curve or a click map, not both",
                    names[0]
                ));
            }
            let map = maps
                .get(&a.clicks, resources)
                .map_err(|e| format!("{}: {e}", names[0]))?;
            let setting = setting_of(a.click, &map);
            if let Err((j, why)) = map.check(&setting) {
                return Err(format!("{} = {}: {why}", names[j + 1], setting[j]));
            }
            let t = map
                .table(&setting)
                .map_err(|e| format!("{}: {e}", names[0]))?;
            damper[k] = Some(Arc::new(t));
        } else {
            if let Some(j) = a.click.iter().position(|c| *c != -1) {
                return Err(format!(
                    "{} = {} needs a click map: set {}",
                    names[j + 1],
                    a.click[j],
                    names[0]
                ));
            }
            let t = read(table, &a.table)?;
            if let Some(t) = &t {
                DamperCurve::new(t).map_err(|e| format!("{table}: {e}"))?;
            }
            damper[k] = t;
        }
    }
    let road = if p.road.profile == ROAD_FILE {
        if p.road.file.is_empty() {
            return Err("road.profile = 4 reads a measured profile: set road.file".into());
        }
        let t = read("road.file", &p.road.file)?;
        if let Some(t) = &t {
            Profile::measured(t).map_err(|e| format!("road.file: {e}"))?;
        }
        t
    } else {
        None
    };
    Ok(Loaded { damper, road })
}

/// A note per damper table whose force at 0 m/s was read as zero.
fn zero_notes(loaded: &Loaded) -> Vec<String> {
    ["damper.front.table", "damper.rear.table"]
        .iter()
        .zip(&loaded.damper)
        .filter_map(|(name, t)| {
            let t = t.as_ref()?;
            let (f, line) = near_zero_rest_force(t)?;
            Some(format!(
                "{name}: {} line {line}: the force {f} N at 0 m/s is below {} % of the table's largest force and is read as zero",
                t.source,
                ZERO_FORCE_FRACTION * 100.0
            ))
        })
        .collect()
}

fn settable() -> impl Iterator<Item = &'static VarInfo> {
    variables::VARIABLES.iter().filter(|v| v.is_settable_kind())
}

// The variable table declares as many event indicators as the physics has.
const _: () = assert!(crate::model::vehicle::N_EVENT_INDICATORS == variables::N_EVENT_INDICATORS);

impl FmuModel for Orca {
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
            resources: None,
            model_exchange: false,
            outputs_stale: false,
            notes: Vec::new(),
            maps: MapCache::default(),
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
    fn get_string(&self, vr: u32) -> Option<&str> {
        variables::get_string(&self.vars, vr)
    }
    fn set_string(&mut self, vr: u32, value: &str) -> bool {
        let ok = variables::set_string(&mut self.vars, vr, value);
        if ok {
            self.after_set(BaseType::String, vr);
        }
        ok
    }
    fn first_non_finite_output(&self) -> Option<&'static str> {
        variables::first_non_finite_output(&self.vars)
    }
    fn check_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        let Some(info) = variables::info(BaseType::Integer, vr) else {
            return Ok(());
        };
        for (k, names) in CLICK_NAMES.iter().enumerate() {
            let Some(j) = names[1..].iter().position(|n| *n == info.name) else {
                continue;
            };
            let a = if k == 0 {
                &self.vars.params.damper.front
            } else {
                &self.vars.params.damper.rear
            };
            if value == -1 || a.clicks.is_empty() {
                return Ok(());
            }
            let path = a.clicks.clone();
            // A map that cannot be read is reported at initialisation, with its reason.
            let Ok(map) = self.maps.get(&path, self.resources.as_deref()) else {
                return Ok(());
            };
            let mut click = [-1; 4];
            click[j] = value;
            return map.check(&setting_of(click, &map)).map_err(|(_, why)| why);
        }
        Ok(())
    }
    fn set_resource_location(&mut self, path: Option<std::path::PathBuf>) {
        self.resources = path;
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) {
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.vars.time = start_time;
        self.dirty = true;
    }

    fn compute_initial_values(&mut self) -> Result<(), String> {
        if self.sim.is_none() || self.dirty {
            let p = &mut self.vars.params;
            p.loaded = load_tables(p, self.resources.as_deref(), &mut self.maps)?;
            self.notes = zero_notes(&p.loaded);
            // The generated ISO road covers the experiment at the initial speed (or a
            // minute without a stop time), with margin for the wheelbase.
            let duration = self
                .stop_time
                .map_or(60.0, |t| (t - self.start_time).clamp(0.0, 3600.0));
            p.iso_length = (p.vehicle.v0.max(1.0) * duration * 1.2 + 50.0).min(200_000.0);
            let sim = Simulation::start(
                &self.vars.params,
                self.vars.inputs.torque,
                self.start_time,
                self.stop_time,
            )
            .map_err(|e| e.to_string())?;
            let mut sim = sim;
            sim.external = self.model_exchange;
            self.sim = Some(sim);
            self.dirty = false;
            self.sync_outputs();
        }
        Ok(())
    }

    fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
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

    const N_STATES: usize = variables::N_CONTINUOUS_STATES;
    const N_EVENT_INDICATORS: usize = crate::model::vehicle::N_EVENT_INDICATORS;

    fn set_model_exchange(&mut self, on: bool) {
        self.model_exchange = on;
        self.model_exchange_flag_to_sim();
    }

    fn set_time(&mut self, t: f64) {
        if let Some(sim) = &mut self.sim {
            sim.set_external_time(t);
            self.vars.time = t;
            self.outputs_stale = true;
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Some(sim) = &mut self.sim {
            sim.set_external_states(x);
            self.outputs_stale = true;
        }
    }

    fn continuous_states(&self, x: &mut [f64]) {
        if let Some(sim) = &self.sim {
            x.copy_from_slice(&sim.y);
        }
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        let sim = self.sim.as_ref().ok_or("the model was not initialised")?;
        let mut d = [0.0; crate::model::vehicle::N_STATES];
        sim.vehicle
            .rhs(sim.t, &sim.y, &mut d)
            .map_err(|e| crate::model::simulation::describe(&e))?;
        dx.copy_from_slice(&d);
        Ok(())
    }

    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), String> {
        let sim = self.sim.as_ref().ok_or("the model was not initialised")?;
        let v = sim
            .vehicle
            .event_indicators(sim.t, &sim.y)
            .map_err(|e| crate::model::simulation::describe(&e))?;
        z.copy_from_slice(&v);
        Ok(())
    }

    fn event_update(&mut self) -> Result<Option<f64>, String> {
        let sim = self.sim.as_mut().ok_or("the model was not initialised")?;
        let next = sim.external_event()?;
        self.outputs_stale = true;
        Ok(next)
    }

    fn prepare_outputs(&mut self) -> Result<(), String> {
        if !self.outputs_stale {
            return Ok(());
        }
        if let Some(sim) = &mut self.sim {
            sim.update_outputs()
                .map_err(|e| crate::model::simulation::describe(&e))?;
        }
        self.sync_outputs();
        self.outputs_stale = false;
        Ok(())
    }

    fn encode(&self, w: &mut Writer) {
        for v in settable() {
            let x = match v.base {
                BaseType::Real => self.get_real(v.vr).unwrap_or(0.0),
                BaseType::Integer => f64::from(self.get_integer(v.vr).unwrap_or(0)),
                BaseType::Boolean => f64::from(u8::from(self.get_boolean(v.vr).unwrap_or(false))),
                BaseType::String => {
                    w.bytes(self.get_string(v.vr).unwrap_or_default().as_bytes());
                    continue;
                }
            };
            w.f64(x);
        }
        let p = &self.vars.params;
        w.f64(p.iso_length);
        for t in p
            .loaded
            .damper
            .iter()
            .chain(std::iter::once(&p.loaded.road))
        {
            w.bool(t.is_some());
            if let Some(t) = t {
                w.bytes(t.source.as_bytes());
                w.u64(t.x.len() as u64);
                for (x, y) in t.x.iter().zip(&t.y) {
                    w.f64(*x);
                    w.f64(*y);
                }
            }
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
        w.bool(s.external);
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
        for v in o.comfort.values() {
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
            if v.base == BaseType::String {
                let bytes = r.bytes()?;
                let text = std::str::from_utf8(bytes)
                    .map_err(|_| SnapshotError::Invalid(format!("{} is not UTF-8", v.name)))?;
                if !variables::set_string(&mut m.vars, v.vr, text) {
                    return Err(SnapshotError::Invalid(format!(
                        "{} cannot be restored",
                        v.name
                    )));
                }
                continue;
            }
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
                BaseType::String => false,
            };
            if !ok {
                return Err(SnapshotError::Invalid(format!(
                    "{} cannot be restored",
                    v.name
                )));
            }
        }
        let iso_length = r.f64()?;
        if !(iso_length.is_finite() && (0.0..=200_000.0).contains(&iso_length)) {
            return Err(SnapshotError::Invalid(
                "the stored ISO road length is invalid".into(),
            ));
        }
        m.vars.params.iso_length = iso_length;
        let mut tables = Vec::new();
        for _ in 0..3 {
            if !r.bool()? {
                tables.push(None);
                continue;
            }
            let source = String::from_utf8(r.bytes()?.to_vec())
                .map_err(|_| SnapshotError::Invalid("a stored table name is not UTF-8".into()))?;
            let n = r.u64()?;
            if n > (r.remaining() / 16) as u64 {
                return Err(SnapshotError::Truncated);
            }
            let (mut x, mut y) = (Vec::new(), Vec::new());
            for _ in 0..n {
                x.push(r.f64()?);
                y.push(r.f64()?);
            }
            if !x.iter().chain(&y).all(|v| v.is_finite()) {
                return Err(SnapshotError::Invalid(
                    "a stored table is not finite".into(),
                ));
            }
            tables.push(Some(std::sync::Arc::new(Table {
                source,
                x,
                y,
                lines: Vec::new(),
            })));
        }
        let road = tables.pop().flatten();
        let rear = tables.pop().flatten();
        let front = tables.pop().flatten();
        m.vars.params.loaded = Loaded {
            damper: [front, rear],
            road,
        };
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
        let external = r.bool()?;
        let objectives = Objectives {
            samples: r.u64()?,
            peak_pitch: r.f64()?,
            peak_az: r.f64()?,
            az: decode_welford(r)?,
            fz_front: decode_welford(r)?,
            fz_rear: decode_welford(r)?,
            criteria: decode_criteria(r)?,
            comfort: Comfort::from_values({
                let mut v = [0.0; 10];
                for x in v.iter_mut() {
                    *x = r.f64()?;
                }
                v
            }),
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
            external,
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
