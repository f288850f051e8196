//! An experiment behind the model-speed figures of docs/benchmarks.md: the RHS count against the accuracy
//! reached, for DOPRI5 (the FMU's integrator), Verner's 6(5) pair and the additive
//! Runge–Kutta pair ARK5(4)8L[2]SA of Kennedy and Carpenter with the two damper-force
//! relaxations implicit (scalar Newton solves), on the jump and the waves, of the first
//! calibration and the calibrated set0. Error: the largest tolerance-scaled RMS deviation
//! (scale atol + 1e-6 |y|, the FMU's default) from a DOPRI5 reference at rtol 1e-11, at
//! 0.1 s checkpoints. Run: `cargo bench -p orca-rally-car --bench integrator_study`.

use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::{tolerances, Simulation};
use orca_rally_car::model::vehicle::{ix, State, Vehicle, N_STATES};
use orca_rally_car::solver::dopri5::{Dopri5, OdeSystem, Tolerances};

const CHECK: f64 = 0.1;
const T_END: f64 = 1.6;

fn r(n: f64, d: f64) -> f64 {
    n / d
}

/// An embedded pair of 8 stages: explicit table, implicit table (an additive pair), weights,
/// embedded weights, nodes and the embedded order.
struct Pair {
    ae: [[f64; 8]; 8],
    ai: Option<[[f64; 8]; 8]>,
    b: [f64; 8],
    d: [f64; 8],
    c: [f64; 8],
    p_embedded: f64,
}

/// ARK5(4)8L[2]SA: explicit and implicit tables, shared b, embedded d, c (Kennedy and
/// Carpenter 2003, as tabulated in SUNDIALS' ARKODE).
fn ark548() -> Pair {
    let mut ae = [[0.0; 8]; 8];
    ae[1][0] = r(41.0, 100.0);
    ae[2][0] = r(367902744464.0, 2072280473677.0);
    ae[2][1] = r(677623207551.0, 8224143866563.0);
    ae[3][0] = r(1268023523408.0, 10340822734521.0);
    ae[3][2] = r(1029933939417.0, 13636558850479.0);
    ae[4][0] = r(14463281900351.0, 6315353703477.0);
    ae[4][2] = r(66114435211212.0, 5879490589093.0);
    ae[4][3] = r(-54053170152839.0, 4284798021562.0);
    ae[5][0] = r(14090043504691.0, 34967701212078.0);
    ae[5][2] = r(15191511035443.0, 11219624916014.0);
    ae[5][3] = r(-18461159152457.0, 12425892160975.0);
    ae[5][4] = r(-281667163811.0, 9011619295870.0);
    ae[6][0] = r(19230459214898.0, 13134317526959.0);
    ae[6][2] = r(21275331358303.0, 2942455364971.0);
    ae[6][3] = r(-38145345988419.0, 4862620318723.0);
    ae[6][4] = r(-1.0, 8.0);
    ae[6][5] = r(-1.0, 8.0);
    ae[7][0] = r(-19977161125411.0, 11928030595625.0);
    ae[7][2] = r(-40795976796054.0, 6384907823539.0);
    ae[7][3] = r(177454434618887.0, 12078138498510.0);
    ae[7][4] = r(782672205425.0, 8267701900261.0);
    ae[7][5] = r(-69563011059811.0, 9646580694205.0);
    ae[7][6] = r(7356628210526.0, 4942186776405.0);
    let g = r(41.0, 200.0);
    let mut ai = [[0.0; 8]; 8];
    ai[1][0] = g;
    ai[2][0] = r(41.0, 400.0);
    ai[2][1] = r(-567603406766.0, 11931857230679.0);
    ai[3][0] = r(683785636431.0, 9252920307686.0);
    ai[3][2] = r(-110385047103.0, 1367015193373.0);
    ai[4][0] = r(3016520224154.0, 10081342136671.0);
    ai[4][2] = r(30586259806659.0, 12414158314087.0);
    ai[4][3] = r(-22760509404356.0, 11113319521817.0);
    ai[5][0] = r(218866479029.0, 1489978393911.0);
    ai[5][2] = r(638256894668.0, 5436446318841.0);
    ai[5][3] = r(-1179710474555.0, 5321154724896.0);
    ai[5][4] = r(-60928119172.0, 8023461067671.0);
    ai[6][0] = r(1020004230633.0, 5715676835656.0);
    ai[6][2] = r(25762820946817.0, 25263940353407.0);
    ai[6][3] = r(-2161375909145.0, 9755907335909.0);
    ai[6][4] = r(-211217309593.0, 5846859502534.0);
    ai[6][5] = r(-4269925059573.0, 7827059040749.0);
    ai[7][0] = r(-872700587467.0, 9133579230613.0);
    ai[7][3] = r(22348218063261.0, 9555858737531.0);
    ai[7][4] = r(-1143369518992.0, 8141816002931.0);
    ai[7][5] = r(-39379526789629.0, 19018526304540.0);
    ai[7][6] = r(32727382324388.0, 42900044865799.0);
    for (i, row) in ai.iter_mut().enumerate().skip(1) {
        row[i] = g;
    }
    let b = ai[7];
    let d = [
        r(-975461918565.0, 9796059967033.0),
        0.0,
        0.0,
        r(78070527104295.0, 32432590147079.0),
        r(-548382580838.0, 3424219808633.0),
        r(-33438840321285.0, 15594753105479.0),
        r(3629800801594.0, 4656183773603.0),
        r(4035322873751.0, 18575991585200.0),
    ];
    let c = [
        0.0,
        r(41.0, 100.0),
        r(2935347310677.0, 11292855782101.0),
        r(1426016391358.0, 7196633302097.0),
        0.92,
        0.24,
        0.6,
        1.0,
    ];
    Pair {
        ae,
        ai: Some(ai),
        b,
        d,
        c,
        p_embedded: 4.0,
    }
}

/// Verner's 6(5) pair, 8 stages (as tabulated in ARKODE).
fn verner65() -> Pair {
    let mut a = [[0.0; 8]; 8];
    a[1][0] = r(1.0, 6.0);
    a[2][0] = r(4.0, 75.0);
    a[2][1] = r(16.0, 75.0);
    a[3][0] = r(5.0, 6.0);
    a[3][1] = r(-8.0, 3.0);
    a[3][2] = r(5.0, 2.0);
    a[4][0] = r(-165.0, 64.0);
    a[4][1] = r(55.0, 6.0);
    a[4][2] = r(-425.0, 64.0);
    a[4][3] = r(85.0, 96.0);
    a[5][0] = r(12.0, 5.0);
    a[5][1] = -8.0;
    a[5][2] = r(4015.0, 612.0);
    a[5][3] = r(-11.0, 36.0);
    a[5][4] = r(88.0, 255.0);
    a[6][0] = r(-8263.0, 15000.0);
    a[6][1] = r(124.0, 75.0);
    a[6][2] = r(-643.0, 680.0);
    a[6][3] = r(-81.0, 250.0);
    a[6][4] = r(2484.0, 10625.0);
    a[7][0] = r(3501.0, 1720.0);
    a[7][1] = r(-300.0, 43.0);
    a[7][2] = r(297275.0, 52632.0);
    a[7][3] = r(-319.0, 2322.0);
    a[7][4] = r(24068.0, 84065.0);
    a[7][6] = r(3850.0, 26703.0);
    let b = [
        r(3.0, 40.0),
        0.0,
        r(875.0, 2244.0),
        r(23.0, 72.0),
        r(264.0, 1955.0),
        0.0,
        r(125.0, 11592.0),
        r(43.0, 616.0),
    ];
    let d = [
        r(13.0, 160.0),
        0.0,
        r(2375.0, 5984.0),
        r(5.0, 16.0),
        r(12.0, 85.0),
        r(3.0, 44.0),
        0.0,
        0.0,
    ];
    let c = [
        0.0,
        r(1.0, 6.0),
        r(4.0, 15.0),
        r(2.0, 3.0),
        r(5.0, 6.0),
        1.0,
        r(1.0, 15.0),
        1.0,
    ];
    Pair {
        ae: a,
        ai: None,
        b,
        d,
        c,
        p_embedded: 5.0,
    }
}

fn norm(err: &State, y0: &State, y1: &State, tol: &Tolerances<N_STATES>) -> f64 {
    let mut s = 0.0;
    for i in 0..N_STATES {
        let sc = tol.atol[i] + y0[i].abs().max(y1[i].abs()) * tol.rtol;
        s += (err[i] / sc) * (err[i] / sc);
    }
    (s / N_STATES as f64).sqrt()
}

/// An embedded pair stepped to each checkpoint; `implicit` = ARK with the force states'
/// relaxation implicit. Returns the states at the checkpoints and the RHS count.
fn run_pair(
    veh: &Vehicle,
    y0: State,
    tol: Tolerances<N_STATES>,
    method: &str,
) -> (Vec<State>, u64) {
    let pair = if method == "ark548" {
        ark548()
    } else {
        verner65()
    };
    let Pair {
        ae,
        ai,
        b,
        d,
        c,
        p_embedded,
    } = pair;
    let k_h = veh.p.damper.k_h;
    let mut t = 0.0;
    let mut y = y0;
    let mut f0 = [0.0; N_STATES];
    veh.rhs(t, &y, &mut f0).unwrap();
    let mut evals = 1u64;
    let mut h: f64 = 1e-4;
    let mut out = Vec::new();
    let mut rejected_last = false;
    for k in 1..=((T_END / CHECK).round() as usize) {
        let tc = k as f64 * CHECK;
        while t < tc - 1e-12 {
            let hs = h.min(tc - t).min(tol.h_max);
            // Stages: explicit and implicit parts (the implicit part is the force states'
            // rates; the explicit part is everything else).
            let mut fe = [[0.0; N_STATES]; 8];
            let mut fi = [[0.0; N_STATES]; 8];
            let split = |f: &State, fe: &mut State, fi: &mut State| {
                *fe = *f;
                if ai.is_some() {
                    fe[ix::FD_F] = 0.0;
                    fe[ix::FD_R] = 0.0;
                    *fi = [0.0; N_STATES];
                    fi[ix::FD_F] = f[ix::FD_F];
                    fi[ix::FD_R] = f[ix::FD_R];
                }
            };
            split(&f0, &mut fe[0], &mut fi[0]);
            let mut ok = true;
            for i in 1..8 {
                let mut ys = y;
                for j in 0..i {
                    for n in 0..N_STATES {
                        ys[n] +=
                            hs * (ae[i][j] * fe[j][n] + ai.map_or(0.0, |a| a[i][j]) * fi[j][n]);
                    }
                }
                if let Some(a) = ai {
                    let hg = hs * a[i][i];
                    for m in 0..2 {
                        let known = ys[ix::FD_F + m];
                        let v = ys[ix::VEL + ix::S_F + m];
                        let bb = &veh.backbone[m];
                        let mut f = known;
                        for _ in 0..60 {
                            let phi = f - known - hg * k_h * (v - bb.velocity(f));
                            let dphi = 1.0 + hg * k_h * bb.velocity_slope(f);
                            let step = phi / dphi;
                            f -= step;
                            if step.abs() <= 1e-12 * f.abs().max(1.0) {
                                break;
                            }
                        }
                        ys[ix::FD_F + m] = f;
                    }
                }
                let mut fs = [0.0; N_STATES];
                evals += 1;
                if veh.rhs(t + c[i] * hs, &ys, &mut fs).is_err() {
                    ok = false;
                    break;
                }
                let (mut e, mut im) = ([0.0; N_STATES], [0.0; N_STATES]);
                split(&fs, &mut e, &mut im);
                fe[i] = e;
                fi[i] = im;
            }
            let mut y1 = y;
            let mut err = [0.0; N_STATES];
            if ok {
                for j in 0..8 {
                    for n in 0..N_STATES {
                        let fsum = fe[j][n] + fi[j][n];
                        y1[n] += hs * b[j] * fsum;
                        err[n] += hs * (b[j] - d[j]) * fsum;
                    }
                }
            }
            let e = if ok {
                norm(&err, &y, &y1, &tol)
            } else {
                f64::INFINITY
            };
            let e = if e.is_finite() { e } else { f64::INFINITY };
            if e <= 1.0 {
                t += hs;
                y = y1;
                evals += 1;
                veh.rhs(t, &y, &mut f0).unwrap();
                let mut fac = if e == 0.0 {
                    10.0
                } else {
                    (0.9 * e.powf(-1.0 / (p_embedded + 1.0))).min(10.0)
                };
                if rejected_last {
                    fac = fac.min(1.0);
                }
                rejected_last = false;
                h = hs * fac;
            } else {
                let fac = if e.is_finite() {
                    (0.9 * e.powf(-1.0 / (p_embedded + 1.0))).max(0.2)
                } else {
                    0.2
                };
                h = hs * fac;
                rejected_last = true;
            }
        }
        out.push(y);
    }
    (out, evals)
}

fn run_dopri(veh: &Vehicle, y0: State, tol: Tolerances<N_STATES>) -> (Vec<State>, u64) {
    let mut s = Dopri5::new(veh, 0.0, y0, tol).unwrap();
    let mut out = Vec::new();
    for k in 1..=((T_END / CHECK).round() as usize) {
        let tc = k as f64 * CHECK;
        while s.t < tc - 1e-12 {
            s.step(veh, tc).unwrap();
        }
        out.push(s.y);
    }
    (out, s.rhs_evals)
}

fn main() {
    let wavy = Params::first_calibration().on_paper_waves();
    let set0_wavy = Params::set0().on_paper_waves();
    let cases = [
        ("first calibration, hopa", Params::first_calibration()),
        ("first calibration, wavy", wavy),
        ("calibrated set0, hopa", Params::set0()),
        ("calibrated set0, wavy", set0_wavy),
    ];
    println!("| case | method | rtol | RHS evaluations | error (units of the default tolerance) |");
    println!("|---|---|---|---|---|");
    for (name, p) in cases {
        let sim = Simulation::start(&p, [0.0; 2], 0.0, Some(T_END)).unwrap();
        let veh = sim.vehicle.clone();
        let y0 = sim.y;
        let base = tolerances(&p);
        let mut reft = base;
        reft.rtol = 1e-11;
        reft.atol.iter_mut().for_each(|a| *a *= 1e-5);
        let (reference, _) = run_dopri(&veh, y0, reft);
        let error = |states: &[State]| {
            states
                .iter()
                .zip(&reference)
                .map(|(s, r)| {
                    let mut d = [0.0; N_STATES];
                    for i in 0..N_STATES {
                        d[i] = s[i] - r[i];
                    }
                    norm(&d, s, r, &base)
                })
                .fold(0.0, f64::max)
        };
        for method in ["dopri5", "verner65", "ark548"] {
            for rtol in [1e-5, 1e-6, 1e-7] {
                let mut tol = base;
                let scale = rtol / base.rtol;
                tol.rtol = rtol;
                tol.atol.iter_mut().for_each(|a| *a *= scale);
                let (states, evals) = if method == "dopri5" {
                    run_dopri(&veh, y0, tol)
                } else {
                    run_pair(&veh, y0, tol, method)
                };
                println!(
                    "| {name} | {method} | {rtol:e} | {evals} | {:.2} |",
                    error(&states)
                );
            }
        }
    }
}
