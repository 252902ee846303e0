#!/bin/sh
# Install what is needed, build, run the main example and plot it.
# Result: examples/uniaxial/uniaxial.dat and examples/uniaxial/uniaxial.png
set -eu
cd "$(dirname "$0")"
sh tools/install-deps.sh
cmake -S . -B build
cmake --build build -j2
cd examples/uniaxial
../../build/lmp_ice -in in.uniaxial -log log.uniaxial | grep -E "^ICELATTICE|^Loop"
/usr/bin/python3 ../../tools/plot_uniaxial.py uniaxial.dat -o uniaxial.png
echo "wrote examples/uniaxial/uniaxial.dat and examples/uniaxial/uniaxial.png"
