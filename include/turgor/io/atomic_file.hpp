#pragma once
/// \file
/// All-or-nothing file output.
///
/// Every turgor writer goes through `AtomicFile`: the content is written to a temporary file
/// next to the target and renamed over the target only once it is complete. A run that fails
/// (an exception, a full disk, a crash) therefore never leaves a half-written output: the
/// target either keeps its previous content or does not exist. The rename is atomic on POSIX
/// file systems; it protects against partial files, not against power loss (no fsync is done).
#include <atomic>
#include <chrono>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ios>
#include <ostream>
#include <random>
#include <string>
#include <system_error>
#include <utility>

#include "turgor/core/error.hpp"

namespace turgor::io {

namespace detail {

/// Per-process tag so that two processes writing the same target pick different temporaries.
[[nodiscard]] inline std::uint64_t process_tag() {
  static const std::uint64_t tag = [] {
    std::uint64_t t = static_cast<std::uint64_t>(
        std::chrono::steady_clock::now().time_since_epoch().count());
    try {
      std::random_device rd;
      t ^= (static_cast<std::uint64_t>(rd()) << 32) ^ static_cast<std::uint64_t>(rd());
    } catch (...) {  // no entropy source: the clock alone has to do
    }
    return t;
  }();
  return tag;
}

/// Temporary name "<target>.tmp.<process tag>.<counter>" in the target's directory.
[[nodiscard]] inline std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  static std::atomic<std::uint64_t> counter{0};
  std::string name = target.filename().string();
  name += ".tmp.";
  constexpr char digits[] = "0123456789abcdef";
  std::uint64_t tag = process_tag();
  for (int i = 0; i < 16; ++i, tag >>= 4) name += digits[tag & 0xFu];
  name += '.';
  name += std::to_string(counter.fetch_add(1, std::memory_order_relaxed));
  return target.parent_path() / name;
}

}  // namespace detail

/// A file that becomes visible under its target name only on `commit()`.
///
/// The constructor creates a uniquely named temporary in the target's directory
/// ("<target>.tmp.<tag>.<n>"); `stream()` writes to it; `commit()` flushes, closes and renames
/// it over the target (replacing an existing file; a symbolic link at the target is replaced,
/// not followed). Destroying an uncommitted AtomicFile deletes the temporary and leaves the
/// target untouched. The target's directory must exist: creating it is the caller's job.
/// Not copyable or movable (the temporary has exactly one owner).
class AtomicFile {
 public:
  /// Opens the temporary for `target`. Throws IoError naming the target when it cannot be
  /// created (missing directory, no permission, `target` has no file name).
  explicit AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (!target_.has_filename()) {
      throw IoError("turgor: cannot write '" + target_.string() + "': not a file path");
    }
    std::error_code ec;
    // A stale temporary of the same name is practically impossible; skip it if seen anyway.
    do {
      temporary_ = detail::temporary_path_for(target_);
    } while (std::filesystem::exists(temporary_, ec));
    out_.open(temporary_, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!out_.is_open()) {
      throw IoError("turgor: cannot write '" + target_.string() +
                    "': cannot create temporary file '" + temporary_.string() +
                    "' (does the directory exist and is it writable?)");
    }
  }

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&&) = delete;
  AtomicFile& operator=(AtomicFile&&) = delete;

  /// Removes the temporary unless committed. Never throws.
  ~AtomicFile() { discard(); }

  /// The stream writing the temporary. Its exception mask is left at the default (no
  /// exceptions); errors are collected in its state and reported by `commit()`.
  [[nodiscard]] std::ostream& stream() noexcept { return out_; }

  /// Flushes and closes the temporary and renames it over the target. Throws IoError naming
  /// the target if any write failed, if closing or renaming fails, or if the file was already
  /// committed; in every failure case the temporary is removed and the target left as it was.
  void commit() {
    if (state_ != State::open) {
      throw IoError("turgor: cannot write '" + target_.string() +
                    "': file already committed or discarded");
    }
    out_.flush();
    const bool written = !out_.fail();
    out_.close();
    if (!written || out_.fail()) {
      discard();
      throw IoError("turgor: cannot write '" + target_.string() +
                    "': writing the temporary file failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(temporary_, target_, ec);
    if (ec) {
      discard();
      throw IoError("turgor: cannot write '" + target_.string() + "': renaming '" +
                    temporary_.string() + "' failed: " + ec.message());
    }
    state_ = State::committed;
  }

  /// True once `commit()` has succeeded.
  [[nodiscard]] bool committed() const noexcept { return state_ == State::committed; }
  /// The final path.
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  /// The temporary's path (exists only while the file is open and uncommitted).
  [[nodiscard]] const std::filesystem::path& temporary() const noexcept { return temporary_; }

 private:
  enum class State { open, committed, discarded };

  void discard() noexcept {
    if (state_ != State::open) return;
    state_ = State::discarded;
    try {
      if (out_.is_open()) out_.close();
    } catch (...) {  // close() may throw only with an exception mask set by the caller
    }
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  State state_ = State::open;
};

/// Writes `target` all-or-nothing: calls `writer(stream)` on an AtomicFile and commits it.
/// If `writer` throws, the exception propagates and the target keeps its previous content (or
/// stays absent). Throws IoError as AtomicFile does.
template <class Writer>
  requires std::invocable<Writer&, std::ostream&>
void write_atomically(const std::filesystem::path& target, Writer&& writer) {
  AtomicFile file(target);
  writer(file.stream());
  file.commit();
}

}  // namespace turgor::io
