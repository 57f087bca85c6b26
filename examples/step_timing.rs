//! Wall time per RK4 step of the Sun–Dhanasekar case (Fig 4.1 d, nonlinear pads and ballast; a), linear,
//! with `linear`), for A/B comparisons of builds on a shared host: the minimum over repeated runs of 0.05 s simulated from the static state.
//! Criterion's figures swing 5–10 % here with the host's load; the minimum of runs alternated between
//! two builds resolves about 3 %.
//!
//! ```text
//! cargo run --release -p railfmu --example step_timing -- thesis 30     # or: converged 30
//! ```
//!
//! Prints `min <µs> median <µs> us/step (<steps> steps x <runs>)`.
use railfmu::coupled::model::Model;
use railfmu::coupled::statics::initial_state;
use railfmu::input::reference;
use railfmu::input::scenario::Settings;
use railfmu::numerics::integrate::Rk4Nystrom;
use railfmu::track::Law;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let settings = match args.next().as_deref() {
        Some("thesis") => Settings::Thesis,
        Some("converged") | None => Settings::Converged,
        Some(other) => return Err(format!("settings {other:?}: use thesis or converged").into()),
    };
    let runs: usize = args.next().map_or(Ok(10), |a| a.parse())?;
    let law = match args.next().as_deref() {
        Some("linear") => Law::Linear,
        Some("nonlinear") | None => Law::Nonlinear,
        Some(other) => return Err(format!("laws {other:?}: use linear or nonlinear").into()),
    };
    let mut sc = reference::sun_dhanasekar(law, law);
    sc.settings = settings;
    let (cfg, opts) = sc.build()?;
    let dt = opts.dt_s;
    let mut model = Model::new(cfg);
    let y0 = initial_state(&mut model)?.y;
    let mut rk = Rk4Nystrom::new(model.layout.npos());
    let steps = (0.05 / dt) as usize;
    let mut times = Vec::with_capacity(runs);
    let mut y = y0.clone();
    for _ in 0..runs.max(1) {
        y.copy_from_slice(&y0);
        let start = std::time::Instant::now();
        for n in 0..steps {
            rk.step(&mut model, n as f64 * dt, &mut y, dt, |_, _, _| {});
        }
        times.push(start.elapsed().as_secs_f64() / steps as f64 * 1e6);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "min {:.3} median {:.3} us/step ({steps} steps x {})",
        times[0],
        times[times.len() / 2],
        times.len()
    );
    Ok(())
}
