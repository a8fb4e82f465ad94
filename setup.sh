#!/usr/bin/env bash
# Sets up foonql in a virtual environment .venv beside this file, on a fresh Debian machine
# (whose system Python is externally managed) or any machine with Python >= 3.11:
# the Debian packages (venv support, WordNet data for duplicate detection) when run as root,
# then the package with its test extra, editable, into .venv. Run it again at any time.
set -euo pipefail
cd "$(dirname "$0")"
python=${PYTHON:-python3}
if ! "$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    echo "setup.sh: foonql needs Python >= 3.11; set PYTHON=/path/to/python3.11 or newer" >&2
    exit 1
fi
if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    wanted=(wordnet-base wordnet-sense-index)
    "$python" -c 'import ensurepip' 2>/dev/null || wanted+=("python3-venv")
    if ! dpkg -s "${wanted[@]}" >/dev/null 2>&1; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${wanted[@]}" >/dev/null
    fi
fi
if [ ! -x .venv/bin/python ]; then
    "$python" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -e '.[test]'
echo "setup.sh: foonql is installed in .venv (run .venv/bin/foonql, or activate with . .venv/bin/activate)"
