#!/usr/bin/env bash
# Installs the Debian 12 packages that screwik builds, tests and plots with, using sudo when not
# run as root. Does nothing when every package is already installed.
#   bash scripts/setup.sh                             install what is missing
#   bash scripts/setup.sh --print-packages            print the package list (for .ci/run)
#   bash scripts/setup.sh --print-packages sanitizers the packages the sanitizer and fuzz builds
#                                                     add (scripts/sanitizer-build.sh, fuzz.sh)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libceres-dev libnlopt-dev libnlopt-cxx-dev liborocos-kdl-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-dask python3-distributed
  pybind11-dev python3-dev python3-numpy python3-pytest
)

# clang-14 with its sanitizer and libFuzzer runtimes (libclang-rt-14-dev); it builds against
# libstdc++, so libc++ is not needed.
sanitizer_packages=(clang-14 libclang-rt-14-dev llvm-14)

if [[ "${1:-}" == "--print-packages" ]]; then
  case "${2:-}" in
    "") echo "${packages[@]}" ;;
    sanitizers) echo "${sanitizer_packages[@]}" ;;
    *)
      echo "scripts/setup.sh: unknown package list '$2' (sanitizers)" >&2
      exit 2
      ;;
  esac
  exit 0
fi

all_installed() {
  local status
  status=$(dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null) || return 1
  ! grep -qv '^install ok installed$' <<<"$status"
}

if ! all_installed; then
  as_root=()
  if [[ "$(id -u)" -ne 0 ]]; then
    if ! command -v sudo >/dev/null; then
      echo "scripts/setup.sh: run as root or install sudo to install: ${packages[*]}" >&2
      exit 1
    fi
    as_root=(sudo)
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    "${packages[@]}"
fi
