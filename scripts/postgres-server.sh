#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A real PostgreSQL server in a temporary data folder, for the store's tests against
# PostgreSQL (scripts/test-postgres.sh): initdb and pg_ctl as the postgres user (the server
# refuses to run as root), listening on a Unix socket in STATE_DIR only (no TCP port, so it
# meets no other server), trust authentication for that socket alone. `start STATE_DIR` prints
# the connection URI as ASMPLAN_TEST_POSTGRESQL=...; `stop STATE_DIR` stops it. Needs the
# Debian package postgresql (scripts/install-deps.sh).
set -euo pipefail
action=${1:?usage: postgres-server.sh start|stop STATE_DIR}
state=$(realpath -m "${2:?usage: postgres-server.sh start|stop STATE_DIR}")
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
[ -n "$bin" ] || { echo "postgres-server.sh: PostgreSQL is missing (apt-get install postgresql)" >&2; exit 2; }

as_postgres() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

if [ "$action" = stop ]; then
  if [ -f "$state/data/postmaster.pid" ]; then as_postgres "$bin/pg_ctl" -D "$state/data" -m fast -w stop >/dev/null || true; fi
  exit 0
fi
[ "$action" = start ] || { echo "postgres-server.sh: unknown action '$action'" >&2; exit 2; }
mkdir -p "$state"
if [ "$(id -u)" -eq 0 ]; then chown postgres "$state"; fi
as_postgres "$bin/initdb" -D "$state/data" -U postgres -A trust -E UTF8 --locale=C.UTF-8 >"$state/initdb.log"
# fsync off: a test server's data need not survive a power cut.
as_postgres "$bin/pg_ctl" -D "$state/data" -l "$state/server.log" -w \
  -o "-c listen_addresses='' -c unix_socket_directories='$state' -c max_connections=64 -c fsync=off" start >/dev/null
as_postgres "$bin/createdb" -h "$state" -U postgres asmplan_test
echo "ASMPLAN_TEST_POSTGRESQL=postgresql://postgres@/asmplan_test?host=$state"
