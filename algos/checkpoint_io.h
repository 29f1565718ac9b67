// A minimal binary writer/reader for checkpoints: little-endian PODs, length-prefixed vectors.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "algos/real.h"
#include "common/error.h"

namespace codelevel {

// Appends values to a byte string.
class CheckpointWriter {
 public:
  // Appends a trivially copyable value.
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof(T));
  }
  // Appends an Eigen vector (of Real or StatReal) with its length.
  template <typename S>
  void put_vector(const Eigen::Matrix<S, Eigen::Dynamic, 1>& v) {
    put<std::int64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), sizeof(S) * v.size());
  }
  // Appends a string with its length.
  void put_string(const std::string& s) {
    put<std::int64_t>(static_cast<std::int64_t>(s.size()));
    out_ += s;
  }
  // The bytes written so far.
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

// Reads values written by CheckpointWriter; throws InputError when the data is truncated.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::string& bytes) : in_(bytes) {}
  // Reads a trivially copyable value.
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // Reads an Eigen vector of scalar S (default Real), which must have `expected` entries (-1: any).
  template <typename S = Real>
  Eigen::Matrix<S, Eigen::Dynamic, 1> get_vector(std::int64_t expected = -1) {
    const auto n = get<std::int64_t>();
    if (n < 0 || (expected >= 0 && n != expected))
      throw InputError("checkpoint: vector size mismatch");
    need(sizeof(S) * static_cast<std::size_t>(n));
    Eigen::Matrix<S, Eigen::Dynamic, 1> v(n);
    std::memcpy(v.data(), in_.data() + pos_, sizeof(S) * n);
    pos_ += sizeof(S) * n;
    return v;
  }
  // Reads a string.
  std::string get_string() {
    const auto n = get<std::int64_t>();
    if (n < 0) throw InputError("checkpoint: bad string length");
    need(static_cast<std::size_t>(n));
    std::string s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // Whether every byte has been consumed.
  bool done() const { return pos_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > in_.size()) throw InputError("checkpoint: truncated data");
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace codelevel
