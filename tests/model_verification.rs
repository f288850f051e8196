//! Verification of the vehicle model against the specification's physics checks (section
//! 19): static equilibrium, energy conservation without dissipation, free flight, the mass
//! matrix and velocity terms against a finite-difference Lagrangian, and the set0 regression
//! figures of the independent prototype for the hopa and the wavy road.

use orca_rally_car::model::equilibrium::{closed_form, static_equilibrium};
use orca_rally_car::model::params::{Params, ROAD_FLAT, ROAD_HOPA};
use orca_rally_car::model::simulation::Simulation;
use orca_rally_car::model::vehicle::{ix, State, Vehicle};
use orca_rally_car::solver::dopri5::{Dopri5, Tolerances};

/// The prototype's parameters (the first calibration, docs/MODEL.md §14), set explicitly so
/// that its figures hold whatever the FMU's start values are.
fn hopa() -> Params {
    Params::first_calibration()
}

fn wavy() -> Params {
    Params::first_calibration().on_paper_waves()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

#[test]
fn static_equilibrium_residual() {
    let mut p = hopa();
    p.road.profile = ROAD_FLAT;
    let veh = Vehicle::new(&p).unwrap();
    let y0 = closed_form(&veh);
    let r0 = veh.evaluate(0.0, &y0).unwrap().qdd;
    assert!(max_abs(&r0) < 1e-2, "closed form residual {r0:?}");
    let y = static_equilibrium(&veh).unwrap();
    let ev = veh.evaluate(0.0, &y).unwrap();
    assert!(max_abs(&ev.qdd) < 1e-8, "Newton residual {:?}", ev.qdd);
    assert!(
        y[ix::S_F].abs() < 1e-4 && y[ix::S_R].abs() < 1e-4,
        "equilibrium stays at the design position"
    );
    // Static tyre deflections N/Kt = 17.2 mm and 14.7 mm.
    assert!((ev.tyre[0].deflection - 0.0172).abs() < 2e-4);
    assert!((ev.tyre[1].deflection - 0.0147).abs() < 2e-4);
    assert!((ev.seat_az).abs() < 1e-8);
}

fn conservative(mut p: Params) -> Params {
    p.damper.k_h = 0.0;
    p.tyre.ct = 0.0;
    p.tyre.mu = 0.0;
    p.stop.bump_c = 0.0;
    p.stop.metal_c = 0.0;
    p.stop.rebound_c = 0.0;
    p.solver.rtol = 1e-9;
    p.solver.atol_position = 1e-9;
    p.solver.atol_velocity = 1e-9;
    p.solver.atol_force = 1e-9;
    p
}

#[test]
fn energy_is_conserved_without_dissipation() {
    let p = conservative(hopa());
    let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
    let e0 = sim.vehicle.energy(&sim.y).unwrap();
    let mut worst: f64 = 0.0;
    let mut min_fz = f64::INFINITY;
    for k in 1..=160 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        let e = sim.vehicle.energy(&sim.y).unwrap();
        worst = worst.max(((e - e0) / e0).abs());
        min_fz = min_fz.min(sim.outputs.tyre_fz[0]);
    }
    assert_eq!(min_fz, 0.0, "the run must include flight phases");
    assert!(worst < 1e-7, "relative energy drift {worst:e}");
    // With set0 dissipation the energy only decreases.
    let mut sim = Simulation::start(&hopa(), [0.0; 2], 0.0, Some(1.6)).unwrap();
    let mut e_prev = sim.vehicle.energy(&sim.y).unwrap();
    for k in 1..=32 {
        sim.advance_to(k as f64 * 0.05).unwrap();
        let e = sim.vehicle.energy(&sim.y).unwrap();
        assert!(e <= e_prev + 1e-6 * e_prev, "energy rose at {} s", sim.t);
        e_prev = e;
    }
}

/// System centre of mass and angular momentum about it.
fn cg_and_momentum(veh: &Vehicle, y: &State) -> ([f64; 2], [f64; 2], f64) {
    let m_b = veh.p.vehicle.mass_body;
    let wc = veh.wheel_centres(y);
    let jac = veh.jacobians(y);
    let qd = &y[7..14];
    let vel = |j: &[[f64; 7]; 2]| {
        [
            (0..7).map(|k| j[0][k] * qd[k]).sum::<f64>(),
            (0..7).map(|k| j[1][k] * qd[k]).sum::<f64>(),
        ]
    };
    let w_dot = [vel(&jac[0]), vel(&jac[1])];
    let m = [m_b, veh.mass_axle[0], veh.mass_axle[1]];
    let pos = [[y[ix::X], y[ix::Z]], wc[0], wc[1]];
    let v = [[qd[ix::X], qd[ix::Z]], w_dot[0], w_dot[1]];
    let mt: f64 = m.iter().sum();
    let cg = [
        (0..3).map(|k| m[k] * pos[k][0]).sum::<f64>() / mt,
        (0..3).map(|k| m[k] * pos[k][1]).sum::<f64>() / mt,
    ];
    let vcg = [
        (0..3).map(|k| m[k] * v[k][0]).sum::<f64>() / mt,
        (0..3).map(|k| m[k] * v[k][1]).sum::<f64>() / mt,
    ];
    let mut l = veh.p.vehicle.pitch_inertia * qd[ix::PHI]
        + veh.wheel_inertia[0] * qd[ix::TH_F]
        + veh.wheel_inertia[1] * qd[ix::TH_R];
    for k in 0..3 {
        let (rx, rz) = (pos[k][0] - cg[0], pos[k][1] - cg[1]);
        let (vx, vz) = (v[k][0] - vcg[0], v[k][1] - vcg[1]);
        l += m[k] * (rz * vx - rx * vz);
    }
    (cg, vcg, l)
}

#[test]
fn free_flight_follows_a_parabola() {
    let mut p = hopa();
    p.road.profile = ROAD_FLAT;
    p.solver.rtol = 1e-10;
    p.solver.atol_position = 1e-10;
    p.solver.atol_velocity = 1e-10;
    let veh = Vehicle::new(&p).unwrap();
    let mut y = static_equilibrium(&veh).unwrap();
    y[ix::Z] += 1.0;
    y[ix::VEL + ix::PHI] = 0.3;
    y[ix::VEL + ix::S_F] = -0.4;
    let tol = Tolerances {
        rtol: 1e-10,
        atol: [1e-10; 16],
        h_max: 0.01,
        h_min: 1e-14,
    };
    let mut s = Dopri5::new(&veh, 0.0, y, tol).unwrap();
    let (cg0, vcg0, l0) = cg_and_momentum(&veh, &y);
    let spin0 = [y[ix::VEL + ix::TH_F], y[ix::VEL + ix::TH_R]];
    let g = p.vehicle.gravity;
    while s.t < 0.35 {
        s.step(&veh, 0.35).unwrap();
        let (cg, _, l) = cg_and_momentum(&veh, &s.y);
        let t = s.t;
        assert!((cg[0] - (cg0[0] + vcg0[0] * t)).abs() < 1e-7, "x at {t}");
        assert!(
            (cg[1] - (cg0[1] + vcg0[1] * t - 0.5 * g * t * t)).abs() < 1e-7,
            "z at {t}"
        );
        assert!(
            (l - l0).abs() < 1e-7 * l0.abs().max(1.0),
            "angular momentum at {t}: {l} vs {l0}"
        );
        assert_eq!(veh.evaluate(t, &s.y).unwrap().tyre[0].normal_force, 0.0);
        assert!(
            (s.y[ix::VEL + ix::TH_F] - spin0[0]).abs() < 1e-12
                && (s.y[ix::VEL + ix::TH_R] - spin0[1]).abs() < 1e-12,
            "free wheels spin at constant speed"
        );
    }
    // The strokes move under spring and damper only and stay inside their travel.
    assert!(s.y[ix::S_F].abs() < 0.17 && s.y[ix::S_R].abs() < 0.17);
}

/// Kinetic energy from wheel-centre velocities computed by finite differences of positions
/// (independent of the model's Jacobians).
fn kinetic_fd(veh: &Vehicle, y: &State) -> f64 {
    let e = 1e-6;
    let mut yp = *y;
    let mut ym = *y;
    for k in 0..7 {
        yp[k] += e * y[7 + k];
        ym[k] -= e * y[7 + k];
    }
    let (wp, wm) = (veh.wheel_centres(&yp), veh.wheel_centres(&ym));
    let v = &y[7..14];
    let mut t = 0.5 * veh.p.vehicle.mass_body * (v[ix::X].powi(2) + v[ix::Z].powi(2))
        + 0.5 * veh.p.vehicle.pitch_inertia * v[ix::PHI].powi(2);
    for i in 0..2 {
        let wd = [
            (wp[i][0] - wm[i][0]) / (2.0 * e),
            (wp[i][1] - wm[i][1]) / (2.0 * e),
        ];
        t += 0.5 * veh.mass_axle[i] * (wd[0] * wd[0] + wd[1] * wd[1])
            + 0.5 * veh.wheel_inertia[i] * v[ix::TH_F + i].powi(2);
    }
    t
}

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
}

fn random_airborne_state(veh: &Vehicle, seed: &mut u64) -> State {
    let mut y = [0.0; 16];
    y[ix::X] = 3.0 * lcg(seed);
    y[ix::Z] = 3.0 + lcg(seed);
    y[ix::PHI] = 0.6 * lcg(seed);
    y[ix::S_F] = 0.2 * lcg(seed);
    y[ix::S_R] = 0.2 * lcg(seed);
    for k in 7..14 {
        y[k] = 6.0 * lcg(seed);
    }
    y[ix::FD_F] = 3000.0 * lcg(seed);
    let _ = veh;
    y
}

#[test]
fn mass_matrix_and_velocity_terms_match_a_finite_difference_lagrangian() {
    let mut p = hopa();
    p.road.profile = ROAD_FLAT;
    let veh = Vehicle::new(&p).unwrap();
    let mut seed = 7u64;
    for _ in 0..20 {
        let y = random_airborne_state(&veh, &mut seed);
        let m = veh.mass_matrix(&y);
        // Symmetric, positive definite (Cholesky succeeds on the full 7x7).
        let mut a = nalgebra::SMatrix::<f64, 7, 7>::zeros();
        for r in 0..7 {
            for c in 0..7 {
                assert!((m[r][c] - m[c][r]).abs() < 1e-12);
                a[(r, c)] = m[r][c];
            }
        }
        assert!(a.cholesky().is_some());
        // M_rc = d2T/dqd_r dqd_c, by central differences of the FD kinetic energy.
        let e = 1e-2;
        for r in 0..7 {
            for c in 0..7 {
                let t = |dr: f64, dc: f64| {
                    let mut z = y;
                    z[7 + r] += dr;
                    z[7 + c] += dc;
                    kinetic_fd(&veh, &z)
                };
                let fd = (t(e, e) - t(e, -e) - t(-e, e) + t(-e, -e)) / (4.0 * e * e);
                assert!(
                    (fd - m[r][c]).abs() < 1e-4 * (1.0 + m[r][c].abs()),
                    "M[{r}][{c}] = {} vs FD {fd}",
                    m[r][c]
                );
            }
        }
        // Velocity terms: h_i = (dM_ij/dq_k) qd_k qd_j - 1/2 qd^T (dM/dq_i) qd; then
        // M qdd = Q - h with Q from gravity and the coilover forces (airborne, no torques).
        let qd = &y[7..14];
        let dm = |k: usize| {
            let ed = 1e-6;
            let mut yp = y;
            let mut ym = y;
            yp[k] += ed;
            ym[k] -= ed;
            let (mp, mm) = (veh.mass_matrix(&yp), veh.mass_matrix(&ym));
            let mut d = [[0.0; 7]; 7];
            for r in 0..7 {
                for c in 0..7 {
                    d[r][c] = (mp[r][c] - mm[r][c]) / (2.0 * ed);
                }
            }
            d
        };
        let dms: Vec<[[f64; 7]; 7]> = (0..7).map(dm).collect();
        let ev = veh.evaluate(0.0, &y).unwrap();
        let g = p.vehicle.gravity;
        let potential = |z: &State| {
            let wc = veh.wheel_centres(z);
            g * (p.vehicle.mass_body * z[ix::Z]
                + veh.mass_axle[0] * wc[0][1]
                + veh.mass_axle[1] * wc[1][1])
        };
        let mut rhs = nalgebra::SVector::<f64, 7>::zeros();
        for i in 0..7 {
            let mut h = 0.0;
            for j in 0..7 {
                for k in 0..7 {
                    h += dms[k][i][j] * qd[k] * qd[j] - 0.5 * qd[j] * dms[i][j][k] * qd[k];
                }
            }
            let ed = 1e-6;
            let mut yp = y;
            let mut ym = y;
            yp[i] += ed;
            ym[i] -= ed;
            let q_grav = -(potential(&yp) - potential(&ym)) / (2.0 * ed);
            let q_coil = match i {
                ix::S_F => ev.coil_force[0],
                ix::S_R => ev.coil_force[1],
                _ => 0.0,
            };
            rhs[i] = q_grav + q_coil - h;
        }
        let qdd = a.lu().solve(&rhs).unwrap();
        for i in 0..7 {
            assert!(
                (qdd[i] - ev.qdd[i]).abs() < 1e-4 * (1.0 + qdd[i].abs()),
                "qdd[{i}] model {} vs Lagrangian {}",
                ev.qdd[i],
                qdd[i]
            );
        }
    }
}

/// Time series of the regression quantities on a 1 ms grid.
struct Run {
    t: Vec<f64>,
    pitch: Vec<f64>,
    az: Vec<f64>,
    s_r: Vec<f64>,
    sd_r: Vec<f64>,
    fz_f: Vec<f64>,
    fz_r: Vec<f64>,
    sim: Simulation,
}

fn run(p: &Params) -> Run {
    let mut sim = Simulation::start(p, [0.0; 2], 0.0, Some(1.6)).unwrap();
    let mut r = Run {
        t: vec![],
        pitch: vec![],
        az: vec![],
        s_r: vec![],
        sd_r: vec![],
        fz_f: vec![],
        fz_r: vec![],
        sim: sim.clone(),
    };
    for k in 1..=1600 {
        let t = k as f64 * 1e-3;
        sim.advance_to(t).unwrap();
        let o = &sim.outputs;
        r.t.push(t);
        r.pitch.push(o.body_pitch.to_degrees());
        r.az.push(o.seat_az / 9.81);
        r.s_r.push(o.stroke[1]);
        r.sd_r.push(o.stroke_rate[1]);
        r.fz_f.push(o.tyre_fz[0]);
        r.fz_r.push(o.tyre_fz[1]);
    }
    r.sim = sim;
    r
}

fn peak(t: &[f64], v: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    t.iter()
        .zip(v)
        .filter(|(t, _)| **t >= lo && **t < hi)
        .fold(
            (0.0, 0.0),
            |m, (t, v)| if v.abs() > m.0 { (v.abs(), *t) } else { m },
        )
}

fn near(value: f64, expect: f64, rel: f64, what: &str) {
    assert!(
        (value - expect).abs() <= rel * expect.abs(),
        "{what}: {value} vs prototype {expect} (tolerance {:.1} %)",
        rel * 100.0
    );
}

#[test]
fn set0_hopa_reproduces_the_prototype() {
    let r = run(&hopa());
    let (pitch, t_pitch) = peak(&r.t, &r.pitch, 0.0, 1.6);
    near(pitch, 11.90, 0.01, "peak pitch [deg]");
    assert!((t_pitch - 0.527).abs() < 0.005, "pitch peak at {t_pitch}");
    let (az1, t1) = peak(&r.t, &r.az, 0.0, 0.5);
    let (az2, t2) = peak(&r.t, &r.az, 0.5, 1.6);
    near(az1, 3.91, 0.01, "first a_z peak [g]");
    near(az2, 3.63, 0.01, "second a_z peak [g]");
    assert!(
        (t1 - 0.220).abs() < 0.003 && (t2 - 0.784).abs() < 0.003,
        "a_z peaks at {t1}, {t2}"
    );
    near(
        r.s_r.iter().cloned().fold(0.0, f64::min),
        -0.143,
        0.01,
        "rear stroke min [m]",
    );
    near(
        r.sd_r.iter().cloned().fold(0.0, f64::min),
        -2.99,
        0.01,
        "rear stroke velocity min [m/s]",
    );
    let off =
        r.t.iter()
            .zip(&r.fz_f)
            .find(|(_, f)| **f == 0.0)
            .map(|(t, _)| *t)
            .unwrap();
    let on =
        r.t.iter()
            .zip(&r.fz_f)
            .find(|(t, f)| **t > off && **f > 0.0)
            .map(|(t, _)| *t)
            .unwrap();
    assert!(
        (off - 0.123).abs() <= 0.002 && (on - 0.450).abs() <= 0.002,
        "front airborne {off} to {on}"
    );
    // The paper's objective figures from inside the FMU (1 kHz grid).
    let o = &r.sim.outputs;
    near(
        o.objective_peak_pitch,
        0.2076,
        0.01,
        "objective.peak_pitch [rad]",
    );
    near(o.objective_peak_az, 38.4, 0.01, "objective.peak_az [m/s2]");
    assert_eq!(o.objective_samples, 1601);
    // Cost: within 20 % of the prototype's 2504 right-hand-side evaluations.
    let n = r.sim.solver.rhs_evals as f64;
    assert!((n - 2504.0).abs() < 0.2 * 2504.0, "rhs evaluations {n}");
}

#[test]
fn set0_wavy_reproduces_the_prototype() {
    let r = run(&wavy());
    let o = &r.sim.outputs;
    near(o.objective_std_az / 9.81, 0.820, 0.01, "std a_z [g]");
    near(o.objective_std_fz[0], 10140.0, 0.01, "std F_z front [N]");
    near(o.objective_std_fz[1], 7060.0, 0.01, "std F_z rear [N]");
    near(o.objective_max_std_fz, 10140.0, 0.01, "max std F_z [N]");
    let n = r.sim.solver.rhs_evals as f64;
    assert!((n - 4934.0).abs() < 0.2 * 4934.0, "rhs evaluations {n}");
    // Fig. 9 snapshot: at 0.40 s the front is heavily loaded and the rear fully unloaded.
    let k = 399;
    assert!(r.fz_f[k] > 20e3, "front load at 0.40 s: {}", r.fz_f[k]);
    assert_eq!(r.t[k], 0.4);
    assert_eq!(r.fz_r[k], 0.0, "rear load at 0.40 s: {}", r.fz_r[k]);
}

#[test]
fn objectives_do_not_depend_on_the_communication_step() {
    for p in [hopa(), wavy()] {
        let mut reference = None;
        for h in [1e-3f64, 1e-2, 0.1, 1.6] {
            let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
            let n = (1.6 / h).round() as u64;
            for k in 1..=n {
                sim.advance_to(if k == n { 1.6 } else { k as f64 * h })
                    .unwrap();
            }
            let o = sim.outputs;
            let v = [
                o.objective_peak_pitch,
                o.objective_peak_az,
                o.objective_std_az,
                o.objective_std_fz[0],
                o.objective_std_fz[1],
            ];
            match &reference {
                None => reference = Some(v),
                Some(r) => {
                    for (a, b) in v.iter().zip(r) {
                        assert!((a - b).abs() <= 1e-3 * b.abs(), "step {h}: {a} vs {b}");
                    }
                }
            }
        }
    }
}

#[test]
fn meaningless_parameters_are_refused_with_names() {
    let mut p = hopa();
    p.vehicle.l1 = 3.0;
    let e = Simulation::start(&p, [0.0; 2], 0.0, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("vehicle.l1"), "{e}");
    let mut p = hopa();
    p.road.height = 0.5;
    p.road.length = 1.0;
    let e = Simulation::start(&p, [0.0; 2], 0.0, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("road.height") && e.contains("contact search"),
        "{e}"
    );
    let mut p = hopa();
    p.stop.bump_s = -0.2;
    let e = Simulation::start(&p, [0.0; 2], 0.0, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stop.bump.s"), "{e}");
    let mut p = hopa();
    p.road.profile = ROAD_HOPA;
    p.driver.acc.t1 = -1.0;
    assert!(Simulation::start(&p, [0.0; 2], 0.0, None).is_err());
}

#[test]
fn driver_torque_changes_the_landing_as_the_prototype() {
    // Spec 17.4: +2000 N m lowers the peak pitch to about 9.8 deg, -2000 raises it to 13.6.
    for (torque, expect) in [(2000.0, 9.80), (-2000.0, 13.57)] {
        let mut sim =
            Simulation::start(&hopa(), [0.5 * torque, 0.5 * torque], 0.0, Some(1.6)).unwrap();
        sim.advance_to(1.6).unwrap();
        let pitch = sim.outputs.objective_peak_pitch.to_degrees();
        assert!(
            (pitch - expect).abs() < 0.03 * expect,
            "torque {torque}: pitch {pitch} vs {expect}"
        );
    }
}

/// The paper's other jump criteria (FMU outputs `objective.max_compression_*`,
/// `objective.max_coil_force_*`, `objective.peak_ax`, `objective.speed_loss`,
/// `objective.settling_time`, `objective.jump_length`, `objective.jump_height`), recomputed
/// here from the 1 kHz outputs by their documented definitions, and checked against the
/// prototype's set0 figures (spec section 17: rear stroke -0.143 m, front airborne 0.123 to
/// 0.450 s).
#[test]
fn jump_criteria_follow_their_definitions() {
    let p = hopa();
    let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
    let mut rows = vec![sim.outputs];
    for k in 1..=1600 {
        sim.advance_to(k as f64 * 1e-3).unwrap();
        rows.push(sim.outputs);
    }
    let o = sim.outputs;
    let t = |k: usize| k as f64 * 1e-3;
    let max = |f: &dyn Fn(&orca_rally_car::model::simulation::Outputs) -> f64| {
        rows.iter().map(f).fold(0.0f64, f64::max)
    };
    for i in 0..2 {
        assert_eq!(o.objective_max_compression[i], max(&|r| -r.stroke[i]));
        let coil = |r: &orca_rally_car::model::simulation::Outputs| {
            (r.spring_force[i] + r.gas_force[i] + r.bumpstop_force[i] - r.damper_force[i]).abs()
        };
        let expect = max(&coil);
        assert!(
            (o.objective_max_coil_force[i] - expect).abs() <= 1e-9 * expect,
            "axle {i}"
        );
    }
    assert_eq!(o.objective_peak_ax, max(&|r| r.seat_ax.abs()));
    let vmin = rows.iter().map(|r| r.body_vx).fold(f64::INFINITY, f64::min);
    assert_eq!(o.objective_speed_loss, rows[0].body_vx - vmin);
    // The flight: both tyres unloaded; the longest such phase.
    let air: Vec<bool> = rows.iter().map(|r| r.tyre_fz == [0.0, 0.0]).collect();
    let mut flights = Vec::new();
    let mut k = 0;
    while k < air.len() {
        if air[k] {
            let start = k;
            while k < air.len() && air[k] {
                k += 1;
            }
            flights.push((start, k.min(air.len() - 1)));
        }
        k += 1;
    }
    let (a, b) = *flights
        .iter()
        .max_by_key(|(a, b)| b - a)
        .expect("set0 jumps at hopa");
    assert!(
        (t(a) - 0.232).abs() < 0.003 && (t(b) - 0.450).abs() < 0.003,
        "flight {a}..{b}"
    );
    assert!((o.objective_jump_length - (rows[b].body_x - rows[a].body_x)).abs() < 1e-12);
    let zmax = rows[a..b]
        .iter()
        .map(|r| r.body_z)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((o.objective_jump_height - (zmax - rows[0].body_z)).abs() < 1e-12);
    let landing = flights.last().unwrap().1;
    let last_unsettled = (0..rows.len())
        .rev()
        .find(|&k| rows[k].body_pitch_rate.abs() > 0.1)
        .unwrap();
    assert!((o.objective_settling_time - (t(last_unsettled) - t(landing))).abs() < 1e-12);
    // Against the prototype's figures: rear stroke minimum -0.143 m; a flight of about
    // 0.22 s at about 25 m/s covers about 5.4 m; the body settles within the run.
    near(
        o.objective_max_compression[1],
        0.143,
        0.01,
        "rear compression [m]",
    );
    assert!(
        (o.objective_jump_length - 25.0 * 0.218).abs() < 0.2,
        "{}",
        o.objective_jump_length
    );
    assert!(o.objective_jump_height > 0.1 && o.objective_jump_height < 0.4);
    assert!(o.objective_settling_time > 0.1 && o.objective_settling_time < 1.15);
    assert!(o.objective_speed_loss > 0.1 && o.objective_speed_loss < 1.0);
}
