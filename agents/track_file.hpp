#pragma once
// Reading a recorded track from CSV: a header naming the columns time, x and
// y (seconds, metres in the map frame), optionally id to tell people apart;
// other columns are ignored. Blank lines and lines starting with '#' are
// skipped. The format and the conversion of the ETH/UCY datasets are in
// docs/recorded-tracks.md. Kept apart from the loader so that the fuzz
// target (tests/fuzz/) reaches the same parser.

#include <string>
#include <vector>

#include "lookout/agents/track.hpp"

namespace lookout::agents {

// The rows of `text` (the contents of `path`, named in errors) whose id is
// `id`, or every row when the file has no id column and `id` is empty.
// Throws sim::InputError naming the file, the line, the column and the rule:
// no header or one without time, x or y, a column named twice, a row with
// another number of cells, a cell that is not a finite number (or beyond
// 1e6 m, 1e9 s), an id asked of a file without the column or missing from
// it, a file with the column and no id asked, times not strictly increasing,
// fewer than 2 rows.
std::vector<TrackPoint> parseTrack(const std::string& text, const std::string& path, const std::string& id);

// The same from the file; throws sim::InputError when it cannot be read.
std::vector<TrackPoint> readTrackFile(const std::string& path, const std::string& id);

}  // namespace lookout::agents
