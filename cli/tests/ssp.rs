//! SSP 1.0 archives and parameter sets: the structure of what `export-ssp` writes, checked
//! element by element against the standard's text (namespaces, required elements and
//! attributes, connector kinds and types against the FMU, units defined where used, the
//! bindings); export, import and simulate give the same objectives bit for bit; problem
//! files take baselines and fixed values from an `.ssv`; bad sets are refused by name.

#[macro_use]
mod common;
use common::{cli, cli_ok, dir as tmp, err, json, read, says};
use quick_xml::events::Event;
use std::collections::{BTreeMap, BTreeSet};
use std::io::Read;
use std::path::Path;

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// An element: its qualified name, attributes and children, in order.
#[derive(Debug, Default)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    children: Vec<El>,
}

impl El {
    fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a El> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
    fn one(&self, name: &str) -> &El {
        let v: Vec<&El> = self.children.iter().filter(|c| c.name == name).collect();
        assert_eq!(
            v.len(),
            1,
            "{}: expected one {name}, found {}",
            self.name,
            v.len()
        );
        v[0]
    }
    fn attr(&self, a: &str) -> &str {
        self.attrs
            .get(a)
            .unwrap_or_else(|| panic!("{} lacks the required attribute {a}", self.name))
    }
}

fn parse(text: &str) -> El {
    let mut r = quick_xml::Reader::from_str(text);
    let mut stack: Vec<El> = vec![El::default()];
    loop {
        let event = r.read_event().unwrap();
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let mut el = El {
                    name: e.name().as_ref().to_string(),
                    ..El::default()
                };
                for a in e.attributes().flatten() {
                    el.attrs
                        .insert(a.key.as_ref().to_string(), a.value.to_string());
                }
                match event {
                    Event::Start(_) => stack.push(el),
                    _ => stack.last_mut().unwrap().children.push(el),
                }
            }
            Event::End(_) => {
                let el = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(el);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    stack.pop().unwrap().children.remove(0)
}

fn archive(path: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = Vec::new();
            f.read_to_end(&mut b).unwrap();
            (f.name().unwrap().to_string(), b)
        })
        .collect()
}

fn optimise(out: &Path) {
    cli_ok(
        "optimise --algorithm nsga2 --evals 300 --pop 20 --seed 5 --out {}",
        &[&out],
    );
}

/// The `objective.NAME VALUE` lines `simulate` printed: never none, so that two runs that
/// print no objectives do not compare equal.
fn objectives(o: &std::process::Output) -> Vec<String> {
    assert!(o.status.success(), "{}", err(o));
    let lines: Vec<String> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter(|l| l.starts_with("objective."))
        .map(|l| l.split_whitespace().take(2).collect::<Vec<_>>().join(" "))
        .collect();
    assert!(
        lines.len() >= 2,
        "no objective lines: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    lines
}

#[test]
fn the_archive_follows_the_standard_and_round_trips_bit_for_bit() {
    let d = tmp("ssp-structure");
    let out = d.join("run");
    optimise(&out);
    let summary = out.join("summary.json");
    let ssp = d.join("car.ssp");
    cli_ok(
        "export-ssp --design {} --design {} --out {}",
        &[
            &format!("{}:set2", summary.display()),
            &format!("{}:set1", summary.display()),
            &ssp,
        ],
    );
    // An existing archive is never overwritten without --force (issue 42 item 8).
    let before = std::fs::read(&ssp).unwrap();
    let again = |force: &str| {
        cli(
            &format!("export-ssp --design {{}} --out {{}} {force}"),
            &[&format!("{}:knee", summary.display()), &ssp],
        )
    };
    let o = again("");
    says(&o, 2, &["it exists; give --force to overwrite it"]);
    assert_eq!(std::fs::read(&ssp).unwrap(), before);
    let o = again("--force");
    assert!(o.status.success(), "{}", err(&o));
    assert_ne!(std::fs::read(&ssp).unwrap(), before);
    std::fs::write(&ssp, &before).unwrap();
    let files = archive(&ssp);
    // SSP 1.0 section 3: SystemStructure.ssd at the root, resources below.
    assert!(
        files.contains_key("SystemStructure.ssd"),
        "{:?}",
        files.keys()
    );
    let ssd = parse(std::str::from_utf8(&files["SystemStructure.ssd"]).unwrap());
    assert_eq!(ssd.name, "ssd:SystemStructureDescription");
    assert_eq!(ssd.attr("xmlns:ssd"), SSD_NS);
    assert_eq!(ssd.attr("xmlns:ssc"), SSC_NS);
    assert_eq!(ssd.attr("version"), "1.0");
    assert!(!ssd.attr("name").is_empty());
    // The children in the schema's order: System, then Units, then DefaultExperiment.
    let order: Vec<&str> = ssd.children.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(order, ["ssd:System", "ssd:Units", "ssd:DefaultExperiment"]);
    let system = ssd.one("ssd:System");
    assert!(!system.attr("name").is_empty());
    let component = system.one("ssd:Elements").one("ssd:Component");
    assert_eq!(component.attr("type"), "application/x-fmu-sharedlibrary");
    let fmu = component.attr("source");
    assert!(
        files.contains_key(fmu),
        "the component's FMU {fmu} is in the archive"
    );
    // The FMU in the archive is an FMU: its description's variables are the connectors.
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(files[fmu].clone())).unwrap();
    let mut md_text = String::new();
    z.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut md_text)
        .unwrap();
    let md = parse(&md_text);
    let mut fmu_vars: BTreeMap<String, (String, String, Option<String>)> = BTreeMap::new();
    for v in md.one("ModelVariables").all("ScalarVariable") {
        let ty = v.children[0].name.clone();
        let unit = v.children[0].attrs.get("unit").cloned();
        fmu_vars.insert(
            v.attr("name").into(),
            (
                v.attrs.get("causality").cloned().unwrap_or("local".into()),
                ty,
                unit,
            ),
        );
    }
    let units: BTreeSet<&str> = ssd
        .one("ssd:Units")
        .all("ssc:Unit")
        .map(|u| {
            assert_eq!(u.one("ssc:BaseUnit").name, "ssc:BaseUnit");
            u.attr("name")
        })
        .collect();
    let connectors: Vec<&El> = component
        .one("ssd:Connectors")
        .all("ssd:Connector")
        .collect();
    let expected = fmu_vars
        .values()
        .filter(|(c, ..)| ["input", "output", "parameter"].contains(&c.as_str()))
        .count();
    assert_eq!(connectors.len(), expected);
    for c in &connectors {
        let (causality, ty, unit) = &fmu_vars[c.attr("name")];
        assert_eq!(c.attr("kind"), causality, "{}", c.attr("name"));
        assert_eq!(c.children.len(), 1);
        assert_eq!(
            c.children[0].name,
            format!("ssc:{ty}"),
            "{}",
            c.attr("name")
        );
        if let Some(u) = c.children[0].attrs.get("unit") {
            assert_eq!(Some(u), unit.as_ref());
            assert!(
                units.contains(u.as_str()),
                "unit {u} is defined in ssd:Units"
            );
        }
    }
    // The bindings: one parameter set per design (set0 added), the first given the default.
    let bindings: Vec<&str> = component
        .one("ssd:ParameterBindings")
        .all("ssd:ParameterBinding")
        .map(|b| b.attr("source"))
        .collect();
    assert_eq!(
        bindings,
        [
            "resources/set2.ssv",
            "resources/set1.ssv",
            "resources/set0.ssv"
        ]
    );
    let stored = json(&summary);
    for b in &bindings {
        let set = parse(std::str::from_utf8(&files[*b]).unwrap());
        assert_eq!(set.name, "ssv:ParameterSet");
        assert_eq!(set.attr("xmlns:ssv"), SSV_NS);
        assert_eq!(set.attr("version"), "1.0");
        let name = set.attr("name").to_string();
        let params: Vec<&El> = set.one("ssv:Parameters").all("ssv:Parameter").collect();
        let mut seen = BTreeMap::new();
        for p in params {
            let value = &p.children[0];
            let (causality, ty, unit) = &fmu_vars[p.attr("name")];
            assert!(causality == "parameter" || causality == "input");
            assert_eq!(value.name, format!("ssv:{ty}"), "{}", p.attr("name"));
            assert_eq!(
                value.attrs.get("unit"),
                unit.as_ref().filter(|_| ty == "Real")
            );
            seen.insert(p.attr("name").to_string(), value.attr("value").to_string());
        }
        // Every design variable, bit for bit as the run stored it.
        for (k, v) in stored[name.as_str()]["design"].as_object().unwrap() {
            let written: f64 = seen[k].parse().unwrap();
            assert_eq!(
                written.to_bits(),
                v.as_f64().unwrap().to_bits(),
                "{name} {k}"
            );
        }
    }
    // Round trip: the archive's set, an .ssv on its own, and the run's own record give the
    // same objectives bit for bit.
    let sims = |design: &str, dir: &str| {
        objectives(&cli(
            "simulate --design {} --force --out {}",
            &[&design, &d.join(dir)],
        ))
    };
    let reference = sims(&format!("{}:set1", summary.display()), "a");
    assert_eq!(sims(&format!("{}:set1", ssp.display()), "b"), reference);
    // A parameter set on the bundled car is overlaid on set0, as --help says, and the page
    // names the set (issue 42 item 8).
    let set0 = common::csv(&d.join("b/timeseries-set0.csv"));
    let set1 = common::csv(&d.join("b/timeseries.csv"));
    assert_eq!(set0[0], set1[0]);
    assert_eq!(set0.len(), set1.len());
    assert_ne!(set0, set1);
    assert!(read(&d.join("b/report.html")).contains("set1, hopa scenario"));
    // A set the archive does not have: one error line that lists those it has.
    let o = cli(
        "simulate --design {} --out {}",
        &[&format!("{}:set9", ssp.display()), &d.join("set9")],
    );
    assert_eq!(o.status.code(), Some(2));
    let e = err(&o);
    assert!(
        e.starts_with("error: ") && e.contains("no parameter set set9 (it has "),
        "{e}"
    );
    assert!(
        ["set0", "set1", "set2"].iter().all(|n| e.contains(n)),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    std::fs::write(d.join("set1.ssv"), &files["resources/set1.ssv"]).unwrap();
    assert_eq!(sims(d.join("set1.ssv").to_str().unwrap(), "c"), reference);
    // Without a set name: the default binding, set2.
    assert_eq!(
        sims(ssp.to_str().unwrap(), "e"),
        sims(&format!("{}:set2", summary.display()), "f")
    );
    // --no-ssp: neither.
    let quiet = d.join("quiet");
    cli_ok(
        "optimise --algorithm nsga2 --evals 40 --pop 20 --no-ssp --out {}",
        &[&quiet],
    );
    assert!(
        quiet.join("summary.json").is_file()
            && !quiet.join("setups.ssp").exists()
            && !quiet.join("ssv").exists()
    );
    // optimise wrote setups.ssp and ssv/ with every named setup.
    let named = archive(&out.join("setups.ssp"));
    for s in ["set0", "set1", "set2"] {
        assert!(named.contains_key(&format!("resources/{s}.ssv")), "{s}");
        assert!(out.join("ssv").join(format!("{s}.ssv")).is_file());
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn problem_files_take_baselines_and_fixed_values_from_a_parameter_set() {
    let d = tmp("ssp-problem");
    let set = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="team">
  <ssv:Parameters>
    <ssv:Parameter name="damper.front.d4"><ssv:Real value="1.2"/></ssv:Parameter>
    <ssv:Parameter name="tyre.Ct"><ssv:Real value="1500"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;
    std::fs::write(d.join("team.ssv"), set).unwrap();
    let problem = concat!(
        r#"
baseline_from = "team.ssv"
fixed_from = "team.ssv"
[[design]]
name = "damper.front.d4"
lower = 0.5
upper = 1.5
[[scenario]]
name = "hopa"
stop = 1.6
"#,
        two_objectives!()
    );
    std::fs::write(d.join("p.toml"), problem).unwrap();
    let out = d.join("out");
    cli_ok(
        "optimise --algorithm nsga2 --problem {} --evals 40 --pop 20 --out {}",
        &[&d.join("p.toml"), &out],
    );
    let s = json(&out.join("summary.json"));
    assert_eq!(s["set0"]["design"]["damper.front.d4"], 1.2);
    let record = json(&out.join("run.json"));
    assert_eq!(
        record["problem"]["fixed"]["tyre.Ct"], 1500.0,
        "{}",
        record["problem"]
    );
    // A set naming a variable the FMU lacks is refused by name.
    std::fs::write(d.join("team.ssv"), set.replace("tyre.Ct", "tyre.Cx")).unwrap();
    let o = cli(
        "optimise --algorithm nsga2 --problem {} --evals 40 --out {}",
        &[&d.join("p.toml"), &d.join("out2")],
    );
    says(
        &o,
        2,
        &["parameter tyre.Cx: OrcaRallyCar has no such variable"],
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_parameter_sets_and_archives_are_refused_by_name() {
    let d = tmp("ssp-bad");
    let head = r#"<?xml version="1.0"?><ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="bad"><ssv:Parameters>"#;
    let tail = "</ssv:Parameters></ssv:ParameterSet>";
    let cases = [
        (
            "unknown.ssv",
            r#"<ssv:Parameter name="damper.front.d9"><ssv:Real value="1"/></ssv:Parameter>"#,
            "parameter damper.front.d9: OrcaRallyCar has no such variable",
        ),
        (
            "type.ssv",
            r#"<ssv:Parameter name="road.profile"><ssv:String value="hopa"/></ssv:Parameter>"#,
            "parameter road.profile: the set gives a String, the FMU's variable is Integer",
        ),
        (
            "range.ssv",
            r#"<ssv:Parameter name="damper.front.d1"><ssv:Real value="50"/></ssv:Parameter>"#,
            "parameter damper.front.d1: 50.0 lies outside the variable's range [0.05, 20]",
        ),
        (
            "output.ssv",
            r#"<ssv:Parameter name="seat.az"><ssv:Real value="1"/></ssv:Parameter>"#,
            "parameter seat.az: the variable has causality output",
        ),
        (
            "number.ssv",
            r#"<ssv:Parameter name="damper.front.d1"><ssv:Real value="soft"/></ssv:Parameter>"#,
            "parameter damper.front.d1: \"soft\" is not a number",
        ),
        // A unit the FMU cannot convert is refused, never read as the variable's own
        // (issue 43: 50 km/h ran as 50 m/s).
        // A hostile name: refused by its length at once, never echoed (issue 43: 22 s for a
        // megabyte name, printed whole).
        (
            "long.ssv",
            &*format!(
                r#"<ssv:Parameter name="{}"><ssv:Real value="1"/></ssv:Parameter>"#,
                "d".repeat(1 << 20)
            )
            .leak(),
            "a Parameter's name has 1048576 characters, more than the limit of 1024",
        ),
        (
            "kmh.ssv",
            r#"<ssv:Parameter name="vehicle.v0"><ssv:Real value="50" unit="km/h"/></ssv:Parameter>"#,
            "parameter vehicle.v0: the set gives unit \"km/h\", which is neither the variable's unit m/s nor one of the FMU's display units of it; give the value in m/s",
        ),
    ];
    for (name, body, needle) in cases {
        let p = d.join(name);
        std::fs::write(&p, format!("{head}{body}{tail}")).unwrap();
        let o = cli("simulate --design {} --out {} --force", &[&p, &d.join("o")]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", err(&o));
        assert!(
            err(&o).contains(needle),
            "{name}: {needle:?} missing in {}",
            err(&o)
        );
        assert!(err(&o).contains(name), "{name} is named in {}", err(&o));
        assert!(
            err(&o).len() < 2000,
            "{name}: {} bytes of error",
            err(&o).len()
        );
    }
    // A display unit of the variable is converted: 9 deg of arm angle is 0.157 rad, the
    // FMU's start value, so the run equals one with no set at all.
    let deg = d.join("deg.ssv");
    std::fs::write(
        &deg,
        format!(r#"{head}<ssv:Parameter name="vehicle.arm_angle"><ssv:Real value="9" unit="deg"/></ssv:Parameter>{tail}"#),
    )
    .unwrap();
    let o = cli(
        "simulate --design {} --out {} --force",
        &[&deg, &d.join("deg")],
    );
    let plain = cli_ok("simulate --out {} --force", &[&d.join("plain")]);
    let (a, b) = (objectives(&o), objectives(&plain));
    assert_eq!(a.len(), b.len());
    // Within rounding of the conversion (9 / 57.29577951308232 against pi / 20).
    for (x, y) in a.iter().zip(&b) {
        let (x, y): (f64, f64) = (
            x.split(' ').nth(1).unwrap().parse().unwrap(),
            y.split(' ').nth(1).unwrap().parse().unwrap(),
        );
        assert!(
            (x - y).abs() <= 1e-9 * y.abs().max(1e-12),
            "{x} against {y}"
        );
    }
    // An archive whose SSD names an FMU it does not hold.
    let ssd = format!(
        r#"<?xml version="1.0"?><ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" version="1.0" name="x"><ssd:System name="x"><ssd:Elements><ssd:Component name="car" source="resources/missing.fmu"/></ssd:Elements></ssd:System></ssd:SystemStructureDescription>"#
    );
    let p = d.join("missing.ssp");
    {
        let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
        z.start_file(
            "SystemStructure.ssd",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        std::io::Write::write_all(&mut z, ssd.as_bytes()).unwrap();
        z.finish().unwrap();
    }
    let o = cli("simulate --design {} --out {} --force", &[&p, &d.join("o")]);
    says(&o, 2, &["the SSD's component car names the FMU resources/missing.fmu, which the archive does not hold"]);
    // Bombs, generated here (issue 43: every entry was read into memory first, bounded only
    // at 2 GiB; 200,000 entries were accepted; --max-unpacked was ignored): refused from the
    // archive's directory, before an entry is read.
    let bomb = |name: &str, entries: usize, zeros: usize| {
        let p = d.join(name);
        let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
        let deflate = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        z.start_file("SystemStructure.ssd", deflate).unwrap();
        std::io::Write::write_all(&mut z, ssd.as_bytes()).unwrap();
        for k in 0..entries {
            z.start_file(format!("resources/{k}.bin"), deflate).unwrap();
            std::io::Write::write_all(&mut z, &vec![0u8; zeros]).unwrap();
        }
        z.finish().unwrap();
        p
    };
    for (p, extra, needle) in [
        (bomb("ratio.ssp", 1, 20 << 20), "", "-fold ("),
        (
            bomb("entries.ssp", 10_001, 1),
            "",
            "10002 archive entries, more than the limit of 10000",
        ),
        (
            bomb("total.ssp", 8, 60 << 10),
            "--max-unpacked 100000",
            "unpacks to more than the limit of 100000 bytes (raise it with --max-unpacked BYTES)",
        ),
    ] {
        let t0 = std::time::Instant::now();
        let o = cli(
            &format!("{extra} simulate --design {{}} --out {{}} --force"),
            &[&p, &d.join("o")],
        );
        says(&o, 2, &[needle]);
        assert!(
            t0.elapsed().as_secs() < 20,
            "{}: {:?}",
            p.display(),
            t0.elapsed()
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}
