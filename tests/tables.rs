//! Bring your own car, through the C ABI: a damper table sampled from set0's parametric
//! backbone and a road file sampled from the hopa bump reproduce the built-in model's
//! objectives; ISO 8608 roads are reproducible (same seed, same road, also after a snapshot
//! restore); bad files are refused at initialisation with the file and the line, and the
//! instance stays usable after fmi2Reset; relative paths resolve against the resources
//! folder; the W_k weighting matches ISO 2631-1's table.

mod common;

use common::*;
use orca_rally_car::model::damper::Backbone;
use orca_rally_car::model::objectives::wk_sections;
use orca_rally_car::model::params::Params;
use std::path::Path;

fn scenario(i: &Inst, wavy: bool) {
    if wavy {
        assert_eq!(i.set_int("road.profile", 2), OK);
        assert_eq!(i.set("road.height", 0.05), OK);
        assert_eq!(i.set("road.length", 2.0), OK);
        assert_eq!(i.set("road.start", 1.0), OK);
        assert_eq!(i.set("vehicle.v0", 15.0), OK);
    }
}

fn close(a: &[f64], b: &[f64], rel: f64, what: &str) {
    let worst = largest_deviation(a, b);
    eprintln!("{what}: largest relative deviation {worst:.2e}");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= rel * y.abs(),
            "{what}: {} = {x} against {y}",
            CRITERIA[k]
        );
    }
}

/// 50 points of set0's backbone of one axle: 25 per branch, denser at low speed.
fn sampled_backbone(axle: usize) -> String {
    let p = Params::set0();
    let d = &p.damper;
    let a = if axle == 0 { &d.front } else { &d.rear };
    let b = Backbone::new(a, d.v_knee_comp, d.v_knee_reb);
    let mut text = String::from("stroke velocity [m/s],force [N]\n");
    let v: Vec<f64> = (1..=25).map(|k| 6.0 * (k as f64 / 25.0).powi(2)).collect();
    for x in v.iter().rev() {
        text.push_str(&format!("{},{}\n", -x, b.force(-x)));
    }
    for x in &v {
        text.push_str(&format!("{},{}\n", x, b.force(*x)));
    }
    assert_eq!(text.lines().count(), 51);
    text
}

#[test]
fn a_table_sampled_from_set0_reproduces_set0() {
    let fmu = Fmu::load();
    let d = scratch("tables-backbone");
    for axle in [0, 1] {
        std::fs::write(d.join(format!("axle{axle}.csv")), sampled_backbone(axle)).unwrap();
    }
    for wavy in [false, true] {
        let reference = criteria_after(&fmu, None, |i| scenario(i, wavy));
        let with_tables = criteria_after(&fmu, None, |i| {
            scenario(i, wavy);
            for (axle, name) in ["damper.front.table", "damper.rear.table"]
                .iter()
                .enumerate()
            {
                let path = d.join(format!("axle{axle}.csv"));
                assert_eq!(i.set_str(name, path.to_str().unwrap()), OK);
            }
        });
        close(
            &with_tables[..4],
            &reference[..4],
            5e-3,
            if wavy { "wavy" } else { "hopa" },
        );
        // The table is really used: moving the adjusters moves the result.
        let adjusted = criteria_after(&fmu, None, |i| {
            scenario(i, wavy);
            let path = d.join("axle0.csv");
            assert_eq!(i.set_str("damper.front.table", path.to_str().unwrap()), OK);
            assert_eq!(i.set("damper.front.d4", 0.5), OK);
        });
        assert!((adjusted[0] - with_tables[0]).abs() > 1e-3 * with_tables[0]);
    }
}

#[test]
fn a_road_file_sampled_from_the_bump_reproduces_hopa() {
    let fmu = Fmu::load();
    let d = scratch("tables-road");
    let p = Params::set0();
    let (x0, h, l) = (p.road.start, p.road.height, p.road.length);
    let mut text = String::from("distance [m],height [m]\n");
    for k in 0..=12_000 {
        let x = k as f64 * 0.005;
        let u = x - x0;
        let z = if (0.0..=l).contains(&u) {
            0.5 * h * (1.0 - (std::f64::consts::TAU * u / l).cos())
        } else {
            0.0
        };
        text.push_str(&format!("{x},{z}\n"));
    }
    // A relative path resolves against the resources folder the importer gives.
    std::fs::write(d.join("bump.csv"), text).unwrap();
    let uri = format!("file://{}/", d.display());
    let reference = criteria_after(&fmu, None, |_| {});
    let from_file = criteria_after(&fmu, Some(&uri), |i| {
        assert_eq!(i.set_int("road.profile", 4), OK);
        assert_eq!(i.set_str("road.file", "bump.csv"), OK);
    });
    close(&from_file[..4], &reference[..4], 5e-3, "road file");
    // road.front.height reports the profile under the wheel.
    let i = Inst::new(&fmu, Some(&uri));
    assert_eq!(i.set_int("road.profile", 4), OK);
    assert_eq!(i.set_str("road.file", "bump.csv"), OK);
    i.init(Some(1.6));
    let mut highest: f64 = 0.0;
    for k in 0..160 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
        highest = highest.max(i.get("road.front.height"));
    }
    assert!((highest - h).abs() < 2e-3, "{highest}");
}

fn iso_heights(fmu: &Fmu, seed: i32) -> Vec<f64> {
    let i = Inst::new(fmu, None);
    assert_eq!(i.set_int("road.profile", 3), OK);
    assert_eq!(i.set_int("road.iso_class", 3), OK);
    assert_eq!(i.set_int("road.seed", seed), OK);
    assert_eq!(i.set("vehicle.v0", 20.0), OK);
    i.init(Some(1.6));
    (0..160)
        .map(|k| {
            assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
            i.get("road.rear.height")
        })
        .collect()
}

#[test]
fn iso_roads_are_reproducible_also_after_a_restore() {
    let fmu = Fmu::load();
    let a = iso_heights(&fmu, 5);
    assert_eq!(a, iso_heights(&fmu, 5), "same seed, same road, bit for bit");
    assert_ne!(a, iso_heights(&fmu, 6));
    assert!(a.iter().any(|h| h.abs() > 1e-3), "the road is not flat");
    // A snapshot taken half-way and restored (serialised) continues exactly.
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set_int("road.profile", 3), OK);
    assert_eq!(i.set_int("road.seed", 5), OK);
    assert_eq!(i.set("vehicle.v0", 20.0), OK);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 0.8), OK);
    let s = i.get_state();
    let bytes = i.serialize(s);
    assert_eq!(i.step(0.8, 0.8), OK);
    let end: Vec<f64> = CRITERIA.iter().map(|n| i.get(n)).collect();
    let j = Inst::new(&fmu, None);
    let restored = j.restore(&bytes);
    assert!(!restored.is_null());
    assert_eq!(j.step(0.8, 0.8), OK);
    let again: Vec<f64> = CRITERIA.iter().map(|n| j.get(n)).collect();
    assert_eq!(end, again);
}

/// The comfort outputs do not depend on the communication step (the 1 kHz grid).
#[test]
fn comfort_outputs_do_not_depend_on_the_step() {
    let fmu = Fmu::load();
    let one = criteria_after(&fmu, None, |_| {});
    let i = Inst::new(&fmu, None);
    i.init(Some(1.6));
    i.run(0.0032, 1.6);
    let small: Vec<f64> = CRITERIA.iter().map(|n| i.get(n)).collect();
    for k in 4..6 {
        assert!(
            (small[k] - one[k]).abs() <= 1e-9 * one[k],
            "{}: {} vs {}",
            CRITERIA[k],
            small[k],
            one[k]
        );
    }
    assert!(one[4] > 0.5 && one[5] > one[4]);
}

fn refused(fmu: &Fmu, name: &str, file: &Path, needles: &[&str]) {
    let prepare = |i: &Inst| {
        if name == "road.file" {
            assert_eq!(i.set_int("road.profile", 4), OK);
        }
        assert_eq!(i.set_str(name, file.to_str().unwrap()), OK);
    };
    let i = refused_at_init(fmu, prepare, needles);
    assert!(i.get("objective.peak_pitch") > 0.1);
}

#[test]
fn bad_files_are_refused_with_the_file_and_the_line() {
    let fmu = Fmu::load();
    let d = scratch("tables-bad");
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let good = "v,F\n-2,-4000\n-1,-2500\n-0.1,-400\n0.1,1500\n1,5000\n2,8000\n";
    let f = write("nonmonotone.csv", &good.replace("1,5000", "1,900"));
    refused(
        &fmu,
        "damper.front.table",
        &f,
        &[
            "damper.front.table",
            "nonmonotone.csv",
            "not monotone",
            "nonmonotone.csv, line 6",
        ],
    );
    let f = write(
        "short.csv",
        "v,F\n-1,-2000\n-0.1,-300\n0.1,900\n1,3000\n2,5000\n",
    );
    refused(
        &fmu,
        "damper.rear.table",
        &f,
        &["damper.rear.table", "short.csv", "at least 3 points"],
    );
    let f = write("nan.csv", &good.replace("-2500", "NaN"));
    refused(&fmu, "damper.front.table", &f, &["nan.csv, line 3", "NaN"]);
    let f = write("text.csv", &good.replace("-0.1,-400", "-0.1,abc"));
    refused(
        &fmu,
        "damper.front.table",
        &f,
        &["text.csv, line 4", "\"abc\" is not a number"],
    );
    refused(
        &fmu,
        "damper.front.table",
        &d.join("missing.csv"),
        &["missing.csv", "cannot be read"],
    );
    let f = write("road.csv", "x,z\n0,0\n1,0.1\n1,0.2\n");
    refused(
        &fmu,
        "road.file",
        &f,
        &[
            "road.file",
            "road.csv",
            "road.csv, line 4: distances must increase",
        ],
    );
    // road.profile = 4 without a file.
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set_int("road.profile", 4), OK);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    assert_eq!(i.call("fmi2ExitInitializationMode"), ERROR);
    assert!(i.messages().join("\n").contains("set road.file"));
}

/// ISO 2631-1:1997 Table 3: W_k at the one-third-octave band centres (factor).
#[test]
fn wk_matches_the_standard_table() {
    let fs = 1000.0;
    for (f, expected) in [
        (0.5, 0.418),
        (1.0, 0.482),
        (2.0, 0.531),
        (4.0, 0.967),
        (8.0, 1.036),
        (16.0, 0.768),
        (31.5, 0.405),
    ] {
        // |H(e^{jw})| of the cascade.
        let w = std::f64::consts::TAU * f / fs;
        let mut gain = 1.0;
        for s in wk_sections(fs) {
            let z1 = (w.cos(), -w.sin());
            let z2 = ((2.0 * w).cos(), -(2.0 * w).sin());
            let num = (
                s.b[0] + s.b[1] * z1.0 + s.b[2] * z2.0,
                s.b[1] * z1.1 + s.b[2] * z2.1,
            );
            let den = (
                1.0 + s.a[0] * z1.0 + s.a[1] * z2.0,
                s.a[0] * z1.1 + s.a[1] * z2.1,
            );
            gain *= (num.0.hypot(num.1)) / (den.0.hypot(den.1));
        }
        assert!(
            (gain - expected).abs() <= 0.03 * expected,
            "{f} Hz: {gain} against {expected}"
        );
    }
}
