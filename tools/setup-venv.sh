#!/usr/bin/env bash
# Creates .venv (Python 3.11+) with the packages of python-tests/requirements.txt, from PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
    "$PYTHON" -m venv .venv
fi
if ! .venv/bin/python -m pip install --disable-pip-version-check -q -r python-tests/requirements.txt; then
    echo "setup-venv: pip could not install python-tests/requirements.txt" >&2
    exit 1
fi
