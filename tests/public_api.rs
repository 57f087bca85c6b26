//! The physics library through its public face, as the CLI, the validation crate and the FMUs use it:
//! a reference scenario built, validated and run. A run is reproducible to the bit (fixed-step RK4,
//! no threads), starts from an exact static equilibrium, and sees the strike.
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::input::reference;
use railfmu::input::scenario::Settings;
use railfmu::track::Law;

#[test]
fn a_reference_run_is_reproducible_and_starts_in_equilibrium() {
    for settings in [Settings::Thesis, Settings::Converged] {
        let mut sc = reference::sun_dhanasekar(Law::Nonlinear, Law::Nonlinear);
        sc.settings = settings;
        sc.duration_s = None;
        sc.after_strike_s = Some(0.01);
        let (cfg, opts) = sc.build().expect("the reference scenario is valid");
        cfg.validate().expect("built configurations are valid");
        let a = run(&mut Model::new(cfg.clone()), &opts).unwrap().summary;
        let b = run(&mut Model::new(cfg), &opts).unwrap().summary;
        assert_eq!(
            a.impact_factor.to_bits(),
            b.impact_factor.to_bits(),
            "{settings:?}"
        );
        assert!(
            a.static_residual_n < 1e-6 * 82e3,
            "{settings:?}: static residual {} N",
            a.static_residual_n
        );
        assert!(
            a.impact_factor > 2.0,
            "{settings:?}: the 150 mm flat strikes within the run (impact factor {})",
            a.impact_factor
        );
    }
}
