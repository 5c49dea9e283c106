#!/usr/bin/env bash
# Runs the fuzz target for SECONDS (default 600) with the corpus seeded from openapi/examples/.
#   bash fuzz/run.sh
set -euo pipefail
cd "$(dirname "$0")"
seconds="${SECONDS_TO_RUN:-600}"
mkdir -p corpus/requests
cp ../openapi/examples/*.json corpus/requests/
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
# The machine has one stable toolchain: no sanitizer (it needs nightly); libFuzzer still
# finds panics, overflows in debug assertions and hangs.
cargo fuzz run --sanitizer none requests corpus/requests -- -max_total_time="${seconds}" -max_len=65536 -timeout=10
