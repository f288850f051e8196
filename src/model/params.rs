//! Every physical parameter of the ORCA model as a typed field, plus the checks that refuse
//! combinations which make the model meaningless. Start values live in the variable table
//! (`modelDescription/variables.toml`); `Params::default()` is generated from it.

use std::fmt;

/// Road profile selector (`road.profile`).
pub const ROAD_FLAT: i32 = 0;
/// Single 1-cos bump, the paper's "hopa".
pub const ROAD_HOPA: i32 = 1;
/// 1-cos waves from the start point on.
pub const ROAD_WAVY: i32 = 2;
/// ISO 8608 random road of class `iso_class` from `seed`, from the start point on.
pub const ROAD_ISO: i32 = 3;
/// Measured profile from `file`.
pub const ROAD_FILE: i32 = 4;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct RoadParams {
    pub profile: i32,
    /// Peak-to-valley height [m].
    pub height: f64,
    /// Bump length or wavelength [m].
    pub length: f64,
    /// Start of the obstacle ahead of the front wheel centre at t = 0 [m].
    pub start: f64,
    /// ISO 8608 class 1..8 (A..H) and seed of `ROAD_ISO`.
    pub iso_class: i32,
    pub seed: i32,
    /// CSV file of `ROAD_FILE`.
    pub file: String,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct VehicleParams {
    pub v0: f64,
    pub mass_body: f64,
    pub mass_front: f64,
    pub mass_rear: f64,
    pub pitch_inertia: f64,
    pub wheel_inertia_front: f64,
    pub wheel_inertia_rear: f64,
    pub wheelbase: f64,
    /// Front axle to CG, horizontal [m].
    pub l1: f64,
    /// CG above the wheel-centre line [m].
    pub h0: f64,
    pub arm_length: f64,
    /// Arm inclination at the design position [rad], positive with the pivot above the axle.
    pub arm_angle: f64,
    pub gravity: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct TyreParams {
    pub radius: f64,
    pub kt: f64,
    pub ct: f64,
    pub mu: f64,
    pub b: f64,
    pub c: f64,
    pub e: f64,
    pub v_eps: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpringParams {
    pub k_main: f64,
    pub k_tender: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GasParams {
    pub rod_area: f64,
    pub p0: f64,
    pub volume: f64,
    pub n: f64,
    pub p_atm: f64,
    pub dampers_per_axle: i32,
}

/// Set0 slopes of one axle's dampers and the four adjuster multipliers d1..d4.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DamperAxleParams {
    pub c_ls_comp: f64,
    pub c_hs_comp: f64,
    pub c_ls_reb: f64,
    pub c_hs_reb: f64,
    /// Low-speed compression multiplier.
    pub d1: f64,
    /// High-speed compression multiplier.
    pub d2: f64,
    /// Low-speed rebound multiplier.
    pub d3: f64,
    /// High-speed rebound multiplier.
    pub d4: f64,
    /// CSV file of a measured curve (empty: the parametric backbone).
    pub table: String,
    /// CSV file of a click map (empty: none); see orca_car_data::clicks.
    pub clicks: String,
    /// The click setting lsc, hsc, lsr, hsr of the map (-1: the map's reference).
    pub click: [i32; 4],
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct DamperParams {
    pub front: DamperAxleParams,
    pub rear: DamperAxleParams,
    pub v_knee_comp: f64,
    pub v_knee_reb: f64,
    pub k_h: f64,
    /// Maxwell hysteresis element on (true) or pure backbone (false).
    pub hysteresis: bool,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct StopParams {
    pub bump_s: f64,
    pub bump_k: f64,
    pub bump_k3: f64,
    pub bump_c: f64,
    pub bump_ramp: f64,
    pub metal_s: f64,
    pub metal_k: f64,
    pub metal_c: f64,
    pub rebound_s: f64,
    pub rebound_k: f64,
    pub rebound_c: f64,
    pub rebound_ramp: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SeatParams {
    pub x: f64,
    pub z: f64,
}

/// One driver time function: amplitude and the four ramp times t0 <= t1 <= t2 <= t3.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TorquePulse {
    pub torque: f64,
    pub t0: f64,
    pub t1: f64,
    pub t2: f64,
    pub t3: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct DriverParams {
    pub acc: TorquePulse,
    /// Braking pulse; `torque` is a magnitude (>= 0) and acts against the wheel spin.
    pub brake: TorquePulse,
    pub split_drive: f64,
    pub split_brake: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolverParams {
    pub rtol: f64,
    pub atol_position: f64,
    pub atol_velocity: f64,
    pub atol_force: f64,
    pub h_max: f64,
    pub h_min: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpringPair {
    pub front: SpringParams,
    pub rear: SpringParams,
    pub crossover: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Params {
    pub road: RoadParams,
    pub vehicle: VehicleParams,
    pub tyre: TyreParams,
    pub spring: SpringPair,
    pub gas: GasParams,
    pub damper: DamperParams,
    pub stop: StopParams,
    pub seat: SeatParams,
    pub driver: DriverParams,
    pub solver: SolverParams,
    /// Tables read from the files named above, at initialisation.
    pub loaded: super::tables::Loaded,
    /// Length of the generated ISO road [m] (from the speed and the experiment's duration).
    pub iso_length: f64,
}

/// A parameter combination the model cannot simulate meaningfully.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Names of the variables involved, as in the variable table.
    pub names: Vec<&'static str>,
    pub reason: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.names.join(", "), self.reason)
    }
}

impl std::error::Error for ParamError {}

fn check(ok: bool, names: &[&'static str], reason: impl Into<String>) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            names: names.to_vec(),
            reason: reason.into(),
        })
    }
}

impl Params {
    /// These parameters on the paper's wavy road (orca-opt's `wavy` scenario): 1-cos waves
    /// 0.05 m high and 2 m long, starting 1 m ahead of the front wheel, driven at 15 m/s.
    ///
    /// ```
    /// use orca_rally_car::model::params::{Params, ROAD_WAVY};
    /// let p = Params::first_calibration().on_paper_waves();
    /// assert_eq!((p.road.profile, p.road.height, p.vehicle.v0), (ROAD_WAVY, 0.05, 15.0));
    /// ```
    pub fn on_paper_waves(mut self) -> Params {
        self.road.profile = ROAD_WAVY;
        self.road.height = 0.05;
        self.road.length = 2.0;
        self.road.start = 1.0;
        self.vehicle.v0 = 15.0;
        self
    }

    /// Refuses combinations of parameters that make the model meaningless. Single values are
    /// range-checked against the table's min/max when they are set; this checks the relations.
    pub fn validate(&self) -> Result<(), ParamError> {
        let v = &self.vehicle;
        check(
            v.l1 > 0.0 && v.l1 < v.wheelbase,
            &["vehicle.l1", "vehicle.wheelbase"],
            format!(
                "the CG must lie between the axles (0 < l1 = {} < wheelbase = {})",
                v.l1, v.wheelbase
            ),
        )?;
        let lw = v.arm_length;
        let reach = lw * v.arm_angle.cos();
        check(
            reach < v.l1 && reach < v.wheelbase - v.l1,
            &["vehicle.arm_length", "vehicle.arm_angle", "vehicle.l1"],
            format!(
                "the arm pivots must stay between the axles and the CG (arm reach {reach:.3} m)"
            ),
        )?;
        let st = &self.stop;
        check(
            st.metal_s < st.bump_s && st.bump_s < 0.0 && st.rebound_s > 0.0,
            &["stop.metal.s", "stop.bump.s", "stop.rebound.s"],
            "the stops must satisfy metal.s < bump.s < 0 < rebound.s",
        )?;
        let sin_min = v.arm_angle.sin() + st.metal_s.min(-0.3) / lw;
        let sin_max = v.arm_angle.sin() + st.rebound_s.max(0.3) / lw;
        check(
            sin_min > -0.95 && sin_max < 0.95,
            &["vehicle.arm_length", "vehicle.arm_angle"],
            format!("the arm of length {lw} m reaches its singular (vertical) position within the stroke range"),
        )?;
        check(
            self.spring.crossover < 0.0 && self.spring.crossover > st.metal_s,
            &["spring.crossover", "stop.metal.s"],
            "the tender crossover must lie in bump, above the metal stop",
        )?;
        let gas = &self.gas;
        check(
            gas.volume + gas.rod_area * (st.metal_s - 0.05) > 0.0,
            &["gas.volume", "gas.rod_area", "stop.metal.s"],
            "the gas volume would vanish within the stroke range",
        )?;
        let r = &self.road;
        if (r.profile == ROAD_HOPA || r.profile == ROAD_WAVY) && r.height > 0.0 {
            // Nearest-point contact is unique only while R0 is below the smallest concave
            // radius of curvature of the road, (L/2pi)^2 * 2/h for a 1-cos profile.
            let k = std::f64::consts::TAU / r.length;
            let radius = 2.0 / (r.height * k * k);
            check(
                self.tyre.radius < radius,
                &["road.height", "road.length", "tyre.R0"],
                format!(
                    "the road's smallest concave radius of curvature ({radius:.3} m) is below the tyre radius ({} m); the contact search cannot handle it",
                    self.tyre.radius
                ),
            )?;
        }
        for (name, p) in [
            ("driver.acc", &self.driver.acc),
            ("driver.brake", &self.driver.brake),
        ] {
            check(
                p.t0 <= p.t1 && p.t1 <= p.t2 && p.t2 <= p.t3,
                &[if name == "driver.acc" {
                    "driver.acc.t0..t3"
                } else {
                    "driver.brake.t0..t3"
                }],
                format!("{name}: the ramp times must satisfy t0 <= t1 <= t2 <= t3"),
            )?;
        }
        let s = &self.solver;
        check(
            s.h_min < s.h_max,
            &["solver.h_min", "solver.h_max"],
            "the step-size floor must be below the step-size cap",
        )?;
        let d = &self.damper;
        for (axle, a) in [("front", &d.front), ("rear", &d.rear)] {
            check(
                a.c_ls_comp * a.d1 > 0.0
                    && a.c_hs_comp * a.d2 > 0.0
                    && a.c_ls_reb * a.d3 > 0.0
                    && a.c_hs_reb * a.d4 > 0.0,
                &["damper.*.c_*", "damper.*.d1..d4"],
                format!("damper.{axle}: every effective damping slope must be positive"),
            )?;
        }
        Ok(())
    }
}
