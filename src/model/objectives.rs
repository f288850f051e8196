//! The paper's objective quantities, accumulated on a fixed sampling grid so that they do not
//! depend on the master's communication step: peaks of |pitch| and |seat a_z|, and running
//! means and variances (Welford) of a_z and of the front and rear normal loads.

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
}

impl Objectives {
    #[inline]
    pub fn push(&mut self, pitch: f64, az: f64, fz_front: f64, fz_rear: f64) {
        self.samples += 1;
        self.peak_pitch = self.peak_pitch.max(pitch.abs());
        self.peak_az = self.peak_az.max(az.abs());
        self.az.push(az);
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
