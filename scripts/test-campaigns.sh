#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The campaign tests against real programs (tests/campaigns/campaign_check.py): kill -9 of the
# executor and resumption, GNU parallel, and a real single-node Slurm cluster started here
# (scripts/slurm-cluster.sh) and stopped on exit. Without root the cluster cannot be started and
# its part is skipped, saying so.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
state=$(mktemp -d /tmp/asmplan-slurm.XXXXXX)
cleanup() {
  bash scripts/slurm-cluster.sh stop "$state" || true
  rm -rf "$state"
}
trap cleanup EXIT
if [ "$(id -u)" -eq 0 ]; then
  conf=$(bash scripts/slurm-cluster.sh start "$state" | sed -n 's/^SLURM_CONF=//p')
  export SLURM_CONF="$conf"
else
  echo "test-campaigns.sh: not root, so no Slurm cluster can be started here: its part is skipped"
fi
python3 tests/campaigns/campaign_check.py "$build/asmplan" "$PWD"
