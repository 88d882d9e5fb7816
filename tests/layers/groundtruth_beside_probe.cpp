// Compiled as part of groundtruth: agents is on the same floor, so this must not compile.
#include "lookout/agents/crowd.hpp"

int layerProbeGroundtruthBeside() { return 0; }
