//! `cargo xtask fmu [--update-xml]`: builds the FMU libraries in release mode, checks each committed
//! model description with its FMU's test, and packages
//! `target/fmu/<id>.fmu`: modelDescription.xml generated from the variable table, a stripped copy
//! of the library as binaries/x86_64-linux/<id>.so (the release build itself keeps its debug info),
//! and `fmu/<id>/documentation/` as documentation/, plus, for the two rail FMUs, the contact interface
//! contract `fmu/INTERFACE.md` (entry point index.html; every link in its HTML must resolve to a file
//! inside the archive; MemsAccelerometer has its own datasheet instead). Stored without compression. The committed
//! `modelDescription/<id>.xml` must equal the generated one; `--update-xml` rewrites it after a
//! change of the variable table (so CI, which never passes it, cannot silently refresh a stale file).
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

struct Fmu {
    id: &'static str,
    package: &'static str,
    /// Ships the rail contact contract `fmu/INTERFACE.md` as documentation/INTERFACE.md.
    contract: bool,
}

const FMUS: [Fmu; 3] = [
    Fmu {
        id: "RailVehicle",
        package: "rail-vehicle-fmu",
        contract: true,
    },
    Fmu {
        id: "RailTrack",
        package: "rail-track-fmu",
        contract: true,
    },
    Fmu {
        id: "MemsAccelerometer",
        package: "mems-accelerometer-fmu",
        contract: false,
    },
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// Every file under `dir`, keyed by its path relative to `dir` ('/'-separated).
fn files_under(dir: &Path) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))? {
            let p = e.map_err(|e| e.to_string())?.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).expect("under dir");
                let key = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy())
                    .collect::<Vec<_>>()
                    .join("/");
                out.insert(key, std::fs::read(&p).map_err(|e| e.to_string())?);
            }
        }
    }
    Ok(out)
}

/// `href`/`src` targets in an HTML text.
fn links(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attr in ["href=", "src="] {
        let mut rest = html;
        while let Some(k) = rest.find(attr) {
            rest = &rest[k + attr.len()..];
            let Some(q) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') else {
                continue;
            };
            if let Some(end) = rest[1..].find(q) {
                out.push(rest[1..1 + end].to_string());
            }
        }
    }
    out
}

/// Links of the archive's HTML files that do not resolve to an archive entry: every link must be
/// relative (no scheme, no leading '/') and, without its `#fragment`/`?query`, name an entry.
fn broken_links(entries: &BTreeMap<String, Vec<u8>>) -> Vec<String> {
    let mut broken = Vec::new();
    for (name, data) in entries {
        if !(name.ends_with(".html") || name.ends_with(".htm")) {
            continue;
        }
        let dir: Vec<&str> = name.split('/').collect();
        let dir = &dir[..dir.len() - 1];
        for link in links(&String::from_utf8_lossy(data)) {
            let target = link.split(['#', '?']).next().unwrap_or("");
            if target.is_empty() && link.starts_with('#') {
                continue;
            }
            let external = target.contains(':') || target.starts_with('/');
            let mut path: Vec<&str> = dir.to_vec();
            let mut escapes = false;
            for part in target.split('/') {
                match part {
                    "" | "." => {}
                    ".." => escapes |= path.pop().is_none(),
                    p => path.push(p),
                }
            }
            if external || escapes || !entries.contains_key(&path.join("/")) {
                broken.push(format!("{name}: {link}"));
            }
        }
    }
    broken
}

/// An FMU's documentation folder: `fmu/<id>/documentation/`.
fn docs_dir(id: &str) -> PathBuf {
    root().join("fmu").join(id).join("documentation")
}

/// The documentation/ entries of an FMU: its folder, and the contact contract (written once) for the
/// rail FMUs.
fn documentation(f: &Fmu) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let mut entries: BTreeMap<String, Vec<u8>> = files_under(&docs_dir(f.id))?
        .into_iter()
        .map(|(k, v)| (format!("documentation/{k}"), v))
        .collect();
    if f.contract {
        let p = root().join("fmu").join("INTERFACE.md");
        let text = std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        entries.insert("documentation/INTERFACE.md".into(), text);
    }
    Ok(entries)
}

/// A stripped copy of the release library (symbols and debug info removed; the exports stay).
fn stripped(so: &Path, out: &Path) -> Result<Vec<u8>, String> {
    let status = Command::new("strip")
        .arg("--strip-all")
        .arg("-o")
        .arg(out)
        .arg(so)
        .status()
        .map_err(|e| format!("strip (binutils) not runnable: {e}"))?;
    if !status.success() {
        return Err(format!("strip {} failed", so.display()));
    }
    std::fs::read(out).map_err(|e| format!("{}: {e}", out.display()))
}

fn package(f: &Fmu, target: &Path) -> Result<PathBuf, String> {
    // The committed description, which the FMU's own test has just checked against (or, with
    // --update-xml, rewritten from) its variable table.
    let committed = root()
        .join("modelDescription")
        .join(format!("{}.xml", f.id));
    let xml =
        std::fs::read_to_string(&committed).map_err(|e| format!("{}: {e}", committed.display()))?;
    let dir = target.join("fmu");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let so = target.join("release").join(format!("lib{}.so", f.id));
    let scratch = dir.join("stripped");
    std::fs::create_dir_all(&scratch).map_err(|e| e.to_string())?;
    let bin = stripped(&so, &scratch.join(format!("{}.so", f.id)))?;
    let mut entries = documentation(f)?;
    if !entries.contains_key("documentation/index.html") {
        return Err(format!("{} has no index.html", docs_dir(f.id).display()));
    }
    entries.insert("modelDescription.xml".into(), xml.into_bytes());
    entries.insert(format!("binaries/x86_64-linux/{}.so", f.id), bin);
    let broken = broken_links(&entries);
    if !broken.is_empty() {
        return Err(format!(
            "documentation links that do not resolve inside the FMU: {}",
            broken.join(", ")
        ));
    }
    let out = dir.join(format!("{}.fmu", f.id));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&out).map_err(|e| e.to_string())?);
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (name, data) in &entries {
        z.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        z.write_all(data).map_err(|e| e.to_string())?;
    }
    z.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) != Some("fmu")
        || args.iter().skip(1).any(|a| a != "--update-xml")
    {
        eprintln!("usage: cargo xtask fmu [--update-xml]");
        return ExitCode::FAILURE;
    }
    let update_xml = args.iter().any(|a| a == "--update-xml");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"));
    let mut build = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    build.current_dir(root()).args(["build", "--release"]);
    for f in &FMUS {
        build.args(["-p", f.package]);
    }
    match build.status() {
        Ok(s) if s.success() => {}
        _ => {
            eprintln!("cargo build of the FMU libraries failed");
            return ExitCode::FAILURE;
        }
    }
    // Each FMU's test checks its committed model description against its variable table (with
    // UPDATE_XML set, rewrites it): the FMU crates cannot all be linked into this program, as each
    // exports the same fmi3* symbols.
    let mut check = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    check
        .current_dir(root())
        .args(["test", "--release", "--lib"]);
    for f in &FMUS {
        check.args(["-p", f.package]);
    }
    check.args(["--", "committed_model_description_is_current"]);
    if update_xml {
        check.env("UPDATE_XML", "1");
    }
    match check.status() {
        Ok(s) if s.success() => {}
        _ => {
            eprintln!("a committed model description differs from its variable table (cargo xtask fmu --update-xml after a change of the table)");
            return ExitCode::FAILURE;
        }
    }
    for f in &FMUS {
        match package(f, &target) {
            Ok(p) => eprintln!("wrote {}", p.display()),
            Err(e) => {
                eprintln!("{}: {e}", f.id);
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    fn archive(files: &[(&str, &str)]) -> BTreeMap<String, Vec<u8>> {
        files
            .iter()
            .map(|(k, v)| (k.to_string(), v.as_bytes().to_vec()))
            .collect()
    }

    #[test]
    fn link_check_finds_what_is_not_in_the_archive() {
        let a = archive(&[
            ("modelDescription.xml", ""),
            (
                "documentation/index.html",
                "<a href=\"contract.html#z\">z</a> <a href='../modelDescription.xml'>md</a> <a href=\"#top\">top</a> <img src=\"img/f.svg\">",
            ),
            ("documentation/contract.html", "<a href=\"index.html\">back</a>"),
            ("documentation/img/f.svg", ""),
        ]);
        assert!(broken_links(&a).is_empty(), "{:?}", broken_links(&a));
        let b = archive(&[(
            "documentation/index.html",
            "<a href=\"missing.html\">x</a><a href=\"https://fmi-standard.org\">y</a><a href=\"../../etc\">z</a><a href=\"/abs\">w</a>",
        )]);
        assert_eq!(broken_links(&b).len(), 4, "{:?}", broken_links(&b));
    }

    /// The committed documentation folders package with every link resolving (the archive also holds
    /// modelDescription.xml and the binary, which the docs may link).
    #[test]
    fn every_fmu_documentation_folder_links_only_inside_the_fmu() {
        for f in &FMUS {
            let mut entries = documentation(f).unwrap();
            assert_eq!(
                entries.contains_key("documentation/INTERFACE.md"),
                f.id != "MemsAccelerometer",
                "{}: the contact contract ships with the rail FMUs only",
                f.id
            );
            assert!(
                entries.contains_key("documentation/index.html"),
                "{}: index.html",
                f.id
            );
            entries.insert("modelDescription.xml".into(), Vec::new());
            entries.insert(format!("binaries/x86_64-linux/{}.so", f.id), Vec::new());
            assert!(
                broken_links(&entries).is_empty(),
                "{}: {:?}",
                f.id,
                broken_links(&entries)
            );
        }
    }
}
