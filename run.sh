#!/usr/bin/env bash
# Installs what is missing, builds millsim (with the tests, the build test.sh makes) and runs
# the built-in standard mill scene, printing its power draw. Arguments go to `millsim run`
# (e.g. a scene file, --set K=V).
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh
exec build/bin/millsim run "$@"
