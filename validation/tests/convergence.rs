//! The committed convergence study (`validation/convergence-*.md`) is current. Its brute force takes
//! minutes, so the check is in two cheap parts: every header, with the fingerprint of the built
//! configuration of every run, is regenerated without simulating (any change of the presets, the
//! reference scenarios, `Settings::Converged`, the default lead-in or the grid makes it stale), and the
//! recommended row of each case is recomputed (a change of the recommended model's results makes it
//! stale). Regenerate with `railfmu convergence --write validation`.
use validation::cases;
use validation::convergence::{
    lead_in_header, recommended_row, study_header, LEAD_IN_FILE, STUDIES, TOLERANCE_PCT,
};

fn committed(file: &str) -> String {
    let path = format!("{}/{file}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

const RERUN: &str = "stale: rerun `railfmu convergence --write validation`";

#[test]
fn committed_headers_match_the_inputs() {
    for s in &STUDIES {
        let fresh = study_header(s).unwrap();
        assert!(
            committed(s.file).starts_with(&fresh),
            "{}: {RERUN}\n{fresh}",
            s.file
        );
    }
    let fresh = lead_in_header().unwrap();
    assert!(
        committed(LEAD_IN_FILE).starts_with(&fresh),
        "{LEAD_IN_FILE}: {RERUN}\n{fresh}"
    );
}

#[test]
fn recommended_rows_are_current() {
    for s in &STUDIES {
        let text = committed(s.file);
        for name in s.cases {
            let row = recommended_row(&cases::find(name).unwrap()).unwrap();
            assert!(
                text.lines().any(|l| l.starts_with(&row)),
                "{}: {name}: {RERUN}; fresh {row}",
                s.file
            );
        }
    }
}

#[test]
fn lead_in_criterion_is_met() {
    assert!(
        committed(LEAD_IN_FILE).contains("changes every case by less than"),
        "{LEAD_IN_FILE}: doubling the lead-in moves a case by more than the criterion"
    );
}

/// The acceptance criterion of issue 14 item 3 on the committed tables (current by the tests above).
#[test]
fn recommended_model_is_within_the_tolerance_of_the_extrapolated_value() {
    for s in &STUDIES {
        assert_eq!(
            committed(s.file)
                .matches(&format!("**within {TOLERANCE_PCT} %**"))
                .count(),
            s.cases.len(),
            "{}: the recommended model is not within {TOLERANCE_PCT} % of the extrapolated value",
            s.file
        );
    }
}
