// The on-disk form of a Trainer checkpoint (store BLOBs, checkpoint.bin of `codelevel train`):
// an 8-byte magic, the 64-bit FNV-1a checksum of the payload (little-endian) and the payload, the
// bytes of Trainer::checkpoint(). FNV-1a maps a change of any one byte to another hash, so a
// flipped bit anywhere (magic, checksum or payload) and any truncation is detected.
#pragma once

#include <cstdint>
#include <string>

namespace codelevel::harness {

// The first 8 bytes of a sealed checkpoint.
inline constexpr char kCheckpointSealMagic[] = "CLCKSUM1";

// 64-bit FNV-1a of `bytes`.
std::uint64_t checkpoint_checksum(const std::string& bytes);

// Wraps Trainer::checkpoint() bytes with the magic and their checksum.
std::string seal_checkpoint(const std::string& payload);

// The payload of sealed bytes; throws InputError "<what> is corrupted (...)" if the magic is
// missing, the bytes are truncated or the checksum does not match.
std::string unseal_checkpoint(const std::string& sealed, const std::string& what);

}  // namespace codelevel::harness
