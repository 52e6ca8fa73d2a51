#!/usr/bin/env bash
# Makes the welcome page's pictures of the shipped examples
# (resources/welcome/thumbnails/NAME.png): the studio's own
# screenshot of each projects/NAME's 3D view (scripted mode, so neither the
# user's layout nor theme shows); the welcome page scales it. Run after an
# example or the 3D view changes; a new example also needs its line in
# resources/tasp_studio.qrc.
#   packaging/make-thumbnails.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
studio=${1:-$root/build/release}/app/studio/tasp-studio
out=$root/resources/welcome/thumbnails
mkdir -p "$out"
for project in "$root"/projects/*/project.yaml; do
  name=$(basename "$(dirname "$project")")
  "$root/tests/studio/run-gui-test.sh" "$studio" "$project" --view-only --size 800x500 \
    --screenshot "$out/$name.png"
  echo "wrote $out/$name.png"
done
