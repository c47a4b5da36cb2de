#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every libFuzzer target of fuzz/ for a bounded time on a seed corpus made from data/,
# tests/data/, ../shared/sop/ (when present) and the outputs of the built program, and reports the executions run and the
# coverage reached. Any crash, leak, sanitizer report or timeout fails the run and leaves its
# input in BUILD/fuzz/artifacts/ (turn it into a regression test in tests/cli/hardening_test.cpp).
#   scripts/fuzz.sh [BUILD_DIR (build-asan)] [SECONDS_PER_TARGET (45)]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-asan}"
seconds="${2:-45}"
work="$build/fuzz"
rm -rf "$work/seeds" "$work/corpus"
mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts" "$work/logs"
seed_into() { local target="$1"; shift; mkdir -p "$work/seeds/$target"; for f in "$@"; do [ -f "$f" ] && cp "$f" "$work/seeds/$target/$(basename "$f")"; done; true; }

# Seeds: the bundled data, the test data, and what the program itself writes.
seed_into product_json data/products/*.json tests/data/*.json
seed_into csv data/products/*.csv
seed_into workcell data/workcells/*.json
seed_into catalogue data/resources/*.json
# The public SOP instances stay outside the project, in ../shared/sop when it is there.
seed_into sop ../shared/sop/*.sop
# STEP: the project's own bracket assembly as the build writes it, and AS1 from ../shared/cad.
seed_into step_part21 "$build/examples/bracket_assembly.stp" build/examples/bracket_assembly.stp ../shared/cad/as1-oc-214.stp
# serve: requests as the page and a script send them; the first byte chooses the pieces the
# reader is fed (fuzz/http_request_fuzzer.cpp).
mkdir -p "$work/seeds/http_request"
body='{"product": "motor_drive", "algorithm": "ga", "seconds": 1}'
printf '\007GET /api/products HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nAccept: */*\r\n\r\n' > "$work/seeds/http_request/get"
printf '\020GET /report?product=motor%%20drive&plan=3&token=x HTTP/1.1\r\nHost: localhost:8080\r\nCookie: a=b; asmplan_token=fuzz-token-0123456789\r\n\r\n' > "$work/seeds/http_request/report"
printf '\040POST /api/solve HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nOrigin: http://127.0.0.1:8080\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%sGET / HTTP/1.0\n\n' "${#body}" "$body" > "$work/seeds/http_request/pipelined"
printf '\001DELETE /api/plans/7?product=motor_drive HTTP/1.1\r\nHost: [::1]:8080\r\nAuthorization: Bearer fuzz-token-0123456789\r\nContent-Type: application/json\r\nContent-Length: 0\r\nConnection: close\r\n\r\n' > "$work/seeds/http_request/delete"
asmplan="$build/asmplan"
out="$work/outputs"
rm -rf "$out" && mkdir -p "$out"
"$asmplan" solve data/products/punching_machine.json --json > "$out/solve.json"
"$asmplan" plan data/products/motor_drive.json --json --date "2026/01/01 00:00" > "$out/plan.json"
"$asmplan" compare data/products/punching_machine.json --algos cs,ga --runs 2 --max-evaluations 300 --history --json > "$out/compare.json"
"$asmplan" program data/products/punching_machine.json --plan "$out/solve.json" --out "$out/jobs" --date "2026/01/01 00:00" > /dev/null
"$asmplan" program data/products/punching_machine.json --plan "$out/solve.json" --workcell data/workcells/punching_machine_kr6.json --out "$out/krl" --date "2026/01/01 00:00" > /dev/null
"$asmplan" program data/products/punching_machine.json --plan "$out/solve.json" --workcell data/workcells/punching_machine_ur5e.json --out "$out/ur" --date "2026/01/01 00:00" > /dev/null
# A KRL seed is the module, a NUL byte and its data list (fuzz/krl_fuzzer.cpp).
for src in "$out"/krl/*.src; do { cat "$src"; printf '\0'; cat "${src%.src}.dat"; } > "${src%.src}.pair"; done
"$asmplan" relations data/products/rocker_arm.json > "$out/figure4.txt"
seed_into plan "$out/solve.json" "$out/plan.json"
seed_into compare "$out/compare.json"
seed_into jbi "$out"/jobs/*.JBI
seed_into krl "$out"/krl/*.pair
seed_into urscript "$out"/ur/*.script
seed_into relation_matrix "$out/figure4.txt"

status=0
passed=0
failed=0
printf '%-16s %12s %8s %8s %s\n' target executions cov ft result
for fuzzer in "$build"/fuzz/*_fuzzer; do
  name="$(basename "$fuzzer" _fuzzer)"
  mkdir -p "$work/corpus/$name"
  log="$work/logs/$name.log"
  result=ok
  if "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2560 -timeout=20 -max_len=65536 -print_final_stats=1 \
       -artifact_prefix="$work/artifacts/$name-" "$work/corpus/$name" "$work/seeds/$name" > "$log" 2>&1; then
    passed=$((passed + 1))
  else
    result=FAILED
    status=1
    failed=$((failed + 1))
  fi
  runs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)"
  ft="$(grep -o 'ft: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)"
  printf '%-16s %12s %8s %8s %s\n' "$name" "${runs:-?}" "${cov:-?}" "${ft:-?}" "$result"
  if [ "$result" != ok ]; then grep -E 'ERROR|SUMMARY|terminate|==[0-9]+==' "$log" | head -20 || tail -30 "$log"; fi
done
if [ "$status" -ne 0 ]; then echo "fuzzing found a failure: inputs in $work/artifacts/"; fi
[ "$status" -eq 0 ] && echo "fuzzing: every target ran ${seconds} s without a finding"
echo "fuzz: $passed passed, $failed failed"
exit "$status"
