#pragma once
// Which Lookout made a run: the project's version and the git commit the
// build was configured from (scenarios/CMakeLists.txt writes both into a
// generated source at configure time). summary.json and `lookout --version`
// print them, so that a result can be traced to the code that made it.

namespace lookout::scenarios {

// "0.1".
const char* lookoutVersion();
// The commit's short hash, "+dirty" appended when the work tree had
// uncommitted changes; "unknown" outside a git checkout.
const char* lookoutGitCommit();

}  // namespace lookout::scenarios
