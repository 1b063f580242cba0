#!/usr/bin/env bash
# Installs every Debian package terranav needs, only when something is missing.
# Idempotent; run as root (or with sudo available) on Debian bookworm.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libyaml-cpp-dev libtinyxml2-dev libpng-dev libcairo2-dev libcli11-dev
  libfcl-dev libbullet-dev
  libompl-dev ompl-demos
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-program-options-dev libode-dev
  libgdal-dev gdal-bin  # gdal-bin: tests against gdal_translate and gdalinfo
  libsqlite3-dev  # study databases
  libgtest-dev libgmock-dev libbenchmark-dev
  pcl-tools  # tests only: PCL's own converters write the binary clouds the readers are checked against
  slurmctld slurmd slurm-client munge sqlite3  # tests only: a one-node Slurm cluster runs a study as a job array
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
