#include "results/csv_text.h"

#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/input_file.h"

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
    if (header[i] != name) continue;
    for (std::size_t j = i + 1; j < header.size(); ++j) {
      if (header[j] == name) {  // which of them holds the values is anyone's guess
        throw InputError(source + ": the header has column '" + name + "' twice (columns " +
                         std::to_string(i + 1) + " and " + std::to_string(j + 1) + ")");
      }
    }
    return static_cast<int>(i);
  }
  if (required) throw InputError(source + ": no column '" + name + "' in the header");
  return -1;
}

namespace {

// The memory a parsed record takes: its vector, its strings, the heap blocks of the strings too
// long for the small-string buffer, and its share of the (doubling) vectors of records and lines.
std::size_t record_bytes(const std::vector<std::string>& fields) {
  constexpr std::size_t kHeapBlock = 16;  // malloc's overhead per block
  std::size_t bytes = 2 * (sizeof(std::vector<std::string>) + sizeof(int)) + kHeapBlock +
                      fields.capacity() * sizeof(std::string);
  for (const std::string& f : fields) {
    if (f.capacity() > std::string().capacity()) bytes += f.capacity() + 1 + kHeapBlock;
  }
  return bytes;
}

// A limit as text: "256 MiB", or its bytes when it is no whole number of MiB.
std::string mib(std::size_t bytes) {
  return bytes % (std::size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                             : std::to_string(bytes) + " bytes";
}

// The bytes the parsed CSV tables alive in this process take.
std::atomic<std::size_t>& parsed_bytes_alive() {
  static std::atomic<std::size_t> bytes{0};
  return bytes;
}

}  // namespace

ParsedBytes::~ParsedBytes() { parsed_bytes_alive() -= bytes_; }

ParsedBytes::ParsedBytes(const ParsedBytes& other) : bytes_(other.bytes_) {
  parsed_bytes_alive() += bytes_;
}

ParsedBytes::ParsedBytes(ParsedBytes&& other) noexcept : bytes_(other.bytes_) { other.bytes_ = 0; }

ParsedBytes& ParsedBytes::operator=(ParsedBytes other) noexcept {
  std::swap(bytes_, other.bytes_);
  return *this;
}

bool ParsedBytes::take(std::size_t bytes, std::size_t max_bytes) {
  std::size_t alive = parsed_bytes_alive().load();
  do {
    if (alive + bytes > max_bytes) return false;
  } while (!parsed_bytes_alive().compare_exchange_weak(alive, alive + bytes));
  bytes_ += bytes;
  return true;
}

CsvTable parse_csv(const std::string& text, const std::string& source, std::size_t max_bytes) {
  CsvTable t;
  t.source = source;
  std::size_t i = 0;
  int line = 1;
  const std::string& s = text;
  if (s.rfind("\xEF\xBB\xBF", 0) == 0) i = 3;  // a UTF-8 byte-order mark
  bool first = true;
  while (i < s.size()) {
    const int start_line = line;
    std::vector<std::string> fields;
    fields.reserve(t.header.size());
    std::string field;
    bool quoted = false, was_quoted = false;
    while (true) {
      if (i >= s.size()) {
        if (quoted)
          throw InputError(source + ":" + std::to_string(start_line) + ": unterminated quote");
        fields.push_back(std::move(field));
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
        fields.push_back(std::move(field));
        field.clear();
        was_quoted = false;
      } else if (c == '\n' || c == '\r') {
        if (c == '\r' && i < s.size() && s[i] == '\n') ++i;
        ++line;
        fields.push_back(std::move(field));
        break;
      } else {
        field += c;
      }
    }
    if (fields.size() == 1 && fields[0].empty() && !was_quoted) continue;  // blank line
    if (first) {
      t.header = std::move(fields);
      first = false;
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw InputError(source + ":" + std::to_string(start_line) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(t.header.size()));
    }
    if (!t.memory.take(record_bytes(fields), max_bytes)) {
      throw InputError(source + ":" + std::to_string(start_line) +
                       ": too large: the CSV records read would take more than " + mib(max_bytes) +
                       " of memory (the limit)");
    }
    t.records.push_back(std::move(fields));
    t.lines.push_back(start_line);
  }
  if (first) throw InputError(source + ": empty file (no header)");
  return t;
}

namespace {

// Closes a FILE* at scope exit.
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Ends an inflate stream at scope exit.
struct InflateEnd {
  z_stream* z;
  ~InflateEnd() { inflateEnd(z); }
};

}  // namespace

std::string read_maybe_gzip(const std::string& path, std::size_t limit) {
  // A pipe (a process substitution) is read to its end; devices and directories are refused.
  const int fd = open_input_fd(path, "cannot read '" + path + "': ", true);
  const std::unique_ptr<std::FILE, FileCloser> f(::fdopen(fd, "rb"));
  if (!f) {
    ::close(fd);
    throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  }
  const auto too_large = [&] {
    return InputError("cannot read '" + path + "': more than " + mib(limit) +
                      " decompressed (the limit per file)");
  };
  std::vector<unsigned char> in(1 << 16);
  std::size_t have = 0;  // unread bytes at the start of `in`
  // Reads more input after the `have` bytes kept; false at the end of the file.
  const auto refill = [&] {
    const std::size_t n = std::fread(in.data() + have, 1, in.size() - have, f.get());
    if (std::ferror(f.get())) {
      throw InputError("cannot read '" + path + "': " + std::strerror(errno));
    }
    have += n;
    return n > 0;
  };
  refill();
  std::string out;
  const bool gzip = have >= 2 && in[0] == 0x1f && in[1] == 0x8b;
  if (!gzip) {
    do {
      if (out.size() + have > limit) throw too_large();
      out.append(reinterpret_cast<const char*>(in.data()), have);
      have = 0;
    } while (refill());
    return out;
  }
  const auto corrupt = [&](const std::string& why) {
    return InputError("cannot read '" + path + "': corrupt gzip data (" + why + ")");
  };
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) throw corrupt("cannot start zlib");
  const InflateEnd end{&z};
  std::vector<char> buf(1 << 16);
  std::size_t used = 0;  // bytes of `in` consumed by inflate
  while (true) {
    z.next_in = in.data() + used;
    z.avail_in = static_cast<uInt>(have - used);
    z.next_out = reinterpret_cast<Bytef*>(buf.data());
    z.avail_out = static_cast<uInt>(buf.size());
    const int rc = inflate(&z, Z_NO_FLUSH);
    used = have - z.avail_in;
    const std::size_t produced = buf.size() - z.avail_out;
    if (out.size() + produced > limit) throw too_large();
    out.append(buf.data(), produced);
    if (rc == Z_STREAM_END) {
      // Another gzip member may follow (as `cat a.gz b.gz` makes); anything else is an error.
      std::copy(in.begin() + static_cast<std::ptrdiff_t>(used),
                in.begin() + static_cast<std::ptrdiff_t>(have), in.begin());
      have -= used;
      used = 0;
      while (have < 2 && refill()) {
      }
      if (have == 0) return out;
      if (have < 2 || in[0] != 0x1f || in[1] != 0x8b) {
        throw InputError("cannot read '" + path + "': data after the end of its gzip stream");
      }
      if (inflateReset(&z) != Z_OK) throw corrupt("cannot restart zlib");
      continue;
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw corrupt(z.msg != nullptr ? z.msg : "zlib error " + std::to_string(rc));
    }
    if (z.avail_in == 0) {
      have = used = 0;
      // At the end of the file inflate may still hold output; once it has none, the stream is cut.
      if (!refill() && (rc == Z_BUF_ERROR || produced == 0)) {
        throw corrupt("truncated: the file ends inside its gzip stream");
      }
    }
  }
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
  write_file_atomically(path, out);
}

void write_text(const std::string& path, const std::string& text) {
  write_file_atomically(path, text);
}

}  // namespace codelevel::results
