# Shared by the cluster drivers: finds vizir-cli (VIZIR_CLI, else the build's, else PATH).
vizir_cli() {
  if [ -n "${VIZIR_CLI:-}" ]; then echo "$VIZIR_CLI"; return; fi
  local here; here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  if [ -x "$here/build/app/vizir-cli" ]; then echo "$here/build/app/vizir-cli"; return; fi
  command -v vizir-cli || { echo "vizir-cli not found: set VIZIR_CLI or build the project" >&2; exit 2; }
}
die() { echo "$(basename "$0"): $*" >&2; exit 2; }
whole_number() { [[ "$1" =~ ^[1-9][0-9]*$ ]] || die "$2: '$1' is not a whole number >= 1"; }
