#pragma once
// What write_file_atomically (cecbs/formats/atomic_write.hpp) does with its
// temporary file's name, for the tests that plant links at those names.

#include <cstdint>
#include <string>
#include <string_view>

namespace cecbs::atomic_write {

// Names tried for one write before it gives up ("all taken").
inline constexpr int kTemporaryAttempts = 100;

// The k-th name (0 <= k < kTemporaryAttempts) tried for the temporary file of
// a write that creates or replaces `file`: "<file>.tmp-<salt, 16 hex digits>-<k>".
// Each write draws its salt from std::random_device, so another user of the
// folder cannot foresee the names.
std::string temporary_path(const std::string& file, std::uint64_t salt, int k);

// write_file_atomically with the given salt instead of a random one.
void write_with_salt(const std::string& path, std::string_view text, std::uint64_t salt);

}  // namespace cecbs::atomic_write
