//! The tyre: nearest-point (adaptive) contact on a smooth road, the one-sided radial force
//! that lets the wheel lift off, and the longitudinal Magic-Formula force from slip.

use super::params::TyreParams;
use super::road::Road;

/// Where the tyre touches the road and how deeply, for one wheel centre.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contact {
    /// X of the nearest road point.
    pub xi: f64,
    /// Unit normal (world X, Z) and tangent at the contact point.
    pub normal: [f64; 2],
    pub tangent: [f64; 2],
    /// Signed distance from the road to the wheel centre along the normal.
    pub distance: f64,
}

/// The contact search failed: the road is too sharp for a single-point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactError {
    pub x_wheel: f64,
}

/// The iteration stops once a step is below this. Halley's iteration converges cubically,
/// so the error left after a step of 1e-5 m is of order 1e-16 m (as tight as the spec's
/// |dxi| < 1e-12); the distance is stationary in xi besides.
const NEWTON_TOL: f64 = 1e-5;
/// Bisection (the fallback) stops at this bracket width.
const BISECT_TOL: f64 = 1e-12;
const NEWTON_MAX_ITER: usize = 30;

/// Finds the road point nearest to the wheel centre (xw, zw): the root of
/// f(xi) = (xi - xw) + (r(xi) - zw) r'(xi), by Halley iteration from xi = xw, clamped to [xw - R0, xw + R0], falling back to
/// bisection where f' <= 0. The last, tiny step is applied by a Taylor update of the road.
/// On a 1-cos piece the iteration runs in the cosine's phase (`cosine_contact`).
pub fn find_contact(road: &Road, xw: f64, zw: f64, radius: f64) -> Result<Contact, ContactError> {
    if let Some(c) = road.cosine_piece(xw) {
        if let Some(contact) = cosine_contact(&c, xw, zw, radius) {
            return Ok(contact);
        }
    }
    general_contact(road, xw, zw, radius)
}

/// The search on any road: Halley from xi = xw over the road's own evaluation.
fn general_contact(road: &Road, xw: f64, zw: f64, radius: f64) -> Result<Contact, ContactError> {
    let (lo, hi) = (xw - radius, xw + radius);
    let f = |xi: f64| {
        let p = road.at(xi);
        (
            (xi - xw) + (p.r - zw) * p.dr,
            1.0 + p.dr * p.dr + (p.r - zw) * p.ddr,
        )
    };
    let mut xi = xw;
    // Level road under the wheel centre: the search would stop at xi = xw at once.
    let p0 = road.at(xw);
    if p0.dr == 0.0 && p0.ddr == 0.0 && p0.dddr == 0.0 {
        return Ok(Contact {
            xi: xw,
            normal: [0.0, 1.0],
            tangent: [1.0, 0.0],
            distance: zw - p0.r,
        });
    }
    let (mut p, mut x_prev) = (p0, xw);
    for k in 0..NEWTON_MAX_ITER {
        if k > 0 {
            p = road.at_near(xi, x_prev, &p);
            x_prev = xi;
        }
        let g = p.r - zw;
        let fx = (xi - xw) + g * p.dr;
        let dfx = 1.0 + p.dr * p.dr + g * p.ddr;
        if dfx <= 0.0 || !dfx.is_finite() {
            break;
        }
        // Halley's correction of the Newton step: cubic convergence from the same road
        // evaluation (the second derivative of f needs only the road's third).
        let newton = fx / dfx;
        let ddfx = 3.0 * p.dr * p.ddr + g * p.dddr;
        let denom = 1.0 - 0.5 * newton * ddfx / dfx;
        let step = if denom > 0.5 { newton / denom } else { newton };
        let next = (xi - step).clamp(lo, hi);
        let moved = next - xi;
        if moved.abs() < NEWTON_TOL {
            return Ok(contact_at(next, p.shifted(moved), xw, zw));
        }
        xi = next;
    }
    let xi = bisect(&f, lo, hi).ok_or(ContactError { x_wheel: xw })?;
    Ok(contact_at(xi, road.at(xi), xw, zw))
}

/// The contact search on one 1-cos piece, in the phase of the cosine: the same Halley
/// iteration from xi = xw, with the sine and cosine carried from one iterate to the next by
/// the angle-addition rule (one `sin_cos` per search) and one division per step. `None`
/// (the general search takes over) when an iterate leaves the piece or a step is too long
/// for the series.
#[inline]
fn cosine_contact(c: &super::road::CosinePiece, xw: f64, zw: f64, radius: f64) -> Option<Contact> {
    let (lo, hi) = (xw - radius, xw + radius);
    let (mut s, mut co) = (c.k * (xw - c.x0)).sin_cos();
    let mut xi = xw;
    for _ in 0..4 {
        let p = c.point(s, co);
        let g = p.r - zw;
        let fx = (xi - xw) + g * p.dr;
        let dfx = 1.0 + p.dr * p.dr + g * p.ddr;
        if !(dfx > 0.0) {
            return None;
        }
        // Halley's step fx dfx / (dfx^2 - fx ddfx / 2), Newton's where that denominator
        // falls below half of dfx^2 (as the general search).
        let ddfx = 3.0 * p.dr * p.ddr + g * p.dddr;
        let den = dfx * dfx - 0.5 * fx * ddfx;
        let step = if den > 0.5 * dfx * dfx {
            fx * dfx / den
        } else {
            fx / dfx
        };
        let next = (xi - step).clamp(lo, hi);
        let moved = next - xi;
        if !(next > c.x0 && next < c.upper) {
            return None;
        }
        if moved.abs() < NEWTON_TOL {
            return Some(contact_at(next, p.shifted(moved), xw, zw));
        }
        let d = c.k * moved;
        if !(d.abs() <= 0.1) {
            return None;
        }
        let (sd, cd) = super::trig::small_sin_cos(d);
        (s, co) = (s * cd + co * sd, co * cd - s * sd);
        xi = next;
    }
    None
}

/// Contact data at the road point xi (with its height and slope in `p`).
#[inline]
fn contact_at(xi: f64, p: super::road::RoadPoint, xw: f64, zw: f64) -> Contact {
    let inv = 1.0 / (1.0 + p.dr * p.dr).sqrt();
    let normal = [-p.dr * inv, inv];
    let tangent = [inv, p.dr * inv];
    let distance = (xw - xi) * normal[0] + (zw - p.r) * normal[1];
    Contact {
        xi,
        normal,
        tangent,
        distance,
    }
}

fn bisect(f: &impl Fn(f64) -> (f64, f64), mut lo: f64, mut hi: f64) -> Option<f64> {
    let (mut flo, fhi) = (f(lo).0, f(hi).0);
    if flo * fhi > 0.0 {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid).0;
        if (fm < 0.0) == (flo < 0.0) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
        if hi - lo < BISECT_TOL {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Tyre forces of one axle at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreForces {
    pub contact: Contact,
    /// Radial deflection R0 - d (negative when airborne).
    pub deflection: f64,
    pub normal_force: f64,
    pub long_force: f64,
    /// Loaded radius R0 - delta, the lever arm of the longitudinal force.
    pub loaded_radius: f64,
    pub slip: f64,
    /// Rate of deflection and speed of the wheel centre along the road tangent (computed
    /// also when airborne: the switching functions of Model Exchange use them).
    pub deflection_rate: f64,
    pub tangential_speed: f64,
}

/// Normal and longitudinal forces of a tyre whose centre is at `w` moving with `w_dot`,
/// spinning at `spin_rate`.
pub fn tyre_forces(
    p: &TyreParams,
    contact: Contact,
    w_dot: [f64; 2],
    spin_rate: f64,
) -> TyreForces {
    let n = contact.normal;
    let t = contact.tangent;
    let deflection = p.radius - contact.distance;
    let deflection_rate = -(n[0] * w_dot[0] + n[1] * w_dot[1]);
    let v_t = t[0] * w_dot[0] + t[1] * w_dot[1];
    let mut out = TyreForces {
        contact,
        deflection,
        loaded_radius: p.radius - deflection,
        deflection_rate,
        tangential_speed: v_t,
        ..Default::default()
    };
    if deflection <= 0.0 {
        return out;
    }
    let fn_ = (p.kt * deflection + p.ct * deflection_rate).max(0.0);
    let r_e = p.radius - deflection / 3.0;
    let slip = (r_e * spin_rate - v_t) / v_t.abs().max(p.v_eps);
    let bk = p.b * slip;
    let shaped = if p.e == 0.0 {
        bk
    } else {
        bk - p.e * (bk - bk.atan())
    };
    let fx = fn_ * p.mu * (p.c * shaped.atan()).sin();
    out.normal_force = fn_;
    out.long_force = fx;
    out.slip = slip;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The phase-based search on the 1-cos pieces finds the same contact as the general
    /// search, over the bump and the waves, with the wheel touching, pressed in and airborne.
    #[test]
    fn cosine_search_matches_the_general_search() {
        let roads = super::super::road::test_roads();
        let mut used = 0;
        for road in &roads {
            for k in 0..2000 {
                let xw = 1.5 + k as f64 * 0.002;
                let r = road.at(xw).r;
                for dz in [0.30, 0.34, 0.36, 0.45] {
                    let zw = r + dz;
                    let fast = find_contact(road, xw, zw, 0.36).unwrap();
                    let slow = general_contact(road, xw, zw, 0.36).unwrap();
                    if let Some(c) = road.cosine_piece(xw) {
                        used += usize::from(cosine_contact(&c, xw, zw, 0.36).is_some());
                    }
                    assert!((fast.xi - slow.xi).abs() < 1e-11, "{road:?} {xw} {zw}");
                    assert!((fast.distance - slow.distance).abs() < 1e-14);
                    for i in 0..2 {
                        assert!((fast.normal[i] - slow.normal[i]).abs() < 1e-14);
                        assert!((fast.tangent[i] - slow.tangent[i]).abs() < 1e-14);
                    }
                }
            }
        }
        assert!(used > 9_000, "{used} searches took the phase path");
    }

    /// The same over random 1-cos roads (heights 0.01 to 0.3 m, lengths 0.5 to 6 m) whose
    /// curvature stays below the tyre's, and random wheel positions over the piece and its
    /// ends: the phase path, or its fallback, finds the general search's contact.
    #[test]
    fn cosine_search_matches_the_general_search_on_random_roads() {
        let mut rnd = crate::model::uniform(11);
        let radius = 0.36;
        let mut compared = 0;
        while compared < 20_000 {
            let (height, length) = (0.01 + 0.29 * rnd(), 0.5 + 5.5 * rnd());
            let k = std::f64::consts::TAU / length;
            if 0.5 * height * k * k >= 0.9 / radius {
                continue;
            }
            let road = if rnd() < 0.5 {
                Road::Bump {
                    x0: 1.0,
                    height,
                    length,
                }
            } else {
                Road::Waves {
                    x0: 1.0,
                    height,
                    length,
                }
            };
            let xw = 1.0 + (rnd() * 1.4 - 0.2) * length;
            let zw = road.at(xw).r + radius * (0.7 + 0.6 * rnd());
            let (fast, slow) = (
                find_contact(&road, xw, zw, radius),
                general_contact(&road, xw, zw, radius),
            );
            let (fast, slow) = (fast.unwrap(), slow.unwrap());
            assert!((fast.xi - slow.xi).abs() < 1e-10, "{road:?} {xw} {zw}");
            assert!(
                (fast.distance - slow.distance).abs() < 1e-13,
                "{road:?} {xw} {zw}"
            );
            compared += 1;
        }
    }

    #[test]
    fn flat_road_contact_is_below_the_wheel() {
        let c = find_contact(&Road::Flat, 3.7, 0.34, 0.36).unwrap();
        assert_eq!(c.xi, 3.7);
        assert!((c.distance - 0.34).abs() < 1e-15);
        assert_eq!(c.normal, [0.0, 1.0]);
    }

    #[test]
    fn circular_arc_distance_is_radial() {
        let (cx, cz, rc) = (5.0, -3.0, 3.2);
        let road = Road::Arc { cx, cz, radius: rc };
        for (xw, zw) in [(5.0, 0.5), (4.3, 0.4), (5.9, 0.3), (6.4, -0.2)] {
            let c = find_contact(&road, xw, zw, 0.36).unwrap();
            let expect = ((xw - cx).powi(2) + (zw - cz).powi(2)).sqrt() - rc;
            assert!(
                (c.distance - expect).abs() < 1e-10,
                "{xw},{zw}: {} vs {expect}",
                c.distance
            );
            // The normal points from the arc centre to the wheel.
            let d = ((xw - cx).powi(2) + (zw - cz).powi(2)).sqrt();
            assert!((c.normal[0] - (xw - cx) / d).abs() < 1e-9);
        }
    }

    #[test]
    fn force_is_one_sided() {
        let p = TyreParams {
            radius: 0.36,
            kt: 480e3,
            ct: 1000.0,
            mu: 0.9,
            b: 10.0,
            c: 1.65,
            e: 0.0,
            v_eps: 1.0,
        };
        let c = find_contact(&Road::Flat, 0.0, 0.35, 0.36).unwrap();
        // Moving up fast: damping would pull, so the force is clipped to zero.
        let f = tyre_forces(&p, c, [25.0, 10.0], 25.0 / 0.3567);
        assert_eq!(f.normal_force, 0.0);
        let f = tyre_forces(&p, c, [25.0, 0.0], 25.0 / (0.36 - 0.01 / 3.0));
        assert!((f.normal_force - 4800.0).abs() < 1e-9);
        assert!(f.long_force.abs() < 1e-9);
        let air = find_contact(&Road::Flat, 0.0, 0.5, 0.36).unwrap();
        assert_eq!(tyre_forces(&p, air, [25.0, 0.0], 0.0).normal_force, 0.0);
    }
}
