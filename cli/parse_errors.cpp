#include "parse_errors.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include <fmt/core.h>
#include <fmt/ranges.h>

namespace wavetank::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];  // d(i-1, j-1)
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];  // d(i-1, j)
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) best_d = d, best = n;
  }
  return best;
}

namespace {
// Every spelling of every option of `app`: "--depth", "-o", "--help".
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const auto& l : opt->get_lnames()) names.push_back("--" + l);
    for (const auto& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::string with_suggestion(const std::string& word, const std::vector<std::string>& names) {
  const std::string near = closest_name(word, names);
  return near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near);
}

// CLI11 says "Could not convert: --depth = abc"; say which value and what it wanted.
std::string usage_message(const CLI::ParseError& e) {
  std::string m = e.what();
  const std::string conv = "Could not convert: ";
  if (m.rfind(conv, 0) == 0) {
    const std::string rest = m.substr(conv.size());
    const auto eq = rest.find(" = ");
    if (eq != std::string::npos)
      return fmt::format("{}: '{}' is not a valid value (a number was expected)",
                         rest.substr(0, eq), rest.substr(eq + 3));
  }
  return m;
}
}  // namespace

int report_parse_error(CLI::App& app, const CLI::ParseError& e) {
  // --help, --help-all and --version are "errors" in CLI11's sense: let it print them.
  if (dynamic_cast<const CLI::CallForHelp*>(&e) || dynamic_cast<const CLI::CallForAllHelp*>(&e) ||
      dynamic_cast<const CLI::CallForVersion*>(&e))
    return app.exit(e);
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  if (chosen.empty()) {
    // `wavetank flibble` or `wavetank --flibble`: name the word and the subcommands.
    std::vector<std::string> subs;
    for (const CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
      subs.push_back(s->get_name());
    const std::vector<std::string> rest = app.remaining();
    if (!rest.empty() && rest.front().rfind("-", 0) != 0) {
      fmt::print(stderr, "wavetank: error: unknown subcommand '{}'{}; expected one of: {}\n",
                 rest.front(), with_suggestion(rest.front(), subs), fmt::join(subs, ", "));
    } else if (!rest.empty()) {
      const std::string word = rest.front().substr(0, rest.front().find('='));
      fmt::print(stderr,
                 "wavetank: error: unknown option '{}'{} (options go after the subcommand: "
                 "wavetank SUBCOMMAND --help)\n",
                 word, with_suggestion(word, option_names(app)));
    } else {
      fmt::print(stderr, "wavetank: error: a subcommand is required; expected one of: {}\n",
                 fmt::join(subs, ", "));
    }
    return 2;
  }
  const CLI::App& sub = *chosen.front();
  const std::string name = sub.get_name();
  // An unknown option first: a mistyped `--depht` also makes `--depth` missing, and the typo
  // is what the user must fix.
  std::vector<std::string> unknown, extra;
  for (const auto& a : app.remaining(true))
    (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.' ? unknown : extra)
        .push_back(a.substr(0, a.find('=')));
  if (!unknown.empty()) {
    const auto names = option_names(sub);
    std::string msg;
    for (const auto& u : unknown)
      msg += fmt::format("{}unknown option '{}'{}", msg.empty() ? "" : "; ", u,
                         with_suggestion(u, names));
    fmt::print(stderr, "wavetank: error: {}: {}; see wavetank {} --help\n", name, msg, name);
    return 2;
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e) && !extra.empty()) {
    fmt::print(stderr, "wavetank: error: {}: unexpected argument{} '{}' (see wavetank {} --help)\n",
               name, extra.size() > 1 ? "s" : "", fmt::join(extra, " "), name);
    return 2;
  }
  std::string msg = usage_message(e);
  if (msg.rfind(name + ": ", 0) == 0) msg = msg.substr(name.size() + 2);
  fmt::print(stderr, "wavetank: error: {}: {} (see wavetank {} --help)\n", name, msg, name);
  return 2;
}

}  // namespace wavetank::cli
