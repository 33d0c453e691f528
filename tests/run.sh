#!/usr/bin/env bash
# The whole check, as CI runs it (`.ci/run` calls this): format, lint, every test of the workspace.
# Needs only the Rust toolchain, python3 and apt; finds or installs the rest itself:
#   - Debian's chromium and chromium-driver, for the dashboard tests (tests/tests/dashboard.rs);
#     installed with apt-get (sudo when not root); when that cannot be done, this stops at once
#     and prints the one command to run;
#   - a Python venv under the target dir with `requests` (the API docs' Python example, run by
#     tests/tests/api.rs), polars, pandas and pyarrow (the Parquet answers read as dataframes,
#     tests/tests/dataframes.rs), schemathesis (the OpenAPI conformance run against a live server)
#     and the Python client (clients/python, editable, with its pandas, notebook and test extras
#     and the pinned openapi-python-client: tests/tests/python_client.rs): its `st` is passed to
#     the tests as DPCAP_SCHEMATHESIS, its python3 comes first on PATH.
# Extra arguments go to `cargo test` (e.g. `tests/run.sh -p dpcap-shared`: then format and lint
# still cover the workspace).
set -euo pipefail
cd "$(dirname "$0")/.."

SCHEMATHESIS_VERSION=4.32.5
# the generator of clients/python/dpcap_client/generated (clients/python/regenerate.py pins it too)
GENERATOR_VERSION=0.29.1
target=${CARGO_TARGET_DIR:-target}

# Runs a privileged command: directly as root, else with sudo when it needs no password. Returns 1
# (running nothing) when neither is possible.
as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
        sudo "$@"
    else
        return 1
    fi
}

apt_updated=""
# Installs Debian packages, or fails at once with the command a person with root must run.
apt_install() {
    if ! command -v apt-get >/dev/null; then
        echo "error: $* missing and no apt-get here; install the equivalents of: $*" >&2
        exit 1
    fi
    if [ -z "$apt_updated" ]; then
        as_root apt-get -o DPkg::Lock::Timeout=120 update -qq || {
            echo "error: the tests need $*; run:" >&2
            echo "    sudo apt-get update && sudo apt-get install -y $*" >&2
            exit 1
        }
        apt_updated=1
    fi
    as_root env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=120 install -y -qq "$@" >/dev/null || {
        echo "error: the tests need $*; run:" >&2
        echo "    sudo apt-get install -y $*" >&2
        exit 1
    }
}

echo "== test tools"
# The dashboard tests drive Chromium over WebDriver; DPCAP_CHROMIUM / DPCAP_CHROMEDRIVER point
# elsewhere than PATH.
chromium=${DPCAP_CHROMIUM:-$(command -v chromium || true)}
chromedriver=${DPCAP_CHROMEDRIVER:-$(command -v chromedriver || true)}
if [ ! -x "$chromium" ] || [ ! -x "$chromedriver" ]; then
    echo "chromium or chromedriver missing: installing chromium and chromium-driver (apt-get)"
    apt_install chromium chromium-driver
    chromium=$(command -v chromium)
    chromedriver=$(command -v chromedriver)
fi
"$chromium" --version 2>/dev/null || echo "chromium: $chromium"
"$chromedriver" --version

if ! command -v python3 >/dev/null; then
    apt_install python3 python3-venv
fi
venv="$target/test-venv"
venv_ready() {
    "$venv/bin/python" - "$SCHEMATHESIS_VERSION" "$GENERATOR_VERSION" "$PWD/clients/python" 2>/dev/null <<'EOF'
import sys
from importlib.metadata import version
from pathlib import Path
import requests  # noqa: F401
import polars, pandas, pyarrow  # noqa: F401
import pytest, nbclient, nbformat, ipykernel, matplotlib  # noqa: F401
import dpcap_client
# the client installed editable from this checkout, not an older copy
here = Path(dpcap_client.__file__).resolve().is_relative_to(Path(sys.argv[3]).resolve())
sys.exit(version("schemathesis") != sys.argv[1] or version("openapi-python-client") != sys.argv[2] or not here)
EOF
}
if ! venv_ready; then
    echo "installing requests, polars, pandas, pyarrow, schemathesis==$SCHEMATHESIS_VERSION, openapi-python-client==$GENERATOR_VERSION and clients/python into $venv (pip)"
    if [ ! -x "$venv/bin/pip" ]; then
        rm -rf "$venv"
        if ! python3 -m venv "$venv" 2>/dev/null; then
            # Debian's python3 has no venv module without this package
            rm -rf "$venv"
            apt_install python3-venv
            python3 -m venv "$venv"
        fi
    fi
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
        requests polars pandas pyarrow "schemathesis==$SCHEMATHESIS_VERSION" \
        "openapi-python-client==$GENERATOR_VERSION" -e "./clients/python[pandas,notebook,test]"
    venv_ready || { echo "error: $venv lacks requests, polars, pandas, pyarrow, schemathesis $SCHEMATHESIS_VERSION, openapi-python-client $GENERATOR_VERSION or the Python client" >&2; exit 1; }
fi
venv=$(cd "$venv" && pwd)
export PATH="$venv/bin:$PATH"
export DPCAP_SCHEMATHESIS="$venv/bin/st"
export DPCAP_CHROMIUM="$chromium" DPCAP_CHROMEDRIVER="$chromedriver"
# MET Norway's hindcast beside the repository (../shared/data/metocean, never copied in): where
# the folder is there its tests must run (a file missing from it fails them); where it is not,
# they say NOT RUN, and this says so before the tests start
metocean=${DPCAP_METOCEAN_DIR:-$PWD/../shared/data/metocean}
if [ -d "$metocean" ]; then
    export DPCAP_METOCEAN=required DPCAP_METOCEAN_DIR="$metocean"
else
    echo "note: no metocean data at $metocean: the tests on the NORA3 year will not run"
fi
"$DPCAP_SCHEMATHESIS" --version

# Each step runs even when one before it failed, and the tests run past a failing test binary
# (--no-fail-fast), so one run names every failure; the exit status is non-zero if any step failed.
failed=()

echo "== format"
cargo fmt --all -- --check || failed+=("format: cargo fmt --all -- --check")

echo "== lint"
cargo clippy --workspace --all-targets --locked -- -D warnings || failed+=("lint: cargo clippy")

echo "== library docs"
# the model crate documented as a library: no rustdoc warning (broken intra-doc links denied)
RUSTDOCFLAGS="-D warnings" cargo doc -p dpcap-shared --no-deps --features parallel --locked ||
    failed+=("library docs: cargo doc -p dpcap-shared")

echo "== tests"
if [ "$#" -eq 0 ]; then
    set -- --workspace
fi
cargo test --all-targets --locked --no-fail-fast "$@" || failed+=("tests: cargo test (the failures are listed above)")
# `--all-targets` runs no doctest: the library's examples (its front page) run here, on the
# libraries the tests above built (`--workspace`: the same features, nothing rebuilt)
if [ "$1" = "--workspace" ]; then
    cargo test --workspace --doc --locked || failed+=("doctests: cargo test --workspace --doc")
fi

if [ "${#failed[@]}" -gt 0 ]; then
    echo "== FAILED" >&2
    printf '    %s\n' "${failed[@]}" >&2
    exit 1
fi
echo "== all passed"
