#include "harness/checkpoint_seal.h"

#include <cstring>

#include "common/error.h"

namespace codelevel::harness {
namespace {

constexpr std::size_t kMagicBytes = sizeof(kCheckpointSealMagic) - 1;
constexpr std::size_t kHeaderBytes = kMagicBytes + 8;

}  // namespace

std::uint64_t checkpoint_checksum(const std::string& bytes) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return h;
}

std::string seal_checkpoint(const std::string& payload) {
  std::string out(kCheckpointSealMagic, kMagicBytes);
  const std::uint64_t sum = checkpoint_checksum(payload);
  for (int i = 0; i < 8; ++i) out += static_cast<char>((sum >> (8 * i)) & 0xFF);
  return out + payload;
}

std::string unseal_checkpoint(const std::string& sealed, const std::string& what) {
  if (sealed.size() < kHeaderBytes ||
      std::memcmp(sealed.data(), kCheckpointSealMagic, kMagicBytes) != 0) {
    throw InputError(what + " is corrupted or not a checksummed codelevel checkpoint");
  }
  std::uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) {
    stored |= static_cast<std::uint64_t>(static_cast<unsigned char>(sealed[kMagicBytes + i]))
              << (8 * i);
  }
  std::string payload = sealed.substr(kHeaderBytes);
  if (checkpoint_checksum(payload) != stored) {
    throw InputError(what + " is corrupted (checksum mismatch)");
  }
  return payload;
}

}  // namespace codelevel::harness
