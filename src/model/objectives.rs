//! The paper's objective quantities, accumulated on a fixed sampling grid so that they do not
//! depend on the master's communication step: peaks of |pitch| and |seat a_z|, running means
//! and variances (Welford) of a_z and of the front and rear normal loads, and the paper's
//! other jump criteria (largest compression and coilover force per axle, crew horizontal
//! acceleration, loss of speed, settling time after the jump, jump length and height).

/// Sampling interval of the objectives [s] (spec section 13).
pub const SAMPLE_DT: f64 = 1e-3;

/// Running mean and population variance (Welford).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Welford {
    pub n: u64,
    pub mean: f64,
    pub m2: f64,
}

impl Welford {
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// Population standard deviation (ddof = 0); 0 before any sample.
    pub fn std(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.m2 / self.n as f64).max(0.0).sqrt()
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Objectives {
    pub samples: u64,
    pub peak_pitch: f64,
    pub peak_az: f64,
    pub az: Welford,
    pub fz_front: Welford,
    pub fz_rear: Welford,
    pub criteria: Criteria,
    /// ISO 2631-1 W_k-weighted seat a_z: the filter and the sums of a_w^2 and a_w^4.
    pub comfort: Comfort,
}

/// One second-order section in transposed direct form II.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 2],
    pub z: [f64; 2],
}

impl Biquad {
    /// The bilinear transform (s = 2 fs (1 - z^-1)/(1 + z^-1)) of the analog section
    /// (n0 + n1 s + n2 s^2) / (d0 + d1 s + d2 s^2).
    pub fn bilinear(n: [f64; 3], d: [f64; 3], fs: f64) -> Biquad {
        let k = 2.0 * fs;
        let poly = |c: [f64; 3]| {
            [
                c[0] + c[1] * k + c[2] * k * k,
                2.0 * c[0] - 2.0 * c[2] * k * k,
                c[0] - c[1] * k + c[2] * k * k,
            ]
        };
        let (bn, ad) = (poly(n), poly(d));
        Biquad {
            b: [bn[0] / ad[0], bn[1] / ad[0], bn[2] / ad[0]],
            a: [ad[1] / ad[0], ad[2] / ad[0]],
            z: [0.0; 2],
        }
    }

    #[inline]
    pub fn push(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// The ISO 2631-1:1997 W_k weighting (vertical, seated) as four sections at `fs`: band
/// limiting (2nd-order Butterworth high pass at 0.4 Hz and low pass at 100 Hz), the
/// acceleration-velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and the upward step
/// (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91), gain 1: about 0.5 from 0.5 to 2 Hz,
/// 1 from 4 to 10 Hz (ISO 2631-1 Table 3).
pub fn wk_sections(fs: f64) -> [Biquad; 4] {
    let w = |f: f64| std::f64::consts::TAU * f;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let (q4, q5, q6) = (0.63, 0.91, 0.91);
    let r2 = std::f64::consts::SQRT_2;
    [
        Biquad::bilinear([0.0, 0.0, 1.0], [w1 * w1, r2 * w1, 1.0], fs),
        Biquad::bilinear([w2 * w2, 0.0, 0.0], [w2 * w2, r2 * w2, 1.0], fs),
        Biquad::bilinear(
            [1.0, 1.0 / w3, 0.0],
            [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
            fs,
        ),
        // (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2): 1 at high frequency, (w5/w6)^2 = 0.5
        // below the step.
        Biquad::bilinear([w5 * w5, w5 / q5, 1.0], [w6 * w6, w6 / q6, 1.0], fs),
    ]
}

/// ISO 2631-1 comfort of the seat: W_k-weighted a_z on the grid, its sums of squares and
/// fourth powers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comfort {
    pub filter: [Biquad; 4],
    pub sum2: f64,
    pub sum4: f64,
}

impl Default for Comfort {
    fn default() -> Self {
        Comfort {
            filter: wk_sections(1.0 / SAMPLE_DT),
            sum2: 0.0,
            sum4: 0.0,
        }
    }
}

impl Comfort {
    #[inline]
    pub fn push(&mut self, az: f64) {
        let y = self.filter.iter_mut().fold(az, |x, s| s.push(x));
        self.sum2 += y * y;
        self.sum4 += y * y * y * y;
    }

    /// Weighted r.m.s. over `n` samples [m/s^2].
    pub fn rms(&self, n: u64) -> f64 {
        if n == 0 {
            0.0
        } else {
            (self.sum2 / n as f64).sqrt()
        }
    }

    /// Vibration dose value [m/s^1.75].
    pub fn vdv(&self) -> f64 {
        (self.sum4 * SAMPLE_DT).sqrt().sqrt()
    }

    /// The filter state and the sums, for snapshots.
    pub fn values(&self) -> [f64; 10] {
        let f = &self.filter;
        [
            f[0].z[0], f[0].z[1], f[1].z[0], f[1].z[1], f[2].z[0], f[2].z[1], f[3].z[0], f[3].z[1],
            self.sum2, self.sum4,
        ]
    }

    pub fn from_values(v: [f64; 10]) -> Comfort {
        let mut c = Comfort::default();
        for (k, s) in c.filter.iter_mut().enumerate() {
            s.z = [v[2 * k], v[2 * k + 1]];
        }
        c.sum2 = v[8];
        c.sum4 = v[9];
        c
    }
}

/// Body pitch rate below which the body counts as settled after the jump [rad/s].
pub const SETTLED_PITCH_RATE: f64 = 0.1;

/// What the jump criteria need of one grid sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub t: f64,
    /// Body CG position [m] and forward speed [m/s].
    pub x: f64,
    pub z: f64,
    pub vx: f64,
    pub pitch_rate: f64,
    /// Seat horizontal acceleration (world frame) [m/s^2].
    pub seat_ax: f64,
    /// Suspension strokes (negative in compression) [m] and coilover forces [N].
    pub stroke: [f64; 2],
    pub coil_force: [f64; 2],
    pub tyre_fz: [f64; 2],
}

/// The paper's other jump criteria, accumulated on the grid. A flight is a phase in which
/// both tyres carry no load; the jump is the longest flight (by duration).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Criteria {
    /// Largest compression (-stroke, at least 0) per axle [m].
    pub max_compression: [f64; 2],
    /// Largest |coilover force| (springs, gas, stops and damper) per axle [N].
    pub max_coil_force: [f64; 2],
    /// Largest |seat a_x| [m/s^2].
    pub peak_ax: f64,
    /// Forward speed at the first sample and its minimum since [m/s].
    pub v_first: f64,
    pub v_min: f64,
    /// Body height at the first sample [m].
    pub z_first: f64,
    pub in_flight: bool,
    /// The flight under way: take-off time, body x there, highest body z so far.
    pub flight_t0: f64,
    pub flight_x0: f64,
    pub flight_zmax: f64,
    /// The longest finished flight: duration [s], length [m], height above z_first [m].
    pub jump_duration: f64,
    pub jump_length: f64,
    pub jump_height: f64,
    /// The end of the last finished flight, and whether there was one.
    pub landed: bool,
    pub landing_t: f64,
    /// The last sample time with |pitch rate| above `SETTLED_PITCH_RATE`.
    pub last_unsettled: f64,
}

impl Criteria {
    pub fn push(&mut self, first: bool, s: &Sample) {
        for i in 0..2 {
            self.max_compression[i] = self.max_compression[i].max(-s.stroke[i]);
            self.max_coil_force[i] = self.max_coil_force[i].max(s.coil_force[i].abs());
        }
        self.peak_ax = self.peak_ax.max(s.seat_ax.abs());
        if first {
            self.v_first = s.vx;
            self.v_min = s.vx;
            self.z_first = s.z;
            self.last_unsettled = s.t;
        }
        self.v_min = self.v_min.min(s.vx);
        if s.pitch_rate.abs() > SETTLED_PITCH_RATE {
            self.last_unsettled = s.t;
        }
        let airborne = s.tyre_fz[0] <= 0.0 && s.tyre_fz[1] <= 0.0;
        match (self.in_flight, airborne) {
            (false, true) => {
                self.in_flight = true;
                self.flight_t0 = s.t;
                self.flight_x0 = s.x;
                self.flight_zmax = s.z;
            }
            (true, true) => self.flight_zmax = self.flight_zmax.max(s.z),
            (true, false) => {
                self.in_flight = false;
                self.landed = true;
                self.landing_t = s.t;
                let duration = s.t - self.flight_t0;
                if duration > self.jump_duration {
                    self.jump_duration = duration;
                    self.jump_length = s.x - self.flight_x0;
                    self.jump_height = self.flight_zmax - self.z_first;
                }
            }
            (false, false) => {}
        }
    }

    pub fn speed_loss(&self) -> f64 {
        self.v_first - self.v_min
    }

    /// From the last landing until the pitch rate stays below the threshold [s]; 0 without
    /// a landing.
    pub fn settling_time(&self) -> f64 {
        if self.landed {
            (self.last_unsettled - self.landing_t).max(0.0)
        } else {
            0.0
        }
    }

    /// Length and height of the jump, counting a flight still under way at `x`, `t`.
    pub fn jump(&self, t: f64, x: f64) -> (f64, f64) {
        if self.in_flight && t - self.flight_t0 > self.jump_duration {
            (x - self.flight_x0, self.flight_zmax - self.z_first)
        } else {
            (self.jump_length, self.jump_height)
        }
    }

    /// Every stored value, for the snapshot's range check.
    pub fn values(&self) -> [f64; 17] {
        [
            self.max_compression[0],
            self.max_compression[1],
            self.max_coil_force[0],
            self.max_coil_force[1],
            self.peak_ax,
            self.v_first,
            self.v_min,
            self.z_first,
            self.flight_t0,
            self.flight_x0,
            self.flight_zmax,
            self.jump_duration,
            self.jump_length,
            self.jump_height,
            self.landing_t,
            self.last_unsettled,
            f64::from(u8::from(self.in_flight) + 2 * u8::from(self.landed)),
        ]
    }
}

impl Objectives {
    #[inline]
    pub fn push(&mut self, pitch: f64, az: f64, fz_front: f64, fz_rear: f64) {
        self.samples += 1;
        self.peak_pitch = self.peak_pitch.max(pitch.abs());
        self.peak_az = self.peak_az.max(az.abs());
        self.az.push(az);
        self.comfort.push(az);
        self.fz_front.push(fz_front);
        self.fz_rear.push(fz_rear);
    }

    pub fn max_std_fz(&self) -> f64 {
        self.fz_front.std().max(self.fz_rear.std())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, x: f64, z: f64, fz: [f64; 2], rate: f64) -> Sample {
        Sample {
            t,
            x,
            z,
            vx: 20.0 - t,
            pitch_rate: rate,
            seat_ax: -t,
            stroke: [-0.1 * t, 0.05],
            coil_force: [1000.0 * t, -3000.0],
            tyre_fz: fz,
        }
    }

    #[test]
    fn jump_criteria_of_a_hand_made_run() {
        // Ground until 0.2 s, airborne 0.2-0.5 s (peak height 0.9 at 0.3 s), ground, a
        // short hop 0.7-0.8 s, then pitching until 1.1 s and settled afterwards.
        let mut c = Criteria::default();
        for k in 0..=150 {
            let t = k as f64 * 0.01;
            let air = (0.2..0.5).contains(&t) || (0.7..0.8).contains(&t);
            let z = if (0.2..0.5).contains(&t) {
                0.9 - (t - 0.3).abs()
            } else {
                0.6
            };
            let rate = if t <= 1.1 { 0.5 } else { 0.01 };
            let fz = if air { [0.0, 0.0] } else { [5e3, 4e3] };
            c.push(k == 0, &sample(t, 20.0 * t, z, fz, rate));
        }
        assert!((c.jump_duration - 0.3).abs() < 1e-9);
        assert!((c.jump_length - 20.0 * 0.3).abs() < 1e-9);
        assert!((c.jump_height - 0.3).abs() < 1e-12);
        // Settling counts from the last landing (0.8 s) to the last unsettled sample (1.1 s).
        assert!((c.settling_time() - 0.3).abs() < 1e-9);
        assert!((c.speed_loss() - 1.5).abs() < 1e-12);
        assert!((c.max_compression[0] - 0.15).abs() < 1e-12);
        assert_eq!(c.max_compression[1], 0.0);
        assert_eq!(c.max_coil_force, [1500.0, 3000.0]);
        assert!((c.peak_ax - 1.5).abs() < 1e-12);
        // No flight: no jump, no settling time.
        let mut g = Criteria::default();
        g.push(true, &sample(0.0, 0.0, 0.6, [1.0, 1.0], 1.0));
        assert_eq!((g.jump(0.0, 0.0), g.settling_time()), ((0.0, 0.0), 0.0));
        // A flight still under way counts.
        g.push(false, &sample(0.1, 2.0, 0.7, [0.0, 0.0], 1.0));
        g.push(false, &sample(0.2, 4.0, 0.8, [0.0, 0.0], 1.0));
        assert_eq!(g.jump(0.2, 4.0), (2.0, 0.8 - 0.6));
    }

    #[test]
    fn welford_matches_two_pass_population_std() {
        let xs: Vec<f64> = (0..1601)
            .map(|k| (k as f64 * 0.37).sin() * 10.0 + 3.0)
            .collect();
        let mut w = Welford::default();
        xs.iter().for_each(|&x| w.push(x));
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!((w.std() - var.sqrt()).abs() < 1e-12);
        assert!((w.mean - mean).abs() < 1e-12);
    }
}
