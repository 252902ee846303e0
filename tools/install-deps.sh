#!/bin/sh
# Install the Debian packages IceLattice needs (as root, or with sudo). Idempotent:
# does nothing when everything is installed already.
set -eu
pkgs="lammps liblammps-dev python3-lammps libopenmpi-dev openmpi-bin libfftw3-dev
      python3-numpy python3-matplotlib cmake g++ make curl xz-utils ca-certificates libgtest-dev
      libgmock-dev libyaml-dev"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "installing:$missing"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq $missing
