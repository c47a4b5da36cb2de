#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Python package as a user installs it: the wheel built offline (Debian's python3-build,
# python3-setuptools and python3-wheel; pyproject.toml, setup.py), installed by pip into a fresh
# virtual environment (with the system's site packages, for numpy), where, from a scratch
# folder and without the build tree on the path, the package reads its own rules and data and
# docs/python.md passes as a doctest. BUILD (default: build) is the project's build, whose
# compiled objects the wheel's own CMake build reuses through ccache.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-build}" && pwd)
dist=$build/dist
venv=$build/wheel-venv
rm -rf "$dist" "$venv"
(cd "$root" && ASMPLAN_WHEEL_BUILD_DIR=$build/wheel-cmake /usr/bin/python3 -m build --wheel --no-isolation --outdir "$dist" . \
   > "$build/wheel.log" 2>&1) || { tail -30 "$build/wheel.log"; exit 1; }
wheel=$(ls "$dist"/asmplan-*.whl)
/usr/bin/python3 -m venv --system-site-packages "$venv"
"$venv/bin/pip" install --no-index --no-deps --quiet "$wheel"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
env -u PYTHONPATH "$venv/bin/python" - "$venv" <<'PY'
import os, sys
import asmplan
venv = os.path.realpath(sys.argv[1])
where = os.path.realpath(asmplan.__file__)
assert where.startswith(venv), f"asmplan imported from {where}, not the virtual environment"
assert os.path.realpath(asmplan.data_dir()).startswith(venv), f"data read from {asmplan.data_dir()}"
assert os.path.isfile(os.path.join(os.path.dirname(where), "__init__.pyi")), "no type stubs"
from importlib.metadata import metadata
meta = metadata("asmplan")
assert meta["Version"] == asmplan.__version__, (meta["Version"], asmplan.__version__)
print(f"wheel: asmplan {meta['Version']} ({meta['License']}) from {os.path.dirname(where)}, data {asmplan.data_dir()}")
PY
env -u PYTHONPATH "$venv/bin/python" "$root/scripts/doctest_markdown.py" "$root/docs/python.md" "$root" "build=$build"
echo "test-wheel: $(basename "$wheel") installs into a fresh virtual environment and docs/python.md passes there"
