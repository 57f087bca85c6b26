use railfmu::{model::Model, statics::initial_state, testing::sun_dhanasekar_config};
use std::time::Instant;
fn main() {
    let mut m = Model::new(sun_dhanasekar_config(100));
    let y = initial_state(&mut m).unwrap().y;
    let mut dy = vec![0.0; y.len()];
    let n = 20000;
    let t0 = Instant::now();
    for i in 0..n { m.rhs(1e-6 * i as f64, &y, &mut dy); }
    println!("rhs {:.2} us", t0.elapsed().as_secs_f64() / n as f64 * 1e6);
}
