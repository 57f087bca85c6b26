#!/usr/bin/env bash
# Runs every test from a fresh machine. Only the Rust toolchain is needed today (the FMU work will add
# libclang-dev and a pinned requirements.txt here).
set -euo pipefail
cd "$(dirname "$0")"
export INSTA_UPDATE=no
cargo test --release --workspace --all-targets
