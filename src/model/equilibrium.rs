//! Static equilibrium on the road at t = 0: the closed form of the spec (section 11), refined
//! by Newton iterations on (z, pitch, strokes) so that the residual accelerations vanish.

use super::vehicle::{ix, RhsError, State, Vehicle};
use nalgebra::{Matrix4, Vector4};

/// Residual accelerations after refinement are below this [m/s^2 or rad/s^2].
pub const EQUILIBRIUM_TOL: f64 = 1e-10;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EquilibriumError {
    Rhs(RhsError),
    /// Newton did not converge; the residual reached.
    NoConvergence(f64),
}

/// Sets the spin rates to rolling without slip for the current tyre deflections.
fn roll_without_slip(veh: &Vehicle, y: &mut State) {
    let v0 = veh.p.vehicle.v0;
    let r0 = veh.p.tyre.radius;
    let wc = veh.wheel_centres(y);
    for i in 0..2 {
        let delta = (r0 - (wc[i][1] - veh.road.at(wc[i][0]).r)).max(0.0);
        y[ix::VEL + ix::TH_F + i] = v0 / (r0 - delta / 3.0);
    }
}

/// The closed-form initial state of the spec.
pub fn closed_form(veh: &Vehicle) -> State {
    let p = &veh.p;
    let v = &p.vehicle;
    let g = v.gravity;
    let load = [
        v.mass_body * g * (v.wheelbase - v.l1) / v.wheelbase + v.mass_front * g,
        v.mass_body * g * v.l1 / v.wheelbase + v.mass_rear * g,
    ];
    let delta = [load[0] / p.tyre.kt, load[1] / p.tyre.kt];
    let (af, ar) = (veh.axle(0, 0.0).a, veh.axle(1, 0.0).a);
    let phi0 = ((delta[0] - delta[1]) / (af - ar)).asin();
    let mut y = [0.0; 16];
    y[ix::Z] = (p.tyre.radius - delta[0]) + af * phi0.sin() + v.h0 * phi0.cos();
    y[ix::PHI] = phi0;
    y[ix::VEL + ix::X] = v.v0;
    roll_without_slip(veh, &mut y);
    y
}

const UNKNOWNS: [usize; 4] = [ix::Z, ix::PHI, ix::S_F, ix::S_R];

fn residual(veh: &Vehicle, y: &State) -> Result<Vector4<f64>, RhsError> {
    let ev = veh.evaluate(0.0, y)?;
    Ok(Vector4::new(
        ev.qdd[ix::Z],
        ev.qdd[ix::PHI],
        ev.qdd[ix::S_F],
        ev.qdd[ix::S_R],
    ))
}

/// Static equilibrium with velocities zero except the forward speed and the rolling wheels.
pub fn static_equilibrium(veh: &Vehicle) -> Result<State, EquilibriumError> {
    let mut y = closed_form(veh);
    let mut r = residual(veh, &y).map_err(EquilibriumError::Rhs)?;
    for _ in 0..50 {
        if r.amax() < EQUILIBRIUM_TOL {
            return Ok(y);
        }
        let mut jac = Matrix4::<f64>::zeros();
        for (c, &k) in UNKNOWNS.iter().enumerate() {
            let e = 1e-7;
            let mut yp = y;
            yp[k] += e;
            let mut ym = y;
            ym[k] -= e;
            let d = (residual(veh, &yp).map_err(EquilibriumError::Rhs)?
                - residual(veh, &ym).map_err(EquilibriumError::Rhs)?)
                / (2.0 * e);
            jac.set_column(c, &d);
        }
        let dx = jac
            .lu()
            .solve(&(-r))
            .ok_or(EquilibriumError::NoConvergence(r.amax()))?;
        for (c, &k) in UNKNOWNS.iter().enumerate() {
            y[k] += dx[c];
        }
        roll_without_slip(veh, &mut y);
        r = residual(veh, &y).map_err(EquilibriumError::Rhs)?;
    }
    if r.amax() < EQUILIBRIUM_TOL {
        Ok(y)
    } else {
        Err(EquilibriumError::NoConvergence(r.amax()))
    }
}
