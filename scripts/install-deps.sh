#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages asmplan needs, only those that are missing. pybind11-dev and
# python3-numpy build and test the Python module; clang and its runtimes build the ASan and
# libFuzzer run of `make test`; graphviz draws
# `asmplan graph --format svg` when present; chromium runs the report and `serve` tests headless;
# libcpp-httplib-dev is the HTTP client of the `serve` tests (the server speaks HTTP itself); OpenCASCADE (libocct-*, which links
# libtbb), FCL and Eigen import STEP assemblies; libjs-three draws the report's 3D view;
# liborocos-kdl-dev computes the robots' kinematics; libompl-dev plans their motions around obstacles; zsh and fish run the tests of their
# completions; ccache lets the build without the optional
# components reuse the full build's objects; doxygen writes the API reference; debootstrap
# and lintian test the Debian packages; python3-build, -setuptools, -wheel, -venv and -pip
# build the Python wheel and install it into a virtual environment; GNU parallel, Slurm and munge
# run the campaign tests (a single-node cluster, scripts/slurm-cluster.sh); libpq-dev builds the
# PostgreSQL store, and the postgresql server runs its tests (scripts/postgres-server.sh).
set -euo pipefail
packages=(g++ cmake make libfmt-dev nlohmann-json3-dev libcli11-dev libsqlite3-dev libclips-dev libgtest-dev libgmock-dev libbenchmark-dev
          python3 python3-dev pybind11-dev python3-numpy clang libclang-rt-14-dev
          graphviz chromium libcpp-httplib-dev pkg-config zsh fish
          libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev
          libocct-ocaf-dev libocct-visualization-dev libtbb-dev libfcl-dev libompl-dev libeigen3-dev libjs-three liborocos-kdl-dev ccache doxygen
          debootstrap lintian python3-build python3-setuptools python3-wheel python3-venv python3-pip poppler-utils zlib1g-dev
          parallel slurm-wlm munge libpq-dev postgresql)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
