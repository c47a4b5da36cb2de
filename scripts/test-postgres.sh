#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The product store's suite against a real PostgreSQL 15 server (docs/database.md): the server
# is started here in a temporary data folder (scripts/postgres-server.sh), the tests that
# `make check` runs on SQLite alone run again on both engines, with the copies between them and
# eight concurrent writing processes; the server is stopped and its folder removed on exit.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
state=$(mktemp -d /tmp/asmplan-postgres.XXXXXX)
cleanup() {
  bash scripts/postgres-server.sh stop "$state" || true
  rm -rf "$state"
}
trap cleanup EXIT
uri=$(bash scripts/postgres-server.sh start "$state" | sed -n 's/^ASMPLAN_TEST_POSTGRESQL=//p')
export ASMPLAN_TEST_POSTGRESQL="$uri"
echo "test-postgres.sh: PostgreSQL $(psql "$uri" -Atc 'SHOW server_version') at $uri"
"$build/tests/asmplan_tests" --gtest_filter='*StoreTest*:StoreEngines.*:*CopyTest*:*ConcurrentWriters*:PostgresqlStore.*' \
  --gtest_brief=1
