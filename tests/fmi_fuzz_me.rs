//! Randomised misuse of the Model Exchange interface through the C ABI: seeded sequences of
//! FMI 2.0 calls (50,000 per run; ORCA_FUZZ_ME_CALLS and ORCA_FUZZ_SEED override) with random
//! arguments (NaN, infinite and huge times and states, wrong array lengths, values outside
//! the variables' ranges) in random states. A model of the standard's Model Exchange state
//! machine, transcribed here independently of the FMU, predicts which calls are illegal:
//! they must return fmi2Error and log "illegal call sequence"; every fmi2Error must be
//! logged; every value read with fmi2OK must be finite; and at intervals the instance is
//! reset and a legal integration (fixed-step RK4 with the time events) must reproduce the
//! reference objectives bit for bit.

mod common;

use common::*;
use std::collections::VecDeque;

/// The standard's Model Exchange table (FMI 2.0 section 3.2.3) for I IM EM CT T E.
const TABLE: StateTable<St> = StateTable {
    states: &[St::I, St::Im, St::Em, St::Ct, St::T, St::E],
    rows: &[
        (&["setup", "enter"], "x....."),
        (&["exit"], ".x...."),
        (&["terminate"], "..xx.."),
        (&["reset", "debug", "state"], "xxxxxx"),
        (&["get", "indicators", "states"], ".xxxxx"),
        (&["set"], "xxxx.."),
        (&["event_mode", "set_time"], "..xx.."),
        (&["new_discrete", "continuous_mode"], "..x..."),
        (&["completed", "set_states"], "...x.."),
        (&["derivatives"], "..xxxx"),
        (&["nominals"], "x.xxxx"),
    ],
};

/// A random real of the kinds that break things: small, signed, NaN, infinite, huge, zero.
fn real(rng: &mut Rng) -> f64 {
    let r = (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
    rng.pick(&[
        r,
        -r,
        10.0 * r,
        f64::NAN,
        f64::INFINITY,
        1e300,
        0.0,
        r * 1e-3,
    ])
}

type SetStatesFn = unsafe extern "C" fn(Comp, *const f64, usize) -> i32;
type ArrayFn = unsafe extern "C" fn(Comp, *mut f64, usize) -> i32;
type SetTimeFn = unsafe extern "C" fn(Comp, f64) -> i32;
type NewDiscreteFn = unsafe extern "C" fn(Comp, *mut fmi_sys::fmi2::EventInfo) -> i32;
type CompletedFn = unsafe extern "C" fn(Comp, i32, *mut i32, *mut i32) -> i32;

const OK: i32 = 0;
const ERROR: i32 = 3;
const NX: usize = 16;
const NZ: usize = 36;

/// A legal run: initialise, then RK4 with 0.1 ms steps to 0.05 s, stopping at the time
/// events; returns (samples, peak pitch, std a_z).
fn legal_run(i: &Inst) -> (f64, f64, f64) {
    let fmu = i.fmu;
    i.init(Some(1.6));
    let nds = f!(fmu, "fmi2NewDiscreteStates", NewDiscreteFn);
    let set_time = f!(fmu, "fmi2SetTime", SetTimeFn);
    let set_x = f!(fmu, "fmi2SetContinuousStates", SetStatesFn);
    let get_x = f!(fmu, "fmi2GetContinuousStates", ArrayFn);
    let der = f!(fmu, "fmi2GetDerivatives", ArrayFn);
    let mut e = fmi_sys::fmi2::EventInfo::default();
    unsafe {
        assert_eq!(nds(i.c, &mut e), OK);
        assert_eq!(i.call("fmi2EnterContinuousTimeMode"), OK);
        let mut x = [0.0; NX];
        assert_eq!(get_x(i.c, x.as_mut_ptr(), NX), OK);
        let f = |t: f64, x: &[f64; NX]| -> [f64; NX] {
            let mut d = [0.0; NX];
            assert_eq!(set_time(i.c, t), OK);
            assert_eq!(set_x(i.c, x.as_ptr(), NX), OK);
            assert_eq!(der(i.c, d.as_mut_ptr(), NX), OK);
            d
        };
        let mut t = 0.0;
        let h: f64 = 1e-4;
        while t < 0.05 - 1e-12 {
            let step = h.min(e.next_event_time - t);
            let k1 = f(t, &x);
            let ax = |k: &[f64; NX], c: f64| std::array::from_fn::<f64, NX, _>(|j| x[j] + c * k[j]);
            let k2 = f(t + step / 2.0, &ax(&k1, step / 2.0));
            let k3 = f(t + step / 2.0, &ax(&k2, step / 2.0));
            let k4 = f(t + step, &ax(&k3, step));
            for j in 0..NX {
                x[j] += step / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            t += step;
            assert_eq!(set_time(i.c, t), OK);
            assert_eq!(set_x(i.c, x.as_ptr(), NX), OK);
            if (t - e.next_event_time).abs() < 1e-12 {
                assert_eq!(i.call("fmi2EnterEventMode"), OK);
                assert_eq!(nds(i.c, &mut e), OK);
                assert_eq!(i.call("fmi2EnterContinuousTimeMode"), OK);
            }
        }
    }
    let samples = {
        let mut n = 0;
        let get = f!(fmu, "fmi2GetInteger", GetIntFn);
        let vr = vr("objective.samples");
        assert_eq!(unsafe { get(i.c, &vr, 1, &mut n) }, OK);
        f64::from(n)
    };
    (
        samples,
        i.get("objective.peak_pitch"),
        i.get("objective.std_az"),
    )
}

#[test]
fn model_exchange_misuse_is_refused_and_a_legal_run_recovers() {
    let calls: u64 = env_or("ORCA_FUZZ_ME_CALLS", 50_000);
    let seed: u64 = env_or("ORCA_FUZZ_SEED", 0x05ee_d0fe);
    let fmu = Fmu::load();
    let reference = legal_run(&Inst::model_exchange(&fmu));
    assert_eq!(
        reference.0, 51.0,
        "a sample per millisecond and one at the start"
    );
    let i = Inst::model_exchange(&fmu);
    let mut rng = Rng(seed.wrapping_mul(2).wrapping_add(1));
    let mut state = St::I;
    let mut history: VecDeque<String> = VecDeque::new();
    let mut recoveries = 0;
    // Calls made in each state, and how many were legal and completed without an error.
    let mut visits = std::collections::BTreeMap::<String, (u64, u64)>::new();
    let real_vrs: Vec<u32> = orca_rally_car::variables::VARIABLES
        .iter()
        .filter(|v| v.base == orca_rally_car::fmi::vars::BaseType::Real)
        .map(|v| v.vr)
        .collect();
    let set_time = f!(fmu, "fmi2SetTime", SetTimeFn);
    let set_x = f!(fmu, "fmi2SetContinuousStates", SetStatesFn);
    let get_x = f!(fmu, "fmi2GetContinuousStates", ArrayFn);
    let der = f!(fmu, "fmi2GetDerivatives", ArrayFn);
    let ind = f!(fmu, "fmi2GetEventIndicators", ArrayFn);
    let nom = f!(fmu, "fmi2GetNominalsOfContinuousStates", ArrayFn);
    let nds = f!(fmu, "fmi2NewDiscreteStates", NewDiscreteFn);
    let completed = f!(fmu, "fmi2CompletedIntegratorStep", CompletedFn);
    let get_real = f!(fmu, "fmi2GetReal", GetRealFn);
    let set_real = f!(fmu, "fmi2SetReal", SetRealFn);
    for n in 0..calls {
        if n > 0 && n % 2000 == 0 {
            assert_eq!(i.call("fmi2Reset"), OK, "reset from {state:?}");
            assert_eq!(legal_run(&i), reference, "the legal run after {n} calls");
            assert_eq!(i.call("fmi2Reset"), OK);
            state = St::I;
            recoveries += 1;
        }
        // Bias towards the deep states.
        let op = match (state, rng.below(4)) {
            (St::E, 0 | 1) => "reset",
            (St::I, 0) => "enter",
            (St::Im, 0) => "exit",
            (St::Em, 0) => rng.pick(&["continuous_mode", "continuous_mode", "terminate"]),
            (St::Ct, 0) => rng.pick(&["set_states", "derivatives", "indicators", "completed"]),
            _ => rng.pick(&[
                "setup",
                "enter",
                "exit",
                "terminate",
                "reset",
                "get",
                "set",
                "event_mode",
                "new_discrete",
                "continuous_mode",
                "completed",
                "set_time",
                "set_states",
                "derivatives",
                "indicators",
                "states",
                "nominals",
            ]),
        };
        let logs_before = i.log.lines.lock().unwrap().len();
        let mut finite_out: Vec<f64> = Vec::new();
        let len = rng.pick(&[NX, NX, NX, 0, 15, 17]);
        let status = unsafe {
            match op {
                "setup" => i.setup(rng.pick(&[None, Some(1.6)])),
                "enter" => i.call("fmi2EnterInitializationMode"),
                "exit" => i.call("fmi2ExitInitializationMode"),
                "terminate" => i.call("fmi2Terminate"),
                "reset" => i.call("fmi2Reset"),
                "event_mode" => i.call("fmi2EnterEventMode"),
                "continuous_mode" => i.call("fmi2EnterContinuousTimeMode"),
                "new_discrete" => {
                    let mut e = fmi_sys::fmi2::EventInfo::default();
                    let s = nds(i.c, &mut e);
                    if s == OK && e.next_event_time_defined != 0 {
                        finite_out.push(e.next_event_time);
                    }
                    s
                }
                "completed" => {
                    let (mut a, mut b) = (0, 0);
                    completed(i.c, 1, &mut a, &mut b)
                }
                "set_time" => {
                    let r = real(&mut rng).abs() * 0.1;
                    set_time(i.c, rng.pick(&[r, 0.01, f64::NAN]))
                }
                "set_states" => {
                    let mut x = [0.0; NX];
                    let _ = get_x(i.c, x.as_mut_ptr(), NX);
                    let k = rng.below(NX as u64) as usize;
                    x[k] += real(&mut rng);
                    set_x(i.c, x.as_ptr(), len.min(NX))
                }
                "derivatives" | "indicators" | "states" | "nominals" => {
                    let (f, n) = match op {
                        "derivatives" => (der, NX),
                        "indicators" => (ind, NZ),
                        "states" => (get_x, NX),
                        _ => (nom, NX),
                    };
                    let asked = if len == NX { n } else { len };
                    let mut out = vec![0.0; asked.max(1)];
                    let s = f(i.c, out.as_mut_ptr(), asked);
                    if s == OK {
                        finite_out.extend(&out[..asked]);
                    }
                    s
                }
                "get" => {
                    let vrs: Vec<u32> = (0..4).map(|_| rng.pick(&real_vrs)).collect();
                    let mut out = [0.0; 4];
                    let s = get_real(i.c, vrs.as_ptr(), 4, out.as_mut_ptr());
                    if s == OK {
                        finite_out.extend(out);
                    }
                    s
                }
                "set" => {
                    let vr = rng.pick(&real_vrs);
                    let v = real(&mut rng);
                    set_real(i.c, &vr, 1, &v)
                }
                _ => unreachable!(),
            }
        };
        history.push_back(format!("{op} -> {status} (model {state:?})"));
        if history.len() > 40 {
            history.pop_front();
        }
        let fail = |what: String| -> ! {
            panic!(
                "after {n} calls (seed {seed}): {what}\n{}",
                Vec::from(history.clone()).join("\n")
            )
        };
        let last = i
            .log
            .lines
            .lock()
            .unwrap()
            .last()
            .map(|l| l.4.clone())
            .unwrap_or_default();
        let was_legal = TABLE.legal(op, &state);
        let v = visits.entry(format!("{state:?}")).or_default();
        v.0 += 1;
        v.1 += u64::from(was_legal && status != ERROR);
        if !was_legal && (status != ERROR || !last.contains("illegal call sequence")) {
            fail(format!("illegal {op} in {state:?} gave {status}: {last}"));
        }
        if status == ERROR && i.log.lines.lock().unwrap().len() == logs_before {
            fail(format!("{op} returned fmi2Error without a message"));
        }
        if finite_out.iter().any(|v| !v.is_finite()) {
            fail(format!("{op} returned a non-finite value with fmi2OK"));
        }
        state = if status == ERROR {
            St::E
        } else {
            match (op, state) {
                ("enter", _) => St::Im,
                ("exit", _) => St::Em,
                ("terminate", _) => St::T,
                ("reset", _) => St::I,
                ("event_mode", _) => St::Em,
                ("continuous_mode", _) => St::Ct,
                (_, s) => s,
            }
        };
    }
    assert!(recoveries >= calls / 2000 - 1);
    eprintln!("calls per state (legal and completed): {visits:?}");
    for s in ["I", "Im", "Em", "Ct", "T", "E"] {
        let (made, good) = visits.get(s).copied().unwrap_or_default();
        assert!(
            made >= calls / 400 && good > 0,
            "state {s}: {made} calls, {good} completed"
        );
    }
}
