# shellcheck shell=bash
# The second VTK configuration: Debian 12's own VTK 9.1 (libvtk9-dev, python3-vtk9), which
# cannot share a machine with ParaView's packages, in an isolated Debian 12 root outside the
# clone. The root is made once (debootstrap from this machine's Debian mirror) and kept; each
# run copies the working tree into it and runs scripts/test.sh there, in private mount and
# network namespaces, so nothing it mounts or listens on outlives the run or meets the host's.
# Sourced by test.sh after common.sh.

TABLESHADE_VTK_ROOT=${TABLESHADE_VTK_ROOT:-/var/lib/tableshade/debian12-vtk9}
# What a user of Debian's VTK has installed before running our scripts.
TABLESHADE_VTK_ROOT_USER_PACKAGES=(libvtk9-dev python3-vtk9)

# The mirror this machine installs Debian from (deb822 sources first, then sources.list).
tableshade_debian_mirror() {
  local mirror=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    mirror=$(sed -n 's/^URIs: *\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/debian.sources | grep -v security | head -n1)
  fi
  if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
    mirror=$(sed -n 's/^deb \(\[[^]]*\] \)\{0,1\}\([^ ]*\) bookworm .*/\2/p' /etc/apt/sources.list | head -n1)
  fi
  echo "${mirror:-http://deb.debian.org/debian}"
}

# Refuses to go on while anything is mounted inside the root: every mount this script makes
# lives in a private namespace, so one here means someone else's, which a copy or rm must not
# touch.
tableshade_vtk_root_unmounted() {
  if awk -v root="$TABLESHADE_VTK_ROOT" 'index($2, root "/") == 1 || $2 == root { found = 1 } END { exit !found }' /proc/mounts; then
    echo "tableshade: something is mounted inside $TABLESHADE_VTK_ROOT; unmount it first (see /proc/mounts)" >&2
    exit 1
  fi
}

# Runs a command chrooted into the root, in a private mount namespace with its own /proc, /sys,
# /dev/shm and /dev/pts. With "offline", also in a private network namespace (only loopback):
# its X servers cannot meet the host's, whose abstract sockets share the host's network.
tableshade_in_vtk_root() {
  local network=()
  if [ "$1" = offline ]; then
    network=(--net)
    shift
  fi
  local root=$TABLESHADE_VTK_ROOT
  unshare --mount --propagation private "${network[@]}" -- /bin/sh -euc '
    root=$1; shift
    mount -t proc proc "$root/proc"
    mount -t sysfs -o ro sysfs "$root/sys"
    mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
    mount -t devpts -o newinstance,ptmxmode=0666 devpts "$root/dev/pts"
    ip link set lo up 2>/dev/null || true
    exec chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      HOME=/root LANG=C.UTF-8 CI="${CI:-}" DEBIAN_FRONTEND=noninteractive "$@"
  ' sh "$root" "$@"
}

# The root's own device nodes: made here, never bound to the host's.
tableshade_vtk_root_devices() {
  local dev=$1/dev node
  mkdir -p "$dev/pts" "$dev/shm"
  for node in "null 1 3" "zero 1 5" "full 1 7" "random 1 8" "urandom 1 9" "tty 5 0"; do
    set -- $node
    if [ ! -c "$dev/$1" ]; then
      rm -f "$dev/$1"
      mknod -m 666 "$dev/$1" c "$2" "$3"
    fi
  done
  ln -sfn pts/ptmx "$dev/ptmx"
}

tableshade_make_vtk_root() {
  local partial=$TABLESHADE_VTK_ROOT.partial
  if [ -f "$TABLESHADE_VTK_ROOT/.tableshade-root" ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "tableshade: the VTK 9.1 configuration needs root to make its Debian 12 root (debootstrap, chroot); run as root, or set TABLESHADE_VTK_ROOT_TESTS=off to leave it out" >&2
    return 1
  fi
  local free_kib
  mkdir -p "$(dirname "$TABLESHADE_VTK_ROOT")"
  free_kib=$(df -Pk "$(dirname "$TABLESHADE_VTK_ROOT")" 2>/dev/null | awk 'NR == 2 { print $4 }' || echo 0)
  if [ "${free_kib:-0}" -lt $((6 * 1024 * 1024)) ]; then
    echo "tableshade: the VTK 9.1 root needs about 6 GB free beside $TABLESHADE_VTK_ROOT (root and build); set TABLESHADE_VTK_ROOT to a folder with room" >&2
    return 1
  fi
  echo "tableshade: making the Debian 12 root with Debian's VTK 9.1 in $TABLESHADE_VTK_ROOT (once; about 3.5 GB)" >&2
  if ! tableshade_installed debootstrap; then
    apt-get install -y -qq --no-remove debootstrap >/dev/null 2>&1 ||
      { apt-get update -qq && apt-get install -y -qq --no-remove debootstrap >/dev/null; }
  fi
  TABLESHADE_VTK_ROOT=$partial tableshade_vtk_root_unmounted
  rm -rf "$partial"
  # debootstrap mounts /proc and /sys in the target while it works: in a private namespace
  # those mounts end with it, even when it is interrupted.
  unshare --mount --propagation private -- \
    debootstrap --variant=minbase bookworm "$partial" "$(tableshade_debian_mirror)" >"$partial.log" 2>&1 ||
    { echo "tableshade: debootstrap failed; its log: $partial.log" >&2; exit 1; }
  tableshade_vtk_root_devices "$partial"
  # The host's sources (with bookworm-updates and -security), in place of debootstrap's one line.
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    cp /etc/apt/sources.list.d/debian.sources "$partial/etc/apt/sources.list.d/"
    rm -f "$partial/etc/apt/sources.list"
  else
    cp /etc/apt/sources.list "$partial/etc/apt/"
  fi
  cp /etc/resolv.conf "$partial/etc/resolv.conf"
  TABLESHADE_VTK_ROOT=$partial tableshade_in_vtk_root apt-get update -qq
  TABLESHADE_VTK_ROOT=$partial tableshade_in_vtk_root apt-get install -y -qq --no-install-recommends \
    "${TABLESHADE_VTK_ROOT_USER_PACKAGES[@]}" >/dev/null
  mv "$partial.log" "$partial/debootstrap.log"
  touch "$partial/.tableshade-root"
  TABLESHADE_VTK_ROOT=$partial tableshade_vtk_root_unmounted
  mv "$partial" "$TABLESHADE_VTK_ROOT"
}

# Copies the working tree (tracked and untracked files that git does not ignore) into the root.
tableshade_copy_into_vtk_root() {
  local destination=$TABLESHADE_VTK_ROOT/work/tableshade
  tableshade_vtk_root_unmounted
  rm -rf "$destination"
  mkdir -p "$destination"
  (cd "$TABLESHADE_ROOT" && git ls-files -z --cached --others --exclude-standard |
    tar --null --files-from=- --ignore-failed-read --create --file=- 2>/dev/null) |
    tar -x -C "$destination"
}

# The second configuration's test command: test.sh in the root (its ctest arguments as given
# here), then run.sh (the main job must render there too), then Debian's VTK must still be
# installed.
tableshade_test_in_vtk_root() {
  local begin=$SECONDS status=0 package phase
  tableshade_make_vtk_root
  echo "tableshade: VTK 9.1 root ready after $((SECONDS - begin)) s" >&2
  tableshade_copy_into_vtk_root
  # Packages first, with the network; the build, tests and rendering without it.
  phase=$SECONDS
  tableshade_in_vtk_root /bin/bash -c 'source /work/tableshade/scripts/common.sh && tableshade_install_packages'
  echo "tableshade: VTK 9.1 root's packages in $((SECONDS - phase)) s" >&2
  phase=$SECONDS
  tableshade_in_vtk_root offline /usr/bin/env TABLESHADE_BUILD=/work/build \
    /bin/bash /work/tableshade/scripts/test.sh "$@" || status=$?
  echo "tableshade: VTK 9.1 build and tests in $((SECONDS - phase)) s" >&2
  if ! tableshade_in_vtk_root offline /usr/bin/env TABLESHADE_BUILD=/work/build \
    /bin/bash /work/tableshade/scripts/run.sh >/dev/null ||
    [ ! -s "$TABLESHADE_VTK_ROOT/work/tableshade/out/tableshade-default.png" ]; then
    echo "tableshade: scripts/run.sh did not render the default scene in the VTK 9.1 root" >&2
    status=1
  fi
  for package in "${TABLESHADE_VTK_ROOT_USER_PACKAGES[@]}"; do
    if ! tableshade_in_vtk_root dpkg-query -W -f='${Status}' "$package" | grep -q "ok installed"; then
      echo "tableshade: $package is no longer installed in the VTK 9.1 root" >&2
      status=1
    fi
  done
  echo "tableshade: the VTK 9.1 configuration took $((SECONDS - begin)) s (status $status)" >&2
  return "$status"
}
