// The track CSV parser (track_file.hpp). Every rule broken is an InputError
// at the file's line and the column's name, so a user can find the cell.

#include "lookout/agents/track_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::agents {

namespace {

// Bounds that keep differences and products of coordinates finite: a
// building is far smaller, a dataset's clock far shorter.
constexpr double kMaxCoordinate = 1e6;  // m
constexpr double kMaxTime = 1e9;        // s
// Ids listed in the error about a missing id.
constexpr size_t kIdsShown = 8;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// A cell or line as an error quotes it: at most 40 characters, anything
// unprintable as '?', so that a binary file does not garble the terminal.
std::string quoted(const std::string& text) {
  constexpr size_t kShown = 40;
  std::string out;
  for (size_t k = 0; k < text.size() && k < kShown; ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  if (text.size() > kShown) out += "...";
  return "'" + out + "'";
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The column of each name the parser reads, -1 when absent.
struct Columns {
  int time = -1, x = -1, y = -1, id = -1;
  size_t count = 0;
};

Columns readHeader(const std::string& text, const std::string& path, int line) {
  Columns c;
  const std::vector<std::string> names = cells(text);
  c.count = names.size();
  for (size_t k = 0; k < names.size(); ++k) {
    int* column = names[k] == "time" ? &c.time : names[k] == "x" ? &c.x : names[k] == "y" ? &c.y
                : names[k] == "id" ? &c.id : nullptr;
    if (column == nullptr) continue;  // another column, ignored
    if (*column >= 0) throw sim::InputError(path, line, "header", "the column '" + names[k] + "' is named twice");
    *column = static_cast<int>(k);
  }
  if (c.time < 0 || c.x < 0 || c.y < 0) {
    throw sim::InputError(path, line, "header",
                          "the first line must name the columns time, x and y (and optionally id), got " +
                              quoted(text));
  }
  return c;
}

double number(const std::string& cell, double bound, const std::string& path, int line, const std::string& column) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(value)) {
    throw sim::InputError(path, line, column, "expects a finite number, got " + quoted(cell));
  }
  if (std::abs(value) > bound) {
    throw sim::InputError(path, line, column, "must be between -" + sim::numberText(bound) + " and " +
                                                  sim::numberText(bound) + ", got " + quoted(cell));
  }
  return value;
}

std::string idList(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t k = 0; k < ids.size() && k < kIdsShown; ++k) {
    const std::string id = quoted(ids[k]);
    out += (k ? ", " : "") + id.substr(1, id.size() - 2);
  }
  if (ids.size() > kIdsShown) out += ", ...";
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<TrackPoint> parseTrack(const std::string& text, const std::string& path, const std::string& id) {
  std::istringstream in(text);
  std::string raw;
  Columns columns;
  int header_line = 0;
  std::vector<std::string> ids;  // in the order of first appearance
  std::set<std::string> seen;
  std::vector<TrackPoint> points;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string row = trim(raw);
    if (row.empty() || row[0] == '#') continue;
    if (header_line == 0) {
      header_line = line;
      columns = readHeader(row, path, line);
      if (columns.id < 0 && !id.empty()) {
        throw sim::InputError(path, line, "id", "track.id is " + quoted(id) + " but the file has no id column");
      }
      continue;
    }
    const std::vector<std::string> c = cells(row);
    if (c.size() != columns.count) {
      throw sim::InputError(path, line, "row", "expects " + std::to_string(columns.count) +
                                                   " cells like the header, got " + std::to_string(c.size()));
    }
    if (columns.id >= 0) {
      const std::string& row_id = c[columns.id];
      if (row_id.empty()) throw sim::InputError(path, line, "id", "expects an id, got an empty cell");
      if (seen.insert(row_id).second) ids.push_back(row_id);
      if (row_id != id) continue;
    }
    TrackPoint p;
    p.line = line;
    p.time = number(c[columns.time], kMaxTime, path, line, "time");
    p.position = {number(c[columns.x], kMaxCoordinate, path, line, "x"),
                  number(c[columns.y], kMaxCoordinate, path, line, "y")};
    if (!points.empty() && !(p.time > points.back().time)) {
      throw sim::InputError(path, line, "time",
                            "times must increase strictly: " + sim::numberText(p.time) + " after " +
                                sim::numberText(points.back().time) + " (line " +
                                std::to_string(points.back().line) + ")");
    }
    points.push_back(p);
  }
  if (header_line == 0) {
    throw sim::InputError(path, 0, "header", "holds no header line: expects one naming time, x and y");
  }
  if (columns.id >= 0 && id.empty()) {
    throw sim::InputError(path, header_line, "id",
                          "the file has an id column: give track.id, one of: " + idList(ids));
  }
  if (columns.id >= 0 && points.empty()) {
    throw sim::InputError(path, 0, "id", "no row has the id " + quoted(id) + " (ids in the file: " + idList(ids) + ")");
  }
  if (points.size() < 2) {
    throw sim::InputError(path, 0, "", "a track needs at least 2 rows, has " + std::to_string(points.size()));
  }
  return points;
}

std::vector<TrackPoint> readTrackFile(const std::string& path, const std::string& id) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(path, 0, "", "cannot open the track file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseTrack(text.str(), path, id);
}

}  // namespace lookout::agents
