#!/usr/bin/env bash
# Packaging test (issue 6): build the .deb packages, check them with
# lintian, unpack them into a scratch root and use what was installed there:
#   1. `tasp --version`, and `tasp plan` on a shipped project found in the
#      unpacked share folder;
#   2. tests/packaging/consumer, a small CMake project of someone else's,
#      built against the unpacked CMake package (find_package(tasp)) and run
#      on the same project through the C++ API.
# The last line sums it up (packaging/dev.sh shows it).
#   bash tests/packaging/run.sh        (TASP_JOBS=N for the build, default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
start=$(date +%s)
build=build/package
jobs=${TASP_JOBS:-2}

step() { echo "== packaging: $*"; }

# --- build and package -------------------------------------------------------
# Release with the CI's compiler flags (so ccache shares the ci-release
# objects), no test suites, the studio on, installed under /usr, linked with
# full RELRO as Debian links its binaries.
step "configure and build ($build)"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTASP_WERROR=ON \
  -DTASP_BUILD_TESTS=OFF -DTASP_BUILD_STUDIO=ON -DCMAKE_INSTALL_PREFIX=/usr \
  -DCMAKE_EXE_LINKER_FLAGS="-Wl,-z,relro,-z,now" > /dev/null
cmake --build "$build" -j "$jobs"
step "cpack -G DEB"
rm -f "$build"/*.deb
(cd "$build" && cpack -G DEB > cpack.log) || { cat "$build/cpack.log"; exit 1; }
studio_deb=$(ls "$build"/tasp-studio_*.deb)
dev_deb=$(ls "$build"/tasp-dev_*.deb)
for deb in "$studio_deb" "$dev_deb"; do
  echo "$(basename "$deb"): $(du -h "$deb" | cut -f1)"
  dpkg-deb -f "$deb" Package Version Architecture Section Depends | sed 's/^/  /'
done
# dpkg-shlibdeps must have computed the studio's library dependencies.
depends=$(dpkg-deb -f "$studio_deb" Depends)
for lib in libc6 libstdc++6 libqt6widgets6 libyaml-cpp0.7 libompl; do
  case "$depends" in
    *"$lib"*) ;;
    *) echo "packaging: Depends of $(basename "$studio_deb") lacks $lib" >&2; exit 1 ;;
  esac
done

# apt can resolve every dependency of both packages (a simulated install:
# nothing is installed).
if command -v apt-get > /dev/null; then
  apt-get install -s "./$studio_deb" "./$dev_deb" > "$build/apt-simulate.txt" 2>&1 ||
    { cat "$build/apt-simulate.txt"; exit 1; }
  grep '^Inst ' "$build/apt-simulate.txt" || true
fi

# --- lintian -------------------------------------------------------------------
step "lintian"
lintian_log="$build/lintian.txt"
lintian_status=0
if command -v lintian > /dev/null; then
  lintian --tag-display-limit 0 --fail-on error "$studio_deb" "$dev_deb" > "$lintian_log" 2>&1 ||
    lintian_status=$?
  cat "$lintian_log"
  errors=$(grep -c '^E: ' "$lintian_log" || true)
  warnings=$(grep -c '^W: ' "$lintian_log" || true)
  if [ "$lintian_status" -ne 0 ] || [ "$errors" -ne 0 ]; then
    echo "packaging: lintian reports errors" >&2
    exit 1
  fi
  lintian_summary="lintian: $errors errors, $warnings warnings"
else
  lintian_summary="lintian: not installed, skipped"
fi
echo "$lintian_summary"

# --- unpack into a scratch root ---------------------------------------------------
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dest="$scratch/root"
dpkg-deb -x "$studio_deb" "$dest"
dpkg-deb -x "$dev_deb" "$dest"
step "unpacked into $dest"
for f in usr/bin/tasp usr/bin/tasp-studio usr/bin/tasp-example-skill \
         usr/share/applications/tasp-studio.desktop \
         usr/share/icons/hicolor/scalable/apps/tasp-studio.svg \
         usr/share/mime/packages/tasp-studio.xml usr/share/man/man1/tasp.1.gz \
         usr/share/doc/tasp-studio/copyright \
         usr/share/tasp-studio/projects/models/kuka_iiwa7/SOURCE.txt; do
  test -e "$dest/$f" || { echo "packaging: $f missing from the packages" >&2; exit 1; }
done
if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$dest/usr/share/applications/tasp-studio.desktop"
fi
# The MIME type compiles (shared-mime-info) and claims project.yaml by its
# literal name, which takes precedence over the *.yaml glob of YAML.
if command -v update-mime-database > /dev/null; then
  mkdir -p "$scratch/mime/packages"
  cp "$dest/usr/share/mime/packages/tasp-studio.xml" "$scratch/mime/packages/"
  update-mime-database "$scratch/mime" 2> "$scratch/mime.err" || { cat "$scratch/mime.err"; exit 1; }
  grep -x '[0-9]*:application/x-tasp-project:project.yaml:cs' "$scratch/mime/globs2"
fi

# --- the installed tasp ------------------------------------------------------------
projects="$dest/usr/share/tasp-studio/projects"
project="$projects/bimanual-peanut-butter/project.yaml"
step "installed tasp"
version=$("$dest/usr/bin/tasp" --version)
echo "$version"
[[ "$version" =~ ^tasp\ [0-9]+\.[0-9]+\.[0-9]+\ \(git\ [0-9a-zA-Z.-]+\)$ ]] ||
  { echo "packaging: unexpected --version output" >&2; exit 1; }
# The man page names every command and every option the binary knows, and
# every exit code of the --help footer.
man_text=$(zcat "$dest/usr/share/man/man1/tasp.1.gz" | sed 's/\\-/-/g')
for cmd in "" solve validate check robot "scene check" "scene acm" motion plan execute verify \
           "project check" "batch run" "batch slurm" "batch cancel" "batch status" "batch collect" "batch report"; do
  # shellcheck disable=SC2086
  for opt in $("$dest/usr/bin/tasp" $cmd --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -q -- "$opt" <<< "$man_text" ||
      { echo "packaging: tasp.1 lacks ${cmd:-tasp} $opt" >&2; exit 1; }
  done
  if [ -n "$cmd" ]; then
    grep -q "^\.SS \"$cmd " <<< "$man_text" ||
      { echo "packaging: tasp.1 has no section for $cmd" >&2; exit 1; }
  fi
done
for code in $("$dest/usr/bin/tasp" --help | sed -n '/^Exit codes:/,$p' | grep -o '^ *[0-9][0-9]*\|  [0-9][0-9] ' | tr -d ' '); do
  grep -q "^\.B $code\$" <<< "$man_text" ||
    { echo "packaging: tasp.1 lacks exit code $code" >&2; exit 1; }
done
echo "tasp.1: every command, option and exit code of tasp --help is documented"
"$dest/usr/bin/tasp" plan "$project" --out "$scratch/plan" 2> "$scratch/plan.err"
cat "$scratch/plan.err"
plan_line=$(grep '^tasp plan: solved' "$scratch/plan.err" | head -1 | sed 's/ (.*//')
test -s "$scratch/plan/plan.json"
# The batch report's plots: the module installed beside tasp
# (usr/lib/<triplet>/tasp/tasp-report-plots.so), loaded without a display.
ls "$dest"/usr/lib/*/tasp/tasp-report-plots.so > /dev/null
mkdir -p "$scratch/report"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$dest/usr/bin/tasp" batch report \
  tests/data/batch/fixed --html "$scratch/report/r.html" > /dev/null
for f in r-times.png r-success.png r-length.png r-length.svg; do
  test -s "$scratch/report/$f" || { echo "packaging: the installed tasp wrote no $f" >&2; exit 1; }
done
report_line="installed tasp batch report: 3 plots"

# --- the installed studio -------------------------------------------------------
step "installed tasp-studio"
studio_version=$(QT_QPA_PLATFORM=offscreen "$dest/usr/bin/tasp-studio" --version)
echo "$studio_version"
test "$studio_version" = "tasp-studio ${version#tasp }"
# Opens and plans the shipped project from the share folder and draws it
# (in a private Xvfb when there is no display), when an X server can be had.
if command -v xvfb-run > /dev/null || [ -n "${DISPLAY:-}" ]; then
  tests/studio/run-gui-test.sh "$dest/usr/bin/tasp-studio" "$project" --plan --action 4 \
    --screenshot "$scratch/studio.png" 2>&1 | grep -v XDG_RUNTIME_DIR
  test -s "$scratch/studio.png"
fi

# --- a consumer of the installed CMake package ------------------------------------
step "consumer against the installed package"
consumer="$build/consumer"
rm -rf "$consumer"
cmake -S tests/packaging/consumer -B "$consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$dest/usr" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON > /dev/null
tasp_dir=$(sed -n 's/^tasp_DIR:PATH=//p' "$consumer/CMakeCache.txt")
echo "tasp_DIR=$tasp_dir"
case "$tasp_dir" in
  "$dest"/*) ;;
  *) echo "packaging: the consumer did not find the unpacked package" >&2; exit 1 ;;
esac
cmake --build "$consumer" -j "$jobs"
"$consumer/tasp_consumer" "$project" | tee "$scratch/consumer.out"
consumer_line=$(tail -1 "$scratch/consumer.out")

echo "packaging: $(basename "$studio_deb") + $(basename "$dev_deb"); $lintian_summary;" \
     "installed ${plan_line:-tasp plan: ?}; $report_line; $consumer_line; $(($(date +%s) - start)) s"
