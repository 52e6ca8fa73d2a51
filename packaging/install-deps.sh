#!/usr/bin/env bash
# Installs the Debian 12 packages TASP Studio needs to build and test, by name.
# Only what is missing is installed; safe to run again. Needs root (uses sudo
# when not root).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache git
  # clang + compiler-rt give the libFuzzer target and the clang-format check
  clang libclang-rt-14-dev clang-format
  # libraries
  libgtest-dev libgmock-dev   # unit tests (GoogleTest)
  libcli11-dev                # command-line parsing for `tasp`
  # geometry: robots, meshes, collision, motion (issue 3)
  liburdfdom-dev              # URDF parsing (urdfdom 3)
  libtinyxml2-dev             # XML line numbers for URDF diagnostics
  libassimp-dev               # STL / COLLADA / OBJ meshes
  libeigen3-dev               # linear algebra (kept out of public headers)
  libfcl-dev libccd-dev       # collision and distance queries
  libqhull-dev                # convex hulls: the collision proxies of meshes (issue 17, qhull_r)
  libompl-dev                 # sampling-based motion planning
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev  # OMPL 1.5.2 needs these explicitly
  libyaml-cpp-dev             # scene and project files (YAML)
  nlohmann-json3-dev          # JSON output (robot info, paths)
  # the studio (issue 5): Qt 6 widgets + OpenGL widget, QScintilla editor,
  # OpenSceneGraph 3D view; Xvfb and Mesa for GUI tests without a display
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libgl-dev
  libqscintilla2-qt6-dev
  # the batch report's plots (issue 19, widgets/report_plots): Qt Charts draws
  # them, Qt SVG writes the SVG copies (QSvgGenerator)
  qt6-charts-dev qt6-svg-dev
  libopenscenegraph-dev
  xvfb xauth libgl1-mesa-dri
  # packaging (issue 6, tests/packaging/run.sh): dpkg-shlibdeps computes the
  # .deb's Depends, lintian checks the packages, desktop-file-validate the
  # desktop entry, update-mime-database (shared-mime-info) the MIME type
  dpkg-dev lintian desktop-file-utils shared-mime-info
  # `tasp batch slurm` (issue 19): tests/integration/slurm_cluster_test starts
  # a single-node cluster (slurmctld + slurmd, munged for authentication)
  slurm-wlm munge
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
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
