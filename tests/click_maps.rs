//! Click maps through the C ABI: the sample maps (made by scripts/make-sample-data.py from
//! the parametric backbone at d = 1.5 - clicks / 24) reproduce each measured curve given as
//! a plain damper table, and the parametric model at the setting's multipliers; between
//! measured settings they stay within the stated error of it; bad maps and bad click values
//! are refused with the file, the line or the parameter and the range.

mod common;

use common::*;
use orca_rally_car::model::damper::Backbone;
use orca_rally_car::model::params::Params;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const ADJ: [&str; 4] = ["lsc", "hsc", "lsr", "hsr"];
const AXLES: [&str; 2] = ["front", "rear"];

fn data(axle: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("optimiser/examples/data/{axle}-clicks.csv"))
}

/// The map's curves as read here, independently of the FMU: setting -> (velocity, force).
fn curves(file: &Path) -> BTreeMap<[i32; 4], Vec<(f64, f64)>> {
    let mut out: BTreeMap<[i32; 4], Vec<(f64, f64)>> = BTreeMap::new();
    for line in std::fs::read_to_string(file).unwrap().lines() {
        let c: Vec<&str> = line.split(',').collect();
        if c.len() != 6 || c[0].parse::<i32>().is_err() {
            continue;
        }
        let s = [0, 1, 2, 3].map(|k| c[k].parse::<i32>().unwrap());
        out.entry(s)
            .or_default()
            .push((c[4].parse().unwrap(), c[5].parse().unwrap()));
    }
    out
}

fn with_clicks(i: &Inst, s: [i32; 4]) {
    for axle in AXLES {
        let map = data(axle);
        assert_eq!(
            i.set_str(&format!("damper.{axle}.clicks"), map.to_str().unwrap()),
            OK
        );
        for (k, a) in ADJ.iter().enumerate() {
            assert_eq!(
                i.set_int(&format!("damper.{axle}.{a}"), s[k]),
                OK,
                "{:?}",
                i.messages()
            );
        }
    }
}

/// The criteria's largest relative deviation, at click setting `s`, between the sample map
/// and the parametric model at the map's multipliers.
fn map_against_parametric(fmu: &Fmu, s: [i32; 4]) -> f64 {
    largest_deviation(
        &criteria_after(fmu, None, |i| with_clicks(i, s)),
        &parametric(fmu, s),
    )
}

#[test]
fn every_measured_setting_is_its_curve_given_as_a_table() {
    let fmu = Fmu::load();
    let d = scratch("clicks-tables");
    let maps = AXLES.map(|a| curves(&data(a)));
    assert_eq!(
        maps[0].len(),
        29,
        "reference + 4 x 6 one-at-a-time + 4 pairs"
    );
    let mut worst = 0.0_f64;
    for (s, _) in maps[0].iter() {
        let tables: Vec<PathBuf> = AXLES
            .iter()
            .enumerate()
            .map(|(k, axle)| {
                let mut text = String::from("velocity,force\n");
                for (v, f) in &maps[k][s] {
                    text += &format!("{v},{f}\n");
                }
                let p = d.join(format!("{axle}-{}-{}-{}-{}.csv", s[0], s[1], s[2], s[3]));
                std::fs::write(&p, text).unwrap();
                p
            })
            .collect();
        let map = criteria_after(&fmu, None, |i| with_clicks(i, *s));
        let table = criteria_after(&fmu, None, |i| {
            for (k, axle) in AXLES.iter().enumerate() {
                let name = format!("damper.{axle}.table");
                assert_eq!(i.set_str(&name, tables[k].to_str().unwrap()), OK);
            }
        });
        let dev = largest_deviation(&map, &table);
        worst = worst.max(dev);
        // Measured: at most 1.24e-4 over the 29 settings (docs/own-car.md: 0.012 %).
        assert!(dev <= 2.5e-4, "{s:?}: map {map:?} against table {table:?}");
        // The forces the FMU integrates (the curve the map gives at the setting, through the
        // same interpolant as a table) are the map's at its measured velocities.
        for (k, axle) in AXLES.iter().enumerate() {
            let m =
                orca_car_data::clicks::ClickMap::read(data(axle).to_str().unwrap(), None).unwrap();
            let curve = orca_car_data::DamperCurve::new(&m.table(s).unwrap()).unwrap();
            for (v, f) in &maps[k][s] {
                let got = curve.force(*v);
                assert!(
                    (got - f).abs() <= 1e-9 * f.abs(),
                    "{axle} {s:?} at {v}: {got} against {f}"
                );
            }
        }
    }
    eprintln!("29 measured settings: largest deviation from the same curve as a table {worst:.2e}");
}

/// The parametric model's objectives with the multipliers of a click setting.
fn parametric(fmu: &Fmu, s: [i32; 4]) -> [f64; 6] {
    criteria_after(fmu, None, |i| {
        for axle in AXLES {
            for k in 0..4 {
                let name = format!("damper.{axle}.d{}", k + 1);
                assert_eq!(i.set(&name, 1.5 - f64::from(s[k]) / 24.0), OK);
            }
        }
    })
}

/// The largest relative objective deviation of the map from the parametric model over
/// `settings`, each of which must be within `bound`.
fn largest_deviation_within(fmu: &Fmu, settings: &[[i32; 4]], bound: f64) -> f64 {
    let mut worst = 0.0_f64;
    for &s in settings {
        let dev = map_against_parametric(fmu, s);
        worst = worst.max(dev);
        assert!(dev <= bound, "{s:?}: {dev}");
    }
    worst
}

#[test]
fn the_map_is_the_parametric_model_at_its_multipliers() {
    let fmu = Fmu::load();
    // Measured settings: the map's points are the parametric forces, so the objectives
    // differ only by the interpolant between the 24 velocities.
    let measured = [
        [12; 4],
        [0, 12, 12, 12],
        [12, 24, 12, 12],
        [12, 12, 12, 0],
        [24, 24, 12, 12],
    ];
    // Measured: at most 1.28e-3 (docs/own-car.md: 0.13 %).
    let worst = largest_deviation_within(&fmu, &measured, 2.5e-3);
    eprintln!(
        "measured settings: largest objective deviation from the parametric model {worst:.2e}"
    );
    // Between measured settings. Each branch's force depends on its two adjusters only, so
    // every (lsc, hsc) and (lsr, hsr) pair of the 25 x 25 clicks is checked: forces within
    // 5 % of the parametric backbone's (measured: 4.7 %; the product rule misses part of
    // the interaction of the low- and high-speed adjusters away from the measured pairs),
    // objectives at four spread settings within 1 % (measured: 0.71 %).
    let p = Params::set0();
    let mut worst_force = (0.0_f64, String::new());
    let maps = AXLES.map(|axle| {
        orca_car_data::clicks::ClickMap::read(data(axle).to_str().unwrap(), None).unwrap()
    });
    for (k, axle) in AXLES.iter().enumerate() {
        for x in 0..=24 {
            for y in 0..=24 {
                for (s, vs) in [
                    ([x, y, 12, 12], [-3.0, -1.0, -0.4, -0.15, -0.07]),
                    ([12, 12, x, y], [0.03, 0.08, 0.2, 0.6, 2.5]),
                ] {
                    let curve =
                        orca_car_data::DamperCurve::new(&maps[k].table(&s).unwrap()).unwrap();
                    let mut a = if k == 0 {
                        p.damper.front.clone()
                    } else {
                        p.damper.rear.clone()
                    };
                    a.d1 = 1.5 - f64::from(s[0]) / 24.0;
                    a.d2 = 1.5 - f64::from(s[1]) / 24.0;
                    a.d3 = 1.5 - f64::from(s[2]) / 24.0;
                    a.d4 = 1.5 - f64::from(s[3]) / 24.0;
                    let b = Backbone::new(&a, p.damper.v_knee_comp, p.damper.v_knee_reb);
                    for v in vs {
                        let (got, want) = (curve.force(v), b.force(v));
                        let e = (got - want).abs() / want.abs();
                        if e > worst_force.0 {
                            worst_force = (e, format!("{axle} {s:?} at {v} m/s"));
                        }
                        assert!(
                            e <= 0.05,
                            "{axle} {s:?} at {v} m/s: map {got} N, parametric {want} N"
                        );
                    }
                }
            }
        }
    }
    let spread = [
        [2, 6, 10, 22],
        [18, 3, 21, 9],
        [7, 17, 5, 14],
        [23, 1, 1, 23],
    ];
    let worst_objective = largest_deviation_within(&fmu, &spread, 0.01);
    eprintln!(
        "between measured settings: largest force deviation {:.2e} ({}), objective {worst_objective:.2e}",
        worst_force.0, worst_force.1
    );
}

#[test]
fn bad_maps_are_refused_with_the_file_line_and_reason() {
    let fmu = Fmu::load();
    let d = scratch("clicks-bad");
    let good = std::fs::read_to_string(data("front")).unwrap();
    let line_of =
        |text: &str, needle: &str| text.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    let cases: Vec<(&str, String, String)> = vec![
        (
            "noref.csv",
            good.replace("reference: lsc=12 hsc=12 lsr=12 hsr=12", "reference: lsc=11 hsc=12 lsr=12 hsr=12"),
            "no curve at the reference setting lsc=11 hsc=12 lsr=12 hsr=12".into(),
        ),
        (
            "order.csv",
            good.replacen("12,12,12,12,-3,", "12,12,12,12,-5,", 1),
            format!("order.csv, line {}: the velocities of the curve at lsc=12 hsc=12 lsr=12 hsr=12 must increase (-5 m/s after -4 m/s)", line_of(&good, "12,12,12,12,-3,")),
        ),
        (
            "range.csv",
            good.replace("range: lsc=0..24", "range: lsc=0..20"),
            format!("range.csv, line {}: lsc = 24 clicks lies outside the declared range 0..20", line_of(&good, "24,12,12,12,")),
        ),
        (
            "duplicate.csv",
            good.replacen("12,12,12,12,-3,", "12,12,12,12,-4,", 1),
            format!("duplicate.csv, line {}: duplicate point: velocity -4 m/s at lsc=12 hsc=12 lsr=12 hsr=12", line_of(&good, "12,12,12,12,-3,")),
        ),
    ];
    for (name, text, needle) in cases {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        refused_at_init(
            &fmu,
            |i| assert_eq!(i.set_str("damper.front.clicks", p.to_str().unwrap()), OK),
            &["damper.front.clicks", &needle],
        );
    }
}

#[test]
fn bad_click_settings_are_refused_naming_the_parameter_and_the_range() {
    let fmu = Fmu::load();
    let front = data("front");
    let front = front.to_str().unwrap();
    // At initialisation: a setting given before the map.
    refused_at_init(
        &fmu,
        |i| {
            assert_eq!(i.set_int("damper.rear.hsr", 25), OK);
            assert_eq!(
                i.set_str("damper.rear.clicks", data("rear").to_str().unwrap()),
                OK
            );
        },
        &[
            "damper.rear.hsr = 25",
            "outside the range 0..24 of the click map",
            "rear-clicks.csv",
        ],
    );
    // A setting without a map, and a map together with a table.
    refused_at_init(
        &fmu,
        |i| assert_eq!(i.set_int("damper.front.lsr", 3), OK),
        &["damper.front.lsr = 3 needs a click map"],
    );
    refused_at_init(
        &fmu,
        |i| {
            assert_eq!(i.set_str("damper.front.clicks", front), OK);
            assert_eq!(i.set_str("damper.front.table", front), OK);
        },
        &["damper.front.table and damper.front.clicks are both set"],
    );
    // By the setter once the map is known: refused (Discard), the previous value kept, and
    // the instance runs with it.
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set_str("damper.front.clicks", front), OK);
    assert_eq!(i.set_int("damper.front.lsc", 20), OK);
    assert_eq!(i.set_int("damper.front.lsc", 31), DISCARD);
    let m = i.messages().join("\n");
    assert!(
        m.contains("\"damper.front.lsc\" rejected: 31 clicks is outside the range 0..24"),
        "{m}"
    );
    // Beyond the variable's own max: refused by the range check.
    assert_eq!(i.set_int("damper.front.lsc", 5000), DISCARD);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    assert_eq!(i.get_int("damper.front.lsc"), 20);
    assert_eq!(i.set_int("damper.front.lsc", -2), DISCARD);
    assert_eq!(i.set_int("damper.front.lsc", 25), DISCARD);
    assert_eq!(i.call("fmi2ExitInitializationMode"), OK);
    assert_eq!(i.step(0.0, 1.6), OK);
    // lsc = 20 is what ran: the same as an instance given the front map and lsc = 20 alone,
    // bit for bit, and not what the map's other settings give (issue 42 item 18: compared
    // with an instance whose rear map differed too).
    let run: Vec<u64> = common::CRITERIA
        .iter()
        .map(|n| i.get(n).to_bits())
        .collect();
    let with_lsc = |lsc: i32| -> Vec<u64> {
        criteria_after(&fmu, None, |j| {
            assert_eq!(j.set_str("damper.front.clicks", front), OK);
            assert_eq!(j.set_int("damper.front.lsc", lsc), OK);
        })
        .iter()
        .map(|v| v.to_bits())
        .collect()
    };
    assert_eq!(run, with_lsc(20), "lsc = 20 is used");
    assert_ne!(run, with_lsc(12), "lsc = 20 is not the reference setting");
}
