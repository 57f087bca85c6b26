//! `railfmu scenario CASE`: a built-in simulation case as a scenario file to start from.
use railfmu::error::Result;
use railfmu::input::scenario::Scenario;
use validation::cases;

/// Names of the built-in simulation cases (those `simulate` can run).
pub fn simulation_cases() -> Vec<&'static str> {
    cases::registry()
        .iter()
        .filter(|c| c.scenario().is_some())
        .map(|c| c.name)
        .collect()
}

/// A scenario as TOML, every key written out.
pub fn to_toml(s: &Scenario) -> String {
    toml::to_string(s).expect("a scenario serialises to TOML")
}

pub fn run(case: Option<&str>) -> Result<()> {
    let Some(name) = case else {
        println!("built-in simulation cases (`railfmu scenario CASE > file.toml`):");
        for n in simulation_cases() {
            println!("  {n}");
        }
        return Ok(());
    };
    let c = cases::find(name)?;
    let s = cases::simulation_scenario(name)?;
    println!(
        "# Built-in case `{name}` ({}), written out by `railfmu scenario {name}`.\n# Run it with `railfmu simulate FILE --out DIR`; the keys are described in README.md, \"Scenario file\".\n{}",
        c.source,
        to_toml(&s).trim_end()
    );
    Ok(())
}
