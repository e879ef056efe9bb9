#!/usr/bin/env bash
# scripts/common.sh beside Debian's own VTK: no ParaView package is asked for (they would remove
# libvtk9-dev and python3-vtk9), apt is never allowed to remove a package, and the build is the
# VTK-only configuration; without Debian's VTK, ParaView's packages are asked for as before.
# Stubs stand in for dpkg-query, apt-get and id on PATH: nothing is installed or removed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin"
cat >"$work/bin/dpkg-query" <<'STUB'
#!/bin/sh
# dpkg-query -W -f=... PACKAGE: installed when listed in STUB_INSTALLED.
for package in $STUB_INSTALLED; do
  if [ "$package" = "$3" ]; then
    printf 'install ok installed'
    exit 0
  fi
done
exit 1
STUB
cat >"$work/bin/apt-get" <<'STUB'
#!/bin/sh
echo "$*" >>"$STUB_APT_LOG"
STUB
printf '#!/bin/sh\necho 0\n' >"$work/bin/id"
chmod +x "$work/bin/"*

fail() {
  echo "keep_debian_vtk: $*" >&2
  exit 1
}

# installed packages -> the apt-get install line, and the configuration
run() {
  : >"$work/apt.log"
  (
    export PATH="$work/bin:$PATH" STUB_INSTALLED="$1" STUB_APT_LOG="$work/apt.log"
    # shellcheck source=../../scripts/common.sh
    source "$root/scripts/common.sh"
    tableshade_install_packages 2>"$work/said"
    tableshade_configuration >"$work/configuration"
  )
}

run "libvtk9-dev python3-vtk9 cmake"
install=$(grep '^install' "$work/apt.log" || true)
[ -n "$install" ] || fail "beside Debian's VTK nothing was installed: $(cat "$work/apt.log")"
case " $install " in *" --no-remove "*) ;; *) fail "apt-get may remove packages: $install" ;; esac
for package in paraview paraview-dev python3-paraview qtbase5-dev; do
  case " $install " in *" $package "*) fail "beside Debian's VTK it asked for $package" ;; esac
done
case " $install " in *" cmake "*) fail "it asked for cmake, which is installed" ;; esac
grep -qx -- "-DTABLESHADE_BUILD_PLUGIN=OFF" "$work/configuration" ||
  fail "beside Debian's VTK the configuration keeps the plugin: $(cat "$work/configuration")"
[ "$(wc -l <"$work/said")" -eq 2 ] && grep -q "Debian's VTK (libvtk9-dev) is installed" "$work/said" ||
  fail "no one line saying so: $(cat "$work/said")"
echo "beside Debian's VTK: $(wc -w <<<"$install") words, no ParaView package, --no-remove, plugin off"

run "cmake"
install=$(grep '^install' "$work/apt.log" || true)
for package in paraview paraview-dev python3-paraview; do
  case " $install " in *" $package "*) ;; *) fail "without Debian's VTK it did not ask for $package" ;; esac
done
[ ! -s "$work/configuration" ] || fail "without Debian's VTK the configuration is $(cat "$work/configuration")"
echo "without Debian's VTK: ParaView's packages asked for, the configuration as before"
