#!/usr/bin/env bash
# Every test: install, build, and run the whole CTest suite.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tableshade_install_packages
tableshade_build
cd "$TABLESHADE_BUILD"
# A failed test runs once more. It was for X connections that Xvfb dropped while resetting
# itself (tableshade_with_display now starts it with -noreset); it stays as a guard for a
# machine's passing trouble. A real failure fails twice and still fails the run.
tableshade_with_display ctest --output-on-failure --timeout 900 --repeat until-pass:2 "$@"
