//! Road profiles r(X) with analytic slope and curvature: flat, the single 1-cos bump ("hopa")
//! and 1-cos waves. The contact search needs all three derivatives.

use super::params::{ParamError, Params, ROAD_FILE, ROAD_HOPA, ROAD_ISO, ROAD_WAVY};
use super::tables::{iso_profile, Profile};
use std::f64::consts::TAU;
use std::sync::Arc;

/// Height, slope and second derivative of the road at one X.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadPoint {
    pub r: f64,
    pub dr: f64,
    pub ddr: f64,
    /// Third derivative (for the contact search's Halley iteration).
    pub dddr: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Road {
    Flat,
    /// One period of (h/2)(1 - cos(2 pi (X - x0)/L)) between x0 and x0 + L.
    Bump {
        x0: f64,
        height: f64,
        length: f64,
    },
    /// The same shape repeated for every X >= x0.
    Waves {
        x0: f64,
        height: f64,
        length: f64,
    },
    /// A sampled profile (an ISO 8608 road or a measured one) in world X.
    Profile(Arc<Profile>),
    /// A circular arc of radius `radius` centred at (cx, cz), bulging up; used to verify
    /// the contact geometry. Outside |X - cx| < radius it is flat at cz.
    Arc {
        cx: f64,
        cz: f64,
        radius: f64,
    },
}

impl Road {
    /// Builds the road from its parameters; `x_front_wheel` is the front wheel centre's X at
    /// t = 0, from which `start` (and a measured profile's distance) is measured.
    pub fn from_params(params: &Params, x_front_wheel: f64) -> Result<Road, ParamError> {
        let p = &params.road;
        let x0 = x_front_wheel + p.start;
        Ok(match p.profile {
            ROAD_HOPA => Road::Bump {
                x0,
                height: p.height,
                length: p.length,
            },
            ROAD_WAVY => Road::Waves {
                x0,
                height: p.height,
                length: p.length,
            },
            ROAD_ISO => Road::Profile(Arc::new(iso_profile(
                p.iso_class,
                p.seed,
                x0,
                params.iso_length.max(10.0),
            ))),
            ROAD_FILE => {
                let t = params.loaded.road.as_ref().ok_or_else(|| ParamError {
                    names: vec!["road.file", "road.profile"],
                    reason: "road.profile = 4 reads a measured profile: set road.file".into(),
                })?;
                let mut shifted = (**t).clone();
                shifted.x.iter_mut().for_each(|x| *x += x_front_wheel);
                let profile = Profile::measured(&shifted).map_err(|e| ParamError {
                    names: vec!["road.file"],
                    reason: e.to_string(),
                })?;
                Road::Profile(Arc::new(profile))
            }
            _ => Road::Flat,
        })
    }

    #[inline]
    pub fn at(&self, x: f64) -> RoadPoint {
        match *self {
            Road::Flat => RoadPoint::FLAT,
            Road::Profile(ref p) => {
                let [r, dr, ddr, dddr] = p.at(x);
                RoadPoint { r, dr, ddr, dddr }
            }
            Road::Bump { x0, height, length } => {
                if x < x0 || x > x0 + length {
                    RoadPoint::FLAT
                } else {
                    one_minus_cos(x - x0, height, length)
                }
            }
            Road::Waves { x0, height, length } => {
                if x < x0 {
                    RoadPoint::FLAT
                } else {
                    one_minus_cos(x - x0, height, length)
                }
            }
            Road::Arc { cx, cz, radius } => {
                let u = x - cx;
                if u.abs() >= radius {
                    RoadPoint {
                        r: cz,
                        ..RoadPoint::FLAT
                    }
                } else {
                    let w = (radius * radius - u * u).sqrt();
                    let r2 = radius * radius;
                    RoadPoint {
                        r: cz + w,
                        dr: -u / w,
                        ddr: -r2 / (w * w * w),
                        dddr: -3.0 * r2 * u / w.powi(5),
                    }
                }
            }
        }
    }
}

impl Road {
    /// The road at `x`, given the road point `p` at `from` (a nearby point of the same
    /// smooth piece): for the 1-cos shapes the sine and cosine at `x` follow from those at
    /// `from` by the angle-addition rule with a short series for the small angle, instead
    /// of a new `sin_cos`. Elsewhere, and for angles over 0.1 rad, it is [`Road::at`].
    #[inline]
    pub fn at_near(&self, x: f64, from: f64, p: &RoadPoint) -> RoadPoint {
        let (x0, height, length, upper) = match *self {
            Road::Bump { x0, height, length } => (x0, height, length, x0 + length),
            Road::Waves { x0, height, length } => (x0, height, length, f64::INFINITY),
            _ => return self.at(x),
        };
        let k = TAU / length;
        let a = 0.5 * height;
        let d = k * (x - from);
        let inside = |u: f64| u >= x0 && u <= upper;
        if !(d.abs() <= 0.1 && a > 0.0 && inside(x) && inside(from)) {
            return self.at(x);
        }
        // sin and cos at `from`, recovered from the road point itself.
        let (s0, c0) = (p.dr / (a * k), 1.0 - p.r / a);
        let (sd, cd) = super::trig::small_sin_cos(d);
        let (sn, cs) = (s0 * cd + c0 * sd, c0 * cd - s0 * sd);
        RoadPoint {
            r: a * (1.0 - cs),
            dr: a * k * sn,
            ddr: a * k * k * cs,
            dddr: -a * k * k * k * sn,
        }
    }
}

/// One smooth 1-cos piece of the road: r = a (1 - cos(k (X - x0))) for X in [x0, upper].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CosinePiece {
    pub x0: f64,
    pub upper: f64,
    /// Half the height and the wavenumber 2 pi / L.
    pub a: f64,
    pub k: f64,
}

impl CosinePiece {
    /// The road point at phase sine `s` and cosine `c`.
    #[inline]
    pub fn point(&self, s: f64, c: f64) -> RoadPoint {
        let (a, k) = (self.a, self.k);
        RoadPoint {
            r: a * (1.0 - c),
            dr: a * k * s,
            ddr: a * k * k * c,
            dddr: -a * k * k * k * s,
        }
    }
}

impl Road {
    /// The 1-cos piece holding `x` in its interior, if the road there is one (the bump, the
    /// waves); `None` elsewhere (flat parts, sampled profiles, the arc).
    #[inline]
    pub fn cosine_piece(&self, x: f64) -> Option<CosinePiece> {
        let (x0, height, length, upper) = match *self {
            Road::Bump { x0, height, length } => (x0, height, length, x0 + length),
            Road::Waves { x0, height, length } => (x0, height, length, f64::INFINITY),
            _ => return None,
        };
        (x > x0 && x < upper && height > 0.0).then(|| CosinePiece {
            x0,
            upper,
            a: 0.5 * height,
            k: TAU / length,
        })
    }
}

impl RoadPoint {
    pub const FLAT: RoadPoint = RoadPoint {
        r: 0.0,
        dr: 0.0,
        ddr: 0.0,
        dddr: 0.0,
    };

    /// The point `d` further along, by Taylor expansion (for tiny `d`).
    #[inline]
    pub fn shifted(&self, d: f64) -> RoadPoint {
        RoadPoint {
            r: self.r + d * (self.dr + 0.5 * d * self.ddr),
            dr: self.dr + d * (self.ddr + 0.5 * d * self.dddr),
            ddr: self.ddr + d * self.dddr,
            dddr: self.dddr,
        }
    }
}

#[inline]
fn one_minus_cos(u: f64, h: f64, l: f64) -> RoadPoint {
    let k = TAU / l;
    let (s, c) = (k * u).sin_cos();
    let a = 0.5 * h;
    RoadPoint {
        r: a * (1.0 - c),
        dr: a * k * s,
        ddr: a * k * k * c,
        dddr: -a * k * k * k * s,
    }
}

/// The jump's bump and the paper's waves, for the tests of the road and the contact search.
#[cfg(test)]
pub(crate) fn test_roads() -> [Road; 2] {
    [
        Road::Bump {
            x0: 2.0,
            height: 0.14,
            length: 2.5,
        },
        Road::Waves {
            x0: 1.0,
            height: 0.05,
            length: 2.0,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_is_c1_with_analytic_derivatives() {
        let road = Road::Bump {
            x0: 2.0,
            height: 0.14,
            length: 2.5,
        };
        assert_eq!(road.at(1.999).r, 0.0);
        let crest = road.at(3.25);
        assert!((crest.r - 0.14).abs() < 1e-12);
        assert!(crest.dr.abs() < 1e-12);
        // Crest radius of curvature 2.26 m, as the spec states.
        assert!((1.0 / crest.ddr.abs() - 2.2613).abs() < 1e-3);
        // Finite-difference derivatives.
        for x in [2.3, 2.9, 3.6, 4.2] {
            let e = 1e-6;
            let fd = (road.at(x + e).r - road.at(x - e).r) / (2.0 * e);
            let fdd = (road.at(x + e).dr - road.at(x - e).dr) / (2.0 * e);
            assert!((fd - road.at(x).dr).abs() < 1e-8);
            assert!((fdd - road.at(x).ddr).abs() < 1e-6);
        }
        // Max slope pi h / L = 0.176.
        assert!((road.at(2.0 + 2.5 / 4.0).dr - std::f64::consts::PI * 0.14 / 2.5).abs() < 1e-12);
    }

    #[test]
    fn the_road_near_a_known_point_is_the_road() {
        for road in test_roads() {
            for k in 0..400 {
                let from = 0.9 + k as f64 * 0.0125;
                let p = road.at(from);
                for dx in [-0.03, -0.01, -1e-4, 0.0, 2e-3, 0.02, 0.031, 0.2] {
                    let (near, exact) = (road.at_near(from + dx, from, &p), road.at(from + dx));
                    let err = [
                        near.r - exact.r,
                        near.dr - exact.dr,
                        near.ddr - exact.ddr,
                        near.dddr - exact.dddr,
                    ];
                    let scale = [0.1, 0.3, 1.0, 3.0];
                    for (e, s) in err.iter().zip(scale) {
                        assert!(e.abs() <= 1e-15 * s, "{road:?} at {from} + {dx}: {err:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn waves_repeat() {
        let road = Road::Waves {
            x0: 1.0,
            height: 0.05,
            length: 2.0,
        };
        for x in [1.3, 2.7] {
            assert!((road.at(x).r - road.at(x + 4.0).r).abs() < 1e-12);
        }
        assert_eq!(road.at(0.5).r, 0.0);
    }
}
