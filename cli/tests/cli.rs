//! The `railfmu` binary as a user runs it: bad input gives a clear error naming the field, good input
//! writes its outputs.
use std::path::PathBuf;
use std::process::Command;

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

const BASE: &str = "vehicle = \"sun-dhanasekar\"\ntrack = \"thesis-4.1\"\nmodes = 24\nafter_strike_s = 0.01\nspeed_kmh = 117\nstatic_wheel_load_kn = 82\n";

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
        both.status.success()
            && table.contains("ours (thesis settings)")
            && table.contains("ours (recommended)"),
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
            .contains("wheel_velocity_change_m_s")
    );
}
