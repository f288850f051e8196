//! A seeded mutation fuzzer over the readers of the files that travel (issue 43): SSV
//! parameter sets, parsed and checked against the bundled car (20,000 cases), and fit files
//! with their logs, read and checked against it (6,000 cases). Every case must end without
//! a panic, every refusal in one message of bounded length, and what is accepted must be
//! strict in meaning: each parameter once, every number finite and within its variable's
//! range. The slowest case is reported, never asserted.

use fmi_import::testing::Mutator;
use orca_optimiser::fitting::{read, FitSettings};
use orca_optimiser::source::open_fmu;
use orca_optimiser::ssp::{parse_ssv, sets::assignments};
use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// The longest message a refusal may print [bytes]: a file's content is never echoed.
const MESSAGE: usize = 20_000;

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="set1">
  <ssv:Parameters>
    <ssv:Parameter name="damper.front.d1"><ssv:Real value="1.2"/></ssv:Parameter>
    <ssv:Parameter name="damper.rear.d4"><ssv:Real value="0.8"/></ssv:Parameter>
    <ssv:Parameter name="vehicle.v0"><ssv:Real value="20" unit="m/s"/></ssv:Parameter>
    <ssv:Parameter name="road.profile"><ssv:Integer value="1"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

/// Fragments a hostile file is made of: repeated parameters and sets, entities, units,
/// decimal commas, special numbers, long names, separators, byte-order marks.
const FRAGMENTS: [&str; 16] = [
    r#"<ssv:Parameter name="damper.front.d1"><ssv:Real value="1.5"/></ssv:Parameter>"#,
    r#"<ssv:ParameterSet name="again">"#,
    r#"<ssv:Real value="2"/>"#,
    "&lol;",
    r#" unit="km/h""#,
    "1,5",
    "NaN",
    "1e309",
    "-INF",
    ";",
    ",",
    "\t",
    "\n",
    "\u{feff}",
    "\"\"\"",
    "[[parameter]]\nname = \"tyre.Ct\"\nlower = 1.0\nupper = 2.0\nstart = 1.5\n",
];

/// `base` mutated: the importer's byte mutations, or a fragment (one in ten times a name of
/// 50,000 characters, which no message may carry whole) spliced in at a random place.
fn mutate(m: &mut Mutator, base: &str) -> String {
    match m.next_u64() % 3 {
        0 => String::from_utf8_lossy(&m.mutate(base.as_bytes())).into_owned(),
        _ => {
            let mut s = base.to_string();
            for _ in 0..1 + m.next_u64() % 3 {
                let mut at = (m.next_u64() as usize) % (s.len() + 1);
                while !s.is_char_boundary(at) {
                    at -= 1;
                }
                let f = if m.next_u64() % 10 == 0 {
                    "n".repeat(50_000)
                } else {
                    FRAGMENTS[(m.next_u64() as usize) % FRAGMENTS.len()].to_string()
                };
                s.insert_str(at, &f);
            }
            s
        }
    }
}

#[test]
fn mutated_parameter_sets_are_refused_by_a_short_message_or_read_strictly() {
    let src = open_fmu(None).unwrap();
    let md = &src.fmu.description;
    let mut m = Mutator::new(43);
    let (mut accepted, mut slowest) = (0, Duration::ZERO);
    for case in 0..20_000 {
        let text = mutate(&mut m, SSV);
        let t = Instant::now();
        let r = catch_unwind(AssertUnwindSafe(|| {
            parse_ssv(&text, "set.ssv")
                .map_err(anyhow::Error::msg)
                .and_then(|set| assignments(&set, md, "set.ssv").map(|a| (set, a)))
        }));
        slowest = slowest.max(t.elapsed());
        match r {
            Err(_) => panic!("case {case} panicked on:\n{text}"),
            Ok(Err(e)) => {
                let e = e.to_string();
                assert!(
                    e.len() <= MESSAGE,
                    "case {case}: a message of {} bytes: {}",
                    e.len(),
                    e.chars().take(300).collect::<String>()
                );
            }
            Ok(Ok((set, items))) => {
                accepted += 1;
                let names: HashSet<&str> = set.parameters.iter().map(|p| p.name.as_str()).collect();
                assert_eq!(
                    names.len(),
                    set.parameters.len(),
                    "case {case}: a parameter twice:\n{text}"
                );
                for item in &items {
                    let (name, value) = item.split_once('=').unwrap();
                    let v = md.variable(name).unwrap();
                    if let Ok(x) = value.parse::<f64>() {
                        assert!(x.is_finite(), "case {case}: {item}");
                        assert!(
                            v.min.is_none_or(|lo| x >= lo) && v.max.is_none_or(|hi| x <= hi),
                            "case {case}: {item}"
                        );
                    }
                }
            }
        }
    }
    assert!(
        accepted > 1000,
        "{accepted} accepted: the mutations are too destructive to test acceptance"
    );
    eprintln!("20000 parameter sets, {accepted} accepted; slowest {slowest:?}");
}

#[test]
fn mutated_fit_files_and_logs_are_refused_by_a_short_message_or_read() {
    let src = open_fmu(None).unwrap();
    let settings = FitSettings {
        starts: 0,
        seed: 1,
        max_iterations: 1,
        threads: 1,
    };
    let d = tempfile::tempdir().unwrap();
    let fit = "[[parameter]]\nname = \"tyre.Ct\"\nlower = 600.0\nupper = 2500.0\nstart = 1236.45\n\n[[log]]\nfile = \"log.csv\"\ntime = \"time\"\nstop = 0.19\nshift = [-0.01, 0.01]\n\n[[log.channel]]\ncolumn = \"seat_az\"\noutput = \"seat.az\"\nweight = 2.0\n\n[[log.channel]]\ncolumn = \"pot\"\noutput = \"suspension.front.stroke\"\nscale = 0.001\n";
    let mut log = String::from("time,seat_az,pot\n");
    for k in 0..40 {
        log += &format!(
            "{:.3},{:.4},{:.2}\n",
            k as f64 * 0.005,
            (k as f64 * 0.3).sin(),
            k as f64 * 0.1
        );
    }
    let mut m = Mutator::new(4343);
    let (mut accepted, mut slowest) = (0, Duration::ZERO);
    for case in 0..6000 {
        let (f, l) = match case % 3 {
            0 => (mutate(&mut m, fit), log.clone()),
            1 => (fit.to_string(), mutate(&mut m, &log)),
            _ => (mutate(&mut m, fit), mutate(&mut m, &log)),
        };
        std::fs::write(d.path().join("fit.toml"), &f).unwrap();
        std::fs::write(d.path().join("log.csv"), &l).unwrap();
        let t = Instant::now();
        let r = catch_unwind(AssertUnwindSafe(|| {
            read(&d.path().join("fit.toml"), &src, &settings)
        }));
        slowest = slowest.max(t.elapsed());
        match r {
            Err(_) => panic!("case {case} panicked on the fit file:\n{f}\nand the log:\n{l}"),
            Ok(Err(e)) => {
                let e = e.to_string();
                assert!(
                    e.len() <= MESSAGE,
                    "case {case}: a message of {} bytes: {}",
                    e.len(),
                    e.chars().take(300).collect::<String>()
                );
            }
            Ok(Ok(_)) => accepted += 1,
        }
    }
    assert!(accepted > 30, "{accepted} accepted");
    eprintln!("6000 fit files and logs, {accepted} accepted; slowest {slowest:?}");
}
