#include "results/csv_text.h"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace codelevel::results {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csv_field(fields[i]);
  return out + "\n";
}

std::string exact_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

bool parse_exact_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

int CsvTable::column(const std::string& name, bool required) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  if (required) throw InputError(source + ": no column '" + name + "' in the header");
  return -1;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source = source;
  std::size_t i = 0;
  int line = 1;
  std::string s = text;
  if (s.rfind("\xEF\xBB\xBF", 0) == 0) i = 3;  // a UTF-8 byte-order mark
  bool first = true;
  while (i < s.size()) {
    const int start_line = line;
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false, was_quoted = false;
    while (true) {
      if (i >= s.size()) {
        if (quoted)
          throw InputError(source + ":" + std::to_string(start_line) + ": unterminated quote");
        fields.push_back(field);
        break;
      }
      const char c = s[i++];
      if (quoted) {
        if (c == '"') {
          if (i < s.size() && s[i] == '"') {
            field += '"';
            ++i;
          } else {
            quoted = false;
          }
        } else {
          if (c == '\n') ++line;
          field += c;
        }
      } else if (c == '"' && field.empty() && !was_quoted) {
        quoted = was_quoted = true;
      } else if (c == ',') {
        fields.push_back(field);
        field.clear();
        was_quoted = false;
      } else if (c == '\n' || c == '\r') {
        if (c == '\r' && i < s.size() && s[i] == '\n') ++i;
        ++line;
        fields.push_back(field);
        break;
      } else {
        field += c;
      }
    }
    if (fields.size() == 1 && fields[0].empty() && !was_quoted) continue;  // blank line
    if (first) {
      t.header = fields;
      first = false;
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw InputError(source + ":" + std::to_string(start_line) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(t.header.size()));
    }
    t.records.push_back(std::move(fields));
    t.lines.push_back(start_line);
  }
  if (first) throw InputError(source + ": empty file (no header)");
  return t;
}

std::string read_maybe_gzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files transparently
  if (f == nullptr) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) out.append(buf, static_cast<std::size_t>(n));
  int err = 0;
  const char* msg = gzerror(f, &err);
  const std::string what = msg != nullptr ? msg : "";
  gzclose(f);
  if (n < 0 || (err != Z_OK && err != Z_STREAM_END)) {
    throw InputError("cannot read '" + path + "': corrupt gzip data (" + what + ")");
  }
  return out;
}

void write_gzip(const std::string& path, const std::string& text) {
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper with a zeroed header (no name, no mtime): same bytes for
  // the same text.
  if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw InputError("cannot compress '" + path + "'");
  }
  std::string out;
  out.resize(deflateBound(&z, text.size()) + 64);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw InputError("cannot compress '" + path + "'");
  write_text(path, out);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
}

}  // namespace codelevel::results
