//! Cost of one RK4 step of the Sun–Dhanasekar nonlinear case (617 DOF at thesis settings) and of the
//! converged configuration. Per simulated second: multiply by the steps per second (1/dt).
use criterion::{criterion_group, criterion_main, Criterion};
use railfmu::coupled::model::Model;
use railfmu::coupled::statics::initial_state;
use railfmu::input::reference::sun_dhanasekar_config;
use railfmu::numerics::integrate::Rk4;

fn step_bench(c: &mut Criterion, name: &str, modes: usize, cutoff: Option<f64>, dt: f64) {
    let mut cfg = sun_dhanasekar_config(modes);
    cfg.rotary_cutoff_hz = cutoff;
    let mut model = Model::new(cfg);
    let mut y = initial_state(&mut model).expect("static equilibrium").y;
    let mut rk = Rk4::new(y.len());
    let mut t = 0.0;
    c.bench_function(name, |b| {
        b.iter(|| {
            rk.step(&mut model, t, &mut y, dt, |_, _, _| {});
            t += dt;
        })
    });
}

fn benches(c: &mut Criterion) {
    step_bench(c, "rk4_step_thesis_617dof", 100, None, 4.615e-5);
    step_bench(c, "rk4_step_converged_1600modes", 1600, Some(5_000.0), 2e-5);
}

criterion_group!(name = coupled; config = Criterion::default().sample_size(20); targets = benches);
criterion_main!(coupled);
