#!/bin/bash
# usage: runCase.sh name [solver]    (runs ${SILO_RUNS:-/tmp/silo}/name)
top=$(cd "$(dirname "$0")/../../.." && pwd)
[ -n "${GDF_PROJECT_DIR:-}" ] || . "$top/etc/bashrc"
cd "${SILO_RUNS:-/tmp/silo}/$1" || exit 1
solver=${2:-granularDarcyFoam}
rm -rf 0 [0-9]*.[0-9]* postProcessing; cp -r 0.orig 0
blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 || exit 1
start=$(date +%s)
timeout ${TMO:-400} $solver > log.solver 2>&1
echo "rc=$? wall=$(( $(date +%s)-start ))" > wall.txt
