#pragma once
// The --out folder of `lookout run` and the run it holds. A run writes
// summary.json last, listing in `files` every entry it added to the folder
// (log.csv, scenario.resolved.yaml, the plots, a video or frames folder
// given inside it), so that a later `--force` can take exactly those away:
// nothing stale of the earlier run stays beside the new summary, and a
// file of the user's that the run did not write stays.

#include <filesystem>
#include <set>
#include <string>

namespace lookout::apps {

// The names every run writes; an --out folder holding one of them holds a run.
const std::set<std::string>& runFileNames();

// True when `out` holds an earlier run.
bool holdsRun(const std::filesystem::path& out);

// The names of the entries directly inside `out` (none when it does not exist).
std::set<std::string> folderEntries(const std::filesystem::path& out);

// Removes the earlier run of `out`: the entries its summary.json lists under
// `files` (names inside `out` only) and runFileNames(). Throws
// sim::InputError when one cannot be removed.
void removeEarlierRun(const std::filesystem::path& out);

}  // namespace lookout::apps
