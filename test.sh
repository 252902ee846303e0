#!/bin/sh
# Install what is needed, build, and run the whole test suite (ctest). Exits non-zero
# on any failure. Idempotent; fast when everything is in place.
set -eu
cd "$(dirname "$0")"
sh tools/install-deps.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
