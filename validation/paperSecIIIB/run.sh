#!/bin/bash
# Reruns everything of validation/paperSecIIIB serially (one simulation at a
# time), then the post-processing.  ~10 min for the 32-cell sweep and
# ~5-10 min per 64-cell run on one (shared) core.
set -e
cd "${0%/*}"
[ -n "${WM_PROJECT_DIR:-}" ] || . ../../etc/bashrc
# sweep, 32 cells across L, H = 3.5 L, fill 3.4 L
./run.py --res 32 --H 3.5 --fill 3.4 --endTime 0.5 \
    --cases none,0,0.25,0.5,0.75,1.0 | tee sweep32.log
# resolution check, 64 cells across L (the paper's), H = 2.5 L, fill 2.4 L
./run.py --res 64 --H 2.5 --fill 2.4 --endTime 0.3 --pfGAMG \
    --cases 0.5,none,1.0 | tee sweep64.log
/usr/bin/python3 post.py --res 32 --profile-res 32,64
