//! Corrupted serialized FMU states: 3,000 single-byte corruptions of a state taken mid-run
//! are each refused by the CRC-32 with fmi2Error and a message, leaving the instance as it
//! was; 3,000 more with the checksum recomputed (so only the decoder's range checks stand
//! between them and the model) are refused or, when accepted, never make an output
//! non-finite under fmi2OK.

mod common;

use common::*;
use orca_rally_car::model::tables::SplitMix as Rng;
use std::ffi::{c_char, c_void};
use std::ptr;

fn deserialize(i: &Inst, bytes: &[u8]) -> (i32, *mut c_void) {
    let mut s: *mut c_void = ptr::null_mut();
    let status = unsafe {
        sym::<DeserFn>(i.fmu, "fmi2DeSerializeFMUstate")(
            i.c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut s,
        )
    };
    (status, s)
}

fn real_outputs() -> Vec<u32> {
    orca_rally_car::variables::VARIABLES
        .iter()
        .filter(|v| {
            v.base == orca_rally_car::fmi::vars::BaseType::Real
                && v.causality == orca_rally_car::fmi::vars::Causality::Output
        })
        .map(|v| v.vr)
        .collect()
}

#[test]
fn corrupted_states_are_refused_and_never_report_non_finite_values() {
    let fmu = Fmu::load();
    let i = Inst::new(&fmu, None);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 0.5), OK);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let reference = {
        let j = Inst::new(&fmu, None);
        j.restore(&bytes);
        assert_eq!(j.step(0.5, 0.3), OK);
        j.objectives()
    };
    let mut rng = Rng(2026);
    // One victim instance: the refusals do not touch its stored state; as FMI 2.0 says after
    // fmi2Error, fmi2SetFMUstate of a state stored before continues the simulation.
    let victim = Inst::new(&fmu, None);
    let good = victim.restore(&bytes);
    for case in 0..3000 {
        let mut bad = bytes.clone();
        let k = (rng.next_u64() % bad.len() as u64) as usize;
        let flip = (rng.next_u64() % 255 + 1) as u8;
        bad[k] ^= flip;
        let (status, _) = deserialize(&victim, &bad);
        assert_eq!(status, ERROR, "case {case}: byte {k} ^ {flip} accepted");
        assert!(
            !victim.messages().is_empty(),
            "case {case}: no message for the refusal"
        );
    }
    let set = sym::<SetStateFn>(&fmu, "fmi2SetFMUstate");
    assert_eq!(unsafe { set(victim.c, good) }, OK);
    assert_eq!(victim.step(0.5, 0.3), OK);
    assert_eq!(
        victim.objectives(),
        reference,
        "the refusals changed the instance"
    );
    // With the checksum recomputed, the range checks decide.
    let outputs = real_outputs();
    let get = sym::<GetRealFn>(&fmu, "fmi2GetReal");
    let (mut accepted, mut refused) = (0, 0);
    for _ in 0..3000 {
        let mut bad = bytes.clone();
        let body = bad.len() - 4;
        let k = (rng.next_u64() % body as u64) as usize;
        bad[k] ^= (rng.next_u64() % 255 + 1) as u8;
        let crc = crc32fast::hash(&bad[..body]);
        bad[body..].copy_from_slice(&crc.to_le_bytes());
        let j = Inst::new(&fmu, None);
        let (status, snap) = deserialize(&j, &bad);
        if status != OK {
            refused += 1;
            continue;
        }
        accepted += 1;
        if unsafe { set(j.c, snap) } != OK {
            continue;
        }
        let t = {
            let mut v = [0.0];
            let time_vr = orca_rally_car::variables::by_name("time").unwrap().vr;
            unsafe { get(j.c, &time_vr, 1, v.as_mut_ptr()) };
            v[0]
        };
        let stepped = j.step(t, 0.05);
        let mut out = vec![0.0; outputs.len()];
        let status = unsafe { get(j.c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()) };
        if stepped == OK && status == OK {
            assert!(
                out.iter().all(|v| v.is_finite()),
                "an accepted corruption reported a non-finite output with fmi2OK"
            );
        }
    }
    eprintln!("checksum recomputed: {refused} refused, {accepted} accepted");
    assert!(refused > 0);
}
