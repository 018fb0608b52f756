// Readers of the three packing formats (packing_file.hpp). Every message starts with
// "FILE:LINE:" and names the column, what is allowed and what was found.
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/errors.hpp"
#include "io/packing_file.hpp"

namespace crater {
namespace {

/// LAMMPS atom ids start at 1: Crater's id k is LAMMPS's k + 1 (packing_write.cpp).
constexpr std::int64_t kLammpsFirstId = 1;

struct Line {
  int number;            ///< 1-based
  std::string_view text; ///< without the newline (and without a trailing '\r')
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  int number = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({number++, line});
    start = end + 1;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitOn(std::string_view s, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = s.find(separator, start);
    fields.push_back(trim(s.substr(start, end == std::string_view::npos ? s.size() - start : end - start)));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

/// The text before a '#' comment (LAMMPS data files).
std::string_view withoutComment(std::string_view s) { return s.substr(0, s.find('#')); }

/// Reads one file's rows and says where each problem is.
class Rows {
 public:
  /// `id_offset`: the file's id of Crater's id 0 (LAMMPS ids start at 1), for messages.
  explicit Rows(std::string name, std::int64_t id_offset = 0)
      : name_(std::move(name)), id_offset_(id_offset) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(std::string_view text, int line, std::string_view column) const {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) {
      fail(line, std::string(column) + ": '" + std::string(text) + "' is not a number");
    }
    if (std::isnan(value)) fail(line, std::string(column) + " is NaN");
    if (!std::isfinite(value)) fail(line, std::string(column) + " is infinite");
    return value;
  }

  std::int64_t integer(std::string_view text, int line, std::string_view column) const {
    std::int64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) {
      fail(line, std::string(column) + ": '" + std::string(text) + "' is not an integer");
    }
    return value;
  }

  /// Checks of every disk: radius > 0, id unique, one plane (z), no motion out of it.
  void add(PackedBody body, double z, double out_of_plane, std::vector<PackedBody>& out) {
    if (!(body.radius > 0)) {
      fail(body.line, "radius must be > 0 [m], got " + std::to_string(body.radius));
    }
    if (const auto [at, fresh] = ids_.emplace(body.id, body.line); !fresh) {
      fail(body.line, "duplicate id " + std::to_string(body.id + id_offset_) + " (first on line " +
                          std::to_string(at->second) + "): every disk needs its own id");
    }
    if (!plane_) plane_ = {z, body.line};
    if (z != plane_->first) {
      fail(body.line, "z = " + std::to_string(z) + " differs from z = " +
                          std::to_string(plane_->first) + " on line " +
                          std::to_string(plane_->second) +
                          ": Crater is 2D, every disk must lie in one plane (z is ignored)");
    }
    if (out_of_plane != 0) {
      fail(body.line, "vz, wx and wy must be 0: Crater is 2D (motion in the x-y plane only)");
    }
    out.push_back(body);
  }

 private:
  std::string name_;
  std::int64_t id_offset_;
  std::unordered_map<std::int64_t, int> ids_;
  std::optional<std::pair<double, int>> plane_;
};

/// Column name -> index, from a header.
using Columns = std::unordered_map<std::string, std::size_t>;

Columns columnsOf(const std::vector<std::string_view>& names) {
  Columns columns;
  for (std::size_t k = 0; k < names.size(); ++k) columns.emplace(std::string(names[k]), k);
  return columns;
}

std::string joined(const std::vector<std::string_view>& names) {
  std::string text;
  for (const auto name : names) text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

void requireColumns(const Rows& rows, const Columns& columns, int line,
                    const std::vector<std::string_view>& header,
                    std::initializer_list<const char*> required, const char* what) {
  for (const char* name : required) {
    if (!columns.contains(name)) {
      rows.fail(line, std::string("missing column '") + name + "' (the header has " +
                          joined(header) + "); " + what);
    }
  }
}

BodyKind kindNamed(const Rows& rows, std::string_view name, int line) {
  if (name == "grain") return BodyKind::kGrain;
  if (name == "projectile") return BodyKind::kProjectile;
  if (name == "body") return BodyKind::kBody;
  rows.fail(line, "kind must be grain, projectile or body, got '" + std::string(name) + "'");
}

std::vector<PackedBody> parseCsv(const std::vector<Line>& lines, const std::string& name) {
  Rows rows(name);
  std::vector<PackedBody> out;
  std::optional<std::vector<std::string_view>> header;
  Columns columns;
  int header_line = 0;
  for (const Line& line : lines) {
    const std::string_view text = trim(line.text);
    if (text.empty() || text.front() == '#') continue;
    if (!header) {
      header = splitOn(text, ',');
      columns = columnsOf(*header);
      header_line = line.number;
      requireColumns(rows, columns, line.number, *header, {"x", "y", "radius"},
                     "a CSV packing has the header id,kind,x,y,vx,vy,omega,radius; x, y and "
                     "radius are required");
      continue;
    }
    const std::vector<std::string_view> fields = splitOn(text, ',');
    if (fields.size() != header->size()) {
      rows.fail(line.number, "has " + std::to_string(fields.size()) + " fields, the header (line " +
                                 std::to_string(header_line) + ") has " +
                                 std::to_string(header->size()));
    }
    auto field = [&](const char* column) -> std::optional<std::string_view> {
      const auto at = columns.find(column);
      if (at == columns.end()) return std::nullopt;
      return fields[at->second];
    };
    auto value = [&](const char* column) {
      const auto cell = field(column);
      return cell ? rows.number(*cell, line.number, column) : 0.0;
    };
    PackedBody body;
    body.line = line.number;
    const auto id = field("id");
    body.id = id ? rows.integer(*id, line.number, "id") : static_cast<std::int64_t>(out.size());
    if (const auto kind = field("kind")) body.kind = kindNamed(rows, *kind, line.number);
    body.x = value("x");
    body.y = value("y");
    body.vx = value("vx");
    body.vy = value("vy");
    body.omega = value("omega");
    body.radius = value("radius");
    rows.add(body, 0.0, 0.0, out);
  }
  if (!header) rows.fail(1, "no header row: a CSV packing starts with id,kind,x,y,vx,vy,omega,radius");
  return out;
}

std::vector<PackedBody> parseDump(const std::vector<Line>& lines, const std::string& name) {
  Rows rows(name, kLammpsFirstId);
  // The last frame: a dump of a settling run ends with the settled packing.
  std::size_t frame = lines.size();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (trim(lines[k].text) == "ITEM: TIMESTEP") frame = k;
  }
  if (frame == lines.size()) rows.fail(1, "no 'ITEM: TIMESTEP' line: not a LAMMPS dump file");
  std::size_t k = frame;
  auto expect = [&](std::string_view item) -> const Line& {
    while (k < lines.size() && !trim(lines[k].text).starts_with(item)) ++k;
    if (k == lines.size()) rows.fail(lines.back().number, "missing '" + std::string(item) + "'");
    return lines[k++];
  };
  expect("ITEM: NUMBER OF ATOMS");
  if (k == lines.size()) rows.fail(lines.back().number, "the number of atoms is missing");
  const std::int64_t count = rows.integer(trim(lines[k].text), lines[k].number, "NUMBER OF ATOMS");
  const Line& atoms = expect("ITEM: ATOMS");
  const std::vector<std::string_view> header = splitWords(trim(atoms.text).substr(11));
  const Columns columns = columnsOf(header);
  requireColumns(rows, columns, atoms.number, header, {"x", "y"},
                 "unscaled, unwrapped x and y are required (dump custom ... x y z radius)");
  if (!columns.contains("radius") && !columns.contains("diameter")) {
    rows.fail(atoms.number, "missing column 'radius' or 'diameter' (the header has " +
                                joined(header) + ")");
  }
  std::vector<PackedBody> out;
  for (; k < lines.size() && static_cast<std::int64_t>(out.size()) < count; ++k) {
    const std::vector<std::string_view> words = splitWords(lines[k].text);
    if (words.empty()) continue;
    const int line = lines[k].number;
    if (words.size() != header.size()) {
      rows.fail(line, "has " + std::to_string(words.size()) + " values, ITEM: ATOMS (line " +
                          std::to_string(atoms.number) + ") names " + std::to_string(header.size()));
    }
    auto value = [&](const char* column) {
      const auto at = columns.find(column);
      return at == columns.end() ? 0.0 : rows.number(words[at->second], line, column);
    };
    PackedBody body;
    body.line = line;
    const auto id = columns.find("id");
    body.id = id == columns.end() ? static_cast<std::int64_t>(out.size())
                                  : rows.integer(words[id->second], line, "id") - kLammpsFirstId;
    body.x = value("x");
    body.y = value("y");
    body.vx = value("vx");
    body.vy = value("vy");
    body.omega = value("omegaz");
    body.radius = columns.contains("radius") ? value("radius") : 0.5 * value("diameter");
    const double out_of_plane =
        std::abs(value("vz")) + std::abs(value("omegax")) + std::abs(value("omegay"));
    rows.add(body, value("z"), out_of_plane, out);
  }
  if (static_cast<std::int64_t>(out.size()) != count) {
    rows.fail(lines.back().number, "ends after " + std::to_string(out.size()) + " of the " +
                                       std::to_string(count) + " atoms ITEM: NUMBER OF ATOMS gives");
  }
  return out;
}

/// A data file's section name, or empty for a row or header line.
std::string_view sectionOf(std::string_view text) {
  const std::vector<std::string_view> words = splitWords(withoutComment(text));
  if (words.empty() || std::isdigit(static_cast<unsigned char>(words[0][0])) ||
      words[0][0] == '-' || words[0][0] == '+' || words[0][0] == '.') {
    return {};
  }
  return words[0];
}

std::vector<PackedBody> parseData(const std::vector<Line>& lines, const std::string& name) {
  Rows rows(name, kLammpsFirstId);
  std::optional<std::int64_t> count;
  std::vector<PackedBody> out;
  std::vector<double> z;
  std::unordered_map<std::int64_t, std::size_t> index;
  std::string_view section;
  int atoms_line = 0;
  // Line 1 is the title, whatever it says.
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const Line& line = lines[k];
    const std::string_view text = trim(withoutComment(line.text));
    if (text.empty()) continue;
    if (const std::string_view next = sectionOf(line.text); !next.empty()) {
      section = next;
      if (section == "Atoms") {
        atoms_line = line.number;
        const std::size_t hash = line.text.find('#');
        const std::string_view style = hash == std::string_view::npos ? "" : trim(line.text.substr(hash + 1));
        if (!style.empty() && style != "sphere") {
          rows.fail(line.number, "Atoms # " + std::string(style) +
                                     ": Crater reads atom_style sphere (id type diameter density x y z)");
        }
      }
      continue;
    }
    const std::vector<std::string_view> words = splitWords(text);
    if (section.empty()) {
      if (words.size() == 2 && words[1] == "atoms") count = rows.integer(words[0], line.number, "atoms");
      continue;
    }
    if (section == "Atoms") {
      if (words.size() != 7 && words.size() != 10) {
        rows.fail(line.number, "has " + std::to_string(words.size()) +
                                   " values; atom_style sphere has 7 (id type diameter density x y z) "
                                   "or 10 (with image flags)");
      }
      PackedBody body;
      body.line = line.number;
      body.id = rows.integer(words[0], line.number, "id") - kLammpsFirstId;
      rows.integer(words[1], line.number, "type");
      body.radius = 0.5 * rows.number(words[2], line.number, "diameter");
      if (!(rows.number(words[3], line.number, "density") > 0)) {
        rows.fail(line.number, "density must be > 0");
      }
      body.x = rows.number(words[4], line.number, "x");
      body.y = rows.number(words[5], line.number, "y");
      if (words.size() == 10 && (words[7] != "0" || words[8] != "0" || words[9] != "0")) {
        rows.fail(line.number, "image flags must be 0: Crater's box is not periodic");
      }
      index[body.id] = out.size();
      rows.add(body, rows.number(words[6], line.number, "z"), 0.0, out);
    } else if (section == "Velocities") {
      if (words.size() != 7) {
        rows.fail(line.number, "has " + std::to_string(words.size()) +
                                   " values; a sphere's Velocities row has 7 (id vx vy vz wx wy wz)");
      }
      const std::int64_t id = rows.integer(words[0], line.number, "id");
      const auto at = index.find(id - kLammpsFirstId);
      if (at == index.end()) rows.fail(line.number, "velocity of id " + std::to_string(id) + ", which no Atoms row has");
      PackedBody& body = out[at->second];
      body.vx = rows.number(words[1], line.number, "vx");
      body.vy = rows.number(words[2], line.number, "vy");
      body.omega = rows.number(words[6], line.number, "wz");
      for (int c : {3, 4, 5}) {
        if (rows.number(words[c], line.number, "vz, wx, wy") != 0) {
          rows.fail(line.number, "vz, wx and wy must be 0: Crater is 2D (motion in the x-y plane only)");
        }
      }
    }
  }
  if (atoms_line == 0) rows.fail(lines.back().number, "no Atoms section: not a LAMMPS data file of disks");
  if (count && *count != static_cast<std::int64_t>(out.size())) {
    rows.fail(atoms_line, "the header gives " + std::to_string(*count) + " atoms, the Atoms section has " +
                              std::to_string(out.size()));
  }
  return out;
}

}  // namespace

PackingFormat packingFormatNamed(const std::string& name) {
  if (name == "csv") return PackingFormat::kCsv;
  if (name == "lammps-data") return PackingFormat::kLammpsData;
  if (name == "lammps-dump") return PackingFormat::kLammpsDump;
  throw InputError("format must be csv, lammps-data or lammps-dump, got '" + name + "'");
}

std::vector<PackedBody> parsePacking(const std::string& text, PackingFormat format,
                                     const std::string& name) {
  const std::vector<Line> lines = splitLines(text);
  switch (format) {
    case PackingFormat::kCsv: return parseCsv(lines, name);
    case PackingFormat::kLammpsData: return parseData(lines, name);
    default: return parseDump(lines, name);
  }
}

std::vector<PackedBody> readPacking(const std::filesystem::path& path, PackingFormat format) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string() + ": cannot open the packing file");
  std::ostringstream text;
  text << file.rdbuf();
  return parsePacking(text.str(), format, path.string());
}

}  // namespace crater
