#!/bin/sh
# Install what is needed, build, and run the main demo: the brittle plane indentation
# of the paper (sea ice, 0.4 MPa, 50 x 60 nodes, 0.11 m/s against a 6 m indentor), its
# pictures and curves (about 1 minute). Results in examples/indentation/:
#   demo.dat, demo_img.*.png, fig8_montage.png, fig9_brittle.png, fig10_brittle.png
# The full sweeps: sh examples/indentation/run_sweep.sh, run_viscoelastic.sh;
# the uniaxial compression: sh examples/uniaxial/run.sh.
set -eu
cd "$(dirname "$0")"
sh tools/install-deps.sh
cmake -S . -B build
cmake --build build -j2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
sh examples/indentation/run_demo.sh
