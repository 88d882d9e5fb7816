// Compiled as part of perception: its own headers and sim's are in reach.
#include "lookout/perception/lidar.hpp"
#include "lookout/sim/geometry.hpp"

int layerProbeAllowed() { return 0; }
