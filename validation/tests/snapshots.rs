//! Every built-in case, evaluated once with each face (thesis settings, recommended, printed G): its metrics (4 significant
//! digits) and, for the Fig 4.1 and sec. 4.3 cases, down-sampled histories, as insta snapshots; and
//! the committed report must equal a fresh one. CI runs with `INSTA_UPDATE=no`.
use std::sync::OnceLock;
use validation::cases::Evaluation;
use validation::report::{self, sig4};

fn evaluations() -> &'static [(&'static str, Evaluation)] {
    static E: OnceLock<Vec<(&'static str, Evaluation)>> = OnceLock::new();
    E.get_or_init(|| report::evaluate_all().expect("every case evaluates"))
}

fn snapshot_name(case: &str) -> String {
    case.replace('/', "__")
}

#[test]
fn every_case_matches_its_snapshot() {
    for (name, e) in evaluations() {
        let mut text = String::from(
            "quantity | unit | thesis | ours (thesis settings) | ours (recommended) | converged, printed G | verdict\n",
        );
        let opt = |v: Option<f64>| v.map_or("–".into(), sig4);
        for r in &e.rows {
            text.push_str(&format!(
                "{} | {} | {} | {} | {} | {} | {}\n",
                r.quantity,
                r.unit,
                sig4(r.thesis),
                sig4(r.ours),
                opt(r.ours_recommended),
                opt(r.ours_printed_g),
                r.status.label()
            ));
        }
        insta::assert_snapshot!(snapshot_name(name), text);
    }
}

#[test]
fn fig41_and_sec43_histories_match_their_snapshots() {
    for (name, e) in evaluations()
        .iter()
        .filter(|(n, _)| n.starts_with("sun-dhanasekar") || *n == "single-flat-100kmh")
    {
        for (face, r) in &e.runs {
            insta::assert_snapshot!(
                format!("{}__history_{}", snapshot_name(name), face.tag()),
                report::history_csv(r, 0.5)
            );
        }
    }
}

#[test]
fn committed_report_is_current() {
    let fresh = report::build_from(evaluations(), None).expect("report builds");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/REPORT.md");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    if fresh != committed {
        let first = fresh
            .lines()
            .zip(committed.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(fresh.lines().count().min(committed.lines().count()));
        panic!(
            "validation/REPORT.md is stale (first difference at line {}): regenerate with `cargo run --release -- validate --report validation/REPORT.md`\n  fresh:     {}\n  committed: {}",
            first + 1,
            fresh.lines().nth(first).unwrap_or(""),
            committed.lines().nth(first).unwrap_or("")
        );
    }
}

#[test]
fn every_thesis_value_has_a_row_with_a_reason_when_not_reproduced() {
    for (name, e) in evaluations() {
        assert!(!e.rows.is_empty(), "{name} has no rows");
        for r in &e.rows {
            if r.status == validation::cases::Status::NotReproduced {
                assert!(
                    !r.note.is_empty(),
                    "{name}: `{}` is not reproduced and gives no reason",
                    r.quantity
                );
            }
        }
    }
}
