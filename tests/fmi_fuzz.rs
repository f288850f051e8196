//! Randomised misuse of the shared library through the C ABI: long seeded sequences of FMI
//! calls with random arguments in random states (100,000 calls per run by default;
//! ORCA_FUZZ_CALLS and ORCA_FUZZ_SEED override). A model of the standard's state machine,
//! transcribed here independently, predicts which calls are illegal: those must return
//! fmi2Error with a logged "illegal call sequence"; every fmi2Error must be logged; values
//! read with fmi2OK must be finite; and at intervals the fuzzed instance is reset and a legal
//! run must reproduce the reference result. On failure the seed and the last calls are
//! printed.

mod common;

use common::*;
use std::collections::VecDeque;
use std::ffi::{c_char, c_void, CString};
use std::ptr;

/// The standard's table for the states reachable here (I IM SC SF T E), one row per group.
const TABLE: StateTable<St> = StateTable {
    states: &[St::I, St::Im, St::Sc, St::Sf, St::T, St::E],
    rows: &[
        (&["setup", "enter"], "x....."),
        (&["exit"], ".x...."),
        (&["terminate"], "..xx.."),
        (&["reset", "state", "debug"], "xxxxxx"),
        (&["get", "directional"], ".xxxxx"),
        (&["set", "input_derivatives"], "xxx..."),
        (&["output_derivatives"], "..xxxx"),
        (&["dostep"], "..x..."),
        (&["cancel"], "......"),
        (&["status"], "..xxx."),
    ],
};

struct Fuzz<'a> {
    fmu: &'a Fmu,
    inst: Inst<'a>,
    state: St,
    time: f64,
    snapshots: Vec<(*mut c_void, St, f64)>,
    history: VecDeque<String>,
    seed: u64,
    calls: u64,
    /// Set before a call whose arguments are all valid: if the call is legal in the model
    /// state, fmi2Error is a failure (the FMU refused a correct call).
    well_formed: bool,
    /// Recovery runs checked, and the model states they started from.
    recoveries: u64,
    recovered_from: std::collections::BTreeSet<String>,
}

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

impl<'a> Fuzz<'a> {
    fn fail(&self, what: &str) -> ! {
        let recent: Vec<&String> = self.history.iter().collect();
        panic!(
            "fuzz failure after {} calls (seed {}): {what}\nlast calls:\n{}",
            self.calls,
            self.seed,
            recent
                .iter()
                .map(|s| format!("  {s}"))
                .collect::<Vec<_>>()
                .join("\n")
        );
    }

    fn log_len(&self) -> usize {
        self.inst.log.lines.lock().unwrap().len()
    }

    fn last_log(&self) -> String {
        self.inst
            .log
            .lines
            .lock()
            .unwrap()
            .last()
            .map(|l| l.4.clone())
            .unwrap_or_default()
    }

    /// Checks one call's status against the model and updates the model.
    fn account(
        &mut self,
        op: &str,
        desc: String,
        status: i32,
        logs_before: usize,
        next: impl FnOnce(i32, St) -> St,
    ) {
        self.calls += 1;
        self.history
            .push_back(format!("{desc} -> {status} (model state {:?})", self.state));
        if self.history.len() > 60 {
            self.history.pop_front();
        }
        if !(0..=4).contains(&status) {
            self.fail("status out of range");
        }
        let was_legal = TABLE.legal(op, &self.state);
        if std::mem::take(&mut self.well_formed) && was_legal && status == ERROR {
            self.fail(&format!(
                "legal, well-formed {op} in {:?} returned fmi2Error: {}",
                self.state,
                self.last_log()
            ));
        }
        if !was_legal {
            if status != ERROR {
                self.fail(&format!(
                    "illegal {op} in {:?} returned {status}",
                    self.state
                ));
            }
            if !self.last_log().contains("illegal call sequence") {
                self.fail(&format!(
                    "illegal {op} not logged as such: {}",
                    self.last_log()
                ));
            }
        }
        if status == ERROR && self.log_len() == logs_before {
            self.fail(&format!("{op} returned fmi2Error without a log message"));
        }
        self.state = if status == ERROR {
            St::E
        } else if was_legal {
            next(status, self.state)
        } else {
            self.state
        };
    }

    fn real_vrs(&self) -> Vec<u32> {
        orca_rally_car::variables::REAL_BY_VR
            .iter()
            .enumerate()
            .map(|(vr, _)| vr as u32)
            .collect()
    }

    fn step(&mut self, rng: &mut Rng) {
        // Bias the walk towards the deep states: out of Error by a reset, and through
        // initialisation, more often than uniform choice would.
        let op = match (self.state, rng.below(4)) {
            (St::E, 0 | 1) => 7,
            (St::I, 0 | 1) => rng.pick(&[0, 1, 23, 24, 24]),
            (St::Im, 0) => 2,
            (St::Sc, 0 | 1) => 22,
            _ => rng.below(22),
        };
        self.step_op(rng, op);
    }

    fn step_op(&mut self, rng: &mut Rng, op: u64) {
        let c = self.inst.c;
        let fmu = self.fmu;
        let before = self.log_len();
        match op {
            0 => {
                let stop = rng.pick(&[None, Some(1.6), Some(0.2)]);
                self.well_formed = true;
                let s = self.inst.setup(stop);
                self.account("setup", format!("setup({stop:?})"), s, before, |_, st| st);
                self.time = 0.0;
            }
            1 => {
                self.well_formed = true;
                let s = self.inst.call("fmi2EnterInitializationMode");
                self.account("enter", "enter".into(), s, before, |_, _| St::Im);
            }
            2 => {
                let s = self.inst.call("fmi2ExitInitializationMode");
                self.account("exit", "exit".into(), s, before, |_, _| St::Sc);
                if s == OK {
                    self.time = self.inst.get("time");
                }
            }
            3..=5 => {
                let h = rng.pick(&[1e-4, 1e-3, 1e-3, 0.01, 0.05, 0.1, 0.0, -1.0, f64::NAN]);
                let tc = if rng.below(10) == 0 {
                    self.time + 0.5
                } else {
                    self.time
                };
                // Within every stop time in use (none, 0.2 s, 1.6 s): a correct step.
                // (The FMU's own time is read, not the model's: a snapshot restores its time.)
                self.well_formed =
                    self.state == St::Sc && tc == self.inst.get("time") && h > 0.0 && tc + h <= 0.2;
                let s = self.inst.step(tc, h);
                let mut t_new = self.time;
                self.account(
                    "dostep",
                    format!("dostep({tc}, {h})"),
                    s,
                    before,
                    |st, _| {
                        if st == OK {
                            t_new = tc + h;
                            St::Sc
                        } else if st == DISCARD {
                            St::Sf
                        } else {
                            St::Sc
                        }
                    },
                );
                if s == OK {
                    self.time = t_new;
                } else if s == DISCARD {
                    self.time = self.inst.get("time");
                }
            }
            22 => {
                // A legal step, to get deep into a run.
                let h = rng.pick(&[1e-3, 0.01, 0.05, 0.1]);
                let tc = self.time;
                self.well_formed =
                    self.state == St::Sc && tc == self.inst.get("time") && tc + h <= 0.2;
                let s = self.inst.step(tc, h);
                self.account(
                    "dostep",
                    format!("legal dostep({tc}, {h})"),
                    s,
                    before,
                    |st, _| if st == DISCARD { St::Sf } else { St::Sc },
                );
                self.time = if s == OK {
                    tc + h
                } else {
                    self.inst.get("time")
                };
            }
            24 => {
                // A legal initialisation, sometimes with a floor that will fail a step.
                if rng.below(2) == 0 {
                    self.step_op(rng, 23);
                }
                for op in [0, 1, 2] {
                    if self.state == St::E {
                        break;
                    }
                    self.step_op(rng, op);
                }
            }
            23 => {
                // A step-size floor the bump cannot meet: the way into stepFailed.
                let vr = orca_rally_car::variables::by_name("solver.h_min")
                    .unwrap()
                    .vr;
                let s = unsafe { sym::<SetRealFn>(fmu, "fmi2SetReal")(c, &vr, 1, &1e-3) };
                self.account(
                    "set",
                    "set_real(solver.h_min, 1e-3)".into(),
                    s,
                    before,
                    |_, st| st,
                );
            }
            6 => {
                self.well_formed = true;
                let s = self.inst.call("fmi2Terminate");
                self.account("terminate", "terminate".into(), s, before, |_, _| St::T);
            }
            7 => {
                self.well_formed = true;
                let s = self.inst.call("fmi2Reset");
                self.account("reset", "reset".into(), s, before, |_, _| St::I);
                self.time = 0.0;
            }
            8 | 9 => {
                let vr = if rng.below(20) == 0 {
                    10_000
                } else {
                    rng.below(self.real_vrs().len() as u64) as u32
                };
                let info =
                    orca_rally_car::variables::info(orca_rally_car::fmi::vars::BaseType::Real, vr);
                let base = info.map(|i| i.start).unwrap_or(1.0);
                let mut v = rng.pick(&[
                    base,
                    base * 1.01,
                    f64::NAN,
                    f64::INFINITY,
                    -f64::INFINITY,
                    1e300,
                    -1e300,
                    0.0,
                ]);
                let mut vr = vr;
                if rng.below(6) == 0 {
                    // A step-size floor the bump cannot meet: the way into stepFailed.
                    vr = orca_rally_car::variables::by_name("solver.h_min")
                        .unwrap()
                        .vr;
                    v = 1e-3;
                }
                let s = unsafe { sym::<SetRealFn>(fmu, "fmi2SetReal")(c, &vr, 1, &v) };
                self.account("set", format!("set_real({vr}, {v})"), s, before, |_, st| st);
            }
            10 => {
                let vr = rng.pick(&[0u32, 1, 99]);
                let v = rng.pick(&[0, 1, 2, 3, -1, 4]);
                let s = unsafe { sym::<IntFn>(fmu, "fmi2SetInteger")(c, &vr, 1, &v) };
                self.account(
                    "set",
                    format!("set_integer({vr}, {v})"),
                    s,
                    before,
                    |_, st| st,
                );
            }
            11 => {
                let vr = rng.pick(&[0u32, 5]);
                let v = rng.pick(&[0, 1, 7]);
                let s = unsafe { sym::<IntFn>(fmu, "fmi2SetBoolean")(c, &vr, 1, &v) };
                self.account(
                    "set",
                    format!("set_boolean({vr}, {v})"),
                    s,
                    before,
                    |_, st| st,
                );
            }
            12 | 13 => {
                let n = self.real_vrs().len();
                let mut vrs: Vec<u32> = (0..rng.below(8) + 1)
                    .map(|_| rng.below(n as u64) as u32)
                    .collect();
                if rng.below(30) == 0 {
                    vrs.push(77_777);
                }
                let mut out = vec![f64::NAN; vrs.len()];
                // In Initialization Mode a get may rightly fail: the parameters set so far
                // may not let the initial values be computed.
                self.well_formed = vrs.iter().all(|&v| (v as usize) < n) && self.state != St::Im;
                let s = unsafe {
                    sym::<GetRealFn>(fmu, "fmi2GetReal")(
                        c,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                    )
                };
                if s == OK && !out.iter().all(|v| v.is_finite()) {
                    self.fail(&format!("get_real({vrs:?}) returned OK with {out:?}"));
                }
                self.account("get", format!("get_real({vrs:?})"), s, before, |_, st| st);
            }
            14 => {
                let vr = rng.pick(&[0u32, 1, 2, 3, 4, 1000]);
                let mut out = 0;
                self.well_formed = (vr as usize) < orca_rally_car::variables::INTEGER_BY_VR.len()
                    && self.state != St::Im;
                let s = unsafe { sym::<GetIntFn>(fmu, "fmi2GetInteger")(c, &vr, 1, &mut out) };
                self.account("get", format!("get_integer({vr})"), s, before, |_, st| st);
            }
            15 => {
                let overwrite = !self.snapshots.is_empty() && rng.below(2) == 0;
                let mut p: *mut c_void = if overwrite {
                    self.snapshots[rng.below(self.snapshots.len() as u64) as usize].0
                } else {
                    ptr::null_mut()
                };
                self.well_formed = true;
                let s = unsafe { sym::<GetStateFn>(fmu, "fmi2GetFMUstate")(c, &mut p) };
                let (st0, t0) = (self.state, self.time);
                self.account(
                    "state",
                    format!("get_fmu_state(overwrite={overwrite})"),
                    s,
                    before,
                    |_, st| st,
                );
                if s == OK {
                    if let Some(e) = self.snapshots.iter_mut().find(|e| e.0 == p) {
                        e.1 = st0;
                        e.2 = t0;
                    } else {
                        self.snapshots.push((p, st0, t0));
                    }
                }
            }
            16 => {
                let choice = rng.below(4);
                let (p, st, t) = match choice {
                    0 => (ptr::null_mut(), St::E, 0.0),
                    1 => (0x1234usize as *mut c_void, St::E, 0.0),
                    _ if !self.snapshots.is_empty() => {
                        self.snapshots[rng.below(self.snapshots.len() as u64) as usize]
                    }
                    _ => (ptr::null_mut(), St::E, 0.0),
                };
                // A snapshot of this instance is a correct argument; null or junk is not,
                // and must be refused (with fmi2Error) wherever the call is legal.
                let junk = choice < 2 || self.snapshots.is_empty();
                self.well_formed = !junk;
                let s = unsafe { sym::<SetStateFn>(fmu, "fmi2SetFMUstate")(c, p) };
                if junk && TABLE.legal("state", &self.state) && s != ERROR {
                    self.fail(&format!(
                        "set_fmu_state({p:?}) accepted a junk pointer: {s}"
                    ));
                }
                self.account(
                    "state",
                    format!("set_fmu_state({p:?})"),
                    s,
                    before,
                    |_, _| st,
                );
                if s == OK {
                    self.time = t;
                }
            }
            17 => {
                if self.snapshots.is_empty() {
                    return;
                }
                let k = rng.below(self.snapshots.len() as u64) as usize;
                let mut p = self.snapshots[k].0;
                self.well_formed = true;
                let s = unsafe { sym::<FreeStateFn>(fmu, "fmi2FreeFMUstate")(c, &mut p) };
                self.account("state", "free_fmu_state".into(), s, before, |_, st| st);
                if s == OK {
                    if !p.is_null() {
                        self.fail("FreeFMUstate did not clear the pointer");
                    }
                    self.snapshots.remove(k);
                }
            }
            18 => {
                if self.snapshots.is_empty() {
                    return;
                }
                let (p, st, t) = self.snapshots[rng.below(self.snapshots.len() as u64) as usize];
                let mut size = 0usize;
                let s =
                    unsafe { sym::<SizeFn>(fmu, "fmi2SerializedFMUstateSize")(c, p, &mut size) };
                self.account("state", "serialized_size".into(), s, before, |_, st| st);
                if s != OK {
                    return;
                }
                let mut buf = vec![0u8; size];
                let before = self.log_len();
                let s = unsafe {
                    sym::<SerFn>(fmu, "fmi2SerializeFMUstate")(
                        c,
                        p,
                        buf.as_mut_ptr() as *mut c_char,
                        size,
                    )
                };
                self.account("state", "serialize".into(), s, before, |_, st| st);
                if s != OK {
                    return;
                }
                if rng.below(3) == 0 {
                    let k = rng.below(buf.len() as u64) as usize;
                    buf[k] ^= 0x5a;
                }
                let mut q: *mut c_void = ptr::null_mut();
                let before = self.log_len();
                let s = unsafe {
                    sym::<DeserFn>(fmu, "fmi2DeSerializeFMUstate")(
                        c,
                        buf.as_ptr() as *const c_char,
                        buf.len(),
                        &mut q,
                    )
                };
                self.account("state", "deserialize".into(), s, before, |_, st| st);
                if s == OK {
                    self.snapshots.push((q, st, t));
                }
            }
            19 => {
                let on = rng.below(2) as i32;
                let names = [
                    CString::new("logEvents").unwrap(),
                    CString::new("nonsense%s#").unwrap(),
                ];
                let k = rng.below(3) as usize;
                let ptrs: Vec<*const c_char> = names.iter().take(k).map(|n| n.as_ptr()).collect();
                let s = unsafe {
                    sym::<DebugFn>(fmu, "fmi2SetDebugLogging")(c, on, ptrs.len(), ptrs.as_ptr())
                };
                self.account(
                    "debug",
                    format!("set_debug_logging({on}, {k})"),
                    s,
                    before,
                    |_, st| st,
                );
            }
            20 => {
                let mut t = 0.0;
                let kind = rng.pick(&[0, 1, 2, 3, 9]);
                let s = unsafe { sym::<RealStatusFn>(fmu, "fmi2GetRealStatus")(c, kind, &mut t) };
                self.account(
                    "status",
                    format!("get_real_status({kind})"),
                    s,
                    before,
                    |_, st| st,
                );
                let mut b = 0;
                let before = self.log_len();
                let s = unsafe { sym::<BoolStatusFn>(fmu, "fmi2GetBooleanStatus")(c, 3, &mut b) };
                self.account(
                    "status",
                    "get_boolean_status(terminated)".into(),
                    s,
                    before,
                    |_, st| st,
                );
            }
            _ => {
                let which = rng.below(4);
                let mut out = [0.0; 2];
                let (op, s) = unsafe {
                    match which {
                        0 => ("cancel", self.inst.call("fmi2CancelStep")),
                        1 => (
                            "directional",
                            sym::<DirFn>(fmu, "fmi2GetDirectionalDerivative")(
                                c,
                                &1,
                                1,
                                &1,
                                1,
                                &1.0,
                                out.as_mut_ptr(),
                            ),
                        ),
                        2 => (
                            "input_derivatives",
                            sym::<InDerFn>(fmu, "fmi2SetRealInputDerivatives")(c, &1, 1, &1, &1.0),
                        ),
                        _ => (
                            "output_derivatives",
                            sym::<OutDerFn>(fmu, "fmi2GetRealOutputDerivatives")(
                                c,
                                &1,
                                1,
                                &1,
                                out.as_mut_ptr(),
                            ),
                        ),
                    }
                };
                // These capabilities are not offered: fmi2Error wherever they are legal.
                if s != ERROR {
                    self.fail(&format!("{op} returned {s}"));
                }
                self.account(op, op.to_string(), s, before, |_, st| st);
            }
        }
    }

    /// Reset, then a legal run that must reproduce `reference`.
    fn check_recovery(&mut self, reference: [u64; 6]) {
        let from = format!("{:?}", self.state);
        let s = self.inst.call("fmi2Reset");
        if s != OK {
            self.fail(&format!("reset for the recovery run returned {s}"));
        }
        self.inst.init(Some(1.6));
        self.inst.run(0.05, 0.4);
        let got = self.inst.objectives().map(f64::to_bits);
        if got != reference {
            self.fail("a legal run after the fuzzing gave a different result");
        }
        self.recoveries += 1;
        self.recovered_from.insert(from);
        self.state = St::Sc;
        self.time = 0.4;
    }
}

#[test]
fn random_call_sequences_never_break_the_fmu() {
    let calls: u64 = env_or("ORCA_FUZZ_CALLS", 100_000);
    let seed: u64 = env_or("ORCA_FUZZ_SEED", 20_261_212);
    let fmu = Fmu::load();
    let reference = {
        let r = Inst::new(&fmu, None);
        r.init(Some(1.6));
        r.run(0.05, 0.4);
        r.objectives().map(f64::to_bits)
    };
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut fuzz = Fuzz {
        fmu: &fmu,
        inst: Inst::new(&fmu, None),
        state: St::I,
        time: 0.0,
        snapshots: vec![],
        history: VecDeque::new(),
        seed,
        calls: 0,
        well_formed: false,
        recoveries: 0,
        recovered_from: Default::default(),
    };
    let mut next_check = 5_000;
    let mut visits = std::collections::BTreeMap::new();
    while fuzz.calls < calls {
        *visits.entry(format!("{:?}", fuzz.state)).or_insert(0u64) += 1;
        fuzz.step(&mut rng);
        if fuzz.calls >= next_check {
            fuzz.check_recovery(reference);
            next_check += 5_000;
            if rng.below(4) == 0 {
                // A new instance now and then (the old one's snapshots go with it).
                fuzz.snapshots.clear();
                fuzz.inst = Inst::new(&fmu, None);
                fuzz.state = St::I;
                fuzz.time = 0.0;
            }
        }
    }
    fuzz.check_recovery(reference);
    // Recovery was checked (the legal run compared bit for bit) every 5,000 calls and at the
    // end, and from more than one kind of state, the error state among them.
    assert_eq!(fuzz.recoveries, calls / 5_000 + 1);
    println!("{} FMI calls fuzzed (seed {seed}), {} recoveries checked from states {:?}; calls by model state: {visits:?}", fuzz.calls, fuzz.recoveries, fuzz.recovered_from);
    if calls >= 50_000 {
        assert!(
            fuzz.recovered_from.contains("E") && fuzz.recovered_from.len() >= 3,
            "recoveries only from {:?}",
            fuzz.recovered_from
        );
    }
    // Every reachable state is exercised; stepFailed needs a whole failing run each time.
    for (s, min) in [
        ("I", calls / 1000),
        ("Im", calls / 1000),
        ("Sc", calls / 1000),
        ("Sf", 20),
        ("T", calls / 1000),
        ("E", calls / 1000),
    ] {
        assert!(
            visits.get(s).copied().unwrap_or(0) >= min,
            "state {s} visited too rarely: {visits:?}"
        );
    }
}
