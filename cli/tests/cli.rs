//! The `railfmu` binary as a user runs it: bad input gives a clear error naming the field in the
//! user's units and a non-zero exit, partial failures exit non-zero, good input writes its outputs,
//! the example scenarios are the built-in cases, and sweep shards concatenate to the whole sweep.
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_railfmu"))
}

fn scenario(name: &str, body: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railfmu-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

const BASE: &str = "vehicle = \"sun-dhanasekar\"\ntrack = \"thesis-4.1\"\nsettings = \"thesis\"\nmodes = 24\nafter_strike_s = 0.01\nspeed_kmh = 117\nstatic_wheel_load_kn = 82\n";

fn fails_naming(name: &str, extra: &str, field: &str) {
    let p = scenario(name, &format!("{BASE}{extra}"));
    let out = bin()
        .args(["simulate", p.to_str().unwrap(), "--out"])
        .arg(p.with_extension("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{name} should fail");
    assert!(
        err.contains(field),
        "{name}: stderr does not name `{field}`: {err}"
    );
    assert!(!err.contains("panicked"), "{name}: {err}");
}

#[test]
fn bad_scenarios_fail_with_the_field_named() {
    fails_naming(
        "wheel.toml",
        "[[flat]]\nwheel = \"9R\"\nlength_mm = 50\n",
        "9R",
    );
    fails_naming(
        "long.toml",
        "[[flat]]\nwheel = \"1L\"\nlength_mm = 5000\n",
        "flat[0].length_mm",
    );
    fails_naming(
        "nan.toml",
        "[[flat]]\nwheel = \"1L\"\nlength_mm = nan\n",
        "flat[0].length_mm",
    );
    // In the user's units: -50 mm, not the core's -0.05 m.
    fails_naming(
        "negative.toml",
        "[[flat]]\nwheel = \"1L\"\nlength_mm = -50\n",
        "`flat[0].length_mm` must be > 0, got -50",
    );
    fails_naming("key.toml", "colour = \"red\"\n", "colour");
    let p = scenario(
        "neg.toml",
        &BASE.replace("speed_kmh = 117", "speed_kmh = -117"),
    );
    let out = bin()
        .args(["simulate", p.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("speed_kmh"));
}

#[test]
fn unstable_step_is_refused_with_a_suggestion() {
    let p = scenario(
        "dt.toml",
        &format!(
            "{}[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n",
            BASE.replace("modes = 24", "modes = 24\ndt_s = 1e-3")
        ),
    );
    let out = bin()
        .args(["simulate", p.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("unstable") && err.contains("use dt <="),
        "{err}"
    );
}

#[test]
fn simulate_writes_timeseries_summary_and_plots() {
    let p = scenario(
        "ok.toml",
        &format!("{BASE}[[flat]]\nwheel = \"2R\"\nlength_mm = 60\n"),
    );
    let out_dir = p.with_extension("dir");
    let out = bin()
        .args([
            "simulate",
            p.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap())
            .unwrap();
    for key in [
        "impact_factor",
        "peak_contact_force_n",
        "peak_wheel_accel_g",
        "peak_rail_accel_g",
        "loss_of_contact_ms",
        "static_wheel_deflection_mm",
        "steps",
        "wall_time_s",
    ] {
        assert!(summary.get(key).is_some(), "summary lacks {key}");
    }
    assert_eq!(summary["defective_wheel"], "2R");
    assert!(summary["impact_factor"].as_f64().unwrap() > 1.0);
    assert!(summary["peak_contact_force_n"]["4L"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(out_dir.join("timeseries.csv")).unwrap();
    assert!(csv.lines().next().unwrap().contains("contact_force_2R_n"));
    assert!(
        out_dir.join("contact_force.svg").exists()
            && out_dir.join("wheel_acceleration.svg").exists()
    );
}

#[test]
fn validate_lists_every_case_as_json() {
    let out = bin()
        .args(["validate", "--thesis-only", "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    for case in [
        "sun-dhanasekar/linear",
        "sun-dhanasekar/lpad-nlballast",
        "sun-dhanasekar/nlpad-lballast",
        "sun-dhanasekar/nonlinear",
        "single-flat-100kmh",
    ] {
        assert!(rows.iter().any(|r| r["case"] == case), "missing {case}");
    }
    for r in &rows {
        for k in [
            "case",
            "quantity",
            "unit",
            "thesis",
            "ours",
            "ours_recommended",
            "ours_printed_g",
            "status",
            "note",
        ] {
            assert!(r.get(k).is_some(), "row lacks {k}");
        }
    }
    let both = bin()
        .args(["validate", "--case", "mems-design"])
        .output()
        .unwrap();
    let table = String::from_utf8_lossy(&both.stdout);
    assert!(
        both.status.success() && table.contains("thesis settings / with the recommended model"),
        "validate prints both faces: {table}"
    );
    let bad = bin().args(["validate", "--case", "nope"]).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("known"));
}

/// `indicator estimate`: either feature, JSON keys, the bound beyond the range, clear errors.
#[test]
fn indicator_estimate_takes_either_feature() {
    let run = |args: &[&str]| {
        bin()
            .args([
                "indicator",
                "estimate",
                "--speed-kmh",
                "80",
                "--load",
                "full",
            ])
            .args(args)
            .output()
            .unwrap()
    };
    let json = |args: &[&str]| -> serde_json::Value {
        let out = run(args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let v = json(&["--velocity-change-m-s", "0.22", "--json"]);
    assert_eq!(v["feature"], "velocity-change");
    assert!(
        (v["flat_length_mm"].as_f64().unwrap() - 60.0).abs() < 5.0,
        "{v}"
    );
    assert!(v["bound"].is_null());
    let a = json(&["--accel-g", "1000", "--json"]);
    assert_eq!(
        (
            a["feature"].as_str(),
            a["bound"].as_str(),
            a["alarm"].as_bool()
        ),
        (Some("peak-accel"), Some("at-least"), Some(true))
    );
    for bad in [
        &[][..],
        &["--accel-g", "3", "--velocity-change-m-s", "0.2"],
        &["--velocity-change-m-s", "NaN"],
    ] {
        let out = run(bad);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && !err.contains("panicked"),
            "{bad:?}: {err}"
        );
    }
    assert!(
        String::from_utf8_lossy(&run(&["--velocity-change-m-s", "NaN"]).stderr)
            .contains("--velocity-change-m-s")
    );
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/scenarios")
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// Fails with a non-zero exit, an stderr naming `what`, and no panic.
fn refused(args: &[&str], what: &str) {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} should fail");
    assert!(
        err.contains(what),
        "{args:?}: stderr does not name `{what}`: {err}"
    );
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn bad_command_line_values_are_refused_in_the_users_units() {
    refused(
        &["beam", "mass", "--speed-kmh=-10"],
        "`--speed-kmh` must be > 0, got -10",
    );
    refused(
        &["beam", "mass", "--speed-kmh", "-10"],
        "`--speed-kmh` must be > 0",
    );
    refused(
        &["beam", "mass", "--speed-kmh", "100", "--modes", "0"],
        "--modes",
    );
    for accel in [["--accel-g=-5"].as_slice(), &["--accel-g", "-5"]] {
        let mut args = vec![
            "indicator",
            "estimate",
            "--speed-kmh",
            "80",
            "--load",
            "full",
        ];
        args.extend(accel);
        refused(&args, "`--accel-g` must be > 0");
    }
    refused(
        &[
            "indicator",
            "estimate",
            "--velocity-change-m-s",
            "-0.1",
            "--speed-kmh",
            "80",
            "--load",
            "full",
        ],
        "`--velocity-change-m-s` must be > 0",
    );
    refused(
        &[
            "indicator",
            "estimate",
            "--accel-g",
            "5",
            "--speed-kmh",
            "80",
            "--load",
            "half",
        ],
        "full",
    );
    // These looped without bound or wrote error rows with exit 0.
    refused(&["cosim", "--steps", "0"], "`--steps` must be > 0");
    refused(&["cosim", "--steps=-1e-5"], "`--steps` must be > 0");
    refused(&["cosim", "--steps", "1e-15"], "more than the 1e10");
    refused(&["convergence", "--modes", "0"], "`--modes` must be > 0");
    refused(&["modes", "vehicle", "--preset", "nope"], "freight");
}

#[test]
fn mems_respond_reads_its_header() {
    let file = |name: &str, body: &str| scenario(name, body).to_str().unwrap().to_string();
    let si = file("si.csv", "t_s,accel_m_s2\n0,0\n0.001,9.80665\n0.002,0\n");
    let g = file("g.csv", "t_ms,accel_g\n0,0\n1,1\n2,0\n");
    let a = run(&["mems", "respond", "--input", &si]);
    let b = run(&["mems", "respond", "--input", &g]);
    assert!(a.status.success() && b.status.success());
    assert_eq!(a.stdout, b.stdout, "t_ms,accel_g is converted to SI");
    assert_eq!(String::from_utf8_lossy(&a.stdout).lines().count(), 4);
    refused(
        &[
            "mems",
            "respond",
            "--input",
            &file("bare.csv", "0,0\n0.001,1\n"),
        ],
        "no header",
    );
    refused(
        &[
            "mems",
            "respond",
            "--input",
            &file("unk.csv", "t,a\n0,0\n0.001,1\n"),
        ],
        "unknown header `t,a`",
    );
}

#[test]
fn a_run_that_ends_before_the_strike_is_refused() {
    // The strike is 0.12 s of travel after the start: a 20 ms run would report an impact factor of 1.
    let p = scenario(
        "early.toml",
        &format!(
            "{}[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n",
            BASE.replace("settings = \"thesis\"\nmodes = 24\n", "") // the recommended lead-in
                .replace("after_strike_s = 0.01", "duration_s = 0.02")
        ),
    );
    refused(
        &["simulate", p.to_str().unwrap()],
        "ends before the first strike at 0.1200 s",
    );
}

#[test]
fn sweeps_refuse_empty_axes_and_exit_non_zero_on_failed_runs() {
    let base = "vehicle = \"freight\"\ntrack = \"thesis-4.3\"\nsettings = \"thesis\"\nmodes = 24\nspeed_kmh = 100\nstatic_wheel_load_kn = 103\nduration_s = 0.3\n[[flat]]\nwheel = \"1L\"\nlength_mm = 50\n[grid]\n";
    let sweep = |name: &str, grid: &str| {
        let p = scenario(name, &format!("{base}{grid}"));
        let dir = p.with_extension("dir");
        (
            run(&["sweep", p.to_str().unwrap(), "--out", dir.to_str().unwrap()]),
            dir,
        )
    };
    let (out, _) = sweep("empty.toml", "speeds_kmh = []\n");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("grid.speeds_kmh"));
    let (out, _) = sweep("negative.toml", "speeds_kmh = [-10, 100]\n");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("speed_kmh = -10"));
    // At 500 km/h the car leaves the 60 m track within 0.3 s: one run fails, the CSV keeps both rows.
    let (out, dir) = sweep("offtrack.toml", "speeds_kmh = [100, 500]\n");
    assert!(!out.status.success(), "a failed run must fail the sweep");
    assert!(String::from_utf8_lossy(&out.stderr).contains("1 of 2 runs failed"));
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 3);
    assert!(
        rows[1].ends_with(',') && rows[2].contains("leaves the track"),
        "{csv}"
    );
}

/// The CSV without its wall-time column.
fn without_wall_time(csv: &str) -> Vec<String> {
    let col = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .position(|c| c == "wall_time_s")
        .unwrap();
    csv.lines()
        .map(|l| {
            let mut f: Vec<&str> = l.split(',').collect();
            f.remove(col);
            f.join(",")
        })
        .collect()
}

#[test]
fn sweep_shards_run_as_separate_processes_concatenate_to_the_whole_sweep() {
    let sweep = examples().join("sweep.toml");
    let dir = std::env::temp_dir().join(format!("railfmu-shards-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let spawn = |shard: Option<&str>| {
        let mut c = bin();
        c.args([
            "sweep",
            sweep.to_str().unwrap(),
            "--out",
            out,
            "--jobs",
            "1",
        ]);
        if let Some(s) = shard {
            c.args(["--shard", s]);
        }
        c.spawn().unwrap()
    };
    let children = [spawn(None), spawn(Some("0/2")), spawn(Some("1/2"))];
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let whole = read("sweep.csv");
    let cat = read("sweep-0-of-2.csv") + &read("sweep-1-of-2.csv");
    assert_eq!(whole.lines().count(), 5, "header and 4 runs: {whole}");
    assert_eq!(without_wall_time(&cat), without_wall_time(&whole));
}

#[test]
fn example_scenarios_are_the_built_in_cases_and_run() {
    let cases: Vec<_> = validation::cases::registry()
        .into_iter()
        .filter(|c| c.scenario().is_some())
        .collect();
    let files = std::fs::read_dir(examples()).unwrap().count();
    assert_eq!(
        files,
        cases.len() + 1,
        "one file per simulation case, and sweep.toml"
    );
    for case in &cases {
        let path = examples().join(format!("{}.toml", case.name.replace('/', "-")));
        let file = railfmu::input::scenario::Scenario::load(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let builtin = validation::cases::simulation_scenario(case.name).unwrap();
        assert_eq!(
            toml::to_string(&file).unwrap(),
            toml::to_string(&builtin).unwrap(),
            "{} is not the built-in case {}",
            path.display(),
            case.name
        );
        // `railfmu scenario CASE` prints the same scenario.
        let printed = run(&["scenario", case.name]);
        assert!(printed.status.success());
        let text = String::from_utf8(printed.stdout).unwrap();
        let back = railfmu::input::scenario::Scenario::from_toml(&text, case.name).unwrap();
        assert_eq!(
            toml::to_string(&back).unwrap(),
            toml::to_string(&builtin).unwrap()
        );
        let dir = std::env::temp_dir().join(format!(
            "railfmu-example-{}-{}",
            case.name.replace('/', "-"),
            std::process::id()
        ));
        let out = run(&[
            "simulate",
            path.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert!(
            out.status.success() && dir.join("summary.json").exists(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn help_describes_every_argument() {
    for cmd in [
        &["simulate"][..],
        &["sweep"],
        &["validate"],
        &["scenario"],
        &["cosim"],
        &["convergence"],
        &["beam", "load"],
        &["beam", "mass"],
        &["beam", "dmf"],
        &["mems", "design"],
        &["mems", "respond"],
        &["indicator", "calibrate"],
        &["indicator", "fit"],
        &["indicator", "estimate"],
        &["modes", "vehicle"],
        &["modes", "track"],
    ] {
        let mut args = cmd.to_vec();
        args.push("--help");
        let help = String::from_utf8(run(&args).stdout).unwrap();
        // clap prints an argument without a doc comment as a bare name: every argument line under
        // Arguments/Options must carry a description, on the same line or indented on the next.
        let lines: Vec<&str> = help.lines().collect();
        let indent = |l: &str| l.len() - l.trim_start().len();
        let mut section = false;
        for (k, line) in lines.iter().enumerate() {
            if line.ends_with(':') && !line.starts_with(' ') {
                section = *line == "Arguments:" || *line == "Options:";
                continue;
            }
            let t = line.trim();
            if section && (t.starts_with('-') || t.starts_with('<') || t.starts_with('[')) {
                let next = lines.get(k + 1).copied().unwrap_or("");
                let below = !next.trim().is_empty()
                    && indent(next) > indent(line)
                    && !next.trim().starts_with('-');
                assert!(
                    t.contains("  ") || below,
                    "{cmd:?}: `{t}` has no description\n{help}"
                );
            }
        }
    }
    let help = String::from_utf8(run(&["modes", "vehicle", "--help"]).stdout).unwrap();
    assert!(
        help.contains("freight") && help.contains("sun-dhanasekar"),
        "{help}"
    );
}

/// The whole `validate` table reads in a 100-column terminal (issue 15), with its summary line.
#[test]
fn validate_fits_100_columns() {
    let out = run(&["validate"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let widest = text.lines().map(|l| l.chars().count()).max().unwrap_or(0);
    assert!(widest <= 99, "widest line {widest} characters");
    assert!(text.contains(" rows: ") && text.contains("not reproduced"));
}
