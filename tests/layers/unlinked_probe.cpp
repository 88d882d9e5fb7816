// Compiled as part of agents, which does not link perception: this must not compile.
#include "lookout/perception/lidar.hpp"

int layerProbeUnlinked() { return 0; }
