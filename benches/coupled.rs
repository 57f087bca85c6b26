//! Cost of both settings faces on the Sun–Dhanasekar nonlinear case (Fig 4.1 d): one RK4 step (per
//! simulated second: multiply by 1/dt, printed with each step bench) and the fixed cost of a run before
//! its first step (model set-up, static equilibrium with the initial velocities, stability estimate).
//! Timed in on-CPU time of the benchmark thread, so the figures hold on a loaded shared host.
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{criterion_group, criterion_main, Criterion};
use railfmu::coupled::model::{Model, ModelConfig};
use railfmu::coupled::simulate::highest_omega;
use railfmu::coupled::statics::initial_state;
use railfmu::input::reference;
use railfmu::input::scenario::Settings;
use railfmu::numerics::integrate::Rk4Nystrom;
use railfmu::track::Law;
use std::time::{Duration, Instant};

/// On-CPU time of the calling thread (Linux `/proc/thread-self/schedstat`, first field, ns): time
/// the thread waited for a core is left out. Wall time where the file is missing.
struct CpuTime;

fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// Criterion's own duration formatting (through a static, so its reference lives long enough).
static WALL: WallTime = WallTime;

impl Measurement for CpuTime {
    type Intermediate = (Option<u64>, Instant);
    type Value = Duration;

    fn start(&self) -> Self::Intermediate {
        (thread_cpu_ns(), Instant::now())
    }
    fn end(&self, (cpu, wall): Self::Intermediate) -> Duration {
        match (cpu, thread_cpu_ns()) {
            (Some(a), Some(b)) => Duration::from_nanos(b.saturating_sub(a)),
            _ => wall.elapsed(),
        }
    }
    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }
    fn zero(&self) -> Duration {
        Duration::ZERO
    }
    fn to_f64(&self, d: &Duration) -> f64 {
        d.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        WALL.formatter()
    }
}

/// The case's model, its time step and its duration (s).
fn config(settings: Settings) -> (ModelConfig, f64, f64) {
    let mut sc = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
    sc.settings = settings;
    let (cfg, opts) = sc.build().expect("valid settings");
    (cfg, opts.dt_s, opts.duration_s)
}

/// One step of the case as it runs: the bench restarts from the static state at the end of the case's
/// duration, so every step timed is one of the simulated case (not of wheels run off the track).
fn step_bench(c: &mut Criterion<CpuTime>, name: &str, settings: Settings) {
    let (cfg, dt, duration_s) = config(settings);
    let mut model = Model::new(cfg);
    let y0 = initial_state(&mut model).expect("static equilibrium").y;
    let mut y = y0.clone();
    let mut rk = Rk4Nystrom::new(model.layout.npos());
    let mut t = 0.0;
    println!(
        "{name}: dt = {dt:e} s, {:.0} steps per simulated second",
        1.0 / dt
    );
    c.bench_function(name, |b| {
        b.iter(|| {
            if t >= duration_s {
                y.copy_from_slice(&y0);
                t = 0.0;
            }
            rk.step(&mut model, t, &mut y, dt, |_, _, _| {});
            t += dt;
        })
    });
}

fn fixed_bench(c: &mut Criterion<CpuTime>, name: &str, settings: Settings) {
    let (cfg, ..) = config(settings);
    c.bench_function(name, |b| {
        b.iter(|| {
            let mut model = Model::new(cfg.clone());
            let init = initial_state(&mut model).expect("static equilibrium");
            highest_omega(&mut model, 0.0, &init.y)
        })
    });
}

fn benches(c: &mut Criterion<CpuTime>) {
    step_bench(c, "rk4_step_thesis", Settings::Thesis);
    step_bench(c, "rk4_step_converged", Settings::Converged);
    fixed_bench(c, "fixed_cost_thesis", Settings::Thesis);
    fixed_bench(c, "fixed_cost_converged", Settings::Converged);
}

criterion_group!(name = coupled; config = Criterion::default().with_measurement(CpuTime).sample_size(20); targets = benches);
criterion_main!(coupled);
