//! `railfmu simulate`: one scenario, its time series streamed to `timeseries.csv` as it is computed
//! (memory does not grow with the run), `summary.json` and the contact-force / wheel-acceleration plots.
use super::{create_dir, io, write};
use indicatif::ProgressBar;
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::{run_recording, step_count, Recorder};
use railfmu::error::{Error, Result};
use railfmu::input::scenario::Scenario;
use railfmu::input::units::STANDARD_GRAVITY_M_S2;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Rows kept for the plots: the series is thinned to at most this many (every k-th row).
const PLOT_ROWS: usize = 20_000;
/// Wheels plotted: the two wheelsets of the front bogie.
const PLOTTED: [&str; 4] = ["1L", "1R", "2L", "2R"];

/// Writes each row to the CSV, keeps a thinned copy of the plotted channels, advances the progress bar.
struct CsvRecorder {
    out: BufWriter<File>,
    path: String,
    every: usize,
    rows: usize,
    /// Row index of the next row kept for the plots.
    next_kept: usize,
    /// Columns of the plotted channels: t, then force and acceleration per plotted wheel.
    cols: Vec<usize>,
    kept: Vec<Vec<f64>>,
    bar: ProgressBar,
}

impl CsvRecorder {
    fn err(&self, source: std::io::Error) -> Error {
        Error::Io {
            context: format!("writing {}", self.path),
            source,
        }
    }
}

impl Recorder for CsvRecorder {
    fn start(&mut self, names: &[String], rows: usize) -> Result<()> {
        let col = |n: &str| names.iter().position(|c| c == n).expect("recorded channel");
        self.cols = std::iter::once(col("t_s"))
            .chain(PLOTTED.iter().map(|w| col(&format!("contact_force_{w}_n"))))
            .chain(PLOTTED.iter().map(|w| col(&format!("wheel_acc_{w}_m_s2"))))
            .collect();
        self.every = rows.div_ceil(PLOT_ROWS).max(1);
        self.kept = vec![Vec::with_capacity(rows / self.every + 1); self.cols.len()];
        self.bar.set_length(rows as u64);
        writeln!(self.out, "{}", names.join(",")).map_err(|e| self.err(e))
    }

    fn row(&mut self, row: &[f64]) -> Result<()> {
        for (i, v) in row.iter().enumerate() {
            let sep = if i == 0 { "" } else { "," };
            if let Err(e) = write!(self.out, "{sep}{v:.9e}") {
                return Err(self.err(e));
            }
        }
        writeln!(self.out).map_err(|e| self.err(e))?;
        if self.rows == self.next_kept {
            self.next_kept += self.every;
            for (k, &c) in self.kept.iter_mut().zip(&self.cols) {
                k.push(row[c]);
            }
            self.bar.set_position(self.rows as u64);
        }
        self.rows += 1;
        Ok(())
    }
}

pub fn run(path: &Path, out: &Path) -> Result<()> {
    let scenario = Scenario::load(path)?;
    let (cfg, opts) = scenario.build()?;
    create_dir(out)?;
    // Opened before the run: an unwritable --out fails now, not after it.
    let csv_path = out.join("timeseries.csv");
    let file = File::create(&csv_path).map_err(io(format!("creating {}", csv_path.display())))?;
    let title = validation::plot::scenario_title(&scenario);
    let mut model = Model::new(cfg);
    eprintln!(
        "simulating {} ({} degrees of freedom, {} steps)…",
        path.display(),
        model.layout.dofs(),
        step_count(&opts)
    );
    let mut rec = CsvRecorder {
        out: BufWriter::new(file),
        path: csv_path.display().to_string(),
        every: 1,
        rows: 0,
        next_kept: 0,
        cols: Vec::new(),
        kept: Vec::new(),
        bar: super::progress(0, "rows"),
    };
    let summary = match run_recording(&mut model, &opts, &mut rec) {
        Ok(s) => s,
        Err(e) => {
            // A refused or failed run leaves no partial time series behind.
            rec.bar.finish_and_clear();
            drop(rec);
            let _ = std::fs::remove_file(&csv_path);
            return Err(e);
        }
    };
    rec.bar.finish_and_clear();
    rec.out.flush().map_err(|e| rec.err(e))?;
    let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    write(&out.join("summary.json"), &json)?;
    let t_ms: Vec<f64> = rec.kept[0].iter().map(|t| t * 1e3).collect();
    let thinned = if rec.every > 1 {
        format!(", every {}th row plotted", rec.every)
    } else {
        String::new()
    };
    let n = PLOTTED.len();
    for (file, what, unit, scale, first) in [
        ("contact_force.svg", "Contact force", "P (kN)", 1e-3, 1),
        (
            "wheel_acceleration.svg",
            "Wheel acceleration",
            "a (g)",
            1.0 / STANDARD_GRAVITY_M_S2,
            1 + n,
        ),
    ] {
        let ys: Vec<(&str, Vec<f64>)> = PLOTTED
            .iter()
            .zip(&rec.kept[first..first + n])
            .map(|(w, c)| (*w, c.iter().map(|v| v * scale).collect()))
            .collect();
        validation::plot::lines(
            &out.join(file),
            &format!("{what}: {title}{thinned}"),
            "t (ms)",
            unit,
            &t_ms,
            &ys,
        )?;
    }
    println!("{json}");
    Ok(())
}
