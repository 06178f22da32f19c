#!/usr/bin/env bash
# Installs every Debian package visemelab needs (idempotent, quiet) and builds it into build/.
#   bash scripts/setup.sh            # install + configure + build
#   VISEMELAB_WERROR=ON bash scripts/setup.sh   # warnings as errors (CI)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=$(grep -v '^\s*#' "$here/scripts/debian-packages.txt" | tr '\n' ' ')

missing=""
for p in $packages; do
  # node and npm may come from elsewhere (NodeSource's nodejs bundles npm and conflicts with
  # Debian's npm package): a machine that runs both commands needs neither package.
  case "$p" in nodejs | npm) command -v node >/dev/null && command -v npm >/dev/null && continue ;; esac
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "${missing// /}" ]; then
  echo "setup: installing Debian packages:$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi

# The online study's npm packages (jsPsych 8, its plugins, puppeteer-core for the browser test):
# exactly the versions of experiment/online/web/package-lock.json, installed by `npm ci` when
# the lock file changed since the last install, so a set-up machine builds and tests offline.
# No browser is downloaded: the test drives Debian's chromium.
web="$here/experiment/online/web"
lock_sha=$(sha256sum "$web/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$web/node_modules/.visemelab-lock-sha256" 2>/dev/null)" != "$lock_sha" ]; then
  echo "setup: npm ci in experiment/online/web" >&2
  (cd "$web" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  echo "$lock_sha" > "$web/node_modules/.visemelab-lock-sha256"
fi

jobs=$(nproc)
# ccache (when present) makes a rebuild of unchanged sources, or of a second checkout under the same
# parent folder, nearly free; CCACHE_BASEDIR makes its keys independent of where the checkout lives.
launcher=""
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}"
  export CCACHE_NOHASHDIR=true   # -g would otherwise key every object on the build folder
  launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
fi
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo $launcher \
  -DVISEMELAB_WERROR="${VISEMELAB_WERROR:-OFF}" >/dev/null
cmake --build "$here/build" -j"$jobs"
echo "setup: built $here/build/app/visemelab" >&2
