#include "harness/numerics_record.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/input_file.h"

namespace codelevel::harness {
namespace {

// The header of a new equivalence file.
constexpr const char* kHeader =
    "# Numerics versions proven to compute the same bits as an older one "
    "(common/numerics_version.h).\n"
    "# A build whose raw numerics version is listed as `version` stores its runs under `same_as`\n"
    "# (followed to the oldest), so stored runs stay valid. Entries are written by\n"
    "# `codelevel numerics verify --record` after every verified run was identical bit for bit.\n";

// `s` as a TOML basic string.
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::string equivalence_refusal(const std::string& path, const std::string& version,
                                const std::string& same_as) {
  const auto list = load_numerics_equivalences(path);
  for (const auto& e : list) {
    if (e.version == version) {
      return "numerics version '" + version + "' is already listed in '" + path + "' (same as '" +
             e.same_as + "')";
    }
  }
  const std::string canonical = canonical_numerics_version(same_as, list);
  if (canonical == version) {
    return "numerics version '" + same_as + "' resolves to this build's own version '" + version +
           "' in '" + path + "': there is nothing to record";
  }
  return "";
}

NumericsEquivalence record_numerics_equivalence(const std::string& path,
                                                NumericsEquivalence entry) {
  const std::string refusal = equivalence_refusal(path, entry.version, entry.same_as);
  if (!refusal.empty()) throw InputError(refusal + "; nothing recorded");
  entry.same_as = canonical_numerics_version(entry.same_as, load_numerics_equivalences(path));
  std::string text;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    text = read_input_file(path, "equivalence file");
    if (!text.empty() && text.back() != '\n') text += '\n';
  } else {
    text = kHeader;
  }
  text += "\n[[equivalent]]\nversion = " + toml_string(entry.version) +
          "\nsame_as = " + toml_string(entry.same_as) + "\nproof = " + toml_string(entry.proof) +
          "\n";
  write_file_atomically(path, text);  // FileWriteError naming the file if it cannot be written
  const auto back = load_numerics_equivalences(path);
  if (canonical_numerics_version(entry.version, back) != entry.same_as) {
    throw InputError("equivalence file '" + path + "': the recorded entry does not read back");
  }
  return entry;
}

}  // namespace codelevel::harness
