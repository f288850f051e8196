//! Every settable variable is given NaN, +-infinity, +-1e300, zero and values just outside
//! its bounds, in every state where setting it is legal. Rejected values return fmi2Discard
//! with a message naming the variable and keep the old value; accepted ones either run or
//! are refused at initialisation with a message naming variables; nothing ever produces a
//! non-finite output with fmi2OK.

mod common;

use common::*;
use orca_rally_car::fmi::vars::{BaseType, Causality};
use orca_rally_car::variables::VARIABLES;

fn bad_values(min: f64, max: f64) -> Vec<f64> {
    let below = if min.is_finite() {
        min - min.abs().max(1.0) * 1e-9
    } else {
        f64::NAN
    };
    let above = if max.is_finite() {
        max + max.abs().max(1.0) * 1e-9
    } else {
        f64::NAN
    };
    vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        0.0,
        below,
        above,
    ]
}

/// After initialisation succeeded: run, check every status and that outputs stay finite.
fn run_checked(i: &Inst, what: &str) {
    let vrs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.base == BaseType::Real)
        .map(|v| v.vr)
        .collect();
    let get = sym::<GetRealFn>(i.fmu, "fmi2GetReal");
    let mut t = 0.0;
    for _ in 0..8 {
        let s = i.step(t, 0.2);
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(
            unsafe { get(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            OK,
            "{what}"
        );
        assert!(
            out.iter().all(|v| v.is_finite()),
            "{what}: non-finite output after a step with status {s}"
        );
        if s == DISCARD {
            return;
        }
        assert_eq!(s, OK, "{what}: step status");
        t += 0.2;
    }
}

#[test]
fn every_settable_variable_rejects_bad_values_in_every_legal_state() {
    let fmu = Fmu::load();
    let set_int = sym::<SetIntFn>(&fmu, "fmi2SetInteger");
    let mut cases = 0;
    let mut runs = 0;
    let mut refused = 0;
    for v in VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
    {
        if v.base == BaseType::Boolean {
            continue; // any fmi2Boolean value is valid (0 is false, others true)
        }
        if v.base == BaseType::String {
            continue; // file names: bad files are refused at initialisation (tests/tables.rs)
        }
        let states: &[&str] = if v.causality == Causality::Input {
            &["I", "IM", "SC"]
        } else {
            &["I", "IM"]
        };
        for &state in states {
            for x in bad_values(v.min, v.max) {
                if x.is_nan() && v.base == BaseType::Integer {
                    continue;
                }
                let i = Inst::new(&fmu, None);
                if state != "I" {
                    assert_eq!(i.setup(Some(1.6)), OK);
                    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
                }
                if state == "SC" {
                    assert_eq!(i.call("fmi2ExitInitializationMode"), OK);
                }
                let what = format!("{} = {x} in {state}", v.name);
                let in_range = x.is_finite() && x >= v.min && x <= v.max;
                let status = match v.base {
                    BaseType::Real => i.set(v.name, x),
                    _ => {
                        let n = x.clamp(i32::MIN as f64, i32::MAX as f64) as i32;
                        let in_range = f64::from(n) >= v.min && f64::from(n) <= v.max;
                        let s = unsafe { set_int(i.c, &v.vr, 1, &n) };
                        assert_eq!(s, if in_range { OK } else { DISCARD }, "{what}");
                        s
                    }
                };
                cases += 1;
                if v.base == BaseType::Real {
                    assert_eq!(status, if in_range { OK } else { DISCARD }, "{what}");
                }
                if status == DISCARD {
                    let msg = i.messages().last().cloned().unwrap_or_default();
                    assert!(
                        msg.contains(v.name) && msg.contains("rejected"),
                        "{what}: message {msg}"
                    );
                    if v.base == BaseType::Real && state != "I" {
                        assert_eq!(i.get(v.name), v.start, "{what}: the old value is kept");
                    }
                }
                if state == "I" {
                    assert_eq!(i.setup(Some(1.6)), OK);
                    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
                }
                if state != "SC" {
                    match i.call("fmi2ExitInitializationMode") {
                        OK => {}
                        ERROR => {
                            let msg = i.messages().last().cloned().unwrap_or_default();
                            assert!(
                                VARIABLES.iter().any(|w| msg.contains(w.name)),
                                "{what}: refusal must name parameters: {msg}"
                            );
                            refused += 1;
                            continue;
                        }
                        s => panic!("{what}: exit returned {s}"),
                    }
                }
                run_checked(&i, &what);
                runs += 1;
            }
        }
    }
    println!("{cases} bad values tried, {runs} runs checked, {refused} refused at initialisation");
    assert!(cases > 800 && runs > 50);
}
