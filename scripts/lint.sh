#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The style checks CI runs, on what changed since the commit in .ci/lint-base (moved forward
# when a session's work has landed): git clang-format on the changed lines of C++ files
# (.clang-format), clang-tidy on the changed library sources (.clang-tidy) with the compile
# commands of BUILD (default: build). Exits 1 naming what to fix.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
base=$(cat .ci/lint-base)
git rev-parse --verify -q "$base^{commit}" > /dev/null || { echo "lint: .ci/lint-base names no commit ($base)"; exit 2; }

# Licence and provenance (NOTICE): every source file names its licence, and no file of a
# public benchmark or CAD format is tracked (tests read those from ../shared/).
mapfile -t unlicensed < <(git ls-files -- '*.cpp' '*.hpp' '*.py' '*.sh' '*.cmake' '*.clp' 'CMakeLists.txt' '*/CMakeLists.txt' \
  | while read -r f; do head -n 3 "$f" | grep -q 'SPDX-License-Identifier: Apache-2.0' || echo "$f"; done)
if [ ${#unlicensed[@]} -gt 0 ]; then
  printf '%s\n' "${unlicensed[@]}"
  echo "lint: the files above lack the line 'SPDX-License-Identifier: Apache-2.0' in their first three lines"
  exit 1
fi
mapfile -t third_party < <(git ls-files -- '*.sop' '*.tsp' '*.atsp' '*.stp' '*.step' '*.STEP' '*.STP' '*.igs' '*.iges' '*.stl' '*.urdf' '*.xacro' '*.pdf')
if [ ${#third_party[@]} -gt 0 ]; then
  printf '%s\n' "${third_party[@]}"
  echo "lint: the files above are benchmark, CAD or robot-description files: the project ships none (NOTICE); read them from ../shared/"
  exit 1
fi
echo "lint: every source file carries its SPDX licence line; no third-party data file is tracked"

mapfile -t changed < <(git diff --name-only --diff-filter=ACMR "$base" -- \
  'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'fuzz/*.cpp' 'fuzz/*.hpp' 'bench/*.cpp' 'apps/*.cpp' 'python/*.cpp')
if [ ${#changed[@]} -eq 0 ]; then
  echo "lint: nothing changed since $base"
  exit 0
fi

format=$(git clang-format-14 --binary clang-format-14 --diff "$base" -- "${changed[@]}" || true)
if [ -n "$format" ] && ! grep -q -e "no modified files to format" -e "did not modify any files" <<< "$format"; then
  echo "$format"
  echo "lint: the lines above, changed since $base, are not laid out as .clang-format says (git clang-format $base fixes them)"
  exit 1
fi
echo "lint: the lines changed since $base in ${#changed[@]} files are formatted"

[ -f "$build/compile_commands.json" ] || { echo "lint: $build/compile_commands.json is missing (build first)"; exit 2; }
# The sources this build compiles (a component's stand-in for a build without it is not one).
sources=()
for f in "${changed[@]}"; do
  case "$f" in
    src/*.cpp) grep -q "\"file\": \"$PWD/$f\"" "$build/compile_commands.json" && sources+=("$f") ;;
  esac
done
if [ ${#sources[@]} -gt 0 ]; then
  # The command line's files are built with GCC's precompiled header, which clang cannot read:
  # clang-tidy gets the same commands without it (each file includes what it needs).
  mkdir -p "$build/tidy"
  python3 - "$build/compile_commands.json" "$build/tidy/compile_commands.json" <<'PY'
import json, re, sys
commands = json.load(open(sys.argv[1]))
for c in commands:
    c["command"] = re.sub(r" -Winvalid-pch| -include \S*cmake_pch\.hxx", "", c["command"])
json.dump(commands, open(sys.argv[2], "w"))
PY
  # GCC's flags reach clang-tidy through the compile commands: it ignores the ones clang lacks.
  if ! printf '%s\n' "${sources[@]}" | xargs -P "${JOBS:-2}" -n 4 clang-tidy-14 -p "$build/tidy" --quiet \
       --extra-arg=-Wno-unknown-warning-option --warnings-as-errors='*' > "$build/clang-tidy.log" 2>&1; then
    grep -E "(warning|error):" "$build/clang-tidy.log" | sort -u
    echo "lint: clang-tidy (.clang-tidy) reports the findings above in sources changed since $base"
    exit 1
  fi
  echo "lint: clang-tidy finds nothing in the ${#sources[@]} sources changed since $base"
fi
