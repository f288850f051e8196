//! Driver actions: drive and brake torque time functions (smoothed trapezoids) split between
//! the axles, to which the FMU's torque inputs are added.

use super::params::{DriverParams, TorquePulse};

/// Smooth ramp from 0 at t0 to 1 at t1 (3u^2 - 2u^3); a step when t1 <= t0.
#[inline]
fn ramp(t: f64, t0: f64, t1: f64) -> f64 {
    if t1 <= t0 {
        return if t >= t0 { 1.0 } else { 0.0 };
    }
    let u = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

#[inline]
fn pulse(p: &TorquePulse, t: f64) -> f64 {
    if p.torque == 0.0 {
        return 0.0;
    }
    p.torque * ramp(t, p.t0, p.t1) * (1.0 - ramp(t, p.t2, p.t3))
}

/// Front and rear wheel torques [N m] from the time functions alone.
#[inline]
pub fn axle_torques(p: &DriverParams, t: f64) -> [f64; 2] {
    let drive = pulse(&p.acc, t);
    let brake = -pulse(&p.brake, t);
    [
        p.split_drive * drive + p.split_brake * brake,
        (1.0 - p.split_drive) * drive + (1.0 - p.split_brake) * brake,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_and_split() {
        let p = DriverParams {
            acc: TorquePulse {
                torque: 2000.0,
                t0: 0.0,
                t1: 0.1,
                t2: 0.5,
                t3: 0.6,
            },
            brake: TorquePulse {
                torque: 1000.0,
                t0: 1.0,
                t1: 1.0,
                t2: 1.2,
                t3: 1.2,
            },
            split_drive: 0.5,
            split_brake: 0.6,
        };
        assert_eq!(axle_torques(&p, 0.3), [1000.0, 1000.0]);
        assert_eq!(axle_torques(&p, 0.05), [500.0, 500.0]);
        assert_eq!(axle_torques(&p, 0.8), [0.0, 0.0]);
        let b = axle_torques(&p, 1.1);
        assert!((b[0] + 600.0).abs() < 1e-12 && (b[1] + 400.0).abs() < 1e-12);
    }
}
