use railfmu::{model::Model, simulate::*, testing::sun_dhanasekar_config};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let modes: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(100);
    let dt: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(4.615e-5);
    let g: f64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(8.1e9);
    let mut cfg = sun_dhanasekar_config(modes);
    cfg.track.rail_shear_modulus_pa = g;
    if let Some(c) = args.get(4) { cfg.rotary_cutoff_hz = Some(c.parse().unwrap()); }
    let mut m = Model::new(cfg);
    let opts = RunOptions { dt_s: dt, duration_s: 0.06, record_every: 1, observe_sleepers: vec![49], observe_x_m: 30.0 };
    match run(&mut m, &opts) {
        Ok(r) => println!("{}", serde_json::to_string_pretty(&r.summary).unwrap()),
        Err(e) => println!("error: {e}"),
    }
}
