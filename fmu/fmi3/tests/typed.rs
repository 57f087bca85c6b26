//! The layer's typed variables on a toy model: Int32 and Enumeration values with their bounds, a
//! multi-value set refused whole, outputs in Initialization Mode, a refused step, a non-finite
//! output never returned with OK, and the generated XML read by the `fmi` 0.8 schema.
use railfmu_fmi3::api::*;
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::sys::*;
use railfmu_fmi3::{
    Causality, Causality::*, EnumType, Error, Info, Kind, Result, Slave, Var, Variability,
    Variability::*,
};
use std::ffi::CString;
use std::ptr::null_mut;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

static MODE: EnumType = EnumType {
    name: "Mode",
    description: "how the toy scales",
    items: &[
        ("off", 1, "no output"),
        ("single", 2, "gain x input"),
        ("double", 3, "twice that"),
    ],
};

const fn var(name: &'static str, vr: u32, c: Causality, v: Variability, kind: Kind) -> Var {
    Var {
        name,
        vr,
        causality: c,
        variability: v,
        kind,
        description: "toy",
    }
}

const fn float(start: Option<f64>, min: Option<f64>, max: Option<f64>) -> Kind {
    Kind::Float64 {
        declared_type: "",
        start,
        min,
        max,
    }
}

static VARS: [Var; 8] = [
    var("time", 0, Independent, Continuous, float(None, None, None)),
    var(
        "gain",
        1,
        Parameter,
        Fixed,
        float(Some(1.0), Some(0.0), Some(1e300)),
    ),
    var(
        "count",
        2,
        Parameter,
        Fixed,
        Kind::Int32 {
            start: Some(5),
            min: Some(1),
            max: Some(100),
        },
    ),
    var(
        "mode",
        3,
        Parameter,
        Tunable,
        Kind::Enumeration {
            ty: &MODE,
            start: Some(2),
            min: Some(1),
            max: Some(3),
        },
    ),
    var(
        "on",
        4,
        Parameter,
        Fixed,
        Kind::Boolean { start: Some(true) },
    ),
    var("u", 5, Input, Continuous, float(Some(0.0), None, None)),
    var("y", 6, Output, Continuous, float(None, None, None)),
    var(
        "steps",
        7,
        Output,
        Discrete,
        Kind::Int32 {
            start: None,
            min: None,
            max: None,
        },
    ),
];

/// y = gain · count · u · (mode − 1); refuses steps longer than 1 s.
#[derive(Clone)]
struct Toy {
    gain: f64,
    count: i64,
    mode: i64,
    on: bool,
    u: f64,
    y: f64,
    steps: i64,
}

impl Toy {
    fn compute(&mut self) {
        self.y = self.gain * self.count as f64 * self.u * (self.mode - 1) as f64;
    }
}

impl Slave for Toy {
    const INFO: Info = Info {
        model_identifier: "Toy",
        instantiation_token: "{toy}",
        description: "toy",
        stop_time_s: 1.0,
        step_s: 0.1,
    };
    fn variables() -> &'static [Var] {
        &VARS
    }
    fn new() -> Self {
        Toy {
            gain: 1.0,
            count: 5,
            mode: 2,
            on: true,
            u: 0.0,
            y: 0.0,
            steps: 0,
        }
    }
    fn get_f64(&self, vr: u32) -> Result<f64> {
        match vr {
            1 => Ok(self.gain),
            5 => Ok(self.u),
            6 => Ok(self.y),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "Float64",
            }),
        }
    }
    fn set_f64(&mut self, vr: u32, v: f64) -> Result<()> {
        match vr {
            1 => self.gain = v,
            5 => self.u = v,
            _ => {
                return Err(Error::UnknownVariable {
                    vr,
                    kind: "Float64",
                })
            }
        }
        Ok(())
    }
    fn get_i64(&self, vr: u32) -> Result<i64> {
        match vr {
            2 => Ok(self.count),
            3 => Ok(self.mode),
            7 => Ok(self.steps),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "integer",
            }),
        }
    }
    fn set_i64(&mut self, vr: u32, v: i64) -> Result<()> {
        match vr {
            2 => self.count = v,
            3 => self.mode = v,
            _ => {
                return Err(Error::UnknownVariable {
                    vr,
                    kind: "integer",
                })
            }
        }
        Ok(())
    }
    fn get_bool(&self, vr: u32) -> Result<bool> {
        (vr == 4).then_some(self.on).ok_or(Error::UnknownVariable {
            vr,
            kind: "Boolean",
        })
    }
    fn set_bool(&mut self, _: u32, v: bool) -> Result<()> {
        self.on = v;
        Ok(())
    }
    fn outputs_in_initialization(&mut self, _: f64) -> Result<()> {
        self.compute();
        Ok(())
    }
    fn initialize(&mut self, _: f64) -> Result<()> {
        self.compute();
        Ok(())
    }
    fn step(&mut self, _: f64, h: f64) -> Result<()> {
        if h > 1.0 {
            return Err(Error::StepRefused(format!("{h} s is more than 1 s")));
        }
        self.compute();
        self.steps += 1;
        Ok(())
    }
    fn save(&self, out: &mut Vec<u8>) {
        Writer(out)
            .f64(self.gain)
            .u64(self.count as u64)
            .u64(self.mode as u64)
            .bool(self.on)
            .f64(self.u)
            .f64(self.y)
            .u64(self.steps as u64);
    }
    fn load(&mut self, b: &[u8]) -> Result<()> {
        let mut r = Reader(b);
        *self = Toy {
            gain: r.f64()?,
            count: r.u64()? as i64,
            mode: r.u64()? as i64,
            on: r.bool()?,
            u: r.f64()?,
            y: r.f64()?,
            steps: r.u64()? as i64,
        };
        r.finish()
    }
}

unsafe extern "C" fn quiet(
    _: fmi3InstanceEnvironment,
    _: fmi3Status,
    _: fmi3String,
    _: fmi3String,
) {
}

fn instance() -> fmi3Instance {
    let (n, t) = (CString::new("toy").unwrap(), CString::new("{toy}").unwrap());
    let i = unsafe { instantiate::<Toy>(n.as_ptr(), t.as_ptr(), 0, 0, null_mut(), Some(quiet)) };
    assert!(!i.is_null());
    i
}

fn set_f(i: fmi3Instance, vr: &[u32], v: &[f64]) -> fmi3Status {
    unsafe { set_float64::<Toy>(i, vr.as_ptr(), vr.len(), v.as_ptr(), v.len()) }
}

fn set_i32(i: fmi3Instance, vr: u32, v: i32) -> fmi3Status {
    unsafe { set_int32::<Toy>(i, &vr, 1, &v, 1) }
}

fn set_enum(i: fmi3Instance, vr: u32, v: i64) -> fmi3Status {
    unsafe { set_int64::<Toy>(i, &vr, 1, &v, 1) }
}

fn get_f(i: fmi3Instance, vr: u32) -> (fmi3Status, f64) {
    let mut x = f64::NAN;
    (unsafe { get_float64::<Toy>(i, &vr, 1, &mut x, 1) }, x)
}

fn step(i: fmi3Instance, t: f64, h: f64) -> fmi3Status {
    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
    unsafe { do_step::<Toy>(i, t, h, &mut a, &mut b, &mut c, &mut d) }
}

#[test]
fn typed_values_are_validated_and_applied_whole() {
    let i = instance();
    assert_eq!(set_i32(i, 2, 0), ERROR, "Int32 below min");
    assert_eq!(set_i32(i, 2, 101), ERROR, "Int32 above max");
    assert_eq!(set_i32(i, 2, 10), OK);
    assert_eq!(set_enum(i, 2, 10), ERROR, "an Int32 is not an Enumeration");
    assert_eq!(set_i32(i, 3, 2), ERROR, "an Enumeration is not an Int32");
    assert_eq!(set_enum(i, 3, 4), ERROR, "not an item");
    assert_eq!(set_enum(i, 3, 0), ERROR, "not an item");
    assert_eq!(set_enum(i, 3, 3), OK);
    assert_eq!(set_f(i, &[1], &[-1.0]), ERROR, "Float64 below min");
    assert_eq!(
        set_f(i, &[1, 5, 1], &[2.0, 1.0, f64::NAN]),
        ERROR,
        "NaN in a multi-value set"
    );
    assert_eq!(get_f(i, 1).1, 1.0, "nothing of it applied");
    assert_eq!(get_f(i, 5).1, 0.0, "nothing of it applied");
    assert_eq!(set_f(i, &[6], &[1.0]), ERROR, "an output cannot be set");
    assert_eq!(set_f(i, &[0], &[1.0]), ERROR, "the time cannot be set");
    assert_eq!(
        get_f(i, 6).0,
        ERROR,
        "no outputs before Initialization Mode"
    );
    unsafe { assert_eq!(enter_initialization::<Toy>(i, 0.0, 0, 0.0), OK) };
    assert_eq!(set_f(i, &[1, 5], &[2.0, 3.0]), OK);
    assert_eq!(
        get_f(i, 6),
        (OK, 2.0 * 10.0 * 3.0 * 2.0),
        "output computed in Initialization Mode"
    );
    assert_eq!(set_f(i, &[5], &[1.0]), OK);
    assert_eq!(
        get_f(i, 6),
        (OK, 2.0 * 10.0 * 2.0),
        "recomputed after a set"
    );
    unsafe { assert_eq!(exit_initialization::<Toy>(i), OK) };
    assert_eq!(
        set_i32(i, 2, 7),
        ERROR,
        "fixed parameter after initialization"
    );
    assert_eq!(
        set_enum(i, 3, 1),
        OK,
        "tunable parameter after initialization"
    );
    assert_eq!(set_enum(i, 3, 3), OK);
    assert_eq!(step(i, 0.0, 2.0), ERROR, "a step the model refuses");
    assert_eq!(step(i, 0.0, 0.5), OK, "the instance is still usable");
    assert_eq!(
        step(i, 0.5 + 1e-13, 0.25),
        OK,
        "communication point within the tolerance"
    );
    assert_eq!(step(i, 0.5, 0.25), ERROR, "a past communication point");
    let mut n = 0i32;
    assert_eq!(unsafe { get_int32::<Toy>(i, &7, 1, &mut n, 1) }, OK);
    assert_eq!(n, 2);
    // An overflowing output: the step reports it, the get refuses it.
    assert_eq!(set_f(i, &[5], &[1e308]), OK);
    assert_eq!(
        step(i, 0.75, 0.25),
        ERROR,
        "a non-finite output fails the step"
    );
    assert_eq!(
        get_f(i, 6).0,
        ERROR,
        "a non-finite output is never returned with OK"
    );
    unsafe { free_instance::<Toy>(i) };
}

#[test]
fn model_description_has_typed_variables_and_reads_with_the_fmi_schema() {
    let xml = railfmu_fmi3::xml::model_description::<Toy>();
    for s in [
        "<EnumerationType name=\"Mode\"",
        "<Item name=\"double\" value=\"3\"",
        "<Int32 name=\"count\" valueReference=\"2\" causality=\"parameter\" variability=\"fixed\" description=\"toy\" min=\"1\" max=\"100\" start=\"5\"/>",
        "<Enumeration name=\"mode\" valueReference=\"3\" causality=\"parameter\" variability=\"tunable\" description=\"toy\" declaredType=\"Mode\" min=\"1\" max=\"3\" start=\"2\"/>",
        "canSerializeFMUState=\"true\"",
        "<Category name=\"logEvents\"",
    ] {
        assert!(xml.contains(s), "missing {s} in\n{xml}");
    }
    let md: fmi_schema::fmi3::Fmi3ModelDescription =
        fmi_schema::deserialize(&xml).expect("the fmi 0.8 schema reads it");
    assert_eq!(
        md.model_variables.variables.len(),
        7,
        "all but the Enumeration"
    );
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("Toy.xml");
    std::fs::write(&out, &xml).unwrap();
}
