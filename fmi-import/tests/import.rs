//! End-to-end checks of the importer on the oscillator test FMU in both standards: the
//! results against the closed-form step response of a damped oscillator, FMI 2.0 against
//! FMI 3.0 bit for bit, every value type, the model's own termination, and refusals.

use fmi_import::testing::{oscillator_fmu, oscillator_library, write_fmu, OSCILLATOR_FMI3_XML};
use fmi_import::{
    Causality, FmiVersion, Fmu, FmuError, Initial, StepOutcome, VarType, Variability,
};

/// x(t) of x'' = k (1 - x) - c x', x(0) = x'(0) = 0, underdamped.
fn exact(k: f64, c: f64, t: f64) -> f64 {
    let w = k.sqrt();
    let z = c / (2.0 * w);
    let wd = w * (1.0 - z * z).sqrt();
    1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin())
}

fn run(fmu: &Fmu, k: f64, c: f64, stop: f64, h: f64) -> (Vec<f64>, StepOutcome, Vec<f64>) {
    let md = &fmu.description;
    let vr = |n: &str| md.variable(n).unwrap().value_reference;
    let mut inst = fmu.instantiate("test", false).unwrap();
    inst.setup_experiment(None, 0.0, Some(stop)).unwrap();
    inst.set_real(&[vr("k"), vr("c")], &[k, c]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let n = (stop / h).round() as usize;
    let mut xs = Vec::new();
    let mut outcome = StepOutcome::Completed;
    for i in 0..n {
        outcome = inst.do_step(i as f64 * h, h).unwrap();
        let mut x = [0.0];
        inst.get_real(&[vr("x")], &mut x).unwrap();
        xs.push(x[0]);
        if outcome != StepOutcome::Completed {
            break;
        }
    }
    let mut end = [0.0; 3];
    inst.get_real(&[vr("v"), vr("peak"), vr("iae")], &mut end)
        .unwrap();
    inst.terminate().unwrap();
    (xs, outcome, end.to_vec())
}

#[test]
fn both_versions_follow_the_closed_form_response_and_agree_bit_for_bit() {
    let f2 = Fmu::open(&oscillator_fmu(FmiVersion::V2).unwrap()).unwrap();
    let f3 = Fmu::open(&oscillator_fmu(FmiVersion::V3).unwrap()).unwrap();
    let (k, c, h) = (9.0, 1.2, 0.01);
    let (x2, o2, e2) = run(&f2, k, c, 3.0, h);
    let (x3, o3, e3) = run(&f3, k, c, 3.0, h);
    assert_eq!((o2, o3), (StepOutcome::Completed, StepOutcome::Completed));
    assert_eq!(x2, x3);
    assert_eq!(e2, e3);
    for (i, x) in x3.iter().enumerate() {
        let t = (i + 1) as f64 * h;
        assert!(
            (x - exact(k, c, t)).abs() < 1e-9,
            "t = {t}: {x} against {}",
            exact(k, c, t)
        );
    }
    // The peak of an underdamped step response: 1 + exp(-z pi / sqrt(1 - z^2)).
    let z = c / (2.0 * k.sqrt());
    let peak = 1.0 + (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp();
    assert!((e3[1] - peak).abs() < 1e-6, "peak {} against {peak}", e3[1]);
}

#[test]
fn descriptions_are_typed_in_both_versions() {
    for v in [FmiVersion::V2, FmiVersion::V3] {
        let fmu = Fmu::open(&oscillator_fmu(v).unwrap()).unwrap();
        let md = &fmu.description;
        assert_eq!(md.version, v);
        assert_eq!(md.guid, "{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}");
        let k = md.variable("k").unwrap();
        assert_eq!(
            (
                k.var_type,
                k.causality,
                k.variability,
                k.start,
                k.min,
                k.max
            ),
            (
                VarType::Real,
                Causality::Parameter,
                Variability::Fixed,
                Some(4.0),
                Some(0.5),
                Some(20.0)
            )
        );
        assert_eq!(k.unit.as_deref(), Some("N/m"));
        let x = md.variable("x").unwrap();
        assert_eq!(
            (x.causality, x.initial),
            (Causality::Output, Some(Initial::Exact))
        );
        assert_eq!(x.declared_type.as_deref(), Some("Position"));
        assert_eq!(
            x.unit.as_deref(),
            Some("m"),
            "unit inherited from the declared type"
        );
        assert_eq!(md.display(x).unit, "mm");
        assert_eq!(md.variable("n_sub").unwrap().var_type, VarType::Integer);
        assert_eq!(md.variable("damped").unwrap().start, Some(1.0));
        let label = md.variable("label").unwrap();
        assert_eq!(
            (label.var_type, label.start_text.as_deref()),
            (VarType::String, Some("osc"))
        );
        assert_eq!(
            md.variable("time").unwrap().causality,
            Causality::Independent
        );
        let outputs: Vec<&str> = md
            .model_structure
            .outputs
            .iter()
            .map(|u| md.variables[u.variable].name.as_str())
            .collect();
        assert_eq!(outputs, ["x", "v", "peak", "iae"]);
        assert_eq!(md.default_experiment.stop_time, Some(5.0));
        assert!(md.can_handle_variable_step);
    }
}

#[test]
fn every_value_type_round_trips_and_the_model_may_end_itself() {
    for v in [FmiVersion::V2, FmiVersion::V3] {
        let fmu = Fmu::open(&oscillator_fmu(v).unwrap()).unwrap();
        let md = &fmu.description;
        let vr = |n: &str| md.variable(n).unwrap().value_reference;
        let mut inst = fmu.instantiate("types", false).unwrap();
        assert_eq!(inst.version(), v);
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.set_integer(&[vr("n_sub")], &[3]).unwrap();
        inst.set_boolean(&[vr("damped")], &[false]).unwrap();
        inst.set_string(&[vr("label")], &["räder"]).unwrap();
        inst.set_real(&[vr("terminate_at")], &[0.25]).unwrap();
        let (mut n, mut b) = ([0], [true]);
        inst.get_integer(&[vr("n_sub")], &mut n).unwrap();
        inst.get_boolean(&[vr("damped")], &mut b).unwrap();
        assert_eq!((n[0], b[0]), (3, false));
        assert_eq!(inst.get_string(&[vr("label")]).unwrap(), ["räder"]);
        assert!(
            inst.log_lines().iter().any(|l| l.contains("räder")),
            "{:?}",
            inst.log_lines()
        );
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        assert_eq!(inst.do_step(0.0, 0.1).unwrap(), StepOutcome::Completed);
        assert_eq!(inst.do_step(0.1, 0.1).unwrap(), StepOutcome::Completed);
        match inst.do_step(0.2, 0.1).unwrap() {
            StepOutcome::Terminated(t) => assert!((t - 0.25).abs() < 1e-12, "{t}"),
            other => panic!("{v}: {other:?}"),
        }
        assert!(inst.terminated());
        // Undamped: x = 1 - cos(2 t) with k = 4.
        let mut x = [0.0];
        inst.get_real(&[vr("x")], &mut x).unwrap();
        assert!((x[0] - (1.0 - (0.5f64).cos())).abs() < 1e-7, "{}", x[0]);
        // A refused value is an error naming the call, with the FMU's message.
        let err = inst
            .set_real(&[vr("k")], &[f64::NAN])
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("SetReal") || err.contains("SetFloat64"),
            "{err}"
        );
        assert!(err.contains("value out of range"), "{err}");
    }
}

#[test]
fn instances_are_send_and_run_on_other_threads() {
    fn is_send<T: Send>() {}
    is_send::<fmi_import::Instance>();
    let fmu = std::sync::Arc::new(Fmu::open(&oscillator_fmu(FmiVersion::V3).unwrap()).unwrap());
    let handles: Vec<_> = (0..4)
        .map(|i| {
            let fmu = fmu.clone();
            std::thread::spawn(move || run(&fmu, 2.0 + i as f64, 0.5, 1.0, 0.01).2[1])
        })
        .collect();
    let peaks: Vec<f64> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for (i, p) in peaks.iter().enumerate() {
        let (k, c) = (2.0 + i as f64, 0.5);
        assert!((p - run(&fmu, k, c, 1.0, 0.01).2[1]).abs() == 0.0);
    }
}

#[test]
fn refusals_name_their_cause() {
    let dir = std::env::temp_dir().join(format!("fmi-import-refusals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A wrong instantiation token.
    let wrong = dir.join("token.fmu");
    let xml = OSCILLATOR_FMI3_XML.replace("{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}", "{0}");
    write_fmu(&wrong, FmiVersion::V3, &xml, &oscillator_library()).unwrap();
    let fmu = Fmu::open(&wrong).unwrap();
    let err = fmu
        .instantiate("x", false)
        .err()
        .expect("a wrong token is refused");
    assert!(matches!(err, FmuError::GuidMismatch { .. }), "{err}");
    // A library lacking the FMI functions.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .into_iter()
    .map(std::path::PathBuf::from)
    .find(|p| p.exists())
    .expect("libm");
    let lacking = dir.join("lacking.fmu");
    write_fmu(&lacking, FmiVersion::V3, OSCILLATOR_FMI3_XML, &libm).unwrap();
    match Fmu::open(&lacking) {
        Err(FmuError::MissingFunction { name, .. }) => assert_eq!(name, "fmi3GetVersion"),
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("a library without FMI functions was accepted"),
    }
    // An FMI 3.0 description whose binary sits under the FMI 2.0 platform name.
    let misplaced = dir.join("misplaced.fmu");
    write_fmu(
        &misplaced,
        FmiVersion::V2,
        OSCILLATOR_FMI3_XML,
        &oscillator_library(),
    )
    .unwrap();
    let err = Fmu::open(&misplaced).err().expect("no x86_64-linux binary");
    assert!(err.to_string().contains("x86_64-linux"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn mutated_fmi3_descriptions_never_panic() {
    use fmi_import::testing::Mutator;
    use fmi_import::ModelDescription;
    use std::time::{Duration, Instant};
    let mut m = Mutator::new(3);
    let (mut slowest, mut refused, mut accepted) = (Duration::ZERO, 0, 0);
    for case in 0..50_000 {
        let bytes = m.mutate(OSCILLATOR_FMI3_XML.as_bytes());
        let text = String::from_utf8_lossy(&bytes);
        let t = Instant::now();
        let r = std::panic::catch_unwind(|| ModelDescription::parse(&text));
        slowest = slowest.max(t.elapsed());
        match r {
            Ok(Err(_)) => refused += 1,
            Ok(Ok(md)) => {
                accepted += 1;
                // Whatever is accepted is consistent: every structure entry names a variable.
                for u in md
                    .model_structure
                    .outputs
                    .iter()
                    .chain(&md.model_structure.initial_unknowns)
                {
                    assert!(u.variable < md.variables.len(), "case {case}");
                }
            }
            Err(_) => panic!("case {case} panicked: {text}"),
        }
    }
    assert!(
        refused > 10_000 && accepted > 1_000,
        "{refused} refused, {accepted} accepted"
    );
    // Bounded by the case count; the slowest case is reported, not asserted.
    eprintln!("50000 cases; slowest {slowest:?}");
}
