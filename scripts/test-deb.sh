#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Debian packages as a user meets them: cpack builds asmplan and asmplan-dev from BUILD
# (default: build); lintian finds no error in either; the runtime package holds no header and
# the -dev package no program; and `asmplan` installs with apt, its dependencies from the
# Debian archive, into a fresh Debian 12 root made by debootstrap, where it plans a bundled
# product and the CAD example and checks the program it wrote. The root is made and entered as
# root (debootstrap, chroot): through sudo when this script is not run as root, as
# scripts/install-deps.sh installs packages.
set -euo pipefail
build=${1:-build}
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
cd "$build"

rm -f asmplan_*.deb asmplan-dev_*.deb
cpack -G DEB > cpack.log 2>&1 || { tail -20 cpack.log; exit 1; }
runtime=$(ls asmplan_*.deb)
dev=$(ls asmplan-dev_*.deb)
# initial-upload-closes-no-bugs concerns uploads to the Debian archive, not this package.
lintian --fail-on error --suppress-tags initial-upload-closes-no-bugs "$runtime" "$dev"
dpkg-deb -c "$runtime" > runtime-files.txt
dpkg-deb -c "$dev" > dev-files.txt
if grep -q '/usr/include/' runtime-files.txt; then echo "test-deb: $runtime holds headers"; exit 1; fi
if grep -q '/usr/bin/' dev-files.txt; then echo "test-deb: $dev holds programs"; exit 1; fi
grep -q '/usr/include/asmplan/planning/planner.hpp' dev-files.txt || { echo "test-deb: $dev lacks the headers"; exit 1; }

# A pristine root is made once per build folder; every run installs into a fresh copy of it.
pristine=debian-root
if [ ! -x "$pristine/usr/bin/apt-get" ]; then
  "${as_root[@]}" rm -rf "$pristine.tmp"
  "${as_root[@]}" debootstrap --variant=minbase bookworm "$pristine.tmp" "$mirror" > debootstrap.log 2>&1 \
    || { tail -20 debootstrap.log; exit 1; }
  "${as_root[@]}" mv "$pristine.tmp" "$pristine"
fi
root=debian-root-test
"${as_root[@]}" rm -rf "$root"
"${as_root[@]}" cp -a "$pristine" "$root"
trap '"${as_root[@]}" rm -rf "$root"' EXIT
"${as_root[@]}" cp /etc/resolv.conf "$root/etc/resolv.conf"
printf 'deb %s bookworm main\ndeb %s bookworm-updates main\ndeb %s-security bookworm-security main\n' \
  "$mirror" "$mirror" "$mirror" | "${as_root[@]}" tee "$root/etc/apt/sources.list" > /dev/null
"${as_root[@]}" cp "$runtime" "$root/tmp/"
in_root() { "${as_root[@]}" chroot "$root" "$@"; }
in_root apt-get update -q > apt.log 2>&1 || { tail -20 apt.log; exit 1; }
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "/tmp/$runtime" >> apt.log 2>&1 \
  || { tail -20 apt.log; exit 1; }

# What the package declares is all the program needs: it runs, finds its rules and data, and plans.
in_root asmplan --version
in_root asmplan plan punching_machine --select-tools --out /tmp/demo > /dev/null
in_root asmplan program --check /tmp/demo/PUNCHING.JBI
in_root asmplan plan /usr/share/asmplan/examples/bracket_assembly.stp --out /tmp/bracket > /dev/null
in_root asmplan program --check /tmp/bracket/BRACKET.JBI
for f in /usr/share/man/man1/asmplan.1.gz /usr/share/doc/asmplan/copyright /usr/share/bash-completion/completions/asmplan; do
  [ -f "$root$f" ] || { echo "test-deb: $f is not installed"; exit 1; }
done
echo "test-deb: $runtime and $dev are lintian-clean of errors; $runtime installs into a fresh Debian 12 root and plans there"
