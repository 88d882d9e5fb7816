#pragma once
// The folders `lookout run` is about to create (--out, --frames), removed
// again with whatever was written into them when the run fails, so that a
// failed run leaves nothing half-written. A folder that already existed is
// left alone, as are the files in it.
//
//   NewFolders created;
//   created.add(out);      // before anything is written
//   ... run, write ...     // an exception here removes `out` if it is new
//   created.keep();

#include <filesystem>
#include <vector>

namespace lookout::apps {

class NewFolders {
 public:
  NewFolders() = default;
  NewFolders(const NewFolders&) = delete;
  NewFolders& operator=(const NewFolders&) = delete;
  ~NewFolders();

  // Records the outermost folder of `folder`'s path that does not exist yet
  // (nothing when the whole path exists). Call before creating it.
  void add(const std::filesystem::path& folder);
  // The run succeeded: remove nothing.
  void keep() { kept_ = true; }

 private:
  std::vector<std::filesystem::path> created_;
  bool kept_ = false;
};

}  // namespace lookout::apps
