#!/usr/bin/env bash
# Stage (rtv/Stage) against Lookout on ../shared/maps/hospital_section, in one
# run, pinned to one core, CPU time. Not part of CI (it builds Stage, about
# 10 minutes on one core).
#
#   bench/peers/stage_hospital.sh STAGE_CHECKOUT [SIM_SECONDS]
#
# Needs Debian's libfltk1.3-dev, fluid (FLTK's CMake files refuse to load without
# /usr/bin/fluid) and libltdl-dev (and cmake, libpng, libjpeg,
# GL headers). Builds Stage into $STAGE_BUILD (default /tmp/lookout-stage),
# then runs it headless (`stage -g`) with one Pioneer, a laser like Lookout's
# map scan (270 deg, 1081 rays, 7 m) and Stage's own `wander` controller for
# SIM_SECONDS simulated seconds (default 600) as fast as it can (the Pioneer
# keeps its 16 sonars; wander drives on the laser, ranger:1), and Lookout's
# HospitalEpisode benchmarks (build/bench/scenarios_episode_bench) right
# after, on the same core. Prints each one's real-time factor:
# simulated seconds per CPU second.
set -euo pipefail

checkout=${1:?usage: $0 STAGE_CHECKOUT [SIM_SECONDS]}
sim_seconds=${2:-600}
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${STAGE_BUILD:-/tmp/lookout-stage}
core=${CORE:-1}

# Stage, built once.
if [ ! -x "$build/install/bin/stage" ]; then
  mkdir -p "$build/build"
  cmake -S "$checkout" -B "$build/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$build/install" >/dev/null
  cmake --build "$build/build" -j"$(nproc)" >/dev/null
  cmake --install "$build/build" >/dev/null
fi
export LD_LIBRARY_PATH="$build/install/lib:${LD_LIBRARY_PATH:-}"
export STAGEPATH="$build/install/lib/Stage-4.3:$build/install/lib"

# The world: the hospital section's bitmap at its size (1086 x 443 cells of
# 3.75 cm), the robot at the Lookout benchmark's start.
world=$(mktemp -d)
cp "$here/../shared/maps/hospital_section.png" "$world/"
cp "$checkout/worlds/pioneer.inc" "$checkout/worlds/map.inc" "$world/"
cat > "$world/hospital.world" <<WORLD
include "pioneer.inc"
include "map.inc"
quit_time $sim_seconds
paused 0
resolution 0.0375
speedup -1
threads 1
define lookoutlaser ranger ( sensor ( range [ 0.0 7.0 ] fov 270.0 samples 1081 ) color "blue" size [ 0.1 0.1 0.1 ] )
floorplan ( name "hospital" size [ 40.725 16.6125 0.8 ] pose [ 20.3625 8.30625 0 0 ] bitmap "hospital_section.png" )
pioneer2dx ( name "r0" pose [ 1.5 11.0 0 0 ] lookoutlaser ( pose [ 0 0 0 0 ] ) ctrl "wander" localization "gps" )
WORLD

cpu_of() { # command...: CPU seconds (user + system) of the command
  /usr/bin/time -o "$world/time.txt" -f "%U %S" "$@" >/dev/null 2>&1
  awk '{print $1 + $2}' "$world/time.txt"
}
stage_cpu=$(cd "$world" && cpu_of taskset -c "$core" "$build/install/bin/stage" -g hospital.world)
echo "stage: $sim_seconds s simulated in $stage_cpu s CPU: rtf $(awk -v s="$sim_seconds" -v c="$stage_cpu" 'BEGIN{printf "%.1f", s/c}')"
taskset -c "$core" "$here/build/bench/scenarios_episode_bench" --benchmark_filter=HospitalEpisode \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median"
rm -rf "$world"
