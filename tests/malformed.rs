//! Malformed inputs, generated: every case takes the shipped configs (the RoPax ship
//! file, its offsets CSV, a short `simulate` simulation file, the quick-start study) or the
//! Capytaine box data set, breaks exactly one thing (one key set to NaN, ±inf, ±1e300 or
//! a value of the wrong type; one CSV or WAMIT field; a file replaced by a FIFO or a
//! directory), runs the binary on it with a timeout and classifies what happened.
//!
//! The rule for bad input (README "Exit codes", docs/CONVENTIONS.md §Errors): exit 2,
//! one stderr line naming the file and the key (or the CSV line and column), no panic,
//! no hang, and nothing written to the `--out` folder. The full set of 100 cases is
//! `#[ignore]`d (a few seconds each when they hang into the timeout); a fixed tenth of
//! them runs with the rest of the suite.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest an invocation may take before it counts as a hang.
const TIMEOUT: Duration = Duration::from_secs(20);

const CONFIGS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/configs");
const BOX_DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/capytaine_box");

fn config_text(name: &str) -> String {
    let path = Path::new(CONFIGS).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The box barge of the WAMIT cases (the ship of `kernels_from_an_imported_wamit_data_set`).
fn box_ship() -> String {
    format!(
        "{}[hydrodynamics]\nsource = \"wamit\"\nfiles = \"box\"\n",
        crate::common::BOX_BARGE_SHIP
    )
}

fn box_csv() -> String {
    crate::common::box_barge_offsets()
}

/// What replaces a file of the case folder.
#[derive(Clone, Debug)]
enum Content {
    Text(String),
    Bytes(Vec<u8>),
    Fifo,
    Dir,
}

/// The command a case runs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Cmd {
    /// `simulate run.toml --out out`.
    Simulate,
    /// `run study.toml --out out`.
    Run,
    /// `kernels box.toml --out out`.
    Kernels,
}

/// One malformed input.
#[derive(Clone, Debug)]
struct Case {
    label: String,
    cmd: Cmd,
    /// The file of the case folder that is replaced.
    file: &'static str,
    content: Content,
    /// What the one error line must contain (the file and the key).
    needles: Vec<String>,
}

/// The outcome of a case.
#[derive(Clone, Debug, PartialEq)]
enum Outcome {
    Clean,
    Hang,
    Panic,
    Accepted,
    Written,
    ExitCode(Option<i32>),
    Message(String),
}

/// A key path into a TOML document.
#[derive(Clone, Debug)]
enum Seg {
    Key(String),
    Index(usize),
}

fn dotted(path: &[Seg]) -> String {
    path.iter()
        .filter_map(|s| match s {
            Seg::Key(k) => Some(k.as_str()),
            Seg::Index(_) => None,
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// Every number and string of `value` (the first element of each array, the first
/// row's second entry of each table of rows), in document order.
fn leaves(value: &toml::Value, path: &mut Vec<Seg>, out: &mut Vec<(Vec<Seg>, toml::Value)>) {
    match value {
        toml::Value::Table(t) => {
            for (k, v) in t {
                path.push(Seg::Key(k.clone()));
                leaves(v, path, out);
                path.pop();
            }
        }
        toml::Value::Array(items) => {
            let Some(first) = items.first() else { return };
            let index = if matches!(first, toml::Value::Array(_)) {
                0
            } else {
                items.len() - 1
            };
            path.push(Seg::Index(index));
            match &items[index] {
                toml::Value::Array(row) if row.len() > 1 => {
                    path.push(Seg::Index(1));
                    out.push((path.clone(), row[1].clone()));
                    path.pop();
                }
                other => leaves(other, path, out),
            }
            path.pop();
        }
        toml::Value::Float(_) | toml::Value::Integer(_) | toml::Value::String(_) => {
            out.push((path.clone(), value.clone()));
        }
        _ => {}
    }
}

fn set(value: &mut toml::Value, path: &[Seg], new: toml::Value) {
    match (path.first(), value) {
        (None, v) => *v = new,
        (Some(Seg::Key(k)), toml::Value::Table(t)) => {
            set(t.get_mut(k).expect("key"), &path[1..], new)
        }
        (Some(Seg::Index(i)), toml::Value::Array(a)) => set(&mut a[*i], &path[1..], new),
        (seg, v) => panic!("{seg:?} into {v:?}"),
    }
}

/// The mutations of a TOML leaf, cycled through the leaves of a file.
fn mutation(round: usize, leaf: &toml::Value) -> (toml::Value, &'static str) {
    if let toml::Value::String(_) = leaf {
        return (toml::Value::Integer(7), "7 (wrong type)");
    }
    let all = [
        (toml::Value::Float(f64::NAN), "nan"),
        (toml::Value::Float(f64::INFINITY), "inf"),
        (toml::Value::Float(-1.0e300), "-1e300"),
        (toml::Value::String("x".into()), "\"x\" (wrong type)"),
        (toml::Value::Float(1.0e300), "1e300"),
        (toml::Value::Float(f64::NEG_INFINITY), "-inf"),
    ];
    all[round % all.len()].clone()
}

/// `count` cases of the TOML file `file` (`text` as shipped): leaf k gets mutation
/// k + round, cycling over the leaves until there are `count`.
fn toml_cases(file: &'static str, text: &str, cmd: Cmd, count: usize) -> Vec<Case> {
    let doc: toml::Value = toml::Value::Table(text.parse::<toml::Table>().expect("toml"));
    let mut found = Vec::new();
    leaves(&doc, &mut Vec::new(), &mut found);
    let numbers: Vec<_> = found
        .iter()
        .filter(|(_, v)| !matches!(v, toml::Value::String(_)))
        .collect();
    let strings: Vec<_> = found
        .iter()
        .filter(|(_, v)| matches!(v, toml::Value::String(_)))
        .collect();
    // Mostly numbers, one string in six.
    let mut order = Vec::new();
    let (mut n, mut s) = (0, 0);
    while order.len() < count {
        if order.len() % 6 == 5 && !strings.is_empty() {
            order.push((strings[s % strings.len()], s / strings.len()));
            s += 1;
        } else {
            order.push((numbers[n % numbers.len()], n / numbers.len() + n));
            n += 1;
        }
    }
    order
        .into_iter()
        .map(|((path, leaf), round)| {
            let (new, what) = mutation(round, leaf);
            let mut doc = doc.clone();
            set(&mut doc, path, new);
            let key = dotted(path);
            Case {
                label: format!("{file}: {key} = {what}"),
                cmd,
                file,
                content: Content::Text(toml::to_string(&doc).expect("serialise")),
                needles: vec![file.rsplit('/').next().unwrap_or(file).to_string(), key],
            }
        })
        .collect()
}

/// `text` with line `line` (0-based) replaced by `f(line)`.
fn with_line(text: &str, line: usize, f: impl Fn(&str) -> String) -> String {
    let mut out: Vec<String> = text.lines().map(str::to_string).collect();
    out[line] = f(&out[line]);
    out.join("\n") + "\n"
}

/// Field `field` of a comma- or whitespace-separated line replaced by `new`.
fn with_field(line: &str, field: usize, new: &str, sep: char) -> String {
    if sep == ',' {
        let mut f: Vec<&str> = line.split(',').collect();
        f[field] = new;
        f.join(",")
    } else {
        let mut f: Vec<&str> = line.split_whitespace().collect();
        f[field] = new;
        f.join(" ")
    }
}

fn offsets_cases() -> Vec<Case> {
    let file = "hulls/ropax_offsets.csv";
    let text = config_text(file);
    let data: Vec<usize> = text
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|(i, _)| i)
        .collect();
    let columns = ["x_m", "z_m", "half_breadth_m"];
    let mut cases = Vec::new();
    let values = ["NaN", "inf", "1e300", "abc", "-1e300", ""];
    for (k, value) in values.iter().enumerate() {
        let line = data[(k * 311 + 40) % data.len()];
        let column = (k + 2) % 3;
        cases.push(Case {
            label: format!("{file}: line {} {} = {value:?}", line + 1, columns[column]),
            cmd: Cmd::Simulate,
            file,
            content: Content::Text(with_line(&text, line, |l| {
                with_field(l, column, value, ',')
            })),
            needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 1)],
        });
    }
    let line = data[500];
    cases.push(Case {
        label: format!("{file}: line {} with two fields", line + 1),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, line, |l| {
            l.rsplit_once(',').map_or("", |(head, _)| head).to_string()
        })),
        needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 1)],
    });
    // A station that folds back on itself: its point doubled out and back at one z.
    let line = data[700];
    cases.push(Case {
        label: format!("{file}: station folds back at line {}", line + 1),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, line, |l| {
            let f: Vec<&str> = l.split(',').collect();
            let hb: f64 = f[2].trim().parse().expect("number");
            format!("{l}\n{},{},{}\n{l}", f[0], f[1], hb + 1.0)
        })),
        needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 3)],
    });
    // z decreasing within a station: the line repeated after its successor.
    let line = data[900];
    cases.push(Case {
        label: format!("{file}: z decreasing at line {}", line + 2),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, line + 1, |l| {
            let previous = text.lines().nth(line).unwrap_or("");
            format!("{l}\n{previous}")
        })),
        needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 3)],
    });
    let line = data[1100];
    cases.push(Case {
        label: format!("{file}: negative half breadth at line {}", line + 1),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, line, |l| with_field(l, 2, "-5", ','))),
        needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 1)],
    });
    let line = data[1300];
    cases.push(Case {
        label: format!("{file}: station out of order at line {}", line + 1),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, line, |l| with_field(l, 0, "0.5", ','))),
        needles: vec!["ropax_offsets.csv".into(), format!("line {}", line + 1)],
    });
    cases.push(Case {
        label: format!("{file}: bad header"),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(with_line(&text, 0, |_| "x,z,y".into())),
        needles: vec!["ropax_offsets.csv".into(), "header".into()],
    });
    cases.push(Case {
        label: format!("{file}: empty"),
        cmd: Cmd::Simulate,
        file,
        content: Content::Text(String::new()),
        needles: vec!["ropax_offsets.csv".into(), "header".into()],
    });
    cases.push(Case {
        label: format!("{file}: not UTF-8"),
        cmd: Cmd::Simulate,
        file,
        content: Content::Bytes(b"x_m,z_m,half_breadth_m\n0,0,\xff\n".to_vec()),
        needles: vec![
            "ropax.toml".into(),
            "hull.offsets".into(),
            "ropax_offsets.csv".into(),
        ],
    });
    cases
}

fn wamit_cases() -> Vec<Case> {
    let read = |name: &str| {
        let path = Path::new(BOX_DATA).join(name);
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    };
    let mut cases = Vec::new();
    // The lines of box.1 with a damping column (a finite period).
    let one = read("box.1");
    let damped: Vec<usize> = one
        .lines()
        .enumerate()
        .filter(|(_, l)| l.split_whitespace().count() == 5)
        .map(|(i, _)| i)
        .collect();
    for (file, text, line, field, value) in [
        ("box.1", one.clone(), damped[3], 3, "NaN"),
        ("box.1", one.clone(), damped[10], 4, "1e308"),
        ("box.1", one.clone(), damped[20], 3, "abc"),
        ("box.3", read("box.3"), 5, 4, "inf"),
        ("box.3", read("box.3"), 6, 0, "-1e300"),
        ("box.hst", read("box.hst"), 2, 2, "NaN"),
    ] {
        cases.push(Case {
            label: format!("{file}: line {} field {field} = {value}", line + 1),
            cmd: Cmd::Kernels,
            file,
            content: Content::Text(with_line(&text, line, |l| with_field(l, field, value, ' '))),
            needles: vec![file.into(), format!("line {}", line + 1)],
        });
    }
    let text = read("box.1");
    cases.push(Case {
        label: "box.1: line 5 truncated".into(),
        cmd: Cmd::Kernels,
        file: "box.1",
        content: Content::Text(with_line(&text, 4, |l| {
            l.split_whitespace().take(2).collect::<Vec<_>>().join(" ")
        })),
        needles: vec!["box.1".into(), "line 5".into()],
    });
    cases.push(Case {
        label: "box.3: a FIFO".into(),
        cmd: Cmd::Kernels,
        file: "box.3",
        content: Content::Fifo,
        needles: vec!["box.3:".into(), "a FIFO".into()],
    });
    cases
}

fn special_cases() -> Vec<Case> {
    vec![
        Case {
            label: "offsets CSV is a FIFO".into(),
            cmd: Cmd::Simulate,
            file: "hulls/ropax_offsets.csv",
            content: Content::Fifo,
            needles: vec!["ropax.toml".into(), "hull.offsets".into(), "a FIFO".into()],
        },
        Case {
            label: "offsets CSV is a directory".into(),
            cmd: Cmd::Simulate,
            file: "hulls/ropax_offsets.csv",
            content: Content::Dir,
            needles: vec![
                "ropax.toml".into(),
                "hull.offsets".into(),
                "a directory".into(),
            ],
        },
        Case {
            label: "ship file of the run is a directory".into(),
            cmd: Cmd::Simulate,
            file: "ropax.toml",
            content: Content::Dir,
            needles: vec!["run.toml".into(), "`ship`".into(), "a directory".into()],
        },
        Case {
            label: "ship file of the study is a FIFO".into(),
            cmd: Cmd::Run,
            file: "ropax.toml",
            content: Content::Fifo,
            needles: vec!["study.toml".into(), "`ship`".into(), "a FIFO".into()],
        },
        Case {
            label: "study file is a FIFO".into(),
            cmd: Cmd::Run,
            file: "study.toml",
            content: Content::Fifo,
            needles: vec!["study.toml".into(), "a FIFO".into()],
        },
        Case {
            label: "simulation file is a directory".into(),
            cmd: Cmd::Simulate,
            file: "run.toml",
            content: Content::Dir,
            needles: vec!["run.toml".into(), "a directory".into()],
        },
    ]
}

/// The 100 cases: 36 of the ship file, 16 of the simulation file, 20 of the study file, 14 of
/// the offsets CSV, 8 of the WAMIT files, 6 special files.
fn all_cases() -> Vec<Case> {
    let run = short_run();
    let mut cases = toml_cases("ropax.toml", &config_text("ropax.toml"), Cmd::Simulate, 36);
    cases.extend(toml_cases("run.toml", &run, Cmd::Simulate, 16));
    cases.extend(toml_cases(
        "study.toml",
        &config_text("quickstart.toml"),
        Cmd::Run,
        20,
    ));
    cases.extend(offsets_cases().into_iter().take(14));
    cases.extend(wamit_cases());
    cases.extend(special_cases());
    assert_eq!(
        cases.len(),
        100,
        "{:#?}",
        cases.iter().map(|c| &c.label).collect::<Vec<_>>()
    );
    cases
}

/// A short calm turning circle (200 s of ship time).
fn short_run() -> String {
    config_text("ropax_turning_calm.toml")
        .lines()
        .map(|l| {
            if l.starts_with("duration_s") {
                "duration_s = 200.0".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// A folder with the shipped configs, the simulation file, the study and the box data set.
fn case_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temporary folder");
    let p = dir.path();
    std::fs::create_dir(p.join("hulls")).expect("hulls");
    std::fs::write(p.join("ropax.toml"), config_text("ropax.toml")).expect("ship");
    std::fs::write(
        p.join("hulls/ropax_offsets.csv"),
        config_text("hulls/ropax_offsets.csv"),
    )
    .expect("offsets");
    std::fs::write(p.join("run.toml"), short_run()).expect("run");
    std::fs::write(p.join("study.toml"), config_text("quickstart.toml")).expect("study");
    std::fs::write(p.join("box.toml"), box_ship()).expect("box ship");
    std::fs::write(p.join("box.csv"), box_csv()).expect("box csv");
    for ext in ["1", "3", "3fk", "3sc", "hst"] {
        std::fs::copy(
            Path::new(BOX_DATA).join(format!("box.{ext}")),
            p.join(format!("box.{ext}")),
        )
        .expect("box data");
    }
    dir
}

/// Run the binary in `dir` with a timeout; (exit code, stderr, timed out).
fn invoke(dir: &Path, cmd: Cmd) -> (Option<i32>, String, bool) {
    let args: &[&str] = match cmd {
        Cmd::Simulate => &["simulate", "run.toml", "--out", "out"],
        Cmd::Run => &["run", "study.toml", "--out", "out", "--threads", "1"],
        Cmd::Kernels => &["kernels", "box.toml", "--out", "out"],
    };
    let stderr_path = dir.join("stderr.txt");
    let stderr = std::fs::File::create(&stderr_path).expect("stderr file");
    // `ROLLRISK_MALFORMED_BIN` measures another build of the binary with the same cases
    // (how the figure before a fix was taken).
    let binary = std::env::var_os("ROLLRISK_MALFORMED_BIN").map_or_else(
        || PathBuf::from(env!("CARGO_BIN_EXE_rollrisk")),
        PathBuf::from,
    );
    let mut child = Command::new(binary)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .expect("rollrisk could not be started");
    let started = Instant::now();
    let (code, timed_out) = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break (status.code(), false);
        }
        if started.elapsed() > TIMEOUT {
            child.kill().expect("kill");
            child.wait().expect("wait");
            break (None, true);
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let text = std::fs::read_to_string(&stderr_path).unwrap_or_default();
    (code, text, timed_out)
}

fn make_fifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(status.success(), "mkfifo {}", path.display());
}

/// Set up `case` in a fresh folder, run it and classify the result.
fn outcome(case: &Case) -> (Outcome, String) {
    let dir = case_folder();
    let target: PathBuf = dir.path().join(case.file);
    match &case.content {
        Content::Text(t) => std::fs::write(&target, t).expect("write case"),
        Content::Bytes(b) => std::fs::write(&target, b).expect("write case"),
        Content::Fifo => {
            std::fs::remove_file(&target).expect("remove");
            make_fifo(&target);
        }
        Content::Dir => {
            std::fs::remove_file(&target).expect("remove");
            std::fs::create_dir(&target).expect("dir");
        }
    }
    let (code, stderr, timed_out) = invoke(dir.path(), case.cmd);
    let written = dir.path().join("out").exists();
    let lines: Vec<&str> = stderr.lines().collect();
    let result = if timed_out {
        Outcome::Hang
    } else if stderr.contains("panicked") || code == Some(101) {
        Outcome::Panic
    } else if code == Some(0) {
        Outcome::Accepted
    } else if written {
        Outcome::Written
    } else if code != Some(2) {
        Outcome::ExitCode(code)
    } else if lines.len() != 1
        || !lines[0].starts_with("rollrisk: error: ")
        || case.needles.iter().any(|n| !lines[0].contains(n.as_str()))
    {
        Outcome::Message(stderr.trim().replace('\n', " | "))
    } else {
        Outcome::Clean
    };
    (result, stderr.trim().to_string())
}

/// Run `cases`, print each outcome that is not clean and a tally, and assert all clean.
fn check(cases: &[Case]) {
    let mut tally: std::collections::BTreeMap<String, usize> = Default::default();
    let mut failures = Vec::new();
    for case in cases {
        let (result, stderr) = outcome(case);
        let name = match &result {
            Outcome::ExitCode(c) => format!("exit {c:?}"),
            Outcome::Message(_) => "wrong message".to_string(),
            other => format!("{other:?}").to_lowercase(),
        };
        *tally.entry(name.clone()).or_default() += 1;
        if result != Outcome::Clean {
            failures.push(format!("{name}: {}\n    {stderr}", case.label));
        } else {
            eprintln!("clean: {}\n    {stderr}", case.label);
        }
    }
    eprintln!("{} cases: {tally:?}", cases.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Each generated malformed input is refused cleanly: exit 2, one line naming the file
/// and the key, no panic, no hang, nothing written.
#[test]
#[ignore = "slow: 100 malformed inputs"]
fn err_one_hundred_malformed_inputs_are_refused_cleanly() {
    check(&all_cases());
}

/// A fixed tenth of the generated cases (every tenth of the ship, run, study, offsets
/// and special-file cases) for every test run.
#[test]
fn err_a_sample_of_malformed_inputs_is_refused_cleanly() {
    let sample: Vec<Case> = all_cases()
        .into_iter()
        .filter(|c| c.cmd != Cmd::Kernels)
        .step_by(9)
        .collect();
    assert!(sample.len() >= 10, "{}", sample.len());
    check(&sample);
}

/// The `[propulsion]` keys of the run and the study files: each bad value is refused
/// cleanly, the message naming the file, the key and the allowed range.
#[test]
fn err_bad_propulsion_keys_are_refused_cleanly() {
    let run = short_run();
    let study = config_text("quickstart.toml");
    let mut cases = Vec::new();
    for (file, cmd, text) in [
        ("run.toml", Cmd::Simulate, &run),
        ("study.toml", Cmd::Run, &study),
    ] {
        for (table, key, allowed) in [
            ("control = \"throttle\"", "propulsion.control", "\"speed\""),
            (
                "control = \"speed\"\nmax_rpm = -5.0",
                "propulsion.max_rpm",
                "(0, 1000] rpm",
            ),
            (
                "control = \"speed\"\nrpm_rate_limit_rpm_s = 1e9",
                "propulsion.rpm_rate_limit_rpm_s",
                "(0, 100] rpm/s",
            ),
            (
                "control = \"rpm\"\nmax_rpm = 150.0",
                "propulsion.max_rpm",
                "absent for control = \"rpm\"",
            ),
        ] {
            cases.push(Case {
                label: format!("{file}: [propulsion] {table}"),
                cmd,
                file,
                content: Content::Text(format!("{text}\n[propulsion]\n{table}\n")),
                needles: vec![file.into(), format!("`{key}`"), allowed.into()],
            });
        }
    }
    check(&cases);
}

/// The ship file's `[damping]` with `line` in place of `roll_zeta = 0.05`.
fn ropax_damping(line: &str) -> String {
    let text = config_text("ropax.toml");
    assert!(
        text.contains("roll_zeta = 0.05\n"),
        "the RoPax's [damping] changed"
    );
    text.replace("roll_zeta = 0.05\n", &format!("{line}\n"))
}

/// The roll-damping keys of `[damping]`: an unknown `roll_model`, a linear-model key
/// with `"ikeda"`, a bilge keel given by half, a breadth out of range. Each is one line
/// naming the ship file, the key and the allowed values.
#[test]
fn err_roll_damping_keys_are_refused_cleanly() {
    let case = |label: &str, text: String, needles: &[&str]| Case {
        label: label.into(),
        cmd: Cmd::Simulate,
        file: "ropax.toml",
        content: Content::Text(text),
        needles: needles.iter().map(|s| (*s).to_string()).collect(),
    };
    let cases = vec![
        case(
            "unknown roll model",
            ropax_damping("roll_model = \"quadratic\""),
            &["ropax.toml", "damping.roll_model", "\"linear\", \"ikeda\""],
        ),
        case(
            "roll_zeta with the ikeda model",
            ropax_damping("roll_model = \"ikeda\"\nroll_zeta = 0.05"),
            &["ropax.toml", "damping.roll_zeta", "roll_model = \"ikeda\""],
        ),
        case(
            "bilge keel length without breadth",
            ropax_damping("roll_model = \"ikeda\"\nbilge_keel_length_m = 40.0"),
            &["ropax.toml", "damping.bilge_keel_breadth_m", "(0, 5] m"],
        ),
        case(
            "bilge keel breadth out of range",
            ropax_damping(
                "roll_model = \"ikeda\"\nbilge_keel_length_m = 40.0\nbilge_keel_breadth_m = 50.0",
            ),
            &["ropax.toml", "damping.bilge_keel_breadth_m", "(0, 5] m"],
        ),
        case(
            "bilge keels with the linear model",
            ropax_damping("roll_zeta = 0.05\nbilge_keel_length_m = 40.0"),
            &[
                "ropax.toml",
                "damping.bilge_keel_length_m",
                "roll_model = \"ikeda\"",
            ],
        ),
    ];
    check(&cases);
}
