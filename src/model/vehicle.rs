//! The 7-DOF planar half car: leading/trailing-arm axle kinematics, the mass matrix and
//! velocity terms of Lagrange's equations, the generalised forces, and the right-hand side
//! y' = f(t, y) with y = [q, q', F_df, F_dr] (16 states).

use super::damper::{maxwell_rate, Backbone};
use super::driver::axle_torques;
use super::params::{ParamError, Params};
use super::road::Road;
use super::suspension::{
    gas_energy, gas_force, stop_energy, stop_forces, GasCurve, SpringStack, StopForces,
};
use super::tables::DamperCurve;
use super::tyre::{find_contact, tyre_forces, Contact, ContactError, TyreForces};
use crate::solver::dopri5::OdeSystem;

/// Number of states.
pub const N_STATES: usize = 16;
/// Switches of the right-hand side the model indicates (18 per axle; see
/// [`Vehicle::event_indicators`]).
pub const N_EVENT_INDICATORS: usize = 36;
pub type State = [f64; N_STATES];

/// Indices into the state vector.
pub mod ix {
    pub const X: usize = 0;
    pub const Z: usize = 1;
    pub const PHI: usize = 2;
    pub const TH_F: usize = 3;
    pub const TH_R: usize = 4;
    pub const S_F: usize = 5;
    pub const S_R: usize = 6;
    /// Velocities follow the positions in the same order.
    pub const VEL: usize = 7;
    pub const FD_F: usize = 14;
    pub const FD_R: usize = 15;
}

/// Why the right-hand side could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RhsError {
    Contact(ContactError),
    /// The arm reached its singular position or the mass matrix lost definiteness.
    Geometry,
    NonFinite,
}

/// Geometry of one axle at one stroke (body frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxleGeometry {
    /// Axle centre x (a) and z (zb = -h0 - s) in the body frame.
    pub a: f64,
    pub zb: f64,
    /// da/ds and d2a/ds2.
    pub da: f64,
    pub dda: f64,
    pub cos_b: f64,
    pub inv_cos: f64,
}

/// One axle's kinematic terms within an evaluation.
#[derive(Clone, Copy, Debug, Default)]
struct AxleKinematics {
    geo: AxleGeometry,
    /// R' p, R p_s and the velocity-product terms of the wheel centre's acceleration.
    w: [f64; 2],
    u: [f64; 2],
    gamma: [f64; 2],
    wc_dot: [f64; 2],
}

/// Everything computed in one evaluation: accelerations and the forces behind them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluation {
    pub qdd: [f64; 7],
    pub tyre: [TyreForces; 2],
    pub wheel_centre: [[f64; 2]; 2],
    pub spring_force: [f64; 2],
    pub gas_force: [f64; 2],
    pub stops: [StopForces; 2],
    pub damper_force: [f64; 2],
    pub coil_force: [f64; 2],
    pub torque: [f64; 2],
    /// Seat vertical acceleration in the world frame, gravity excluded [m/s^2].
    pub seat_az: f64,
    /// Seat horizontal acceleration in the world frame [m/s^2]: the seat sits at (x_s, z_s)
    /// in the body frame, so x = X + x_s cos(phi) + z_s sin(phi).
    pub seat_ax: f64,
    pub damper_rate: [f64; 2],
}

/// Solves M acc = rhs for the 5x5 mass matrix given by its blocks (upper triangle of the
/// body block, the two arm couplings and the stroke diagonal): the strokes are eliminated
/// first (a Schur complement onto the body block), whose 3x3 system is solved by its adjugate.
/// `None` when the matrix is not positive definite, as a general Cholesky would report.
///
/// ```
/// use orca_rally_car::model::vehicle::solve_mass;
/// // diag(2, 2, 2, 1, 1) with stroke 1 coupled to X by 0.5: a 5x5 system with known answer.
/// let body = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]];
/// let arm = [[0.5, 0.0, 0.0], [0.0; 3]];
/// let acc = solve_mass(body, &arm, &[1.0, 1.0], &[2.5, 2.0, 2.0, 1.5, 1.0]).unwrap();
/// for (a, e) in acc.iter().zip([1.0, 1.0, 1.0, 1.0, 1.0]) {
///     assert!((a - e).abs() < 1e-15);
/// }
/// ```
#[inline]
pub fn solve_mass(
    mut body: [[f64; 3]; 3],
    arm: &[[f64; 3]; 2],
    stroke: &[f64; 2],
    rhs: &[f64; 5],
) -> Option<[f64; 5]> {
    if !(stroke[0] > 0.0 && stroke[1] > 0.0) {
        return None;
    }
    let mut r = [rhs[0], rhs[1], rhs[2]];
    let inv_stroke = [1.0 / stroke[0], 1.0 / stroke[1]];
    for k in 0..2 {
        let inv = inv_stroke[k];
        let b = &arm[k];
        for row in 0..3 {
            let f = b[row] * inv;
            r[row] -= f * rhs[3 + k];
            for col in row..3 {
                body[row][col] -= f * b[col];
            }
        }
    }
    // The symmetric 3x3 Schur complement (upper triangle stored) solved by its adjugate:
    // one division and no square root on the chain. Positive definite by Sylvester's
    // criterion (the leading minors s00, c22 and the determinant positive), as a Cholesky
    // factorisation would find it.
    let (s00, s01, s02) = (body[0][0], body[0][1], body[0][2]);
    let (s11, s12, s22) = (body[1][1], body[1][2], body[2][2]);
    let c00 = s11 * s22 - s12 * s12;
    let c01 = s02 * s12 - s01 * s22;
    let c02 = s01 * s12 - s02 * s11;
    let c11 = s00 * s22 - s02 * s02;
    let c12 = s01 * s02 - s00 * s12;
    let c22 = s00 * s11 - s01 * s01;
    let det = s00 * c00 + s01 * c01 + s02 * c02;
    if !(s00 > 0.0 && c22 > 0.0 && det > 0.0) {
        return None;
    }
    let inv = 1.0 / det;
    let a0 = (c00 * r[0] + c01 * r[1] + c02 * r[2]) * inv;
    let a1 = (c01 * r[0] + c11 * r[1] + c12 * r[2]) * inv;
    let a2 = (c02 * r[0] + c12 * r[1] + c22 * r[2]) * inv;
    let body_acc = [a0, a1, a2];
    let mut out = [a0, a1, a2, 0.0, 0.0];
    for k in 0..2 {
        let b = &arm[k];
        out[3 + k] = (rhs[3 + k] - b[0] * body_acc[0] - b[1] * body_acc[1] - b[2] * body_acc[2])
            * inv_stroke[k];
    }
    Some(out)
}

/// The vehicle with all derived constants, ready to evaluate the right-hand side.
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    pub p: Params,
    pub road: Road,
    pub mass_axle: [f64; 2],
    pub wheel_inertia: [f64; 2],
    /// Arm pivot x in the body frame, and +1 (front, leading arm) / -1 (rear, trailing arm).
    pub pivot_x: [f64; 2],
    pub side: [f64; 2],
    pub sin_alpha: f64,
    /// 1 / arm length and 1 / wheel inertias (multiplications instead of divisions on the
    /// evaluation's dependency chain).
    pub inv_arm_length: f64,
    pub inv_wheel_inertia: [f64; 2],
    pub springs: [SpringStack; 2],
    pub backbone: [Backbone; 2],
    /// The gas force as a Chebyshev series (same values as `gas_force`, cheaper).
    pub gas: GasCurve,
    /// Additional torques from the FMU inputs, added to the driver's time functions.
    pub torque_input: [f64; 2],
}

impl Vehicle {
    /// Derives the model constants from the parameters; the road is placed relative to the
    /// front wheel centre at the design position.
    pub fn new(p: &Params) -> Result<Vehicle, ParamError> {
        p.validate()?;
        let v = &p.vehicle;
        let lw = v.arm_length;
        let reach = lw * v.arm_angle.cos();
        let pivot_x = [v.l1 - reach, -(v.wheelbase - v.l1) + reach];
        let g = v.gravity;
        let static_load = [
            v.mass_body * g * (v.wheelbase - v.l1) / v.wheelbase,
            v.mass_body * g * v.l1 / v.wheelbase,
        ];
        let gas0 = gas_force(&p.gas, 0.0);
        let springs = [
            SpringStack::new(&p.spring.front, p.spring.crossover, static_load[0] - gas0),
            SpringStack::new(&p.spring.rear, p.spring.crossover, static_load[1] - gas0),
        ];
        let d = &p.damper;
        let backbone = [(&d.front, 0), (&d.rear, 1)].map(|(a, k)| {
            match p.loaded.damper[k].as_ref().map(|t| DamperCurve::new(t)) {
                Some(Ok(curve)) => Ok(Backbone::with_table(
                    a,
                    std::sync::Arc::new(curve),
                    d.v_knee_comp,
                    d.v_knee_reb,
                )),
                Some(Err(e)) => Err(ParamError {
                    names: vec![if k == 0 {
                        "damper.front.table"
                    } else {
                        "damper.rear.table"
                    }],
                    reason: e.to_string(),
                }),
                None => Ok(Backbone::new(a, d.v_knee_comp, d.v_knee_reb)),
            }
        });
        let [b0, b1] = backbone;
        let backbone = [b0?, b1?];
        let mut vehicle = Vehicle {
            p: p.clone(),
            road: Road::Flat,
            mass_axle: [v.mass_front, v.mass_rear],
            wheel_inertia: [v.wheel_inertia_front, v.wheel_inertia_rear],
            pivot_x,
            side: [1.0, -1.0],
            sin_alpha: v.arm_angle.sin(),
            inv_arm_length: 1.0 / lw,
            inv_wheel_inertia: [1.0 / v.wheel_inertia_front, 1.0 / v.wheel_inertia_rear],
            springs,
            backbone,
            gas: GasCurve::new(&p.gas, &p.stop),
            torque_input: [0.0; 2],
        };
        vehicle.road = Road::from_params(p, vehicle.axle(0, 0.0).a)?;
        Ok(vehicle)
    }

    /// Axle-centre position and its stroke derivatives in the body frame.
    #[inline]
    pub fn axle(&self, i: usize, s: f64) -> AxleGeometry {
        let lw = self.p.vehicle.arm_length;
        let sin_b = self.sin_alpha + s * self.inv_arm_length;
        let cos_b = (1.0 - sin_b * sin_b).max(0.0).sqrt();
        let sg = self.side[i];
        let inv_cos = 1.0 / cos_b;
        AxleGeometry {
            a: self.pivot_x[i] + sg * lw * cos_b,
            zb: -self.p.vehicle.h0 - s,
            da: -sg * sin_b * inv_cos,
            dda: -sg * self.inv_arm_length * inv_cos * inv_cos * inv_cos,
            cos_b,
            inv_cos,
        }
    }

    /// Spring, gas and stop forces of axle i (everything but the damper).
    #[inline]
    fn elastic_forces(&self, i: usize, s: f64, s_dot: f64) -> (f64, f64, StopForces) {
        (
            self.springs[i].force(s),
            self.gas.force(s),
            stop_forces(&self.p.stop, s, s_dot),
        )
    }

    /// Evaluates accelerations and forces at (t, y).
    pub fn evaluate(&self, t: f64, y: &State) -> Result<Evaluation, RhsError> {
        let mut ev = Evaluation::default();
        self.evaluate_into(t, y, &mut ev)?;
        Ok(ev)
    }

    /// [`Vehicle::evaluate`] into `ev` (every field is written), without moving the result.
    #[inline]
    pub fn evaluate_into(&self, t: f64, y: &State, ev: &mut Evaluation) -> Result<(), RhsError> {
        let p = &self.p;
        let g = p.vehicle.gravity;
        let (phi, phid) = (y[ix::PHI], y[ix::VEL + ix::PHI]);
        let (xd, zd) = (y[ix::VEL + ix::X], y[ix::VEL + ix::Z]);
        let (sp, cp) = crate::model::trig::sin_cos(phi);
        let m_b = p.vehicle.mass_body;
        let m_tot = m_b + self.mass_axle[0] + self.mass_axle[1];

        let driver = axle_torques(&p.driver, t);
        let torque = [
            driver[0] + self.torque_input[0],
            driver[1] + self.torque_input[1],
        ];
        ev.torque = torque;

        // The mass matrix of (X, Z, phi, s_f, s_r) has a dense 3x3 block `body` for the body
        // coordinates, a 3x2 coupling `arm[i]` to each stroke and a diagonal stroke block
        // `stroke[i]` (the strokes do not couple with each other).
        let mut body = [[0.0; 3]; 3];
        let mut arm = [[0.0; 3]; 2];
        let mut stroke = [0.0; 2];
        let mut rhs = [0.0; 5];
        body[0][0] = m_tot;
        body[1][1] = m_tot;
        body[2][2] = p.vehicle.pitch_inertia;
        rhs[1] = -m_tot * g;
        rhs[2] = -(torque[0] + torque[1]);

        // In passes over both axles, so that the two axles' long chains (the contact search,
        // the Magic Formula's atan, atan, sin) are in flight together.
        let mut kin = [AxleKinematics::default(); 2];
        for (i, k) in kin.iter_mut().enumerate() {
            let s = y[ix::S_F + i];
            let sd = y[ix::VEL + ix::S_F + i];
            let geo = self.axle(i, s);
            if geo.cos_b.is_nan() || geo.cos_b <= 1e-3 {
                return Err(RhsError::Geometry);
            }
            let (a, zb, da, dda) = (geo.a, geo.zb, geo.da, geo.dda);
            // R p, R' p (= w), R p_s (= u), R' p_s, R p_ss.
            let rp = [cp * a + sp * zb, -sp * a + cp * zb];
            let w = [-sp * a + cp * zb, -cp * a - sp * zb];
            let u = [cp * da - sp, -sp * da - cp];
            let dps = [-sp * da - cp, -cp * da + sp];
            let rpss = [cp * dda, -sp * dda];
            let gamma = [
                -rp[0] * phid * phid + 2.0 * dps[0] * phid * sd + rpss[0] * sd * sd,
                -rp[1] * phid * phid + 2.0 * dps[1] * phid * sd + rpss[1] * sd * sd,
            ];
            let wc = [y[ix::X] + rp[0], y[ix::Z] + rp[1]];
            let wc_dot = [xd + w[0] * phid + u[0] * sd, zd + w[1] * phid + u[1] * sd];
            ev.wheel_centre[i] = wc;
            *k = AxleKinematics {
                geo,
                w,
                u,
                gamma,
                wc_dot,
            };
        }
        let mut contact = [Contact::default(); 2];
        for (i, c) in contact.iter_mut().enumerate() {
            let wc = ev.wheel_centre[i];
            *c =
                find_contact(&self.road, wc[0], wc[1], p.tyre.radius).map_err(RhsError::Contact)?;
        }
        for i in 0..2 {
            ev.tyre[i] = tyre_forces(
                &p.tyre,
                contact[i],
                kin[i].wc_dot,
                y[ix::VEL + ix::TH_F + i],
            );
        }

        for i in 0..2 {
            let s = y[ix::S_F + i];
            let sd = y[ix::VEL + ix::S_F + i];
            let AxleKinematics {
                geo, w, u, gamma, ..
            } = kin[i];
            let mi = self.mass_axle[i];
            let (a, zb, da) = (geo.a, geo.zb, geo.da);
            let tf = ev.tyre[i];
            let n = tf.contact.normal;
            let tg = tf.contact.tangent;
            let f = [
                tf.normal_force * n[0] + tf.long_force * tg[0],
                tf.normal_force * n[1] + tf.long_force * tg[1],
            ];

            let (spring, gas, stops) = self.elastic_forces(i, s, sd);
            let fd_state = y[ix::FD_F + i];
            let (damper, damper_rate) = if p.damper.hysteresis {
                (
                    fd_state,
                    maxwell_rate(&self.backbone[i], p.damper.k_h, sd, fd_state),
                )
            } else {
                (self.backbone[i].force(sd), 0.0)
            };
            let coil = spring + gas + stops.bump + stops.metal + stops.rebound - damper;
            ev.spring_force[i] = spring;
            ev.gas_force[i] = gas;
            ev.stops[i] = stops;
            ev.damper_force[i] = damper;
            ev.damper_rate[i] = damper_rate;
            ev.coil_force[i] = coil;

            let k = 3 + i;
            body[0][2] += mi * w[0];
            body[1][2] += mi * w[1];
            body[2][2] += mi * (a * a + zb * zb);
            arm[i] = [mi * u[0], mi * u[1], mi * (a + zb * da)];
            stroke[i] = mi * (1.0 + da * da);

            let dot = |p: [f64; 2], q: [f64; 2]| p[0] * q[0] + p[1] * q[1];
            rhs[0] += f[0] - mi * gamma[0];
            rhs[1] += f[1] - mi * gamma[1];
            rhs[2] += dot(w, f) - g * mi * w[1] - mi * dot(w, gamma);
            rhs[k] = dot(u, f) - g * mi * u[1] + coil
                - self.side[i] * torque[i] * self.inv_arm_length * geo.inv_cos
                - mi * dot(u, gamma);

            ev.qdd[ix::TH_F + i] =
                (torque[i] - tf.loaded_radius * tf.long_force) * self.inv_wheel_inertia[i];
        }
        let acc = solve_mass(body, &arm, &stroke, &rhs).ok_or(RhsError::Geometry)?;
        ev.qdd[ix::X] = acc[0];
        ev.qdd[ix::Z] = acc[1];
        ev.qdd[ix::PHI] = acc[2];
        ev.qdd[ix::S_F] = acc[3];
        ev.qdd[ix::S_R] = acc[4];

        let (xs, zs) = (p.seat.x, p.seat.z);
        ev.seat_az = acc[1] + (-xs * cp - zs * sp) * acc[2] + (xs * sp - zs * cp) * phid * phid;
        ev.seat_ax = acc[0] + (-xs * sp + zs * cp) * acc[2] + (-xs * cp - zs * sp) * phid * phid;
        Ok(())
    }

    /// The right-hand side's switching functions (Model Exchange's event indicators): every
    /// place where a branch of the model changes is a sign change of one of them. Per axle
    /// (18 each, front first): tyre deflection (contact and lift-off); the radial force
    /// before clipping; |tangential speed| - v_eps (the slip denominator); the tender's
    /// crossover; the spring stack's force before clipping; the bump stop's engagement,
    /// ramp end, damping direction and force before clipping; the metal stop's engagement
    /// and force before clipping; the rebound stop's engagement, ramp end, damping direction
    /// and force before clipping; the damper branch (sign of the force, or of the stroke rate
    /// without hysteresis); the contact point against the road's segment ends (1-cos bump
    /// and waves). The driver's torque breakpoints are time events, not indicators. Measured
    /// damper curves and sampled road profiles switch between table intervals, which are
    /// not indicated.
    pub fn event_indicators(
        &self,
        t: f64,
        y: &State,
    ) -> Result<[f64; N_EVENT_INDICATORS], RhsError> {
        let ev = self.evaluate(t, y)?;
        let p = &self.p;
        let st = &p.stop;
        let mut z = [0.0; N_EVENT_INDICATORS];
        for i in 0..2 {
            let s = y[ix::S_F + i];
            let sd = y[ix::VEL + ix::S_F + i];
            let tf = &ev.tyre[i];
            let e_bump = st.bump_s - s;
            let e_metal = st.metal_s - s;
            let e_reb = s - st.rebound_s;
            let (seg0, seg1) = match self.road {
                Road::Bump { x0, length, .. } => {
                    (tf.contact.xi - x0, tf.contact.xi - (x0 + length))
                }
                Road::Waves { x0, .. } => (tf.contact.xi - x0, 1.0),
                Road::Arc { cx, radius, .. } => ((tf.contact.xi - cx).abs() - radius, 1.0),
                _ => (1.0, 1.0),
            };
            let branch = if p.damper.hysteresis {
                y[ix::FD_F + i]
            } else {
                sd
            };
            let zi = [
                tf.deflection,
                p.tyre.kt * tf.deflection + p.tyre.ct * tf.deflection_rate,
                tf.tangential_speed.abs() - p.tyre.v_eps,
                s - self.springs[i].crossover,
                self.springs[i].force_unclipped(s),
                e_bump,
                e_bump - st.bump_ramp,
                -sd,
                st.bump_k * e_bump
                    + st.bump_k3 * e_bump * e_bump * e_bump
                    + st.bump_c * (e_bump / st.bump_ramp).min(1.0) * (-sd).max(0.0),
                e_metal,
                st.metal_k * e_metal - st.metal_c * sd,
                e_reb,
                e_reb - st.rebound_ramp,
                sd,
                st.rebound_k * e_reb
                    + st.rebound_c * (e_reb / st.rebound_ramp).min(1.0) * sd.max(0.0),
                branch,
                seg0,
                seg1,
            ];
            z[18 * i..18 * (i + 1)].copy_from_slice(&zi);
        }
        if z.iter().all(|v| v.is_finite()) {
            Ok(z)
        } else {
            Err(RhsError::NonFinite)
        }
    }

    /// The driver's torque breakpoints (time events of Model Exchange), in no order.
    pub fn time_events(&self) -> [f64; 8] {
        let d = &self.p.driver;
        [
            d.acc.t0, d.acc.t1, d.acc.t2, d.acc.t3, d.brake.t0, d.brake.t1, d.brake.t2, d.brake.t3,
        ]
    }

    /// Fills dy from an evaluation.
    #[inline]
    pub fn derivative(y: &State, ev: &Evaluation, dy: &mut State) {
        dy[..7].copy_from_slice(&y[7..14]);
        dy[7..14].copy_from_slice(&ev.qdd);
        dy[ix::FD_F] = ev.damper_rate[0];
        dy[ix::FD_R] = ev.damper_rate[1];
    }

    /// Full 7x7 mass matrix (for checks and the energy).
    pub fn mass_matrix(&self, y: &State) -> [[f64; 7]; 7] {
        let mut mm = [[0.0; 7]; 7];
        let jac = self.jacobians(y);
        mm[0][0] = self.p.vehicle.mass_body;
        mm[1][1] = self.p.vehicle.mass_body;
        mm[2][2] = self.p.vehicle.pitch_inertia;
        mm[3][3] = self.wheel_inertia[0];
        mm[4][4] = self.wheel_inertia[1];
        for (i, j) in jac.iter().enumerate() {
            for r in 0..7 {
                for c in 0..7 {
                    mm[r][c] += self.mass_axle[i] * (j[0][r] * j[0][c] + j[1][r] * j[1][c]);
                }
            }
        }
        mm
    }

    /// Jacobians dr_i/dq (2 x 7) of both wheel centres.
    pub fn jacobians(&self, y: &State) -> [[[f64; 7]; 2]; 2] {
        let (sp, cp) = y[ix::PHI].sin_cos();
        let mut out = [[[0.0; 7]; 2]; 2];
        for (i, jac) in out.iter_mut().enumerate() {
            let geo = self.axle(i, y[ix::S_F + i]);
            jac[0][ix::X] = 1.0;
            jac[1][ix::Z] = 1.0;
            jac[0][ix::PHI] = -sp * geo.a + cp * geo.zb;
            jac[1][ix::PHI] = -cp * geo.a - sp * geo.zb;
            jac[0][ix::S_F + i] = cp * geo.da - sp;
            jac[1][ix::S_F + i] = -sp * geo.da - cp;
        }
        out
    }

    /// Wheel-centre world positions.
    pub fn wheel_centres(&self, y: &State) -> [[f64; 2]; 2] {
        let (sp, cp) = y[ix::PHI].sin_cos();
        let mut out = [[0.0; 2]; 2];
        for (i, w) in out.iter_mut().enumerate() {
            let geo = self.axle(i, y[ix::S_F + i]);
            *w = [
                y[ix::X] + cp * geo.a + sp * geo.zb,
                y[ix::Z] - sp * geo.a + cp * geo.zb,
            ];
        }
        out
    }

    /// Mechanical energy: kinetic + gravity + tyre + spring, gas and stop potentials. It is
    /// conserved when every dissipative term is switched off (a verification check).
    pub fn energy(&self, y: &State) -> Result<f64, RhsError> {
        let mm = self.mass_matrix(y);
        let qd = &y[7..14];
        let mut kin = 0.0;
        for r in 0..7 {
            for c in 0..7 {
                kin += 0.5 * qd[r] * mm[r][c] * qd[c];
            }
        }
        let g = self.p.vehicle.gravity;
        let wc = self.wheel_centres(y);
        let mut pot = self.p.vehicle.mass_body * g * y[ix::Z];
        for (i, w) in wc.iter().enumerate() {
            pot += self.mass_axle[i] * g * w[1];
            let c = find_contact(&self.road, w[0], w[1], self.p.tyre.radius)
                .map_err(RhsError::Contact)?;
            let delta = self.p.tyre.radius - c.distance;
            if delta > 0.0 {
                pot += 0.5 * self.p.tyre.kt * delta * delta;
            }
            let s = y[ix::S_F + i];
            pot += self.springs[i].energy(s)
                + gas_energy(&self.p.gas, s)
                + stop_energy(&self.p.stop, s);
        }
        Ok(kin + pot)
    }
}

impl OdeSystem<N_STATES> for Vehicle {
    type Error = RhsError;

    #[inline]
    fn rhs(&self, t: f64, y: &State, dy: &mut State) -> Result<(), RhsError> {
        let mut ev = Evaluation::default();
        self.evaluate_into(t, y, &mut ev)?;
        Vehicle::derivative(y, &ev, dy);
        if dy.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(RhsError::NonFinite)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix5, Vector5};

    /// Every switch the evaluation shows between two nearby instants (tyre contact, spring
    /// lift-off, stops engaging, damper branch, bump segment) is a sign change of an event
    /// indicator, and the indicators agree with the forces: on the jump and the wavy road,
    /// sampled every 0.1 ms.
    #[test]
    fn every_switch_is_a_sign_change_of_an_event_indicator() {
        use crate::model::params::Params;
        use crate::model::simulation::Simulation;
        let wavy = Params::set0().on_paper_waves();
        let mut switches = 0;
        for p in [Params::set0(), wavy] {
            let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
            let mut last: Option<(Vec<bool>, Vec<bool>)> = None;
            for k in 1..=16_000 {
                let t = k as f64 * 1e-4;
                sim.advance_to(t).unwrap();
                let ev = sim.vehicle.evaluate(t, &sim.y).unwrap();
                let z = sim.vehicle.event_indicators(t, &sim.y).unwrap();
                let mut branches = Vec::new();
                for i in 0..2 {
                    let zi = &z[18 * i..18 * (i + 1)];
                    let st = &ev.stops[i];
                    assert_eq!(
                        ev.tyre[i].normal_force > 0.0,
                        zi[0] > 0.0 && zi[1] > 0.0,
                        "tyre at {t}"
                    );
                    assert_eq!(ev.spring_force[i] > 0.0, zi[4] > 0.0, "spring at {t}");
                    assert_eq!(
                        st.bump > 0.0,
                        zi[5] > 0.0 && zi[8] > 0.0,
                        "bump stop at {t}"
                    );
                    assert_eq!(
                        st.metal > 0.0,
                        zi[9] > 0.0 && zi[10] > 0.0,
                        "metal stop at {t}"
                    );
                    assert_eq!(
                        st.rebound < 0.0,
                        zi[11] > 0.0 && zi[14] > 0.0,
                        "rebound at {t}"
                    );
                    branches.extend([
                        ev.tyre[i].normal_force > 0.0,
                        ev.spring_force[i] > 0.0,
                        st.bump > 0.0,
                        st.metal > 0.0,
                        st.rebound < 0.0,
                        ev.damper_force[i] >= 0.0,
                    ]);
                }
                let signs: Vec<bool> = z.iter().map(|v| *v > 0.0).collect();
                if let Some((b0, s0)) = &last {
                    if *b0 != branches {
                        switches += 1;
                        assert_ne!(*s0, signs, "a switch near t = {t} without an indicator");
                    }
                }
                last = Some((branches, signs));
            }
        }
        assert!(switches > 20, "{switches} switches seen");
    }

    /// The block solve against nalgebra's general Cholesky on random mass matrices of the
    /// model's structure (strokes coupled to the body only).
    #[test]
    fn block_solve_matches_a_general_cholesky() {
        let mut u = crate::model::uniform(7);
        let mut rnd = || u() - 0.5;
        for _ in 0..1000 {
            let arm = [
                [rnd() * 40.0, rnd() * 40.0, rnd() * 40.0],
                [rnd() * 40.0, rnd() * 40.0, rnd() * 40.0],
            ];
            let stroke = [50.0 + 20.0 * rnd(), 60.0 + 20.0 * rnd()];
            let mut body = [[0.0; 3]; 3];
            body[0][0] = 1300.0;
            body[1][1] = 1300.0;
            body[0][2] = 100.0 * rnd();
            body[1][2] = 100.0 * rnd();
            body[2][2] = 1500.0 + 100.0 * rnd();
            let rhs = [
                rnd() * 1e4,
                rnd() * 1e4,
                rnd() * 1e4,
                rnd() * 1e3,
                rnd() * 1e3,
            ];
            let mut m = Matrix5::<f64>::zeros();
            for r in 0..3 {
                for c in r..3 {
                    m[(r, c)] = body[r][c];
                    m[(c, r)] = body[r][c];
                }
            }
            for k in 0..2 {
                for r in 0..3 {
                    m[(r, 3 + k)] = arm[k][r];
                    m[(3 + k, r)] = arm[k][r];
                }
                m[(3 + k, 3 + k)] = stroke[k];
            }
            let expect = m
                .cholesky()
                .unwrap()
                .solve(&Vector5::from_column_slice(&rhs));
            let got = solve_mass(body, &arm, &stroke, &rhs).unwrap();
            for i in 0..5 {
                assert!(
                    (got[i] - expect[i]).abs() <= 1e-12 * expect.amax().max(1.0),
                    "{i}"
                );
            }
        }
        let singular = [[0.0; 3]; 3];
        assert!(solve_mass(singular, &[[0.0; 3]; 2], &[1.0, 1.0], &[0.0; 5]).is_none());
        assert!(solve_mass(
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            &[[0.0; 3]; 2],
            &[0.0, 1.0],
            &[0.0; 5]
        )
        .is_none());
    }
}
