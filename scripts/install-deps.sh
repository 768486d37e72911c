#!/usr/bin/env bash
# The one place packages are installed. Does nothing when everything is present.
# Usage: scripts/install-deps.sh [core|validate|bench|all]   (default: core)
set -euo pipefail
want="${1:-core}"
core=(cmake g++ make git libeigen3-dev libgtest-dev libgmock-dev libtomlplusplus-dev libcli11-dev libfmt-dev
      nlohmann-json3-dev pybind11-dev python3-dev python3-numpy python3-matplotlib python3-scipy python3-pytest
      python3-vtk9)
validate=(yade openfoam)
bench=(libplb-dev libtinyxml-dev mpi-default-dev mpi-default-bin)
pkgs=("${core[@]}")
case "$want" in
  core) ;;
  validate) pkgs+=("${validate[@]}") ;;
  bench) pkgs+=("${bench[@]}" "${validate[@]}") ;;
  all) pkgs+=("${validate[@]}" "${bench[@]}") ;;
  *) echo "install-deps.sh: unknown set '$want' (core|validate|bench|all)" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
