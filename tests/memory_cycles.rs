//! The FMU's whole life cycle in a loop on two threads: instantiate, initialise, step,
//! snapshot, serialise, deserialise, restore, reset, free. scripts/test.sh runs this under
//! valgrind (memcheck), which must report no leak and no invalid access; natively it checks
//! that every cycle gives the same result. ORCA_MEMORY_CYCLES sets the cycles per thread.

mod common;

use common::*;
use std::ffi::{c_char, c_void};
use std::ptr;

type GetStateFn = unsafe extern "C" fn(Comp, *mut *mut c_void) -> i32;
type SetStateFn = unsafe extern "C" fn(Comp, *mut c_void) -> i32;
type FreeStateFn = unsafe extern "C" fn(Comp, *mut *mut c_void) -> i32;
type SizeFn = unsafe extern "C" fn(Comp, *mut c_void, *mut usize) -> i32;
type SerFn = unsafe extern "C" fn(Comp, *mut c_void, *mut c_char, usize) -> i32;
type DeserFn = unsafe extern "C" fn(Comp, *const c_char, usize, *mut *mut c_void) -> i32;

fn cycle(fmu: &Fmu) -> u64 {
    let i = Inst::new(fmu, Some("file:///tmp/resources"));
    i.init(Some(1.6));
    for k in 0..3 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), 0);
    }
    let mut s: *mut c_void = ptr::null_mut();
    unsafe {
        assert_eq!(sym::<GetStateFn>(fmu, "fmi2GetFMUstate")(i.c, &mut s), 0);
        let mut size = 0usize;
        assert_eq!(
            sym::<SizeFn>(fmu, "fmi2SerializedFMUstateSize")(i.c, s, &mut size),
            0
        );
        let mut buf = vec![0u8; size];
        assert_eq!(
            sym::<SerFn>(fmu, "fmi2SerializeFMUstate")(
                i.c,
                s,
                buf.as_mut_ptr() as *mut c_char,
                size
            ),
            0
        );
        let mut s2: *mut c_void = ptr::null_mut();
        assert_eq!(
            sym::<DeserFn>(fmu, "fmi2DeSerializeFMUstate")(
                i.c,
                buf.as_ptr() as *const c_char,
                size,
                &mut s2
            ),
            0
        );
        assert_eq!(i.step(0.03, 0.01), 0);
        assert_eq!(sym::<SetStateFn>(fmu, "fmi2SetFMUstate")(i.c, s2), 0);
        assert_eq!(i.step(0.03, 0.01), 0);
        assert_eq!(sym::<FreeStateFn>(fmu, "fmi2FreeFMUstate")(i.c, &mut s2), 0);
        // `s` is deliberately left for fmi2FreeInstance to release.
    }
    let z = i.get("body.z").to_bits();
    assert_eq!(i.call("fmi2Reset"), 0);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 0.01), 0);
    z
}

#[test]
fn lifecycle_cycles() {
    let cycles: usize = std::env::var("ORCA_MEMORY_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500);
    let fmu = Fmu::load();
    let reference = cycle(&fmu);
    let f = &fmu;
    std::thread::scope(|s| {
        let workers: Vec<_> = (0..2)
            .map(|_| s.spawn(move || (0..cycles).map(|_| cycle(f)).collect::<Vec<u64>>()))
            .collect();
        for w in workers {
            assert!(w.join().unwrap().iter().all(|z| *z == reference));
        }
    });
    println!("{} life cycles on 2 threads", 2 * cycles);
}
