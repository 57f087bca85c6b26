//! `modelDescription.xml` generated from a model's variable table. Units are declared through
//! `<UnitDefinitions>` and `<TypeDefinitions>` and referenced by `declaredType` (importers such as the
//! `fmi` crate reject `unit=` directly on `<Float64>`). Enumeration variables reference an
//! `<EnumerationType>` (generated from their [`crate::EnumType`]) and carry `min`/`max` themselves
//! (the `fmi` 0.8 importer does not accept `min`/`max` on the type).
use crate::{Causality, EnumType, Kind, Slave, Variability};
use std::fmt::Write;
use std::path::Path;

/// `Err` with the fix when the committed `modelDescription/<id>.xml` at `path` is not `fresh`.
pub fn check_committed(path: &Path, fresh: &str) -> Result<(), String> {
    if std::fs::read_to_string(path).ok().as_deref() == Some(fresh) {
        Ok(())
    } else {
        Err(format!(
            "{} differs from the variable table: run `cargo xtask fmu --update-xml` and commit it",
            path.display()
        ))
    }
}

/// (type name, unit, SI base-unit exponents kg, m, s, A).
pub const QUANTITIES: [(&str, &str, [i32; 4]); 19] = [
    ("Time", "s", [0, 0, 1, 0]),
    ("Length", "m", [0, 1, 0, 0]),
    ("Velocity", "m/s", [0, 1, -1, 0]),
    ("Acceleration", "m/s2", [0, 1, -2, 0]),
    ("Force", "N", [1, 1, -2, 0]),
    ("Mass", "kg", [1, 0, 0, 0]),
    ("Voltage", "V", [1, 2, -3, -1]),
    ("Capacitance", "F", [-1, -2, 4, 2]),
    ("Angle", "rad", [0, 0, 0, 0]),
    ("Stiffness", "N/m", [1, 0, -2, 0]),
    ("AccelerationG", "g", [0, 1, -2, 0]),
    ("Inertia", "kg.m2", [1, 2, 0, 0]),
    ("Damping", "N.s/m", [1, 0, -1, 0]),
    ("Pressure", "Pa", [1, -1, -2, 0]),
    ("MassPerLength", "kg/m", [1, -1, 0, 0]),
    ("Area", "m2", [0, 2, 0, 0]),
    ("SecondMomentOfArea", "m4", [0, 4, 0, 0]),
    ("Wavenumber", "1/m", [0, -1, 0, 0]),
    ("CubicStiffness", "N/m3", [1, -2, -2, 0]),
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: f64) -> String {
    // Shortest round-trip representation.
    format!("{v:?}")
}

/// Writes ` min=".." max=".." start=".."` for the attributes given.
fn bounds<T: std::fmt::Display>(
    attrs: &mut String,
    min: Option<T>,
    max: Option<T>,
    start: Option<T>,
) {
    for (name, v) in [("min", min), ("max", max), ("start", start)] {
        if let Some(v) = v {
            let _ = write!(attrs, " {name}=\"{v}\"");
        }
    }
}

/// The model description of `M`.
pub fn model_description<M: Slave>() -> String {
    let info = &M::INFO;
    let vars = M::variables();
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{id}\" instantiationToken=\"{tok}\" description=\"{d}\" generationTool=\"railfmu {ver}\" variableNamingConvention=\"flat\">",
        id = info.model_identifier,
        tok = info.instantiation_token,
        d = esc(info.description),
        ver = env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" hasEventMode=\"false\" providesIntermediateUpdate=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\"/>",
        info.model_identifier
    );
    let used: Vec<&(&str, &str, [i32; 4])> = QUANTITIES
        .iter()
        .filter(|q| {
            vars.iter().any(
                |v| matches!(v.kind, Kind::Float64 { declared_type, .. } if declared_type == q.0),
            )
        })
        .collect();
    let mut enums: Vec<&EnumType> = Vec::new();
    for v in vars {
        if let Kind::Enumeration { ty, .. } = v.kind {
            if !enums
                .iter()
                .any(|e| std::ptr::eq(*e, ty) || e.name == ty.name)
            {
                enums.push(ty);
            }
        }
    }
    if !used.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for (_, unit, e) in &used {
            let mut base = String::new();
            for (name, k) in ["kg", "m", "s", "A"].iter().zip(e) {
                if *k != 0 {
                    let _ = write!(base, " {name}=\"{k}\"");
                }
            }
            if *unit == "g" {
                base.push_str(" factor=\"9.80665\"");
            }
            let _ = writeln!(
                x,
                "    <Unit name=\"{unit}\">\n      <BaseUnit{base}/>\n    </Unit>"
            );
        }
        x.push_str("  </UnitDefinitions>\n");
    }
    if !used.is_empty() || !enums.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for (name, unit, _) in &used {
            let _ = writeln!(x, "    <Float64Type name=\"{name}\" unit=\"{unit}\"/>");
        }
        for e in &enums {
            let _ = writeln!(
                x,
                "    <EnumerationType name=\"{}\" description=\"{}\">",
                e.name,
                esc(e.description)
            );
            for (name, value, d) in e.items {
                let _ = writeln!(
                    x,
                    "      <Item name=\"{}\" value=\"{value}\" description=\"{}\"/>",
                    esc(name),
                    esc(d)
                );
            }
            x.push_str("    </EnumerationType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }
    x.push_str("  <LogCategories>\n");
    for (name, d) in crate::api::LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            esc(d)
        );
    }
    x.push_str("  </LogCategories>\n");
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"0.0\" stopTime=\"{}\" stepSize=\"{}\"/>",
        num(info.stop_time_s),
        num(info.step_s)
    );
    x.push_str("  <ModelVariables>\n");
    for v in vars {
        let causality = match v.causality {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        };
        let variability = match v.variability {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let mut attrs = format!("name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" variability=\"{variability}\" description=\"{}\"", v.name, v.vr, esc(v.description));
        let tag = match v.kind {
            Kind::Float64 {
                declared_type,
                start,
                min,
                max,
            } => {
                if !declared_type.is_empty() {
                    let _ = write!(attrs, " declaredType=\"{declared_type}\"");
                }
                if let Some(m) = min {
                    let _ = write!(attrs, " min=\"{}\"", num(m));
                }
                if let Some(m) = max {
                    let _ = write!(attrs, " max=\"{}\"", num(m));
                }
                if let Some(s) = start {
                    let _ = write!(attrs, " start=\"{}\"", num(s));
                }
                "Float64"
            }
            Kind::Boolean { start } => {
                if let Some(s) = start {
                    let _ = write!(attrs, " start=\"{s}\"");
                }
                "Boolean"
            }
            Kind::Int32 { start, min, max } => {
                bounds(&mut attrs, min, max, start);
                "Int32"
            }
            Kind::Enumeration {
                ty,
                start,
                min,
                max,
            } => {
                let _ = write!(attrs, " declaredType=\"{}\"", ty.name);
                bounds(&mut attrs, min, max, start);
                "Enumeration"
            }
        };
        let _ = writeln!(x, "    <{tag} {attrs}/>");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let _ = writeln!(x, "    <Output valueReference=\"{}\"/>", v.vr);
    }
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
