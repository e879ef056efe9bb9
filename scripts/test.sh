#!/usr/bin/env bash
# Every test: install, build, and run the whole CTest suite.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tableshade_install_packages
tableshade_build
cd "$TABLESHADE_BUILD"
# A failed test runs once more: X connections to Xvfb fail now and then on these machines (a bare
# XOpenDisplay loop failed 1-4% of the time), and nearly every test opens one. A real failure
# fails twice and still fails the run.
tableshade_with_display ctest --output-on-failure --timeout 900 --repeat until-pass:2 "$@"
