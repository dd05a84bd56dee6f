//! The `rollrisk` binary end to end: exit codes, error messages and output files.
//!
//! Every test copies the repository's RoPax configs (ship file, offsets CSV, simulation files)
//! into its own temporary folder, edits the copy, runs the binary and checks what a user
//! sees. The rule for bad input (issue 2, and docs/CONVENTIONS.md §Errors) is: exit
//! code 2, exactly one line on stderr naming the file, the key (or the CSV line and
//! column) and the allowed range, and no partial output (`--out` is not created, stdout
//! is empty). A ship with GM ≤ 0 is allowed but warned about. The simulate runs are cut
//! to a few hundred seconds of ship time (a fraction of a second each).

use std::path::{Path, PathBuf};
use std::time::Duration;

use approx::assert_abs_diff_eq;
use assert_cmd::Command;
use rollrisk::io::parquet::{read_parquet, read_parquet_f64_column};
use tempfile::TempDir;

/// The repository's configs.
const CONFIGS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/configs");

/// Longest any single invocation may take before the test fails instead of hanging, s.
const TIMEOUT_S: u64 = 60;

/// Columns `simulate` must write to `timeseries.parquet`.
const TIMESERIES_COLUMNS: [&str; 17] = [
    "t_s",
    "x_m",
    "y_m",
    "z_m",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "u_m_s",
    "v_m_s",
    "w_m_s",
    "p_deg_s",
    "q_deg_s",
    "r_deg_s",
    "rudder_deg",
    "rpm",
    "speed_kn",
    "drift_deg",
];

fn rollrisk() -> Command {
    let mut cmd = assert_cmd::cargo::cargo_bin_cmd!("rollrisk");
    cmd.timeout(Duration::from_secs(TIMEOUT_S));
    cmd
}

fn config_text(name: &str) -> String {
    let path = Path::new(CONFIGS).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `text` with the single occurrence of `from` replaced by `to`.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(
        text.matches(from).count(),
        1,
        "`{from}` must occur exactly once in the config being edited"
    );
    text.replacen(from, to, 1)
}

/// 1-based line of the first line of `text` containing `needle`.
fn line_containing(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("no line contains `{needle}`"))
        + 1
}

/// What one invocation printed.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

impl Run {
    fn of(cmd: &mut Command) -> Run {
        let out = cmd.output().expect("rollrisk could not be started");
        Run {
            code: out.status.code(),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }

    /// Exit 2, one stderr line `rollrisk: error: …` containing every needle, no stdout.
    fn assert_rejected(&self, needles: &[&str]) {
        assert_eq!(self.code, Some(2), "exit code; stderr:\n{}", self.stderr);
        let lines: Vec<&str> = self.stderr.lines().collect();
        assert_eq!(
            lines.len(),
            1,
            "exactly one stderr line, got:\n{}",
            self.stderr
        );
        let line = lines[0];
        assert!(line.starts_with("rollrisk: error: "), "{line}");
        for needle in needles {
            assert!(line.contains(needle), "`{needle}` missing from: {line}");
        }
        assert!(!line.contains("panicked"), "{line}");
        assert_eq!(self.stdout, "", "no partial output on stdout");
    }
}

/// A temporary folder with copies of the RoPax ship file (`ropax.toml`), its offsets
/// (`hulls/ropax_offsets.csv`) and, once written, a simulation file (`run.toml`).
struct Case {
    dir: TempDir,
}

impl Case {
    /// The configs as in the repository.
    fn new() -> Case {
        let dir = tempfile::tempdir().expect("temporary folder");
        std::fs::create_dir(dir.path().join("hulls")).expect("hulls folder");
        let case = Case { dir };
        case.write_ship(&config_text("ropax.toml"));
        case.write_csv(&config_text("hulls/ropax_offsets.csv"));
        case
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    fn ship(&self) -> PathBuf {
        self.path("ropax.toml")
    }

    fn csv(&self) -> PathBuf {
        self.path("hulls/ropax_offsets.csv")
    }

    fn simulation_file(&self) -> PathBuf {
        self.path("run.toml")
    }

    fn out_dir(&self) -> PathBuf {
        self.path("out")
    }

    fn write(&self, path: &Path, text: &str) {
        std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }

    fn write_ship(&self, text: &str) {
        self.write(&self.ship(), text);
    }

    fn write_csv(&self, text: &str) {
        self.write(&self.csv(), text);
    }

    fn write_run(&self, text: &str) {
        self.write(&self.simulation_file(), text);
    }

    /// The repository's simulation file `name` (its `ship = "ropax.toml"` points at our copy)
    /// with `duration_s` cut to `duration_s`.
    fn write_run_from(&self, name: &str, duration_s: f64) -> String {
        let text = config_text(name);
        let line = text
            .lines()
            .find(|l| l.starts_with("duration_s"))
            .expect("simulation file has duration_s");
        let text = edit(&text, line, &format!("duration_s = {duration_s:?}"));
        self.write_run(&text);
        text
    }

    /// A short turning circle (200 s), the default simulation file of the error tests.
    fn write_short_run(&self) -> String {
        self.write_run_from("ropax_turning_calm.toml", 200.0)
    }

    fn simulate(&self) -> Run {
        Run::of(
            rollrisk()
                .arg("simulate")
                .arg(self.simulation_file())
                .arg("--out")
                .arg(self.out_dir()),
        )
    }

    fn hydrostatics(&self, json: bool) -> Run {
        let mut cmd = rollrisk();
        cmd.arg("hydrostatics").arg(self.ship());
        if json {
            cmd.arg("--json");
        }
        Run::of(&mut cmd)
    }

    /// `simulate` with the short run is rejected with `needles`, nothing is written.
    fn assert_simulate_rejected(&self, needles: &[&str]) {
        self.simulate().assert_rejected(needles);
        assert!(
            !self.out_dir().exists(),
            "{} must not be created for bad input",
            self.out_dir().display()
        );
    }

    /// A bad ship file: both `simulate` (short run) and `hydrostatics` reject it.
    fn assert_ship_rejected(&self, needles: &[&str]) {
        self.write_short_run();
        self.assert_simulate_rejected(needles);
        self.hydrostatics(false).assert_rejected(needles);
    }

    fn summary(&self) -> serde_json::Value {
        let path = self.out_dir().join("summary.json");
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    }
}

fn display(path: &Path) -> String {
    path.display().to_string()
}

#[test]
fn err_unknown_ship_key_is_named_with_its_line_and_the_allowed_keys() {
    let case = Case::new();
    let text = edit(
        &config_text("ropax.toml"),
        "draught_m = 6.1\n",
        "draught_m = 6.1\ndraught_mm = 6.1\n",
    );
    case.write_ship(&text);
    let line = format!("line {}", line_containing(&text, "draught_mm"));
    // The allowed range of a key is the list of keys the table accepts.
    case.assert_ship_rejected(&[
        &display(&case.ship()),
        &line,
        "key `hull.draught_mm`",
        "unknown field `draught_mm`",
        "expected one of",
        "`draught_m`",
    ]);
}

#[test]
fn err_unknown_run_key_is_named_with_its_line_and_the_allowed_keys() {
    let case = Case::new();
    let text = edit(
        &case.write_short_run(),
        "rudder_deg = 35.0\n",
        "rudder_angle_deg = 35.0\n",
    );
    case.write_run(&text);
    let line = format!("line {}", line_containing(&text, "rudder_angle_deg"));
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        &line,
        "key `manoeuvre.rudder_angle_deg`",
        "expected one of",
        "`rudder_deg`",
    ]);
}

#[test]
fn err_negative_draught_names_the_key_and_range() {
    let case = Case::new();
    case.write_ship(&edit(
        &config_text("ropax.toml"),
        "draught_m = 6.1\n",
        "draught_m = -1.0\n",
    ));
    case.assert_ship_rejected(&[
        &display(&case.ship()),
        "key `hull.draught_m` = -1",
        "must be in (0, 15] m",
    ]);
}

#[test]
fn err_missing_offsets_file_names_the_key() {
    let case = Case::new();
    case.write_ship(&edit(
        &config_text("ropax.toml"),
        "offsets = \"hulls/ropax_offsets.csv\"",
        "offsets = \"nope.csv\"",
    ));
    case.assert_ship_rejected(&[
        &display(&case.ship()),
        "key `hull.offsets` = \"nope.csv\"",
        "must be a readable offsets CSV relative to the ship file",
    ]);
}

#[test]
fn err_nan_half_breadth_names_the_offsets_line_and_column() {
    let case = Case::new();
    let csv = config_text("hulls/ropax_offsets.csv");
    // Line 10 (the header is line 1): a point of the aftmost station, breadth > 0.
    let line = 10;
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let row = &mut lines[line - 1];
    let comma = row.rfind(',').expect("three columns");
    row.replace_range(comma + 1.., "NaN");
    case.write_csv(&(lines.join("\n") + "\n"));
    case.assert_ship_rejected(&[
        &display(&case.csv()),
        &format!("line {line}, column `half_breadth_m` = NaN"),
        "must be a finite number",
    ]);
}

#[test]
fn err_offsets_station_out_of_order_names_the_line_and_column() {
    let case = Case::new();
    let csv = config_text("hulls/ropax_offsets.csv");
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let x = |l: &str| l.split(',').next().unwrap_or("").to_string();
    // The first row of the sixth station gets an x aft of every station before it.
    let starts: Vec<usize> = (1..lines.len())
        .filter(|&i| i == 1 || x(&lines[i]) != x(&lines[i - 1]))
        .collect();
    let i = starts[5];
    let previous_x = x(&lines[i - 1]);
    let rest = lines[i][x(&lines[i]).len()..].to_string();
    lines[i] = format!("-10.0000{rest}");
    case.write_csv(&(lines.join("\n") + "\n"));
    let previous: f64 = previous_x.parse().expect("a number");
    case.assert_ship_rejected(&[
        &display(&case.csv()),
        &format!("line {}, column `x_m` = -10", i + 1),
        &format!("must be > {previous} (stations in increasing x)"),
    ]);
}

/// Every stderr line is a warning naming the ship file and a key; one of them is about
/// `mass.kg_m` and gives the range of KG for a stable ship.
fn assert_gm_warnings(stderr: &str, ship: &Path) {
    let lines: Vec<&str> = stderr.lines().collect();
    assert!(!lines.is_empty() && lines.len() <= 2, "{stderr}");
    let prefix = format!("rollrisk: warning: {}: key `", ship.display());
    for line in &lines {
        assert!(line.starts_with(&prefix), "{line}");
    }
    let kg = lines
        .iter()
        .find(|l| l.contains("key `mass.kg_m` = 13.5"))
        .unwrap_or_else(|| panic!("no warning about mass.kg_m in:\n{stderr}"));
    assert!(kg.contains("GM = -"), "{kg}");
    assert!(
        kg.contains("the allowed range for a stable ship is kg_m < "),
        "{kg}"
    );
}

#[test]
fn negative_gm_is_warned_not_rejected() {
    let case = Case::new();
    case.write_ship(&edit(
        &config_text("ropax.toml"),
        "kg_m = 10.9\n",
        "kg_m = 13.5\n",
    ));

    let hydro = case.hydrostatics(false);
    assert_eq!(hydro.code, Some(0), "{}", hydro.stderr);
    assert!(hydro.stdout.contains("GZ"), "{}", hydro.stdout);
    assert_gm_warnings(&hydro.stderr, &case.ship());

    case.write_run("ship = \"ropax.toml\"\nduration_s = 20.0\n\n[manoeuvre]\ntype = \"free\"\n");
    let sim = case.simulate();
    assert_eq!(sim.code, Some(0), "{}", sim.stderr);
    assert_gm_warnings(&sim.stderr, &case.ship());
    assert!(case.out_dir().join("timeseries.parquet").is_file());
    let summary = case.summary();
    let warnings = summary["warnings"].as_array().expect("warnings list");
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().is_some_and(|w| w.contains("mass.kg_m"))),
        "{warnings:?}"
    );
}

#[test]
fn err_missing_ship_file_names_the_key() {
    let case = Case::new();
    let text = edit(
        &case.write_short_run(),
        "ship = \"ropax.toml\"",
        "ship = \"missing.toml\"",
    );
    case.write_run(&text);
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        "key `ship` = \"missing.toml\"",
        "must be an existing ship file (path relative to the simulation file)",
    ]);
}

#[test]
fn err_zero_time_step_names_the_range() {
    let case = Case::new();
    let text = edit(&case.write_short_run(), "dt_s = 0.05\n", "dt_s = 0\n");
    case.write_run(&text);
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        "key `dt_s` = 0",
        "must be in [0.0001, 1] s",
    ]);
}

/// Regression: a denormal-small step used to overflow the sample count (a panic) and
/// would otherwise never have finished.
#[test]
fn err_tiny_time_step_is_refused_not_a_panic() {
    let case = Case::new();
    let text = edit(&case.write_short_run(), "dt_s = 0.05\n", "dt_s = 1e-300\n");
    case.write_run(&text);
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        "key `dt_s` = 0.000",
        "must be in [0.0001, 1] s",
    ]);
}

#[test]
fn err_unknown_manoeuvre_type_lists_the_types() {
    let case = Case::new();
    let text = edit(
        &case.write_short_run(),
        "type = \"turning_circle\"",
        "type = \"spiral\"",
    );
    case.write_run(&text);
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        "key `manoeuvre.type` = \"spiral\"",
        "must be one of \"free\", \"roll_decay\", \"turning_circle\", \"zigzag\", \"course_keeping\"",
    ]);
}

#[test]
fn err_rudder_above_the_ship_limit_names_the_range() {
    let case = Case::new();
    let text = edit(
        &case.write_short_run(),
        "rudder_deg = 35.0\n",
        "rudder_deg = 40.0\n",
    );
    case.write_run(&text);
    case.assert_simulate_rejected(&[
        &display(&case.simulation_file()),
        "key `manoeuvre.rudder_deg` = 40",
        "must be in (0, 35] degrees (the ship's rudder limit)",
    ]);
}

#[test]
fn err_three_propellers_are_refused() {
    let case = Case::new();
    case.write_ship(&edit(
        &config_text("ropax.toml"),
        "[propellers]\ncount = 2\n",
        "[propellers]\ncount = 3\n",
    ));
    case.assert_ship_rejected(&[
        &display(&case.ship()),
        "key `propellers.count` = 3",
        "must be 1 or 2",
    ]);
}

#[test]
fn err_toml_syntax_error_names_the_file_and_line() {
    // In the ship file: an unclosed table header.
    let case = Case::new();
    let ship = edit(&config_text("ropax.toml"), "[mass]\n", "[mass\n");
    case.write_ship(&ship);
    let line = format!(": line {}: ", line_containing(&ship, "[mass"));
    case.assert_ship_rejected(&[&display(&case.ship()), &line]);

    // In the simulation file: a doubled `=`.
    let case = Case::new();
    let run = edit(&case.write_short_run(), "dt_s = 0.05\n", "dt_s = = 0.05\n");
    case.write_run(&run);
    let line = format!(": line {}: ", line_containing(&run, "dt_s = ="));
    case.assert_simulate_rejected(&[&display(&case.simulation_file()), &line]);
}

/// Regression: the default rudder execute (60 s) was checked against the duration of
/// every run, so a free or roll-decay run shorter than 60 s was rejected for a key it
/// does not use.
#[test]
fn short_free_and_decay_runs_need_no_execute_time() {
    let case = Case::new();
    for kind in ["free", "roll_decay"] {
        case.write_run(&format!(
            "ship = \"ropax.toml\"\nduration_s = 20.0\n\n[manoeuvre]\ntype = \"{kind}\"\n"
        ));
        let sim = case.simulate();
        assert_eq!(sim.code, Some(0), "{kind}: {}", sim.stderr);
        assert_eq!(sim.stderr, "", "{kind}");
        assert_eq!(case.summary()["end"], "completed", "{kind}");
    }
    // A manoeuvre that uses it still has it checked.
    case.write_run(
        "ship = \"ropax.toml\"\nduration_s = 20.0\n\n[manoeuvre]\ntype = \"turning_circle\"\nspeed_kn = 16.5\n",
    );
    case.simulate().assert_rejected(&[
        &display(&case.simulation_file()),
        "key `manoeuvre.execute_s` = 60",
        "must be in [0, 20] s (within the run)",
    ]);
}

#[test]
fn simulate_turning_circle_writes_timeseries_and_summary() {
    let case = Case::new();
    case.write_short_run();
    let sim = case.simulate();
    assert_eq!(sim.code, Some(0), "{}", sim.stderr);
    assert_eq!(sim.stderr, "");
    assert!(
        sim.stdout.contains("turning_circle: completed"),
        "{}",
        sim.stdout
    );

    let parquet = case.out_dir().join("timeseries.parquet");
    let table = read_parquet(&parquet).expect("timeseries.parquet reads back");
    for name in TIMESERIES_COLUMNS {
        assert!(table.column(name).is_some(), "column `{name}` missing");
    }
    let rows = table.check().expect("consistent table");
    // 200 s sampled every 0.5 s, both ends included.
    assert_eq!(rows, 401);
    let t_s = read_parquet_f64_column(&parquet, "t_s").expect("t_s");
    assert_abs_diff_eq!(t_s[0], 0.0);
    assert_abs_diff_eq!(t_s[rows - 1], 200.0, epsilon = 1e-9);
    let rudder = read_parquet_f64_column(&parquet, "rudder_deg").expect("rudder_deg");
    let max_rudder = rudder.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_abs_diff_eq!(max_rudder, 35.0, epsilon = 1e-9);

    let summary = case.summary();
    assert_eq!(summary["end"], "completed");
    let roll = &summary["roll"];
    let (max, min) = (
        roll["max_deg"].as_f64().expect("roll.max_deg"),
        roll["min_deg"].as_f64().expect("roll.min_deg"),
    );
    assert!(min <= max, "{roll}");
}

#[test]
fn simulate_roll_decay_summary_has_natural_period() {
    let case = Case::new();
    case.write_run_from("ropax_roll_decay.toml", 120.0);
    let sim = case.simulate();
    assert_eq!(sim.code, Some(0), "{}", sim.stderr);
    let summary = case.summary();
    assert_eq!(summary["end"], "completed");
    let period = summary["decay"]["natural_period_s"]
        .as_f64()
        .unwrap_or_else(|| panic!("decay.natural_period_s missing: {summary}"));
    // The ship file fixes the natural roll period at 19 s.
    assert_abs_diff_eq!(period, 19.0, epsilon = 0.5);
}

#[test]
fn simulate_zigzag_summary_has_first_overshoot() {
    let case = Case::new();
    case.write_run_from("ropax_zigzag.toml", 200.0);
    let sim = case.simulate();
    assert_eq!(sim.code, Some(0), "{}", sim.stderr);
    let summary = case.summary();
    assert_eq!(summary["end"], "completed");
    let overshoot = summary["zigzag"]["first_overshoot_deg"]
        .as_f64()
        .unwrap_or_else(|| panic!("zigzag.first_overshoot_deg missing: {summary}"));
    assert!(overshoot > 0.0 && overshoot < 20.0, "{overshoot}");
}

#[test]
fn hydrostatics_json_has_exactly_the_report_keys() {
    let run = Run::of(
        rollrisk()
            .arg("hydrostatics")
            .arg(Path::new(CONFIGS).join("ropax.toml"))
            .arg("--json"),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(run.stderr, "");
    let json: serde_json::Value = serde_json::from_str(&run.stdout).expect("JSON on stdout");
    let object = json.as_object().expect("a JSON object");
    let mut keys: Vec<&str> = object.keys().map(String::as_str).collect();
    keys.sort_unstable();
    let mut expected = vec![
        "volume_m3",
        "lcb_m",
        "kb_m",
        "km_t_m",
        "gm_t_m",
        "bm_l_m",
        "awp_m2",
        "wetted_surface_m2",
        "gz",
    ];
    expected.sort_unstable();
    assert_eq!(keys, expected);
    for (key, value) in object.iter().filter(|(k, _)| *k != "gz") {
        assert!(value.as_f64().is_some_and(f64::is_finite), "{key}: {value}");
    }
    let gz = object["gz"].as_array().expect("gz is a list");
    assert_eq!(gz.len(), 13);
    for (k, point) in gz.iter().enumerate() {
        let point = point.as_object().expect("gz point is an object");
        let mut point_keys: Vec<&str> = point.keys().map(String::as_str).collect();
        point_keys.sort_unstable();
        assert_eq!(point_keys, ["gz_m", "heel_deg"]);
        let heel = point["heel_deg"].as_f64().expect("heel_deg");
        assert_abs_diff_eq!(heel, 5.0 * k as f64);
        assert!(point["gz_m"].as_f64().is_some_and(f64::is_finite));
    }
}

#[test]
fn hydrostatics_table_shows_gz() {
    let run = Run::of(
        rollrisk()
            .arg("hydrostatics")
            .arg(Path::new(CONFIGS).join("ropax.toml")),
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stdout.contains("GZ"), "{}", run.stdout);
}

#[test]
fn help_exits_zero() {
    for args in [&["--help"][..], &["simulate", "--help"][..]] {
        let run = Run::of(rollrisk().args(args));
        assert_eq!(run.code, Some(0), "{args:?}: {}", run.stderr);
        assert!(run.stdout.contains("Usage"), "{args:?}: {}", run.stdout);
    }
}

#[test]
fn unknown_subcommand_exits_two() {
    let run = Run::of(rollrisk().arg("fly"));
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("fly"), "{}", run.stderr);
}

/// `--draught-m 6.1` floats the RoPax at its design waterline: the reference table's
/// 13 766 m³; a draught above the closing height is a usage error naming the flag.
#[test]
fn hydrostatics_at_a_given_draught() {
    let ship = Path::new(CONFIGS).join("ropax.toml");
    let out = rollrisk()
        .args([
            "hydrostatics",
            &display(&ship),
            "--json",
            "--draught-m",
            "6.1",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let volume = v["volume_m3"].as_f64().unwrap();
    assert!((volume - 13766.0).abs() < 1.0, "{volume}");
    let bad = rollrisk()
        .args(["hydrostatics", &display(&ship), "--draught-m", "20"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("`--draught-m` = 20: must be in (0, 15) m"),
        "{err}"
    );
}

/// `kernels` writes the coefficient, a∞ and kernel tables (i, j numbered 1–6) and the
/// figure; the heave a∞ in the table is the strip theory's, about twice the ship's mass
/// for this beamy, shallow hull.
#[test]
fn kernels_writes_tables_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k");
    let ship = Path::new(CONFIGS).join("ropax.toml");
    let status = rollrisk()
        .args(["kernels", &display(&ship), "--out", &display(&out)])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    for f in [
        "coefficients.parquet",
        "added_mass_inf.parquet",
        "kernels.parquet",
        "hydrodynamics.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let table = rollrisk::io::parquet::read_parquet(&out.join("added_mass_inf.parquet")).unwrap();
    let names: Vec<&str> = table.columns().iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["i", "j", "value"]);
    let values = rollrisk::io::parquet::read_parquet_f64_column(
        &out.join("added_mass_inf.parquet"),
        "value",
    )
    .unwrap();
    let a33 = values[2 * 6 + 2];
    assert!(a33 > 1.0e7 && a33 < 1.0e8, "a33∞ = {a33}");
    let k = rollrisk::io::parquet::read_parquet_f64_column(&out.join("kernels.parquet"), "t_s")
        .unwrap();
    assert!(k.len() > 36 * 100);
    // Strip theory writes the excitation too. In the longest waves the heave force is
    // the hydrostatic −ρ g A_wp per metre of elevation (A_wp = 3177.9 m², the hull
    // README), and diffraction vanishes.
    let col = |name: &str| {
        rollrisk::io::parquet::read_parquet_f64_column(&out.join("excitation.parquet"), name)
            .unwrap()
    };
    let (w, heading, fk_re, diff_re) = (
        col("omega_rad_s"),
        col("heading_deg"),
        col("fk_re"),
        col("diff_re"),
    );
    let dof = rollrisk::io::parquet::read_parquet(&out.join("excitation.parquet")).unwrap();
    assert_eq!(
        dof.columns()
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>(),
        [
            "omega_rad_s",
            "heading_deg",
            "dof",
            "fk_re",
            "fk_im",
            "diff_re",
            "diff_im"
        ]
    );
    assert_eq!(w.len(), 100 * 144 * 6);
    let n = (0..w.len())
        .find(|&n| w[n] == w[0] && (heading[n] - 180.0).abs() < 1e-9 && n % 6 == 2)
        .unwrap();
    let hydrostatic = -1025.0 * 9.81 * 3177.9;
    assert!(
        (fk_re[n] / hydrostatic - 1.0).abs() < 0.01,
        "{} vs {hydrostatic}",
        fk_re[n]
    );
    assert!(diff_re[n].abs() < 0.01 * hydrostatic.abs());
}

/// A ship file can name an imported data set: `[hydrodynamics] source = "wamit"` with the
/// Capytaine box-barge fixture (10 × 4 m, draught 2 m, origin on the waterline amidships,
/// CG 1 m below it). `kernels` then writes the excitation table too, with the fixture's
/// five headings (β = 0…180° by 45°, i.e. μ = 0°, 180°…315°) and their mirror images
/// 45°, 90°, 135° on the other side.
#[test]
fn kernels_from_an_imported_wamit_data_set() {
    let dir = tempfile::tempdir().unwrap();
    let ship_path =
        crate::common::write_box_barge(dir.path(), &crate::common::box_barge_wamit_table());
    let out = dir.path().join("k");
    let run = rollrisk()
        .args(["kernels", &display(&ship_path), "--out", &display(&out)])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let headings = rollrisk::io::parquet::read_parquet_f64_column(
        &out.join("excitation.parquet"),
        "heading_deg",
    )
    .unwrap();
    let mut distinct: Vec<i64> = headings.iter().map(|h| h.round() as i64).collect();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct, [0, 45, 90, 135, 180, 225, 270, 315]);
    // A missing data set is a config error naming the key.
    let bad = std::fs::read_to_string(&ship_path).unwrap().replace(
        &crate::common::repo("tests/data/capytaine_box/box")
            .display()
            .to_string(),
        "nope",
    );
    std::fs::write(&ship_path, bad).unwrap();
    let run = rollrisk()
        .args(["kernels", &display(&ship_path), "--out", &display(&out)])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("key `hydrodynamics.files`"), "{err}");
}

/// The wave-model keys of a simulation file: a bad value names the file, the key and the
/// allowed range; a key that needs a `[waves]` table is refused without one. All are
/// checked before any hydrodynamics is computed.
#[test]
fn err_bad_wave_model_keys_name_the_key_and_range() {
    let case = Case::new();
    let seed = config_text("seed_turning_circle.toml");
    let waves_at = seed.find("[waves]").expect("seed has [waves]");
    let (top, waves) = seed.split_at(waves_at);
    for (extra, needles) in [
        (
            "froude_krylov = \"exact\"\n",
            vec![
                "key `froude_krylov` = \"exact\"",
                "\"sectional\", \"panel\" or \"linear\"",
            ],
        ),
        (
            "memory_stages = \"rk4\"\n",
            vec!["key `memory_stages`", "\"interpolated\""],
        ),
        (
            "equations_of_motion = \"fossen\"\n",
            vec![
                "key `equations_of_motion` = \"fossen\"",
                "\"seed\" or \"full_added_mass_coriolis\"",
            ],
        ),
        (
            "memory_s = 0.001\n",
            vec!["key `memory_s` = 0.001", "at least dt_s"],
        ),
        (
            "wave_ramp_s = -5.0\n",
            vec!["key `wave_ramp_s` = -5", "within the run"],
        ),
    ] {
        case.write_run(&format!("{extra}{top}{waves}"));
        case.assert_simulate_rejected(&[&display(&case.simulation_file()), needles[0], needles[1]]);
    }
    // Without a [waves] table the wave-model keys are refused.
    case.write_run(&format!("wave_ramp_s = 10.0\n{top}"));
    case.assert_simulate_rejected(&["key `wave_ramp_s`", "only with a [waves] table"]);
    // A bad sea names its key under `waves.`.
    case.write_run(&format!(
        "{top}{}",
        edit(waves, "hs_m = 4.8", "hs_m = 45.0")
    ));
    case.assert_simulate_rejected(&["key `waves.hs_m` = 45", "(0, 30]"]);
}

/// Issue 5's bad input to `rollrisk run`: an empty grid, a negative speed, unsorted or
/// duplicate thresholds, a T1 outside the spectrum's range, a bad thread count — one
/// line naming the file, the key and the range, exit 2, nothing written.
#[test]
fn err_bad_study_input_names_the_key_and_range() {
    let dir = tempfile::tempdir().expect("temp dir");
    let good = config_text("quickstart.toml").replace(
        "ship = \"ropax.toml\"",
        &format!("ship = \"{}/ropax.toml\"", CONFIGS),
    );
    let cases = [
        (
            "speeds_kn = [8.0, 16.5]",
            "speeds_kn = []",
            "speeds_kn",
            "non-empty",
        ),
        (
            "speeds_kn = [8.0, 16.5]",
            "speeds_kn = [-1.0]",
            "speeds_kn",
            "[0, 40]",
        ),
        (
            "thresholds_deg = [5, 10, 15, 20, 25]",
            "thresholds_deg = [10, 5]",
            "thresholds_deg",
            "increasing",
        ),
        (
            "thresholds_deg = [5, 10, 15, 20, 25]",
            "thresholds_deg = [5, 5]",
            "thresholds_deg",
            "increasing",
        ),
        ("t1_s = [5.9]", "t1_s = [31.0]", "sea.t1_s", "(0, 30]"),
    ];
    for (from, to, key, allowed) in cases {
        let path = dir.path().join("study.toml");
        std::fs::write(&path, edit(&good, from, to)).expect("write");
        let out = dir.path().join("out");
        Run::of(rollrisk().arg("run").arg(&path).arg("--out").arg(&out)).assert_rejected(&[
            "study.toml",
            key,
            allowed,
        ]);
        assert!(!out.exists(), "{to}: nothing may be written");
    }
    let path = dir.path().join("study.toml");
    std::fs::write(&path, &good).expect("write");
    for bad in ["3/2", "0/2", "2", "a/b"] {
        let out = dir.path().join("out");
        Run::of(
            rollrisk()
                .args(["run", "--shard", bad, "--out"])
                .arg(&out)
                .arg(&path),
        )
        .assert_rejected(&[&format!("--shard {bad}"), "K/N"]);
        assert!(!out.exists(), "--shard {bad}: nothing may be written");
    }
    Run::of(rollrisk().args(["run", "--threads", "0"]).arg(&path))
        .assert_rejected(&["--threads", "[1, 1024]"]);
}

/// Issue 7's `--shard auto`: outside a scheduler, and with a scheduler's variables out
/// of range, one line naming the variables and the range, exit 2, nothing written.
#[test]
fn err_shard_auto_without_a_scheduler_or_out_of_range_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("study.toml");
    std::fs::write(
        &path,
        config_text("quickstart.toml").replace(
            "ship = \"ropax.toml\"",
            &format!("ship = \"{}/ropax.toml\"", CONFIGS),
        ),
    )
    .expect("write");
    let out = dir.path().join("out");
    let scheduler_vars = [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_MAX",
        "SLURM_JOB_ID",
        "JOB_COMPLETION_INDEX",
        "ROLLRISK_SHARD_COUNT",
    ];
    let cases = [
        (
            "auto",
            vec![],
            vec![
                "--shard auto",
                "SLURM_ARRAY_TASK_ID",
                "JOB_COMPLETION_INDEX",
            ],
        ),
        (
            "auto/4",
            vec![("SLURM_ARRAY_TASK_ID", "5")],
            vec!["SLURM_ARRAY_TASK_ID = \"5\"", "[1, 4]"],
        ),
        (
            "auto/4",
            vec![("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_MIN", "0")],
            vec!["SLURM_ARRAY_TASK_MIN = 0", "--array=1-4"],
        ),
        (
            "auto",
            vec![("JOB_COMPLETION_INDEX", "0")],
            vec!["JOB_COMPLETION_INDEX", "ROLLRISK_SHARD_COUNT"],
        ),
    ];
    for (shard, vars, needles) in cases {
        let mut cmd = rollrisk();
        for v in scheduler_vars {
            cmd.env_remove(v);
        }
        cmd.envs(vars)
            .args(["run", "--shard", shard, "--out"])
            .arg(&out)
            .arg(&path);
        Run::of(&mut cmd).assert_rejected(&needles);
        assert!(!out.exists(), "--shard {shard}: nothing may be written");
    }
}

/// The Capytaine box barge as a ship file `box.toml` in `dir` with `hydrodynamics` as
/// its `[hydrodynamics]` table, and a short simulation file `run.toml` for it in regular beam
/// waves (the wave model reads the data's excitation).
fn box_barge_with(dir: &Path, hydrodynamics: &str) -> (PathBuf, PathBuf) {
    let ship_path = crate::common::write_box_barge(dir, hydrodynamics);
    let run_path = dir.join("run.toml");
    std::fs::write(
        &run_path,
        "ship = \"box.toml\"\nduration_s = 5.0\nwave_ramp_s = 1.0\n[manoeuvre]\ntype = \"free\"\n\
         [waves]\nspectrum = \"regular\"\nheight_m = 0.1\nperiod_s = 5.0\ndirection_deg = 90.0\n",
    )
    .unwrap();
    (ship_path, run_path)
}

/// A copy of the Capytaine fixture in `dir` (`box.1` … `box.hst`) with `file`'s text
/// passed through `corrupt`, and the box barge using it.
fn corrupted_wamit_box(
    dir: &Path,
    file: &str,
    corrupt: impl Fn(&str) -> String,
) -> (PathBuf, PathBuf) {
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/capytaine_box");
    for ext in ["1", "3", "3fk", "3sc", "hst"] {
        let name = format!("box.{ext}");
        let text = std::fs::read_to_string(fixture.join(&name)).unwrap();
        let text = if name == file { corrupt(&text) } else { text };
        std::fs::write(dir.join(&name), text).unwrap();
    }
    box_barge_with(
        dir,
        "[hydrodynamics]\nsource = \"wamit\"\nfiles = \"box\"\n",
    )
}

/// `text` with field `field` (0-based) of line `line` (1-based) replaced by `value`, or
/// the line cut after `field` fields when `value` is `None`.
fn with_field(text: &str, line: usize, field: usize, value: Option<&str>) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 != line {
                return format!("{l}\n");
            }
            let mut f: Vec<&str> = l.split_whitespace().collect();
            match value {
                Some(v) => f[field] = v,
                None => f.truncate(field),
            }
            format!("{}\n", f.join(" "))
        })
        .collect()
}

/// Both `kernels` and `simulate` refuse a corrupt data set with exit 2 and one line
/// containing every needle, writing nothing.
fn assert_data_set_rejected(dir: &Path, ship: &Path, run: &Path, needles: &[&str]) {
    let k_out = dir.join("k");
    Run::of(rollrisk().args(["kernels", &display(ship), "--out", &display(&k_out)]))
        .assert_rejected(needles);
    assert!(!k_out.exists(), "kernels wrote {}", k_out.display());
    let s_out = dir.join("s");
    Run::of(rollrisk().args(["simulate", &display(run), "--out", &display(&s_out)]))
        .assert_rejected(needles);
    assert!(!s_out.exists(), "simulate wrote {}", s_out.display());
}

/// Malformed WAMIT-format files are bad input: a truncated `.3` line, a NaN in `.1`, an
/// entry of 1e308 in `.1`, an infinity in `.hst`, each named with its file and line.
#[test]
fn err_corrupt_wamit_files_exit_2_naming_file_and_line() {
    // (file, line, field, new value or None to cut the line there, needles)
    type Corruption<'a> = (&'a str, usize, usize, Option<&'a str>, &'a [&'a str]);
    let cases: [Corruption; 4] = [
        ("box.3", 7, 5, None, &["box.3: line 7: 5 fields"]),
        (
            "box.1",
            4,
            3,
            Some("NaN"),
            &["box.1: line 4, field `Abar` = NaN", "finite"],
        ),
        (
            "box.1",
            9,
            3,
            Some("1e308"),
            &[
                "box.1: line 9, field `Abar` = 1e308",
                "magnitude below 1e12",
            ],
        ),
        (
            "box.hst",
            3,
            2,
            Some("inf"),
            &["box.hst: line 3, field `C` = inf", "finite"],
        ),
    ];
    for (file, line, field, value, needles) in cases {
        let dir = tempfile::tempdir().unwrap();
        let (ship, run) =
            corrupted_wamit_box(dir.path(), file, |t| with_field(t, line, field, value));
        assert_data_set_rejected(dir.path(), &ship, &run, needles);
    }
}

/// A ShipX Veres `.re7` cut short after its header is bad input naming the file and the
/// missing line; a NaN in it too.
#[test]
fn err_corrupt_veres_file_exits_2_naming_file_and_line() {
    let header = " HYDRODYNAMIC COEFFICIENTS\n run\n ship\n condition\n\n exported\n";
    for (text, needles) in [
        (
            format!("{header}  0.1025E+04  0.981E+01\n  0.10E+02  0.40E+01  0.20E+01\n"),
            vec!["t.re7: line 9: file ends"],
        ),
        (
            format!("{header}  NaN  0.981E+01\n"),
            vec!["t.re7: line 7", "= NaN", "finite"],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("t.re7"), text).unwrap();
        let (ship, run) = box_barge_with(
            dir.path(),
            "[hydrodynamics]\nsource = \"veres\"\nfiles = \"t.re7\"\n",
        );
        assert_data_set_rejected(dir.path(), &ship, &run, &needles);
    }
}

/// The `--help` text of `rollrisk COMMAND`.
fn help_of(command: &str) -> String {
    let run = Run::of(rollrisk().args([command, "--help"]));
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    run.stdout
}

/// The names under which the help must name the entries of `dir`: a folder as
/// `name/`, a polar diagram `polar_t1_<T1>s.svg` as that pattern.
fn output_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| {
            let entry = entry.expect("entry");
            let name = entry.file_name().to_string_lossy().into_owned();
            if entry.path().is_dir() {
                format!("{name}/")
            } else if name.starts_with("polar_t1_") && name.ends_with("s.svg") {
                "polar_t1_<T1>s.svg".to_string()
            } else {
                name
            }
        })
        .collect();
    names.sort();
    names.dedup();
    names
}

/// `run --help` names every file and folder a study writes (found by running one, so
/// a new output without help fails here), and `--resume` says it keeps runs.
#[test]
fn run_help_names_every_file_a_study_writes() {
    let case = Case::new();
    let study = case.path("tiny.toml");
    case.write(
        &study,
        "ship = \"ropax.toml\"\nseed = 1\nreplicates = 1\nexposure_s = 20.0\nramp_s = 10.0\n\
         speeds_kn = [10.0]\nheadings_deg = [90]\nthresholds_deg = [5]\n\
         [sea]\nspectrum = \"jonswap\"\nt1_s = [8.0]\nhs_m = [3.0]\ncomponents = 30\n",
    );
    let ran = Run::of(
        rollrisk()
            .args(["run", "--quiet", "--out"])
            .arg(case.out_dir())
            .arg(&study),
    );
    assert_eq!(ran.code, Some(0), "{}", ran.stderr);
    let help = help_of("run");
    let names = output_names(&case.out_dir());
    assert!(names.len() >= 8, "{names:?}");
    for name in names {
        assert!(
            help.contains(&name),
            "`run --help` does not name {name}:\n{help}"
        );
    }
    assert!(
        help.contains("its finished runs are kept") && !help.contains("finished cells"),
        "{help}"
    );
    assert!(help.contains("--yes") && help.contains("ROLLRISK_PROGRESS_INTERVAL_S"));
}

/// `kernels --help` names every file the command writes (found by running it).
#[test]
fn kernels_help_names_every_file_it_writes() {
    let case = Case::new();
    let ran = Run::of(
        rollrisk()
            .arg("kernels")
            .arg(case.ship())
            .arg("--out")
            .arg(case.out_dir()),
    );
    assert_eq!(ran.code, Some(0), "{}", ran.stderr);
    let help = help_of("kernels");
    for name in output_names(&case.out_dir()) {
        assert!(
            help.contains(&name),
            "`kernels --help` does not name {name}:\n{help}"
        );
    }
}

/// `simulate --help` names every file the command writes, and the command reports the
/// wall time and the real-time factor, not a "simulated in" time.
#[test]
fn simulate_help_names_every_file_and_reports_wall_time() {
    let case = Case::new();
    case.write_short_run();
    let sim = case.simulate();
    assert_eq!(sim.code, Some(0), "{}", sim.stderr);
    let help = help_of("simulate");
    for name in output_names(&case.out_dir()) {
        assert!(
            help.contains(&name),
            "`simulate --help` does not name {name}:\n{help}"
        );
    }
    assert!(
        sim.stdout.contains("s wall time (") && sim.stdout.contains("× real time"),
        "{}",
        sim.stdout
    );
    assert!(!sim.stdout.contains("simulated in"), "{}", sim.stdout);
}

/// CPU time used by the process `pid` so far (Linux /proc), s.
#[cfg(target_os = "linux")]
fn cpu_time_s(pid: u32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    // Fields after the command name (which may hold spaces): state is the first, utime
    // and stime the 12th and 13th.
    let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    (ticks(11) + ticks(12)) / 100.0
}

/// Ctrl-C during a long `simulate` stops the integration at the next step: exit 130, a
/// line saying so, and the run so far written (summary `end` "interrupted" at a time
/// before the requested duration, the time series up to there).
#[cfg(target_os = "linux")]
#[test]
fn inv_an_interrupted_simulate_writes_the_run_so_far() {
    let case = Case::new();
    case.write_run_from("ropax_turning_calm.toml", 100_000.0);
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_rollrisk"))
        .arg("simulate")
        .arg(case.simulation_file())
        .arg("--out")
        .arg(case.out_dir())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start rollrisk");
    // The calm-water set-up takes a few hundredths of a second of CPU: past 0.5 s the
    // integration is under way (and the handler, installed first, is in place).
    let deadline = std::time::Instant::now() + Duration::from_secs(120);
    while cpu_time_s(child.id()) < 0.5 && std::time::Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill -INT");
    assert!(sent.success());
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut stderr)
        .expect("stderr");
    let status = child.wait().expect("reaped");
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("interrupted at t = ") && stderr.contains("wrote the run so far"),
        "{stderr}"
    );
    let summary = case.summary();
    assert_eq!(summary["end"], "interrupted");
    let end_s = summary["end_time_s"].as_f64().expect("end_time_s");
    assert!(end_s > 0.0 && end_s < 100_000.0, "{end_s}");
    let t_s = read_parquet_f64_column(&case.out_dir().join("timeseries.parquet"), "t_s")
        .expect("the time series so far reads back");
    let last = *t_s.last().expect("rows");
    assert!(last <= end_s && last > end_s - 1.0, "{last} vs {end_s}");
    assert!(case.out_dir().join("roll.svg").is_file());
}

/// The embedded quick-start reads no file of the source tree: a copy of the binary in an
/// empty folder outside the repository sets the study up (ship, offsets, strip theory,
/// kernels) and starts its runs, and the study folder's manifest names the built-in
/// files, not a path of the folder the binary was built in. The test stops the binary
/// once the manifest is written (the set-up is done and the runs have started).
#[test]
fn inv_the_embedded_quickstart_needs_no_source_tree() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let binary = dir.path().join("rollrisk");
    std::fs::copy(env!("CARGO_BIN_EXE_rollrisk"), &binary).expect("copy the binary");
    let out = dir.path().join("out");
    let stderr = std::fs::File::create(dir.path().join("stderr.txt")).expect("stderr");
    let mut child = std::process::Command::new(&binary)
        .args(["run", "--quiet", "--threads", "1", "--out"])
        .arg(&out)
        .current_dir(dir.path())
        .stdout(std::process::Stdio::null())
        .stderr(stderr)
        .spawn()
        .expect("start the copied binary");
    let manifest = out.join("manifest.json");
    let started = std::time::Instant::now();
    let finished = loop {
        if manifest.exists() {
            break None;
        }
        if let Some(status) = child.try_wait().expect("wait") {
            break Some(status);
        }
        assert!(
            started.elapsed() < Duration::from_secs(TIMEOUT_S * 3),
            "no manifest after {} s",
            TIMEOUT_S * 3
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    if finished.is_none() {
        child.kill().expect("stop the copied binary");
        child.wait().expect("wait");
    }
    let errors = std::fs::read_to_string(dir.path().join("stderr.txt")).unwrap_or_default();
    assert!(
        finished.is_none_or(|s| s.success()),
        "the embedded study failed: {errors}"
    );
    // The manifest is written atomically; read it once it is complete.
    let text = std::fs::read_to_string(&manifest).expect("manifest");
    let source_tree = env!("CARGO_MANIFEST_DIR");
    assert!(
        !text.contains(source_tree),
        "the manifest names the source tree {source_tree}: {text}"
    );
    let m: serde_json::Value = serde_json::from_str(&text).expect("manifest json");
    assert_eq!(m["study_base"], "<embedded>", "{text}");
}

/// A study's or run's missing ship file is named by the key `ship`, its value, the file
/// that names it and the resolved path; a directory in its place says it is one.
#[test]
fn err_a_missing_ship_file_names_the_key_the_referring_file_and_the_resolved_path() {
    let case = Case::new();
    let study = case.path("study.toml");
    let out = case.out_dir();
    for (value, what) in [
        ("missing.toml", "does not exist"),
        ("hulls", "is a directory"),
    ] {
        case.write(
            &study,
            &edit(
                &config_text("quickstart.toml"),
                "ship = \"ropax.toml\"",
                &format!("ship = \"{value}\""),
            ),
        );
        Run::of(rollrisk().arg("run").arg(&study).arg("--out").arg(&out)).assert_rejected(&[
            &format!("{}: key `ship` = \"{value}\"", display(&study)),
            "must be an existing ship file (path relative to the study file)",
            &format!("{} {what}", display(&case.path(value))),
        ]);
        assert!(!out.exists());
        case.write_run(&edit(
            &case.write_short_run(),
            "ship = \"ropax.toml\"",
            &format!("ship = \"{value}\""),
        ));
        case.assert_simulate_rejected(&[
            &format!(
                "{}: key `ship` = \"{value}\"",
                display(&case.simulation_file())
            ),
            &format!("{} {what}", display(&case.path(value))),
        ]);
    }
}

/// A simulation file given to `rollrisk run`, and a study file given to `simulate`, say which
/// kind of file they look like and where it goes, instead of "unknown field".
#[test]
fn err_a_file_of_the_other_command_says_what_it_looks_like() {
    let case = Case::new();
    case.write_short_run();
    let study = case.path("study.toml");
    case.write(&study, &config_text("quickstart.toml"));
    let out = case.out_dir();
    Run::of(
        rollrisk()
            .arg("run")
            .arg(case.simulation_file())
            .arg("--out")
            .arg(&out),
    )
    .assert_rejected(&[
        &display(&case.simulation_file()),
        "looks like a simulation file of `rollrisk simulate`",
        "give it to `rollrisk simulate`",
    ]);
    Run::of(
        rollrisk()
            .arg("simulate")
            .arg(&study)
            .arg("--out")
            .arg(&out),
    )
    .assert_rejected(&[
        &display(&study),
        "looks like a study file of `rollrisk run`",
        "give it to `rollrisk run`",
    ]);
    Run::of(
        rollrisk()
            .arg("run")
            .arg(case.ship())
            .arg("--out")
            .arg(&out),
    )
    .assert_rejected(&[&display(&case.ship()), "looks like a ship file"]);
    assert!(!out.exists());
}

/// Non-finite and absurd values of the ship, run and study files are refused naming the
/// file, the key, the value and the range: positions outside the hull's box, NaN and
/// infinity anywhere, an exposure of a nanosecond.
#[test]
fn err_non_finite_and_absurd_values_name_the_file_key_and_range() {
    let ship = config_text("ropax.toml");
    let section = |name: &str, key: &str| {
        let start = ship.find(&format!("[{name}]")).expect("section");
        let body = &ship[start..];
        let l = body
            .lines()
            .find(|l| l.starts_with(&format!("{key} =")))
            .unwrap_or_else(|| panic!("no `{name}.{key}`"));
        (start, l.to_string())
    };
    let set = |name: &str, key: &str, value: &str| {
        let (start, l) = section(name, key);
        let mut text = ship.clone();
        let at = start + ship[start..].find(&l).expect("line");
        text.replace_range(at..at + l.len(), &format!("{key} = {value}"));
        text
    };
    let cases = [
        (
            set("rudders", "x_ap_m", "inf"),
            "rudders.x_ap_m",
            "a finite number",
        ),
        (
            set("rudders", "y_m", "nan"),
            "rudders.y_m",
            "a finite number",
        ),
        (
            set("propellers", "y_m", "-1e300"),
            "propellers.y_m",
            "m to starboard (|y| ≤ the hull's breadth)",
        ),
        (
            set("rudders", "x_ap_m", "1000.0"),
            "rudders.x_ap_m",
            "[−0.2 Lpp, 1.2 Lpp]",
        ),
        (
            edit(
                &ship,
                "[manoeuvring]",
                "[manoeuvring]\nside_force_z_bl_m = nan",
            ),
            "manoeuvring.side_force_z_bl_m",
            "a finite number",
        ),
    ];
    for (text, key, allowed) in cases {
        let case = Case::new();
        case.write_ship(&text);
        case.assert_ship_rejected(&[&display(&case.ship()), &format!("key `{key}`"), allowed]);
    }
    let case = Case::new();
    let study = case.path("study.toml");
    case.write(
        &study,
        &edit(
            &config_text("quickstart.toml"),
            "exposure_s = 600.0",
            "exposure_s = 1e-9",
        ),
    );
    let out = case.out_dir();
    Run::of(rollrisk().arg("run").arg(&study).arg("--out").arg(&out)).assert_rejected(&[
        &display(&study),
        "key `exposure_s` = 0.000000001",
        "[10, 604800] s",
    ]);
    assert!(!out.exists());
}

/// An offsets station that folds back on itself (a horizontal run of its contour that
/// goes out and back in) is refused naming the CSV line and column.
#[test]
fn err_an_offsets_station_that_folds_back_is_refused() {
    let case = Case::new();
    let csv = config_text("hulls/ropax_offsets.csv");
    let row = csv.lines().nth(10).expect("row").to_string();
    let f: Vec<&str> = row.split(',').collect();
    let out_and_back = format!(
        "{row}\n{},{},{}\n{row}",
        f[0],
        f[1],
        1.0 + f[2].parse::<f64>().unwrap()
    );
    case.write_csv(&edit(
        &csv,
        &format!("\n{row}\n"),
        &format!("\n{out_and_back}\n"),
    ));
    case.assert_ship_rejected(&[
        &display(&case.csv()),
        "line 13, column `half_breadth_m`",
        "may not fold back",
    ]);
}

/// Special files are refused before they are opened: a FIFO as the offsets file (which
/// blocked the read forever) and a directory name the ship file and the key.
#[test]
fn err_a_fifo_or_directory_as_an_input_file_is_refused_without_blocking() {
    for make in ["fifo", "dir"] {
        let case = Case::new();
        std::fs::remove_file(case.csv()).expect("remove");
        if make == "fifo" {
            let made = std::process::Command::new("mkfifo")
                .arg(case.csv())
                .status()
                .expect("mkfifo");
            assert!(made.success());
        } else {
            std::fs::create_dir(case.csv()).expect("dir");
        }
        let what = if make == "fifo" {
            "a FIFO"
        } else {
            "a directory"
        };
        case.assert_ship_rejected(&[
            &display(&case.ship()),
            "key `hull.offsets` = \"hulls/ropax_offsets.csv\"",
            &format!("{} is {what}", display(&case.csv())),
        ]);
    }
}

/// A NaN WAMIT body origin is the ship file's key, a bad input (exit 2), not an import
/// option of another name with exit 1.
#[test]
fn err_a_nan_wamit_origin_names_the_ship_file_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let ship_path =
        crate::common::write_box_barge(dir.path(), &crate::common::box_barge_wamit_table());
    let ship = std::fs::read_to_string(&ship_path).unwrap();
    let out = dir.path().join("k");
    for (key, value, allowed) in [
        ("origin_x_ap_m", "nan", "a finite number"),
        ("origin_z_bl_m", "-50.0", "[−T, hull top + 10 m]"),
    ] {
        std::fs::write(&ship_path, format!("{ship}{key} = {value}\n")).unwrap();
        Run::of(rollrisk().args(["kernels", &display(&ship_path), "--out", &display(&out)]))
            .assert_rejected(&[
                &display(&ship_path),
                &format!("key `hydrodynamics.{key}`"),
                allowed,
            ]);
        assert!(!out.exists());
    }
}
