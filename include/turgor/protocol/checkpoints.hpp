#pragma once
/// \file
/// The checkpoints of a drying series, and how a stopped run resumes from them.
///
/// A program that relaxes a series of states (fresh, then each dried state from the previous
/// equilibrium) saves each finished state to DIR/<key>.ckpt, with a fingerprint of everything
/// the state depends on (the options, the scene) and the state's own record (steps, whether
/// it converged). Under --resume a state whose checkpoint exists is loaded instead of relaxed:
///  - a checkpoint written with another fingerprint is refused naming the option that differs;
///  - a checkpoint that cannot be read - corrupt (checksum), truncated, of another turgor
///    version (io/checkpoint.hpp) - is refused with an IoError that names the file and the
///    state, and says how to recompute just that state: delete that one file and run again
///    with --resume. Every other state is still loaded, and the recomputed one starts from the
///    same previous equilibrium, so it comes out as it first did.
/// Nothing is loaded without --resume; a state relaxed now overwrites its checkpoint
/// (atomically: an interrupted save leaves the previous file or none).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "turgor/core/error.hpp"
#include "turgor/io/checkpoint.hpp"

namespace turgor::protocol {

/// What a finished state reports, whether relaxed now or loaded from its checkpoint.
struct StateRecord {
  std::size_t steps = 0;  ///< relaxation steps of the state
  bool converged = false; ///< false: the step cap ended it
};

class CheckpointStore {
 public:
  /// Checkpoints go to `directory` (created by the caller); `fingerprint` is stored with each
  /// and compared on load; `resume` allows loading.
  CheckpointStore(std::filesystem::path directory, io::CheckpointMetadata fingerprint, bool resume)
      : directory_(std::move(directory)), fingerprint_(std::move(fingerprint)), resume_(resume) {}

  [[nodiscard]] std::filesystem::path path(const std::string& key) const { return directory_ / (key + ".ckpt"); }
  [[nodiscard]] bool resuming() const noexcept { return resume_; }

  /// Under --resume, loads `system` from the checkpoint of `key` when there is one and returns
  /// its record; otherwise returns nothing and leaves `system` as it is. `state` names the
  /// state in errors ("apple case_hardened X/X0 = 0.30"). Throws IoError (file comment).
  template <class System>
  std::optional<StateRecord> load(const std::string& key, const std::string& state, System& system) const {
    const std::filesystem::path file = path(key);
    if (!resume_ || !std::filesystem::exists(file)) return std::nullopt;
    const std::string recompute = "; to recompute just this state, delete '" + file.string() +
                                  "' and run again with --resume";
    io::CheckpointMetadata meta;
    try {
      system = io::load_checkpoint<System>(file, &meta);
    } catch (const IoError& e) {
      throw IoError("--resume: the checkpoint of " + state + " cannot be used: " + e.what() + recompute);
    }
    for (const auto& [k, v] : fingerprint_) {
      if (meta[k] != v)
        throw IoError("--resume: checkpoint '" + file.string() + "' was written with " + k + " = '" + meta[k] +
                      "', this run has '" + v + "'; use the same options or another --out");
    }
    const auto steps = meta.find("steps");
    const auto converged = meta.find("converged");
    if (steps == meta.end() || converged == meta.end() || steps->second.empty() ||
        steps->second.find_first_not_of("0123456789") != std::string::npos)
      throw IoError("--resume: the checkpoint of " + state + " ('" + file.string() +
                    "') has no valid 'steps' and 'converged' record" + recompute);
    return StateRecord{static_cast<std::size_t>(std::stoull(steps->second)), converged->second == "true"};
  }

  /// Saves `system` as the checkpoint of `key`, with the fingerprint and `record`.
  template <class System>
  void save(const std::string& key, const System& system, const StateRecord& record) const {
    io::CheckpointMetadata meta = fingerprint_;
    meta["steps"] = std::to_string(record.steps);
    meta["converged"] = record.converged ? "true" : "false";
    io::save_checkpoint(path(key), system, meta);
  }

 private:
  std::filesystem::path directory_;
  io::CheckpointMetadata fingerprint_;
  bool resume_ = false;
};

}  // namespace turgor::protocol
