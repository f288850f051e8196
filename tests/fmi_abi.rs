//! Drives the built shared library through the FMI 2.0 C ABI as an importer would:
//! instantiation rules, full runs, communication-step independence, two instances on two
//! threads, reset, snapshots (also restored in another process), bad input and logging.

mod common;

use common::*;
use std::ffi::{c_char, c_void, CString};
use std::ptr;

#[test]
fn instantiate_checks_its_arguments() {
    let fmu = Fmu::load();
    let inst = f!(fmu, "fmi2Instantiate", InstantiateFn);
    let log = Box::new(LogRecord::default());
    let cb = callbacks(&log);
    let name = CString::new("x").unwrap();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    unsafe {
        assert!(inst(name.as_ptr(), 1, bad.as_ptr(), ptr::null(), &cb, 0, 0).is_null());
        assert!(log
            .lines
            .lock()
            .unwrap()
            .last()
            .unwrap()
            .4
            .contains("wrong GUID"));
        // Both interfaces are offered; any other fmuType is
        // refused with the reason.
        assert!(
            inst(name.as_ptr(), 2, fmu.guid.as_ptr(), ptr::null(), &cb, 0, 0).is_null(),
            "fmuType 2 does not exist"
        );
        assert!(log
            .lines
            .lock()
            .unwrap()
            .last()
            .unwrap()
            .4
            .contains("fmuType 2 is not supported"));
        let me = inst(name.as_ptr(), 0, fmu.guid.as_ptr(), ptr::null(), &cb, 0, 0);
        assert!(!me.is_null(), "Model Exchange is offered");
        f!(fmu, "fmi2FreeInstance", fmi_sys::fmi2::FreeInstanceFn)(me);
        let empty = CString::new("  ").unwrap();
        assert!(inst(empty.as_ptr(), 1, fmu.guid.as_ptr(), ptr::null(), &cb, 0, 0).is_null());
        assert!(inst(
            name.as_ptr(),
            1,
            fmu.guid.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0
        )
        .is_null());
        assert!(inst(name.as_ptr(), 1, ptr::null(), ptr::null(), &cb, 0, 0).is_null());
    }
    for uri in [
        "file:///tmp/some%20dir/resources",
        "file:/tmp/resources",
        "file://localhost/tmp/res%C3%A9",
        "http://example.invalid/x",
    ] {
        let i = Inst::new(&fmu, Some(uri));
        i.init(Some(0.01));
    }
    // The logger gets the FMU's own copy of the instance name and our environment back:
    // the caller's name buffer is overwritten and freed right after fmi2Instantiate, and
    // later log messages still carry the name, from another address.
    let log = Box::new(LogRecord::default());
    let cb = callbacks(&log);
    let mut buffer = b"copied name\0".to_vec();
    let address = buffer.as_ptr() as usize;
    let c = unsafe {
        inst(
            buffer.as_ptr() as *const c_char,
            1,
            fmu.guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    buffer.iter_mut().take(11).for_each(|b| *b = b'X');
    drop(buffer);
    let setup = f!(fmu, "fmi2SetupExperiment", SetupFn);
    assert_eq!(unsafe { setup(c, 0, 0.0, 0.0, 1, -1.0) }, ERROR);
    let (n, status, cat, format, _, ptr) = log.lines.lock().unwrap().last().unwrap().clone();
    assert_eq!(
        (n.as_str(), status, cat.as_str(), format.as_str()),
        ("copied name", ERROR, "logStatusError", "%s")
    );
    assert_ne!(ptr, address, "the FMU must log its own copy of the name");
    unsafe { f!(fmu, "fmi2FreeInstance", fmi_sys::fmi2::FreeInstanceFn)(c) };
}

#[test]
fn hopa_run_gives_the_model_figures_and_does_not_depend_on_the_step() {
    let fmu = Fmu::load();
    let mut reference = None;
    for h in [1e-3, 1e-2, 0.1, 1.6] {
        let i = Inst::new(&fmu, None);
        i.first_calibration();
        i.init(Some(1.6));
        i.run(h, 1.6);
        assert_eq!(i.get("time"), 1.6);
        let o = i.objectives();
        assert!(
            (o[0].to_degrees() - 11.90).abs() < 0.12,
            "peak pitch {}",
            o[0].to_degrees()
        );
        match &reference {
            None => reference = Some(o),
            Some(r) => {
                // Bit for bit: the integrator steps past communication points on its own
                // step sequence and never restarts at them (a restart at each point, or a
                // step cut to land on it, changes the last bits at least).
                assert_eq!(o.len(), r.len());
                for k in 0..o.len() {
                    assert_eq!(
                        o[k].to_bits(),
                        r[k].to_bits(),
                        "h = {h}: objective {k}: {} vs {}",
                        o[k],
                        r[k]
                    );
                }
            }
        }
    }
}

#[test]
fn steps_land_exactly_and_time_is_checked() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    i.init(Some(0.01));
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(i.step(t, 1e-4), OK);
        t += 1e-4;
        assert_eq!(i.get("time"), t);
    }
    assert_eq!(i.step(t + 1e-3, 1e-4), ERROR, "tc must match the FMU time");
    assert!(i.messages().last().unwrap().contains("does not match"));
    let i = Inst::new(&fmu, None);
    i.init(Some(0.5));
    assert_eq!(i.step(0.0, 0.6), ERROR, "past the stop time");
    let i = Inst::new(&fmu, None);
    i.init(Some(0.5));
    assert_eq!(i.step(0.0, 0.0), ERROR);
    let i = Inst::new(&fmu, None);
    i.init(None);
    assert_eq!(i.step(0.0, 0.016), OK);
    assert_eq!(i.step(0.016, 2.0), OK, "no stop time: no limit");
    assert!(i.get("body.x") > 40.0);
    let i = Inst::new(&fmu, None);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 0.7), OK);
    assert_eq!(
        i.step(0.7, 0.900_000_000_000_000_1),
        OK,
        "an irregular last step within tolerance"
    );
}

#[test]
fn two_threads_give_bit_identical_results() {
    let fmu = Fmu::load();
    let one = |d4: f64| {
        let i = Inst::running(&fmu, ("damper.front.d4", d4), 1e-3, 1.6);
        i.objectives().map(f64::to_bits)
    };
    let serial = [one(0.7), one(1.3)];
    let fmu_ref = &fmu;
    let parallel = std::thread::scope(|s| {
        let a = s.spawn(move || {
            let i = Inst::new(fmu_ref, None);
            assert_eq!(i.set("damper.front.d4", 0.7), OK);
            i.init(Some(1.6));
            i.run(1e-3, 1.6);
            i.objectives().map(f64::to_bits)
        });
        let b = s.spawn(move || {
            let i = Inst::new(fmu_ref, None);
            assert_eq!(i.set("damper.front.d4", 1.3), OK);
            i.init(Some(1.6));
            i.run(1e-3, 1.6);
            i.objectives().map(f64::to_bits)
        });
        [a.join().unwrap(), b.join().unwrap()]
    });
    assert_eq!(serial, parallel);
    assert_ne!(serial[0], serial[1]);
}

#[test]
fn reset_restores_a_fresh_instance() {
    let fmu = Fmu::load();
    let i = Inst::running(&fmu, ("vehicle.v0", 20.0), 0.01, 1.6);
    assert_eq!(i.call("fmi2Reset"), OK);
    assert_eq!(
        i.call("fmi2Terminate"),
        ERROR,
        "reset leads to instantiated"
    );
    assert_eq!(i.call("fmi2Reset"), OK);
    i.init(Some(1.6));
    assert_eq!(
        i.get("vehicle.v0"),
        25.0,
        "parameters back to their start values"
    );
    assert_eq!(i.get("time"), 0.0);
    i.run(0.01, 1.6);
    let fresh = Inst::new(&fmu, None);
    fresh.init(Some(1.6));
    fresh.run(0.01, 1.6);
    assert_eq!(
        i.objectives().map(f64::to_bits),
        fresh.objectives().map(f64::to_bits)
    );
    let mut n = [0];
    let get_int = f!(fmu, "fmi2GetInteger", GetIntFn);
    unsafe { get_int(i.c, &vr("solver.rhs_evaluations"), 1, n.as_mut_ptr()) };
    let mut m = [0];
    unsafe { get_int(fresh.c, &vr("solver.rhs_evaluations"), 1, m.as_mut_ptr()) };
    assert_eq!(n, m, "solver memory is reset too");
}

/// Steps an instance standing at 0.3 s on to 1.6 s in 0.01 s steps.
fn finish_run(i: &Inst) {
    for k in 30..160 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
    }
}

#[test]
fn snapshots_restore_exactly() {
    let fmu = Fmu::load();
    let i = Inst::running(&fmu, ("damper.rear.d2", 1.2), 0.01, 0.3);
    let s = i.get_state();
    let bytes = i.serialize(s);
    finish_run(&i);
    let first = i.objectives();
    assert_eq!(
        unsafe { f!(fmu, "fmi2SetFMUstate", SetStateFn)(i.c, s) },
        OK
    );
    assert_eq!(i.get("time"), 0.3);
    finish_run(&i);
    assert_eq!(
        first.map(f64::to_bits),
        i.objectives().map(f64::to_bits),
        "get, step, set, step gives the same"
    );
    // Into a fresh, uninitialised instance (as fmpy's simulate_fmu(fmu_state=...) does).
    let fresh = Inst::new(&fmu, None);
    fresh.restore(&bytes);
    assert_eq!(fresh.get("damper.rear.d2"), 1.2);
    finish_run(&fresh);
    assert_eq!(
        first.map(f64::to_bits),
        fresh.objectives().map(f64::to_bits)
    );
    // Foreign or broken states are refused.
    let deser = f!(fmu, "fmi2DeSerializeFMUstate", DeserFn);
    let mut s3: *mut c_void = ptr::null_mut();
    let other = Inst::new(&fmu, None);
    assert_eq!(
        unsafe {
            deser(
                other.c,
                bytes.as_ptr() as *const c_char,
                bytes.len() - 8,
                &mut s3,
            )
        },
        ERROR
    );
    let other = Inst::new(&fmu, None);
    let mut wrong = bytes.clone();
    wrong[20] ^= 0xff;
    assert_eq!(
        unsafe {
            deser(
                other.c,
                wrong.as_ptr() as *const c_char,
                wrong.len(),
                &mut s3,
            )
        },
        ERROR,
        "GUID mismatch"
    );
    let mut short = vec![0u8; bytes.len() - 1];
    assert_eq!(
        unsafe {
            f!(fmu, "fmi2SerializeFMUstate", SerFn)(
                i.c,
                s,
                short.as_mut_ptr() as *mut c_char,
                short.len(),
            )
        },
        ERROR,
        "short buffer"
    );
    let other = Inst::new(&fmu, None);
    let mut junk = 0u64;
    assert_eq!(
        unsafe {
            f!(fmu, "fmi2SetFMUstate", SetStateFn)(other.c, &mut junk as *mut u64 as *mut c_void)
        },
        ERROR,
        "foreign pointer"
    );
}

/// Child half of the cross-process test: restores the snapshot named by the environment and
/// prints the objectives' bits. Ignored, so that it is not reported as a test of its own:
/// `snapshot_restores_in_another_process` runs it with `--ignored`.
#[test]
#[ignore = "the child half of snapshot_restores_in_another_process"]
fn child_restore_from_file() {
    let Ok(path) = std::env::var("ORCA_SNAPSHOT_FILE") else {
        return;
    };
    let bytes = std::fs::read(path).unwrap();
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    i.restore(&bytes);
    finish_run(&i);
    println!("OBJECTIVES {:?}", i.objectives().map(f64::to_bits));
}

#[test]
fn snapshot_restores_in_another_process() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    i.init(Some(1.6));
    i.run(0.01, 0.3);
    let s = i.get_state();
    let bytes = i.serialize(s);
    finish_run(&i);
    let expect = format!("OBJECTIVES {:?}", i.objectives().map(f64::to_bits));
    let file = std::env::temp_dir().join(format!("orca-xproc-{}.bin", std::process::id()));
    std::fs::write(&file, &bytes).unwrap();
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "child_restore_from_file",
            "--ignored",
            "--nocapture",
            "--test-threads",
            "1",
        ])
        .env("ORCA_SNAPSHOT_FILE", &file)
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&file);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "child failed: {stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains(&expect),
        "child printed {stdout}, expected {expect}"
    );
}

#[test]
fn bad_values_are_rejected_and_the_old_value_kept() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    // Values accepted first (none of them a start value), then bad ones refused: each
    // variable must keep the value accepted before (issue 42 item 13: read after a good set
    // only, and road.height and road.profile never read back).
    assert_eq!(i.set("vehicle.mass_body", 1200.0), OK);
    assert_eq!(i.set("road.height", 0.12), OK);
    assert_eq!(i.set_int("road.profile", 2), OK);
    for bad in [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        -1.0,
    ] {
        assert_eq!(i.set("vehicle.mass_body", bad), DISCARD, "{bad}");
        let last = i.messages().last().unwrap().clone();
        assert!(
            last.contains("vehicle.mass_body") && last.contains(&format!("{bad}")),
            "{last}"
        );
    }
    assert_eq!(i.set("road.height", 0.6), DISCARD, "just above max");
    assert_eq!(i.set_int("road.profile", 5), DISCARD);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    // Read back from the same instance (values can be read from initialisation on).
    assert_eq!(
        i.get("vehicle.mass_body"),
        1200.0,
        "old value kept after each rejection"
    );
    assert_eq!(i.get("road.height"), 0.12, "old value kept");
    assert_eq!(i.get_int("road.profile"), 2, "old value kept");
    assert_eq!(i.call("fmi2ExitInitializationMode"), OK);
    // In step mode: outputs, parameters and time cannot be set; inputs can.
    assert_eq!(i.set("driver.torque_front", 100.0), OK);
    assert_eq!(i.set("driver.torque_front", f64::NAN), DISCARD);
    assert_eq!(i.get("driver.torque_front"), 100.0);
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    assert_eq!(j.set("body.pitch", 0.1), ERROR);
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    assert_eq!(
        j.set("vehicle.v0", 20.0),
        ERROR,
        "fixed parameter after initialisation"
    );
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    assert_eq!(j.set("time", 0.1), ERROR);
    // Unknown and wrongly typed value references.
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    let mut v = 0.0;
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetReal", GetRealFn)(j.c, &100_000, 1, &mut v) },
        ERROR
    );
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    let mut n = 0;
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetInteger", GetIntFn)(j.c, &vr("body.pitch"), 1, &mut n) },
        ERROR,
        "a Real VR is not an Integer"
    );
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetReal", GetRealFn)(j.c, ptr::null(), 0, ptr::null_mut()) },
        OK,
        "nvr = 0 with NULL arrays"
    );
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetReal", GetRealFn)(j.c, ptr::null(), 2, ptr::null_mut()) },
        ERROR
    );
    let j = Inst::new(&fmu, None);
    j.init(Some(1.6));
    let mut sv: *const c_char = ptr::null();
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetString", GetStringFn)(j.c, ptr::null(), 0, &mut sv) },
        OK
    );
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetString", GetStringFn)(j.c, &0, 1, &mut sv) },
        ERROR
    );
}

#[test]
fn meaningless_parameters_fail_initialisation_with_names() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set("vehicle.l1", 3.0), OK);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    assert_eq!(i.call("fmi2ExitInitializationMode"), ERROR);
    assert!(i.messages().last().unwrap().contains("vehicle.l1"));
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set("road.height", 0.4), OK);
    assert_eq!(i.set("road.length", 0.8), OK);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    assert_eq!(i.call("fmi2ExitInitializationMode"), ERROR);
    assert!(i.messages().last().unwrap().contains("contact search"));
}

#[test]
fn solver_failure_is_a_discard_with_finite_outputs() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    assert_eq!(i.set("solver.h_min", 1e-3), OK);
    i.init(Some(1.6));
    let mut t = 0.0;
    let status = loop {
        let s = i.step(t, 0.01);
        if s != OK {
            break s;
        }
        t += 0.01;
    };
    assert_eq!(status, DISCARD);
    let mut last = 0.0;
    assert_eq!(
        unsafe { f!(fmu, "fmi2GetRealStatus", RealStatusFn)(i.c, 2, &mut last) },
        OK
    );
    assert!(
        last >= t && last < t + 0.01,
        "last successful time {last} within the failed step from {t}"
    );
    for n in [
        "body.pitch",
        "seat.az",
        "tyre.front.Fz",
        "objective.peak_az",
    ] {
        assert!(i.get(n).is_finite(), "{n}");
    }
}

#[test]
fn logging_categories_and_special_characters() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    let dbg = f!(fmu, "fmi2SetDebugLogging", DebugFn);
    assert_eq!(unsafe { dbg(i.c, 1, 0, ptr::null()) }, OK);
    let cats = [
        CString::new("logStatusDiscard").unwrap(),
        CString::new("logAll").unwrap(),
    ];
    let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { dbg(i.c, 0, 2, ptrs.as_ptr()) }, OK);
    assert_eq!(i.set("vehicle.mass_body", f64::NAN), DISCARD);
    let n_before = i.messages().len();
    let odd = CString::new("%s%n#x").unwrap();
    assert_eq!(unsafe { dbg(i.c, 1, 1, &odd.as_ptr()) }, ERROR);
    let lines = i.log.lines.lock().unwrap();
    let last = lines.last().unwrap();
    assert_eq!(last.3, "%s", "the text is passed through a %s format");
    assert!(last.4.contains("%s%n##x"), "{}", last.4);
    assert!(
        lines.iter().take(n_before).all(|l| !l.4.contains("NaN")),
        "discard logging was switched off"
    );
}
