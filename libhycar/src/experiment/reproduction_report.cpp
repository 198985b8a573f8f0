#include "hycar/experiment/reproduction_report.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/staged_outputs.h"

namespace fs = std::filesystem;

namespace hycar::experiment {

std::optional<bool> Target::met_by(std::optional<double> measured) const {
  if (kind == Kind::None || !measured)
    return std::nullopt;
  return kind == Kind::AtLeast ? *measured >= value : *measured <= value;
}

namespace {

std::string number(double v, const std::string& unit) {
  char buf[64];
  if (unit == "%")
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * v);
  else if (unit.empty())
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else if (unit == "cycles")
    std::snprintf(buf, sizeof buf, "%.1f cycles", v);
  else
    std::snprintf(buf, sizeof buf, "%.2f %s", v, unit.c_str());
  return buf;
}

std::string value_text(std::optional<double> v, const std::string& unit) {
  return v ? number(*v, unit) : "–";
}

std::string target_text(const Target& t, const std::string& unit) {
  switch (t.kind) {
    case Target::Kind::AtLeast:
      return "≥ " + number(t.value, unit);
    case Target::Kind::AtMost:
      return "≤ " + number(t.value, unit);
    case Target::Kind::None:
      break;
  }
  return "–";
}

std::string pass_text(std::optional<bool> pass) {
  return !pass ? "–" : (*pass ? "pass" : "**fail**");
}

std::string header_note(const Report& r) {
  return r.quick ? "Quick reproduction (`--quick`): fewer runs and cycles through the same code, "
                   "to check that everything runs. Its figures are not comparable with the "
                   "paper's, and its pass or fail says nothing about the targets.\n\n"
                 : "";
}

void write_markdown(std::ostream& o, const Report& r) {
  o << "# " << r.title << "\n\n" << header_note(r);
  for (const auto& s : r.sections) {
    o << "## " << s.title << "\n\n"
      << s.note << "\n\n"
      << "| Scenario | Figure | Paper | Measured | Target | |\n|---|---|---|---|---|---|\n";
    for (const auto& row : s.rows) {
      o << "| " << row.scenario << " | " << row.figure << " | " << value_text(row.paper, row.unit)
        << " | " << value_text(row.measured, row.unit) << " | " << target_text(row.target, row.unit)
        << " | " << pass_text(row.pass()) << " |\n";
    }
    o << "\n";
    for (const auto& l : s.links)
      o << "- [" << l.label << "](" << l.path.generic_string() << ")\n";
    o << "\n";
  }
}

std::string html_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The file as a data: URI, so that the page needs nothing beside it.
std::string png_data_uri(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  using namespace boost::archive::iterators;
  using Base64 = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string encoded(Base64(bytes.begin()), Base64(bytes.end()));
  encoded.append((3 - bytes.size() % 3) % 3, '=');
  return "data:image/png;base64," + encoded;
}

void write_html(std::ostream& o, const Report& r, const fs::path& dir) {
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escaped(r.title)
    << "</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}"
       "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em}"
       ".pass{color:#070}.fail{color:#b00;font-weight:bold}img{max-width:45%;margin:.3em}"
       "</style></head><body>\n<h1>"
    << html_escaped(r.title) << "</h1>\n";
  if (r.quick)
    o << "<p><b>Quick reproduction:</b> fewer runs and cycles; not comparable with the "
         "paper.</p>\n";
  for (const auto& s : r.sections) {
    o << "<h2>" << html_escaped(s.title) << "</h2>\n<p>" << html_escaped(s.note)
      << "</p>\n<table><tr><th>Scenario</th><th>Figure</th><th>Paper</th><th>Measured</th>"
         "<th>Target</th><th></th></tr>\n";
    for (const auto& row : s.rows) {
      const auto pass = row.pass();
      o << "<tr><td>" << html_escaped(row.scenario) << "</td><td>" << html_escaped(row.figure)
        << "</td><td>" << html_escaped(value_text(row.paper, row.unit)) << "</td><td>"
        << html_escaped(value_text(row.measured, row.unit)) << "</td><td>"
        << html_escaped(target_text(row.target, row.unit)) << "</td><td class=\""
        << (!pass ? "" : (*pass ? "pass" : "fail")) << "\">"
        << (!pass ? "–" : (*pass ? "pass" : "fail")) << "</td></tr>\n";
    }
    o << "</table>\n<ul>\n";
    for (const auto& l : s.links) {
      o << "<li><a href=\"" << html_escaped(l.path.generic_string()) << "\">"
        << html_escaped(l.label) << "</a></li>\n";
    }
    o << "</ul>\n";
    for (const auto& f : s.figures) {
      std::error_code ec;
      if (fs::exists(dir / f, ec)) {
        o << "<img alt=\"" << html_escaped(f.generic_string()) << "\" src=\""
          << png_data_uri(dir / f) << "\">\n";
      }
    }
  }
  o << "</body></html>\n";
}

nlohmann::json optional_number(std::optional<double> v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json json_of(const Report& r) {
  nlohmann::json j;
  j["title"] = r.title;
  j["quick"] = r.quick;
  for (const auto& s : r.sections) {
    auto& e = j[s.key];
    e["title"] = s.title;
    e["rows"] = nlohmann::json::array();
    for (const auto& row : s.rows) {
      nlohmann::json target = nullptr;
      if (row.target.kind == Target::Kind::AtLeast)
        target = {{"at_least", row.target.value}};
      else if (row.target.kind == Target::Kind::AtMost)
        target = {{"at_most", row.target.value}};
      const auto pass = row.pass();
      e["rows"].push_back({{"scenario", row.scenario},
                           {"figure", row.figure},
                           {"unit", row.unit},
                           {"paper", optional_number(row.paper)},
                           {"measured", optional_number(row.measured)},
                           {"target", target},
                           {"pass", pass ? nlohmann::json(*pass) : nlohmann::json(nullptr)}});
    }
    e["links"] = nlohmann::json::array();
    for (const auto& l : s.links)
      e["links"].push_back({{"label", l.label}, {"path", l.path.generic_string()}});
  }
  return j;
}

}  // namespace

void write_report(const Report& report, const fs::path& dir) {
  hycar::write_all_or_nothing(dir, [&](const fs::path& staging) {
    hycar::write_atomically(staging / "REPORT.md",
                            [&](std::ostream& o) { write_markdown(o, report); });
    hycar::write_atomically(staging / "report.html",
                            [&](std::ostream& o) { write_html(o, report, dir); });
    hycar::write_atomically(staging / "report.json",
                            [&](std::ostream& o) { o << json_of(report).dump(1) << "\n"; });
  });
}

}  // namespace hycar::experiment
