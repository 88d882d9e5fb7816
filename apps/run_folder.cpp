#include "lookout/apps/run_folder.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace fs = std::filesystem;

namespace {

// A plain name of an entry of the folder: no separator, not "." or "..".
bool isPlainName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

// The `files` of the earlier summary.json; none when it is absent or not JSON
// (an older Lookout, a run stopped before its summary).
std::set<std::string> listedFiles(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json summary = nlohmann::json::parse(text.str(), nullptr, false);
  std::set<std::string> names;
  if (summary.is_discarded() || !summary.is_object() || !summary.contains("files")) return names;
  for (const auto& name : summary["files"]) {
    if (name.is_string() && isPlainName(name.get<std::string>())) names.insert(name.get<std::string>());
  }
  return names;
}

}  // namespace

const std::set<std::string>& runFileNames() {
  static const std::set<std::string> names = {"summary.json", "log.csv", "scenario.resolved.yaml"};
  return names;
}

bool holdsRun(const fs::path& out) {
  std::error_code error;
  for (const auto& name : runFileNames()) {
    if (fs::exists(out / name, error)) return true;
  }
  return false;
}

std::set<std::string> folderEntries(const fs::path& out) {
  std::set<std::string> names;
  std::error_code error;
  if (!fs::is_directory(out, error)) return names;
  for (const auto& entry : fs::directory_iterator(out, error)) names.insert(entry.path().filename().string());
  return names;
}

void removeEarlierRun(const fs::path& out) {
  std::set<std::string> names = listedFiles(out);
  names.insert(runFileNames().begin(), runFileNames().end());
  // The summary last: while any other file is left, the folder still says
  // which files are the run's.
  names.erase("summary.json");
  auto remove = [&out](const std::string& name) {
    std::error_code error;
    fs::remove_all(out / name, error);
    if (error) {
      throw sim::InputError((out / name).string(), 0, "--force", "cannot remove the earlier run's file: " + error.message());
    }
  };
  for (const auto& name : names) remove(name);
  remove("summary.json");
}

}  // namespace lookout::apps
