//! One variable table per FMU. Each [`Row`] is one FMI variable: its [`Var`] (name, causality,
//! variability, type with start value and bounds, description) and its accessor into the model. The
//! value reference is the row's position, so it is written nowhere; the table drives
//! `Slave::variables`, the get/set dispatch and (through the layer) `modelDescription.xml`.
//! Parameter sets with a core parameter table ([`railfmu::input::table::Table`]) become rows directly
//! ([`Rows::params`]), bounds and docs included.
use railfmu::input::table::{Param, Table as ParamTable};
use railfmu_fmi3::{Causality, EnumType, Error, Kind, Result, Var, Variability};

pub mod enums;
pub mod rail;

/// How a row reads and writes the model `T`; `usize` is the row's index argument (a wheel, a table
/// row).
pub enum Access<T> {
    F64(fn(&T, usize) -> f64, Option<fn(&mut T, usize, f64)>),
    Int(fn(&T, usize) -> i64, Option<fn(&mut T, usize, i64)>),
    Bool(fn(&T, usize) -> bool, Option<fn(&mut T, usize, bool)>),
}

/// One variable.
pub struct Row<T> {
    pub var: Var,
    pub index: usize,
    pub access: Access<T>,
}

/// The rows of one FMU, value reference = position (0 is `time`).
pub struct Rows<T> {
    rows: Vec<Row<T>>,
    vars: Vec<Var>,
}

/// SI unit of a core parameter → the declared type of the model description ("" if it has none;
/// the unit is then in the description).
pub fn declared_type(unit: &str) -> &'static str {
    match unit {
        "m" => "Length",
        "kg" => "Mass",
        "N/m" => "Stiffness",
        "N.s/m" => "Damping",
        "kg.m2" => "Inertia",
        "N" => "Force",
        "s" => "Time",
        "m/s" => "Velocity",
        "rad" => "Angle",
        "Pa" => "Pressure",
        "kg/m" => "MassPerLength",
        "m2" => "Area",
        "m4" => "SecondMomentOfArea",
        "1/m" => "Wavenumber",
        "N/m3" => "CubicStiffness",
        _ => "",
    }
}

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

impl<T: 'static> Rows<T> {
    /// A table with `time` at value reference 0.
    pub fn new() -> Self {
        let mut t = Self {
            rows: Vec::new(),
            vars: Vec::new(),
        };
        t.push(
            "time",
            Causality::Independent,
            Variability::Continuous,
            Kind::Float64 {
                declared_type: "Time",
                start: None,
                min: None,
                max: None,
            },
            "simulation time",
            0,
            Access::F64(|_, _| 0.0, None),
        );
        t
    }

    /// Appends a row; returns its value reference.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        kind: Kind,
        description: impl Into<String>,
        index: usize,
        access: Access<T>,
    ) -> u32 {
        let vr = self.rows.len() as u32;
        let var = Var {
            name: leak(name.into()),
            vr,
            causality,
            variability,
            kind,
            description: leak(description.into()),
        };
        self.rows.push(Row { var, index, access });
        self.vars.push(var);
        vr
    }

    /// Bounds the Float64 variable `vr` to [`min`, `max`] (in the model description, and so checked by
    /// the layer on every set).
    pub fn bound(&mut self, vr: u32, min: f64, max: f64) {
        let bounded = |kind: &mut Kind| {
            if let Kind::Float64 {
                min: lo, max: hi, ..
            } = kind
            {
                (*lo, *hi) = (Some(min), Some(max));
            }
        };
        bounded(&mut self.rows[vr as usize].var.kind);
        bounded(&mut self.vars[vr as usize].kind);
    }

    /// A fixed Float64 parameter.
    #[allow(clippy::too_many_arguments)]
    pub fn parameter(
        &mut self,
        name: impl Into<String>,
        declared_type: &'static str,
        start: f64,
        (min, max): (f64, f64),
        description: impl Into<String>,
        index: usize,
        get: fn(&T, usize) -> f64,
        set: fn(&mut T, usize, f64),
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            Variability::Fixed,
            Kind::Float64 {
                declared_type,
                start: Some(start),
                min: Some(min),
                max: Some(max),
            },
            description,
            index,
            Access::F64(get, Some(set)),
        )
    }

    /// A fixed Enumeration parameter.
    #[allow(clippy::too_many_arguments)]
    pub fn enumeration(
        &mut self,
        name: impl Into<String>,
        ty: &'static EnumType,
        start: i64,
        description: impl Into<String>,
        index: usize,
        get: fn(&T, usize) -> i64,
        set: fn(&mut T, usize, i64),
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            Variability::Fixed,
            Kind::Enumeration {
                ty,
                start: Some(start),
                min: None,
                max: None,
            },
            description,
            index,
            Access::Int(get, Some(set)),
        )
    }

    /// A continuous Float64 output.
    pub fn output(
        &mut self,
        name: impl Into<String>,
        declared_type: &'static str,
        description: impl Into<String>,
        index: usize,
        get: fn(&T, usize) -> f64,
    ) -> u32 {
        self.push(
            name,
            Causality::Output,
            Variability::Continuous,
            Kind::Float64 {
                declared_type,
                start: None,
                min: None,
                max: None,
            },
            description,
            index,
            Access::F64(get, None),
        )
    }

    /// A continuous Float64 input.
    #[allow(clippy::too_many_arguments)]
    pub fn input(
        &mut self,
        name: impl Into<String>,
        declared_type: &'static str,
        start: f64,
        description: impl Into<String>,
        index: usize,
        get: fn(&T, usize) -> f64,
        set: fn(&mut T, usize, f64),
    ) -> u32 {
        self.push(
            name,
            Causality::Input,
            Variability::Continuous,
            Kind::Float64 {
                declared_type,
                start: Some(start),
                min: None,
                max: None,
            },
            description,
            index,
            Access::F64(get, Some(set)),
        )
    }

    /// One fixed parameter per row of the core table `P` (name, unit, bounds, doc from the row),
    /// counts as Int32; `start` is the preset the FMU starts from.
    pub fn params<P: ParamTable>(
        &mut self,
        prefix: &str,
        start: &P,
        get: fn(&T, usize) -> f64,
        set: fn(&mut T, usize, f64),
    ) {
        for (k, p) in P::TABLE.iter().enumerate() {
            let name = format!("{prefix}{}", p.name);
            let doc = format!("{} ({})", p.doc, p.unit);
            let v = (p.get)(start);
            if p.is_count() {
                self.push(
                    name,
                    Causality::Parameter,
                    Variability::Fixed,
                    Kind::Int32 {
                        start: Some(v as i32),
                        min: Some(p.min as i32),
                        max: Some(p.max as i32),
                    },
                    doc,
                    k,
                    Access::F64(get, Some(set)), // an Int32 through the f64 accessor
                );
            } else {
                self.parameter(
                    name,
                    declared_type(p.unit),
                    v,
                    (p.min, p.max),
                    doc,
                    k,
                    get,
                    set,
                );
            }
        }
    }

    pub fn vars(&self) -> &[Var] {
        &self.vars
    }

    fn row(&self, vr: u32, kind: &'static str) -> Result<&Row<T>> {
        self.rows
            .get(vr as usize)
            .ok_or(Error::UnknownVariable { vr, kind })
    }

    pub fn get_f64(&self, m: &T, vr: u32) -> Result<f64> {
        let r = self.row(vr, "Float64")?;
        match (&r.access, r.var.kind) {
            (Access::F64(g, _), Kind::Float64 { .. }) => Ok(g(m, r.index)),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "Float64",
            }),
        }
    }

    pub fn set_f64(&self, m: &mut T, vr: u32, v: f64) -> Result<()> {
        let r = self.row(vr, "Float64")?;
        match (&r.access, r.var.kind) {
            (Access::F64(_, Some(s)), Kind::Float64 { .. }) => {
                s(m, r.index, v);
                Ok(())
            }
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "settable Float64",
            }),
        }
    }

    /// Int32 and Enumeration variables.
    pub fn get_i64(&self, m: &T, vr: u32) -> Result<i64> {
        let r = self.row(vr, "integer")?;
        match &r.access {
            Access::Int(g, _) => Ok(g(m, r.index)),
            Access::F64(g, _) if matches!(r.var.kind, Kind::Int32 { .. }) => {
                Ok(g(m, r.index) as i64)
            }
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "integer",
            }),
        }
    }

    pub fn set_i64(&self, m: &mut T, vr: u32, v: i64) -> Result<()> {
        let r = self.row(vr, "integer")?;
        match &r.access {
            Access::Int(_, Some(s)) => {
                s(m, r.index, v);
                Ok(())
            }
            Access::F64(_, Some(s)) if matches!(r.var.kind, Kind::Int32 { .. }) => {
                s(m, r.index, v as f64);
                Ok(())
            }
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "settable integer",
            }),
        }
    }

    pub fn get_bool(&self, m: &T, vr: u32) -> Result<bool> {
        let r = self.row(vr, "Boolean")?;
        match &r.access {
            Access::Bool(g, _) => Ok(g(m, r.index)),
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "Boolean",
            }),
        }
    }

    pub fn set_bool(&self, m: &mut T, vr: u32, v: bool) -> Result<()> {
        let r = self.row(vr, "Boolean")?;
        match &r.access {
            Access::Bool(_, Some(s)) => {
                s(m, r.index, v);
                Ok(())
            }
            _ => Err(Error::UnknownVariable {
                vr,
                kind: "settable Boolean",
            }),
        }
    }

    /// Sets every input of `m` to its start value (a fresh instance; the parameters' start values are
    /// the model's defaults, which a preset may still change).
    pub fn apply_input_starts(&self, m: &mut T) {
        for r in self
            .rows
            .iter()
            .filter(|r| r.var.causality == Causality::Input)
        {
            match (&r.access, r.var.kind) {
                (Access::F64(_, Some(s)), Kind::Float64 { start: Some(v), .. }) => s(m, r.index, v),
                (Access::F64(_, Some(s)), Kind::Int32 { start: Some(v), .. }) => {
                    s(m, r.index, v as f64)
                }
                (Access::Int(_, Some(s)), Kind::Int32 { start: Some(v), .. }) => {
                    s(m, r.index, v as i64)
                }
                (Access::Int(_, Some(s)), Kind::Enumeration { start: Some(v), .. }) => {
                    s(m, r.index, v)
                }
                (Access::Bool(_, Some(s)), Kind::Boolean { start: Some(v) }) => s(m, r.index, v),
                _ => {}
            }
        }
    }

    /// Writes every settable value (parameters and inputs), in table order.
    pub fn save(&self, m: &T, w: &mut railfmu_fmi3::bytes::Writer) {
        for r in &self.rows {
            match &r.access {
                Access::F64(g, Some(_)) => {
                    w.f64(g(m, r.index));
                }
                Access::Int(g, Some(_)) => {
                    w.u64(g(m, r.index) as u64);
                }
                Access::Bool(g, Some(_)) => {
                    w.bool(g(m, r.index));
                }
                _ => {}
            }
        }
    }

    /// Reads what [`Rows::save`] wrote into `m`, each value checked against its row's bounds.
    pub fn load(&self, m: &mut T, rd: &mut railfmu_fmi3::bytes::Reader) -> Result<()> {
        for r in &self.rows {
            let bad = |v: String| Error::State(format!("`{}` = {v} out of its range", r.var.name));
            match (&r.access, r.var.kind) {
                (Access::F64(_, Some(s)), Kind::Float64 { min, max, .. }) => {
                    let v = rd.f64()?;
                    if !v.is_finite()
                        || min.is_some_and(|lo| v < lo)
                        || max.is_some_and(|hi| v > hi)
                    {
                        return Err(bad(v.to_string()));
                    }
                    s(m, r.index, v);
                }
                (Access::F64(_, Some(s)), Kind::Int32 { min, max, .. }) => {
                    let v = rd.f64()?;
                    let ok = v.fract() == 0.0
                        && min.is_none_or(|lo| v >= lo as f64)
                        && max.is_none_or(|hi| v <= hi as f64);
                    if !ok {
                        return Err(bad(v.to_string()));
                    }
                    s(m, r.index, v);
                }
                (Access::Int(_, Some(s)), kind) => {
                    let v = rd.u64()? as i64;
                    let ok = match kind {
                        Kind::Enumeration { ty, .. } => ty.item(v).is_some(),
                        Kind::Int32 { min, max, .. } => {
                            min.is_none_or(|lo| v >= lo as i64)
                                && max.is_none_or(|hi| v <= hi as i64)
                        }
                        _ => true,
                    };
                    if !ok {
                        return Err(bad(v.to_string()));
                    }
                    s(m, r.index, v);
                }
                (Access::Bool(_, Some(s)), _) => s(m, r.index, rd.bool()?),
                _ => {}
            }
        }
        Ok(())
    }

    /// The value reference of `name` (tests, masters).
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.vars.iter().find(|v| v.name == name).map(|v| v.vr)
    }
}

impl<T: 'static> Default for Rows<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// A core configuration error in the FMUs' variable names: the core names a track-table row
/// `track.<row>` (the scenario's key), the FMUs `track_<row>`.
pub fn config_error(e: railfmu::InputError) -> railfmu_fmi3::Error {
    let e = e.map_field(|f| f.replacen("track.", "track_", 1));
    railfmu_fmi3::Error::invalid("configuration", e.to_string())
}

/// A flat the core refuses, named by the FMU variables of its slot (`what`, e.g.
/// "flat_length_1L_m / flat_depth_1L_m").
pub fn flat_error(what: &str, e: railfmu::InputError) -> railfmu_fmi3::Error {
    railfmu_fmi3::Error::invalid("flat", e.map_field(|_| what.into()).to_string())
}

/// The row of a core table parameter (for accessors).
pub fn param<P: ParamTable>(k: usize) -> &'static Param<P> {
    &P::TABLE[k]
}

/// Refuses an internal step the model is unstable for (the CLI's check: RK4 at ω_max·dt below
/// [`railfmu::coupled::simulate::STABILITY_LIMIT`]), naming the largest stable step.
pub fn check_stable(m: &mut railfmu::coupled::model::Model, y: &[f64], dt: f64) -> Result<()> {
    use railfmu::coupled::simulate::{highest_omega, STABILITY_LIMIT};
    let omega = highest_omega(m, 0.0, y);
    if omega * dt > STABILITY_LIMIT || !omega.is_finite() {
        return Err(Error::invalid(
            "internal_step_s",
            format!(
                "{dt:e} s is unstable for this configuration (highest frequency {:.0} Hz): the largest stable step is {:.3e} s",
                omega / (2.0 * std::f64::consts::PI),
                STABILITY_LIMIT / omega
            ),
        ));
    }
    Ok(())
}

/// The FMU's committed `modelDescription/<id>.xml` must be what its variable table generates;
/// `UPDATE_XML=1` rewrites it (`cargo xtask fmu --update-xml` sets it).
pub fn check_committed_xml<M: railfmu_fmi3::Slave>(
    manifest_dir: &str,
) -> std::result::Result<(), String> {
    let path = std::path::Path::new(manifest_dir)
        .join("../../modelDescription")
        .join(format!("{}.xml", M::INFO.model_identifier));
    let xml = railfmu_fmi3::xml::model_description::<M>();
    if std::env::var_os("UPDATE_XML").is_some() {
        std::fs::write(&path, &xml).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    railfmu_fmi3::xml::check_committed(&path, &xml)
}

/// The [`railfmu_fmi3::Slave`] methods that a model wrapping its state in field `.0` gets from its
/// variable table `$rows()`: the variable list and every typed get and set. Used inside the
/// `impl Slave` block.
#[macro_export]
macro_rules! table_slave_access {
    ($rows:path) => {
        fn variables() -> &'static [railfmu_fmi3::Var] {
            $rows().vars()
        }
        fn get_f64(&self, vr: u32) -> railfmu_fmi3::Result<f64> {
            $rows().get_f64(&self.0, vr)
        }
        fn set_f64(&mut self, vr: u32, v: f64) -> railfmu_fmi3::Result<()> {
            $rows().set_f64(&mut self.0, vr, v)
        }
        fn get_i64(&self, vr: u32) -> railfmu_fmi3::Result<i64> {
            $rows().get_i64(&self.0, vr)
        }
        fn set_i64(&mut self, vr: u32, v: i64) -> railfmu_fmi3::Result<()> {
            $rows().set_i64(&mut self.0, vr, v)
        }
        fn get_bool(&self, vr: u32) -> railfmu_fmi3::Result<bool> {
            $rows().get_bool(&self.0, vr)
        }
        fn set_bool(&mut self, vr: u32, v: bool) -> railfmu_fmi3::Result<()> {
            $rows().set_bool(&mut self.0, vr, v)
        }
    };
}
