//! The declared dependencies are real. InitialUnknowns: every parameter and input is
//! perturbed in Initialization Mode, and every initial value that changes beyond rounding
//! must list that known; the declarations are also not "everything" (the wheel torques
//! depend on the driver's torques alone, the initial forward speed on `vehicle.v0` alone, the
//! counters on nothing). Outputs: every continuous state and input is perturbed in Model
//! Exchange's Continuous-Time Mode, on the jump and the waves, and every output that changes
//! must list it.

mod common;

use common::*;
use orca_rally_car::fmi::vars::{BaseType, Causality, VarInfo};
use orca_rally_car::variables::VARIABLES;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, BTreeSet};

const GENERATED_XML: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));

/// InitialUnknowns: variable index (1-based) -> declared dependency indices.
fn declared() -> BTreeMap<usize, BTreeSet<usize>> {
    declared_in("InitialUnknowns")
}

/// The Unknowns of one ModelStructure section: variable index -> dependency indices.
fn declared_in(section: &str) -> BTreeMap<usize, BTreeSet<usize>> {
    let mut r = Reader::from_str(GENERATED_XML);
    let mut out = BTreeMap::new();
    let mut inside = false;
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) if e.name().as_ref() == section => inside = true,
            Event::End(e) if e.name().as_ref() == section => inside = false,
            Event::Empty(e) if inside && e.name().as_ref() == "Unknown" => {
                let mut index = 0;
                let mut deps = None;
                for a in e.attributes() {
                    let a = a.unwrap();
                    let v = a.value.to_string();
                    match a.key.as_ref() {
                        "index" => index = v.parse().unwrap(),
                        "dependencies" => {
                            deps = Some(v.split_whitespace().map(|d| d.parse().unwrap()).collect())
                        }
                        _ => {}
                    }
                }
                out.insert(
                    index,
                    deps.expect("InitialUnknowns declare their dependencies"),
                );
            }
            _ => {}
        }
    }
    out
}

fn index_of(name: &str) -> usize {
    1 + VARIABLES.iter().position(|v| v.name == name).unwrap()
}

/// The value of every Real and Integer initial unknown in Initialization Mode, after `set`.
fn initial_values(fmu: &Fmu, unknowns: &[&VarInfo], set: impl Fn(&Inst) -> i32) -> Vec<f64> {
    let i = Inst::new(fmu, None);
    assert_eq!(i.setup(Some(1.6)), OK);
    // The setup whose counts of changes the assertions were written for (the first
    // calibration), whatever the start values are now.
    i.first_calibration();
    assert_eq!(set(&i), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    unknowns
        .iter()
        .map(|v| match v.base {
            BaseType::Integer => {
                let mut x = 0;
                let f = f!(fmu, "fmi2GetInteger", GetIntFn);
                assert_eq!(unsafe { f(i.c, &v.vr, 1, &mut x) }, OK);
                f64::from(x)
            }
            _ => i.get(v.name),
        })
        .collect()
}

#[test]
fn initial_values_change_only_with_their_declared_knowns() {
    let fmu = Fmu::load();
    let declared = declared();
    let unknowns: Vec<&VarInfo> = declared
        .keys()
        .map(|&k| &VARIABLES[k - 1])
        .filter(|v| matches!(v.base, BaseType::Real | BaseType::Integer))
        .collect();
    let base = initial_values(&fmu, &unknowns, |_| OK);
    let mut perturbed = 0;
    let mut seen = 0;
    // A click setting (damper.AXLE.lsc ..) other than the map's reference needs a click map
    // and is refused without one: it is perturbed with a map in tests/click_maps.rs.
    let click_setting = |n: &str| {
        n.starts_with("damper.") && ["lsc", "hsc", "lsr", "hsr"].iter().any(|a| n.ends_with(a))
    };
    for known in VARIABLES.iter().filter(|v| {
        matches!(v.causality, Causality::Parameter | Causality::Input)
            && matches!(v.base, BaseType::Real | BaseType::Integer)
            && !click_setting(v.name)
    }) {
        let got = initial_values(&fmu, &unknowns, |i| match known.base {
            BaseType::Integer => {
                let s = known.start as i32;
                i.set_int(
                    known.name,
                    if f64::from(s + 1) <= known.max {
                        s + 1
                    } else {
                        s - 1
                    },
                )
            }
            _ => {
                let up = if known.start != 0.0 {
                    known.start * 1.01
                } else {
                    0.01
                };
                i.set(
                    known.name,
                    if up <= known.max {
                        up
                    } else {
                        known.start * 0.99
                    },
                )
            }
        });
        perturbed += 1;
        let k = index_of(known.name);
        for ((u, a), b) in unknowns.iter().zip(&base).zip(&got) {
            // Beyond rounding: the static equilibrium converges to ~1e-10, and values that
            // are zero at rest (accelerations) only carry its residual.
            if (a - b).abs() > 1e-8 * a.abs().max(b.abs()) + 1e-7 {
                seen += 1;
                assert!(
                    declared[&index_of(u.name)].contains(&k),
                    "{} changes with {} (from {a} to {b}) but does not declare it",
                    u.name,
                    known.name
                );
            }
        }
    }
    assert!(perturbed > 80, "{perturbed} knowns perturbed");
    assert!(seen >= 300, "only {seen} changes seen");
    // Not "depends on everything".
    let names = |u: &str| -> BTreeSet<&str> {
        declared[&index_of(u)]
            .iter()
            .map(|&d| VARIABLES[d - 1].name)
            .collect()
    };
    assert!(names("wheel.front.torque")
        .iter()
        .all(|n| n.starts_with("driver.")));
    assert!(names("wheel.front.torque").contains("driver.torque_front"));
    assert_eq!(names("body.vx"), BTreeSet::from(["vehicle.v0"]));
    assert!(names("objective.samples").is_empty());
    assert!(names("tyre.front.Fz").contains("vehicle.mass_body"));
    assert!(!names("tyre.front.Fz")
        .iter()
        .any(|n| n.starts_with("damper.") || n.starts_with("solver.")));
    assert!(names("spring.front.preload").contains("vehicle.mass_body"));
}

type SetStatesFn = unsafe extern "C" fn(Comp, *const f64, usize) -> i32;
type GetStatesFn = unsafe extern "C" fn(Comp, *mut f64, usize) -> i32;

#[test]
fn outputs_change_only_with_their_declared_states_and_inputs() {
    let fmu = Fmu::load();
    let declared = declared_in("Outputs");
    let outputs: Vec<&VarInfo> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base == BaseType::Real)
        .collect();
    assert_eq!(
        declared.len(),
        VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count()
    );
    let states: Vec<usize> = VARIABLES
        .iter()
        .filter(|v| v.name.starts_with("state."))
        .map(|v| index_of(v.name))
        .collect();
    assert_eq!(states.len(), 16);
    let mut seen = 0;
    for wavy in [false, true] {
        let i = Inst::model_exchange(&fmu);
        if wavy {
            // The front wheel starts on the waves.
            assert_eq!(i.set_int("road.profile", 2), OK);
            assert_eq!(i.set("road.start", 0.0), OK);
        }
        i.init(Some(1.6));
        assert_eq!(i.call("fmi2EnterContinuousTimeMode"), OK);
        let set = f!(fmu, "fmi2SetContinuousStates", SetStatesFn);
        let get = f!(fmu, "fmi2GetContinuousStates", GetStatesFn);
        let mut x0 = [0.0; 16];
        assert_eq!(unsafe { get(i.c, x0.as_mut_ptr(), 16) }, OK);
        // A moving car: strokes, stroke rates and damper forces away from rest.
        for (k, v) in [
            (6, -0.02),
            (8, 0.3),
            (9, 0.2),
            (12, -0.5),
            (13, 0.4),
            (14, 300.0),
            (15, -200.0),
        ] {
            x0[k] = v;
        }
        assert_eq!(unsafe { set(i.c, x0.as_ptr(), 16) }, OK);
        let read = |i: &Inst| -> Vec<f64> { outputs.iter().map(|v| i.get(v.name)).collect() };
        let base = read(&i);
        let mut check = |known: usize, got: Vec<f64>| {
            for ((u, a), b) in outputs.iter().zip(&base).zip(&got) {
                if (a - b).abs() > 1e-9 * a.abs().max(b.abs()) + 1e-12 {
                    seen += 1;
                    assert!(
                        declared[&index_of(u.name)].contains(&known),
                        "{} changes with {} but does not declare it",
                        u.name,
                        VARIABLES[known - 1].name
                    );
                }
            }
        };
        for (k, &state) in states.iter().enumerate() {
            let mut x = x0;
            x[k] += 1e-3 * x0[k].abs().max(1.0);
            assert_eq!(unsafe { set(i.c, x.as_ptr(), 16) }, OK);
            check(state, read(&i));
        }
        assert_eq!(unsafe { set(i.c, x0.as_ptr(), 16) }, OK);
        for input in ["driver.torque_front", "driver.torque_rear"] {
            assert_eq!(i.set(input, 150.0), OK);
            check(index_of(input), read(&i));
            assert_eq!(i.set(input, 0.0), OK);
        }
    }
    assert!(seen >= 100, "only {seen} changes seen");
    let names = |u: &str| -> BTreeSet<&str> {
        declared[&index_of(u)]
            .iter()
            .map(|&d| VARIABLES[d - 1].name)
            .collect()
    };
    assert_eq!(names("body.x"), BTreeSet::from(["state.body_x"]));
    assert_eq!(
        names("wheel.rear.torque"),
        BTreeSet::from(["driver.torque_rear"])
    );
    assert!(!names("seat.az").contains("state.wheel_front_angle"));
}
