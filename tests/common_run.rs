//! Scratch: prints set0 figures.
use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::Simulation;

#[test]
fn print_figures() {
    for (name, prof, h, l, st, v0) in [("hopa", 1, 0.14, 2.5, 1.5, 25.0), ("wavy", 2, 0.05, 2.0, 1.0, 15.0)] {
        let mut p = Params::set0();
        p.road.profile = prof; p.road.height = h; p.road.length = l; p.road.start = st; p.vehicle.v0 = v0;
        let t0 = std::time::Instant::now();
        let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
        let mut best = (0.0f64, 0.0);
        let mut az = vec![];
        let mut srmin = (0.0f64, 0.0f64);
        let mut air = (None, None);
        for k in 1..=1600 {
            let t = k as f64 * 1e-3;
            sim.advance_to(t).unwrap();
            let o = sim.outputs;
            if o.body_pitch > best.0 { best = (o.body_pitch, t); }
            az.push((t, o.seat_az / 9.81));
            srmin.0 = srmin.0.min(o.stroke[1]); srmin.1 = srmin.1.min(o.stroke_rate[1]);
            if o.tyre_fz[0] == 0.0 && air.0.is_none() { air.0 = Some(t); }
            if o.tyre_fz[0] > 0.0 && air.0.is_some() && air.1.is_none() { air.1 = Some(t); }
        }
        let el = t0.elapsed();
        let o = sim.outputs;
        let p1 = az.iter().filter(|a| a.0 < 0.5).fold((0.0, 0.0), |m, a| if a.1.abs() > m.0 { (a.1.abs(), a.0) } else { m });
        let p2 = az.iter().filter(|a| a.0 > 0.5).fold((0.0, 0.0), |m, a| if a.1.abs() > m.0 { (a.1.abs(), a.0) } else { m });
        println!("{name}: pitch {:.3} deg at {:.3}; az peaks {:.3} g at {:.3}, {:.3} g at {:.3}; sr min {:.4} srd min {:.3}; air {:?}; obj peak_pitch {:.3} deg peak_az {:.3} g std_az {:.4} g std fz {:.1} {:.1}; rhs {} acc {} rej {}; {:?}",
            best.0.to_degrees(), best.1, p1.0, p1.1, p2.0, p2.1, srmin.0, srmin.1, air, o.objective_peak_pitch.to_degrees(), o.objective_peak_az/9.81, o.objective_std_az/9.81, o.objective_std_fz[0], o.objective_std_fz[1], o.rhs_evaluations, o.steps_accepted, o.steps_rejected, el);
    }
}
