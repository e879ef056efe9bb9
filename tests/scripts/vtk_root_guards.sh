#!/usr/bin/env bash
# scripts/debian-vtk-root.sh's safety: it refuses to copy into (or delete in) a root with
# anything mounted inside it, and it makes the root's own device nodes instead of binding the
# host's. Runs in a private mount namespace on a folder of its own; needs root (skips without).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if [ "$(id -u)" -ne 0 ] || ! unshare --mount true 2>/dev/null; then
  echo "vtk_root_guards: needs root and mount namespaces; skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "vtk_root_guards: $*" >&2
  exit 1
}

# A mount inside the root: the copy refuses, with one line, and leaves the mount's files alone.
mkdir -p "$work/root/proc" "$work/root/work/tableshade"
unshare --mount --propagation private -- /bin/bash -euc '
  root=$1 work=$2
  mount -t tmpfs tmpfs "$work/root/proc"
  echo keep >"$work/root/proc/someone-elses"
  set +e
  message=$( (
    source "$root/scripts/common.sh"
    source "$root/scripts/debian-vtk-root.sh"
    TABLESHADE_VTK_ROOT=$work/root tableshade_copy_into_vtk_root
  ) 2>&1)
  status=$?
  set -e
  [ "$status" -ne 0 ] || { echo "the copy went on with a mount inside the root" >&2; exit 1; }
  case $message in *"is mounted inside"*) ;; *) echo "no clear line: $message" >&2; exit 1 ;; esac
  [ "$(cat "$work/root/proc/someone-elses")" = keep ] || { echo "a mounted file was touched" >&2; exit 1; }
' sh "$root" "$work" || fail "a root with a mount inside"

# Without a mount the copy goes on: the tree arrives.
(
  source "$root/scripts/common.sh"
  source "$root/scripts/debian-vtk-root.sh"
  TABLESHADE_VTK_ROOT=$work/root tableshade_copy_into_vtk_root
)
[ -f "$work/root/work/tableshade/scripts/debian-vtk-root.sh" ] || fail "the working tree was not copied"

# Device nodes: made in the root (a regular file left by a bind is replaced), the host's untouched.
host_null=$(stat -c '%i %t %T' /dev/null)
mkdir -p "$work/root/dev"
echo stale >"$work/root/dev/null"
(
  source "$root/scripts/common.sh"
  source "$root/scripts/debian-vtk-root.sh"
  tableshade_vtk_root_devices "$work/root"
)
for node in "null 1 3" "zero 1 5" "full 1 7" "urandom 1 9"; do
  set -- $node
  [ -c "$work/root/dev/$1" ] || fail "/dev/$1 is not a character device in the root"
  [ "$(stat -c '%t %T' "$work/root/dev/$1")" = "$(printf '%x %x' "$2" "$3")" ] || fail "/dev/$1 has the wrong numbers"
done
[ "$(stat -c '%i %t %T' /dev/null)" = "$host_null" ] || fail "the host's /dev/null changed"
echo "vtk_root_guards: ok"
