// Compiled as part of groundtruth, which links only sim: perception's
// headers (the detector it judges) must be out of reach.
#include "lookout/perception/lidar.hpp"

int layerProbeGroundtruth() { return 0; }
