// Compiled as part of perception: its own headers and sim's are in reach.
#include "perception/lidar.hpp"
#include "sim/geometry.hpp"

int layerProbeAllowed() { return 0; }
