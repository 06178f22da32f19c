# Sourced by sanitize.sh and fuzz.sh: configures a CMakePresets.json preset through ccache (when
# installed; CCACHE_BASEDIR keyed to the checkout's parent as in setup.sh).
#   configure_preset asan -DVISEMELAB_WERROR=OFF
# Sets `jobs` (VISEMELAB_JOBS, default all cores) for the build that follows.
jobs="${VISEMELAB_JOBS:-$(nproc)}"
configure_preset() {
  local preset="$1" root
  shift
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  local launcher=()
  if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  (cd "$root" && cmake --preset "$preset" "${launcher[@]}" "$@" >/dev/null)
}
