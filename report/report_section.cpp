#include "report/report_section.h"

#include <string>

#include "common/error.h"

namespace codelevel::report {

toml::table parse_report_section(const Study& s) {
  if (!s.report_toml) return {};
  try {
    return toml::parse(*s.report_toml, s.source);
  } catch (const toml::parse_error& e) {
    throw InputError("study " + s.source +
                     ": [report] malformed TOML: " + std::string(e.description()));
  }
}

}  // namespace codelevel::report
