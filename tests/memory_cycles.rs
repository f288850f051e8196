//! The FMU's whole life cycle in a loop on two threads: instantiate, initialise, step,
//! snapshot, serialise, deserialise, restore, reset, free. scripts/test.sh runs this under
//! valgrind (memcheck), which must report no leak and no invalid access; natively it checks
//! that every cycle gives the same result. ORCA_MEMORY_CYCLES sets the cycles per thread.

mod common;

use common::*;

fn cycle(fmu: &Fmu) -> u64 {
    let i = Inst::new(fmu, Some("file:///tmp/resources"));
    i.init(Some(1.6));
    for k in 0..3 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), 0);
    }
    let s = i.get_state();
    let bytes = i.serialize(s);
    assert_eq!(i.step(0.03, 0.01), 0);
    let mut s2 = i.restore(&bytes);
    assert_eq!(i.step(0.03, 0.01), 0);
    assert_eq!(
        unsafe { sym::<FreeStateFn>(fmu, "fmi2FreeFMUstate")(i.c, &mut s2) },
        0
    );
    // `s` is deliberately left for fmi2FreeInstance to release.
    let _ = s;
    let z = i.get("body.z").to_bits();
    assert_eq!(i.call("fmi2Reset"), 0);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 0.01), 0);
    z
}

#[test]
fn lifecycle_cycles() {
    let cycles: usize = env_or("ORCA_MEMORY_CYCLES", 500);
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
