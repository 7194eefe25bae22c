#include "io/file_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "mesh/error.hpp"

namespace flapwing::io {

namespace {

// The text after `"key": ` in one entry line written by FileSeriesIndex::write, up to the next
// comma or closing brace (string values without their quotes); "" if absent.
std::string value_of(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\": ";
  const auto a = line.find(k);
  if (a == std::string::npos) return {};
  auto b = a + k.size();
  if (b < line.size() && line[b] == '"') {
    const auto e = line.find('"', b + 1);
    return e == std::string::npos ? std::string() : line.substr(b + 1, e - b - 1);
  }
  const auto e = line.find_first_of(",}", b);
  return line.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

std::string json_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

FileSeriesIndex::FileSeriesIndex(std::string path, double keep_before) : path_(std::move(path)) {
  if (std::isinf(keep_before) && keep_before < 0.0) return;  // a new series
  std::ifstream in(path_);
  if (!in) return;
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"name\"") == std::string::npos) continue;
    const std::string f = value_of(line, "name"), t = value_of(line, "time");
    char* end = nullptr;
    const double time = std::strtod(t.c_str(), &end);
    while (*end == ' ') ++end;
    if (f.empty() || t.empty() || end == t.c_str() || *end != '\0')
      throw InputError(path_ + ": cannot read the file-series entry '" + line + "'");
    if (time < keep_before) entries_.push_back({time, f});
  }
}

void FileSeriesIndex::add(double time, const std::string& file) {
  const std::string rel = std::filesystem::path(file).filename().string();
  const double tol = 1e-9 * std::max(1.0, std::abs(time));
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return std::abs(e.time - time) <= tol; }),
                 entries_.end());
  entries_.push_back({time, rel});
  std::stable_sort(entries_.begin(), entries_.end(),
                   [](const Entry& a, const Entry& b) { return a.time < b.time; });
  write();
}

void FileSeriesIndex::write() const {
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream o(tmp);
    if (!o) throw RunError("cannot write " + tmp);
    o.precision(12);
    o << "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
    for (std::size_t i = 0; i < entries_.size(); ++i)
      o << "    { \"name\": \"" << json_escaped(entries_[i].file)
        << "\", \"time\": " << entries_[i].time << " }" << (i + 1 < entries_.size() ? "," : "")
        << "\n";
    o << "  ]\n}\n";
    if (!o) throw RunError("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw RunError("cannot rename " + tmp + " to " + path_ + ": " + ec.message());
}

}  // namespace flapwing::io
