//! Cost of both settings faces on the Sun–Dhanasekar nonlinear case (Fig 4.1 d): one RK4 step (per
//! simulated second: multiply by 1/dt, printed with each step bench) and the fixed cost of a run before
//! its first step (model set-up, static equilibrium with the initial velocities, stability estimate).
use criterion::{criterion_group, criterion_main, Criterion};
use railfmu::coupled::model::{Model, ModelConfig};
use railfmu::coupled::simulate::highest_omega;
use railfmu::coupled::statics::initial_state;
use railfmu::input::reference;
use railfmu::input::scenario::Settings;
use railfmu::numerics::integrate::Rk4;
use railfmu::track::Law;

fn config(settings: Settings) -> (ModelConfig, f64) {
    let mut sc = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
    sc.settings = settings;
    let (cfg, opts) = sc.build().expect("valid settings");
    (cfg, opts.dt_s)
}

fn step_bench(c: &mut Criterion, name: &str, settings: Settings) {
    let (cfg, dt) = config(settings);
    let mut model = Model::new(cfg);
    let mut y = initial_state(&mut model).expect("static equilibrium").y;
    let mut rk = Rk4::new(y.len());
    let mut t = 0.0;
    println!(
        "{name}: dt = {dt:e} s, {:.0} steps per simulated second",
        1.0 / dt
    );
    c.bench_function(name, |b| {
        b.iter(|| {
            rk.step(&mut model, t, &mut y, dt, |_, _, _| {});
            t += dt;
        })
    });
}

fn fixed_bench(c: &mut Criterion, name: &str, settings: Settings) {
    let (cfg, _) = config(settings);
    c.bench_function(name, |b| {
        b.iter(|| {
            let mut model = Model::new(cfg.clone());
            let init = initial_state(&mut model).expect("static equilibrium");
            highest_omega(&mut model, 0.0, &init.y)
        })
    });
}

fn benches(c: &mut Criterion) {
    step_bench(c, "rk4_step_thesis", Settings::Thesis);
    step_bench(c, "rk4_step_converged", Settings::Converged);
    fixed_bench(c, "fixed_cost_thesis", Settings::Thesis);
    fixed_bench(c, "fixed_cost_converged", Settings::Converged);
}

criterion_group!(name = coupled; config = Criterion::default().sample_size(20); targets = benches);
criterion_main!(coupled);
