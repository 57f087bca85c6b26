//! `railfmu validate`: every built-in case against the thesis, as a table that reads in a 100-column
//! terminal (or `--wide` markdown, `--json`), with each row's tolerance and one summary line; or the
//! full report with `--report`.
use super::{io, progress};
use clap::Args;
use railfmu::error::{InputError, Result};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use validation::cases::{self, Cause, Row, Status};
use validation::report::sig4;

#[derive(Args)]
pub struct Validate {
    /// Only this case, or every case under a prefix (e.g. `sun-dhanasekar`); the cases are listed
    /// when the name is unknown.
    #[arg(long)]
    case: Option<String>,
    /// JSON array of the rows instead of a table.
    #[arg(long)]
    json: bool,
    /// One markdown row per quantity with every column and the full notes (for wide terminals or
    /// pasting), instead of the 100-column table.
    #[arg(long)]
    wide: bool,
    /// Skip the converged-settings runs (faster).
    #[arg(long)]
    thesis_only: bool,
    /// Write the full validation report (markdown, SVG figures in FILE's directory/report/) instead
    /// of the table, e.g. validation/REPORT.md.
    #[arg(long, value_name = "FILE")]
    report: Option<PathBuf>,
}

pub fn run(v: &Validate) -> Result<()> {
    if let Some(path) = &v.report {
        return report(path);
    }
    let all = cases::registry();
    let selected: Vec<_> = all
        .iter()
        .filter(|c| {
            v.case.as_deref().is_none_or(|n| {
                c.name == n || c.name.strip_prefix(n).is_some_and(|r| r.starts_with('/'))
            })
        })
        .collect();
    if selected.is_empty() {
        let names: Vec<_> = all.iter().map(|c| c.name).collect();
        return Err(InputError::Invalid {
            field: "--case".into(),
            reason: format!("unknown case; known: {}", names.join(", ")),
        }
        .into());
    }
    let pb = progress(selected.len(), "cases");
    let results: Vec<Result<Vec<Row>>> = selected
        .par_iter()
        .map(|c| {
            let r = cases::evaluate(c, v.thesis_only).map(|e| e.rows);
            pb.inc(1);
            r
        })
        .collect();
    pb.finish_and_clear();
    let mut rows = Vec::new();
    for r in results {
        rows.extend(r?);
    }
    if v.json {
        let json = serde_json::to_string_pretty(&rows).expect("rows serialise");
        println!("{json}");
        return Ok(());
    }
    let sources: Vec<(&str, &str)> = selected.iter().map(|c| (c.name, c.source)).collect();
    print!(
        "{}",
        if v.wide {
            wide_table(&rows)
        } else {
            narrow_table(&rows, &sources)
        }
    );
    println!("{}", summary_line(&rows));
    Ok(())
}

fn report(path: &Path) -> Result<()> {
    // Opened (not truncated) before the 40 s of runs: an unwritable path fails now.
    std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(path)
        .map_err(io(format!("opening {}", path.display())))?;
    let pb = progress(
        validation::report::progress_steps(),
        "cases and figure runs",
    );
    validation::report::write(path, &|| pb.inc(1))?;
    pb.finish_and_clear();
    eprintln!("wrote {} and its figures", path.display());
    Ok(())
}

/// Short status label for the narrow table.
fn status(s: Status) -> &'static str {
    match s {
        Status::Reproduced => "reproduced",
        Status::ThesisSettingsOnly(Cause::ShearModulus) => "thesis only: G",
        Status::ThesisSettingsOnly(Cause::Numerics) => "thesis: modes",
        Status::ThesisSettingsOnly(Cause::Reading) => "thesis: reading",
        Status::RecommendedOnly => "recomm. only",
        Status::NotReproduced => "NOT reproduced",
        Status::NoThesisValue => "no thesis value",
    }
}

fn delta(r: &Row) -> String {
    if r.delta_pct.abs() >= 1000.0 {
        format!("{:+.0}", r.delta_pct)
    } else if r.delta_pct.is_finite() {
        format!("{:+.1}", r.delta_pct)
    } else {
        "–".into()
    }
}

/// Table width: fits a 100-column terminal.
const WIDTH: usize = 99;
const QUANTITY: usize = 31;
const NOTE_LINES: usize = 2;

/// Words of `text` in lines of at most `width` characters (a longer word is cut).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let last = lines.last_mut().expect("one line");
        let (n, w) = (last.chars().count(), word.chars().count());
        if n > 0 && n + 1 + w > width {
            lines.push(String::new());
        }
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() {
            last.push(' ');
        }
        last.extend(word.chars().take(width));
    }
    lines
}

/// `text` on one line of at most `width` characters, cut with "…".
fn abbreviate(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(width - 1).collect();
        s.push('…');
        s
    }
}

/// A note above the rows it applies to: at most [`NOTE_LINES`] wrapped lines, the last abbreviated.
fn note_lines(note: &str) -> String {
    let mut lines = wrap(note, WIDTH - 4);
    if lines.len() > NOTE_LINES {
        let rest = lines[NOTE_LINES - 1..].join(" ");
        lines.truncate(NOTE_LINES - 1);
        lines.push(abbreviate(&rest, WIDTH - 4));
    }
    lines.iter().map(|l| format!("  » {l}\n")).collect()
}

/// The 100-column table: rows grouped by case under a header naming the source; the quantity wraps
/// in its column; each note is printed once above the consecutive rows it applies to, wrapped to
/// [`NOTE_LINES`] lines (`--wide` prints everything in full).
fn narrow_table(rows: &[Row], sources: &[(&str, &str)]) -> String {
    let mut out = format!(
        "  {:<QUANTITY$} {:<6} {:>9} {:>9} {:>9} {:>7} {:>4}\n",
        "", "", "thesis", "ours at", "ours at", "", "tol."
    );
    out += &format!(
        "  {:<QUANTITY$} {:<6} {:>9} {:>9} {:>9} {:>7} {:>4} {}\n",
        "quantity", "unit", "value", "thesis", "recomm.", "Δ%", "±%", "status"
    );
    out += "  (ours at thesis settings / with the recommended model; Δ% of ours at thesis settings; » notes)\n";
    out += "  (thesis only / thesis: … = reproduced with the thesis settings only, and what moves the\n   recommended model away: steel's G, the converged modes, or the printed reading)\n";
    let mut i = 0;
    while i < rows.len() {
        let case = &rows[i].case;
        let n = rows[i..].iter().take_while(|r| &r.case == case).count();
        let group = &rows[i..i + n];
        i += n;
        let source = sources
            .iter()
            .find(|(c, _)| c == case)
            .map_or("", |(_, s)| s);
        out += &format!("\n{}\n", abbreviate(&format!("{case} · {source}"), WIDTH));
        let mut note = "";
        for r in group {
            if r.note != note && !r.note.is_empty() {
                out += &note_lines(&r.note);
            }
            note = &r.note;
            let conv = r.ours_recommended.map_or("–".into(), sig4);
            let q = wrap(&r.quantity, QUANTITY - 1);
            out += &format!(
                "  {:<QUANTITY$} {:<6} {:>9} {:>9} {:>9} {:>7} {:>4} {}\n",
                q[0],
                abbreviate(&r.unit, 6),
                sig4(r.thesis),
                sig4(r.ours),
                conv,
                delta(r),
                r.tolerance_pct,
                status(r.status)
            );
            for l in &q[1..] {
                out += &format!("    {l}\n");
            }
        }
    }
    out.push('\n');
    out
}

/// Every column and the full notes, as markdown.
fn wide_table(rows: &[Row]) -> String {
    let mut out = String::from("| case | quantity | unit | thesis | ours (thesis settings) | Δ% | ours (recommended) | Δ% | converged, printed G | tolerance ±% | status | note |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.case,
            r.quantity,
            r.unit,
            sig4(r.thesis),
            sig4(r.ours),
            delta(r),
            r.ours_recommended.map_or("–".into(), sig4),
            r.delta_recommended_pct
                .map_or("–".into(), |d| format!("{d:+.1}")),
            r.ours_printed_g.map_or("–".into(), sig4),
            r.tolerance_pct,
            r.status.label(),
            r.note
        );
    }
    out.push('\n');
    out
}

/// One line: how many rows are reproduced by both faces, by one only, by neither, and without a
/// thesis value.
fn summary_line(rows: &[Row]) -> String {
    let n = |f: fn(Status) -> bool| rows.iter().filter(|r| f(r.status)).count();
    format!(
        "{} rows: {} reproduced, {} with the thesis settings only, {} with the recommended model only,\n  {} not reproduced, {} no thesis value",
        rows.len(),
        n(|s| s == Status::Reproduced),
        n(|s| matches!(s, Status::ThesisSettingsOnly(_))),
        n(|s| s == Status::RecommendedOnly),
        n(|s| s == Status::NotReproduced),
        n(|s| s == Status::NoThesisValue)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_and_abbreviate_keep_the_width() {
        let t = "a quantity name that is much longer than its column";
        assert!(wrap(t, 12).iter().all(|l| l.chars().count() <= 12));
        assert_eq!(wrap(t, 12).join(" "), t);
        assert_eq!(abbreviate("abcdef", 4), "abc…");
        assert_eq!(abbreviate("abc", 4), "abc");
    }
}
