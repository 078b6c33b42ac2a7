#!/usr/bin/env bash
# Runs every test of shoulder-ik. Installs what it needs on a fresh Debian 12
# machine that has the Rust toolchain (the Debian packages through apt-get when
# they are missing, the Rust components through rustup).
set -euo pipefail
cd "$(dirname "$0")/.."

need_components=()
cargo fmt --version >/dev/null 2>&1 || need_components+=(rustfmt)
cargo clippy --version >/dev/null 2>&1 || need_components+=(clippy)
if [ ${#need_components[@]} -gt 0 ]; then
    rustup component add "${need_components[@]}"
fi

echo "== rustfmt"
cargo fmt --all -- --check
echo "== clippy"
cargo clippy --all-targets --locked -- -D warnings
echo "== cargo test"
cargo test --locked
