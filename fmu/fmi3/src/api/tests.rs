//! The layer's own tests: panic containment and the master's clock.
use super::*;
use crate::{Info, Var};

/// A model that panics when stepped (`PANIC`), or steps doing nothing.
#[derive(Clone)]
struct Test<const PANIC: bool>;
type Boom = Test<true>;

static VARS: [Var; 0] = [];

impl<const PANIC: bool> Slave for Test<PANIC> {
    const INFO: Info = Info {
        model_identifier: "Boom",
        instantiation_token: "{boom}",
        description: "",
        stop_time_s: 1.0,
        step_s: 0.1,
    };
    fn variables() -> &'static [Var] {
        &VARS
    }
    fn new() -> Self {
        Test
    }
    fn get_f64(&self, vr: u32) -> crate::Result<f64> {
        Err(Error::UnknownVariable {
            vr,
            kind: "Float64",
        })
    }
    fn set_f64(&mut self, vr: u32, _: f64) -> crate::Result<()> {
        Err(Error::UnknownVariable {
            vr,
            kind: "Float64",
        })
    }
    fn outputs_in_initialization(&mut self, _: f64) -> crate::Result<()> {
        Ok(())
    }
    fn initialize(&mut self, _: f64) -> crate::Result<()> {
        Ok(())
    }
    fn step(&mut self, _: f64, _: f64) -> crate::Result<()> {
        if PANIC {
            panic!("model bug")
        }
        Ok(())
    }
    fn save(&self, _: &mut Vec<u8>) {}
    fn load(&mut self, _: &[u8]) -> crate::Result<()> {
        Ok(())
    }
}

static LOGGED: std::sync::Mutex<Vec<(fmi3Status, String)>> = std::sync::Mutex::new(Vec::new());

unsafe extern "C" fn record(
    _: fmi3InstanceEnvironment,
    status: fmi3Status,
    _: fmi3String,
    message: fmi3String,
) {
    LOGGED.lock().unwrap().push((
        status,
        CStr::from_ptr(message).to_string_lossy().into_owned(),
    ));
}

/// A master stepping t = k h reaches its stop time: the instance follows the master's clock, so
/// the rounding of a sum of 17 500 steps does not carry the last step past the stop time.
#[test]
fn a_constant_step_master_reaches_its_stop_time() {
    let (name, tok) = (CString::new("q").unwrap(), CString::new("{boom}").unwrap());
    let h = 2e-5;
    unsafe {
        let i = instantiate::<Test<false>>(
            name.as_ptr(),
            tok.as_ptr(),
            0,
            0,
            std::ptr::null_mut(),
            Some(record),
        );
        assert_eq!(enter_initialization::<Test<false>>(i, 0.0, 1, 0.35), OK);
        assert_eq!(exit_initialization::<Test<false>>(i), OK);
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        for k in 0..17_500 {
            let t = k as f64 * h;
            let st = do_step::<Test<false>>(i, t, h, &mut a, &mut b, &mut c, &mut d);
            assert_eq!(st, OK, "step {k} from {t}");
        }
        let st = do_step::<Test<false>>(i, 0.35, h, &mut a, &mut b, &mut c, &mut d);
        assert_eq!(st, ERROR, "a step past the stop time");
        free_instance::<Test<false>>(i);
    }
}

/// The panic test runs in a child process, so that a failure to contain the panic (an abort)
/// cannot take the test runner down with it.
#[test]
fn a_panic_in_the_model_is_contained_in_a_subprocess() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "api::tests::child_panic_flow",
            "--exact",
            "--ignored",
            "--nocapture",
        ])
        .output()
        .expect("child runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "child failed: {text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("1 passed"), "{text}");
}

/// A panic inside the model becomes fmi3Fatal with a log line; afterwards only free is useful and
/// stepping returns an error instead of touching the broken model.
#[test]
#[ignore = "run by a_panic_in_the_model_is_contained_in_a_subprocess"]
fn child_panic_flow() {
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let (name, tok) = (CString::new("b").unwrap(), CString::new("{boom}").unwrap());
    unsafe {
        let i = instantiate::<Boom>(
            name.as_ptr(),
            tok.as_ptr(),
            0,
            0,
            std::ptr::null_mut(),
            Some(record),
        );
        assert!(!i.is_null());
        assert_eq!(enter_initialization::<Boom>(i, 0.0, 0, 0.0), OK);
        assert_eq!(exit_initialization::<Boom>(i), OK);
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        assert_eq!(
            do_step::<Boom>(i, 0.0, 0.1, &mut a, &mut b, &mut c, &mut d),
            FATAL
        );
        assert_eq!(
            do_step::<Boom>(i, 0.0, 0.1, &mut a, &mut b, &mut c, &mut d),
            ERROR
        );
        free_instance::<Boom>(i);
    }
    std::panic::set_hook(prev);
    let log = LOGGED.lock().unwrap();
    assert!(
        log.iter()
            .any(|(s, m)| *s == FATAL && m.contains("model bug")),
        "{log:?}"
    );
}
