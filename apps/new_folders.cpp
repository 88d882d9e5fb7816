#include "lookout/apps/new_folders.hpp"

namespace lookout::apps {

namespace fs = std::filesystem;

void NewFolders::add(const fs::path& folder) {
  if (folder.empty()) return;
  std::error_code error;
  const fs::path absolute = fs::absolute(folder, error).lexically_normal();
  if (error) return;
  // Walk up to the outermost missing folder: create_directories makes every
  // missing level, and all of them are this run's to remove.
  fs::path outermost;
  for (fs::path p = absolute; !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    outermost = p;
    if (p == p.parent_path()) break;
  }
  if (!outermost.empty()) created_.push_back(outermost);
}

NewFolders::~NewFolders() {
  if (kept_) return;
  std::error_code ignored;
  // Latest first, so a folder added inside an earlier one goes first.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove_all(*it, ignored);
}

}  // namespace lookout::apps
