#include "output.hpp"

#include <charconv>
#include <cmath>
#include <iostream>

#include <fmt/core.h>

namespace wavetank::cli {

namespace {
void null_non_finite(nlohmann::json& j, const std::string& key, std::vector<std::string>& notes) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    notes.push_back(fmt::format("{} was {}, written as null", key.empty() ? "a value" : key,
                                std::isnan(j.get<double>()) ? "NaN" : "infinite"));
    j = nullptr;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) null_non_finite(it.value(), it.key(), notes);
  } else if (j.is_array()) {
    for (auto& v : j) null_non_finite(v, key, notes);
  }
}
}  // namespace

void print_json(nlohmann::json doc, const nlohmann::json& units) {
  std::vector<std::string> notes;
  null_non_finite(doc, "", notes);
  doc["schema_version"] = kJsonSchemaVersion;
  doc["units"] = units;
  if (!notes.empty()) {
    if (!doc.contains("notes") || !doc["notes"].is_array()) doc["notes"] = nlohmann::json::array();
    for (const auto& n : notes) doc["notes"].push_back(n);
  }
  std::cout << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

void warn(const std::string& msg) { fmt::print(stderr, "wavetank: warning: {}\n", msg); }

std::ofstream open_csv(const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot open '" + file.string() + "' for writing");
  out.precision(10);
  return out;
}

std::string with_flags(std::string message, std::span<const FieldFlag> fields) {
  auto name_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  };
  for (const auto& [field, flag] : fields) {
    std::size_t at = 0;
    while ((at = message.find(field, at)) != std::string::npos) {
      const std::size_t end = at + field.size();
      if (end < message.size() && name_char(message[end])) {
        at = end;  // the start of a longer name
        continue;
      }
      message.replace(at, field.size(), flag);
      at += flag.size();
    }
  }
  return message;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t n, const std::string& flag) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    double v = 0.0;
    const auto* first = item.data();
    const auto* last = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (item.empty() || ec != std::errc() || ptr != last || !std::isfinite(v)) {
      throw UsageError(fmt::format("{}: '{}' is not a number (in '{}')", flag, item, text));
    }
    values.push_back(v);
    start = end + 1;
  }
  if (n != 0 && values.size() != n) {
    throw UsageError(fmt::format("{}: expected {} comma-separated numbers, got {} ('{}')", flag, n,
                                 values.size(), text));
  }
  return values;
}

}  // namespace wavetank::cli
