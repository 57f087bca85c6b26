//! `railfmu cosim`: coupling error of the partitioned vehicle/track run against the monolithic one.
use clap::Args;
use railfmu::cases;
use railfmu::cosim::error_table;
use railfmu::error::{InputError, Result};
use railfmu::scenario::Scenario;

#[derive(Args)]
pub struct Cosim {
    /// A built-in simulation case.
    #[arg(long, default_value = "sun-dhanasekar/nonlinear")]
    case: String,
    /// Communication steps (s).
    #[arg(long, value_delimiter = ',', default_value = "1e-5,2e-5,4.615e-5,1e-4")]
    steps: Vec<f64>,
}

pub fn run(c: &Cosim) -> Result<()> {
    let all = cases::registry();
    let case = all
        .iter()
        .find(|k| k.name == c.case)
        .ok_or_else(|| InputError::Invalid {
            field: "--case".into(),
            reason: format!("unknown case `{}`", c.case),
        })?;
    let text = case.scenario().ok_or_else(|| InputError::Invalid {
        field: "--case".into(),
        reason: "not a simulation case".into(),
    })?;
    let (cfg, opts) = Scenario::from_toml(text, case.name)?.build()?;
    println!(
        "case {} (thesis settings; errors against the monolithic run at the same internal step)\n",
        case.name
    );
    print!("{}", error_table(&cfg, &opts, &c.steps)?);
    Ok(())
}
