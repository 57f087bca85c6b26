#!/usr/bin/env bash
# Runs every test from a fresh machine: installs what the tests need (libclang for the fmi-sys
# bindings, the pinned Python FMI masters and tools), checks the formatting, packages the FMUs, runs the Rust tests of the whole
# workspace (release profile; the CLI's first, in the build `cargo run --release` then reuses), checks the FMUs
# with fmpy, runs the shipped couplings (fmpy, Rust master, fmucontainer, cofmupy) and fuzzes them (random FMI
# call sequences).
set -euo pipefail
cd "$(dirname "$0")"
if ! ls /usr/lib/llvm-*/lib/libclang.so* >/dev/null 2>&1 && ! ldconfig -p 2>/dev/null | grep -q 'libclang\.so'; then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q libclang-dev
fi
python3 -m pip install -q -r requirements.txt 2>/dev/null || python3 -m pip install -q --break-system-packages -r requirements.txt
# cofmupy in its own environment: it cannot share one with fmpy 0.3.32 (examples/cofmupy/requirements.txt).
[ -x target/cofmupy-venv/bin/python ] || python3 -m venv target/cofmupy-venv
target/cofmupy-venv/bin/python -m pip install -q --disable-pip-version-check --no-deps -r examples/cofmupy/requirements.txt
export INSTA_UPDATE=no
if cargo fmt --version >/dev/null 2>&1; then cargo fmt --all --check; fi   # rustfmt defaults
if cargo clippy --version >/dev/null 2>&1; then cargo clippy --release --workspace --all-targets -q -- -D warnings; fi
cargo xtask fmu                      # the .fmu archives the master tests load
# The CLI's tests first and alone: they build exactly the artifacts `cargo run --release` builds, so the
# main command (README) reuses them. In a --workspace build the other members enable more features on
# shared dependencies (criterion: serde/alloc; fmi: libc/align, memchr; zip: typenum; bindgen: syn's
# fold/visit), which gives railfmu, validation and the CLI other artifacts, and `cargo run` would
# recompile them (stable Cargo has no workspace-wide feature unification for a single package).
cargo test --release -p railfmu-cli --all-targets
cargo test --release --workspace --exclude railfmu-cli --all-targets
python3 fmu/tests/fmpy_check.py
python3 fmu/tests/tools_agree.py        # one case through fmpy, the Rust master, an fmucontainer and cofmupy
python3 examples/quarter_cars_fmpy.py   # a third-party vehicle (pythonfmu3) on RailTrack
python3 fmu/tests/fuzz_fmi3.py 200       # >= 200 trials per FMU, each in its own process
