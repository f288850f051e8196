//! Hostile model descriptions through the command line: the named tricks, each refused by
//! `orca-opt info` with exit 3 and one line: deep nesting, a DOCTYPE with entities (the
//! "billion laughs"), invalid UTF-8, an oversized description. The importer's own fuzzer
//! over random mutations is in fmi-import's tests (`description_fuzz.rs`).

mod common;

use common::cli;

use orca_optimiser::fmu::ModelDescription;
use std::io::Write;
use std::time::Instant;

/// The tiny FMU with `xml` (bytes) as its model description.
fn fmu_with(d: &std::path::Path, name: &str, xml: &[u8]) -> std::path::PathBuf {
    let so = {
        let f = common::build(0, d);
        let mut z = zip::ZipArchive::new(std::fs::File::open(f).unwrap()).unwrap();
        let mut e = z.by_name("binaries/linux64/Tiny.so").unwrap();
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut b).unwrap();
        b
    };
    let path = d.join(name);
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let o = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(xml).unwrap();
    z.start_file("binaries/linux64/Tiny.so", o).unwrap();
    z.write_all(&so).unwrap();
    z.finish().unwrap();
    path
}

#[test]
fn xml_tricks_are_refused_with_exit_3_and_one_line() {
    let d = common::dir("xml-tricks");
    let deep = common::XML.replace(
        "<DefaultExperiment",
        &format!(
            "{}{}<DefaultExperiment",
            "<a>".repeat(100_000),
            "</a>".repeat(100_000)
        ),
    );
    let laughs = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [<!ENTITY lol \"lol\"><!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">]>\n{}",
        common::XML.trim_start_matches("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
    );
    let mut bad_utf8 = common::XML.as_bytes().to_vec();
    let k = common::XML.find("Tiny").unwrap();
    bad_utf8[k] = 0xff;
    let huge = common::XML.replace(
        "<ModelVariables>",
        &format!("<!-- {} --><ModelVariables>", "x".repeat(65 << 20)),
    );
    for (name, xml, needle) in [
        ("deep.fmu", deep.into_bytes(), "nest deeper than 64 levels"),
        ("laughs.fmu", laughs.into_bytes(), "a DOCTYPE declaration"),
        ("utf8.fmu", bad_utf8, "not valid UTF-8"),
        // Packed, a huge description is refused already for its compression ratio.
        ("huge.fmu", huge.clone().into_bytes(), "expands"),
    ] {
        let path = fmu_with(&d, name, &xml);
        let t = Instant::now();
        let o = cli("info --fmu {}", &[&path]);
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(3), "{name}: {e}");
        assert!(e.contains(needle), "{name}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "{name}: {e}");
        // Reported, not asserted: the refusal's cause is the message above.
        eprintln!("{name} refused in {:?}", t.elapsed());
    }
    // Unpacked (or stored without compression), the size limit of the reader refuses it.
    let e = ModelDescription::parse(&huge).unwrap_err().to_string();
    assert!(e.contains("over the limit of 67108864"), "{e}");
}
